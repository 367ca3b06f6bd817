"""A Gymnasium-style environment over one corridor-sim trial, without depending on gymnasium.

reset(seed=None, options=None) -> (observation, info); step(action) -> (observation, reward,
terminated, truncated, info). Each episode is one trial: reset(seed=S) runs trial seed S, and
reset() the seed after the last episode's (the scenario's seed first), so that episodes differ
and any one replays by its seed (info["seed"]). The observation is the frame a controller gets (see corridor_sim); the action
is (v_mps, w_radps), or None to send nothing this slot.

Reward: the robot's progress along the corridor in metres during the step, the true x (down the
corridor) after it minus before it. Backing up is negative; the rewards of a trial sum to how far
it got. Ground truth enters only the reward and info["true_pose"], never the observation.

terminated: the trial ended in any other way than its time limit (success, collision, stuck,
tipped, a numerical or controller error); truncated: it reached the scenario's time limit.
info["outcome"] names how it ended once it has.
"""

import json

from . import _core


class CorridorEnv:
    """One scenario's trials, one frame slot (1/30 s) a step."""

    def __init__(self, scenario, seed=None):
        self.scenario = _core.load_scenario(scenario) if isinstance(scenario, str) else scenario
        self._seed = self.scenario.seed if seed is None else seed
        self._trial = _core.Trial(self.scenario, self._seed)
        self._x = None
        self._last = None

    def reset(self, seed=None, options=None):
        """Starts a new trial -> (observation, info): trial seed `seed`, or the one after the last
        episode's. `options` is accepted for Gymnasium's signature and must be None or empty."""
        if options:
            raise ValueError("CorridorEnv.reset takes no options")
        if seed is not None:
            self._seed = seed
        elif self._x is not None:
            self._seed += 1
        observation = self._trial.reset(self._seed)
        self._x = self._trial.true_pose[0]
        self._last = observation
        return observation, self._info()

    def step(self, action):
        """Sends `action` for the last observation and runs to the next frame slot."""
        if self._x is None:
            raise RuntimeError("call reset() first")
        if self._trial.finished:
            raise RuntimeError("the trial has ended: call reset()")
        command = None if action is None else (float(action[0]), float(action[1]))
        observation = self._trial.step(command)
        x = self._trial.true_pose[0]
        reward = x - self._x
        self._x = x
        if observation is not None:
            self._last = observation
        info = self._info()
        outcome = info.get("outcome")
        truncated = outcome == "timeout"
        terminated = outcome is not None and not truncated
        return (observation if observation is not None else self._last, reward, terminated,
                truncated, info)

    def close(self):
        """Nothing to release: each reset() builds its trial afresh."""

    @property
    def controller_info(self):
        """What a controller's reset(info) would be told."""
        return self._trial.info

    @property
    def record(self):
        """The trial's record so far (a dict, as a line of trials.jsonl)."""
        return json.loads(self._trial.record_json)

    def _info(self):
        info = {"time_s": self._trial.time_s, "true_pose": self._trial.true_pose,
                "seed": self._seed}
        if self._trial.finished:
            info["outcome"] = self.record["outcome"]
        return info
