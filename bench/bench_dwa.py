#!/usr/bin/env python3
"""Benchmark of the DWA core against the recorded ROS planner times.

For every reference case, times one full planning cycle (updatePlanAndLocalCosts + findBestPath, including
prepare and its distance-grid BFS) inside C++ over a number of repeats, spread over several passes through the set
so that a burst of load on a shared machine does not decide a case, takes the per-case median, and prints per
case class (the `params:` tag) the median and p90 of those medians next to the same figures of the recorded
`ros_time_us`, their ratios, and whether every decision (validity, command, cost) matched the reference.
This prints figures; it is not a test.
"""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from dwa_reference.cases import default_fixture_path, load_dwa_core, make_planner, read_cases
from dwa_reference.compare import same_command, same_cost


def case_class(case: dict[str, Any]) -> str:
    """The case's parameter family from its `params:` tag."""
    for tag in case.get("tags", []):
        if tag.startswith("params:"):
            return tag.split(":", 1)[1]
    return "untagged"


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="?", type=Path, default=None, help="reference file (default: the shared set)")
    parser.add_argument("--repeats", type=int, default=7, help="timed cycles per case and pass (default 7)")
    parser.add_argument("--passes", type=int, default=3, help="passes through the whole set (default 3)")
    args = parser.parse_args(argv)
    path = args.cases if args.cases is not None else default_fixture_path()
    dwa_core = load_dwa_core()

    cases = list(read_cases(path))
    planners = [make_planner(dwa_core, case) for case in cases]
    plans = [np.asarray(case["plan"], dtype=float).reshape(-1, 3) for case in cases]
    samples: list[list[float]] = [[] for _ in cases]
    decisions_match = [True] * len(cases)
    for _ in range(args.passes):
        for index, case in enumerate(cases):
            times, valid, cmd, cost = planners[index].time_find_best_path(
                case["pose"], case["velocity"], plans[index], repeats=args.repeats
            )
            samples[index].extend(float(t) for t in times)
            expected = case["expected"]
            decisions_match[index] = decisions_match[index] and (
                valid == expected["valid"]
                and same_command(cmd, expected["cmd"])
                and same_cost(cost, expected["cost"])
            )

    ours: dict[str, list[float]] = defaultdict(list)
    ros: dict[str, list[float]] = defaultdict(list)
    mismatched: dict[str, int] = defaultdict(int)
    for index, case in enumerate(cases):
        group = case_class(case)
        ours[group].append(float(np.median(samples[index])))
        ros[group].append(float(case["ros_time_us"]))
        if not decisions_match[index]:
            mismatched[group] += 1

    header = (
        f"{'class':<10} {'cases':>5} {'median us':>10} {'p90 us':>10} {'ROS median us':>14} {'ROS p90 us':>11} "
        f"{'ratio':>6} {'p90 ratio':>9} {'decisions':>10}"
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
        p90 = float(np.percentile(mine, 90))
        ros_p90 = float(np.percentile(theirs, 90))
        decisions = "identical" if bad == 0 else f"{bad} differ"
        print(
            f"{group:<10} {len(mine):>5} {median:>10.1f} {p90:>10.1f} {ros_median:>14.1f} {ros_p90:>11.1f} "
            f"{median / ros_median:>6.2f} {p90 / ros_p90:>9.2f} {decisions:>10}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
