"""The agreement check: its criteria, and the harness side for real on one scenario."""

from __future__ import annotations

import math

import pytest

from nav_sim.agreement import AgreementCriteria, agreement_markdown, check, compare, summarize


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


def test_harness_side_agrees_with_in_process_on_c4(tmp_path):
    """Bridge + local_planner_harness + our DWAPlannerROS against the in-process controller loop."""
    from nav_sim.ros_runs import RosRunConfig, run_ros

    config = RosRunConfig(path="harness", real_time_factor=2.0, log_dir=tmp_path)
    results = check(["C4"], [0], "dwa", lambda s, k: run_ros(s, k, config), executive="controller")
    r = results["C4"]
    assert r["runs_ros"][0]["outcome"] != "error", r["runs_ros"][0]
    assert r["agree"], r["reasons"]
    assert r["in_process"]["success_pct"] == 100.0
