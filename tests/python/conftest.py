"""Fixtures: the repository, the corridor-sim binary, and scenario/study files written into a
temporary folder with absolute paths to the shipped worlds."""

import os
import subprocess

import pytest

ROOT = os.environ.get("CORRIDOR_SOURCE_DIR",
                      os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
HERE = os.path.dirname(os.path.abspath(__file__))


@pytest.fixture
def corridor_sim_exe():
    exe = os.environ.get("CORRIDOR_SIM_EXE")
    if not exe:
        pytest.skip("CORRIDOR_SIM_EXE is not set (ctest sets it)")
    return exe


def run_cli(exe, *args):
    return subprocess.run([exe, *args], capture_output=True, text=True, timeout=600)


@pytest.fixture
def short_scenario(tmp_path):
    """paper_trial.yaml with a time limit of `seconds` (default 3 s)."""
    def make(seconds=3.0, extra=""):
        path = tmp_path / f"short_{seconds}.yaml".replace(".", "_", 1)
        text = open(os.path.join(ROOT, "scenarios", "paper_trial.yaml")).read()
        text = text.replace("../worlds/", os.path.join(ROOT, "worlds") + "/")
        text = text.replace("lighting/", os.path.join(ROOT, "scenarios", "lighting") + "/")
        text = text.replace("time_limit_s: 60", f"time_limit_s: {seconds}")
        path.write_text(text + extra)
        return str(path)
    return make


@pytest.fixture
def study_file(tmp_path, short_scenario):
    """A study of the given condition lines over a short scenario; returns its path."""
    def make(conditions, trials=2, seconds=3.0, name="study.yaml"):
        scenario = short_scenario(seconds)
        path = tmp_path / name
        path.write_text(f"name: t\nscenario: {scenario}\ntrials: {trials}\nseed: 7\n"
                        "conditions:\n" + "".join(f"  - {c}\n" for c in conditions))
        return str(path)
    return make


def controller(name, params=None, budget=None):
    """A condition's controller mapping naming a class of tests/python/controllers.py."""
    text = f"{{python: {os.path.join(HERE, 'controllers.py')}, class: {name}"
    if params:
        text += ", params: {" + ", ".join(f"{k}: {v}" for k, v in params.items()) + "}"
    if budget is not None:
        text += f", budget_s: {budget}"
    return text + "}"
