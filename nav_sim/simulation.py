"""The simulation loop: fixed-step physics, LiDAR and planner at their own rates.

Time is ``step * dt`` with an integer step counter, so runs are exactly repeatable for a
given episode (its seed fixes every random draw). The goal is received at t = 0, where the
scenario clock starts. In each step: a command that is due takes effect; the LiDAR scans
when due; when the costmaps' update is due (:class:`nav_sim.loop_timing.LoopTiming`) the local
and global costmaps are updated from the latest scan that has reached them; at the control
rate and phase the executive (move_base's state machine, :mod:`nav_sim.move_base`) runs one
cycle: it hands a new plan to the planner, calls it, replans or recovers as move_base would; a
running rotate recovery commands at its own rate; then the robot moves one physics step,
agents move, and collision, goal and time limit are checked.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hlp_common.costmap import Costmap
from hlp_common.costs import INSCRIBED_INFLATED_OBSTACLE, NO_INFORMATION
from hlp_common.inflation import footprint_radii
from nav_sim.agents import DiscAgent, agent_discs
from nav_sim.collision import CollisionChecker
from nav_sim.costmap import CostmapParams, LayeredCostmap, global_costmap_params
from nav_sim.global_planner import DijkstraParams, PlanningError, plan_path
from nav_sim.grid import GridMap
from nav_sim.lidar import Lidar, LidarParams, front_distance
from nav_sim.loop_timing import LoopTiming, resolve
from nav_sim.move_base import MoveBaseParams, footprint_blocked, make_executive
from nav_sim.navfn import navfn_plan
from nav_sim.planners.protocol import LocalPlanner, PlannerInput
from nav_sim.robot import RobotParams, RobotState, step_robot, transform_footprint


class ScenarioError(ValueError):
    """An episode cannot be set up (start or goal in an obstacle, no path...)."""


@dataclass
class SimConfig:
    """Rates and limits of the loop.

    Attributes:
        physics_rate: physics steps per second (>= 50).
        planner_rate: control cycles per second, move_base's controller_frequency (the paper: 5 Hz).
        time_limit: a run that has not reached the goal by then (s) is a timeout.
        goal_radius: success when the robot origin is this close (m) to the goal.
        replan_period: replan the global path every so many seconds; None never replans
            this way (move_base's own replanning is ``MoveBaseParams.planner_frequency``).
        clearance_cap: clearances above this (m) are reported as this value.
        known_map: the robot knows the static map (the costmaps' static layers, where their
            parameters ask for one, hold it). When false (the BARN Challenge's setting) no
            costmap has a static layer, and at each ``replan_period`` the path is replanned
            on what was seen if the rest of the current path crosses a newly seen obstacle.
    """

    physics_rate: float = 50.0
    planner_rate: float = 5.0
    time_limit: float = 90.0
    goal_radius: float = 0.3
    replan_period: float | None = None
    clearance_cap: float = 2.0
    known_map: bool = True

    def __post_init__(self) -> None:

        """Check the fields; raise ValueError naming a bad one."""
        if not (math.isfinite(self.physics_rate) and self.physics_rate >= 50.0):
            raise ValueError(f"SimConfig.physics_rate must be >= 50 Hz, got {self.physics_rate!r}")
        for name in ("planner_rate", "time_limit", "goal_radius", "clearance_cap"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"SimConfig.{name} must be > 0, got {value!r}")
        if self.replan_period is not None and not (self.replan_period > 0):
            raise ValueError(f"SimConfig.replan_period must be > 0 or None, got {self.replan_period!r}")


def steps_per(physics_rate: float, rate: float, what: str) -> int:
    """Physics steps between two events at ``rate``; the rates must divide evenly."""
    ratio = physics_rate / rate
    n = round(ratio)
    if n < 1 or abs(ratio - n) > 1e-6:
        raise ValueError(f"{what} rate {rate} Hz must divide the physics rate {physics_rate} Hz")
    return n


@dataclass
class Episode:
    """Everything one run needs.

    Attributes:
        name: scenario name (e.g. "C3" or "barn_017").
        world: static map of the true world, also the known map.
        agents: dynamic obstacles, unknown to the map.
        start: start pose (x, y, yaw).
        goal: goal pose (x, y, yaw).
        seed: seed of the run's random draws (sensor noise).
        robot: robot parameters.
        lidar: LiDAR parameters.
        costmap: local costmap layers and parameters (move_base's local_costmap).
        global_costmap: global costmap layers and parameters (move_base's global_costmap).
        move_base: the executive and its options.
        config: loop rates and limits.
        timing: when the costmaps are updated and commands act within the loop (the ROS loop's
            timing; ``LoopTiming.ideal()`` is the lockstep loop).
        meta: scenario details kept with the results (seed index, swapped start/goal, ...).
    """

    name: str
    world: GridMap
    agents: list[DiscAgent]
    start: tuple[float, float, float]
    goal: tuple[float, float, float]
    seed: int = 0
    robot: RobotParams = field(default_factory=RobotParams)
    lidar: LidarParams = field(default_factory=LidarParams)
    costmap: CostmapParams = field(default_factory=CostmapParams)
    global_costmap: CostmapParams = field(default_factory=global_costmap_params)
    move_base: MoveBaseParams = field(default_factory=MoveBaseParams)
    config: SimConfig = field(default_factory=SimConfig)
    timing: LoopTiming = field(default_factory=LoopTiming)
    meta: dict[str, Any] = field(default_factory=dict)


@dataclass
class RunTrace:
    """Everything recorded during a run (arrays are filled at the end of the run).

    Attributes:
        states: (T, 6) physics-rate [t, x, y, yaw, v, w], including t = 0.
        cycles: (C, 8) per planner cycle [t, x, y, yaw, v, w, cmd_v, cmd_w].
        modes: planner mode (str) per cycle.
        compute_ms: planner wall time (ms) per cycle.
        infos: planner info dict per cycle.
        front: (S, 2) per scan [t, nearest valid return within +-45 degrees, nan if none].
        agents: (A, 4) per scan and present agent [t, agent index, x, y].
        plan: the global plan used (the first one).
        events: (t, what) of the executive: plans, controller failures, recoveries, abort.
        agent_radii: (N,) radius (m) of each agent by its index in ``agents``; empty when unknown
            (a trace read from a bag, whose people are seen returns).
        footprint: (K, 2) the robot's footprint polygon in its own frame; empty when unknown.
    """

    states: np.ndarray
    cycles: np.ndarray
    modes: list[str]
    compute_ms: np.ndarray
    infos: list[dict[str, Any]]
    front: np.ndarray
    agents: np.ndarray
    plan: np.ndarray
    events: list[tuple[float, str]] = field(default_factory=list)
    agent_radii: np.ndarray = field(default_factory=lambda: np.zeros(0))
    footprint: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))


@dataclass
class RunResult:
    """Outcome of one run.

    Attributes:
        scenario: scenario name.
        planner: planner name.
        seed: the run's seed.
        outcome: "success", "collision", "timeout", "aborted" (move_base gave up) or "failure".
        time: simulated time at the end (s).
        message: why a failure happened ("" otherwise).
        collision: where and when a collision happened: t, x, y (robot), contact x, y, kind.
        min_clearance: smallest footprint-to-obstacle distance (m), capped.
        trace: recorded data (None when the run failed before it started).
        meta: scenario details.
    """

    scenario: str
    planner: str
    seed: int
    outcome: str
    time: float
    message: str = ""
    collision: dict[str, Any] | None = None
    min_clearance: float = math.nan
    trace: RunTrace | None = None
    meta: dict[str, Any] = field(default_factory=dict)


def pose_problem(
    world: GridMap, checker: CollisionChecker, footprint: np.ndarray, pose: tuple[float, float, float]
) -> str | None:
    """Why the robot cannot stand at ``pose`` in ``world``, or None when it can.

    Args:
        world: the static map.
        checker: the collision checker of ``world`` (its circumscribed radius that of ``footprint``).
        footprint: the robot's footprint polygon in its own frame.
        pose: (x, y, yaw).

    Returns:
        None, or the reason: the pose is not finite, lies outside the map, or the footprint
        touches an obstacle cell (the message names the pose and the cell).
    """
    if not all(math.isfinite(v) for v in pose):
        return f"{tuple(pose)} is not finite"
    x0, x1, y0, y1 = world.extent
    if not (x0 <= pose[0] < x1 and y0 <= pose[1] < y1):
        return f"({pose[0]:.3f}, {pose[1]:.3f}) lies outside the map"
    contact = checker.nearest_cell(transform_footprint(footprint, *pose), pose[0], pose[1], 0.0)
    if contact is not None:
        return (
            f"({pose[0]:.3f}, {pose[1]:.3f}) lies in an obstacle "
            f"(the footprint touches the cell at {contact.point[0]:.3f}, {contact.point[1]:.3f})"
        )
    return None


class Simulation:
    """One robot in one world, stepped at the physics rate.

    Args:
        episode: the world, agents, start, goal and parameters.

    Attributes:
        record: keep the per-step trace (set it false for endless runs such as the ROS bridge).

    Raises:
        ScenarioError: the start or goal lies in an obstacle, or no global path exists.
    """

    def __init__(self, episode: Episode) -> None:
        self.episode = episode
        cfg = episode.config
        self.dt = 1.0 / cfg.physics_rate
        self.lidar_every = steps_per(cfg.physics_rate, episode.lidar.rate, "LiDAR")
        self.planner_every = steps_per(cfg.physics_rate, cfg.planner_rate, "planner")
        self.timing = resolve(episode.timing, cfg.physics_rate, cfg.planner_rate, episode.seed)
        self.replan_every = (
            steps_per(cfg.physics_rate, 1.0 / cfg.replan_period, "replanning") if cfg.replan_period else 0
        )
        self.world = episode.world
        self.robot = episode.robot
        self.rng = np.random.default_rng(episode.seed)
        known = episode.world if cfg.known_map else None
        self.local_costmap = LayeredCostmap(episode.costmap, episode.robot.footprint, known, extent=episode.world)
        self.global_costmap = LayeredCostmap(episode.global_costmap, episode.robot.footprint, known, extent=episode.world)
        self.footprint = self.local_costmap.footprint
        _, circumscribed = footprint_radii(episode.robot.footprint)
        self.checker = CollisionChecker(episode.world, circumscribed)
        self.lidar = Lidar(episode.lidar, episode.world)
        self.global_costs = self.global_costmap.combine()
        self._global_stale = False
        self._check_pose("start", episode.start)
        self._check_pose("goal", episode.goal)
        self.plan = self.make_plan(episode.start)
        self.executive = make_executive(episode.move_base, self)
        self._planner: LocalPlanner | None = None
        self._planner_name = ""
        self._first_plan: np.ndarray | None = None
        self._snapshot: Costmap | None = None
        self._rotate_every = max(1, round(cfg.physics_rate / episode.move_base.rotate_frequency))
        self.state = RobotState(*episode.start)
        self.step_index = 0
        self.command = (0.0, 0.0)
        self.command_time = -math.inf
        self._due_commands: list[tuple[int, float, float]] = []
        self.scan: np.ndarray | None = None
        self.scan_pose = episode.start
        self._recent_scans: list[tuple[int, np.ndarray, tuple[float, float, float]]] = []
        self.outcome: str | None = None
        self.message = ""
        self.collision: dict[str, Any] | None = None
        self.min_clearance = cfg.clearance_cap
        self.record = True
        self._agent_cache: tuple[int, tuple[np.ndarray, np.ndarray]] = (-1, (np.zeros((0, 2)), np.zeros(0)))
        self._states: list[tuple[float, ...]] = [(0.0, *episode.start, 0.0, 0.0)]
        self._cycles: list[tuple[float, ...]] = []
        self._modes: list[str] = []
        self._compute: list[float] = []
        self._infos: list[dict[str, Any]] = []
        self._front: list[tuple[float, float]] = []
        self._agents: list[tuple[float, float, float, float]] = []
        self._update_clearance()

    # -- set-up -------------------------------------------------------------------------
    def _check_pose(self, name: str, pose: tuple[float, float, float]) -> None:
        problem = pose_problem(self.world, self.checker, self.robot.footprint, pose)
        if problem is not None:
            raise ScenarioError(f"scenario {self.episode.name}: {name} {problem}")

    def _global_costs(self) -> np.ndarray:
        """The global costmap's master grid, combined again only when its layers changed."""
        if self._global_stale:
            self.global_costs = self.global_costmap.combine()
            self._global_stale = False
        return self.global_costs

    def _plan_on(self, costs: np.ndarray, start: tuple[float, float]) -> np.ndarray:
        """The chosen global planner's plan from ``start`` to the goal (raises PlanningError)."""
        g = self.global_costmap.geometry
        if self.episode.move_base.base_global_planner == "navfn":
            return navfn_plan(costs, g.resolution, g.origin_x, g.origin_y, start, self.episode.goal)
        return plan_path(costs, g.resolution, g.origin_x, g.origin_y, start, self.episode.goal, DijkstraParams())

    def make_plan(self, start: tuple[float, float, float]) -> np.ndarray:
        """Global plan from ``start`` to the goal on the global costmap."""
        try:
            return self._plan_on(self._global_costs(), start[:2])
        except PlanningError as exc:
            raise ScenarioError(f"scenario {self.episode.name}: {exc}") from None

    # -- state ---------------------------------------------------------------------------
    @property
    def time(self) -> float:
        """Simulated time (s)."""
        return self.step_index * self.dt

    @property
    def done(self) -> bool:
        """True once the run has an outcome."""
        return self.outcome is not None

    def agent_discs(self) -> tuple[np.ndarray, np.ndarray]:
        """Centres and radii of the agents present now (computed once per step)."""
        if self._agent_cache[0] != self.step_index:
            self._agent_cache = (self.step_index, agent_discs(self.episode.agents, self.time))
        return self._agent_cache[1]

    def set_command(self, v: float, w: float) -> None:
        """Command a body velocity from now on (it times out after ``cmd_timeout``)."""
        self.command = (float(v), float(w))
        self.command_time = self.time

    def _apply_due_commands(self) -> None:
        """Commands whose delay has run out take effect in this step, in the order they were sent."""
        due = [c for c in self._due_commands if c[0] <= self.step_index]
        if due:
            self._due_commands = [c for c in self._due_commands if c[0] > self.step_index]
            for _step, v, w in due:
                self.set_command(v, w)

    def sensor_origin(self, pose: tuple[float, float, float]) -> tuple[float, float]:
        """LiDAR position for a robot pose."""
        mx = self.episode.lidar.mount_x
        return pose[0] + mx * math.cos(pose[2]), pose[1] + mx * math.sin(pose[2])

    # -- sensing and planning -------------------------------------------------------------
    def take_scan(self) -> np.ndarray:
        """Scan now and remember it for the next costmap update."""
        s = self.state
        centres, radii = self.agent_discs()
        self.scan = self.lidar.measure(s.x, s.y, s.yaw, centres, radii, self.rng)
        self.scan_pose = (s.x, s.y, s.yaw)
        self._recent_scans = [*self._recent_scans[-3:], (self.step_index, self.scan, self.scan_pose)]
        if self.record:
            t = self.time
            self._front.append((t, front_distance(self.scan, self.lidar.angles)))
            present = [i for i, a in enumerate(self.episode.agents) if a.is_present(t)]
            for i, c in zip(present, centres, strict=True):
                self._agents.append((t, float(i), float(c[0]), float(c[1])))
        return self.scan

    def scan_points(self, scan: np.ndarray | None = None, pose: tuple[float, float, float] | None = None) -> np.ndarray:
        """Valid returns of a scan (default: the latest) taken at ``pose`` as (P, 2) points in the odom frame."""
        if scan is None:
            scan, pose = self.scan, self.scan_pose
        if scan is None or pose is None:
            return np.zeros((0, 2))
        valid = np.isfinite(scan)
        yaw = pose[2]
        ox, oy = self.sensor_origin(pose)
        r = scan[valid].astype(np.float64)
        a = yaw + self.lidar.angles[valid]
        return np.stack([ox + r * np.cos(a), oy + r * np.sin(a)], axis=1)

    def costmap_scan(self) -> tuple[np.ndarray | None, tuple[float, float, float]]:
        """The scan a costmap update in this step sees: the latest taken ``scan_delay`` steps ago or
        earlier (at step 0 the first one: the costmap built while the robot waited for its goal)."""
        latest = self.step_index - self.timing.scan_delay
        seen = [(scan, pose) for step, scan, pose in self._recent_scans if step <= latest]
        if seen:
            return seen[-1]
        if self._recent_scans:
            return self._recent_scans[0][1], self._recent_scans[0][2]
        return self.scan, self.scan_pose

    def update_costmap(self, scan: np.ndarray | None = None, scan_pose: tuple[float, float, float] | None = None) -> Costmap:
        """Update the local costmap from a scan (default: the latest); returns a copy for the planner."""
        if scan is None:
            scan, scan_pose = self.scan, self.scan_pose
        s = self.state
        self.local_costmap.update((s.x, s.y, s.yaw), self.sensor_origin(scan_pose), self.scan_points(scan, scan_pose))
        g = self.local_costmap.geometry
        return Costmap(self.local_costmap.costs.copy(), g.resolution, g.origin_x, g.origin_y)

    def update_global_costmap(self, scan: np.ndarray | None = None,
                              scan_pose: tuple[float, float, float] | None = None) -> None:
        """Update the global costmap's layers from a scan (default: the latest; combined when a plan needs it)."""
        if not self.global_costmap.params.use_obstacle_layer:
            return
        if scan is None:
            scan, scan_pose = self.scan, self.scan_pose
        s = self.state
        self.global_costmap.update_layers((s.x, s.y, s.yaw), self.sensor_origin(scan_pose), self.scan_points(scan, scan_pose))
        self._global_stale = True

    def planner_input(self, costmap: Costmap) -> PlannerInput:
        """Input of the next planner cycle."""
        s = self.state
        scan = (self.scan, self.lidar.angles) if self.scan is not None else None
        return PlannerInput(
            costmap, (s.x, s.y, s.yaw), (s.v, s.w), self.plan, self.episode.goal, self.time, self.footprint, scan
        )

    # -- physics -------------------------------------------------------------------------
    def step_physics(self) -> None:
        """Move the robot and the agents by one physics step and check the outcome."""
        if self.done:
            return
        cmd_v, cmd_w = self.command
        if self.time - self.command_time > self.robot.cmd_timeout + 1e-9:
            cmd_v, cmd_w = 0.0, 0.0
        self.state = step_robot(self.state, cmd_v, cmd_w, self.dt, self.robot)
        self.step_index += 1
        s = self.state
        if self.record:
            self._states.append((self.time, s.x, s.y, s.yaw, s.v, s.w))
        self._update_clearance()
        if self.done:
            return
        goal = self.episode.goal
        if math.hypot(s.x - goal[0], s.y - goal[1]) <= self.episode.config.goal_radius:
            self.outcome = "success"
        elif self.time >= self.episode.config.time_limit - 1e-9:
            self.outcome = "timeout"

    def _update_clearance(self) -> None:
        s = self.state
        polygon = transform_footprint(self.robot.footprint, s.x, s.y, s.yaw)
        centres, radii = self.agent_discs()
        contact = self.checker.nearest(polygon, s.x, s.y, centres, radii, self.min_clearance)
        if contact is None:
            return
        self.min_clearance = min(self.min_clearance, contact.distance)
        if contact.distance <= 0.0:
            self.outcome = "collision"
            self.collision = {
                "t": self.time,
                "x": s.x,
                "y": s.y,
                "yaw": s.yaw,
                "contact_x": contact.point[0],
                "contact_y": contact.point[1],
                "kind": contact.kind,
            }
            if contact.kind == "agent":
                present = [a for a in self.episode.agents if a.is_present(self.time)]
                self.collision["agent"] = present[contact.agent_index].name

    def fail(self, message: str) -> None:
        """End the run as a failure (e.g. the planner returned NaN)."""
        self.outcome = "failure"
        self.message = message

    # -- batch loop ----------------------------------------------------------------------
    def run(self, planner: LocalPlanner, planner_name: str | None = None) -> RunResult:
        """Drive the episode with ``planner`` until success, collision, timeout, abort or failure."""
        name = planner_name or getattr(planner, "name", type(planner).__name__)
        self._planner, self._planner_name = planner, name
        planner.reset(self.plan, self.footprint)
        executive = self.executive
        timing = self.timing
        cycle_at_goal = self.episode.move_base.executive == "move_base"
        while not self.done:
            k = self.step_index
            self._apply_due_commands()
            if k % self.lidar_every == 0:
                self.take_scan()
            if timing.costmap_due(k):
                scan, scan_pose = self.costmap_scan()
                self._snapshot = self.update_costmap(scan, scan_pose)
                self.update_global_costmap(scan, scan_pose)
            if self.replan_every and k > 0 and k % self.replan_every == 0:
                self._replan(planner)
            if k == 0:
                executive.goal_received()
            if timing.control_due(k, cycle_at_goal):
                executive.cycle()
                if executive.aborted and not self.done:
                    self.outcome = "aborted"
                    self.message = executive.aborted
                if self.done:
                    break
            if executive.behaviour is not None and k % self._rotate_every == 0:
                executive.behaviour_step()
            self.step_physics()
        return self.result(name)

    # -- what the executive drives (nav_sim.move_base.NavigationHost) ---------------------
    def robot_pose(self) -> tuple[float, float, float]:
        """Current pose (x, y, yaw)."""
        s = self.state
        return s.x, s.y, s.yaw

    def make_global_plan(self) -> np.ndarray | None:
        """A plan from the current pose on the current global costmap (the robot's cell counted free, as navfn does), or None."""
        s = self.state
        costs = self._global_costs().copy()
        g = self.global_costmap.geometry
        cell = g.world_to_map(s.x, s.y)
        if cell is not None:
            costs[cell[1], cell[0]] = 0
        try:
            return self._plan_on(costs, (s.x, s.y))
        except PlanningError:
            return None

    def initial_plan(self) -> np.ndarray:
        """The plan made when the episode was set up."""
        return self._first_plan if self._first_plan is not None else self.plan

    def hand_plan(self, plan: np.ndarray) -> None:
        """Give the planner a new global plan (setPlan)."""
        if self._first_plan is None:
            self._first_plan = plan
        self.plan = plan
        if self._planner is not None:
            self._planner.set_plan(plan)

    def control(self) -> tuple[float, float, bool]:
        """One planner call on this cycle's costmap: (v, w, valid); a raising or non-finite planner ends the run."""
        if self._planner is None:
            return 0.0, 0.0, False
        return self._planner_cycle(self._planner, self._planner_name, self._snapshot)

    def publish(self, v: float, w: float) -> None:
        """Publish a velocity command (it acts after the timing's ``command_delay``)."""
        if self.timing.command_delay == 0:
            self.set_command(v, w)
        else:
            self._due_commands.append((self.step_index + self.timing.command_delay, float(v), float(w)))

    def reset_costmaps(self, reset_distance: float) -> None:
        """Forget both obstacle layers outside a square of side ``reset_distance`` around the robot."""
        s = self.state
        for costmap in (self.local_costmap, self.global_costmap):
            if costmap.params.use_obstacle_layer:
                costmap.reset_outside(s.x, s.y, reset_distance)
        self.local_costmap.combine()
        self._global_stale = True

    def footprint_blocked(self, x: float, y: float, yaw: float) -> bool:
        """The footprint at this pose touches a lethal or unknown cell of the local costmap."""
        g = self.local_costmap.geometry
        polygon = transform_footprint(self.footprint, x, y, yaw)
        return footprint_blocked(self.local_costmap.costs, g.resolution, (g.origin_x, g.origin_y), polygon)

    def _replan(self, planner: LocalPlanner) -> None:
        s = self.state
        if not self.episode.config.known_map and not self._plan_blocked():
            return
        try:
            self.plan = self.make_plan((s.x, s.y, s.yaw))
        except ScenarioError:
            return  # keep the old plan when the robot stands where no plan starts
        planner.set_plan(self.plan)

    def _plan_blocked(self) -> bool:
        """True if the rest of the plan crosses a lethal or inscribed cell of the global costmap."""
        s = self.state
        plan = self.plan
        k = int(np.argmin(np.hypot(plan[:, 0] - s.x, plan[:, 1] - s.y)))
        mx, my, inside = self.world.world_to_map(plan[k:, 0], plan[k:, 1])
        costs = self._global_costs()[my[inside], mx[inside]]
        return bool(np.any((costs >= INSCRIBED_INFLATED_OBSTACLE) & (costs != NO_INFORMATION)))

    def _planner_cycle(self, planner: LocalPlanner, name: str, costmap: Costmap) -> tuple[float, float, bool]:
        inp = self.planner_input(costmap)
        start = time.perf_counter()
        try:
            out = planner.compute(inp)
        except Exception as exc:  # noqa: BLE001 - any planner error ends this run, not the batch
            self.fail(f"planner '{name}' raised {type(exc).__name__}: {exc}")
            return 0.0, 0.0, False
        elapsed = (time.perf_counter() - start) * 1e3
        try:
            v, w = float(out.v), float(out.w)
        except (TypeError, ValueError, AttributeError):
            self.fail(f"planner '{name}' returned {out!r}, not a PlannerOutput with numeric v and w")
            return 0.0, 0.0, False
        if not (math.isfinite(v) and math.isfinite(w)):
            self.fail(f"planner '{name}' returned a non-finite command (v={v}, w={w}) at t={self.time:.2f} s")
            return 0.0, 0.0, False
        info = dict(out.info) if isinstance(out.info, dict) else {}
        valid = bool(info.get("valid", True))
        s = self.state
        self._cycles.append((self.time, s.x, s.y, s.yaw, s.v, s.w, v if valid else 0.0, w if valid else 0.0))
        self._modes.append(str(info.get("mode", name)))
        self._compute.append(elapsed)
        self._infos.append(info)
        return v, w, valid

    def trace(self) -> RunTrace:
        """The data recorded so far."""
        return RunTrace(
            states=np.array(self._states, dtype=np.float64).reshape(-1, 6),
            cycles=np.array(self._cycles, dtype=np.float64).reshape(-1, 8),
            modes=list(self._modes),
            compute_ms=np.array(self._compute, dtype=np.float64),
            infos=list(self._infos),
            front=np.array(self._front, dtype=np.float64).reshape(-1, 2),
            agents=np.array(self._agents, dtype=np.float64).reshape(-1, 4),
            plan=self._first_plan if self._first_plan is not None else self.plan,
            events=list(self.executive.events),
            agent_radii=np.array([a.radius for a in self.episode.agents], dtype=np.float64),
            footprint=np.asarray(self.robot.footprint, dtype=np.float64).copy(),
        )

    def result(self, planner_name: str) -> RunResult:
        """The run's result (outcome, recorded data)."""
        ep = self.episode
        return RunResult(
            scenario=ep.name,
            planner=planner_name,
            seed=ep.seed,
            outcome=self.outcome or "timeout",
            time=self.time,
            message=self.message,
            collision=self.collision,
            min_clearance=self.min_clearance,
            trace=self.trace(),
            meta=dict(ep.meta),
        )
