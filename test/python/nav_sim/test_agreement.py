"""The agreement check: its criteria, and the harness side for real on one scenario."""

from __future__ import annotations

import math

import pytest

from nav_sim.agreement import AgreementCriteria, agreement_markdown, check, compare, recorded_ros_runs, summarize


def rows(outcomes, time=20.0, distance=8.0):
    return [{"outcome": o, "time": time, "distance": distance} for o in outcomes]


def test_summary_counts_outcomes_and_averages_runs_that_ended():
    s = summarize(rows(["success", "collision", "timeout", "error"]))
    assert s["runs"] == 4 and s["errors"] == 1
    assert s["success_pct"] == pytest.approx(100 / 3) and s["collision_pct"] == pytest.approx(100 / 3)
    assert math.isnan(summarize([])["time"])


def test_agreement_needs_success_within_ten_points_and_means_within_ten_percent():
    base = rows(["success"] * 9 + ["timeout"])
    assert compare(base, rows(["success"] * 8 + ["timeout"] * 2))["agree"]  # 90 vs 80 %: 10 points
    off = compare(base, rows(["success"] * 7 + ["timeout"] * 3))
    assert not off["agree"] and "success differs by -20 points" in off["reasons"]
    slow = compare(base, rows(["success"] * 9 + ["timeout"], time=22.5))
    assert not slow["agree"] and slow["time_rel"] == pytest.approx(0.125)
    assert compare(base, rows(["success"] * 9 + ["timeout"], distance=8.7))["agree"]
    assert not compare(base, rows(["success"] * 9 + ["error"]))["agree"]  # a ROS run without outcome
    strict = AgreementCriteria(success_points=0.0, relative=0.01)
    assert not compare(base, rows(["success"] * 8 + ["timeout"] * 2), strict)["agree"]


def test_the_table_names_both_sides_and_the_verdict():
    results = {"C3": compare(rows(["success"]), rows(["collision"]))}
    table = agreement_markdown(results, "harness", "dwa")
    assert "success in-process / harness" in table
    assert "| C3 | 1 | 100 % / 0 % |" in table and "no: success differs by -100 points" in table


def test_recorded_ros_runs_answer_by_scenario_and_seed_and_name_what_is_missing(tmp_path):
    import json

    doc = {"C4": {"runs_ros": [{"outcome": "success", "time": 19.0, "distance": 8.7, "seed": 3}]}}
    path = tmp_path / "agreement.json"
    path.write_text(json.dumps(doc))
    ros_run = recorded_ros_runs(path)
    assert ros_run("C4", 3)["time"] == 19.0
    with pytest.raises(ValueError, match="no ROS run of C4 seed 4"):
        ros_run("C4", 4)
    path.write_text(json.dumps({"C4": {"runs_ros": [{"outcome": "success"}]}}))
    with pytest.raises(ValueError, match="not an agreement.json"):
        recorded_ros_runs(path)


def test_check_gives_the_in_process_side_the_ros_paths_timing(monkeypatch):
    """The harness comparison runs in-process with the harness's timing unless told otherwise."""
    from nav_sim import agreement
    from nav_sim.loop_timing import LoopTiming

    seen = []

    def fake_run(scenario, seed, planner, executive, params, limit, timing):
        seen.append((executive, timing))
        return {"outcome": "success", "time": 1.0, "distance": 1.0, "recoveries": 0}

    monkeypatch.setattr(agreement, "in_process_run", fake_run)
    ros = lambda s, k: {"outcome": "success", "time": 1.0, "distance": 1.0}
    out = check(["C4"], [0, 1], "dwa", ros, executive="controller")
    assert out["C4"]["agree"] and [r["seed"] for r in out["C4"]["runs_ros"]] == [0, 1]
    check(["C4"], [0], "dwa", ros, executive="controller", timing=LoopTiming.ideal())
    assert seen[0] == ("controller", None) and seen[-1][1] == LoopTiming.ideal()


def test_in_process_run_defaults_to_the_timing_of_the_ros_path(monkeypatch):
    from nav_sim import agreement

    timings = []

    class Sim:
        def __init__(self, episode):
            timings.append(episode.timing)

        def run(self, planner):
            raise StopIteration

    monkeypatch.setattr(agreement, "Simulation", Sim)
    from nav_sim.loop_timing import LoopTiming

    for executive in ("controller", "move_base"):
        with pytest.raises(StopIteration):
            agreement.in_process_run("C4", 0, "pure_pursuit", executive)
    assert timings == [LoopTiming.of_ros_path("harness"), LoopTiming.of_ros_path("move_base")]


def test_harness_side_agrees_with_in_process_on_c4(tmp_path):
    """Bridge + local_planner_harness + our DWAPlannerROS against the in-process controller loop."""
    from nav_sim.ros_runs import RosRunConfig, run_ros

    config = RosRunConfig(path="harness", real_time_factor=2.0, log_dir=tmp_path)
    results = check(["C4"], [0], "dwa", lambda s, k: run_ros(s, k, config), executive="controller")
    r = results["C4"]
    assert r["runs_ros"][0]["outcome"] != "error", r["runs_ros"][0]
    assert r["agree"], r["reasons"]
    assert r["in_process"]["success_pct"] == 100.0
