"""Episode soak: many simulated episodes in one process, watching for crashes and memory growth.

The episodes mix the paper's scenarios C1-C4 and BARN worlds, in a fixed order given by a seed.
Each episode runs without its per-step trace, and nothing of it is kept but the outcome and a
window's planner latencies (dropped once the window's percentiles are taken), so the process's
resident memory after a warm-up should stay flat; growth means something leaks (in the simulator,
the planner or a bound C++ core). The planner's per-cycle latency is summarised per window of
consecutive episodes, so a latency that drifts upward over the soak shows: as wall time (what
the simulator records) and as the CPU time of the calling thread, which a machine shared with other
work does not inflate.
"""

from __future__ import annotations

import gc
import os
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from nav_sim.barn import NUM_WORLDS
from nav_sim.batch import BatchRunner, Job
from nav_sim.planners.registry import make_planner
from nav_sim.simulation import Simulation

PAPER_SCENARIOS = ("C1", "C2", "C3", "C4")


def resident_kib() -> int:
    """Resident set size (KiB) of this process, from /proc/self/status, after a full garbage collection.

    An episode leaves reference cycles (planner, simulation and trace objects) that Python's
    generational collector frees only now and then; without the collection the samples would
    follow its schedule (50 DWA episodes: +14 % without, +0.2 % with), not what stays alive.
    Memory that survives a full collection is what a leak would hold.
    """
    gc.collect()
    with open(f"/proc/{os.getpid()}/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS line in /proc/self/status")


def soak_jobs(episodes: int, planner: str, seed: int = 0, barn_share: float = 0.5) -> list[Job]:
    """``episodes`` jobs: BARN worlds (a ``barn_share`` of them) and C1-C4 in a shuffled order."""
    rng = np.random.default_rng(seed)
    jobs = []
    for i in range(episodes):
        if rng.random() < barn_share:
            jobs.append(Job(f"barn:{int(rng.integers(NUM_WORLDS))}", planner, int(rng.integers(1_000_000))))
        else:
            jobs.append(Job(PAPER_SCENARIOS[i % len(PAPER_SCENARIOS)], planner, int(rng.integers(1_000_000))))
    return jobs


@dataclass(frozen=True)
class LatencyWindow:
    """Planner latency (wall time of one ``compute`` call) over a window of consecutive episodes.

    Attributes:
        first_episode: index of the window's first episode.
        episodes: episodes in the window.
        cycles: planner cycles in the window.
        p50_ms, p99_ms, max_ms: percentiles of the per-cycle wall time (ms).
        cpu_p50_ms, cpu_p99_ms: percentiles of the per-cycle CPU time of the calling thread (ms).
    """

    first_episode: int
    episodes: int
    cycles: int
    p50_ms: float
    p99_ms: float
    max_ms: float
    cpu_p50_ms: float
    cpu_p99_ms: float


class CpuTimedPlanner:
    """Wraps a planner and records the calling thread's CPU time of each ``compute`` call (ms)."""

    def __init__(self, planner: Any) -> None:
        self.planner = planner
        self.name = getattr(planner, "name", type(planner).__name__)
        self.cpu_ms: list[float] = []

    def reset(self, plan: np.ndarray, footprint: np.ndarray) -> None:
        """As the wrapped planner's."""
        self.planner.reset(plan, footprint)

    def set_plan(self, plan: np.ndarray) -> None:
        """As the wrapped planner's."""
        self.planner.set_plan(plan)

    def compute(self, inp: Any) -> Any:
        """The wrapped planner's answer; its CPU time is appended to ``cpu_ms``."""
        start = time.thread_time_ns()
        try:
            return self.planner.compute(inp)
        finally:
            self.cpu_ms.append((time.thread_time_ns() - start) * 1e-6)


@dataclass
class SoakReport:
    """What a soak measured.

    Attributes:
        episodes: episodes run.
        outcomes: count per outcome ("success", "collision", "timeout", "failure").
        failures: "scenario seed: message" of every episode that ended in "failure".
        rss_kib: (episodes done, resident KiB) samples, the first before any episode.
        warmup: episodes before the memory baseline.
        wall_s: wall time of the whole soak.
        latency: per-cycle planner latency of each window of consecutive episodes, in order.
    """

    episodes: int = 0
    outcomes: Counter = field(default_factory=Counter)
    failures: list[str] = field(default_factory=list)
    rss_kib: list[tuple[int, int]] = field(default_factory=list)
    warmup: int = 0
    wall_s: float = 0.0
    latency: list[LatencyWindow] = field(default_factory=list)

    @property
    def baseline_kib(self) -> int:
        """Resident memory once the warm-up episodes are done."""
        return next(kib for done, kib in self.rss_kib if done >= self.warmup)

    @property
    def growth(self) -> float:
        """Relative resident memory growth from the baseline to the end (0.05 = 5 %)."""
        return self.rss_kib[-1][1] / self.baseline_kib - 1.0

    def summary(self) -> str:
        """A few lines for a terminal."""
        outcomes = ", ".join(f"{k} {v}" for k, v in sorted(self.outcomes.items()))
        return (
            f"{self.episodes} episodes in {self.wall_s:.0f} s: {outcomes}\n"
            f"RSS: start {self.rss_kib[0][1] / 1024:.1f} MiB, after {self.warmup} warm-up episodes "
            f"{self.baseline_kib / 1024:.1f} MiB, end {self.rss_kib[-1][1] / 1024:.1f} MiB "
            f"(growth {100 * self.growth:+.2f} %)"
            + "".join(
                f"\n  latency episodes {w.first_episode}-{w.first_episode + w.episodes - 1}: {w.cycles} cycles, "
                f"wall p50 {w.p50_ms:.2f} ms, p99 {w.p99_ms:.2f} ms, max {w.max_ms:.1f} ms; "
                f"CPU p50 {w.cpu_p50_ms:.2f} ms, p99 {w.cpu_p99_ms:.2f} ms"
                for w in self.latency
            )
        )


def _latency_window(first_episode: int, episodes: int, wall: list[np.ndarray], cpu: list[float]) -> LatencyWindow | None:
    """Percentiles of the latencies of one window (None when it holds no planner cycle)."""
    ms = np.concatenate(wall) if wall else np.empty(0)
    if ms.size == 0 or not cpu:
        return None
    p50, p99 = np.percentile(ms, [50, 99])
    cpu_p50, cpu_p99 = np.percentile(np.asarray(cpu), [50, 99])
    return LatencyWindow(first_episode, episodes, int(ms.size), float(p50), float(p99), float(ms.max()),
                         float(cpu_p50), float(cpu_p99))


def run_soak(
    jobs: list[Job],
    warmup: int,
    overrides: dict[str, Any] | None = None,
    on_episode: Callable[[int, str, str], None] | None = None,
    window: int = 50,
    on_window: Callable[[LatencyWindow], None] | None = None,
) -> SoakReport:
    """Run every job in this process, without traces, sampling resident memory after each.

    Args:
        jobs: the episodes (see soak_jobs).
        warmup: episodes run before the memory baseline is taken (< len(jobs)).
        overrides: SimConfig overrides for every episode (e.g. a shorter time_limit).
        on_episode: called with (index, job label, outcome) after each episode.
        window: episodes per latency window (the last window may be shorter).
        on_window: called with each latency window once it is complete.

    An exception inside an episode (simulator or planner) is recorded as a "failure", never raised.
    """
    if not 0 <= warmup < len(jobs):
        raise ValueError(f"warmup must be in [0, {len(jobs)}), got {warmup}")
    if window < 1:
        raise ValueError(f"window must be >= 1 episode, got {window}")
    runner = BatchRunner()
    report = SoakReport(warmup=warmup)
    report.rss_kib.append((0, resident_kib()))
    started = time.monotonic()
    chunks: list[np.ndarray] = []
    cpu_ms: list[float] = []
    window_start = 0
    for index, job in enumerate(jobs):
        if overrides:
            job = Job(job.scenario, job.planner, job.seed, job.planner_params, {**job.overrides, **overrides})
        try:
            sim = Simulation(runner.episode(job))
            sim.record = False
            planner = CpuTimedPlanner(make_planner(job.planner, job.planner_params))
            outcome = sim.run(planner, planner_name=job.planner)
            label, message = outcome.outcome, outcome.message
            if outcome.trace is not None:
                chunks.append(outcome.trace.compute_ms)
                cpu_ms.extend(planner.cpu_ms)
            del sim, outcome, planner
        except Exception as error:  # noqa: BLE001 - a soak records every failure and goes on
            label, message = "failure", f"{type(error).__name__}: {error}"
        report.outcomes[label] += 1
        if label == "failure":
            report.failures.append(f"{job.scenario} seed {job.seed}: {message}")
        report.episodes += 1
        if index + 1 - window_start == window or index + 1 == len(jobs):
            summary = _latency_window(window_start, index + 1 - window_start, chunks, cpu_ms)
            if summary is not None:
                report.latency.append(summary)
                if on_window:
                    on_window(summary)
            chunks, cpu_ms, window_start = [], [], index + 1
        report.rss_kib.append((index + 1, resident_kib()))
        if on_episode:
            on_episode(index, f"{job.scenario} seed {job.seed}", label)
    report.wall_s = time.monotonic() - started
    return report
