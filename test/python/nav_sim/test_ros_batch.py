"""The ROS batch's bookkeeping, without ROS: a run that hangs past its limit, one that cannot be
made and one whose bag is unreadable are failed runs with their reasons, the batch goes on, and
the tables keep the order of the runs whatever order parallel runs finish in."""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path

import pytest

from nav_sim import ros_batch
from nav_sim.bag_export import run_recorded, write_run_bag
from nav_sim.batch import Job
from nav_sim.ros_batch import RosScenarioRun, run_batch

LIMIT = 4.0


@pytest.fixture(scope="module")
def recorded():
    return run_recorded(Job("C4", "dwa", 1, {}, {"time_limit": LIMIT}))


def test_failed_runs_are_recorded_with_their_reason_and_the_batch_goes_on(recorded, tmp_path, monkeypatch):
    runs = [RosScenarioRun("C4", "dwa", seed, time_limit=LIMIT) for seed in (1, 2, 3, 4)]
    finished: list[int] = []
    lock = threading.Lock()

    def fake_launch(run, bag, log_dir, wall_limit):
        if run.seed == 1:
            time.sleep(0.5)  # finishes after the others: the tables must still list it first
            write_run_bag(*recorded, bag)
            outcome = (True, "")
        elif run.seed == 2:
            outcome = (False, f"the ROS run did not end within {wall_limit:.0f} s of wall time (logs in {log_dir})")
        elif run.seed == 3:
            raise RuntimeError("rosmaster would not start")
        else:
            bag.parent.mkdir(parents=True, exist_ok=True)
            bag.write_bytes(b"not a bag")
            outcome = (True, "")
        with lock:
            finished.append(run.seed)
        return outcome

    monkeypatch.setattr(ros_batch, "launch_run", fake_launch)
    written = run_batch(runs, tmp_path, wall_limit=7.0, in_process=True, plots=False, progress=False, jobs=2)

    assert finished[-1] == 1
    rows = written["rows"]
    assert [r["seed"] for r in rows] == [1, 2, 3, 4]
    ok, hung, crashed, bad_bag = rows
    assert ok["outcome"] == recorded[0].outcome and ok["time"] == pytest.approx(recorded[0].time, abs=1e-6)
    assert hung["outcome"] == "failure" and "did not end within 7 s of wall time" in hung["message"]
    assert crashed["outcome"] == "failure" and "RuntimeError: rosmaster would not start" in crashed["message"]
    assert bad_bag["outcome"] == "failure" and "cannot read the bag" in bad_bag["message"]
    # Only the run that gave a bag is compared with its in-process twin.
    (comparison,) = written["comparisons"]
    assert comparison["seed"] == 1 and comparison["outcome_in_process"] == ok["outcome"]
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["jobs"] == 2 and summary["runs_done"] == summary["runs_planned"] == 4
    assert (tmp_path / "comparison.md").read_text().count("| C4 dwa seed") == 1


def test_jobs_must_be_positive(tmp_path):
    with pytest.raises(ValueError, match="jobs must be >= 1"):
        run_batch([RosScenarioRun("C4", "dwa", 0)], Path(tmp_path), 10.0, jobs=0)


def test_the_tables_are_rewritten_after_every_run(recorded, tmp_path, monkeypatch):
    runs = [RosScenarioRun("C4", "dwa", seed, time_limit=LIMIT) for seed in (1, 2)]
    seen: list[int] = []

    def fake_launch(run, bag, log_dir, wall_limit):
        if run.seed == 2:  # the tables of the first run appear while the second runs
            deadline = time.monotonic() + 120
            while time.monotonic() < deadline:
                try:
                    seen.append(json.loads((tmp_path / "summary.json").read_text())["runs_done"])
                    break
                except (OSError, ValueError):  # not written yet, or being written
                    time.sleep(0.1)
            return False, "not launched in this test"
        write_run_bag(*recorded, bag)
        return True, ""

    monkeypatch.setattr(ros_batch, "launch_run", fake_launch)
    run_batch(runs, tmp_path, wall_limit=7.0, in_process=True, plots=False, progress=False)
    assert seen == [1]
    assert json.loads((tmp_path / "summary.json").read_text())["runs_done"] == 2


def test_runs_start_seed_by_seed_and_resume_reuses_only_whole_runs(recorded, tmp_path, monkeypatch):
    result, sim = recorded
    runs = [RosScenarioRun(s, "dwa", seed, time_limit=LIMIT) for s in ("C3", "C4") for seed in (1, 2)]
    bags = tmp_path / "bags"
    bags.mkdir()
    write_run_bag(result, sim, bags / "C4_dwa_s1.bag")  # a whole run, from an earlier batch
    write_run_bag(result, sim, bags / "C3_dwa_s1.bag",  # cut off before the outcome
                  keep=lambda topic, t: topic != "/nav_sim_bridge/outcome")
    launched: list[str] = []

    def fake_launch(run, bag, log_dir, wall_limit):
        launched.append(run.name)
        return False, "not launched in this test"

    monkeypatch.setattr(ros_batch, "launch_run", fake_launch)
    written = run_batch(runs, tmp_path, wall_limit=7.0, plots=False, progress=False, resume=True)
    assert launched == ["C3_dwa_s1", "C3_dwa_s2", "C4_dwa_s2"]
    assert [r["outcome"] for r in written["rows"]] == ["failure", "failure", result.outcome, "failure"]

    launched.clear()
    run_batch(runs, tmp_path / "again", wall_limit=7.0, plots=False, progress=False)
    assert launched == ["C3_dwa_s1", "C4_dwa_s1", "C3_dwa_s2", "C4_dwa_s2"]


def test_hybrid_parameters_are_checked_by_the_core_and_refused_for_dwa():
    assert ros_batch.hybrid_params_of("hybrid", {}) == ()
    assert ros_batch.hybrid_params_of("sac", {"moving_guard_history": 0.6, "moving_guard": True}) == (
        ("moving_guard", True), ("moving_guard_history", 0.6))
    with pytest.raises(ValueError, match="not hybrid-core parameters: bogus, max_vel_x"):
        ros_batch.hybrid_params_of("hybrid", {"moving_guard": True, "bogus": 1, "max_vel_x": 0.5})
    with pytest.raises(ValueError, match="mode is given by the planner name"):
        ros_batch.hybrid_params_of("hybrid", {"mode": "dwa"})
    with pytest.raises(ValueError, match="planner 'dwa' takes no parameters"):
        ros_batch.hybrid_params_of("dwa", {"moving_guard": True})
    with pytest.raises(ValueError, match="guard_replacement"):
        ros_batch.hybrid_params_of("hybrid", {"guard_replacement": "no_such_choice"})
    with pytest.raises(ValueError, match="takes no hybrid parameters"):
        RosScenarioRun("C3", "dwa", 0, hybrid_params=(("moving_guard", True),))


def test_hybrid_parameters_reach_the_launch_as_a_yaml_file_and_the_in_process_planner(tmp_path, monkeypatch):
    import yaml

    run = RosScenarioRun("C3", "hybrid", 1, hybrid_params=(("moving_guard", True), ("moving_guard_history", 0.6)))
    plain = RosScenarioRun("C3", "hybrid", 1)
    assert plain.name == "C3_hybrid_s1" and run.name.startswith("C3_hybrid_s1_p") and run.name != plain.name
    cmd = ros_batch.launch_command(run, tmp_path / "b.bag", tmp_path)
    (arg,) = [a for a in cmd if a.startswith("hybrid_params:=")]
    assert yaml.safe_load(Path(arg.split(":=", 1)[1]).read_text()) == {"moving_guard": True, "moving_guard_history": 0.6}
    assert not any(a.startswith("hybrid_params:=") for a in ros_batch.launch_command(plain, tmp_path / "b.bag", tmp_path))

    from nav_sim.planners import registry

    given: list[dict] = []

    def fake_make_planner(spec, params=None):
        given.append(dict(params or {}))
        raise RuntimeError("stop here")

    monkeypatch.setattr(registry, "make_planner", fake_make_planner)
    for r in (run, plain):
        with pytest.raises(RuntimeError, match="stop here"):
            ros_batch.in_process_result(r)
    assert given[0]["moving_guard"] is True and given[0]["moving_guard_history"] == 0.6
    assert "moving_guard" not in given[1]


def test_lock_step_agreement_refuses_parameters_it_cannot_pass(tmp_path):
    from nav_sim.cli import main

    with pytest.raises(SystemExit, match="not hybrid-core parameters: max_vel_x"):
        main(["agree", "--lock-step", "--scenario", "C3", "--planner", "hybrid", "--planner-param", "max_vel_x=0.5",
              "--out", str(tmp_path)])
    with pytest.raises(SystemExit, match="planner 'dwa' takes no parameters"):
        main(["agree", "--lock-step", "--scenario", "C3", "--planner", "dwa", "--planner-param", "moving_guard=true",
              "--out", str(tmp_path)])
    with pytest.raises(SystemExit, match="not hybrid-core parameters: bogus"):
        ros_batch.main(["--scenario", "C3", "--planner", "sac", "--planner-param", "bogus=1", "--out", str(tmp_path)])
