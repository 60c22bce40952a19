"""Per-run metrics and their aggregates.

Definitions (all from the recorded trace):

* time: simulated time when the run ended (goal reached, collision, timeout or failure), s.
* distance: length of the robot's path, summed over physics steps, m.
* speed: distance / time, m/s (0 for a zero-length run).
* min_clearance: smallest distance between the footprint and any obstacle cell or agent,
  checked every physics step, capped at the configured cap.
* accel_v, accel_w: mean |dv/dt| and |dw/dt| of the measured velocity between consecutive
  planner cycles (m/s^2, rad/s^2).
* jerk: mean |d^2 v / dt^2| of the measured linear velocity over planner cycles (m/s^3).
* mode fractions: share of planner cycles in which each mode drove.
* compute_ms_mean / compute_ms_max: planner wall time per cycle.
* plans, recoveries: global plans made and recovery behaviours run by the executive.
* wall_s / cpu_s: wall-clock and CPU time of the whole run (simulator and planner), s.
"""

from __future__ import annotations

import math
from collections import Counter
from typing import Any

import numpy as np

from nav_sim.simulation import RunResult

#: Executive events that are recovery behaviours.
RECOVERY_EVENTS = ("conservative_reset", "rotate_recovery", "aggressive_reset")

#: The paper's table rows, in order: (label, metric key, format).
PAPER_ROWS = (("Time", "time", "{:.2f}"), ("Distance", "distance", "{:.2f}"), ("Speed", "speed", "{:.2f}"))


def path_length(xy: np.ndarray) -> float:
    """Length (m) of a polyline given as (N, 2) points."""
    pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    if len(pts) < 2:
        return 0.0
    return float(np.hypot(*np.diff(pts, axis=0).T).sum())


def smoothness(t: np.ndarray, v: np.ndarray, w: np.ndarray) -> dict[str, float]:
    """Mean |dv/dt|, |dw/dt| and |d^2v/dt^2| of velocity samples at times ``t`` (nan if too few)."""
    t = np.asarray(t, dtype=np.float64)
    out = {"accel_v": math.nan, "accel_w": math.nan, "jerk": math.nan}
    if len(t) < 2:
        return out
    dt = np.diff(t)
    if np.any(dt <= 0):
        raise ValueError("smoothness needs strictly increasing sample times")
    av = np.diff(np.asarray(v, dtype=np.float64)) / dt
    aw = np.diff(np.asarray(w, dtype=np.float64)) / dt
    out["accel_v"] = float(np.mean(np.abs(av)))
    out["accel_w"] = float(np.mean(np.abs(aw)))
    if len(t) >= 3:
        mid = 0.5 * (t[2:] - t[:-2])
        out["jerk"] = float(np.mean(np.abs(np.diff(av) / mid)))
    return out


def mode_fractions(modes: list[str]) -> dict[str, float]:
    """Share of cycles per planner mode."""
    if not modes:
        return {}
    counts = Counter(modes)
    return {mode: counts[mode] / len(modes) for mode in sorted(counts)}


def run_metrics(result: RunResult) -> dict[str, Any]:
    """All metrics of one run as a flat dict (see the module doc for definitions)."""
    m: dict[str, Any] = {
        "scenario": result.scenario,
        "planner": result.planner,
        "seed": result.seed,
        "outcome": result.outcome,
        "success": result.outcome == "success",
        "collision": result.outcome == "collision",
        "timeout": result.outcome == "timeout",
        "aborted": result.outcome == "aborted",
        "failure": result.outcome == "failure",
        "message": result.message,
        "time": result.time,
        "min_clearance": result.min_clearance,
    }
    trace = result.trace
    if trace is not None and len(trace.states):
        m["distance"] = path_length(trace.states[:, 1:3])
    else:
        m["distance"] = 0.0
    m["speed"] = m["distance"] / result.time if result.time > 0 else 0.0
    if trace is not None and len(trace.cycles):
        m.update(smoothness(trace.cycles[:, 0], trace.cycles[:, 4], trace.cycles[:, 5]))
        m["compute_ms_mean"] = float(np.mean(trace.compute_ms))
        m["compute_ms_max"] = float(np.max(trace.compute_ms))
        m["modes"] = mode_fractions(trace.modes)
    else:
        m.update({"accel_v": math.nan, "accel_w": math.nan, "jerk": math.nan})
        m.update({"compute_ms_mean": math.nan, "compute_ms_max": math.nan, "modes": {}})
    events = trace.events if trace is not None else []
    m["plans"] = sum(1 for _t, what in events if what == "plan")
    m["recoveries"] = sum(1 for _t, what in events if what in RECOVERY_EVENTS)
    if result.collision:
        m["collision_t"] = result.collision["t"]
        m["collision_x"] = result.collision["contact_x"]
        m["collision_y"] = result.collision["contact_y"]
        m["collision_with"] = result.collision.get("agent", result.collision["kind"])
    for key in ("swapped", "world", "people", "optimal_time", "traversal_time", "score", "wall_s", "cpu_s"):
        if key in result.meta:
            m[key] = result.meta[key]
    return m


def mean_std(values: list[float]) -> tuple[float, float]:
    """Mean and sample standard deviation (ddof 1; 0 for one value; nan for none), ignoring nan."""
    arr = np.asarray([v for v in values if v is not None and not math.isnan(v)], dtype=np.float64)
    if len(arr) == 0:
        return math.nan, math.nan
    if len(arr) == 1:
        return float(arr[0]), 0.0
    return float(arr.mean()), float(arr.std(ddof=1))


AGGREGATED = (
    "time", "distance", "speed", "min_clearance", "accel_v", "accel_w", "jerk", "compute_ms_mean", "compute_ms_max",
)


def aggregate(rows: list[dict[str, Any]]) -> dict[str, dict[str, dict[str, Any]]]:
    """Aggregates per scenario and planner: {scenario: {planner: {metric: {mean, std} | value}}}.

    Continuous metrics are averaged over the runs that did not fail (collisions and timeouts
    included, as in the paper's table); rates are percentages of all runs.
    """
    out: dict[str, dict[str, dict[str, Any]]] = {}
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault((row["scenario"], row["planner"]), []).append(row)
    for (scenario, planner), group in groups.items():
        ran = [r for r in group if not r["failure"]]
        entry: dict[str, Any] = {"runs": len(group), "failures": len(group) - len(ran)}
        for key in AGGREGATED:
            mean, std = mean_std([r.get(key, math.nan) for r in ran])
            entry[key] = {"mean": mean, "std": std}
        for key in ("success", "collision", "timeout", "aborted"):
            entry[f"{key}_pct"] = 100.0 * sum(bool(r.get(key, False)) for r in group) / len(group)
        mode_totals: Counter[str] = Counter()
        for r in ran:
            for mode, frac in r.get("modes", {}).items():
                mode_totals[mode] += frac
        entry["modes"] = {mode: mode_totals[mode] / len(ran) for mode in sorted(mode_totals)} if ran else {}
        if any("score" in r for r in group):
            entry["score"] = {"mean": float(np.mean([r.get("score", 0.0) for r in group]))}
        out.setdefault(scenario, {})[planner] = entry
    return out
