"""The paper's table beside ours: live-robot numbers, the comparison table, hybrid vs SAC and DWA.

The paper (Sharma, Lee, Andrews, Hadzic, *Hybrid Classical/RL Local Planner for Ground Robot
Navigation*, Table I, "Summary statistics of trajectories from test cases") reports for C1-C3
the mean over 10 runs on a Jackal of navigation time (s), distance (m), speed (m/s) and the
share of runs with a collision; C4 (3 runs) is only shown as trajectories. Its headline, "26 %
less navigation time than SACPlanner with 18 % shorter paths", is the mean over C1-C3 of the
per-scenario relative differences hybrid / SAC - 1 (-43.3 %, -17.2 % and -18.1 % for time,
-28.3 %, -13.5 % and -13.0 % for distance); :func:`relative_differences` computes the same
figure from our runs.
"""

from __future__ import annotations

import math
from typing import Any

#: The planners of the paper, in its column order: our planner name -> the paper's column name.
PAPER_PLANNERS = {"dwa": "DWA", "sac": "SAC", "hybrid": "Hybrid"}

#: Table I of the paper: scenario -> planner -> metric -> value (collision in % of runs).
PAPER_TABLE: dict[str, dict[str, dict[str, float]]] = {
    "C1": {
        "dwa": {"time": 21.80, "distance": 7.13, "speed": 0.33, "collision_pct": 50.0},
        "sac": {"time": 37.20, "distance": 10.70, "speed": 0.29, "collision_pct": 0.0},
        "hybrid": {"time": 21.10, "distance": 7.67, "speed": 0.39, "collision_pct": 0.0},
    },
    "C2": {
        "dwa": {"time": 30.70, "distance": 5.47, "speed": 0.18, "collision_pct": 100.0},
        "sac": {"time": 28.50, "distance": 8.57, "speed": 0.30, "collision_pct": 0.0},
        "hybrid": {"time": 23.60, "distance": 7.41, "speed": 0.31, "collision_pct": 0.0},
    },
    "C3": {
        "dwa": {"time": 27.50, "distance": 8.77, "speed": 0.32, "collision_pct": 100.0},
        "sac": {"time": 33.10, "distance": 10.80, "speed": 0.33, "collision_pct": 0.0},
        "hybrid": {"time": 27.10, "distance": 9.40, "speed": 0.36, "collision_pct": 0.0},
    },
}

#: Rows of the paper's table: (label, aggregate key, kind); "stat" is mean ± std, "pct" a share.
PAPER_ROWS = (
    ("Time (s)", "time", "stat"),
    ("Distance (m)", "distance", "stat"),
    ("Speed (m/s)", "speed", "stat"),
    ("Collision (%)", "collision_pct", "pct"),
)

#: The rows after the paper's: (label, aggregate key, kind).
EXTRA_ROWS = (
    ("Success (%)", "success_pct", "pct"),
    ("Timeout (%)", "timeout_pct", "pct"),
    ("Aborted (%)", "aborted_pct", "pct"),
    ("Failed runs", "failures", "count"),
    ("Runs", "runs", "count"),
    ("Min clearance (m)", "min_clearance", "stat"),
    ("Mean abs dv/dt (m/s^2)", "accel_v", "stat"),
    ("Mean abs dw/dt (rad/s^2)", "accel_w", "stat"),
    ("Mean abs jerk (m/s^3)", "jerk", "stat"),
    ("Planner compute (ms/cycle)", "compute_ms_mean", "stat"),
    ("Planner compute, max (ms)", "compute_ms_max", "stat"),
)


def base_planner(label: str) -> str:
    """The planner name of a result label (``dwa(max_vel_x=0.4)`` -> ``dwa``)."""
    return label.split("(", 1)[0]


def paper_value(scenario: str, planner: str, key: str) -> float | None:
    """The paper's number for a scenario, planner label and metric, or None where it has none."""
    return PAPER_TABLE.get(scenario, {}).get(base_planner(planner), {}).get(key)


def planner_order(planners: list[str]) -> list[str]:
    """The paper's planners first, in its order (DWA, SAC, Hybrid), then the others by name."""
    rank = {name: k for k, name in enumerate(PAPER_PLANNERS)}
    return sorted(planners, key=lambda p: (rank.get(base_planner(p), len(rank)), p))


def columns(aggregates: dict[str, dict[str, dict[str, Any]]]) -> list[tuple[str, str]]:
    """(scenario, planner) columns: scenarios by name, planners in the paper's order."""
    return [(s, p) for s in sorted(aggregates) for p in planner_order(list(aggregates[s]))]


def _fmt(value: Any, digits: int = 2) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    return f"{value:.{digits}f}"


def cell(entry: dict[str, Any], key: str, kind: str) -> str:
    """One table cell of an aggregate entry."""
    value = entry.get(key)
    if value is None:
        return "n/a"
    if kind == "stat":
        return f"{_fmt(value['mean'])} ± {_fmt(value['std'])}"
    if kind == "pct":
        return f"{value:.0f}%"
    return str(value)


def _paper_cell(scenario: str, planner: str, key: str, kind: str) -> str:
    value = paper_value(scenario, planner, key)
    if value is None:
        return "—"
    return f"{value:.0f}%" if kind == "pct" else f"{value:.2f}"


def _column_label(scenario: str, planner: str) -> str:
    name = PAPER_PLANNERS.get(base_planner(planner))
    return f"{scenario} {name}{planner[len(base_planner(planner)):]}" if name else f"{scenario} {planner}"


def paper_markdown(aggregates: dict[str, dict[str, dict[str, Any]]]) -> str:
    """The paper's table (Time, Distance, Speed, Collision) with its live-robot numbers in the row
    under each of ours ("—" where the paper has none: C4, planners it did not run; no such rows
    when no column has one), then the other metrics and the share of cycles per mode."""
    cols = columns(aggregates)
    lines = [
        "| | " + " | ".join(_column_label(s, p) for s, p in cols) + " |",
        "|---|" + "|".join("---:" for _ in cols) + "|",
    ]
    with_paper = any(paper_value(s, p, "time") is not None for s, p in cols)
    for label, key, kind in PAPER_ROWS:
        lines.append(f"| {label} | " + " | ".join(cell(aggregates[s][p], key, kind) for s, p in cols) + " |")
        if with_paper:
            lines.append(f"| {label}, paper | " + " | ".join(_paper_cell(s, p, key, kind) for s, p in cols) + " |")
    for label, key, kind in EXTRA_ROWS:
        lines.append(f"| {label} | " + " | ".join(cell(aggregates[s][p], key, kind) for s, p in cols) + " |")
    modes = sorted({m for s, p in cols for m in aggregates[s][p].get("modes", {})})
    for mode in modes:
        cells = [f"{100 * aggregates[s][p].get('modes', {}).get(mode, 0.0):.0f}%" for s, p in cols]
        lines.append(f"| Cycles in mode {mode} (%) | " + " | ".join(cells) + " |")
    if any("score" in aggregates[s][p] for s, p in cols):
        cells = [_fmt(aggregates[s][p].get("score", {}).get("mean", math.nan), 3) for s, p in cols]
        lines.append("| BARN score | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _find(aggregates: dict[str, dict[str, Any]], name: str) -> dict[str, Any] | None:
    """The aggregate entry of the planner called ``name`` (exactly, else its only labelled variant)."""
    if name in aggregates:
        return aggregates[name]
    matches = [p for p in aggregates if base_planner(p) == name]
    return aggregates[matches[0]] if len(matches) == 1 else None


def relative_differences(
    aggregates: dict[str, dict[str, dict[str, Any]]],
    planner: str = "hybrid",
    baselines: tuple[str, ...] = ("sac", "dwa"),
    keys: tuple[str, ...] = ("time", "distance"),
) -> dict[str, Any]:
    """``planner``'s mean time and distance relative to each baseline, in % (negative: less).

    Returns ``{baseline: {key: {"scenarios": {scenario: pct}, "mean": pct, "mean_c1_c3": pct,
    "paper": {scenario: pct}, "paper_mean": pct}}}``; a baseline or planner missing from the runs
    gives an entry with ``"missing"`` naming it instead.
    """
    out: dict[str, Any] = {}
    for base in baselines:
        entry: dict[str, Any] = {}
        for key in keys:
            ours: dict[str, float] = {}
            missing = []
            for scenario in sorted(aggregates):
                a, b = _find(aggregates[scenario], planner), _find(aggregates[scenario], base)
                if a is None or b is None:
                    missing.append(f"{scenario}: {planner if a is None else base}")
                    continue
                ma, mb = a[key]["mean"], b[key]["mean"]
                if math.isfinite(ma) and math.isfinite(mb) and mb > 0:
                    ours[scenario] = 100.0 * (ma / mb - 1.0)
            paper = {
                s: 100.0 * (PAPER_TABLE[s][planner][key] / PAPER_TABLE[s][base][key] - 1.0)
                for s in PAPER_TABLE
                if planner in PAPER_TABLE[s] and base in PAPER_TABLE[s]
            }
            c13 = [v for s, v in ours.items() if s in PAPER_TABLE]
            entry[key] = {
                "scenarios": ours,
                "mean": sum(ours.values()) / len(ours) if ours else math.nan,
                "mean_c1_c3": sum(c13) / len(c13) if len(c13) == len(PAPER_TABLE) else math.nan,
                "paper": paper,
                "paper_mean": sum(paper.values()) / len(paper) if paper else math.nan,
            }
            if missing:
                entry[key]["missing"] = missing
        out[base] = entry
    return out


def _pct(value: float) -> str:
    return "n/a" if value is None or not math.isfinite(value) else f"{value:+.0f}%"


def relative_markdown(relative: dict[str, Any], planner: str = "hybrid") -> str:
    """The hybrid's time and distance relative to SAC and DWA, per scenario and on average,
    ours beside the paper's (negative: the hybrid needs less)."""
    scenarios = sorted({s for base in relative.values() for k in base.values() for s in k["scenarios"]} | set(PAPER_TABLE))
    lines = [
        f"| {planner} vs | " + " | ".join(scenarios) + " | mean C1-C3 | mean, all |",
        "|---|" + "|".join("---:" for _ in scenarios) + "|---:|---:|",
    ]
    missing: dict[str, set[str]] = {}
    for base, entry in relative.items():
        for key, value in entry.items():
            ours = [_pct(value["scenarios"].get(s, math.nan)) for s in scenarios]
            lines.append(f"| {key} vs {base} | " + " | ".join(ours) + f" | {_pct(value['mean_c1_c3'])} | {_pct(value['mean'])} |")
            paper = [_pct(value["paper"].get(s, math.nan)) if s in value["paper"] else "—" for s in scenarios]
            lines.append(f"| {key} vs {base}, paper | " + " | ".join(paper) + f" | {_pct(value['paper_mean'])} | — |")
            for item in value.get("missing", []):
                scenario, name = item.split(": ", 1)
                missing.setdefault(name, set()).add(scenario)
    text = "\n".join(lines) + "\n"
    if missing:
        text += "\n" + "\n".join(
            f"- no runs of {name} in {', '.join(sorted(scenarios))}" for name, scenarios in sorted(missing.items())
        ) + "\n"
    return text
