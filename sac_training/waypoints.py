"""The hybrid planner's goal hand-over, for training: waypoints along the plan and the SAC goal.

Rule (issue 10's core, written here for the training scenarios): the plan point nearest to
the robot is searched forwards from the previous one (within ``search_ahead`` m of arc
length, so that the robot's progress along a U-turn never jumps across a wall); from it,
``num_waypoints`` points at ``spacing`` m of arc length each, kept while they lie on the
local costmap; past the plan's end the goal itself. The SAC goal is either the first waypoint
whose cost is below ``blocked_cost`` (``first_free``, the seed's rule) or the first free one
after the first blocked stretch (``after_blocked``); with every waypoint blocked, the last one.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

GOAL_RULES = ("first_free", "after_blocked")
"""The SAC goal rules."""


@dataclass(frozen=True)
class WaypointParams:
    """Waypoints of the hand-over.

    Attributes:
        num_waypoints: waypoints taken along the plan (the hybrid's 8).
        spacing: arc length (m) between waypoints; 0.375 m makes 8 span 3 m, half a 6 m local costmap.
        blocked_cost: a waypoint on a cell of this cost or more is blocked (253: inscribed).
        search_ahead: arc length (m) ahead of the previous nearest plan point searched for the next one.
    """

    num_waypoints: int = 8
    spacing: float = 0.375
    blocked_cost: int = 253
    search_ahead: float = 2.0


class PlanFollower:
    """Progress of the robot along one plan, and the waypoints from it."""

    def __init__(self, plan: np.ndarray, params: WaypointParams) -> None:
        """Args:
        plan: (K >= 2, 2+) plan points (x, y, ...), first at the robot's start.
        params: waypoint parameters.
        """
        self.plan = np.asarray(plan, dtype=np.float64)[:, :2]
        if len(self.plan) < 2:
            raise ValueError("a plan needs at least 2 points")
        self.params = params
        seg = np.hypot(*np.diff(self.plan, axis=0).T)
        self.cumulative = np.concatenate([[0.0], np.cumsum(seg)])
        self.index = 0

    @property
    def length(self) -> float:
        """Total arc length (m) of the plan."""
        return float(self.cumulative[-1])

    @property
    def progress(self) -> float:
        """Arc length (m) of the current nearest plan point."""
        return float(self.cumulative[self.index])

    def update(self, x: float, y: float) -> int:
        """Move the nearest plan point to the robot at (x, y), searching forwards only; returns its index."""
        reach = self.cumulative[self.index] + self.params.search_ahead
        end = int(np.searchsorted(self.cumulative, reach, side="right"))
        window = self.plan[self.index : max(end, self.index + 1)]
        k = int(np.argmin(np.hypot(window[:, 0] - x, window[:, 1] - y)))
        self.index += k
        return self.index

    def distance_to_plan(self, x: float, y: float) -> float:
        """Distance (m) from (x, y) to the nearest plan point."""
        return float(np.min(np.hypot(self.plan[:, 0] - x, self.plan[:, 1] - y)))

    def waypoints(self, costmap_contains: Callable[[float, float], bool]) -> np.ndarray:
        """(N <= num_waypoints, 2) waypoints from the current nearest point; ``costmap_contains(x, y)`` says if a point is on the local costmap."""
        p = self.params
        out = []
        for i in range(1, p.num_waypoints + 1):
            arc = min(self.progress + i * p.spacing, self.length)
            point = self._point_at(arc)
            if not costmap_contains(point[0], point[1]):
                break
            out.append(point)
            if arc >= self.length:
                break
        if not out:
            out.append(self._point_at(min(self.progress + p.spacing, self.length)))
        return np.array(out)

    def _point_at(self, arc: float) -> np.ndarray:
        k = min(int(np.searchsorted(self.cumulative, arc, side="right")) - 1, len(self.plan) - 2)
        seg = self.cumulative[k + 1] - self.cumulative[k]
        frac = (arc - self.cumulative[k]) / seg if seg > 0 else 0.0
        return self.plan[k] + frac * (self.plan[k + 1] - self.plan[k])


def sac_goal(blocked: np.ndarray, rule: str) -> int:
    """Index of the SAC goal among waypoints whose blocked flags (bool, in path order) are ``blocked``, under ``rule``."""
    if rule not in GOAL_RULES:
        raise ValueError(f"unknown goal rule {rule!r}; known: {', '.join(GOAL_RULES)}")
    blocked = np.asarray(blocked, dtype=bool)
    free = np.nonzero(~blocked)[0]
    if len(free) == 0:
        return len(blocked) - 1
    if rule == "first_free":
        return int(free[0])
    first_blocked = np.nonzero(blocked)[0]
    if len(first_blocked) == 0:
        return int(free[0])
    after = free[free > first_blocked[0]]
    return int(after[0]) if len(after) else int(free[0])


def waypoint_blocked(costmap_costs: np.ndarray, resolution: float, origin_x: float, origin_y: float, waypoints: np.ndarray, blocked_cost: int) -> np.ndarray:
    """True for each waypoint on a cell of ``blocked_cost`` or more (unknown 255 counts as free)."""
    mx = np.floor((waypoints[:, 0] - origin_x) / resolution).astype(np.int64)
    my = np.floor((waypoints[:, 1] - origin_y) / resolution).astype(np.int64)
    h, w = costmap_costs.shape
    inside = (mx >= 0) & (my >= 0) & (mx < w) & (my < h)
    cost = np.zeros(len(waypoints), dtype=np.int64)
    cost[inside] = costmap_costs[my[inside], mx[inside]]
    return (cost >= blocked_cost) & (cost != 255)


def heading_of(path: np.ndarray, index: int) -> float:
    """Direction (rad) of ``path`` at point ``index``."""
    a = path[min(index, len(path) - 2)]
    b = path[min(index + 1, len(path) - 1)]
    return math.atan2(b[1] - a[1], b[0] - a[0])
