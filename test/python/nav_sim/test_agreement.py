"""The agreement check: its criteria, and the harness side for real on one scenario."""

from __future__ import annotations

import math

import pytest

from nav_sim.agreement import (
    AgreementCriteria,
    agreement_markdown,
    agreement_row,
    check,
    compare,
    recorded_ros_runs,
    summarize,
)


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


def test_learned_plugins_get_the_hybrid_parameters_of_the_in_process_side_and_dwa_stays_flat():
    """sac/hybrid through ROS: the core's defaults, the simulator's sac_timeout, the mode; model for the service."""
    from nav_sim.planners.dwa_adapter import JACKAL_DIFF_DRIVE_PARAMS
    from nav_sim.planners.hybrid_adapter import SIMULATOR_HYBRID_DEFAULTS, load_hybrid_core
    from nav_sim.ros_runs import PLUGINS, SAC_SERVICE, RosRunConfig, plugin_parameters

    dwa, model = plugin_parameters(RosRunConfig(), {"max_vel_x": 0.4})
    assert dwa == {**JACKAL_DIFF_DRIVE_PARAMS, "max_vel_x": 0.4} and model == ""
    config = RosRunConfig(plugin=PLUGINS["sac"], planner="sac")
    params, model = plugin_parameters(config, {"max_vel_x": 0.4, "num_waypoints": 5, "model": "m.pt"})
    assert params["max_vel_x"] == 0.4 and "num_waypoints" not in params and "model" not in params
    hybrid = params["hybrid"]
    assert hybrid["mode"] == "sac" and hybrid["num_waypoints"] == 5 and hybrid["sac_service"] == SAC_SERVICE
    assert hybrid["sac_timeout"] == SIMULATOR_HYBRID_DEFAULTS["sac_timeout"]
    assert set(load_hybrid_core().default_parameters()) <= set(hybrid)
    assert model.endswith("m.pt") and model.startswith("/")
    with pytest.raises(ValueError, match="mode is given by the planner name"):
        plugin_parameters(RosRunConfig(plugin=PLUGINS["hybrid"], planner="hybrid"), {"mode": "dwa"})
    with pytest.raises(ValueError, match="planner must be 'sac' or 'hybrid'"):
        RosRunConfig(plugin=PLUGINS["hybrid"], planner="dwa")


def test_mode_summary_counts_the_cycles_of_the_run_only():
    from nav_sim.ros_runs import mode_summary

    modes = [(0.5, "dwa", "not_asked", False, 0.0), (1.0, "sac", "ok", False, 0.004), (1.2, "sac", "ok", False, 0.006),
             (1.4, "dwa", "late", True, 0.03), (1.6, "dwa", "not_asked", False, 0.0)]
    s = mode_summary(modes, offset=1.0)
    assert s["cycles"] == 4 and s["sac_share"] == 0.5 and s["fallbacks"] == 1
    assert s["sac_status"] == {"ok": 2, "late": 1, "not_asked": 1} and s["sac_latency_max"] == 0.03
    assert mode_summary([], 0.0) == {}


def test_the_table_shows_how_often_sac_drove_for_learned_planners():
    rows_a = [{"outcome": "success", "time": 20.0, "distance": 8.0, "sac_share": 0.25}]
    rows_b = [{"outcome": "success", "time": 20.0, "distance": 8.0, "sac_share": 0.75}]
    table = agreement_markdown({"C2": compare(rows_a, rows_b)}, "harness", "hybrid")
    assert "SAC drove" in table and "| 25 % / 75 % |" in table
    assert "SAC drove" not in agreement_markdown({"C2": compare(rows(["success"]), rows(["success"]))}, "harness", "dwa")


def test_sac_through_the_harness_runs_with_the_service_and_agrees_on_c4(tmp_path):
    """Bridge + SACPlanner service + local_planner_harness + HybridPlannerROS (mode sac) against in-process."""
    from nav_sim.ros_runs import PLUGINS, RosRunConfig, run_ros

    config = RosRunConfig(path="harness", plugin=PLUGINS["sac"], planner="sac", real_time_factor=2.0, log_dir=tmp_path)
    results = check(["C4"], [0], "sac", lambda s, k: run_ros(s, k, config), executive="controller")
    r = results["C4"]
    ros = r["runs_ros"][0]
    assert ros["outcome"] != "error", ros
    assert ros["sac_status"].get("ok", 0) >= 0.9 * ros["cycles"], ros  # the service answered (nothing late or missing)
    assert ros["fallbacks"] == 0 and ros["sac_share"] > 0.5, ros
    assert r["agree"], r["reasons"]


def test_identical_runs_need_the_same_outcome_time_and_distance_and_are_counted():
    from nav_sim.agreement import identical

    a = {"outcome": "success", "time": 18.72, "distance": 8.698}
    assert identical(a, dict(a)) and identical(a, {**a, "time": 18.72 + 5e-7})
    assert not identical(a, {**a, "time": 18.74}) and not identical(a, {**a, "distance": 8.7})
    assert not identical(a, {**a, "outcome": "timeout"})
    assert not identical({"outcome": "error"}, {"outcome": "error"})
    result = compare([a, {**a, "outcome": "collision"}], [dict(a), {**a, "outcome": "timeout"}])
    assert result["identical"] == 1
    table = agreement_markdown({"C4": result}, "harness lock-step", "dwa", with_identical=True)
    assert "identical |" in table and "| 1 of 2 |" in table
    assert "identical" not in agreement_markdown({"C4": result}, "harness", "dwa")


def test_lock_step_refuses_what_it_cannot_honour():
    from nav_sim.cli import main

    with pytest.raises(SystemExit, match="takes no --plugin"):
        main(["agree", "--lock-step", "--scenario", "C4", "--plugin", "x/Y", "--out", "unused"])
    with pytest.raises(SystemExit, match="takes no --ros move_base"):
        main(["agree", "--lock-step", "--ros", "move_base", "--scenario", "C4", "--out", "unused"])
    with pytest.raises(SystemExit, match="runs the planners dwa, sac, hybrid"):
        main(["agree", "--lock-step", "--scenario", "C4", "--planner", "pure_pursuit", "--out", "unused"])


@pytest.mark.parametrize("planner, scenario, seed, params", [
    ("dwa", "C4", 0, []),
    ("sac", "C4", 0, []),
    # The moving-obstacle guard stops and backs off for the pedestrian in this run (in-process: 6 % of the cycles).
    ("hybrid", "C3", 1, ["--planner-param", "moving_guard=true"]),
])
def test_lock_step_harness_runs_are_the_in_process_runs(tmp_path, planner, scenario, seed, params):
    """The lock-step bridge + local_planner_harness (+ the SACPlanner service for sac and hybrid) against the
    in-process controller loop with the lockstep timing: the same run, so the same outcome, time and distance,
    with hybrid-core parameters given to both sides."""
    import json

    from nav_sim.cli import main

    out = tmp_path / planner
    status = main(["agree", "--ros", "harness", "--lock-step", "--scenario", scenario, "--planner", planner,
                   "--seeds", "1", "--seed-offset", str(seed), *params, "--out", str(out), "--quiet"])
    r = json.loads((out / "agreement.json").read_text())[scenario]
    ros, local = r["runs_ros"][0], r["runs_in_process"][0]
    assert ros["outcome"] != "error", ros
    assert ros["outcome"] == local["outcome"], (local, ros)
    assert ros["time"] == pytest.approx(local["time"], abs=1e-6), (local, ros)
    assert ros["distance"] == pytest.approx(local["distance"], abs=1e-6), (local, ros)
    assert r["identical"] == 1 and r["agree"] and status == 0
    assert "| 1 of 1 |" in (out / "agreement.md").read_text()
    if params:  # the guard drove in the plugin as in-process (its mode topic, recorded in the bag; the bag's
        # cycle count can be a few short of the in-process one: a cycle's worth of share, 0.01, either way)
        assert ros["guard_share"] > 0 and ros["guard_share"] == pytest.approx(local["guard_share"], abs=0.01)


def test_the_table_shows_how_often_the_moving_obstacle_guard_drove_where_it_did():
    def row(modes):
        return {"outcome": "success", "time": 20.0, "distance": 8.0, "modes": modes}

    in_process = agreement_row(row({"dwa": 0.9, "moving_guard": 0.04, "moving_guard_back": 0.06}), "hybrid")
    ros = agreement_row(row({"dwa": 0.9, "moving_guard": 0.1}), "hybrid")
    assert in_process["guard_share"] == pytest.approx(0.1) and ros["guard_share"] == pytest.approx(0.1)
    table = agreement_markdown({"C3": compare([in_process], [ros])}, "harness lock-step", "hybrid")
    assert "guard drove" in table and "| 10.0 % / 10.0 % |" in table
    unguarded = agreement_row(row({"dwa": 1.0}), "hybrid")
    assert "guard drove" not in agreement_markdown({"C3": compare([unguarded], [unguarded])}, "harness", "hybrid")
