"""Agreement check: in-process runs against the same runs through ROS.

For each scenario the same seeds run in-process (with the executive of the ROS side: move_base's
state machine against move_base, the controller-only loop against local_planner_harness) and
through ROS (:mod:`nav_sim.ros_runs`). They agree when the success rates differ by at most
``success_points`` percentage points and the mean times and distances by at most ``relative``
(a fraction of the in-process mean). Planner-generic: any nav_sim planner with a move_base
plugin of the same planner (:data:`nav_sim.ros_runs.PLUGINS`, or one given explicitly).

In lock-step (:func:`lock_step_sides`) the ROS side is the simulator bridge in its lock-step mode
with local_planner_harness (:mod:`nav_sim.ros_batch`'s runs of ``launch/run_scenario.launch``) and
the in-process side the controller-only loop with the lockstep timing: the two are then the same
run step for step, and the check also counts the runs that are identical in outcome, time and
distance (:func:`identical`).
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
    return agreement_row(run_metrics(Simulation(episode).run(make_planner(planner, planner_params or {}))), planner)


def agreement_row(metrics: dict[str, Any], planner: str) -> dict[str, Any]:
    """What the check keeps of a run's metrics (:func:`nav_sim.metrics.run_metrics`): outcome, time,
    distance, recoveries and, for sac and hybrid, the shares of cycles SAC and the moving-obstacle guard
    drove (modes ``moving_guard`` and, in-process, ``moving_guard_back``)."""
    row = {"outcome": metrics["outcome"], "time": metrics["time"], "distance": metrics["distance"],
           "recoveries": metrics.get("recoveries", 0)}
    if planner in ("sac", "hybrid"):
        modes = metrics.get("modes") or {}
        row["sac_share"] = float(modes.get("sac", 0.0))
        row["guard_share"] = float(sum(share for mode, share in modes.items() if mode.startswith("moving_guard")))
    return row


IDENTICAL_TOLERANCE = 1e-6
"""Largest difference of time (s) and distance (m) of two runs counted as identical."""


def identical(a: dict[str, Any], b: dict[str, Any], tolerance: float = IDENTICAL_TOLERANCE) -> bool:
    """Whether two runs ended the same way at the same time after the same distance (within ``tolerance``)."""
    if a.get("outcome") != b.get("outcome") or a.get("outcome") in (None, "error", "failure"):
        return False
    return all(abs(float(a[key]) - float(b[key])) <= tolerance for key in ("time", "distance"))


def summarize(rows: Sequence[dict[str, Any]]) -> dict[str, float]:
    """Runs, success rate (%) and mean time and distance of the runs that produced an outcome (and
    the mean shares of cycles SAC and the moving-obstacle guard drove, where the rows have them: NaN otherwise)."""
    ran = [r for r in rows if r.get("outcome") not in ("error", "failure")]
    out = {"runs": float(len(rows)), "errors": float(len(rows) - len(ran))}
    out["success_pct"] = 100.0 * sum(r["outcome"] == "success" for r in ran) / len(ran) if ran else math.nan
    for key in ("time", "distance"):
        out[key] = float(np.mean([r[key] for r in ran])) if ran else math.nan
    for outcome in ("collision", "timeout", "aborted"):
        out[f"{outcome}_pct"] = 100.0 * sum(r["outcome"] == outcome for r in ran) / len(ran) if ran else math.nan
    for key in ("sac", "guard"):
        shares = [r[f"{key}_share"] for r in ran if f"{key}_share" in r]
        out[f"{key}_pct"] = 100.0 * float(np.mean(shares)) if shares else math.nan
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
    same = sum(identical(x, y) for x, y in zip(in_process, ros, strict=False))
    return {"in_process": a, "ros": b, "success_points": d_success, "time_rel": rel["time"],
            "distance_rel": rel["distance"], "agree": not reasons, "reasons": reasons, "identical": same}


def check(scenarios: Sequence[str], seeds: Sequence[int], planner: str, ros_run: Callable[[str, int], dict[str, Any]],
          executive: str, planner_params: dict[str, Any] | None = None, criteria: AgreementCriteria = AgreementCriteria(),
          on_run: Callable[[str, str, int, dict[str, Any]], None] | None = None,
          time_limit: float | None = None, timing: LoopTiming | None = None,
          in_process: Callable[[str, int], dict[str, Any]] | None = None) -> dict[str, dict[str, Any]]:
    """Run every scenario x seed both ways; returns scenario -> comparison (with the per-run rows).

    ``in_process`` (scenario, seed) -> row replaces :func:`in_process_run` for the in-process side
    (the lock-step check's, :func:`lock_step_sides`)."""
    out = {}
    for scenario in scenarios:
        rows_in, rows_ros = [], []
        for seed in seeds:
            if in_process is not None:
                row = {**in_process(scenario, seed), "seed": seed}
            else:
                row = {**in_process_run(scenario, seed, planner, executive, planner_params, time_limit, timing),
                       "seed": seed}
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


def lock_step_sides(planner: str, out: Path, time_limit: float | None = None, wall_limit: float = 900.0,
                    resume: bool = False, hybrid_params: tuple[tuple[str, Any], ...] = ()
                    ) -> tuple[Callable[[str, int], dict[str, Any]], Callable[[str, int], dict[str, Any]]]:
    """(in_process, ros_run) of the lock-step check, for :func:`check`.

    ``ros_run`` launches ``run_scenario.launch`` with the lock-step bridge and local_planner_harness
    (:func:`nav_sim.ros_batch.ros_run_metrics`; bags in ``out/bags``, logs in ``out/logs``; ``resume``
    reuses a bag there that holds a whole run) and ``in_process`` makes the same run in-process
    (:func:`nav_sim.ros_batch.in_process_result`: the controller executive, ``LoopTiming.ideal()``).
    Both sides get ``hybrid_params`` (checked by :func:`nav_sim.ros_batch.hybrid_params_of`; sac and hybrid).

    Raises:
        ValueError: a planner without a lock-step ROS run (:data:`nav_sim.ros_batch.ROS_PLANNERS`),
            a negative time limit, or hybrid parameters for dwa.
    """
    from nav_sim.ros_batch import ROS_PLANNERS, RosScenarioRun, in_process_result, ros_run_metrics

    if planner not in ROS_PLANNERS:
        raise ValueError(f"the lock-step check runs the planners {ROS_PLANNERS}, got {planner!r}")
    limit = float(time_limit or 0.0)

    def run_of(scenario: str, seed: int) -> RosScenarioRun:
        return RosScenarioRun(scenario, planner, seed, "harness", lock_step=True, time_limit=limit,
                              hybrid_params=hybrid_params)

    def in_process(scenario: str, seed: int) -> dict[str, Any]:
        return agreement_row(run_metrics(in_process_result(run_of(scenario, seed))), planner)

    def ros_run(scenario: str, seed: int) -> dict[str, Any]:
        m = ros_run_metrics(run_of(scenario, seed), out, wall_limit, resume)
        if m["outcome"] == "failure":
            return {"outcome": "error", "detail": m.get("message", ""), "bag": m["bag"]}
        return {**agreement_row(m, planner), "bag": m["bag"]}

    return in_process, ros_run


def agreement_markdown(results: dict[str, dict[str, Any]], ros_label: str, planner: str,
                       with_identical: bool = False) -> str:
    """The agreement table: per scenario, both sides' success, collisions, timeouts, mean time and distance
    (and the mean share of cycles SAC drove, for sac and hybrid, and the moving-obstacle guard's, where
    it drove at all; with ``with_identical`` the runs identical in outcome, time and distance)."""
    with_sac = any(not math.isnan(r[side]["sac_pct"]) for r in results.values() for side in ("in_process", "ros"))
    with_guard = any(r[side].get("guard_pct", 0.0) > 0 for r in results.values() for side in ("in_process", "ros"))
    head = (f"| {planner} | runs | success in-process / {ros_label} | collision | timeout | aborted | "
            f"time (s) in-process / {ros_label} | distance (m) |{' SAC drove |' if with_sac else ''}"
            f"{' guard drove |' if with_guard else ''}{' identical |' if with_identical else ''} agree |")
    lines = [head, "|---|---:|---:|---:|---:|---:|---:|---:|" + ("---:|" if with_sac else "")
             + ("---:|" if with_guard else "") + ("---:|" if with_identical else "") + "---|"]

    def pct(x: float, digits: int = 0) -> str:
        return "n/a" if math.isnan(x) else f"{x:.{digits}f} %"

    for scenario, r in results.items():
        a, b = r["in_process"], r["ros"]
        verdict = "yes" if r["agree"] else "no: " + "; ".join(r["reasons"])
        lines.append(
            f"| {scenario} | {int(a['runs'])} | {pct(a['success_pct'])} / {pct(b['success_pct'])} "
            f"| {pct(a['collision_pct'])} / {pct(b['collision_pct'])} | {pct(a['timeout_pct'])} / {pct(b['timeout_pct'])} "
            f"| {pct(a['aborted_pct'])} / {pct(b['aborted_pct'])} "
            f"| {a['time']:.2f} / {b['time']:.2f} ({100 * r['time_rel']:+.1f} %) "
            f"| {a['distance']:.2f} / {b['distance']:.2f} ({100 * r['distance_rel']:+.1f} %) "
            + (f"| {pct(a['sac_pct'])} / {pct(b['sac_pct'])} " if with_sac else "")
            + (f"| {pct(a.get('guard_pct', math.nan), 1)} / {pct(b.get('guard_pct', math.nan), 1)} " if with_guard else "")
            + (f"| {r.get('identical', 0)} of {int(a['runs'])} " if with_identical else "") + f"| {verdict} |"
        )
    return "\n".join(lines)
