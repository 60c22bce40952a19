"""BARN result files: the summary table per variant and planner, and one CSV row per world trial.

Score of one trial (the BARN Challenge's metric, see :func:`nav_sim.barn.barn_score`):
``1(success) * OT / clip(AT, 2 OT, 8 OT)`` with AT counted from the moment the robot has moved
0.1 m; the table's score is the mean over all trials, failed runs included as 0.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from nav_sim.metrics import run_metrics
from nav_sim.simulation import RunResult

#: Columns of barn_worlds.csv.
WORLD_COLUMNS = (
    "variant", "planner", "world", "trial", "outcome", "time", "traversal_time", "optimal_time", "score",
    "distance", "min_clearance", "collision_with", "message",
)

#: Columns of the summary (barn_summary.csv and the Markdown table).
SUMMARY_COLUMNS = (
    "variant", "planner", "runs", "success_pct", "collision_pct", "timeout_pct", "failures",
    "score_mean", "time_success_mean",
)


def barn_rows(results: Sequence[RunResult]) -> list[dict[str, Any]]:
    """One row per trial (:data:`WORLD_COLUMNS`); ``variant`` is the result's scenario name."""
    rows = []
    for r in results:
        m = run_metrics(r)
        rows.append(
            {
                "variant": r.scenario,
                "planner": r.planner,
                "world": r.meta.get("world", ""),
                "trial": r.seed,
                "outcome": r.outcome,
                "time": m["time"],
                "traversal_time": r.meta.get("traversal_time", math.nan),
                "optimal_time": r.meta.get("optimal_time", math.nan),
                "score": r.meta.get("score", 0.0),
                "distance": m["distance"],
                "min_clearance": m["min_clearance"],
                "collision_with": m.get("collision_with", ""),
                "message": r.message,
            }
        )
    return rows


def barn_summary(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per (variant, planner): runs, success / collision / timeout %, failures, mean score and the
    mean time of the successful trials."""
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault((row["variant"], row["planner"]), []).append(row)
    out = []
    for (variant, planner), group in sorted(groups.items()):
        n = len(group)
        times = [g["time"] for g in group if g["outcome"] == "success"]
        out.append(
            {
                "variant": variant,
                "planner": planner,
                "runs": n,
                "success_pct": 100.0 * sum(g["outcome"] == "success" for g in group) / n,
                "collision_pct": 100.0 * sum(g["outcome"] == "collision" for g in group) / n,
                "timeout_pct": 100.0 * sum(g["outcome"] == "timeout" for g in group) / n,
                "failures": sum(g["outcome"] == "failure" for g in group),
                "score_mean": float(np.mean([g["score"] or 0.0 for g in group])),
                "time_success_mean": float(np.mean(times)) if times else math.nan,
            }
        )
    return out


def barn_markdown(summary: Sequence[dict[str, Any]]) -> str:
    """The summary as a Markdown table."""
    lines = [
        "| variant | planner | runs | success | collision | timeout | failed | mean score | mean time of successes (s) |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for s in summary:
        t = "n/a" if math.isnan(s["time_success_mean"]) else f"{s['time_success_mean']:.1f}"
        lines.append(
            f"| {s['variant']} | {s['planner']} | {s['runs']} | {s['success_pct']:.1f}% | {s['collision_pct']:.1f}% | "
            f"{s['timeout_pct']:.1f}% | {s['failures']} | {s['score_mean']:.3f} | {t} |"
        )
    return "\n".join(lines) + "\n"


def write_barn_report(results: Sequence[RunResult], out_dir: Path) -> dict[str, Path]:
    """Write barn_summary.md, barn_summary.csv and barn_worlds.csv; returns their paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = barn_rows(results)
    summary = barn_summary(rows)
    paths = {
        "markdown": out_dir / "barn_summary.md",
        "summary_csv": out_dir / "barn_summary.csv",
        "worlds_csv": out_dir / "barn_worlds.csv",
    }
    paths["markdown"].write_text(barn_markdown(summary))
    for key, columns, data in (("summary_csv", SUMMARY_COLUMNS, summary), ("worlds_csv", WORLD_COLUMNS, rows)):
        with paths[key].open("w", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=list(columns), extrasaction="ignore")
            writer.writeheader()
            writer.writerows(data)
    return paths
