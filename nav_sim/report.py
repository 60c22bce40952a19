"""Result tables in the paper's layout (Markdown, CSV, JSON) and the per-run CSV."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Any

#: Rows of the summary table: (label, aggregate key, kind). "stat" cells are mean +- std.
TABLE_ROWS = (
    ("Time (s)", "time", "stat"),
    ("Distance (m)", "distance", "stat"),
    ("Speed (m/s)", "speed", "stat"),
    ("Collision (%)", "collision_pct", "pct"),
    ("Success (%)", "success_pct", "pct"),
    ("Timeout (%)", "timeout_pct", "pct"),
    ("Aborted (%)", "aborted_pct", "pct"),
    ("Failures", "failures", "count"),
    ("Runs", "runs", "count"),
    ("Min clearance (m)", "min_clearance", "stat"),
    ("Mean abs dv/dt (m/s^2)", "accel_v", "stat"),
    ("Mean abs dw/dt (rad/s^2)", "accel_w", "stat"),
    ("Mean abs jerk (m/s^3)", "jerk", "stat"),
    ("Planner compute (ms/cycle)", "compute_ms_mean", "stat"),
)

RUN_COLUMNS = (
    "scenario", "planner", "seed", "outcome", "time", "distance", "speed", "min_clearance",
    "accel_v", "accel_w", "jerk", "compute_ms_mean", "compute_ms_max", "modes", "plans", "recoveries", "swapped",
    "collision_t", "collision_x", "collision_y", "collision_with", "world", "optimal_time", "score", "message",
)


def _columns(aggregates: dict[str, dict[str, dict[str, Any]]]) -> list[tuple[str, str]]:
    return [(s, p) for s in sorted(aggregates) for p in sorted(aggregates[s])]


def _fmt(value: float, digits: int = 2) -> str:
    return "n/a" if value is None or (isinstance(value, float) and math.isnan(value)) else f"{value:.{digits}f}"


def _cell(entry: dict[str, Any], key: str, kind: str) -> str:
    value = entry.get(key)
    if kind == "stat":
        return f"{_fmt(value['mean'])} ± {_fmt(value['std'])}"
    if kind == "pct":
        return f"{value:.0f}%"
    return str(value)


def markdown_table(aggregates: dict[str, dict[str, dict[str, Any]]]) -> str:
    """The paper's table: one column per scenario x planner; Time, Distance, Speed, Collision first."""
    cols = _columns(aggregates)
    header = "| | " + " | ".join(f"{s} {p}" for s, p in cols) + " |"
    sep = "|---|" + "|".join("---:" for _ in cols) + "|"
    lines = [header, sep]
    for label, key, kind in TABLE_ROWS:
        cells = [_cell(aggregates[s][p], key, kind) for s, p in cols]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    modes = sorted({m for s, p in cols for m in aggregates[s][p].get("modes", {})})
    for mode in modes:
        cells = [f"{100 * aggregates[s][p].get('modes', {}).get(mode, 0.0):.0f}%" for s, p in cols]
        lines.append(f"| Cycles in mode {mode} | " + " | ".join(cells) + " |")
    if any("score" in aggregates[s][p] for s, p in cols):
        cells = [_fmt(aggregates[s][p].get("score", {}).get("mean", math.nan), 3) for s, p in cols]
        lines.append("| BARN score | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write_summary(aggregates: dict[str, dict[str, dict[str, Any]]], rows: list[dict[str, Any]], out_dir: Path) -> dict[str, Path]:
    """Write summary.md, summary.csv, summary.json and runs.csv into ``out_dir``; returns their paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {
        "markdown": out_dir / "summary.md",
        "csv": out_dir / "summary.csv",
        "json": out_dir / "summary.json",
        "runs": out_dir / "runs.csv",
    }
    paths["markdown"].write_text(markdown_table(aggregates))
    cols = _columns(aggregates)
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
    doc = _clean({"aggregates": aggregates, "runs": rows})
    paths["json"].write_text(json.dumps(doc, indent=1, allow_nan=False))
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
