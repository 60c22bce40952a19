"""Batch runs: many (scenario, planner, seed) jobs, each failure recorded, never fatal."""

from __future__ import annotations

import math
import time
import traceback
from collections.abc import Callable, Iterable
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
    """Runs jobs one after the other, caching loaded scenarios."""

    def __init__(self) -> None:
        self._scenarios: dict[str, Scenario] = {}

    def episode(self, job: Job) -> Episode:
        """Build the episode of a job (raises on bad scenario input)."""
        if job.scenario.startswith("barn:"):
            world, people = parse_barn_scenario(job.scenario)
            episode = barn_episode(world, job.seed, people=people)
        else:
            if job.scenario not in self._scenarios:
                self._scenarios[job.scenario] = load_scenario(job.scenario)
            episode = self._scenarios[job.scenario].episode(job.seed)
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
            planner = make_planner(job.planner, job.planner_params)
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
        bar = tqdm(jobs, desc=description, unit="run", disable=not progress, dynamic_ncols=True)
        for job in bar:
            result = self.run(job)
            results.append(result)
            bar.set_postfix_str(f"{job.scenario} seed {job.seed}: {result.outcome}")
            if on_result:
                on_result(result)
        return results


def job_label(job: Job) -> str:
    """The planner label of a job's results: the planner name, with its parameters if any."""
    return job.planner if not job.planner_params else job.planner + "(" + ",".join(
        f"{k}={v}" for k, v in sorted(job.planner_params.items())
    ) + ")"
