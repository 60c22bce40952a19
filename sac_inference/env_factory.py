"""Builds the training environment an EnvConfig asks for.

``synthetic`` episodes come from this package (env.py). The hand-over episodes (``handover``
and ``mixed``) need the simulator's LiDAR, costmap and planner code, so they live in the
training-only package ``sac_training``, imported here only when asked for: the inference
runtime (observation, frame history, policy, service handler) never loads it.
"""

from __future__ import annotations

import importlib

import gymnasium as gym

from sac_inference.env import EnvConfig, SacPlannerEnv

SCENARIO_SETS = ("synthetic", "handover", "mixed")
"""Values of EnvConfig.scenarios."""

HANDOVER_GOAL_RULES = ("first_free", "after_blocked", "visible")
"""Values of EnvConfig.handover_goal_rules (sac_training.waypoints.GOAL_RULES, named here so that options can be
checked without loading the training package)."""


def make_env(config: EnvConfig | None = None, difficulty: float = 1.0) -> gym.Env:
    """A fresh environment for ``config`` (default EnvConfig()) at ``difficulty``.

    Raises:
        ValueError: unknown ``config.scenarios``.
        RuntimeError: hand-over episodes asked for but ``sac_training`` cannot be imported.
    """
    config = config or EnvConfig()
    if config.scenarios not in SCENARIO_SETS:
        raise ValueError(f"unknown scenario set {config.scenarios!r}; known: {', '.join(SCENARIO_SETS)}")
    if config.scenarios == "synthetic":
        return SacPlannerEnv(config, difficulty)
    try:
        module = importlib.import_module("sac_training.handover_env")
    except ImportError as error:
        raise RuntimeError(f"scenario set {config.scenarios!r} needs the training-only package sac_training (and nav_sim): {error}") from error
    return module.make_env(config, difficulty)
