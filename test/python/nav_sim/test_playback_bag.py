"""Playback bags: the window writer (nav_sim.playback_bag) and the bags committed under test/bags/."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from nav_sim.batch import Job
from nav_sim.planners.registry import make_planner
from nav_sim.playback_bag import plan_at, replay, run_for_playback, write_playback_bag

REPO = Path(__file__).resolve().parents[3]
BAGS = REPO / "test" / "bags"
TOPICS = {"/scan", "/odom", "/tf", "/tf_static", "/map", "/nav_sim_bridge/plan", "/nav_sim_bridge/local_costmap"}


@pytest.fixture(scope="module")
def short_run():
    return run_for_playback(Job("C3", "pure_pursuit", 0, {}, {"time_limit": 3.0}))


def read(path: Path) -> dict[str, list[tuple[int, object]]]:
    from rosbags.rosbag1 import Reader

    from nav_sim.bag_export import typestore

    store = typestore()
    out: dict[str, list[tuple[int, object]]] = {}
    with Reader(path) as reader:
        for conn, t, raw in reader.messages():
            out.setdefault(conn.topic, []).append((t, store.deserialize_ros1(raw, conn.msgtype)))
    return out


def test_window_holds_the_streams_in_the_window_only(short_run, tmp_path: Path) -> None:
    result, sim = short_run
    path = tmp_path / "w.bag"
    counts = write_playback_bag(result, sim, path, 1.0, 2.0, odom_every=2, time_offset=500.0)
    data = read(path)
    assert set(data) == TOPICS
    assert counts == {topic: len(msgs) for topic, msgs in data.items()}
    for topic, msgs in data.items():
        times = [t / 1e9 for t, _ in msgs]
        assert 501.0 - 1e-6 <= min(times) and max(times) <= 502.0 + 1e-6, topic
    assert counts["/scan"] == 11  # 10 Hz, both ends included
    assert counts["/nav_sim_bridge/local_costmap"] == 6  # 5 Hz
    assert counts["/odom"] == counts["/tf"] == 26  # 50 Hz, every second step
    plan = data["/nav_sim_bridge/plan"][0][1]
    assert len(plan.poses) == len(plan_at(sim, 1.0))
    grid = data["/nav_sim_bridge/local_costmap"][0][1]
    costs = np.asarray(grid.data, dtype=np.int8).view(np.uint8).reshape(grid.info.height, grid.info.width)
    k = next(i for i, (t, _) in enumerate(sim.costmaps) if t >= 1.0 - 1e-9)
    assert np.array_equal(costs, sim.costmaps[k][1].costs)


def test_compression_shrinks_the_bag(short_run, tmp_path: Path) -> None:
    result, sim = short_run
    sizes = {c: (tmp_path / f"{c}.bag") for c in ("none", "bz2", "lz4")}
    for c, p in sizes.items():
        write_playback_bag(result, sim, p, 0.0, 3.0, compression=c)
    assert sizes["bz2"].stat().st_size < 0.5 * sizes["none"].stat().st_size
    assert sizes["lz4"].stat().st_size < sizes["none"].stat().st_size
    assert set(read(sizes["lz4"])) == TOPICS


@pytest.mark.parametrize(("start", "end", "kwargs", "message"), [
    (2.0, 1.0, {}, "empty or negative"),
    (5.0, 6.0, {}, "after the run ended"),
    (0.0, 1.0, {"odom_every": 0}, "odom_every"),
    (0.0, 1.0, {"compression": "zip"}, "compression"),
])
def test_bad_windows_are_refused_by_name(short_run, tmp_path: Path, start, end, kwargs, message) -> None:
    result, sim = short_run
    with pytest.raises(ValueError, match=message):
        write_playback_bag(result, sim, tmp_path / "x.bag", start, end, **kwargs)


def test_replay_open_loop_gives_the_recorded_commands(short_run) -> None:
    result, sim = short_run
    outputs = replay(make_planner("pure_pursuit", {}), sim.inputs)
    recorded = result.trace.cycles[:, 6:8]
    assert len(outputs) == len(recorded)
    assert np.allclose([[o.v, o.w] for o in outputs], recorded)


@pytest.mark.parametrize("name", ["c2_obstacle", "c3_pedestrian", "barn_world", "c3_move_base"])
def test_committed_bags_are_small_and_match_their_json(name: str) -> None:
    bag, meta_path = BAGS / f"{name}.bag", BAGS / f"{name}.json"
    assert bag.is_file() and meta_path.is_file(), f"re-record with tools/record_test_bags.py --only {name}"
    meta = json.loads(meta_path.read_text())
    assert bag.stat().st_size <= 2_000_000
    assert meta["bytes"] == bag.stat().st_size, "the JSON belongs to another recording of the bag"
    data = read(bag)
    assert set(data) == TOPICS
    assert {topic: len(msgs) for topic, msgs in data.items()} == meta["messages"]
    start, end = meta["window"]
    assert start <= meta["obstacle_on_plan"] < meta["reference_first_sac"] < meta["reference_back_to_dwa"] <= end
