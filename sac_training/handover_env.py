"""Gymnasium environment of the hand-over scenarios, sensed the way the robot senses them.

Each episode draws a world (handover_world.py) and drives a Jackal-sized robot (rectangular
footprint) along its plan. Every control period (0.2 s): the simulator's 360-beam LiDAR
scans the true world and the people (returns nearer than its 0.4 m minimum range are
invalid; occlusion is exact ray casting), the simulator's rolling 6 m x 6 m local costmap
clears and marks with those returns, clears the footprint and inflates with the robot's
inscribed radius (nav_sim.costmap.LocalCostmap: static layer of the known map, obstacle
layer, inflation layer; unknown cells where nothing was seen yet when ``track_unknown_space``
is drawn); then the goal is handed over as the hybrid planner does (waypoints.py): 8
waypoints along the plan inside the local costmap, the SAC goal the first free one (or the
first free one after a blocked stretch, drawn per episode; the hybrid's ``visible`` rule as an
option), moving on as the robot progresses. People yield to the robot unless drawn oblivious. The observation is the polar observation of that costmap (polar-v1 or polar-v2,
from the EnvConfig's spec); the reward is the seed's (reward.py), with distance and bearing
progress measured towards the goal that the observation showed, R_max on reaching the end of
the plan, and G(s') over the true obstacles and people. The action maps onto the robot limits
as in the synthetic environment; the robot moves with the simulator's acceleration-limited
unicycle (nav_sim.robot.step_robot) in 4 substeps, each checked for contact of the footprint
with the world, the people and the appeared obstacles.

:func:`make_env` builds the environment for an EnvConfig whose ``scenarios`` is ``handover``
or ``mixed``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from hlp_common.costmap import Costmap
from hlp_common.inflation import footprint_radii
from nav_sim.collision import CollisionChecker
from nav_sim.costmap import CostmapParams, LocalCostmap
from nav_sim.grid import GridMap
from nav_sim.lidar import Lidar, LidarParams
from nav_sim.robot import JACKAL_FOOTPRINT, RobotParams, RobotState, step_robot, transform_footprint
from sac_inference.env import EnvConfig, SacPlannerEnv
from sac_inference.frame_history import FrameHistory
from sac_inference.observation import VECTOR_LIMIT, VECTOR_SIZE, build_observation, goal_in_robot_frame
from sac_inference.reward import gaussian_kernel, proximity_penalty, step_reward
from sac_training.handover_world import AppearingObstacle, HandoverWorld, WorldGenerator, WorldParams
from sac_training.waypoints import (
    DEFAULT_GOAL_RULE_MIX,
    GOAL_RULES,
    PlanFollower,
    WaypointParams,
    sac_goal,
    visible_goal,
    waypoint_blocked,
)


@dataclass(frozen=True)
class HandoverParams:
    """Configuration of the hand-over episodes.

    Attributes:
        world: how worlds, people and obstacles are drawn.
        waypoints: the hybrid's waypoint hand-over.
        costmap: the local costmap (nav_sim's defaults: 6 m x 6 m, 0.05 m, obstacle range 2.5 m, raytrace range 3 m, inflation 0.55 m).
        lidar: the LiDAR (nav_sim's defaults: 360 beams, 0.4-10 m, 0.01 m noise).
        goal_rule: ``first_free``, ``after_blocked``, ``visible`` or ``mixed`` (one of goal_rule_mix per episode).
        goal_rule_mix: the rules a ``mixed`` goal_rule draws from, one per episode with equal chances.
        goal_tolerance: success when the robot is this close (m) to the end of the plan.
        max_steps: episode step limit (truncation).
        lost_distance: the episode fails when the robot is farther than this (m) from every plan point.
        track_unknown_probability: chance of an episode whose costmap tracks unknown space (255 where nothing was
            seen; with a static layer of the fully known map every cell is known anyway).
        no_static_layer_probability: chance of an episode whose local costmap has no static layer (LiDAR only).
        initial_velocity_probability: chance that the robot starts moving (the hybrid hands over a moving robot).
        substeps: collision checks (and integration steps) per control period.
        yield_gap: people keep their distance: a walker stands still for a substep whenever that step would bring it
            nearer to the robot and its centre within its radius + the robot's circumscribed radius + this gap (m)
            of the robot's centre; it walks on (its timetable delayed) once the robot has made room. Negative: people
            walk their timetable whatever the robot does. Oblivious walkers (world.people.oblivious_fraction) never
            yield.
        yield_patience: a walker held this long (s) steps aside: it moves at right angles to its way, away from
            the robot, at sidestep_speed until it can pass, and walks on along a line shifted by that much.
        sidestep_speed: speed (m/s) of that sideways step.
    """

    world: WorldParams = field(default_factory=WorldParams)
    waypoints: WaypointParams = field(default_factory=WaypointParams)
    costmap: CostmapParams = field(default_factory=CostmapParams)
    lidar: LidarParams = field(default_factory=LidarParams)
    goal_rule: str = "mixed"
    goal_rule_mix: tuple[str, ...] = DEFAULT_GOAL_RULE_MIX
    goal_tolerance: float = 0.3
    max_steps: int = 250
    lost_distance: float = 3.0
    track_unknown_probability: float = 0.5
    no_static_layer_probability: float = 0.3
    initial_velocity_probability: float = 0.5
    substeps: int = 4
    yield_gap: float = 0.1
    yield_patience: float = 1.0
    sidestep_speed: float = 0.5


class HandoverEnv(gym.Env):
    """The hand-over environment; ``info["is_success"]`` tells whether the end of the plan was reached."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": []}

    def __init__(self, config: EnvConfig | None = None, difficulty: float = 1.0, params: HandoverParams | None = None) -> None:
        """Args:
        config: observation spec, robot limits, reward constants and control period (the EnvConfig's).
        difficulty: in [0, 1], scales people, unmapped and appearing obstacles.
        params: the hand-over configuration (None: handover_params(config)).
        """
        super().__init__()
        self.config = config or EnvConfig()
        self.params = params or handover_params(self.config)
        if self.params.goal_rule not in (*GOAL_RULES, "mixed"):
            raise ValueError(f"unknown goal rule {self.params.goal_rule!r}; known: {', '.join(GOAL_RULES)}, mixed")
        unknown = [rule for rule in self.params.goal_rule_mix if rule not in GOAL_RULES]
        if not self.params.goal_rule_mix or unknown:
            raise ValueError(f"goal_rule_mix needs one or more of {', '.join(GOAL_RULES)}, got {self.params.goal_rule_mix!r}")
        self.set_difficulty(difficulty)
        spec = self.config.polar
        if spec.history_frames > 1 and abs(spec.frame_interval - self.config.control_period) > 1e-9:
            raise ValueError(f"polar frame_interval {spec.frame_interval} s must equal the control period {self.config.control_period} s")
        self.generator = WorldGenerator(self.params.world)
        self.history = FrameHistory(spec)
        limits = self.config.limits
        self.robot = RobotParams(
            footprint=JACKAL_FOOTPRINT.copy(),
            max_v=limits.max_linear,
            min_v=limits.min_linear,
            max_w=limits.max_angular,
            acc_v=limits.linear_acceleration,
            acc_w=limits.angular_acceleration,
        )
        _, self.circumscribed = footprint_radii(self.robot.footprint)
        self._kernel = gaussian_kernel(self.config.reward, self.params.world.resolution)
        k = self._kernel.shape[0] // 2
        offsets = (np.arange(-k, k + 1)) * self.params.world.resolution
        self._kernel_dx = np.broadcast_to(offsets[None, :], self._kernel.shape)
        self._kernel_dy = np.broadcast_to(offsets[:, None], self._kernel.shape)
        self._scale = limits.action_scale()
        self._bias = limits.action_bias()
        self.observation_space = spaces.Dict(
            {
                "image": spaces.Box(0.0, 1.0, spec.image_shape, dtype=np.float32),
                "vector": spaces.Box(-VECTOR_LIMIT, VECTOR_LIMIT, (VECTOR_SIZE,), dtype=np.float32),
            }
        )
        self.action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)
        self.world: HandoverWorld | None = None
        self.steps = 0
        self.time = 0.0

    def set_difficulty(self, difficulty: float) -> None:
        """Set the difficulty used from the next reset on."""
        if not 0.0 <= difficulty <= 1.0:
            raise ValueError(f"difficulty must be in [0, 1], got {difficulty!r}")
        self.difficulty = difficulty

    # -- episode set-up ------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Draw a new world; ``seed`` reseeds the generator, so equal seeds give equal episodes."""
        super().reset(seed=seed)
        rng = self.np_random
        world = self.generator.generate(rng, self.difficulty)
        mix = self.params.goal_rule_mix
        rule = self.params.goal_rule if self.params.goal_rule != "mixed" else mix[int(rng.integers(0, len(mix)))]
        costmap_params = replace(
            self.params.costmap,
            track_unknown_space=bool(rng.random() < self.params.track_unknown_probability),
            use_static_layer=bool(rng.random() >= self.params.no_static_layer_probability),
        )
        velocity = (0.0, 0.0)
        if rng.random() < self.params.initial_velocity_probability:
            velocity = (rng.uniform(0.0, 0.7 * self.config.limits.max_linear), rng.uniform(-0.3, 0.3))
        return self.load_world(world, rule, costmap_params, velocity)

    def load_world(
        self, world: HandoverWorld, goal_rule: str = "first_free", costmap_params: CostmapParams | None = None, velocity: tuple[float, float] = (0.0, 0.0)
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Start an episode in a given world; returns like reset()."""
        if goal_rule not in GOAL_RULES:
            raise ValueError(f"unknown goal rule {goal_rule!r}")
        self.world = world
        self.goal_rule = goal_rule
        res = world.resolution
        true_map = GridMap.from_occupied(world.true_occupied, res)
        known_map = GridMap.from_occupied(world.known_occupied, res)
        costmap_params = costmap_params or self.params.costmap
        self.lidar = Lidar(self.params.lidar, true_map)
        self.local_costmap = LocalCostmap(costmap_params, self.robot.footprint, known_map if costmap_params.use_static_layer else None)
        self.checker = CollisionChecker(true_map, self.circumscribed)
        self._occupancy = world.true_occupied.astype(np.float32)
        self.follower = PlanFollower(world.plan, self.params.waypoints)
        self.appeared: list[AppearingObstacle] = []
        self.walk_clock = np.zeros(len(world.walkers))
        """Each walker's own timetable time (s): the episode time less the time it stood aside for the robot."""
        self.walk_offset = np.zeros((len(world.walkers), 2))
        """Each walker's sideways shift (m) from its timetable's line, from stepping aside for the robot."""
        self.held_for = np.zeros(len(world.walkers))
        """How long (s) each walker has been standing for the robot without a break."""
        self.state = RobotState(*world.start, v=float(velocity[0]), w=float(velocity[1]))
        self.steps = 0
        self.time = 0.0
        self.history.clear()
        self._sense()
        distance, bearing = goal_in_robot_frame(self.state.x, self.state.y, self.state.yaw, *self.goal)
        return self._observation(), {"distance": distance, "bearing": bearing, "layout": world.layout}

    # -- sensing -------------------------------------------------------------------------
    def discs(self) -> tuple[np.ndarray, np.ndarray]:
        """Centres (M, 2) and radii (M,) of the people and the appeared obstacles now."""
        items = [(*self._walker_at(i, t), w.radius) for i, (w, t) in enumerate(zip(self.world.walkers, self.walk_clock))]
        items += [(a.x, a.y, a.radius) for a in self.appeared]
        if not items:
            return np.zeros((0, 2)), np.zeros(0)
        array = np.array(items, dtype=np.float64)
        return array[:, :2], array[:, 2]

    def _sense(self) -> None:
        """Scan, update the local costmap, and hand over the goal."""
        s = self.state
        centres, radii = self.discs()
        scan = self.lidar.measure(s.x, s.y, s.yaw, centres, radii, self.np_random)
        valid = np.isfinite(scan)
        mount = self.params.lidar.mount_x
        ox, oy = s.x + mount * math.cos(s.yaw), s.y + mount * math.sin(s.yaw)
        angles = s.yaw + self.lidar.angles[valid]
        ranges = scan[valid].astype(np.float64)
        points = np.stack([ox + ranges * np.cos(angles), oy + ranges * np.sin(angles)], axis=1)
        costs = self.local_costmap.update((s.x, s.y, s.yaw), (ox, oy), points)
        g = self.local_costmap.geometry
        self.costmap = Costmap(costs, g.resolution, g.origin_x, g.origin_y)
        self.follower.update(s.x, s.y)
        self.waypoints = self.follower.waypoints(self.costmap.contains)
        if self.goal_rule == "visible":
            index = visible_goal(costs, g.resolution, g.origin_x, g.origin_y, (s.x, s.y), self.waypoints, self.params.waypoints)
        else:
            blocked = waypoint_blocked(costs, g.resolution, g.origin_x, g.origin_y, self.waypoints, self.params.waypoints.blocked_cost)
            index = sac_goal(blocked, self.goal_rule)
        self.goal = tuple(float(v) for v in self.waypoints[index])

    def _observation(self) -> dict[str, np.ndarray]:
        s = self.state
        pose = (s.x, s.y, s.yaw)
        past = self.history.observe(self.time, self.costmap, pose)
        obs = build_observation(self.costmap, pose, self.goal, (s.v, s.w), self.config.polar, past)
        return {"image": obs.image, "vector": obs.vector}

    def proximity(self) -> float:
        """G(s'): the reward kernel around the robot over the true obstacles, the people and the appeared obstacles."""
        res = self.world.resolution
        s = self.state
        mx, my = math.floor(s.x / res), math.floor(s.y / res)
        value = proximity_penalty(self._occupancy, res, s.x, s.y, self._kernel)
        centres, radii = self.discs()
        cx, cy = (mx + 0.5) * res, (my + 0.5) * res
        reach = self._kernel.shape[0] // 2 * res * math.sqrt(2.0)
        for (x, y), r in zip(centres, radii):
            if math.hypot(x - cx, y - cy) <= r + reach:
                inside = (cx + self._kernel_dx - x) ** 2 + (cy + self._kernel_dy - y) ** 2 <= r * r
                value += float(self._kernel[inside].sum())
        return value

    # -- stepping ------------------------------------------------------------------------
    def _move(self, command: np.ndarray) -> bool:
        """Advance the robot and the people over one control period; True on contact."""
        dt = self.config.control_period / self.params.substeps
        for _ in range(self.params.substeps):
            self.state = step_robot(self.state, float(command[0]), float(command[1]), dt, self.robot)
            self.time += dt
            s = self.state
            self._advance_walkers(s.x, s.y, dt)
            centres, radii = self.discs()
            polygon = transform_footprint(self.robot.footprint, s.x, s.y, s.yaw)
            contact = self.checker.nearest(polygon, s.x, s.y, centres, radii, 0.0)
            if contact is not None and contact.distance <= 0.0:
                return True
        return False

    def _walker_at(self, i: int, clock: float) -> tuple[float, float]:
        x, y = self.world.walkers[i].position(clock)
        return x + self.walk_offset[i, 0], y + self.walk_offset[i, 1]

    def _advance_walkers(self, x: float, y: float, dt: float) -> None:
        """Advance each walker by ``dt`` unless that step would walk it into the robot at (x, y); a walker held
        for longer than yield_patience steps aside until its line passes the robot at a distance."""
        p = self.params
        for i, walker in enumerate(self.world.walkers):
            later = self.walk_clock[i] + dt
            if p.yield_gap >= 0.0 and not walker.oblivious:
                old = self._walker_at(i, self.walk_clock[i])
                new = self._walker_at(i, later)
                wx, wy = new[0] - old[0], new[1] - old[1]
                rx, ry = x - old[0], y - old[1]
                d_old = math.hypot(rx, ry)
                d_new = math.hypot(x - new[0], y - new[1])
                reach = walker.radius + self.circumscribed + p.yield_gap
                norm = math.hypot(wx, wy)
                lateral = abs(wx * ry - wy * rx) / norm if norm > 0.0 else d_old
                if d_new < d_old and lateral < reach:
                    if d_new < reach:
                        self.held_for[i] += dt
                        if self.held_for[i] > p.yield_patience:
                            # At right angles to its way, away from the robot.
                            side = (-wy / norm, wx / norm)
                            if side[0] * rx + side[1] * ry > 0.0:
                                side = (-side[0], -side[1])
                            self.walk_offset[i] += np.multiply(side, p.sidestep_speed * dt)
                        continue
                else:
                    self.held_for[i] = 0.0
            self.walk_clock[i] = later

    def _appear(self) -> None:
        s = self.state
        for obstacle in self.world.appearing:
            if obstacle in self.appeared or self.follower.progress < obstacle.trigger_progress:
                continue
            if math.hypot(obstacle.x - s.x, obstacle.y - s.y) >= obstacle.radius + self.circumscribed + 0.3:
                self.appeared.append(obstacle)

    def step(self, action: np.ndarray) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """Apply one normalised (v, w) action for one control period."""
        if self.world is None:
            raise RuntimeError("step() called before reset()")
        action = np.asarray(action, dtype=np.float32)
        if action.shape != (2,) or not np.all(np.isfinite(action)):
            raise ValueError(f"action must be 2 finite values, got {action!r}")
        goal = self.goal
        s = self.state
        d_old, bearing_old = goal_in_robot_frame(s.x, s.y, s.yaw, *goal)
        command = np.clip(action, -1.0, 1.0) * self._scale + self._bias
        collided = self._move(command)
        self.steps += 1
        self.follower.update(self.state.x, self.state.y)
        self._appear()
        self._sense()
        s = self.state
        d_new, bearing_new = goal_in_robot_frame(s.x, s.y, s.yaw, *goal)
        end = self.world.goal
        reached = not collided and math.hypot(s.x - end[0], s.y - end[1]) <= self.params.goal_tolerance
        lost = not collided and not reached and self.follower.distance_to_plan(s.x, s.y) > self.params.lost_distance
        proximity = self.proximity()
        reward = step_reward(d_old, d_new, bearing_old, bearing_new, collided or lost, reached, proximity, self.config.reward)
        terminated = collided or reached or lost
        truncated = not terminated and self.steps >= self.params.max_steps
        info = {
            "is_success": reached,
            "collision": collided,
            "lost": lost,
            "distance": d_new,
            "bearing": bearing_new,
            "proximity": proximity,
            "layout": self.world.layout,
            "progress": self.follower.progress,
        }
        return self._observation(), float(reward), terminated, truncated, info


class MixedEnv(gym.Env):
    """Each episode a synthetic one (sac_inference.env) or, with probability ``handover_fraction``, a hand-over one."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": []}

    def __init__(self, config: EnvConfig, difficulty: float = 1.0, params: HandoverParams | None = None) -> None:
        """Args:
        config: the environment configuration (its handover_fraction splits the episodes).
        difficulty: in [0, 1], passed to both environments.
        params: the hand-over configuration.
        """
        super().__init__()
        if not 0.0 <= config.handover_fraction <= 1.0:
            raise ValueError(f"handover_fraction must be in [0, 1], got {config.handover_fraction!r}")
        self.config = config
        self.synthetic = SacPlannerEnv(config, difficulty)
        self.handover = HandoverEnv(config, difficulty, params)
        self.observation_space = self.synthetic.observation_space
        self.action_space = self.synthetic.action_space
        self.active: gym.Env = self.synthetic

    @property
    def steps(self) -> int:
        """Steps of the current episode."""
        return self.active.steps

    def set_difficulty(self, difficulty: float) -> None:
        """Set the difficulty of both environments from the next reset on."""
        self.synthetic.set_difficulty(difficulty)
        self.handover.set_difficulty(difficulty)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Draw which kind of episode comes next, then reset that environment from the same random stream."""
        super().reset(seed=seed)
        self.active = self.handover if self.np_random.random() < self.config.handover_fraction else self.synthetic
        self.active.np_random = self.np_random
        obs, info = self.active.reset()
        info["kind"] = "handover" if self.active is self.handover else "synthetic"
        return obs, info

    def step(self, action: np.ndarray) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """Step the current episode's environment."""
        return self.active.step(action)


def handover_params(config: EnvConfig, base: HandoverParams | None = None) -> HandoverParams:
    """``base`` (default HandoverParams()) with the hand-over options an EnvConfig carries: the share of oblivious
    walkers (``handover_oblivious_fraction``) and the goal rules drawn per episode (``handover_goal_rules``)."""
    base = base or HandoverParams()
    people = replace(base.world.people, oblivious_fraction=config.handover_oblivious_fraction)
    rules = tuple(config.handover_goal_rules)
    return replace(base, world=replace(base.world, people=people), goal_rule="mixed" if len(rules) > 1 else rules[0], goal_rule_mix=rules)


def make_env(config: EnvConfig, difficulty: float = 1.0, params: HandoverParams | None = None) -> gym.Env:
    """The environment for ``config.scenarios`` ``handover`` or ``mixed``; ``params`` default to handover_params(config)."""
    params = params or handover_params(config)
    if config.scenarios == "handover":
        return HandoverEnv(config, difficulty, params)
    if config.scenarios == "mixed":
        return MixedEnv(config, difficulty, params)
    raise ValueError(f"sac_training builds the handover and mixed scenario sets, not {config.scenarios!r}")
