#!/usr/bin/env python3
"""Benchmark of the DWA core against the recorded ROS planner times.

For every reference case, times one full planning cycle (updatePlanAndLocalCosts + findBestPath, including
prepare and its distance-grid BFS) inside C++ over a number of repeats, takes the per-case median, and prints per
case class (the `params:` tag) the median and p90 of those medians next to the same figures of the recorded
`ros_time_us`, their ratio, and whether every decision (validity, command, cost) matched the reference.
This prints figures; it is not a test.
"""

from __future__ import annotations

import argparse
import importlib.machinery
import importlib.util
import sys
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np

REPO_ROOT = Path(__file__).resolve().parent.parent


def load_check_module() -> Any:
    """scripts/check_dwa_reference as a module (case decoding and comparison rules)."""
    path = REPO_ROOT / "scripts" / "check_dwa_reference"
    loader = importlib.machinery.SourceFileLoader("check_dwa_reference", str(path))
    spec = importlib.util.spec_from_loader("check_dwa_reference", loader)
    assert spec is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["check_dwa_reference"] = module
    loader.exec_module(module)
    return module


def case_class(case: dict[str, Any]) -> str:
    """The case's parameter family from its `params:` tag."""
    for tag in case.get("tags", []):
        if tag.startswith("params:"):
            return tag.split(":", 1)[1]
    return "untagged"


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    check = load_check_module()
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="?", type=Path, default=None, help="reference file (default: the shared set)")
    parser.add_argument("--repeats", type=int, default=20, help="timed cycles per case (default 20)")
    args = parser.parse_args(argv)
    path = args.cases if args.cases is not None else check.default_fixture_path()
    dwa_core = check.load_dwa_core()

    ours: dict[str, list[float]] = defaultdict(list)
    ros: dict[str, list[float]] = defaultdict(list)
    mismatched: dict[str, int] = defaultdict(int)
    for case in check.read_cases(path):
        planner = check.make_planner(dwa_core, case)
        plan = np.asarray(case["plan"], dtype=float).reshape(-1, 3)
        times, valid, cmd, cost = planner.time_find_best_path(
            case["pose"], case["velocity"], plan, repeats=args.repeats
        )
        expected = case["expected"]
        same = (
            valid == expected["valid"]
            and check.same_command(cmd, expected["cmd"])
            and check.same_cost(cost, expected["cost"])
        )
        group = case_class(case)
        ours[group].append(float(np.median(times)))
        ros[group].append(float(case["ros_time_us"]))
        if not same:
            mismatched[group] += 1

    header = (
        f"{'class':<10} {'cases':>5} {'median us':>10} {'p90 us':>10} {'ROS median us':>14} {'ROS p90 us':>11} "
        f"{'ratio':>6} {'decisions':>10}"
    )
    print(header)
    print("-" * len(header))
    groups = sorted(ours) + ["all"]
    for group in groups:
        if group == "all":
            mine = [t for g in ours for t in ours[g]]
            theirs = [t for g in ros for t in ros[g]]
            bad = sum(mismatched.values())
        else:
            mine, theirs, bad = ours[group], ros[group], mismatched[group]
        median = float(np.median(mine))
        ros_median = float(np.median(theirs))
        decisions = "identical" if bad == 0 else f"{bad} differ"
        print(
            f"{group:<10} {len(mine):>5} {median:>10.1f} {np.percentile(mine, 90):>10.1f} {ros_median:>14.1f} "
            f"{np.percentile(theirs, 90):>11.1f} {median / ros_median:>6.2f} {decisions:>10}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
