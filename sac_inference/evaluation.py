"""Episode seeding and policy evaluation in the training environment.

Every episode's scenario is drawn from its own random stream, keyed by (purpose, seed,
episode index). Training, validation (checkpoint selection during training) and evaluation
use different purpose keys, so evaluation episodes are never seen in training, for any seed.
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from sac_inference.env import EnvConfig
from sac_inference.env_factory import make_env


class Purpose(enum.IntEnum):
    """Key that separates the episode streams of training, validation and evaluation."""

    TRAINING = 1
    VALIDATION = 2
    EVALUATION = 3


def episode_rng(purpose: Purpose, seed: int, index: int) -> np.random.Generator:
    """Random generator of episode ``index`` of stream (purpose, seed); seed and index must be >= 0."""
    if seed < 0 or index < 0:
        raise ValueError(f"seed and episode index must be >= 0, got seed={seed} index={index}")
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence([int(purpose), int(seed), int(index)])))


def reset_episode(env: gym.Env, purpose: Purpose, seed: int, index: int) -> tuple[dict[str, np.ndarray], dict]:
    """Reset ``env`` onto episode ``index`` of stream (purpose, seed)."""
    env.np_random = episode_rng(purpose, seed, index)
    return env.reset()


@dataclass
class EvaluationResult:
    """Outcome counts of an evaluation.

    Attributes:
        episodes: number of episodes run.
        successes: episodes that reached the waypoint.
        collisions: episodes that ended in a collision.
        timeouts: episodes truncated at the step limit or lost.
        mean_steps: mean episode length of successful episodes (0 if none).
        mean_return: mean undiscounted episode return.
    """

    episodes: int
    successes: int
    collisions: int
    timeouts: int
    mean_steps: float
    mean_return: float = 0.0

    @property
    def success_rate(self) -> float:
        """Fraction of successful episodes."""
        return self.successes / self.episodes if self.episodes else 0.0


PolicyFn = Callable[[np.ndarray, np.ndarray], np.ndarray]
"""Maps a batch of images (B, C, A, R) and vectors (B, V) to normalised actions (B, 2) in [-1, 1]."""


def evaluate(
    policy: PolicyFn, episodes: int, seed: int, purpose: Purpose = Purpose.EVALUATION, env: gym.Env | None = None, parallel: int = 10, config: EnvConfig | None = None
) -> EvaluationResult:
    """Run ``episodes`` episodes of stream (purpose, seed) at full difficulty with ``policy``.

    The environments are built (env_factory.make_env) from ``config``, else from ``env``'s
    configuration, else from EnvConfig(). Up to ``parallel`` episodes run side by side so the
    policy sees batches; the outcome does not depend on ``parallel`` beyond floating-point
    rounding of batched inference.
    """
    if episodes < 1:
        raise ValueError(f"episodes must be >= 1, got {episodes}")
    config = config or (env.config if env is not None else EnvConfig())
    envs = [make_env(config, difficulty=1.0) for _ in range(min(parallel, episodes))]
    next_index = 0
    active: list[tuple[gym.Env, dict]] = []
    returns = {id(e): 0.0 for e in envs}
    episode_returns: list[float] = []
    for e in envs:
        if next_index < episodes:
            obs, _ = reset_episode(e, purpose, seed, next_index)
            next_index += 1
            active.append((e, obs))
    successes = collisions = timeouts = 0
    success_steps: list[int] = []
    while active:
        images = np.stack([obs["image"] for _, obs in active])
        vectors = np.stack([obs["vector"] for _, obs in active])
        actions = policy(images, vectors)
        still: list[tuple[gym.Env, dict]] = []
        for (e, _), action in zip(active, actions):
            obs, reward, terminated, truncated, info = e.step(np.asarray(action, dtype=np.float32))
            returns[id(e)] += float(reward)
            if terminated or truncated:
                episode_returns.append(returns[id(e)])
                returns[id(e)] = 0.0
                if info["is_success"]:
                    successes += 1
                    success_steps.append(e.steps)
                elif info["collision"]:
                    collisions += 1
                else:
                    timeouts += 1
                if next_index < episodes:
                    obs, _ = reset_episode(e, purpose, seed, next_index)
                    next_index += 1
                    still.append((e, obs))
            else:
                still.append((e, obs))
        active = still
    mean_steps = float(np.mean(success_steps)) if success_steps else 0.0
    return EvaluationResult(episodes, successes, collisions, timeouts, mean_steps, float(np.mean(episode_returns)))
