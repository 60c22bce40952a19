"""Episode soak through the bound planner cores: BARN and C1-C4 mixed, in one process.

Runs ``--episodes`` simulated episodes (default 1000) with ``--planner`` (default dwa, the bound
DWA core), and reports the outcomes, every episode that failed (an exception in the simulator or
the planner), and the process's resident memory after ``--warmup`` episodes and at the end.
Exits 1 on a failed episode or memory growth over ``--max-growth`` (5 %). Not a CI test (CI runs
the 50-episode version in test/python/nav_sim/test_soak.py). Example:

    nice -n 10 python bench/soak_episodes.py --episodes 1000
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

from nav_sim.soak import run_soak, soak_jobs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--warmup", type=int, default=50)
    parser.add_argument("--planner", default="dwa", help="planner name or module:attribute (nav_sim's registry)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the episode order and the episodes' seeds")
    parser.add_argument("--barn-share", type=float, default=0.5, help="share of BARN episodes (the rest cycle C1-C4)")
    parser.add_argument("--time-limit", type=float, default=None, help="simulated seconds per episode (default: each scenario's)")
    parser.add_argument("--max-growth", type=float, default=0.05)
    parser.add_argument("--json", type=Path, default=None, help="also write the figures to this file")
    args = parser.parse_args(argv)
    jobs = soak_jobs(args.episodes, args.planner, args.seed, args.barn_share)
    overrides = {"time_limit": args.time_limit} if args.time_limit else None

    def progress(index: int, label: str, outcome: str) -> None:
        if (index + 1) % 25 == 0 or outcome == "failure":
            print(f"  {index + 1}/{len(jobs)} {label}: {outcome}", flush=True)

    report = run_soak(jobs, args.warmup, overrides, progress)
    print(report.summary())
    for failure in report.failures:
        print(f"FAILED: {failure}")
    if args.json:
        args.json.write_text(json.dumps({
            "episodes": report.episodes, "outcomes": dict(report.outcomes), "failures": report.failures,
            "rss_kib": report.rss_kib, "warmup": report.warmup, "growth": report.growth, "wall_s": report.wall_s,
        }, indent=2))
    ok = not report.failures and report.growth < args.max_growth
    print("soak: " + ("ok" if ok else "NOT ok"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
