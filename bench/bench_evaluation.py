"""What `make run` costs: CPU time of one run per scenario and planner, and the estimate for the
whole table (C1-C4 x planners x seeds) on the given number of cores.

Runs, in this process, seed 0 of every scenario (C1-C4) with each planner that is available
(default: dwa sac hybrid; the others are reported and skipped), and prints each run's CPU and
wall time, then per planner the mean CPU time per simulated second. The estimate charges every
run of the table with the CPU time of that planner's runs here (so a scenario where seed 0 ends
early is charged as such), divided by the cores. The last line is ``estimated_make_run_s: X``
(CPU-bound estimate, without start-up and figures). CPU time, because the development machine
is shared and wall-clock figures swing with its load:

    python bench/bench_evaluation.py [--planner dwa --planner sac ...] [--seeds 10] [--cores 2]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from nav_sim.batch import BatchRunner, Job
from nav_sim.planners.dwa_adapter import PlannerUnavailable
from nav_sim.planners.registry import make_planner
from nav_sim.scenario import BUILT_IN


def main() -> int:
    """Measure and print; see the module doc."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planner", action="append", default=None)
    parser.add_argument("--seeds", type=int, default=10, help="seeds per scenario and planner of the estimated table")
    parser.add_argument("--cores", type=int, default=2)
    args = parser.parse_args()
    planners = []
    for name in args.planner or ["dwa", "sac", "hybrid"]:
        try:
            make_planner(name)
            planners.append(name)
        except (PlannerUnavailable, ValueError, TypeError) as exc:
            print(f"skipping planner '{name}': {exc}")
    if not planners:
        print("no planner available")
        return 1
    runner = BatchRunner()
    total_cpu = 0.0
    for planner in planners:
        cpu = sim_time = 0.0
        for scenario in BUILT_IN:
            result = runner.run(Job(scenario, planner, 0))
            c, w = result.meta["cpu_s"], result.meta["wall_s"]
            cpu += c
            sim_time += result.time
            print(f"{scenario} {planner}: {result.outcome} at {result.time:.1f} s simulated, {c:.2f} s CPU, {w:.2f} s wall")
        print(f"{planner}: {1e3 * cpu / max(sim_time, 1e-9):.1f} ms CPU per simulated second")
        total_cpu += cpu * args.seeds
    print(f"table: {len(BUILT_IN)} scenarios x {len(planners)} planners x {args.seeds} seeds, {total_cpu:.0f} s CPU")
    print(f"estimated_make_run_s: {total_cpu / args.cores:.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
