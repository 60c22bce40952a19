"""Episode soak through the bound planner cores: BARN and C1-C4 mixed, in one process.

Runs ``--episodes`` simulated episodes (default 1000) with ``--planner`` (default dwa, the bound
DWA core; ``hybrid`` is the bound hybrid core with DWA and the in-process SAC model), and reports
the outcomes, every episode that failed (an exception in the simulator or the planner), the
process's resident memory after ``--warmup`` episodes and at the end, and the planner's per-cycle
latency (p50/p99, wall and CPU time) per window of ``--window`` episodes with the drift of the window
p99 after the warm-up (median of the last third of the windows against the first third). Exits 1 on
a failed episode, memory growth over ``--max-growth`` (5 %) or a drift of the CPU-time p99 over
``--max-drift`` (50 %); the wall-time drift is reported, not judged (on a shared machine it follows
the machine's load).
Not a CI test (CI runs the 50-episode version in test/python/nav_sim/test_soak.py). Examples:

    nice -n 10 python bench/soak_episodes.py --episodes 1000
    nice -n 10 python bench/soak_episodes.py --episodes 1000 --planner hybrid --json hybrid_soak.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
for folder in (REPO_ROOT, REPO_ROOT / "bench"):
    sys.path.insert(0, str(folder))

from soak_common import drift, resident_kib

from nav_sim.soak import LatencyWindow, run_soak, soak_jobs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--warmup", type=int, default=50)
    parser.add_argument("--planner", default="dwa", help="planner name or module:attribute (nav_sim's registry)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the episode order and the episodes' seeds")
    parser.add_argument("--barn-share", type=float, default=0.5, help="share of BARN episodes (the rest cycle C1-C4)")
    parser.add_argument("--time-limit", type=float, default=None, help="simulated seconds per episode (default: each scenario's)")
    parser.add_argument("--max-growth", type=float, default=0.05)
    parser.add_argument("--window", type=int, default=50, help="episodes per latency window")
    parser.add_argument("--max-drift", type=float, default=0.5, help="limit of the window p99 drift after the warm-up")
    parser.add_argument("--json", type=Path, default=None, help="also write the figures to this file")
    args = parser.parse_args(argv)
    jobs = soak_jobs(args.episodes, args.planner, args.seed, args.barn_share)
    overrides = {"time_limit": args.time_limit} if args.time_limit else None

    def progress(index: int, label: str, outcome: str) -> None:
        if (index + 1) % 10 == 0 or outcome == "failure":
            print(f"  {index + 1}/{len(jobs)} {label}: {outcome}; RSS {resident_kib() / 1024:.1f} MiB", flush=True)

    def window_done(w: LatencyWindow) -> None:
        print(f"  latency episodes {w.first_episode}-{w.first_episode + w.episodes - 1}: {w.cycles} cycles, wall p50 "
              f"{w.p50_ms:.2f} ms, p99 {w.p99_ms:.2f} ms; CPU p50 {w.cpu_p50_ms:.2f} ms, p99 {w.cpu_p99_ms:.2f} ms",
              flush=True)

    report = run_soak(jobs, args.warmup, overrides, progress, window=args.window, on_window=window_done)
    print(report.summary())
    measured = [w for w in report.latency if w.first_episode >= args.warmup]
    drifts = {key: drift([getattr(w, key) for w in measured]) if measured else 0.0
              for key in ("cpu_p99_ms", "cpu_p50_ms", "p99_ms", "p50_ms")}
    print(f"latency drift after the warm-up ({len(measured)} windows): CPU p99 {100 * drifts['cpu_p99_ms']:+.1f} %, "
          f"CPU p50 {100 * drifts['cpu_p50_ms']:+.1f} %, wall p99 {100 * drifts['p99_ms']:+.1f} %, "
          f"wall p50 {100 * drifts['p50_ms']:+.1f} %")
    for failure in report.failures:
        print(f"FAILED: {failure}")
    if args.json:
        args.json.write_text(json.dumps({
            "episodes": report.episodes, "outcomes": dict(report.outcomes), "failures": report.failures,
            "rss_kib": report.rss_kib, "warmup": report.warmup, "growth": report.growth, "wall_s": report.wall_s,
            "planner": args.planner, "latency_windows": [vars(w) for w in report.latency],
            "drift": drifts,
        }, indent=2))
    ok = not report.failures and report.growth < args.max_growth and drifts["cpu_p99_ms"] < args.max_drift
    print("soak: " + ("ok" if ok else "NOT ok"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
