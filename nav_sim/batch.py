"""Batch runs: many (scenario, planner, seed) jobs, each failure recorded, never fatal.

Jobs run one after the other, or in worker processes (``workers`` > 1): each job is independent
and seeded, so the results are the same either way and come back in the order of the jobs.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import sys
import time
import traceback
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from tqdm import tqdm

from nav_sim.barn import barn_episode, barn_score, parse_barn_scenario, traversal_time
from nav_sim.planners.registry import make_planner
from nav_sim.scenario import Scenario, load_scenario
from nav_sim.simulation import Episode, RunResult, Simulation


@dataclass
class Job:
    """One run to do.

    Attributes:
        scenario: built-in name (C1..C4), scenario file path, or "barn:<world>[:people=<n>]".
        planner: planner name or module:attribute.
        seed: run seed.
        planner_params: keyword arguments of the planner.
        overrides: SimConfig field overrides (e.g. replan_period).
    """

    scenario: str
    planner: str
    seed: int
    planner_params: dict[str, Any] = field(default_factory=dict)
    overrides: dict[str, Any] = field(default_factory=dict)


class BatchRunner:
    """Runs jobs, caching loaded scenarios.

    Args:
        workers: number of worker processes; 1 runs the jobs in this process.
    """

    def __init__(self, workers: int = 1) -> None:
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self.workers = workers
        self._scenarios: dict[str, Scenario] = {}

    def scenario(self, name: str) -> Scenario:
        """The loaded scenario of a job (cached)."""
        if name not in self._scenarios:
            self._scenarios[name] = load_scenario(name)
        return self._scenarios[name]

    def episode(self, job: Job) -> Episode:
        """Build the episode of a job (raises on bad scenario input)."""
        if job.scenario.startswith("barn:"):
            world, people = parse_barn_scenario(job.scenario)
            episode = barn_episode(world, job.seed, people=people)
        else:
            episode = self.scenario(job.scenario).episode(job.seed)
        if job.overrides:
            import dataclasses

            episode.config = dataclasses.replace(episode.config, **job.overrides)
        return episode

    def run(self, job: Job) -> RunResult:
        """Run one job; any error becomes a "failure" result that names it.

        The result's ``meta`` gets ``wall_s`` and ``cpu_s``, the run's wall-clock and CPU time,
        and for BARN worlds ``traversal_time`` and ``score``.
        """
        wall, cpu = time.perf_counter(), time.process_time()
        try:
            episode = self.episode(job)
            sim = Simulation(episode)
            planner = make_planner(job.planner, self.planner_params(job))
            result = sim.run(planner, planner_name=job_label(job))
        except Exception as exc:  # noqa: BLE001 - reported per run, the batch goes on
            detail = "".join(traceback.format_exception_only(type(exc), exc)).strip()
            return RunResult(job.scenario, job_label(job), job.seed, "failure", 0.0, message=detail)
        if "optimal_time" in result.meta:
            ot = result.meta["optimal_time"]
            states = result.trace.states if result.trace is not None else np.zeros((0, 6))
            at = traversal_time(states, result.time)
            result.meta["traversal_time"] = at
            result.meta["score"] = barn_score(result.outcome == "success", at, ot) if math.isfinite(ot) else 0.0
        result.meta["wall_s"] = time.perf_counter() - wall
        result.meta["cpu_s"] = time.process_time() - cpu
        return result

    def planner_params(self, job: Job) -> dict[str, Any]:
        """The planner's parameters: the scenario's for this planner, overridden by the job's."""
        if job.scenario.startswith("barn:"):
            return dict(job.planner_params)
        return {**self.scenario(job.scenario).planner_params.get(job.planner, {}), **job.planner_params}

    def run_all(
        self,
        jobs: Iterable[Job],
        progress: bool = True,
        on_result: Callable[[RunResult], None] | None = None,
        description: str = "runs",
    ) -> list[RunResult]:
        """Run every job (with a progress bar); ``on_result`` sees each result as it comes."""
        jobs = list(jobs)
        results = []
        bar = tqdm(total=len(jobs), desc=description, unit="run", disable=not progress, dynamic_ncols=True)
        with bar:
            for job, result in zip(jobs, self._results(jobs), strict=True):
                results.append(result)
                bar.update(1)
                bar.set_postfix_str(f"{job.scenario} seed {job.seed}: {result.outcome}")
                if on_result:
                    on_result(result)
        return results

    def _results(self, jobs: list[Job]) -> Iterator[RunResult]:
        if self.workers == 1 or len(jobs) < 2:
            yield from map(self.run, jobs)
            return
        # Fresh interpreters (not forks): the planners' thread pools do not survive a fork.
        context = multiprocessing.get_context("spawn")
        with context.Pool(min(self.workers, len(jobs)), initializer=_start_worker) as pool:
            yield from pool.imap(_run_in_worker, jobs)


_WORKER_RUNNER: BatchRunner | None = None


def _start_worker() -> None:
    """Worker set-up: one compute thread per process (the processes share the cores)."""
    global _WORKER_RUNNER
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    torch = sys.modules.get("torch")
    if torch is not None:
        torch.set_num_threads(1)
    _WORKER_RUNNER = BatchRunner()


def _run_in_worker(job: Job) -> RunResult:
    assert _WORKER_RUNNER is not None
    return _WORKER_RUNNER.run(job)


def job_label(job: Job) -> str:
    """The planner label of a job's results: the planner name, with its parameters if any."""
    return job.planner if not job.planner_params else job.planner + "(" + ",".join(
        f"{k}={v}" for k, v in sorted(job.planner_params.items())
    ) + ")"
