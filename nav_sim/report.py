"""Result files: the paper's table (Markdown, CSV, JSON) and the per-run CSV."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Any

from nav_sim.paper_table import (
    EXTRA_ROWS,
    PAPER_PLANNERS,
    PAPER_ROWS,
    PAPER_TABLE,
    base_planner,
    columns,
    paper_markdown,
    paper_value,
    relative_differences,
    relative_markdown,
)

#: Rows of the summary table and CSV: the paper's four, then the others (label, key, kind).
TABLE_ROWS = PAPER_ROWS + EXTRA_ROWS

RUN_COLUMNS = (
    "scenario", "planner", "seed", "outcome", "time", "distance", "speed", "min_clearance",
    "accel_v", "accel_w", "jerk", "compute_ms_mean", "compute_ms_max", "modes", "plans", "recoveries", "swapped",
    "collision_t", "collision_x", "collision_y", "collision_with", "world", "people", "optimal_time", "traversal_time",
    "score", "wall_s", "cpu_s", "message",
)


def markdown_table(aggregates: dict[str, dict[str, dict[str, Any]]]) -> str:
    """The paper's table: one column per scenario x planner; Time, Distance, Speed, Collision first
    (each with the paper's number beneath where it has one), then the other metrics."""
    return paper_markdown(aggregates)


def summary_markdown(aggregates: dict[str, dict[str, dict[str, Any]]], relative: dict[str, Any] | None = None) -> str:
    """summary.md: the table, then (when given) the hybrid's time and distance relative to the baselines."""
    text = "## Results\n\n" + markdown_table(aggregates)
    if relative is not None:
        text += "\n## Hybrid relative to SAC and DWA (mean time and distance; negative: less)\n\n"
        text += relative_markdown(relative)
    return text


def write_summary(
    aggregates: dict[str, dict[str, dict[str, Any]]],
    rows: list[dict[str, Any]],
    out_dir: Path,
    extra: dict[str, Any] | None = None,
) -> dict[str, Path]:
    """Write summary.md, summary.csv, summary.json and runs.csv into ``out_dir``; returns their paths.

    When the runs include any of the paper's planners (dwa, sac, hybrid), summary.md and
    summary.json also hold the hybrid's time and distance relative to SAC and DWA
    (:func:`nav_sim.paper_table.relative_differences`), summary.csv the paper's numbers.
    ``extra`` entries are added to summary.json.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {
        "markdown": out_dir / "summary.md",
        "csv": out_dir / "summary.csv",
        "json": out_dir / "summary.json",
        "runs": out_dir / "runs.csv",
    }
    cols = columns(aggregates)
    with_paper = any(base_planner(p) in PAPER_PLANNERS for _, p in cols)
    relative = relative_differences(aggregates) if with_paper else None
    paths["markdown"].write_text(summary_markdown(aggregates, relative))
    with paths["csv"].open("w", newline="") as fh:
        writer = csv.writer(fh)
        header = ["metric"]
        for s, p in cols:
            header += [f"{s}/{p} mean", f"{s}/{p} std"]
        writer.writerow(header)
        for label, key, kind in TABLE_ROWS:
            row: list[Any] = [label]
            for s, p in cols:
                value = aggregates[s][p][key]
                row += [value["mean"], value["std"]] if kind == "stat" else [value, ""]
            writer.writerow(row)
            if with_paper and (label, key, kind) in PAPER_ROWS:
                paper_row: list[Any] = [f"{label}, paper"]
                for s, p in cols:
                    value = paper_value(s, p, key)
                    paper_row += ["" if value is None else value, ""]
                writer.writerow(paper_row)
        for mode in sorted({m for s, p in cols for m in aggregates[s][p].get("modes", {})}):
            writer.writerow(
                [f"Cycles in mode {mode} (%)"]
                + [v for s, p in cols for v in (100.0 * aggregates[s][p].get("modes", {}).get(mode, 0.0), "")]
            )
    doc: dict[str, Any] = {"aggregates": aggregates, "runs": rows}
    if relative is not None:
        doc["relative"] = relative
        doc["paper"] = PAPER_TABLE
    doc.update(extra or {})
    paths["json"].write_text(json.dumps(_clean(doc), indent=1, allow_nan=False))
    with paths["runs"].open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(RUN_COLUMNS), extrasaction="ignore")
        writer.writeheader()
        for r in rows:
            flat = dict(r)
            flat["modes"] = ";".join(f"{k}={v:.3f}" for k, v in r.get("modes", {}).items())
            writer.writerow(flat)
    return paths


def _clean(value: Any) -> Any:
    """JSON-safe copy: numpy scalars to Python, nan/inf to null."""
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if hasattr(value, "item") and not isinstance(value, (str, bytes)):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
