"""corridor-sim from Python: the simulated Kinect, corridors and Pioneer of corridor-sim, driven by
a controller of your own, beside the paper's navigation stack.

A controller is any object with two methods:

    reset(info)      once per trial: info.intrinsics, info.mount, info.frame_rate_hz,
                     info.corridor_width_m, info.follow_side, info.max_linear_mps,
                     info.max_angular_radps, info.seed
    command(frame)   each frame slot (30 Hz): frame.depth (float32 numpy array, metres, NaN where
                     the Kinect gave no depth; None when the stream delivered nothing),
                     frame.delivered, frame.stamp_s, frame.odometry (x_m, y_m, yaw_rad from the
                     wheels), frame.time_s. Returns (v_mps, w_radps), or None to send nothing.

Ground truth never reaches a controller. See examples/python/ and docs/controllers.md.
"""

import json

from . import _core
from ._core import (ControllerError, ControllerSetupError, PaperController, Scenario,
                    SpecError, Study, Trial, load_scenario, load_study)
from .environment import CorridorEnv
from .results import read_study, records_frame

__all__ = [
    "ControllerError", "ControllerSetupError", "CorridorEnv", "PaperController", "Scenario",
    "SpecError", "Study", "Trial", "load_scenario", "load_study", "read_study", "records_frame",
    "run_study", "run_trial",
]


def _scenario(scenario):
    return load_scenario(scenario) if isinstance(scenario, str) else scenario


def _study(study):
    return load_study(study) if isinstance(study, str) else study


def run_trial(scenario, seed=None, controller=None, condition="", index=0):
    """Runs one trial to its end and returns its record (a dict, as a line of trials.jsonl).

    scenario: a Scenario or a scenario file. seed: the trial seed (default: the scenario's).
    controller: an object with reset(info) and command(frame); None runs the one the scenario
    names (the paper's stack by default).
    """
    scenario = _scenario(scenario)
    seed = scenario.seed if seed is None else seed
    return json.loads(_core.run_trial_json(scenario, seed, controller, condition, index))


def run_study(study, threads=1, shard=0, shards=1, controllers=None, progress=None):
    """Runs a study's trials and returns their records as a pandas DataFrame (one row a trial,
    conditions as listed, then trial index: the same rows for any thread count).

    controllers: {condition: factory}, where factory() makes a controller object, for conditions
    driven by a Python object rather than the controller their file names. With threads > 1 the
    trials run in worker processes (forked from this one), so that Python's lock does not
    serialise them. progress(record, wall_s) is called after each trial, in this process.
    """
    def report(line, seconds):
        progress(json.loads(line), seconds)

    lines = _core.run_study_json(_study(study), threads, shard, shards, controllers or {},
                                 report if progress is not None else None)
    return records_frame([json.loads(line) for line in lines])
