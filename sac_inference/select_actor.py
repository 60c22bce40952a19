"""Command line: pick the best of several trained actors on validation episodes.

Usage::

    python -m sac_inference.select_actor results/sac/best_actor.pt results/sac/final_actor.pt \
        --episodes 1000 --seed 7 --copy-to results/sac/selected_actor.pt

Each candidate (a ``best_actor.pt`` / ``final_actor.pt`` training file) runs the same episodes
of the *validation* stream, never the evaluation one, so the evaluation of the exported model
stays held out. The candidate with the highest success rate wins (ties: the first given).
``--streams training,static,moving`` validates each candidate on those streams
(sac_inference.validation_streams) and ranks by the mean success over them.
Prints one line per candidate and, last, ``selected: PATH``.
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

import torch

from sac_inference.env import EnvConfig
from sac_inference.evaluation import EvaluationResult, PolicyFn, Purpose, evaluate
from sac_inference.export import actor_from_checkpoint, env_config_of
from sac_inference.validation_streams import VALIDATION_STREAMS, StreamsResult, parse_streams, validate_streams


def validate_actor(actor_file: Path, episodes: int, seed: int, env_config: EnvConfig | None = None) -> EvaluationResult:
    """Success of the deterministic actor in ``actor_file`` on ``episodes`` validation episodes of ``seed``.

    The episodes are those of ``env_config`` (default: the environment the actor was trained in).
    """
    env_config = env_config or env_config_of(actor_file)
    return evaluate(actor_policy(actor_file, env_config), episodes, seed, Purpose.VALIDATION, config=env_config)


def actor_policy(actor_file: Path, env_config: EnvConfig) -> PolicyFn:
    """The deterministic actor in ``actor_file`` as a batch policy of normalised actions."""
    actor = actor_from_checkpoint(actor_file, env_config)

    def policy(images, vectors):
        with torch.no_grad():
            return env_config.limits.action_from_command(actor(torch.from_numpy(images), torch.from_numpy(vectors)).numpy())

    return policy


def validate_actor_on_streams(actor_file: Path, streams: tuple[str, ...], episodes: int, seed: int) -> StreamsResult:
    """The actor in ``actor_file`` on ``episodes`` validation episodes of ``seed`` in each of ``streams``, derived
    from the environment it was trained in."""
    env_config = env_config_of(actor_file)
    return validate_streams(actor_policy(actor_file, env_config), streams, episodes, seed, env_config)


def select(candidates: list[Path], episodes: int, seed: int, streams: tuple[str, ...] = ("training",)) -> tuple[Path, list[StreamsResult]]:
    """The candidate with the highest mean validation success over ``streams`` (first on ties) and every
    candidate's result."""
    if not candidates:
        raise ValueError("no candidate actors given")
    results = [validate_actor_on_streams(path, streams, episodes, seed) for path in candidates]
    best = max(range(len(candidates)), key=lambda i: (results[i].score, -i))
    return candidates[best], results


def main(argv: list[str] | None = None) -> int:
    """Parse the arguments, validate every candidate, print the results; returns the exit status."""
    parser = argparse.ArgumentParser(description="Pick the best trained SACPlanner actor on validation episodes.")
    parser.add_argument("candidates", type=Path, nargs="+", help="best_actor.pt / final_actor.pt files")
    parser.add_argument("--episodes", type=int, default=1000, help="validation episodes per candidate (default 1000)")
    parser.add_argument("--seed", type=int, default=7, help="validation stream seed (default 7)")
    parser.add_argument("--threads", type=int, default=2, help="torch threads (default 2)")
    parser.add_argument("--copy-to", type=Path, default=None, help="copy the selected file here")
    parser.add_argument(
        "--streams", default="training", help=f"comma-separated validation streams of {', '.join(VALIDATION_STREAMS)} (default training)"
    )
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error(f"--episodes must be >= 1, got {args.episodes}")
    try:
        streams = parse_streams(args.streams)
    except ValueError as error:
        parser.error(str(error))
    missing = [str(p) for p in args.candidates if not p.is_file()]
    if missing:
        print(f"error: candidate file not found: {', '.join(missing)}", file=sys.stderr)
        return 2
    torch.set_num_threads(args.threads)
    try:
        best, results = select(args.candidates, args.episodes, args.seed, streams)
    except ValueError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    for path, result in zip(args.candidates, results):
        detail = "" if streams == ("training",) else " [" + ", ".join(f"{n} {r.success_rate:.4f}" for n, r in result.results.items()) + "]"
        print(f"{path}: success_rate {result.score:.4f}{detail} (collisions {result.collisions}, timeouts {result.timeouts})")
    if args.copy_to is not None:
        shutil.copyfile(best, args.copy_to)
    print(f"selected: {best}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
