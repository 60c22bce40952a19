#!/usr/bin/env python3
"""C1-C4 figures of the simulator's dwa / sac / hybrid planners under parameter variants.

Each ``--variant NAME:PLANNERS:PARAMS`` runs the comma-separated planners with the comma-separated
``key=value`` parameters (JSON values, as ``--planner-param``) on every scenario and seed. The
table gives per scenario, variant and planner the success, collision and timeout rates, time and
distance (mean ± std over all runs, as the simulator's summary does), the share of cycles in which
SAC drove, and the shares of cycles in which SAC should have driven but the guard replaced its
command, in which the progress watchdog held the path as blocked, and in which the moving-obstacle
guard (planners ``*_guarded``) stopped the robot or backed it away. It prints figures; it is not a test.

Example::

    python bench/sim_hybrid_variants.py --seeds 0-9 --workers 2 --out results/variants \\
        --variant default:dwa,sac,hybrid: \\
        --variant after_blocked:sac,hybrid:sac_goal_rule=first_free_after_blocked
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from nav_sim.batch import BatchRunner, Job
from nav_sim.metrics import aggregate, run_metrics
from nav_sim.simulation import RunResult


def parse_variant(text: str) -> tuple[str, list[str], dict[str, Any]]:
    """(name, planners, params) of ``NAME:PLANNERS:PARAMS``."""
    parts = text.split(":", 2)
    if len(parts) != 3 or not parts[0] or not parts[1]:
        raise SystemExit(f"error: --variant needs NAME:PLANNER[,PLANNER...]:[KEY=VALUE,...], got '{text}'")
    params: dict[str, Any] = {}
    for item in filter(None, parts[2].split(",")):
        if "=" not in item:
            raise SystemExit(f"error: variant '{parts[0]}': parameter '{item}' is not key=value")
        key, value = item.split("=", 1)
        try:
            params[key] = json.loads(value)
        except json.JSONDecodeError:
            params[key] = value
    return parts[0], parts[1].split(","), params


def parse_seeds(text: str) -> list[int]:
    """Seeds from e.g. ``0-9`` or ``100-104,200``."""
    seeds: list[int] = []
    for part in filter(None, text.split(",")):
        a, _, b = part.partition("-")
        seeds.extend(range(int(a), int(b or a) + 1))
    return seeds


def cycle_shares(result: RunResult) -> dict[str, float]:
    """Shares of a run's cycles in which SAC should have driven but the guard replaced its command,
    and in which the progress watchdog held the path as blocked."""
    infos = result.trace.infos if result.trace is not None else []
    if not infos:
        return {"guard": math.nan, "stuck": math.nan}
    return {
        "guard": float(np.mean([i.get("reason") == "guard_replaced" for i in infos])),
        "stuck": float(np.mean([bool(i.get("stuck")) for i in infos])),
    }


def _stat(entry: dict[str, Any], key: str) -> str:
    value = entry[key]
    return "n/a" if math.isnan(value["mean"]) else f"{value['mean']:.1f} ± {value['std']:.1f}"


def table(rows: list[dict[str, Any]], labels: dict[str, tuple[str, str]]) -> str:
    """Markdown table, one line per scenario, variant and planner."""
    aggregates = aggregate(rows)
    lines = [
        "| Scenario | Variant | Planner | Success | Collision | Timeout | Time (s) | Distance (m) | SAC cycles | Guard replaced | Watchdog held | Moving guard |",
        "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for scenario in sorted(aggregates):
        for label, (variant, planner) in labels.items():
            entry = aggregates[scenario].get(label)
            if entry is None:
                continue
            group = [r for r in rows if r["scenario"] == scenario and r["planner"] == label]
            guard = np.nanmean([r["guard"] for r in group]) if group else math.nan
            stuck = np.nanmean([r["stuck"] for r in group]) if group else math.nan
            moving = sum(entry["modes"].get(m, 0.0) for m in ("moving_guard", "moving_guard_back"))
            failures = f" ({entry['failures']} failed)" if entry["failures"] else ""
            lines.append(
                f"| {scenario} | {variant} | {planner} | {entry['success_pct']:.0f}%{failures} | {entry['collision_pct']:.0f}% "
                f"| {entry['timeout_pct']:.0f}% | {_stat(entry, 'time')} | {_stat(entry, 'distance')} "
                f"| {100 * entry['modes'].get('sac', 0.0):.0f}% | {100 * guard:.1f}% | {100 * stuck:.1f}% "
                f"| {100 * moving:.1f}% |"
            )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variant", action="append", required=True, help="NAME:PLANNER[,PLANNER...]:[KEY=VALUE,...]")
    parser.add_argument("--scenario", action="append", default=None, help="scenarios (default C1-C4)")
    parser.add_argument("--seeds", default="0-9", help="seeds, e.g. 0-9 (default) or 100-109")
    parser.add_argument("--workers", type=int, default=1, help="worker processes")
    parser.add_argument("--out", type=Path, required=True, help="folder for table.md and runs.json")
    args = parser.parse_args(argv)
    scenarios = args.scenario or ["C1", "C2", "C3", "C4"]
    seeds = parse_seeds(args.seeds)
    jobs: list[Job] = []
    job_labels: list[str] = []
    labels: dict[str, tuple[str, str]] = {}
    for variant, planners, params in map(parse_variant, args.variant):
        for planner in planners:
            label = f"{variant}/{planner}"
            labels[label] = (variant, planner)
            for scenario in scenarios:
                jobs += [Job(scenario, planner, k, dict(params)) for k in seeds]
                job_labels += [label] * len(seeds)
    started = time.perf_counter()
    done = 0

    def show(result: RunResult) -> None:
        nonlocal done
        done += 1
        if not sys.stderr.isatty():
            print(f"[{done}/{len(jobs)}] {result.scenario} seed {result.seed}: {result.outcome} at {result.time:.1f} s", flush=True)

    results = BatchRunner(args.workers).run_all(jobs, progress=sys.stderr.isatty(), on_result=show, description="variants")
    rows = []
    for job, label, result in zip(jobs, job_labels, results, strict=True):
        result.planner = label
        row = run_metrics(result)
        row.update(cycle_shares(result))
        row["params"] = job.planner_params
        rows.append(row)
    text = table(rows, labels)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "table.md").write_text(text)
    keep = ("scenario", "planner", "seed", "outcome", "time", "distance", "modes", "guard", "stuck", "params", "message")
    (args.out / "runs.json").write_text(json.dumps([{k: r.get(k) for k in keep} for r in rows], indent=1, default=float))
    print(text)
    print(f"{len(jobs)} runs in {time.perf_counter() - started:.0f} s with {args.workers} worker(s); seeds {args.seeds}")
    failures = [r for r in rows if r["outcome"] == "failure"]
    for r in failures:
        print(f"  failure: {r['scenario']} {r['planner']} seed {r['seed']}: {r['message']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
