"""Batch runs: many (scenario, planner, seed) jobs, each failure recorded, never fatal."""

from __future__ import annotations

import math
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from tqdm import tqdm

from nav_sim.barn import barn_episode, barn_score
from nav_sim.planners.registry import make_planner
from nav_sim.scenario import Scenario, load_scenario
from nav_sim.simulation import Episode, RunResult, Simulation


@dataclass
class Job:
    """One run to do.

    Attributes:
        scenario: built-in name (C1..C4), scenario file path, or "barn:<world>".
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
            episode = barn_episode(int(job.scenario.split(":", 1)[1]), job.seed)
        else:
            if job.scenario not in self._scenarios:
                self._scenarios[job.scenario] = load_scenario(job.scenario)
            episode = self._scenarios[job.scenario].episode(job.seed)
        if job.overrides:
            import dataclasses

            episode.config = dataclasses.replace(episode.config, **job.overrides)
        return episode

    def run(self, job: Job) -> RunResult:
        """Run one job; any error becomes a "failure" result that names it."""
        try:
            episode = self.episode(job)
            sim = Simulation(episode)
            planner = make_planner(job.planner, job.planner_params)
            result = sim.run(planner, planner_name=_label(job))
        except Exception as exc:  # noqa: BLE001 - reported per run, the batch goes on
            detail = "".join(traceback.format_exception_only(type(exc), exc)).strip()
            return RunResult(job.scenario, _label(job), job.seed, "failure", 0.0, message=detail)
        if "optimal_time" in result.meta:
            ot = result.meta["optimal_time"]
            result.meta["score"] = barn_score(result.outcome == "success", result.time, ot) if math.isfinite(ot) else 0.0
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


def _label(job: Job) -> str:
    return job.planner if not job.planner_params else job.planner + "(" + ",".join(
        f"{k}={v}" for k, v in sorted(job.planner_params.items())
    ) + ")"
