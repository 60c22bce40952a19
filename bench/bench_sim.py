"""Simulated seconds per wall second for one robot: 360-beam LiDAR, 6 x 6 m local costmap,
one agent (scenario C3 and C4 of the paper, pure-pursuit planner whose time is excluded).

Prints the time per component (LiDAR scan, costmap update, physics step) and the real-time
factors; the last line is ``realtime_factor: X``: simulated seconds per second of this
process's CPU time (the cost on one core, robust when the machine is shared), the planner's
own CPU time excluded, all runs together. The wall-clock factor is printed too. Pin the process to one
core for the wall figure (``taskset -c 0``):

    python bench/bench_sim.py [--runs 6]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from nav_sim.planners.pure_pursuit import PurePursuitPlanner
from nav_sim.scenario import load_scenario
from nav_sim.simulation import Simulation


def component_times(repeats: int = 200) -> dict[str, float]:
    """Mean CPU time (ms) of a scan, a costmap update and a physics step in C3."""
    episode = load_scenario("C3").episode(0)
    sim = Simulation(episode)
    sim.state.x, sim.state.y = 5.0, 5.0
    out: dict[str, list[float]] = {"lidar_scan": [], "costmap_update": [], "physics_step": []}
    for _ in range(repeats):
        t0 = time.process_time()
        sim.take_scan()
        t1 = time.process_time()
        sim.update_costmap()
        t2 = time.process_time()
        sim.command, sim.command_time = (0.0, 0.0), sim.time
        sim.step_physics()
        t3 = time.process_time()
        out["lidar_scan"].append(t1 - t0)
        out["costmap_update"].append(t2 - t1)
        out["physics_step"].append(t3 - t2)
        sim.outcome = None
    return {k: 1e3 * float(np.mean(v)) for k, v in out.items()}


class CpuTimedPlanner:
    """Pure pursuit that also sums its own CPU time (wall-clock planner times overstate it on a
    loaded machine, where the process waits for a core inside a planner call)."""

    def __init__(self) -> None:
        self.inner = PurePursuitPlanner()
        self.name = self.inner.name
        self.cpu = 0.0

    def reset(self, plan: np.ndarray, footprint: np.ndarray) -> None:
        """Reset the planner."""
        self.inner.reset(plan, footprint)

    def set_plan(self, plan: np.ndarray) -> None:
        """Hand over a new plan."""
        self.inner.set_plan(plan)

    def compute(self, inp: object) -> object:
        """One cycle, timed in CPU seconds."""
        c0 = time.process_time()
        try:
            return self.inner.compute(inp)
        finally:
            self.cpu += time.process_time() - c0


def main() -> int:
    """Run the benchmark and print its figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=6, help="runs per scenario")
    args = parser.parse_args()
    comp = component_times()
    physics_rate, lidar_rate, planner_rate = 50.0, 10.0, 5.0
    for name, ms in comp.items():
        print(f"{name}_ms: {ms:.3f}")
    per_second = comp["physics_step"] * physics_rate + comp["lidar_scan"] * lidar_rate + comp["costmap_update"] * planner_rate
    print(f"component_budget_ms_per_sim_s: {per_second:.2f}")
    total_sim = total_wall = total_cpu = total_planner = 0.0
    for name in ("C3", "C4"):
        scenario = load_scenario(name)
        for seed in range(args.runs):
            sim = Simulation(scenario.episode(seed))
            w0, c0 = time.perf_counter(), time.process_time()
            planner_timed = CpuTimedPlanner()
            result = sim.run(planner_timed)
            wall, cpu = time.perf_counter() - w0, time.process_time() - c0
            planner = planner_timed.cpu
            planner_wall = float(result.trace.compute_ms.sum()) / 1e3
            total_sim += result.time
            total_wall += wall - planner_wall
            total_cpu += cpu
            total_planner += planner
            print(
                f"{name} seed {seed}: {result.outcome:9s} sim {result.time:6.2f} s  cpu {cpu:6.3f} s  "
                f"wall {wall:6.3f} s  planner {planner:6.3f} s CPU  factor {result.time / max(cpu - planner, 1e-9):7.1f}"
            )
    print(f"realtime_factor_wall_clock: {total_sim / max(total_wall, 1e-9):.1f}")
    print(f"realtime_factor_with_planner: {total_sim / max(total_cpu, 1e-9):.1f}")
    print(f"realtime_factor: {total_sim / max(total_cpu - total_planner, 1e-9):.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
