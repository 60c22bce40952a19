"""Agreement check: in-process runs against the same runs through ROS.

For each scenario the same seeds run in-process (with the executive of the ROS side: move_base's
state machine against move_base, the controller-only loop against local_planner_harness) and
through ROS (:mod:`nav_sim.ros_runs`). They agree when the success rates differ by at most
``success_points`` percentage points and the mean times and distances by at most ``relative``
(a fraction of the in-process mean). Planner-generic: any nav_sim planner with a move_base
plugin of the same planner (:data:`nav_sim.ros_runs.PLUGINS`, or one given explicitly).
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from nav_sim.loop_timing import LoopTiming
from nav_sim.metrics import run_metrics
from nav_sim.planners.registry import make_planner
from nav_sim.scenario import load_scenario
from nav_sim.simulation import Simulation


@dataclass(frozen=True)
class AgreementCriteria:
    """When two sets of runs agree.

    Attributes:
        success_points: largest allowed difference of the success rates (percentage points).
        relative: largest allowed difference of the mean times and of the mean distances, as a
            fraction of the in-process mean.
    """

    success_points: float = 10.0
    relative: float = 0.10


def in_process_run(scenario: str, seed: int, planner: str, executive: str,
                   planner_params: dict[str, Any] | None = None, time_limit: float | None = None,
                   timing: LoopTiming | None = None) -> dict[str, Any]:
    """One in-process run with the given executive ("move_base" or "controller"): outcome, time, distance.

    ``timing`` defaults to the measured timing of the ROS path the executive stands for
    (move_base's, or local_planner_harness's with this planner's plugin for the controller executive).
    """
    episode = load_scenario(scenario).episode(seed)
    episode.move_base = dataclasses.replace(episode.move_base, executive=executive)
    if timing is None:
        timing = LoopTiming.of_ros_path("move_base" if executive == "move_base" else "harness",
                                        episode.config.planner_rate, planner)
    episode.timing = timing
    if time_limit is not None:
        episode.config = dataclasses.replace(episode.config, time_limit=time_limit)
    m = run_metrics(Simulation(episode).run(make_planner(planner, planner_params or {})))
    row = {"outcome": m["outcome"], "time": m["time"], "distance": m["distance"], "recoveries": m["recoveries"]}
    if planner in ("sac", "hybrid"):
        row["sac_share"] = float(m.get("modes", {}).get("sac", 0.0))
    return row


def summarize(rows: Sequence[dict[str, Any]]) -> dict[str, float]:
    """Runs, success rate (%) and mean time and distance of the runs that produced an outcome (and
    the mean share of cycles SAC drove, where the rows have it: NaN otherwise)."""
    ran = [r for r in rows if r.get("outcome") not in ("error", "failure")]
    out = {"runs": float(len(rows)), "errors": float(len(rows) - len(ran))}
    out["success_pct"] = 100.0 * sum(r["outcome"] == "success" for r in ran) / len(ran) if ran else math.nan
    for key in ("time", "distance"):
        out[key] = float(np.mean([r[key] for r in ran])) if ran else math.nan
    for outcome in ("collision", "timeout", "aborted"):
        out[f"{outcome}_pct"] = 100.0 * sum(r["outcome"] == outcome for r in ran) / len(ran) if ran else math.nan
    shares = [r["sac_share"] for r in ran if "sac_share" in r]
    out["sac_pct"] = 100.0 * float(np.mean(shares)) if shares else math.nan
    return out


def compare(in_process: Sequence[dict[str, Any]], ros: Sequence[dict[str, Any]],
            criteria: AgreementCriteria = AgreementCriteria()) -> dict[str, Any]:
    """Both summaries, their differences and the verdict (``agree``, with the reasons when not)."""
    a, b = summarize(in_process), summarize(ros)
    reasons = []
    if b["errors"] or a["errors"]:
        reasons.append(f"{int(a['errors'])} in-process and {int(b['errors'])} ROS runs gave no outcome")
    d_success = b["success_pct"] - a["success_pct"]
    if not abs(d_success) <= criteria.success_points:
        reasons.append(f"success differs by {d_success:+.0f} points")
    rel = {}
    for key in ("time", "distance"):
        rel[key] = (b[key] - a[key]) / a[key] if a[key] else math.nan
        if not abs(rel[key]) <= criteria.relative:
            reasons.append(f"mean {key} differs by {100 * rel[key]:+.1f} %")
    return {"in_process": a, "ros": b, "success_points": d_success, "time_rel": rel["time"],
            "distance_rel": rel["distance"], "agree": not reasons, "reasons": reasons}


def check(scenarios: Sequence[str], seeds: Sequence[int], planner: str, ros_run: Callable[[str, int], dict[str, Any]],
          executive: str, planner_params: dict[str, Any] | None = None, criteria: AgreementCriteria = AgreementCriteria(),
          on_run: Callable[[str, str, int, dict[str, Any]], None] | None = None,
          time_limit: float | None = None, timing: LoopTiming | None = None) -> dict[str, dict[str, Any]]:
    """Run every scenario x seed both ways; returns scenario -> comparison (with the per-run rows)."""
    out = {}
    for scenario in scenarios:
        rows_in, rows_ros = [], []
        for seed in seeds:
            row = {**in_process_run(scenario, seed, planner, executive, planner_params, time_limit, timing), "seed": seed}
            rows_in.append(row)
            if on_run:
                on_run("in_process", scenario, seed, row)
            try:
                ros_row = ros_run(scenario, seed)
            except Exception as exc:  # noqa: BLE001 - recorded as an error run, the check goes on
                ros_row = {"outcome": "error", "detail": f"{type(exc).__name__}: {exc}"}
            ros_row = {**ros_row, "seed": seed}
            rows_ros.append(ros_row)
            if on_run:
                on_run("ros", scenario, seed, ros_row)
        result = compare(rows_in, rows_ros, criteria)
        result["runs_in_process"], result["runs_ros"] = rows_in, rows_ros
        out[scenario] = result
    return out


def recorded_ros_runs(path: Path) -> Callable[[str, int], dict[str, Any]]:
    """The ROS side of an earlier check (its ``agreement.json``) as a ``ros_run`` for :func:`check`.

    Raises:
        ValueError: the file is not an agreement.json, or (when called) it has no run of that
            scenario and seed.
    """
    try:
        doc = json.loads(path.read_text())
        runs = {(str(scenario), int(row["seed"])): row for scenario, r in doc.items() for row in r["runs_ros"]}
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        raise ValueError(f"{path}: not an agreement.json with per-seed ROS runs ({type(exc).__name__}: {exc})") from None

    def ros_run(scenario: str, seed: int) -> dict[str, Any]:
        row = runs.get((scenario, seed))
        if row is None:
            raise ValueError(f"{path} has no ROS run of {scenario} seed {seed}")
        return dict(row)

    return ros_run


def agreement_markdown(results: dict[str, dict[str, Any]], ros_label: str, planner: str) -> str:
    """The agreement table: per scenario, both sides' success, collisions, timeouts, mean time and distance
    (and the mean share of cycles SAC drove, for sac and hybrid)."""
    with_sac = any(not math.isnan(r[side]["sac_pct"]) for r in results.values() for side in ("in_process", "ros"))
    head = (f"| {planner} | runs | success in-process / {ros_label} | collision | timeout | aborted | "
            f"time (s) in-process / {ros_label} | distance (m) |{' SAC drove |' if with_sac else ''} agree |")
    lines = [head, "|---|---:|---:|---:|---:|---:|---:|---:|" + ("---:|" if with_sac else "") + "---|"]

    def pct(x: float) -> str:
        return "n/a" if math.isnan(x) else f"{x:.0f} %"

    for scenario, r in results.items():
        a, b = r["in_process"], r["ros"]
        verdict = "yes" if r["agree"] else "no: " + "; ".join(r["reasons"])
        lines.append(
            f"| {scenario} | {int(a['runs'])} | {pct(a['success_pct'])} / {pct(b['success_pct'])} "
            f"| {pct(a['collision_pct'])} / {pct(b['collision_pct'])} | {pct(a['timeout_pct'])} / {pct(b['timeout_pct'])} "
            f"| {pct(a['aborted_pct'])} / {pct(b['aborted_pct'])} "
            f"| {a['time']:.2f} / {b['time']:.2f} ({100 * r['time_rel']:+.1f} %) "
            f"| {a['distance']:.2f} / {b['distance']:.2f} ({100 * r['distance_rel']:+.1f} %) "
            + (f"| {pct(a['sac_pct'])} / {pct(b['sac_pct'])} " if with_sac else "") + f"| {verdict} |"
        )
    return "\n".join(lines)
