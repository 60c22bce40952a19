"""Command line: evaluate an exported model on held-out episodes of the training environment.

Usage::

    scripts/evaluate_sac --model sac_inference/models/sacplanner_polar_v1.pt --episodes 500 --seed 0

Runs ``--episodes`` episodes of the evaluation stream for ``--seed`` (never used in training,
for any seed) at full obstacle difficulty with the deterministic policy, prints the outcome
counts and, as the last line, ``success_rate: X``. Exit status 2 when the model cannot be loaded.
``--moving-obstacles N`` adds up to N moving discs per episode (a different episode stream,
for measuring how the policy copes with dynamics; ``--moving-speed-min/max`` set their speeds).
``--scenarios handover`` (or ``mixed``) runs the hand-over episodes of the training-only
package ``sac_training`` instead. The model's own observation version is used.
``--handover-oblivious-fraction F`` / ``--moving-oblivious-fraction F`` make that share of the
hand-over walkers / moving discs (of the kinds a careful robot can avoid) never yield to the
robot; ``--handover-goal-rules first_free,after_blocked,visible`` sets the hand-over SAC goal
rules drawn per episode.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import torch

from sac_inference.env import EnvConfig
from sac_inference.env_factory import HANDOVER_GOAL_RULES, SCENARIO_SETS
from sac_inference.evaluation import Purpose, evaluate
from sac_inference.policy import ModelLoadError, default_model_path, load_policy


def main(argv: list[str] | None = None) -> int:
    """Parse the arguments, run the evaluation, print the result; returns the exit status."""
    parser = argparse.ArgumentParser(description="Evaluate an exported SACPlanner model on held-out episodes.")
    parser.add_argument("--model", type=Path, default=default_model_path(), help="TorchScript model file (card beside it)")
    parser.add_argument("--episodes", type=int, default=500, help="number of episodes (default 500)")
    parser.add_argument("--seed", type=int, default=0, help="evaluation seed, any integer >= 0 (default 0)")
    parser.add_argument("--threads", type=int, default=1, help="torch threads (default 1)")
    parser.add_argument("--moving-obstacles", type=int, default=0, help="up to this many moving discs per episode (default 0)")
    parser.add_argument("--moving-speed-min", type=float, default=None, help="slowest moving disc, m/s (default 0.2)")
    parser.add_argument("--moving-speed-max", type=float, default=None, help="fastest moving disc, m/s (default 0.8)")
    parser.add_argument("--scenarios", choices=SCENARIO_SETS, default="synthetic", help="episode set (default synthetic)")
    parser.add_argument("--handover-oblivious-fraction", type=float, default=0.0, help="share of hand-over walkers that never yield (default 0)")
    parser.add_argument("--moving-oblivious-fraction", type=float, default=0.0, help="share of moving discs that never yield (default 0)")
    parser.add_argument(
        "--handover-goal-rules", default="first_free,after_blocked", help=f"comma-separated hand-over goal rules of {', '.join(HANDOVER_GOAL_RULES)} (default first_free,after_blocked)"
    )
    args = parser.parse_args(argv)
    for flag in ("handover_oblivious_fraction", "moving_oblivious_fraction"):
        if not 0.0 <= getattr(args, flag) <= 1.0:
            parser.error(f"--{flag.replace('_', '-')} must be in [0, 1], got {getattr(args, flag)}")
    goal_rules = tuple(part.strip() for part in args.handover_goal_rules.split(",") if part.strip())
    if not goal_rules or any(rule not in HANDOVER_GOAL_RULES for rule in goal_rules):
        parser.error(f"--handover-goal-rules must be a comma-separated list of {', '.join(HANDOVER_GOAL_RULES)}, got {args.handover_goal_rules!r}")
    if args.episodes < 1:
        parser.error(f"--episodes must be >= 1, got {args.episodes}")
    if args.seed < 0:
        parser.error(f"--seed must be >= 0, got {args.seed}")
    if args.moving_obstacles < 0:
        parser.error(f"--moving-obstacles must be >= 0, got {args.moving_obstacles}")
    torch.set_num_threads(args.threads)
    try:
        policy = load_policy(args.model)
    except ModelLoadError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    config = dataclasses.replace(
        EnvConfig().with_moving_obstacles(args.moving_obstacles),
        polar=policy.spec,
        scenarios=args.scenarios,
        handover_oblivious_fraction=args.handover_oblivious_fraction,
        handover_goal_rules=goal_rules,
    )
    scenario = {k: v for k, v in (("moving_speed_min", args.moving_speed_min), ("moving_speed_max", args.moving_speed_max)) if v is not None}
    if args.moving_oblivious_fraction > 0.0:
        scenario["moving_oblivious_fraction"] = args.moving_oblivious_fraction
    if scenario:
        config = dataclasses.replace(config, scenario=dataclasses.replace(config.scenario, **scenario))
    started = time.monotonic()
    result = evaluate(lambda im, ve: config.limits.action_from_command(policy.commands(im, ve)), args.episodes, args.seed, Purpose.EVALUATION, config=config)
    print(f"model: {policy.model_id}")
    print(f"episodes: {result.episodes} seed: {args.seed} scenarios: {args.scenarios} moving_obstacles: {args.moving_obstacles} successes: {result.successes} collisions: {result.collisions} timeouts: {result.timeouts}")
    print(f"mean_steps_of_successes: {result.mean_steps:.1f} wall_s: {time.monotonic() - started:.1f}")
    print(f"success_rate: {result.success_rate}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
