"""Validation on several episode streams, so that checkpoint selection sees what the targets measure.

A run's own mixed stream (``training``) says little about the synthetic environment a model is also
judged in: 100 mixed episodes could not tell a stage's actors apart while its synthetic success fell.
The streams, all drawn from the validation purpose (never the evaluation one) and derived from the
run's environment configuration:

* ``training``: the run's own episodes (its scenario set, people and goal rules);
* ``static``: the synthetic scenarios without moving discs;
* ``moving``: the synthetic scenarios with the run's moving discs (count and speeds), all of them
  yielding, as ``scripts/evaluate_sac --moving-obstacles N`` draws them.

The score a run keeps its best actor by is the mean success rate over the streams asked for.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from sac_inference.env import EnvConfig
from sac_inference.evaluation import EvaluationResult, PolicyFn, Purpose, evaluate

VALIDATION_STREAMS = ("training", "static", "moving")
"""Names of the validation streams."""


def parse_streams(text: str) -> tuple[str, ...]:
    """The stream names of a comma-separated list; an empty, unknown or repeated name is a ValueError."""
    streams = tuple(part.strip() for part in text.split(","))
    if not streams or any(s not in VALIDATION_STREAMS for s in streams) or len(set(streams)) != len(streams):
        raise ValueError(
            f"validation streams must be a comma-separated list of distinct names from {', '.join(VALIDATION_STREAMS)}, got {text!r}"
        )
    return streams


def stream_config(env_config: EnvConfig, stream: str) -> EnvConfig:
    """The environment of ``stream``, derived from the run's ``env_config``.

    ``moving`` needs moving discs in ``env_config`` (scenario.moving_obstacles_max > 0).
    """
    if stream == "training":
        return env_config
    if stream == "static":
        return dataclasses.replace(env_config.with_moving_obstacles(0), scenarios="synthetic")
    if stream == "moving":
        if env_config.scenario.moving_obstacles_max <= 0:
            raise ValueError("the moving validation stream needs moving discs in the run (moving_obstacles_max > 0)")
        return dataclasses.replace(
            env_config,
            scenarios="synthetic",
            scenario=dataclasses.replace(env_config.scenario, moving_oblivious_fraction=0.0),
        )
    raise ValueError(f"unknown validation stream {stream!r}; known: {', '.join(VALIDATION_STREAMS)}")


@dataclass
class StreamsResult:
    """Validation results per stream and the score kept for selection.

    Attributes:
        results: stream name -> its result, in the order asked for.
    """

    results: dict[str, EvaluationResult]

    @property
    def score(self) -> float:
        """Mean success rate over the streams."""
        return sum(r.success_rate for r in self.results.values()) / len(self.results)

    @property
    def collisions(self) -> int:
        """Collisions over all streams."""
        return sum(r.collisions for r in self.results.values())

    @property
    def timeouts(self) -> int:
        """Timeouts over all streams."""
        return sum(r.timeouts for r in self.results.values())

    @property
    def mean_return(self) -> float:
        """Mean episode return over the streams (each stream weighs the same)."""
        return sum(r.mean_return for r in self.results.values()) / len(self.results)

    def record(self) -> dict[str, float | int]:
        """Per-stream fields for the training log (``validation_<stream>_success`` and its counts); empty for the
        ``training`` stream alone, whose figures are the log's plain validation fields."""
        if tuple(self.results) == ("training",):
            return {}
        out: dict[str, float | int] = {}
        for name, r in self.results.items():
            out[f"validation_{name}_success"] = r.success_rate
            out[f"validation_{name}_collisions"] = r.collisions
            out[f"validation_{name}_timeouts"] = r.timeouts
        return out

    def describe(self) -> str:
        """One line: the score, then each stream's success."""
        if tuple(self.results) == ("training",):
            return f"{self.score:.3f}"
        parts = ", ".join(f"{name} {r.success_rate:.3f}" for name, r in self.results.items())
        return f"{self.score:.3f} ({parts})"


def validate_streams(
    policy: PolicyFn, streams: tuple[str, ...], episodes: int, seed: int, env_config: EnvConfig
) -> StreamsResult:
    """Run ``episodes`` validation episodes of ``seed`` on each stream with ``policy``."""
    return StreamsResult(
        {s: evaluate(policy, episodes, seed, Purpose.VALIDATION, config=stream_config(env_config, s)) for s in streams}
    )
