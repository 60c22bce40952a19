"""A recorded ROS run (run_scenario.launch: the bridge in lock-step, local_planner_harness and
DWAPlannerROS) measured from its bag equals the in-process run of the same episode with the
controller's loop: time, distance and collision identical, speed and clearance within 2 %."""

from __future__ import annotations

import json
import math

import pytest

from nav_sim.bag_metrics import analyse_bag
from nav_sim.metrics import run_metrics
from nav_sim.ros_batch import (
    RosScenarioRun,
    bag_options,
    comparison_markdown,
    comparison_row,
    in_process_result,
    launch_run,
)

# C4 with DWA, the controller-only loop in-process: seed 1 is hit by the crossing pedestrian at
# 9.0 s, seed 0 reaches the goal at 18.7 s.
RUNS = {"collision": RosScenarioRun("C4", "dwa", 1), "success": RosScenarioRun("C4", "dwa", 0)}


@pytest.fixture(scope="module", params=sorted(RUNS))
def recorded(request, tmp_path_factory):
    run = RUNS[request.param]
    out = tmp_path_factory.mktemp(f"ros_bag_run_{request.param}")
    bag = out / f"{run.name}.bag"
    ended, detail = launch_run(run, bag, out / "logs", wall_limit=1500.0)
    assert ended, detail
    return request.param, run, bag, in_process_result(run)


def _bridge_result(bag):
    from rosbags.highlevel import AnyReader

    from nav_sim.bag_export import typestore

    with AnyReader([bag], default_typestore=typestore()) as reader:
        conns = [c for c in reader.connections if c.topic == "/nav_sim_bridge/result"]
        return [json.loads(reader.deserialize(raw, c.msgtype).data) for c, _, raw in reader.messages(connections=conns)]


def test_bag_metrics_equal_the_in_process_run(recorded):
    expected, run, bag, sim = recorded
    analysed = analyse_bag(bag, bag_options(run), name="C4", planner="dwa")
    bag_m, sim_m = run_metrics(analysed.result), run_metrics(sim)
    table = comparison_markdown([comparison_row(run, bag_m, sim_m)])
    print(table)
    assert sim_m["outcome"] == expected, f"the in-process run changed; pick another seed:\n{table}"
    assert bag_m["outcome"] == sim_m["outcome"], table
    # Identical: the same physics steps; time to the bag clock's nanosecond.
    assert bag_m["time"] == pytest.approx(sim_m["time"], abs=1e-6), table
    assert bag_m["distance"] == pytest.approx(sim_m["distance"], rel=1e-9, abs=1e-9), table
    assert (analysed.result.collision is None) == (sim.collision is None)
    if sim.collision is not None:
        assert analysed.result.collision["t"] == pytest.approx(sim.collision["t"], abs=1e-6)
        assert math.hypot(analysed.result.collision["x"] - sim.collision["x"],
                          analysed.result.collision["y"] - sim.collision["y"]) < 1e-9
    # Within 2 %: speed, and the clearance (the bag's from noisy scans, the simulator's exact).
    assert bag_m["speed"] == pytest.approx(sim_m["speed"], rel=0.02), table
    assert bag_m["min_clearance"] == pytest.approx(sim_m["min_clearance"], rel=0.02, abs=1e-9), table
    assert not any("gap" in w for w in analysed.warnings), analysed.warnings


def test_the_ros_run_drove_the_same_physics_steps(recorded):
    """Lock-step held: every period had its command, and every odometry sample is the in-process state."""
    _, run, bag, sim = recorded
    results = _bridge_result(bag)
    assert results and results[0]["missed_commands"] == 0, results
    states = analyse_bag(bag, bag_options(run)).result.trace.states
    expected = sim.trace.states
    assert states.shape == expected.shape
    assert abs(states[:, 0] - expected[:, 0]).max() < 1e-6
    assert abs(states[:, 1:3] - expected[:, 1:3]).max() < 1e-9


def test_run_description_is_checked():
    with pytest.raises(ValueError, match="planner must be one of"):
        RosScenarioRun("C4", "pure_pursuit", 0)
    with pytest.raises(ValueError, match="controller must be one of"):
        RosScenarioRun("C4", "dwa", 0, controller="nav2")
    assert bag_options(RosScenarioRun("C1", "hybrid", 0)).topics["mode"] == "/move_base/HybridPlannerROS/mode"
    assert bag_options(RUNS["success"]).topics["plan"] == "/nav_sim_bridge/plan"
