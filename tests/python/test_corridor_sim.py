"""The Python module against the C++ simulator: same records, frames that share nothing, studies
through Python controllers whole, sharded and on two processes, and bad controllers."""

import json
import os

import numpy as np
import pandas
import pytest
from PIL import Image

import corridor_sim as cs
from conftest import HERE, ROOT, controller, run_cli


def drive_with_paper_stack(scenario, seed):
    """The paper's stack driven from Python: frames handed to it, its commands back."""
    trial = cs.Trial(scenario, seed)
    frame = trial.reset()
    stack = cs.PaperController(scenario)
    stack.reset(trial.info)
    frames = []
    while frame is not None:
        frames.append(frame)
        frame = trial.step(stack.command(frame), decided_by=stack)
    return trial, frames


def test_the_papers_stack_through_python_gives_the_cpp_record_byte_for_byte(short_scenario):
    scenario = cs.load_scenario(short_scenario(4.0))
    trial, frames = drive_with_paper_stack(scenario, 5)
    assert len(frames) == 120
    assert trial.record_json == cs._core.run_trial_json(scenario, 5)
    assert json.loads(trial.record_json) == cs.run_trial(scenario, 5)


def test_the_numpy_depth_is_the_frames_depth_png_and_changing_it_changes_nothing(
        short_scenario, corridor_sim_exe, tmp_path):
    path = short_scenario(3.0)
    scenario = cs.load_scenario(path)
    _, frames = drive_with_paper_stack(scenario, 1)
    out = tmp_path / "frame"
    result = run_cli(corridor_sim_exe, "frames", path, "--seed", "1", "--at", "1.5",
                     "--out", str(out))
    assert result.returncode == 0, result.stderr
    stats = dict(line.split(" ", 1) for line in (out / "stats.txt").read_text().splitlines()
                 if " " in line)
    stamp = float(stats["last_frame_stamp_s"])
    frame = [f for f in frames if f.delivered and abs(f.stamp_s - stamp) < 1e-4]  # printed to 6 digits
    assert len(frame) == 1
    frame = frame[0]
    assert frame.depth.dtype == np.float32 and frame.depth.shape == (240, 320)
    assert np.isnan(frame.depth).any() and np.isfinite(frame.depth).any()
    png = np.asarray(Image.open(out / "depth.png"), dtype=np.int64)
    depth = frame.depth.astype(np.float64)
    samples = np.where(np.isfinite(depth), np.floor(depth * 1000.0 + 0.5), 0).astype(np.int64)
    np.testing.assert_array_equal(samples, png)
    # A controller that writes into its frames drives as one that does not.
    straight = cs.run_trial(scenario, 1, controller=_controllers().Straight())
    mutating = cs.run_trial(scenario, 1, controller=_controllers().MutatesDepth())
    assert straight == mutating


def _controllers():
    import importlib.util
    spec = importlib.util.spec_from_file_location("controllers", os.path.join(HERE,
                                                                             "controllers.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_study_of_two_controllers_is_the_same_whole_sharded_and_on_two_processes(
        study_file, corridor_sim_exe, tmp_path):
    wall_follower = os.path.join(ROOT, "examples", "python", "wall_follower.py")
    study = study_file([
        "{name: paper}",
        "{name: wall_follower, controller: {python: " + wall_follower +
        ", class: WallFollower}, baseline: paper}"], trials=3, seconds=4.0)
    whole, shards, two = tmp_path / "whole", tmp_path / "shards", tmp_path / "two"
    assert run_cli(corridor_sim_exe, "study", study, "--out", str(whole), "--threads", "1") \
        .returncode == 0
    result = run_cli(corridor_sim_exe, "study", study, "--out", str(two), "--threads", "2")
    assert result.returncode == 0, result.stderr
    for k in (0, 1):
        result = run_cli(corridor_sim_exe, "study", study, "--out", str(tmp_path / f"s{k}"),
                         "--shard", f"{k}/2", "--threads", "2")
        assert result.returncode == 0, result.stderr
    result = run_cli(corridor_sim_exe, "merge", str(tmp_path / "s0"), str(tmp_path / "s1"),
                     "--out", str(shards))
    assert result.returncode == 0, result.stderr
    for name in ("trials.jsonl", "summary.csv", "report.md"):
        expected = (whole / name).read_bytes()
        assert (two / name).read_bytes() == expected, name
        assert (shards / name).read_bytes() == expected, name
    report = (whole / "report.md").read_text()
    assert "## Against the baseline" in report
    assert "| wall_follower |" in report.split("## Against the baseline")[1]
    # The same study from Python, on one thread and on two processes, gives those records.
    records = [json.loads(line) for line in (whole / "trials.jsonl").read_text().splitlines()]
    for threads in (1, 2):
        frame = cs.run_study(study, threads=threads)
        assert frame.to_dict("records") == records
    trials, summary = cs.read_study(str(whole))
    assert isinstance(trials, pandas.DataFrame) and len(trials) == 6
    assert list(summary["condition"]) == ["paper", "wall_follower"]
    assert trials["seed"].dtype == np.uint64


def test_a_python_object_drives_a_study_condition_on_two_processes(study_file):
    study = study_file(["{name: paper}", "{name: mine}"], trials=2, seconds=2.0)
    seen = []
    frame = cs.run_study(study, threads=2, controllers={"mine": _controllers().Straight},
                         progress=lambda record, seconds: seen.append(record["condition"]))
    assert sorted(seen) == ["mine", "mine", "paper", "paper"]
    mine = frame[frame["condition"] == "mine"]
    assert (mine["path_length_m"] > 0.2).all()
    assert frame.equals(cs.run_study(study, threads=1, controllers={"mine": _controllers().Straight}))


def test_each_bad_controller_ends_its_trial_and_the_study_finishes(
        study_file, corridor_sim_exe, tmp_path):
    cases = {"raises": ("Raises", "KeyError: 'no such wall'"),
             "nan": ("ReturnsNaN", "the command is not finite: v = nan"),
             "text": ("ReturnsText", "command() returned str; expected (v_mps, w_radps) or None"),
             "slow": ("Sleeps", "over its budget of 0.200000 s")}
    study = study_file(["{name: good}"] + [
        f"{{name: {name}, controller: {controller(cls, budget=0.2)}}}"
        for name, (cls, _) in cases.items()], trials=1, seconds=2.0)
    out = tmp_path / "bad"
    result = run_cli(corridor_sim_exe, "study", study, "--out", str(out), "--threads", "2")
    assert result.returncode == 0, result.stderr
    records = {r["condition"]: r for r in map(json.loads, (out / "trials.jsonl").open())}
    assert records["good"]["outcome"] == "timeout"
    for name, (_, message) in cases.items():
        assert records[name]["outcome"] == "controller_error", name
        assert message in records[name]["controller_error"], records[name]["controller_error"]
    assert "controller_error" in (out / "report.md").read_text()


@pytest.mark.parametrize("mapping, line", [
    ("{python: nowhere.py, class: A}", "controller.python: no such file"),
    ("{python: " + os.path.join(HERE, "controllers.py") + ", class: Missing}",
     "controllers.py has no class Missing"),
    ("{python: " + os.path.join(HERE, "controllers.py") + ", class: Straight, "
     "params: {speed_mps: -1}}", "ValueError: speed_mps must be positive"),
    ("{python: " + os.path.join(HERE, "controllers.py") + ", class: Straight, "
     "params: {speeed: 1}}", "TypeError: Straight.__init__() got an unexpected keyword argument"),
    ("{python: " + os.path.join(HERE, "syntax_error.py") + ", class: Broken}", "SyntaxError"),
])
def test_a_bad_controller_key_is_one_line_at_its_place_before_any_trial(
        study_file, corridor_sim_exe, tmp_path, mapping, line):
    study = study_file(["{name: a}", "{name: b, controller: " + mapping + "}"])
    out = tmp_path / "never"
    result = run_cli(corridor_sim_exe, "study", study, "--out", str(out))
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert f"{study}:7:" in lines[0] and line in lines[0], lines[0]
    assert not out.exists()


def test_the_environment_rewards_progress_and_ends_as_gymnasium_says(short_scenario):
    scenario = cs.load_scenario(short_scenario(2.0))
    env = cs.CorridorEnv(scenario, seed=3)
    observation, info = env.reset()
    start_x = info["true_pose"][0]
    assert observation.depth is not None and "outcome" not in info
    total, steps = 0.0, 0
    while True:
        observation, reward, terminated, truncated, info = env.step((0.3, 0.0))
        total += reward
        steps += 1
        if terminated or truncated:
            break
    assert truncated and not terminated and info["outcome"] == "timeout"
    assert steps == 60
    assert total == pytest.approx(info["true_pose"][0] - start_x)
    assert total > 0.2
    with pytest.raises(RuntimeError):
        env.step((0.0, 0.0))
    # A new episode with the same seed is the same episode; without one, the next seed's.
    first, info = env.reset(seed=3)
    assert info["seed"] == 3
    assert env.reset(seed=3)[0].depth.tobytes() == first.depth.tobytes()
    second, info = env.reset()
    assert info["seed"] == 4 and second.depth.tobytes() != first.depth.tobytes()


def test_bad_inputs_are_python_errors(tmp_path):
    with pytest.raises(cs.SpecError, match="cannot read: No such file"):
        cs.load_scenario(str(tmp_path / "missing.yaml"))
    scenario = cs.load_scenario(os.path.join(ROOT, "scenarios", "paper_trial.yaml"))
    with pytest.raises(ValueError, match="object has no method reset"):
        cs.run_trial(scenario, 1, controller=object())
    with pytest.raises(FileNotFoundError, match="trials.jsonl"):
        cs.read_study(str(tmp_path))
    study = os.path.join(ROOT, "scenarios", "table1.yaml")
    with pytest.raises(KeyError, match="no condition 'dusk'"):
        cs.run_study(study, controllers={"dusk": object})


def test_a_scenario_file_naming_a_python_controller_runs_with_corridor_sim_run(
        short_scenario, corridor_sim_exe):
    path = short_scenario(2.0, extra="controller: " + controller("Straight", {"speed_mps": 0.2})
                          + "\n")
    result = run_cli(corridor_sim_exe, "run", path, "--seed", "4", "--json")
    assert result.returncode == 1, result.stderr  # a timeout: the trial failed, as a result
    record = json.loads(result.stdout)
    assert record["outcome"] == "timeout"
    assert record == cs.run_trial(cs.load_scenario(path), 4)
    # The same scenario from Python, with the controller object given instead, is the same trial.
    assert record == cs.run_trial(cs.load_scenario(path), 4,
                                  controller=_controllers().Straight(speed_mps=0.2))
