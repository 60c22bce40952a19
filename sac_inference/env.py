"""Gymnasium training environment: the seed paper's "dummy environment" for SACPlanner.

Each episode draws a synthetic obstacle map, a robot start and a waypoint (see scenario.py).
The robot is a disc with unicycle kinematics and acceleration limits, commanded every
``control_period`` seconds. The action is (v, w) normalised to [-1, 1]^2 and mapped linearly
onto the configured velocity limits. The observation is the polar image of the inflated
costmap plus the goal/velocity vector (observation.py); the reward is the seed's (reward.py).
Moving discs, when the scenario has them, advance every integration substep, count as
collisions on contact, and are drawn (inflated) into the costmap and the occupancy grid of
the reward at every step. With a ``polar-v2`` spec the observation also holds the costmaps
of the previous steps (frame_history.py), one control period apart.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from hlp_common.costmap import Costmap
from hlp_common.costs import FREE_SPACE, LETHAL_OBSTACLE
from hlp_common.inflation import InflationParams, inflate
from hlp_common.unicycle import VelocityLimits, advance_pose, limit_velocity
from sac_inference.frame_history import FrameHistory
from sac_inference.observation import (
    VECTOR_LIMIT,
    VECTOR_SIZE,
    PolarSpec,
    build_observation,
    goal_in_robot_frame,
)
from sac_inference.reward import (
    RewardParams,
    gaussian_kernel,
    proximity_penalty,
    step_reward,
)
from sac_inference.scenario import Scenario, ScenarioGenerator, ScenarioParams


@dataclass(frozen=True)
class RobotLimits(VelocityLimits):
    """Velocity and acceleration limits of the training robot, and the action mapping onto them.

    Attributes:
        min_linear: smallest linear velocity (m/s); negative means reversing is allowed.
        max_linear: largest linear velocity (m/s).
        max_angular: largest absolute angular velocity (rad/s).
        linear_acceleration: largest |dv/dt| (m/s^2).
        angular_acceleration: largest |dw/dt| (rad/s^2).
    """

    min_linear: float = -0.2
    max_linear: float = 0.55
    max_angular: float = 1.0
    linear_acceleration: float = 2.5
    angular_acceleration: float = 3.2

    def action_scale(self) -> np.ndarray:
        """Per-component scale that maps a [-1, 1] action onto (v, w)."""
        return np.array([(self.max_linear - self.min_linear) / 2.0, self.max_angular], dtype=np.float32)

    def action_bias(self) -> np.ndarray:
        """Per-component offset that maps a [-1, 1] action onto (v, w)."""
        return np.array([(self.max_linear + self.min_linear) / 2.0, 0.0], dtype=np.float32)

    def action_from_command(self, commands: np.ndarray) -> np.ndarray:
        """Normalised actions for (v, w) commands (..., 2): the inverse of the action mapping, unclipped."""
        return (np.asarray(commands, dtype=np.float32) - self.action_bias()) / self.action_scale()


@dataclass(frozen=True)
class EnvConfig:
    """Configuration of the training environment.

    Attributes:
        control_period: time (s) between commands.
        integration_substeps: collision checks per control period.
        max_steps: episode step limit (the episode is truncated after it).
        goal_tolerance: the waypoint counts as reached within this distance (m).
        lost_distance: the episode ends as a failure when the robot is farther than this (m) from the goal.
        initial_velocity_probability: chance that an episode starts with a random nonzero velocity.
        limits: robot velocity and acceleration limits.
        polar: observation geometry.
        reward: reward constants.
        scenario: scenario drawing parameters.
        scenarios: which episodes an environment built by ``env_factory.make_env`` draws: ``synthetic``
            (this module's), ``handover`` (the hand-over worlds of the training-only package
            ``sac_training``) or ``mixed`` (each episode one or the other).
        handover_fraction: share of hand-over episodes when ``scenarios`` is ``mixed``.
        handover_oblivious_fraction: chance that a hand-over walker of an avoidable kind (head-on, stopping on the
            plan ahead of the robot; crossing before the robot gets there) never yields to the robot (0: none, and
            the episodes are exactly those drawn without the option).
        handover_goal_rules: the SAC goal rules of the hand-over episodes, one drawn per episode: ``first_free``,
            ``after_blocked``, ``visible`` (the hybrid's farthest waypoint in sight).
    """

    control_period: float = 0.2
    integration_substeps: int = 4
    max_steps: int = 150
    goal_tolerance: float = 0.2
    lost_distance: float = 6.0
    initial_velocity_probability: float = 0.5
    limits: RobotLimits = field(default_factory=RobotLimits)
    polar: PolarSpec = field(default_factory=PolarSpec)
    reward: RewardParams = field(default_factory=RewardParams)
    scenario: ScenarioParams = field(default_factory=ScenarioParams)
    scenarios: str = "synthetic"
    handover_fraction: float = 0.5
    handover_oblivious_fraction: float = 0.0
    handover_goal_rules: tuple[str, ...] = ("first_free", "after_blocked")

    def with_moving_obstacles(self, count: int) -> EnvConfig:
        """This configuration with up to ``count`` moving discs per scenario (0: none)."""
        return dataclasses.replace(self, scenario=dataclasses.replace(self.scenario, moving_obstacles_max=count))

    def with_history_frames(self, frames: int) -> EnvConfig:
        """This configuration with ``frames`` stacked cost frames (1: polar-v1, more: polar-v2), one control period apart."""
        return dataclasses.replace(self, polar=dataclasses.replace(self.polar, history_frames=frames, frame_interval=self.control_period))


class SacPlannerEnv(gym.Env):
    """The dummy environment; ``info["is_success"]`` tells whether the waypoint was reached."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": []}

    def __init__(self, config: EnvConfig | None = None, difficulty: float = 1.0) -> None:
        """Args:
        config: environment configuration (defaults if None).
        difficulty: in [0, 1], obstacle density of the drawn scenarios (1 = evaluation level).
        """
        super().__init__()
        self.config = config or EnvConfig()
        self.difficulty = difficulty
        spec = self.config.polar
        if spec.history_frames > 1 and abs(spec.frame_interval - self.config.control_period) > 1e-9:
            raise ValueError(f"polar frame_interval {spec.frame_interval} s must equal the control period {self.config.control_period} s")
        self.history = FrameHistory(spec)
        self.generator = ScenarioGenerator(self.config.scenario)
        self._kernel = gaussian_kernel(self.config.reward, self.config.scenario.resolution)
        p = self.config.scenario
        self._inflation = InflationParams(p.robot_radius, p.inflation_radius, p.cost_scaling_factor)
        self._scale = self.config.limits.action_scale()
        self._bias = self.config.limits.action_bias()
        self.observation_space = spaces.Dict(
            {
                "image": spaces.Box(0.0, 1.0, spec.image_shape, dtype=np.float32),
                "vector": spaces.Box(-VECTOR_LIMIT, VECTOR_LIMIT, (VECTOR_SIZE,), dtype=np.float32),
            }
        )
        self.action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)
        self.scenario: Scenario | None = None
        self._costmap: Costmap | None = None
        self._occupancy: np.ndarray | None = None
        self._static_occupancy: np.ndarray | None = None
        self.movers = np.zeros((0, 5))
        """Moving discs now, one row (x, y, vx, vy, radius) each."""
        self._held_for = np.zeros(0)
        self._mover_oblivious = np.zeros(0, dtype=bool)
        self._mover_stop = np.zeros(0)
        self.pose = np.zeros(3)
        self.velocity = np.zeros(2)
        self.steps = 0

    def set_difficulty(self, difficulty: float) -> None:
        """Set the obstacle density used from the next reset on."""
        if not 0.0 <= difficulty <= 1.0:
            raise ValueError(f"difficulty must be in [0, 1], got {difficulty!r}")
        self.difficulty = difficulty

    def command_from_action(self, action: np.ndarray) -> np.ndarray:
        """(v, w) in m/s and rad/s for a normalised action (clipped to [-1, 1])."""
        return np.clip(np.asarray(action, dtype=np.float32), -1.0, 1.0) * self._scale + self._bias

    def _observation(self) -> dict[str, np.ndarray]:
        past = self.history.observe(self.steps * self.config.control_period, self._costmap, tuple(self.pose))
        obs = build_observation(self._costmap, tuple(self.pose), self.scenario.goal, tuple(self.velocity), self.config.polar, past)
        return {"image": obs.image, "vector": obs.vector}

    def _goal_polar(self) -> tuple[float, float]:
        return goal_in_robot_frame(self.pose[0], self.pose[1], self.pose[2], *self.scenario.goal)

    def _clearance_at(self, x: float, y: float) -> float:
        res = self.scenario.resolution
        mx, my = math.floor(x / res), math.floor(y / res)
        height, width = self.scenario.clearance.shape
        if 0 <= mx < width and 0 <= my < height:
            return float(self.scenario.clearance[my, mx])
        return math.inf

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Draw a new scenario; ``seed`` reseeds the generator, so equal seeds give equal episodes."""
        super().reset(seed=seed)
        scenario = self.generator.generate(self.np_random, self.difficulty)
        velocity = (0.0, 0.0)
        if self.np_random.random() < self.config.initial_velocity_probability:
            velocity = (self.np_random.uniform(0.0, 0.7 * self.config.limits.max_linear), self.np_random.uniform(-0.3, 0.3))
        return self.load_scenario(scenario, velocity)

    def load_scenario(self, scenario: Scenario, velocity: tuple[float, float] = (0.0, 0.0)) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Start an episode on a given scenario with the robot moving at ``velocity`` (v, w); returns like reset()."""
        self.scenario = scenario
        self._static_occupancy = scenario.lethal.astype(np.float32)
        self.movers = np.array([[m.x, m.y, m.vx, m.vy, m.radius] for m in scenario.movers], dtype=np.float64).reshape(-1, 5)
        self._held_for = np.zeros(len(self.movers))
        self._mover_oblivious = np.array([m.oblivious for m in scenario.movers], dtype=bool)
        self._mover_stop = np.array([m.stop_time for m in scenario.movers], dtype=np.float64)
        self._draw_movers()
        self.pose = np.array(scenario.start, dtype=np.float64)
        self.velocity = np.array(velocity, dtype=np.float64)
        self.steps = 0
        self.history.clear()
        distance, bearing = self._goal_polar()
        return self._observation(), {"distance": distance, "bearing": bearing}

    def _draw_movers(self) -> None:
        """Costmap and reward occupancy: the scenario's static grids with the moving discs drawn in."""
        scenario = self.scenario
        if len(self.movers) == 0:
            self._costmap = Costmap(scenario.costs, scenario.resolution, 0.0, 0.0)
            self._occupancy = self._static_occupancy
            return
        costs = scenario.costs.copy()
        occupancy = self._static_occupancy.copy()
        res = scenario.resolution
        for x, y, _, _, radius in self.movers:
            window, disc = self.generator.disc_window(x, y, radius, margin=self._inflation.inflation_radius + res)
            if disc.size == 0:
                continue
            raw = np.where(disc, LETHAL_OBSTACLE, FREE_SPACE).astype(np.uint8)
            # Inflating a union of obstacles gives the cell-wise maximum of their inflations.
            np.maximum(costs[window], inflate(raw, res, self._inflation), out=costs[window])
            occupancy[window][disc] = 1.0
        self._costmap = Costmap(costs, res, 0.0, 0.0)
        self._occupancy = occupancy

    def _apply_limits(self, command: np.ndarray) -> np.ndarray:
        return np.array(limit_velocity(tuple(self.velocity), tuple(command), self.config.limits, self.config.control_period))

    def _advance_movers(self, x: float, y: float, dt: float, t: float = 0.0) -> None:
        """Move the discs by ``dt`` from episode time ``t`` (a disc stops for good at its stop time), holding those
        whose step would walk them into the robot at (x, y) unless they are oblivious; a disc held for longer than
        moving_yield_patience steps aside until its line passes the robot at a distance."""
        p = self.config.scenario
        old = self.movers[:, 0:2]
        moving = np.clip(self._mover_stop - t, 0.0, dt)
        step = self.movers[:, 2:4] * moving[:, None]
        new = old + step
        if p.moving_yield_gap >= 0.0:
            to_robot = np.array([x, y]) - old
            d_old = np.hypot(to_robot[:, 0], to_robot[:, 1])
            d_new = np.hypot(x - new[:, 0], y - new[:, 1])
            reach = p.robot_radius + self.movers[:, 4] + p.moving_yield_gap
            norm = np.hypot(step[:, 0], step[:, 1])
            safe = np.maximum(norm, 1e-12)
            lateral = np.where(norm > 0.0, np.abs(step[:, 0] * to_robot[:, 1] - step[:, 1] * to_robot[:, 0]) / safe, d_old)
            in_the_way = (d_new < d_old) & (lateral < reach) & ~self._mover_oblivious
            hold = in_the_way & (d_new < reach)
            self._held_for = np.where(hold, self._held_for + dt, np.where(in_the_way, self._held_for, 0.0))
            new[hold] = old[hold]
            aside = hold & (self._held_for > p.moving_yield_patience)
            if aside.any():
                side = np.stack([-step[aside, 1], step[aside, 0]], axis=1) / safe[aside, None]
                towards = np.sum(side * to_robot[aside], axis=1) > 0.0
                side[towards] *= -1.0
                new[aside] += side * p.moving_sidestep_speed * dt
        self.movers[:, 0:2] = new

    def _integrate(self) -> bool:
        """Advance the pose (and the moving discs) over one control period; True if the robot disc touched an obstacle."""
        sub_dt = self.config.control_period / self.config.integration_substeps
        v, w = (float(value) for value in self.velocity)
        radius = self.config.scenario.robot_radius
        x, y, yaw = (float(value) for value in self.pose)
        for k in range(self.config.integration_substeps):
            x, y, yaw = advance_pose(x, y, yaw, v, w, sub_dt)
            hit_mover = False
            if len(self.movers):
                self._advance_movers(x, y, sub_dt, self.steps * self.config.control_period + k * sub_dt)
                hit_mover = bool(np.any(np.hypot(self.movers[:, 0] - x, self.movers[:, 1] - y) < radius + self.movers[:, 4]))
            if hit_mover or self._clearance_at(x, y) < radius:
                self.pose = np.array([x, y, yaw])
                return True
        self.pose = np.array([x, y, yaw])
        return False

    def step(self, action: np.ndarray) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """Apply one normalised (v, w) action for one control period."""
        if self.scenario is None:
            raise RuntimeError("step() called before reset()")
        action = np.asarray(action, dtype=np.float32)
        if action.shape != (2,) or not np.all(np.isfinite(action)):
            raise ValueError(f"action must be 2 finite values, got {action!r}")
        d_old, bearing_old = self._goal_polar()
        self.velocity = self._apply_limits(self.command_from_action(action))
        collided = self._integrate()
        if len(self.movers):
            self._draw_movers()
        self.steps += 1
        d_new, bearing_new = self._goal_polar()
        reached = not collided and d_new <= self.config.goal_tolerance
        lost = not collided and d_new > self.config.lost_distance
        proximity = proximity_penalty(self._occupancy, self.scenario.resolution, self.pose[0], self.pose[1], self._kernel)
        reward = step_reward(d_old, d_new, bearing_old, bearing_new, collided or lost, reached, proximity, self.config.reward)
        terminated = collided or reached or lost
        truncated = not terminated and self.steps >= self.config.max_steps
        info = {"is_success": reached, "collision": collided, "lost": lost, "distance": d_new, "bearing": bearing_new, "proximity": proximity}
        return self._observation(), float(reward), terminated, truncated, info
