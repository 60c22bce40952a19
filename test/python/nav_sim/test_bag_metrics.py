"""Metrics from bags (rosbags, no ROS): bags written from in-process runs give the in-process
metrics (time, distance and collision identical; speed and clearance within 2 %), and bad bags
give errors or warnings that name the topic and the time."""

import json

import pytest

from nav_sim.bag_export import BagTopics, run_recorded, write_run_bag
from nav_sim.bag_metrics import BagError, BagOptions, analyse_bag, main
from nav_sim.batch import Job
from nav_sim.metrics import run_metrics

SWITCHING = "nav_sim_test_support.planners:ModeSwitchingPlanner"

JOBS = {
    "c1_success": Job("C1", "pure_pursuit", 0),
    "c2_static_obstacle": Job("C2", "dwa", 1, {}, {"time_limit": 25.0}),
    "c3_modes": Job("C3", SWITCHING, 1, {"near": 3.0}, {"time_limit": 12.0}),
    "c3_waits_at_the_person": Job("C3", "dwa", 0, {}, {"time_limit": 40.0}),
    "c4_person_passes": Job("C4", "pure_pursuit", 0),
    "c4_collision": Job("C4", "pure_pursuit", 1),
}


@pytest.fixture(scope="module")
def recorded():
    return {name: run_recorded(job) for name, job in JOBS.items()}


@pytest.fixture(scope="module")
def bags(recorded, tmp_path_factory):
    folder = tmp_path_factory.mktemp("bags")
    return {name: write_run_bag(result, sim, folder / f"{name}.bag") for name, (result, sim) in recorded.items()}


@pytest.mark.parametrize("name", sorted(JOBS))
def test_bag_metrics_equal_the_in_process_ones(name, recorded, bags):
    result, _ = recorded[name]
    run = analyse_bag(bags[name])
    ours, theirs = run_metrics(result), run_metrics(run.result)
    assert run.result.outcome == result.outcome
    assert theirs["collision"] == ours["collision"]
    assert theirs["time"] == pytest.approx(ours["time"], abs=1e-6)  # the bag's clock has 1 ns steps
    assert theirs["distance"] == pytest.approx(ours["distance"], rel=1e-12)
    assert theirs["speed"] == pytest.approx(ours["speed"], rel=0.02)
    # Within 2 %, or within the LiDAR's range noise (0.01 m) where a person, seen only through the scan,
    # sets the minimum (C3 seed 0 with move_base's loop timing: 0.4308 m from the bag, 0.4400 m exact).
    lidar_noise = 0.01
    assert theirs["min_clearance"] == pytest.approx(ours["min_clearance"], rel=0.02, abs=lidar_noise)
    for key in ("accel_v", "accel_w", "jerk"):
        assert theirs[key] == pytest.approx(ours[key], rel=1e-6)
    assert theirs["modes"] == pytest.approx(ours["modes"])
    assert run.warnings == []


def test_the_switching_run_has_both_modes(recorded):
    result, _ = recorded["c3_modes"]
    assert set(run_metrics(result)["modes"]) == {"dwa", "sac"}


def test_without_an_outcome_topic_the_outcome_is_inferred(recorded, tmp_path):
    result, sim = recorded["c1_success"]
    bag = write_run_bag(result, sim, tmp_path / "no_outcome.bag", keep=lambda topic, t: topic != "/nav_sim_bridge/outcome")
    run = analyse_bag(bag)
    assert run.result.outcome == "success"
    assert run.result.time == pytest.approx(result.time, abs=1e-6)
    assert any("no outcome message" in w and "/nav_sim_bridge/outcome" in w for w in run.warnings)


def test_a_bag_without_odometry_is_an_error_naming_the_topic(recorded, tmp_path):
    result, sim = recorded["c1_success"]
    bag = write_run_bag(result, sim, tmp_path / "no_odom.bag", keep=lambda topic, t: topic != "/odom")
    with pytest.raises(BagError, match="no messages on /odom .*topics in the bag: .*/scan"):
        analyse_bag(bag)
    renamed = BagOptions(topics={**BagOptions().topics, "odom": "/robot/odom"})
    with pytest.raises(BagError, match="/robot/odom"):
        analyse_bag(bags_path := write_run_bag(result, sim, tmp_path / "plain.bag"), renamed)
    assert analyse_bag(bags_path).result.outcome == "success"


def test_a_gap_in_odometry_is_a_warning_naming_topic_and_time(recorded, tmp_path):
    result, sim = recorded["c1_success"]
    bag = write_run_bag(result, sim, tmp_path / "gap.bag", keep=lambda topic, t: not (topic == "/odom" and 3.0 < t < 4.0))
    run = analyse_bag(bag)
    (warning,) = [w for w in run.warnings if "gap" in w]
    assert warning.startswith("/odom: gap of 1.0") and "from t=3.000 s to t=4.000 s" in warning
    with pytest.raises(BagError, match="/odom: gap of 1.0"):
        analyse_bag(bag, BagOptions(strict=True))


def test_odometry_in_another_frame_is_an_error_naming_frame_and_time(recorded, tmp_path):
    result, sim = recorded["c1_success"]
    bag = write_run_bag(result, sim, tmp_path / "frame.bag", topics=BagTopics(odom_frame="world"))
    with pytest.raises(BagError, match=r"/odom: frame 'world' at t=.* expected 'odom'"):
        analyse_bag(bag)
    run = analyse_bag(bag, BagOptions(odom_frame="world"))
    assert run.result.outcome == "success"


def test_a_plan_frame_without_transform_is_an_error(recorded, tmp_path):
    result, sim = recorded["c1_success"]
    bag = write_run_bag(result, sim, tmp_path / "no_tf.bag", keep=lambda topic, t: topic != "/tf_static")
    with pytest.raises(BagError, match="/move_base/NavfnROS/plan: frame 'map' .* no transform to the odometry frame 'odom'"):
        analyse_bag(bag)


def test_command_line_writes_tables_and_figures(bags, tmp_path, capsys):
    out = tmp_path / "out"
    assert main([str(bags["c3_modes"]), "--out", str(out), "--scenario", "C3", "--planner", "switching"]) == 0
    doc = json.loads((out / "summary.json").read_text())
    assert doc["aggregates"]["C3"]["switching"]["runs"] == 1
    for name in ("summary.md", "summary.csv", "runs.csv", "C3_trajectories.png", "C3_timeseries.png"):
        assert (out / name).stat().st_size > 0
    assert "| Time (s) |" in capsys.readouterr().out
    assert main([str(tmp_path / "missing.bag"), "--out", str(out)]) == 2
    assert "no such bag file" in capsys.readouterr().err


def test_export_bag_command_writes_a_bag_the_analysis_reads(tmp_path, capsys):
    from nav_sim.cli import main as nav_sim_main

    bag = tmp_path / "c4.bag"
    assert nav_sim_main(["export-bag", "--scenario", "C4", "--planner", "pure_pursuit", "--seed", "0", "--out", str(bag)]) == 0
    assert "C4 pure_pursuit seed 0: success" in capsys.readouterr().out
    assert analyse_bag(bag).result.outcome == "success"


def test_commands_recorded_at_the_time_of_the_one_before_count_once(tmp_path):
    """A recorder whose clock lags stamps an unstamped /cmd_vel with the previous one's time."""
    from nav_sim.bag_metrics import analyse, read_bag

    result, sim = run_recorded(Job("C1", "pure_pursuit", 0, {}, {"time_limit": 3.0}))
    bag = write_run_bag(result, sim, tmp_path / "lagging_recorder.bag")
    options = BagOptions()
    cycles = len(analyse(read_bag(bag, options), options).result.trace.cycles)
    data = read_bag(bag, options)
    data["cmd_vel"][5].t = data["cmd_vel"][4].t
    run = analyse(data, options)
    assert len(run.result.trace.cycles) == cycles - 1
    assert any("/cmd_vel: 1 commands recorded at the same time as the one before" in w for w in run.warnings), run.warnings
    assert run_metrics(run.result)["time"] == pytest.approx(result.time)


@pytest.mark.parametrize("name", ["c4_collision", "c1_success"])
def test_the_end_is_the_bridges_reported_time_when_the_outcome_was_recorded_late(name, recorded, tmp_path):
    """The outcome message has no stamp: a recorder whose clock ran a physics step ahead records it late.
    The bridge's ~result (JSON, time rounded to 0.1 ms) carries the end itself, and the run's time and
    distance are taken up to it."""
    from types import SimpleNamespace

    from nav_sim.bag_metrics import _Stamped, analyse, read_bag

    result, sim = recorded[name]
    options = BagOptions()
    data = read_bag(write_run_bag(result, sim, tmp_path / "late_outcome.bag"), options)
    data["outcome"][0].t += 0.02
    for item in data["odom"]:
        item.t += 2e-9  # ROS stamps are whole nanoseconds, truncated from the simulated time
    late = run_metrics(analyse(data, options).result)
    assert late["time"] == pytest.approx(result.time + 0.02, abs=1e-6)  # without ~result: one step late
    report = json.dumps({"outcome": result.outcome, "time": round(result.time, 4), "distance": 4.0})
    data["result"] = [_Stamped(data["outcome"][0].t, SimpleNamespace(data=report))]
    run = analyse(data, options)
    ours, theirs = run_metrics(result), run_metrics(run.result)
    assert run.result.outcome == result.outcome
    assert theirs["time"] == pytest.approx(ours["time"], abs=1e-6)
    assert theirs["distance"] == pytest.approx(ours["distance"], rel=1e-12)
    assert len(run.result.trace.cycles) == len(result.trace.cycles)
    data["result"] = [_Stamped(data["outcome"][0].t, SimpleNamespace(data="not json"))]
    assert run_metrics(analyse(data, options).result)["time"] == pytest.approx(result.time + 0.02, abs=1e-6)
