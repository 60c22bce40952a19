"""move_base's executive: when the global plan is made, when the controller runs, what a failure does.

:class:`MoveBase` is the state machine of move_base (PLANNING, CONTROLLING, CLEARING) driven once
per control cycle, with its options and defaults: plan once per goal (``planner_frequency`` 0)
and again after every controller failure, ``controller_patience`` before recovery,
``planner_patience`` / ``max_planning_retries`` for failed plans, ``oscillation_timeout`` /
``oscillation_distance``, and the default recovery behaviours (conservative reset, rotate,
aggressive reset, rotate), after which the goal is aborted. A plan the planner makes in one
cycle reaches the controller in the next one, as move_base's planner thread hands it over.

``executive: controller`` is the loop of local_planner_harness instead: the plan made at the
start, the controller every cycle, a failed cycle commands zero velocity, no recovery.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from hlp_common.costs import LETHAL_OBSTACLE, NO_INFORMATION
from nav_sim.raytrace import polygon_outline_cells

EXECUTIVES = ("move_base", "controller")
GLOBAL_PLANNERS = ("navfn", "dijkstra")


@dataclass
class MoveBaseParams:
    """move_base's options (its parameter names and defaults) and the executive to run.

    The control rate is ``SimConfig.planner_rate`` (move_base's ``controller_frequency``).

    Attributes:
        executive: "move_base" (this state machine) or "controller" (local_planner_harness: the
            controller every cycle, no replanning after failures, no recovery).
        base_global_planner: "navfn" (navfn's potential and gradient path, :mod:`nav_sim.navfn`)
            or "dijkstra" (8-connected Dijkstra through cell centres).
        planner_frequency: global replanning rate (Hz); 0 plans once per goal and again only
            when the controller fails.
        planner_patience: seconds of failed planning before the recoveries start.
        controller_patience: seconds without a valid command before the recoveries start.
        max_planning_retries: failed plans before the recoveries start (-1: no limit).
        oscillation_timeout: seconds without moving ``oscillation_distance`` before the
            recoveries start (0: never).
        oscillation_distance: distance (m) that counts as progress for the oscillation timer.
        recovery_behavior_enabled: run the recoveries (else a failure aborts at once).
        clearing_rotation_allowed: include the rotate recoveries.
        conservative_reset_dist: side (m) of the square kept by the conservative reset.
        circumscribed_radius: move_base's ``local_costmap/circumscribed_radius`` (m); the
            aggressive reset keeps a square of four times it.
        rotate_frequency: rotate recovery command rate (Hz; ``rotate_recovery/frequency``).
        rotate_sim_granularity: angle step (rad) of its collision check (``sim_granularity``).
        rotate_acc_lim_theta: its ``TrajectoryPlannerROS/acc_lim_theta`` (rad/s^2).
        rotate_max_vel_theta: its ``TrajectoryPlannerROS/max_vel_theta`` (rad/s).
        rotate_min_in_place_vel_theta: its ``TrajectoryPlannerROS/min_in_place_vel_theta`` (rad/s).
        rotate_yaw_goal_tolerance: its ``TrajectoryPlannerROS/yaw_goal_tolerance`` (rad).
    """

    executive: str = "move_base"
    base_global_planner: str = "navfn"
    planner_frequency: float = 0.0
    planner_patience: float = 5.0
    controller_patience: float = 15.0
    max_planning_retries: int = -1
    oscillation_timeout: float = 0.0
    oscillation_distance: float = 0.5
    recovery_behavior_enabled: bool = True
    clearing_rotation_allowed: bool = True
    conservative_reset_dist: float = 3.0
    circumscribed_radius: float = 0.46
    rotate_frequency: float = 20.0
    rotate_sim_granularity: float = 0.017
    rotate_acc_lim_theta: float = 3.2
    rotate_max_vel_theta: float = 1.0
    rotate_min_in_place_vel_theta: float = 0.4
    rotate_yaw_goal_tolerance: float = 0.10

    def __post_init__(self) -> None:

        """Check the fields; raise ValueError naming a bad one."""
        if self.executive not in EXECUTIVES:
            raise ValueError(f"MoveBaseParams.executive must be one of {EXECUTIVES}, got {self.executive!r}")
        if self.base_global_planner not in GLOBAL_PLANNERS:
            raise ValueError(
                f"MoveBaseParams.base_global_planner must be one of {GLOBAL_PLANNERS}, got {self.base_global_planner!r}"
            )
        for name in ("planner_frequency", "planner_patience", "controller_patience", "oscillation_timeout",
                     "oscillation_distance", "conservative_reset_dist", "circumscribed_radius"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
                raise ValueError(f"MoveBaseParams.{name} must be finite and >= 0, got {value!r}")
        for name in ("rotate_frequency", "rotate_sim_granularity", "rotate_max_vel_theta", "rotate_acc_lim_theta"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"MoveBaseParams.{name} must be > 0, got {value!r}")
        if not isinstance(self.max_planning_retries, int) or self.max_planning_retries < -1:
            raise ValueError(f"MoveBaseParams.max_planning_retries must be an integer >= -1, got {self.max_planning_retries!r}")


def footprint_blocked(costs: np.ndarray, resolution: float, origin: tuple[float, float], polygon: np.ndarray) -> bool:
    """True when the footprint outline (world polygon) touches a lethal or unknown cell, or leaves the grid.

    base_local_planner's CostmapModel check, which the rotate recovery uses.
    """
    mx = np.floor((polygon[:, 0] - origin[0]) / resolution).astype(np.int64)
    my = np.floor((polygon[:, 1] - origin[1]) / resolution).astype(np.int64)
    size_y, size_x = costs.shape
    if mx.min() < 0 or my.min() < 0 or mx.max() >= size_x or my.max() >= size_y:
        return True
    cx, cy = polygon_outline_cells(mx, my)
    values = costs[cy, cx]
    return bool(np.any((values == LETHAL_OBSTACLE) | (values == NO_INFORMATION)))


class RotateRecovery:
    """move_base's rotate recovery: one turn in place, stopped before a predicted collision.

    Args:
        params: the rotate_* options.
        start_yaw: heading when the behaviour starts.
    """

    def __init__(self, params: MoveBaseParams, start_yaw: float) -> None:
        self.params = params
        self.start_yaw = start_yaw
        self.got_180 = False
        self.done = False
        self.message = ""

    def command(self, x: float, y: float, yaw: float, blocked: Callable[[float, float, float], bool]) -> float:
        """Angular velocity for this step (0 and ``done`` once the turn is complete or blocked)."""
        p = self.params
        if self.got_180 and abs(_angle_diff(yaw, self.start_yaw)) <= p.rotate_yaw_goal_tolerance:
            self.done = True
            return 0.0
        if not self.got_180:
            to_180 = abs(_angle_diff(yaw, self.start_yaw + math.pi))
            left = math.pi + to_180
            if to_180 < p.rotate_yaw_goal_tolerance:
                self.got_180 = True
        else:
            left = abs(_angle_diff(yaw, self.start_yaw))
        angle = 0.0
        while angle < left:
            if blocked(x, y, yaw + angle):
                self.done = True
                self.message = "rotate recovery stopped: a potential collision"
                return 0.0
            angle += p.rotate_sim_granularity
        vel = math.sqrt(2.0 * p.rotate_acc_lim_theta * left)
        return min(max(vel, p.rotate_min_in_place_vel_theta), p.rotate_max_vel_theta)


def _angle_diff(a: float, b: float) -> float:
    """Shortest signed angle from a to b."""
    d = b - a
    return math.atan2(math.sin(d), math.cos(d))


PLANNING, CONTROLLING, CLEARING = "PLANNING", "CONTROLLING", "CLEARING"
TRIGGER_PLANNING, TRIGGER_CONTROLLING, TRIGGER_OSCILLATION = "planning", "controlling", "oscillation"


class NavigationHost:
    """What the executive needs from the simulation (implemented by :class:`nav_sim.simulation.Simulation`)."""

    time: float

    def robot_pose(self) -> tuple[float, float, float]:
        """Current pose (x, y, yaw)."""
        raise NotImplementedError

    def make_global_plan(self) -> np.ndarray | None:
        """A plan from the current pose on the current global costmap, or None."""
        raise NotImplementedError

    def initial_plan(self) -> np.ndarray:
        """The plan made when the episode was set up (what the bridge publishes as ``~plan``)."""
        raise NotImplementedError

    def hand_plan(self, plan: np.ndarray) -> None:
        """Give the controller a new plan (setPlan)."""
        raise NotImplementedError

    def control(self) -> tuple[float, float, bool]:
        """One controller call: (v, w, valid); the host records it."""
        raise NotImplementedError

    def publish(self, v: float, w: float) -> None:
        """Publish a velocity command."""
        raise NotImplementedError

    def reset_costmaps(self, reset_distance: float) -> None:
        """Forget the obstacle layers outside a square of this side around the robot."""
        raise NotImplementedError

    def footprint_blocked(self, x: float, y: float, yaw: float) -> bool:
        """The footprint at this pose touches a lethal or unknown local-costmap cell."""
        raise NotImplementedError


class MoveBase:
    """move_base's executeCycle, one call per control cycle.

    Args:
        params: the options.
        host: the simulation.

    Attributes:
        state: PLANNING, CONTROLLING or CLEARING.
        aborted: why the goal was aborted ("" while it is not).
        events: (time, what) of every plan, failure and recovery, for the trace.
        recoveries: number of recovery behaviours run.
    """

    def __init__(self, params: MoveBaseParams, host: NavigationHost) -> None:
        self.params = params
        self.host = host
        self.state = PLANNING
        self.aborted = ""
        self.events: list[tuple[float, str]] = []
        self.recoveries = 0
        self.behaviour: RotateRecovery | None = None
        self._behaviour_names = self._recovery_names()
        self._recovery_index = 0
        self._trigger = ""
        self._new_plan: np.ndarray | None = None
        self._plan_requested = False
        self._planning_retries = 0
        self._last_plan_t = -math.inf

    def _recovery_names(self) -> list[str]:
        names = ["conservative_reset"]
        if self.params.clearing_rotation_allowed:
            names.append("rotate_recovery")
        names.append("aggressive_reset")
        if self.params.clearing_rotation_allowed:
            names.append("rotate_recovery")
        return names

    # -- goal ----------------------------------------------------------------------------
    def goal_received(self) -> None:
        """A new goal: the planner thread is woken; it plans after the first cycle, whose plan reaches the next."""
        t = self.host.time
        self.state = PLANNING
        self._last_valid_control = t
        self._last_valid_plan = t
        self._last_oscillation_reset = t
        self._oscillation_pose = self.host.robot_pose()
        self._planning_retries = 0
        self._plan_requested = True
        self.host.publish(0.0, 0.0)

    # -- planner thread ------------------------------------------------------------------
    def _run_planner(self) -> None:
        """The planner thread's work for one wake-up."""
        t = self.host.time
        plan = self.host.make_global_plan()
        self._last_plan_t = t
        if plan is not None:
            self._new_plan = plan
            self._last_valid_plan = t
            self._planning_retries = 0
            if self._plan_requested:
                self.state = CONTROLLING
            if self.params.planner_frequency <= 0:
                self._plan_requested = False
            self.events.append((t, "plan"))
            return
        self.events.append((t, "no plan"))
        if self.state == PLANNING:
            self._planning_retries += 1
            retries = self.params.max_planning_retries
            too_many = retries >= 0 and self._planning_retries > retries
            if self._plan_requested and (t > self._last_valid_plan + self.params.planner_patience or too_many):
                self.state = CLEARING
                self._plan_requested = False
                self.host.publish(0.0, 0.0)
                self._trigger = TRIGGER_PLANNING

    def _planner_due(self) -> bool:
        if not self._plan_requested:
            return False
        f = self.params.planner_frequency
        return f <= 0 or self.host.time >= self._last_plan_t + 1.0 / f - 1e-9

    # -- control cycle -------------------------------------------------------------------
    def cycle(self) -> None:
        """One executeCycle; afterwards the planner thread runs if it was woken."""
        if self.aborted or self.behaviour is not None:
            return
        host = self.host
        t = host.time
        pose = host.robot_pose()
        if math.hypot(pose[0] - self._oscillation_pose[0], pose[1] - self._oscillation_pose[1]) >= self.params.oscillation_distance:
            self._last_oscillation_reset = t
            self._oscillation_pose = pose
            if self._trigger == TRIGGER_OSCILLATION:
                self._recovery_index = 0
        if self._new_plan is not None:
            host.hand_plan(self._new_plan)
            self._new_plan = None
            if self._trigger == TRIGGER_PLANNING:
                self._recovery_index = 0
        if self.state == PLANNING:
            self._plan_requested = True
        elif self.state == CONTROLLING:
            self._controlling(t)
        elif self.state == CLEARING:
            self._clearing(t, pose)
        if self._planner_due() and not self.aborted:
            self._run_planner()

    def _controlling(self, t: float) -> None:
        p = self.params
        if p.oscillation_timeout > 0 and self._last_oscillation_reset + p.oscillation_timeout < t:
            self.host.publish(0.0, 0.0)
            self.state = CLEARING
            self._trigger = TRIGGER_OSCILLATION
            self.events.append((t, "oscillation"))
        v, w, valid = self.host.control()
        if valid:
            self._last_valid_control = t
            self.host.publish(v, w)
            if self._trigger == TRIGGER_CONTROLLING:
                self._recovery_index = 0
            return
        if t > self._last_valid_control + p.controller_patience:
            self.host.publish(0.0, 0.0)
            self.state = CLEARING
            self._trigger = TRIGGER_CONTROLLING
            self.events.append((t, "controller patience exceeded"))
            return
        self._last_valid_plan = t
        self._planning_retries = 0
        self.state = PLANNING
        self.host.publish(0.0, 0.0)
        self._plan_requested = True
        self.events.append((t, "controller failed: replan"))

    def _clearing(self, t: float, pose: tuple[float, float, float]) -> None:
        p = self.params
        if p.recovery_behavior_enabled and self._recovery_index < len(self._behaviour_names):
            name = self._behaviour_names[self._recovery_index]
            self.events.append((t, name))
            self.recoveries += 1
            if name == "conservative_reset":
                self.host.reset_costmaps(p.conservative_reset_dist)
            elif name == "aggressive_reset":
                self.host.reset_costmaps(4.0 * p.circumscribed_radius)
            else:
                self.behaviour = RotateRecovery(p, pose[2])
            self._last_oscillation_reset = t
            self._last_valid_plan = t
            self._planning_retries = 0
            self.state = PLANNING
            self._recovery_index += 1
            return
        self._plan_requested = False
        reasons = {
            TRIGGER_CONTROLLING: "a valid control could not be found",
            TRIGGER_PLANNING: "a valid plan could not be found",
            TRIGGER_OSCILLATION: "the robot oscillated",
        }
        self.aborted = f"move_base aborted: {reasons.get(self._trigger, 'recovery failed')}, even after the recovery behaviours"
        self.events.append((t, "aborted"))
        self.host.publish(0.0, 0.0)

    # -- behaviours ----------------------------------------------------------------------
    def behaviour_step(self) -> None:
        """Advance a running rotate recovery by one of its command periods."""
        b = self.behaviour
        if b is None:
            return
        x, y, yaw = self.host.robot_pose()
        w = b.command(x, y, yaw, self.host.footprint_blocked)
        if b.done:
            self.behaviour = None
            if b.message:
                self.events.append((self.host.time, b.message))
            return
        self.host.publish(0.0, w)


class ControllerOnly:
    """local_planner_harness's loop: the controller every cycle; a failed cycle commands zero."""

    def __init__(self, params: MoveBaseParams, host: NavigationHost) -> None:
        self.params = params
        self.host = host
        self.aborted = ""
        self.events: list[tuple[float, str]] = []
        self.recoveries = 0
        self.behaviour: RotateRecovery | None = None

    def goal_received(self) -> None:
        """The episode's plan is handed over at once (the harness takes the bridge's latched ~plan)."""
        self.host.hand_plan(self.host.initial_plan())
        self.events.append((self.host.time, "plan"))

    def cycle(self) -> None:
        """One control cycle."""
        if self.aborted:
            return
        v, w, valid = self.host.control()
        self.host.publish(v if valid else 0.0, w if valid else 0.0)

    def behaviour_step(self) -> None:
        """No behaviours in this loop."""


def make_executive(params: MoveBaseParams, host: Any) -> MoveBase | ControllerOnly:
    """The executive named by ``params.executive``."""
    return MoveBase(params, host) if params.executive == "move_base" else ControllerOnly(params, host)
