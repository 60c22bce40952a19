"""Metric formulas, aggregates and the written tables."""

import json
import math

import numpy as np
import pytest

from nav_sim.metrics import (
    aggregate,
    mean_std,
    mode_fractions,
    path_length,
    run_metrics,
    smoothness,
)
from nav_sim.report import markdown_table, write_summary
from nav_sim.simulation import RunResult, RunTrace


def test_path_length_and_smoothness_formulas():
    assert path_length(np.array([[0, 0], [3, 4], [3, 5]])) == pytest.approx(6.0)
    t = np.array([0.0, 0.2, 0.4, 0.6])
    v = np.array([0.0, 0.1, 0.3, 0.3])
    w = np.array([0.0, -0.2, 0.2, 0.2])
    s = smoothness(t, v, w)
    # dv/dt = 0.5, 1.0, 0.0 -> mean 0.5; dw/dt = -1, 2, 0 -> mean |.| 1.0
    assert s["accel_v"] == pytest.approx(0.5)
    assert s["accel_w"] == pytest.approx(1.0)
    # jerk = (1.0 - 0.5) / 0.2, (0.0 - 1.0) / 0.2 -> mean |.| = (2.5 + 5) / 2
    assert s["jerk"] == pytest.approx(3.75)
    with pytest.raises(ValueError, match="increasing"):
        smoothness(np.array([0.0, 0.0]), v[:2], w[:2])


def test_mode_fractions_and_mean_std():
    assert mode_fractions(["dwa", "sac", "dwa", "dwa"]) == {"dwa": 0.75, "sac": 0.25}
    mean, std = mean_std([1.0, 2.0, 3.0, math.nan])
    assert mean == pytest.approx(2.0) and std == pytest.approx(1.0)
    assert mean_std([4.0]) == (4.0, 0.0)


def fake_result(outcome, seed, distance_scale=1.0, modes=("pure_pursuit",)):
    states = np.array([[0.0, 0, 0, 0, 0, 0], [1.0, 3 * distance_scale, 4 * distance_scale, 0, 0.5, 0]])
    cycles = np.array([[0.0, 0, 0, 0, 0, 0, 0.5, 0], [0.2, 0, 0, 0, 0.1, 0, 0.5, 0]])
    trace = RunTrace(states, cycles, list(modes) * 2, np.array([1.0, 3.0]), [{}, {}], np.zeros((0, 2)), np.zeros((0, 4)), np.zeros((2, 3)))
    collision = {"t": 1.0, "x": 0, "y": 0, "contact_x": 1.0, "contact_y": 2.0, "kind": "cell"} if outcome == "collision" else None
    return RunResult("C9", "pp", seed, outcome, 10.0, collision=collision, min_clearance=0.3, trace=trace)


def test_run_metrics_and_aggregates():
    m = run_metrics(fake_result("success", 0))
    assert m["distance"] == pytest.approx(5.0) and m["speed"] == pytest.approx(0.5)
    assert m["accel_v"] == pytest.approx(0.5) and m["compute_ms_mean"] == pytest.approx(2.0)
    rows = [run_metrics(fake_result("success", 0)), run_metrics(fake_result("collision", 1, 2.0))]
    rows.append(run_metrics(RunResult("C9", "pp", 2, "failure", 0.0, message="boom")))
    agg = aggregate(rows)["C9"]["pp"]
    assert agg["runs"] == 3 and agg["failures"] == 1
    assert agg["distance"]["mean"] == pytest.approx(7.5)
    assert agg["distance"]["std"] == pytest.approx(math.sqrt(12.5))
    assert agg["collision_pct"] == pytest.approx(100 / 3)
    assert agg["success_pct"] == pytest.approx(100 / 3)
    assert agg["modes"] == {"pure_pursuit": 1.0}


def test_tables_in_the_paper_layout(tmp_path):
    rows = [run_metrics(fake_result("success", 0)), run_metrics(fake_result("collision", 1))]
    agg = aggregate(rows)
    md = markdown_table(agg)
    lines = md.splitlines()
    assert lines[0] == "| | C9 pp |"
    assert [line.split("|")[1].strip() for line in lines[2:6]] == ["Time (s)", "Distance (m)", "Speed (m/s)", "Collision (%)"]
    assert "| Collision (%) | 50% |" in md
    paths = write_summary(agg, rows, tmp_path)
    doc = json.loads(paths["json"].read_text())
    assert doc["aggregates"]["C9"]["pp"]["collision_pct"] == 50.0
    assert len(doc["runs"]) == 2
    csv_lines = paths["csv"].read_text().splitlines()
    assert csv_lines[0] == "metric,C9/pp mean,C9/pp std"
    assert csv_lines[1].startswith("Time (s),10.0,0.0")
    assert len(paths["runs"].read_text().splitlines()) == 3
