"""Soft Actor-Critic with DrQ/RAD image augmentation for SACPlanner, in one readable file.

Run ``python -m sac_inference.train --help`` for the options. The structure follows DrQ:
the critic owns the image encoder and trains it; the actor reads the encoder's features
detached; the soft Q target is averaged over ``drq_k`` augmented next observations and the
critic loss summed over ``drq_m`` augmented observations (``drq_k = drq_m = 1`` is RAD).
Augmentation is a random shift: the angle axis is padded circularly (a shift rotates the
scene by whole bins), the range axis by replicating the edge bins.

Outputs, in ``output_dir``: ``log.jsonl`` (one JSON record per log interval and validation),
``checkpoint.pt`` (+ ``replay.npz``) for ``--resume``, ``best_actor.pt`` (the actor with the
highest validation success so far), ``final_actor.pt`` and ``learning_curve.png`` (success
and return against environment steps, training and validation, redrawn at every validation).

The observation (``--observation-version polar-v1|polar-v2``, ``--history-frames``) and the
episodes (``--scenarios synthetic|handover|mixed``, ``--handover-fraction``,
``--handover-oblivious-fraction``, ``--moving-oblivious-fraction``, ``--handover-goal-rules``)
are options; they are saved with every actor, so export and selection rebuild the same
network and environment.

CPU threads: torch's OpenMP workers busy-wait between operations. On a dedicated 2-core
machine that is twice as fast as ``OMP_WAIT_POLICY=PASSIVE`` (measured 42 vs 21 updates/s);
when other work shares the cores, the spinning workers stall each other (measured 1.5
updates/s), and ``OMP_WAIT_POLICY=PASSIVE`` in the environment, or ``--torch-threads 1``,
is the faster choice.
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import json
import math
import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from tqdm import tqdm

from sac_inference.env import EnvConfig
from sac_inference.env_factory import HANDOVER_GOAL_RULES, SCENARIO_SETS, make_env
from sac_inference.evaluation import Purpose, reset_episode
from sac_inference.learning_curve import plot_learning_curve
from sac_inference.networks import ENCODER_CHANNELS, ActorHead, DeterministicActor, TwinCritic
from sac_inference.observation import OBSERVATION_VERSIONS, POLAR_V1, VECTOR_SIZE
from sac_inference.validation_streams import parse_streams, validate_streams


@dataclass
class TrainOptions:
    """Options of a training run.

    Attributes:
        seed: seed of the networks, the action noise and the training episode stream.
        total_env_steps: environment steps over all parallel environments.
        max_wall_minutes: training stops early once this much wall time (minutes, resumed runs included) has passed.
        num_envs: environments stepped side by side (one batched policy call per round).
        learning_starts: env steps of uniformly random actions before updates begin.
        updates_per_env_step: gradient updates per environment step (may be fractional).
        buffer_size: replay capacity in transitions.
        batch_size: transitions per update.
        gamma: discount factor.
        n_step: rewards summed per stored transition (n-step returns; 1 is plain SAC).
        critic_tau: soft target update rate of the Q heads.
        encoder_tau: soft target update rate of the encoder.
        target_update_every: updates between target updates.
        actor_update_every: updates between actor (and temperature) updates.
        critic_lr: Adam learning rate of the critic and encoder.
        actor_lr: Adam learning rate of the actor.
        alpha_lr: Adam learning rate of the temperature.
        initial_alpha: initial entropy temperature.
        target_entropy: target policy entropy (None: minus the action dimension).
        final_target_entropy: target entropy after the anneal (None: no anneal). A lower target makes the
            stochastic policy that collects data closer to the deterministic mean that is exported, so training
            meets (and learns to leave) the poses where the mean command comes to rest.
        entropy_anneal_start: env step at which the target entropy starts moving linearly to final_target_entropy.
        entropy_anneal_env_steps: env steps the anneal takes.
        hidden: width of the MLP hidden layers.
        feature_dim: size of the encoder output.
        encoder_channels: output channels of the encoder's stride-2 convolutions (flag: comma-separated, ``8,16,32``).
        augment_pad: random shift amplitude in bins (0 disables augmentation).
        drq_k: augmented next observations averaged in the Q target.
        drq_m: augmented observations in the critic loss.
        moving_obstacles_max: moving discs per synthetic scenario at full difficulty (0: static worlds only; see scenario.py).
        moving_speed_min: slowest moving disc (m/s) of the synthetic scenarios.
        moving_speed_max: fastest moving disc (m/s) of the synthetic scenarios.
        observation_version: ``polar-v1`` (one cost frame) or ``polar-v2`` (history_frames cost frames).
        history_frames: cost frames of a ``polar-v2`` observation (current one included), one control period apart.
        scenarios: ``synthetic`` (sac_inference.scenario), ``handover`` (sac_training's hand-over worlds) or ``mixed``.
        handover_fraction: share of hand-over episodes when scenarios is ``mixed``.
        handover_oblivious_fraction: chance that a hand-over walker of an avoidable kind never yields to the robot
            (head-on walkers that stop for good on the plan ahead of it, crossing walkers that pass before it gets
            there; see sac_training.people). 0: every person yields, the episodes are exactly those without the option.
        moving_oblivious_fraction: the same for the moving discs of the synthetic scenarios (sac_inference.scenario).
        handover_goal_rules: comma-separated SAC goal rules of the hand-over episodes, one drawn per episode:
            ``first_free``, ``after_blocked``, ``visible`` (the hybrid's farthest waypoint in sight).
        plot: redraw ``learning_curve.png`` at every validation and at the end.
        curriculum_start: obstacle difficulty at the start of training.
        curriculum_env_steps: env steps over which difficulty rises linearly to 1.
        validate_every: env steps between validation runs.
        validation_episodes: episodes per validation run and stream (validation purpose, never the evaluation one).
        validation_streams: comma-separated validation streams (sac_inference.validation_streams): ``training`` (the
            run's own episodes), ``static`` (synthetic, no moving discs), ``moving`` (synthetic with the run's moving
            discs, all yielding). The best actor is the one with the highest mean success over them.
        checkpoint_every: env steps between checkpoints.
        log_every: env steps between log records.
        torch_threads: torch intra-op threads.
        output_dir: folder for logs, checkpoints and actors.
        save_replay: store the replay buffer beside the checkpoint so resume continues exactly.
        progress: show a tqdm progress bar.
        init_from: exported model (``.pt`` with its card), or an actor saved by a training run (``best_actor.pt``,
            ``final_actor.pt``), whose encoder and actor start the run ('' starts from random weights). A ``polar-v1`` model can start a ``polar-v2`` run: its cost and goal channels keep
            their weights and the history channels start at zero, so the new network first acts exactly as the
            old one. Encoder channels, feature size and hidden width must match.
        critic_warmup_updates: first updates (after learning_starts) that train only the Q heads, with the encoder,
            the actor and the temperature frozen, so that a fresh critic learns the started policy's values before
            it steers the actor. With init_from, the env steps before learning_starts use the started policy's
            samples instead of uniform random actions.
        anchor_weight: weight of a term in the actor loss that keeps the deterministic action near the one the
            started policy (init_from, kept frozen) gives on the same replayed observation: anchor_weight times the
            mean squared difference of the two squashed actions (normalised actions, so at most 8). It stops the
            first updates against a young critic, and the encoder drifting under the critic loss, from pulling a
            good started policy away from what it could already do; where the critic's gradient is steeper than
            the anchor's the actor still moves. 0: off; > 0 needs init_from.
    """

    seed: int = 1
    total_env_steps: int = 1_000_000
    max_wall_minutes: float = 88.0
    num_envs: int = 4
    learning_starts: int = 2_000
    updates_per_env_step: float = 0.5
    buffer_size: int = 200_000
    batch_size: int = 128
    gamma: float = 0.99
    n_step: int = 3
    critic_tau: float = 0.01
    encoder_tau: float = 0.05
    target_update_every: int = 2
    actor_update_every: int = 2
    critic_lr: float = 1e-3
    actor_lr: float = 3e-4
    alpha_lr: float = 3e-4
    initial_alpha: float = 0.1
    target_entropy: float | None = None
    final_target_entropy: float | None = None
    entropy_anneal_start: int = 200_000
    entropy_anneal_env_steps: int = 50_000
    hidden: int = 256
    feature_dim: int = 64
    encoder_channels: tuple[int, ...] = ENCODER_CHANNELS
    augment_pad: int = 1
    drq_k: int = 1
    drq_m: int = 1
    moving_obstacles_max: int = 0
    moving_speed_min: float = 0.2
    moving_speed_max: float = 0.8
    observation_version: str = POLAR_V1
    history_frames: int = 3
    scenarios: str = "synthetic"
    handover_fraction: float = 0.5
    handover_oblivious_fraction: float = 0.0
    moving_oblivious_fraction: float = 0.0
    handover_goal_rules: str = "first_free,after_blocked"
    curriculum_start: float = 0.3
    curriculum_env_steps: int = 30_000
    validate_every: int = 20_000
    validation_episodes: int = 200
    validation_streams: str = "training"
    checkpoint_every: int = 50_000
    log_every: int = 2_000
    torch_threads: int = 2
    output_dir: str = "results/sac"
    save_replay: bool = True
    progress: bool = True
    plot: bool = True
    init_from: str = ""
    critic_warmup_updates: int = 0
    anchor_weight: float = 0.0

    def __post_init__(self) -> None:
        if self.observation_version not in OBSERVATION_VERSIONS:
            raise ValueError(f"observation_version must be one of {', '.join(OBSERVATION_VERSIONS)}, got {self.observation_version!r}")
        if self.observation_version != POLAR_V1 and self.history_frames < 2:
            raise ValueError(f"{self.observation_version} needs history_frames >= 2, got {self.history_frames}")
        if self.scenarios not in SCENARIO_SETS:
            raise ValueError(f"scenarios must be one of {', '.join(SCENARIO_SETS)}, got {self.scenarios!r}")
        if not 0.0 <= self.handover_fraction <= 1.0:
            raise ValueError(f"handover_fraction must be in [0, 1], got {self.handover_fraction}")
        for name in ("handover_oblivious_fraction", "moving_oblivious_fraction"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ValueError(f"{name} must be in [0, 1], got {getattr(self, name)}")
        rules = self.goal_rules()
        if not rules or any(rule not in HANDOVER_GOAL_RULES for rule in rules):
            raise ValueError(f"handover_goal_rules must be a comma-separated list of {', '.join(HANDOVER_GOAL_RULES)}, got {self.handover_goal_rules!r}")
        streams = parse_streams(self.validation_streams)
        if "moving" in streams and self.moving_obstacles_max <= 0:
            raise ValueError("validation_streams 'moving' needs moving_obstacles_max > 0")
        self.encoder_channels = tuple(int(c) for c in self.encoder_channels)
        if self.critic_warmup_updates < 0:
            raise ValueError(f"critic_warmup_updates must be >= 0, got {self.critic_warmup_updates}")
        if not (math.isfinite(self.anchor_weight) and self.anchor_weight >= 0.0):
            raise ValueError(f"anchor_weight must be a finite number >= 0, got {self.anchor_weight}")
        if self.anchor_weight > 0.0 and not self.init_from:
            raise ValueError("anchor_weight > 0 keeps the actor near the started policy and needs init_from")


    def goal_rules(self) -> tuple[str, ...]:
        """handover_goal_rules as a tuple."""
        return tuple(part.strip() for part in self.handover_goal_rules.split(",") if part.strip())


class ReplayBuffer:
    """Circular buffer; images are stored as uint8 (cost values and 254 for the goal cell) to save memory."""

    IMAGE_SCALE = 254.0

    def __init__(self, capacity: int, image_shape: tuple[int, int, int], vector_dim: int, action_dim: int) -> None:
        """Args:
        capacity: number of transitions kept.
        image_shape: (C, A, R) of the observation image.
        vector_dim: observation vector length.
        action_dim: action length.
        """
        self.capacity = capacity
        self.images = np.zeros((capacity, *image_shape), dtype=np.uint8)
        self.next_images = np.zeros((capacity, *image_shape), dtype=np.uint8)
        self.vectors = np.zeros((capacity, vector_dim), dtype=np.float32)
        self.next_vectors = np.zeros((capacity, vector_dim), dtype=np.float32)
        self.actions = np.zeros((capacity, action_dim), dtype=np.float32)
        self.rewards = np.zeros((capacity, 1), dtype=np.float32)
        self.terminals = np.zeros((capacity, 1), dtype=np.float32)
        self.discounts = np.ones((capacity, 1), dtype=np.float32)
        self.position = 0
        self.size = 0

    def add(self, obs: dict, action: np.ndarray, reward: float, next_obs: dict, terminal: bool, discount: float = 1.0) -> None:
        """Store one transition; ``terminal`` is True only for true ends (not truncation).

        ``reward`` may be an n-step discounted sum, then ``discount`` is gamma**n for bootstrapping
        from ``next_obs`` (the target is reward + discount * (1 - terminal) * V(next_obs)).
        """
        i = self.position
        self.images[i] = np.rint(obs["image"] * self.IMAGE_SCALE)
        self.next_images[i] = np.rint(next_obs["image"] * self.IMAGE_SCALE)
        self.vectors[i] = obs["vector"]
        self.next_vectors[i] = next_obs["vector"]
        self.actions[i] = action
        self.rewards[i] = reward
        self.terminals[i] = float(terminal)
        self.discounts[i] = discount
        self.position = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, rng: np.random.Generator, batch_size: int) -> dict[str, torch.Tensor]:
        """A uniformly drawn batch as float tensors (images scaled back to [0, 1])."""
        idx = rng.integers(0, self.size, size=batch_size)
        scale = 1.0 / self.IMAGE_SCALE
        return {
            "image": torch.from_numpy(self.images[idx]).float() * scale,
            "next_image": torch.from_numpy(self.next_images[idx]).float() * scale,
            "vector": torch.from_numpy(self.vectors[idx]),
            "next_vector": torch.from_numpy(self.next_vectors[idx]),
            "action": torch.from_numpy(self.actions[idx]),
            "reward": torch.from_numpy(self.rewards[idx]),
            "terminal": torch.from_numpy(self.terminals[idx]),
            "discount": torch.from_numpy(self.discounts[idx]),
        }

    def state(self) -> dict[str, np.ndarray]:
        """Arrays to save for resuming."""
        fields = ("images", "next_images", "vectors", "next_vectors", "actions", "rewards", "terminals", "discounts")
        data = {name: getattr(self, name)[: self.size] for name in fields}
        data["position"] = np.array(self.position)
        return data

    def load(self, data: dict[str, np.ndarray]) -> None:
        """Restore from :meth:`state` output."""
        size = len(data["rewards"])
        for name in ("images", "next_images", "vectors", "next_vectors", "actions", "rewards", "terminals", "discounts"):
            getattr(self, name)[:size] = data[name]
        self.size = size
        self.position = int(data["position"])


class NStepAccumulator:
    """Turns one environment's 1-step transitions into n-step transitions for the replay buffer."""

    def __init__(self, n: int, gamma: float) -> None:
        """Args:
        n: rewards summed per transition.
        gamma: discount factor.
        """
        if n < 1:
            raise ValueError(f"n_step must be >= 1, got {n}")
        self.n = n
        self.gamma = gamma
        self.pending: deque[tuple[dict, np.ndarray, float]] = deque()

    def _emit(self, buffer: ReplayBuffer, next_obs: dict, terminal: bool) -> None:
        obs, action, _ = self.pending[0]
        ret = 0.0
        for k, (_, _, r) in enumerate(self.pending):
            ret += self.gamma**k * r
        buffer.add(obs, action, ret, next_obs, terminal, self.gamma ** len(self.pending))
        self.pending.popleft()

    def add(self, buffer: ReplayBuffer, obs: dict, action: np.ndarray, reward: float, next_obs: dict, terminated: bool, truncated: bool) -> None:
        """Record one step; writes every transition whose n rewards are known (all of them at an episode end)."""
        self.pending.append((obs, action, reward))
        if terminated or truncated:
            while self.pending:
                self._emit(buffer, next_obs, terminated)
        elif len(self.pending) == self.n:
            self._emit(buffer, next_obs, False)


def random_shift(images: torch.Tensor, pad: int, generator: torch.Generator) -> torch.Tensor:
    """Shift each image independently by up to +-pad bins on both axes (circular in angle, replicate in range).

    The shifts are drawn as two ``randint`` calls (angle, then range offsets into the padded image); the samples
    that share a shift are copied as one slice, which costs far less than gathering every pixel by index.
    """
    if pad <= 0:
        return images
    batch, _, height, width = images.shape
    padded = F.pad(images, (0, 0, pad, pad), mode="circular")
    padded = F.pad(padded, (pad, pad, 0, 0), mode="replicate")
    dy = torch.randint(0, 2 * pad + 1, (batch,), generator=generator)
    dx = torch.randint(0, 2 * pad + 1, (batch,), generator=generator)
    shifted = torch.empty_like(images)
    shift_key = dy * (2 * pad + 1) + dx
    for key in torch.unique(shift_key).tolist():
        members = (shift_key == key).nonzero().squeeze(1)
        y, x = divmod(key, 2 * pad + 1)
        shifted[members] = padded.index_select(0, members)[:, :, y : y + height, x : x + width]
    return shifted


def target_entropy_at(options: TrainOptions, env_steps: int, action_dim: int = 2) -> float:
    """Target entropy at ``env_steps``: target_entropy, then linear to final_target_entropy over the anneal window."""
    start = -float(action_dim) if options.target_entropy is None else options.target_entropy
    if options.final_target_entropy is None or env_steps <= options.entropy_anneal_start:
        return start
    frac = 1.0 if options.entropy_anneal_env_steps <= 0 else min(1.0, (env_steps - options.entropy_anneal_start) / options.entropy_anneal_env_steps)
    return start + (options.final_target_entropy - start) * frac


class SacAgent:
    """The critic (with the encoder), its target, the actor head and the temperature, with their optimisers."""

    def __init__(self, options: TrainOptions, image_shape: tuple[int, int, int], action_dim: int = 2) -> None:
        """Args:
        options: training options (network sizes, learning rates, target rates).
        image_shape: (C, A, R) of the observation image.
        action_dim: action length.
        """
        self.options = options
        self.critic = TwinCritic(image_shape, VECTOR_SIZE, action_dim, options.hidden, options.feature_dim, options.encoder_channels)
        self.critic_target = copy.deepcopy(self.critic)
        for p in self.critic_target.parameters():
            p.requires_grad_(False)
        self.actor = ActorHead(options.feature_dim, VECTOR_SIZE, action_dim, options.hidden)
        self.log_alpha = torch.tensor(math.log(options.initial_alpha), requires_grad=True)
        self.action_dim = action_dim
        self.target_entropy = target_entropy_at(options, 0, action_dim)
        self.critic_optimizer = torch.optim.Adam(self.critic.parameters(), lr=options.critic_lr)
        self.actor_optimizer = torch.optim.Adam(self.actor.parameters(), lr=options.actor_lr)
        self.alpha_optimizer = torch.optim.Adam([self.log_alpha], lr=options.alpha_lr)
        self.updates = 0
        self.anchor: tuple[torch.nn.Module, ActorHead] | None = None

    @property
    def alpha(self) -> float:
        """Current entropy temperature."""
        return float(self.log_alpha.detach().exp())

    @torch.no_grad()
    def act(self, images: np.ndarray, vectors: np.ndarray, deterministic: bool) -> np.ndarray:
        """Normalised actions (B, 2) for a batch of observations."""
        features = self.critic.encoder(torch.from_numpy(images))
        sampled, _, mean = self.actor.sample(features, torch.from_numpy(vectors))
        return (mean if deterministic else sampled).numpy()

    def update(self, batch: dict[str, torch.Tensor], generator: torch.Generator) -> dict[str, float]:
        """One critic update, and every ``actor_update_every`` updates an actor and temperature update."""
        o = self.options
        warming_up = self.updates < o.critic_warmup_updates
        alpha = self.log_alpha.exp().detach()
        with torch.no_grad():
            target = torch.zeros_like(batch["reward"])
            for _ in range(o.drq_k):
                next_image = random_shift(batch["next_image"], o.augment_pad, generator)
                next_action, next_log_prob, _ = self.actor.sample(self.critic.encoder(next_image), batch["next_vector"])
                tq1, tq2 = self.critic_target.q_values(self.critic_target.encoder(next_image), batch["next_vector"], next_action)
                target += torch.min(tq1, tq2) - alpha * next_log_prob
            target = batch["reward"] + batch["discount"] * (1.0 - batch["terminal"]) * target / o.drq_k
        critic_loss = torch.zeros(())
        first_features = None
        first_images = None
        for m in range(o.drq_m):
            images = random_shift(batch["image"], o.augment_pad, generator)
            with torch.set_grad_enabled(not warming_up):
                features = self.critic.encoder(images)
            if m == 0:
                first_features, first_images = features, images
            q1, q2 = self.critic.q_values(features, batch["vector"], batch["action"])
            critic_loss = critic_loss + F.mse_loss(q1, target) + F.mse_loss(q2, target)
        self.critic_optimizer.zero_grad(set_to_none=True)
        critic_loss.backward()
        self.critic_optimizer.step()
        stats = {"critic_loss": critic_loss.item() / o.drq_m, "q": q1.detach().mean().item()}

        self.updates += 1
        stats["warmup"] = 1.0 if warming_up else 0.0
        if not warming_up and self.updates % o.actor_update_every == 0:
            features = first_features.detach()
            action, log_prob, mean_action = self.actor.sample(features, batch["vector"])
            q1, q2 = self.critic.q_values(features, batch["vector"], action)
            actor_loss = (alpha * log_prob - torch.min(q1, q2)).mean()
            if self.anchor is not None and o.anchor_weight > 0.0:
                anchor_encoder, anchor_actor = self.anchor
                with torch.no_grad():
                    started_action = anchor_actor.sample(anchor_encoder(first_images), batch["vector"])[2]
                anchor_gap = (mean_action - started_action).pow(2).sum(1).mean()
                actor_loss = actor_loss + o.anchor_weight * anchor_gap
                stats["anchor_gap"] = anchor_gap.item()
            self.actor_optimizer.zero_grad(set_to_none=True)
            actor_loss.backward()
            self.actor_optimizer.step()
            alpha_loss = -(self.log_alpha * (log_prob.detach() + self.target_entropy)).mean()
            self.alpha_optimizer.zero_grad(set_to_none=True)
            alpha_loss.backward()
            self.alpha_optimizer.step()
            self.critic.zero_grad(set_to_none=True)
            stats.update(actor_loss=actor_loss.item(), entropy=-log_prob.detach().mean().item())
        if self.updates % o.target_update_every == 0:
            if not warming_up:
                    soft_update(self.critic.encoder, self.critic_target.encoder, o.encoder_tau)
            soft_update(self.critic.q1, self.critic_target.q1, o.critic_tau)
            soft_update(self.critic.q2, self.critic_target.q2, o.critic_tau)
        return stats

    def deterministic_actor(self, env_config: EnvConfig) -> DeterministicActor:
        """A detached copy of encoder + actor that outputs (v, w) in physical units."""
        limits = env_config.limits
        return DeterministicActor(
            copy.deepcopy(self.critic.encoder).eval(),
            copy.deepcopy(self.actor).eval(),
            torch.from_numpy(limits.action_scale()),
            torch.from_numpy(limits.action_bias()),
        )

    def state_dict(self) -> dict:
        """Everything needed to resume."""
        return {
            "critic": self.critic.state_dict(),
            "critic_target": self.critic_target.state_dict(),
            "actor": self.actor.state_dict(),
            "log_alpha": self.log_alpha.detach().clone(),
            "critic_optimizer": self.critic_optimizer.state_dict(),
            "actor_optimizer": self.actor_optimizer.state_dict(),
            "alpha_optimizer": self.alpha_optimizer.state_dict(),
            "updates": self.updates,
        }

    def initialise_from_export(self, model_file: str | Path) -> None:
        """Copy the encoder and actor weights of an exported model into the critic's encoder (and its target)
        and the actor head; extra input channels of this network start at zero. With anchor_weight > 0 a
        frozen copy of the started encoder and actor is kept for the anchor term."""
        load_started_weights(model_file, self.critic.encoder, self.actor)
        self.critic_target.encoder.load_state_dict(self.critic.encoder.state_dict())
        if self.options.anchor_weight > 0.0:
            self.freeze_as_anchor(copy.deepcopy(self.critic.encoder), copy.deepcopy(self.actor))

    def keep_anchor_from(self, model_file: str | Path) -> None:
        """Keep a frozen encoder and actor with the weights of ``model_file`` as the anchor policy (on resume,
        where this network's own weights have moved on)."""
        encoder = copy.deepcopy(self.critic.encoder)
        actor = copy.deepcopy(self.actor)
        load_started_weights(model_file, encoder, actor)
        self.freeze_as_anchor(encoder, actor)

    def freeze_as_anchor(self, encoder: torch.nn.Module, actor: ActorHead) -> None:
        """Use ``encoder`` and ``actor``, frozen, as the anchor policy."""
        for module in (encoder, actor):
            module.eval()
            for p in module.parameters():
                p.requires_grad_(False)
        self.anchor = (encoder, actor)

    def load_state_dict(self, state: dict) -> None:
        """Restore from :meth:`state_dict` output."""
        self.critic.load_state_dict(state["critic"])
        self.critic_target.load_state_dict(state["critic_target"])
        self.actor.load_state_dict(state["actor"])
        with torch.no_grad():
            self.log_alpha.copy_(state["log_alpha"])
        self.critic_optimizer.load_state_dict(state["critic_optimizer"])
        self.actor_optimizer.load_state_dict(state["actor_optimizer"])
        self.alpha_optimizer.load_state_dict(state["alpha_optimizer"])
        self.updates = int(state["updates"])


def load_started_weights(model_file: str | Path, encoder: torch.nn.Module, actor: ActorHead) -> None:
    """Load an exported model's (or a saved actor's) encoder and actor weights into ``encoder`` and ``actor``;
    extra input channels of ``encoder``'s first convolution start at zero. Raises ValueError naming the file
    and the first weight that does not fit."""
    path = Path(model_file)
    try:
        exported = torch.jit.load(str(path), map_location="cpu").state_dict()
    except (RuntimeError, OSError, ValueError) as error:
        exported = saved_actor_weights(path)
        if exported is None:
            raise ValueError(f"init_from: cannot load the exported model {path}: {error}") from None
    encoder_state = encoder.state_dict()
    for name, own in encoder_state.items():
        key = f"encoder.{name}"
        if key not in exported:
            raise ValueError(f"init_from: {path} has no {key}")
        source = exported[key]
        if name == "convs.0.weight" and source.shape[1] <= own.shape[1] and source.shape[0] == own.shape[0] and source.shape[2:] == own.shape[2:]:
            widened = torch.zeros_like(own)
            widened[:, : source.shape[1]] = source
            source = widened
        if source.shape != own.shape:
            raise ValueError(f"init_from: {path}'s {key} has shape {tuple(source.shape)}, this network needs {tuple(own.shape)}")
        encoder_state[name] = source.clone()
    actor_state = actor.state_dict()
    for name, own in actor_state.items():
        key = f"head.{name}"
        if key not in exported or exported[key].shape != own.shape:
            found = tuple(exported[key].shape) if key in exported else "nothing"
            raise ValueError(f"init_from: {path}'s {key} is {found}, this network needs {tuple(own.shape)}")
        actor_state[name] = exported[key].clone()
    encoder.load_state_dict(encoder_state)
    actor.load_state_dict(actor_state)


def saved_actor_weights(path: Path) -> dict[str, torch.Tensor] | None:
    """The encoder and actor weights of an actor file saved by :func:`save_actor`, keyed as in an exported model
    (``encoder.*``, ``head.*``); None if ``path`` is not such a file."""
    try:
        saved = torch.load(path, map_location="cpu", weights_only=False)
    except Exception:  # noqa: BLE001 - any unreadable file is "not an actor file"; the caller names the path
        return None
    if not isinstance(saved, dict) or not {"actor", "encoder"} <= saved.keys():
        return None
    weights = {f"encoder.{k}": v for k, v in saved["encoder"].items()}
    weights.update({f"head.{k}": v for k, v in saved["actor"].items()})
    return weights


def soft_update(source: torch.nn.Module, target: torch.nn.Module, tau: float) -> None:
    """target <- tau * source + (1 - tau) * target, parameter by parameter."""
    with torch.no_grad():
        for s, t in zip(source.parameters(), target.parameters()):
            t.lerp_(s, tau)


def save_actor(agent: SacAgent, env_config: EnvConfig, path: Path, extra: dict) -> None:
    """Save the actor's weights with what export needs to rebuild it."""
    torch.save(
        {
            "actor": agent.actor.state_dict(),
            "encoder": agent.critic.encoder.state_dict(),
            "options": dataclasses.asdict(agent.options),
            **extra,
        },
        path,
    )


def training_env_config(options: TrainOptions, env_config: EnvConfig | None = None) -> EnvConfig:
    """The environment configuration a run trains in: ``env_config`` (default EnvConfig()) with the options'
    moving discs, oblivious people, observation version, scenario set and goal rules."""
    env_config = env_config or EnvConfig()
    if options.moving_obstacles_max > 0:
        env_config = env_config.with_moving_obstacles(options.moving_obstacles_max)
        env_config = dataclasses.replace(
            env_config, scenario=dataclasses.replace(env_config.scenario, moving_speed_min=options.moving_speed_min, moving_speed_max=options.moving_speed_max)
        )
    if options.moving_oblivious_fraction > 0.0:
        env_config = dataclasses.replace(env_config, scenario=dataclasses.replace(env_config.scenario, moving_oblivious_fraction=options.moving_oblivious_fraction))
    if options.observation_version != POLAR_V1:
        env_config = env_config.with_history_frames(options.history_frames)
    return dataclasses.replace(
        env_config,
        scenarios=options.scenarios,
        handover_fraction=options.handover_fraction,
        handover_oblivious_fraction=options.handover_oblivious_fraction,
        handover_goal_rules=options.goal_rules(),
    )


def options_from_dict(saved: dict) -> TrainOptions:
    """TrainOptions from a saved options dictionary; fields it lacks (older runs) take their defaults."""
    known = {f.name for f in dataclasses.fields(TrainOptions)}
    return TrainOptions(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in saved.items() if k in known})


def train(options: TrainOptions, resume: bool = False, env_config: EnvConfig | None = None) -> dict:
    """Run (or resume) training; returns a summary with the best validation success and timings."""
    out = Path(options.output_dir)
    out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(options.torch_threads)
    torch.manual_seed(options.seed)
    env_config = training_env_config(options, env_config)
    validation_streams = parse_streams(options.validation_streams)
    envs = [make_env(env_config, difficulty=options.curriculum_start) for _ in range(options.num_envs)]
    image_shape = env_config.polar.image_shape
    agent = SacAgent(options, image_shape)
    if options.init_from and not resume:
        agent.initialise_from_export(options.init_from)
    buffer = ReplayBuffer(options.buffer_size, image_shape, VECTOR_SIZE, 2)
    rng = np.random.default_rng(options.seed)
    generator = torch.Generator().manual_seed(options.seed)

    env_steps = 0
    episodes_started = 0
    best_validation = -1.0
    elapsed_before = 0.0
    recent_success: deque[float] = deque(maxlen=100)
    recent_return: deque[float] = deque(maxlen=100)
    checkpoint_path = out / "checkpoint.pt"
    replay_path = out / "replay.npz"
    if resume:
        if not checkpoint_path.is_file():
            raise FileNotFoundError(f"cannot resume: no checkpoint at {checkpoint_path}")
        state = torch.load(checkpoint_path, weights_only=False)
        agent.load_state_dict(state["agent"])
        if options.anchor_weight > 0.0:
            agent.keep_anchor_from(options.init_from)
        env_steps = state["env_steps"]
        episodes_started = state["episodes_started"]
        best_validation = state["best_validation"]
        elapsed_before = state["elapsed_s"]
        recent_success.extend(state["recent_success"])
        recent_return.extend(state.get("recent_return", []))
        rng.bit_generator.state = state["numpy_rng"]
        generator.set_state(state["torch_generator"])
        torch.set_rng_state(state["torch_rng"])
        if replay_path.is_file():
            with np.load(replay_path) as data:
                buffer.load({k: data[k] for k in data.files})

    def difficulty() -> float:
        if options.curriculum_env_steps <= 0:
            return 1.0
        frac = min(1.0, env_steps / options.curriculum_env_steps)
        return options.curriculum_start + (1.0 - options.curriculum_start) * frac

    accumulators = [NStepAccumulator(options.n_step, options.gamma) for _ in envs]
    episode_returns = [0.0 for _ in envs]
    observations = []
    for e in envs:
        e.set_difficulty(difficulty())
        obs, _ = reset_episode(e, Purpose.TRAINING, options.seed, episodes_started)
        episodes_started += 1
        observations.append(obs)

    log_file = (out / "log.jsonl").open("a")
    start = time.monotonic()
    update_time = 0.0
    updates_at_start = agent.updates
    update_credit = 0.0
    stats: dict[str, float] = {}
    bar = tqdm(total=options.total_env_steps, initial=env_steps, disable=not options.progress, unit="step", dynamic_ncols=True)

    def save_checkpoint() -> None:
        torch.save(
            {
                "agent": agent.state_dict(),
                "env_steps": env_steps,
                "episodes_started": episodes_started,
                "best_validation": best_validation,
                "elapsed_s": elapsed_before + time.monotonic() - start,
                "recent_success": list(recent_success),
                "recent_return": list(recent_return),
                "numpy_rng": rng.bit_generator.state,
                "torch_generator": generator.get_state(),
                "torch_rng": torch.get_rng_state(),
                "options": dataclasses.asdict(options),
            },
            checkpoint_path,
        )
        if options.save_replay:
            np.savez(replay_path, **buffer.state())

    last_validation_step = -1

    def run_validation() -> None:
        nonlocal best_validation, last_validation_step
        last_validation_step = env_steps
        result = validate_streams(
            lambda im, ve: agent.act(im, ve, deterministic=True), validation_streams, options.validation_episodes, options.seed, env_config
        )
        write(
            {
                "env_steps": env_steps,
                "validation_success": result.score,
                "validation_return": result.mean_return,
                "collisions": result.collisions,
                "timeouts": result.timeouts,
                **result.record(),
                "wall_s": elapsed_before + time.monotonic() - start,
            }
        )
        if options.plot:
            plot_learning_curve(out / "log.jsonl", out / "learning_curve.png")
        tqdm.write(f"[{env_steps}] validation success {result.describe()} (collisions {result.collisions}, timeouts {result.timeouts})")
        if result.score >= best_validation:
            best_validation = result.score
            save_actor(agent, env_config, out / "best_actor.pt", {"env_steps": env_steps, "validation_success": best_validation})

    def write(record: dict) -> None:
        log_file.write(json.dumps(record) + "\n")
        log_file.flush()

    stopped_by_wall_clock = False
    while env_steps < options.total_env_steps:
        if elapsed_before + time.monotonic() - start > 60.0 * options.max_wall_minutes:
            stopped_by_wall_clock = True
            break
        images = np.stack([o["image"] for o in observations])
        vectors = np.stack([o["vector"] for o in observations])
        if env_steps < options.learning_starts and not options.init_from:
            actions = rng.uniform(-1.0, 1.0, size=(len(envs), 2)).astype(np.float32)
        else:
            actions = agent.act(images, vectors, deterministic=False)
        for i, e in enumerate(envs):
            next_obs, reward, terminated, truncated, info = e.step(actions[i])
            accumulators[i].add(buffer, observations[i], actions[i], reward, next_obs, terminated, truncated)
            episode_returns[i] += float(reward)
            if terminated or truncated:
                recent_success.append(float(info["is_success"]))
                recent_return.append(episode_returns[i])
                episode_returns[i] = 0.0
                e.set_difficulty(difficulty())
                next_obs, _ = reset_episode(e, Purpose.TRAINING, options.seed, episodes_started)
                episodes_started += 1
            observations[i] = next_obs
        env_steps += len(envs)
        bar.update(len(envs))
        agent.target_entropy = target_entropy_at(options, env_steps, agent.action_dim)

        if env_steps >= options.learning_starts:
            update_credit += options.updates_per_env_step * len(envs)
            t0 = time.monotonic()
            while update_credit >= 1.0:
                stats.update(agent.update(buffer.sample(rng, options.batch_size), generator))
                update_credit -= 1.0
            update_time += time.monotonic() - t0

        wall = time.monotonic() - start
        if env_steps % options.log_every < len(envs):
            done_updates = agent.updates - updates_at_start
            record = {
                "env_steps": env_steps,
                "episodes": episodes_started,
                "updates": agent.updates,
                "train_success_100": float(np.mean(recent_success)) if recent_success else 0.0,
                "train_return_100": float(np.mean(recent_return)) if recent_return else 0.0,
                "difficulty": difficulty(),
                "alpha": agent.alpha,
                "target_entropy": agent.target_entropy,
                "wall_s": elapsed_before + wall,
                "updates_per_s": done_updates / update_time if update_time > 0 else 0.0,
                "env_steps_per_s": env_steps / wall if wall > 0 else 0.0,
                **stats,
            }
            write(record)
            bar.set_postfix(success=f"{record['train_success_100']:.2f}", ups=f"{record['updates_per_s']:.1f}", alpha=f"{agent.alpha:.3f}")
        if env_steps % options.validate_every < len(envs) and env_steps >= options.learning_starts:
            run_validation()
        if env_steps % options.checkpoint_every < len(envs):
            save_checkpoint()

    if env_steps >= options.learning_starts and last_validation_step != env_steps:
        run_validation()
    save_checkpoint()
    bar.close()
    wall = elapsed_before + time.monotonic() - start
    save_actor(agent, env_config, out / "final_actor.pt", {"env_steps": env_steps})
    summary = {
        "env_steps": env_steps,
        "episodes": episodes_started,
        "updates": agent.updates,
        "wall_s": wall,
        "updates_per_s": (agent.updates - updates_at_start) / update_time if update_time > 0 else 0.0,
        "best_validation_success": best_validation,
        "stopped_by_wall_clock": stopped_by_wall_clock,
        "train_success_100": float(np.mean(recent_success)) if recent_success else 0.0,
    }
    write({"summary": summary})
    log_file.close()
    if options.plot:
        plot_learning_curve(out / "log.jsonl", out / "learning_curve.png")
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary


def optional_float(text: str) -> float | None:
    """A float, or None for ``none``."""
    if text.strip().lower() == "none":
        return None
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number or 'none', got {text!r}") from None


def parse_channels(text: str) -> tuple[int, ...]:
    """``"8,16,32"`` -> (8, 16, 32); every entry must be a positive integer."""
    try:
        channels = tuple(int(part) for part in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated positive integers, got {text!r}") from None
    if not channels or min(channels) < 1:
        raise argparse.ArgumentTypeError(f"expected comma-separated positive integers, got {text!r}")
    return channels


def parse_options(argv: list[str] | None = None) -> tuple[TrainOptions, bool]:
    """Command-line flags, one per TrainOptions field (``--total-env-steps 1000``), plus ``--resume``."""
    parser = argparse.ArgumentParser(description="Train SACPlanner with SAC + DrQ/RAD in the dummy environment.")
    for f in dataclasses.fields(TrainOptions):
        flag = "--" + f.name.replace("_", "-")
        default = f.default
        if isinstance(default, tuple):
            parser.add_argument(flag, type=parse_channels, default=default, help=f"(default {','.join(map(str, default))})")
        elif isinstance(default, bool):
            parser.add_argument(flag, type=lambda s: s.lower() in ("1", "true", "yes"), default=default, help=f"(default {default})")
        elif "None" in str(f.type):
            parser.add_argument(flag, type=optional_float, default=default, help=f"a number or 'none' (default {default})")
        else:
            parser.add_argument(flag, type=type(default), default=default, help=f"(default {default})")
    parser.add_argument("--resume", action="store_true", help="continue from output_dir/checkpoint.pt")
    args = vars(parser.parse_args(argv))
    resume = args.pop("resume")
    return TrainOptions(**args), resume


def main(argv: list[str] | None = None) -> None:
    """Command-line entry point."""
    options, resume = parse_options(argv)
    summary = train(options, resume=resume)
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
