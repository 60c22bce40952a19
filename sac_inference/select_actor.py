"""Command line: pick the best of several trained actors on validation episodes.

Usage::

    python -m sac_inference.select_actor results/sac/best_actor.pt results/sac/final_actor.pt \
        --episodes 1000 --seed 7 --copy-to results/sac/selected_actor.pt

Each candidate (a ``best_actor.pt`` / ``final_actor.pt`` training file) runs the same episodes
of the *validation* stream, never the evaluation one, so the evaluation of the exported model
stays held out. The candidate with the highest success rate wins (ties: the first given).
Prints one line per candidate and, last, ``selected: PATH``.
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

import torch

from sac_inference.env import EnvConfig
from sac_inference.evaluation import EvaluationResult, Purpose, evaluate
from sac_inference.export import actor_from_checkpoint, env_config_of


def validate_actor(actor_file: Path, episodes: int, seed: int, env_config: EnvConfig | None = None) -> EvaluationResult:
    """Success of the deterministic actor in ``actor_file`` on ``episodes`` validation episodes of ``seed``.

    The episodes are those of ``env_config`` (default: the environment the actor was trained in).
    """
    env_config = env_config or env_config_of(actor_file)
    actor = actor_from_checkpoint(actor_file, env_config)

    def policy(images, vectors):
        with torch.no_grad():
            return env_config.limits.action_from_command(actor(torch.from_numpy(images), torch.from_numpy(vectors)).numpy())

    return evaluate(policy, episodes, seed, Purpose.VALIDATION, config=env_config)


def select(candidates: list[Path], episodes: int, seed: int) -> tuple[Path, list[EvaluationResult]]:
    """The candidate with the highest validation success (first on ties) and every candidate's result."""
    if not candidates:
        raise ValueError("no candidate actors given")
    results = [validate_actor(path, episodes, seed) for path in candidates]
    best = max(range(len(candidates)), key=lambda i: (results[i].success_rate, -i))
    return candidates[best], results


def main(argv: list[str] | None = None) -> int:
    """Parse the arguments, validate every candidate, print the results; returns the exit status."""
    parser = argparse.ArgumentParser(description="Pick the best trained SACPlanner actor on validation episodes.")
    parser.add_argument("candidates", type=Path, nargs="+", help="best_actor.pt / final_actor.pt files")
    parser.add_argument("--episodes", type=int, default=1000, help="validation episodes per candidate (default 1000)")
    parser.add_argument("--seed", type=int, default=7, help="validation stream seed (default 7)")
    parser.add_argument("--threads", type=int, default=2, help="torch threads (default 2)")
    parser.add_argument("--copy-to", type=Path, default=None, help="copy the selected file here")
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error(f"--episodes must be >= 1, got {args.episodes}")
    missing = [str(p) for p in args.candidates if not p.is_file()]
    if missing:
        print(f"error: candidate file not found: {', '.join(missing)}", file=sys.stderr)
        return 2
    torch.set_num_threads(args.threads)
    best, results = select(args.candidates, args.episodes, args.seed)
    for path, result in zip(args.candidates, results):
        print(f"{path}: success_rate {result.success_rate:.4f} (collisions {result.collisions}, timeouts {result.timeouts})")
    if args.copy_to is not None:
        shutil.copyfile(best, args.copy_to)
    print(f"selected: {best}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
