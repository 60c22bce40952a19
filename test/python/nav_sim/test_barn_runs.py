"""BARN: people walking through (seeded), the challenge's clock, and the barn command's tables on a few worlds."""

import csv

import numpy as np
import pytest

from nav_sim import barn
from nav_sim.cli import main


def test_people_are_seeded_and_walk_across_the_route_outside_the_field():
    a = barn.barn_people(7, seed=3, count=3)
    b = barn.barn_people(7, seed=3, count=3)
    c = barn.barn_people(7, seed=4, count=3)
    assert [p.waypoints.tolist() for p in a] == [p.waypoints.tolist() for p in b]
    assert [p.waypoints.tolist() for p in a] != [p.waypoints.tolist() for p in c]
    for p in a:
        y = p.waypoints[0, 1]
        assert any(lo <= y <= hi for lo, hi in barn.PEOPLE_BANDS)
        assert p.waypoints[0, 1] == p.waypoints[1, 1] and p.loop
        assert sorted(p.waypoints[:, 0]) == list(barn.PEOPLE_X)
    episode = barn.barn_episode(7, seed=3, people=2)
    assert len(episode.agents) == 2 and episode.meta["people"] == 2
    assert barn.barn_episode(7, seed=3).agents == []


def test_scenario_strings():
    assert barn.barn_scenario(12) == "barn:12"
    assert barn.parse_barn_scenario(barn.barn_scenario(12, 3)) == (12, 3)
    with pytest.raises(ValueError, match="people=<n>"):
        barn.parse_barn_scenario("barn:12:walkers=3")
    with pytest.raises(ValueError, match="0..299"):
        barn.parse_barn_scenario("barn:300")


def test_clock_starts_when_the_robot_has_moved_a_tenth_of_a_metre():
    t = np.arange(0.0, 10.0, 0.5)
    x = np.where(t < 2.0, 0.0, (t - 2.0) * 0.1)  # moves 0.1 m by t = 3
    states = np.column_stack([t, x, np.zeros_like(t)])
    assert barn.traversal_time(states, 9.5) == pytest.approx(6.5)
    assert barn.traversal_time(states[:4], 1.5) == 1.5  # never moved: the whole run


def test_barn_command_tables_per_world_and_variant(tmp_path):
    out = tmp_path / "barn"
    args = ["barn", "--planner", "pure_pursuit", "--planner-param", "max_v=1.0", "--worlds", "0,5", "--people", "2",
            "--with-static", "--out", str(out), "--quiet", "--workers", "2"]
    assert main(args) == 0
    with (out / "barn_worlds.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert sorted((r["variant"], r["world"]) for r in rows) == [("BARN", "0"), ("BARN", "5"), ("BARN+2p", "0"), ("BARN+2p", "5")]
    for r in rows:
        expected = barn.barn_score(r["outcome"] == "success", float(r["traversal_time"]), float(r["optimal_time"]))
        assert float(r["score"]) == pytest.approx(expected)
        assert float(r["traversal_time"]) <= float(r["time"])
    summary = (out / "barn_summary.md").read_text()
    assert "| BARN | pure_pursuit(max_v=1.0) | 2 |" in summary and "| BARN+2p | pure_pursuit(max_v=1.0) | 2 |" in summary
    with (out / "barn_summary.csv").open() as fh:
        table = {r["variant"]: r for r in csv.DictReader(fh)}
    scores = [float(r["score"]) for r in rows if r["variant"] == "BARN"]
    assert float(table["BARN"]["score_mean"]) == pytest.approx(np.mean(scores))
