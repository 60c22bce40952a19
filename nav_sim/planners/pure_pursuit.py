"""Built-in baseline: regulated pure pursuit along the global plan.

It steers towards a look-ahead point on the plan, rotates in place when that point is far
off its heading, slows in tight curves and near the goal, and stops when the arc it is about
to drive crosses a lethal or inscribed cell of the local costmap. It never leaves the plan to
go around an obstacle: it is the "tracks the plan well, cannot avoid" reference.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hlp_common.costs import INSCRIBED_INFLATED_OBSTACLE, NO_INFORMATION
from hlp_common.unicycle import arc_positions
from nav_sim.planners.protocol import PlannerInput, PlannerOutput


@dataclass
class PurePursuitParams:
    """Tuning of the pure-pursuit baseline.

    Attributes:
        max_v: cruising speed (m/s).
        max_w: largest angular speed (rad/s).
        lookahead: look-ahead distance (m) along the plan.
        rotate_threshold: rotate in place when the look-ahead bearing exceeds this (rad).
        rotate_speed: angular speed (rad/s) when rotating in place.
        min_curve_radius: below this turning radius (m) the speed is scaled down.
        goal_decel: deceleration (m/s^2) used to slow down for the goal.
        collision_horizon: time (s) of the arc checked against the costmap.
        search_window: how far (m) beyond the last closest point the next one is searched.
    """

    max_v: float = 0.5
    max_w: float = 1.5
    lookahead: float = 0.6
    rotate_threshold: float = 0.9
    rotate_speed: float = 1.0
    min_curve_radius: float = 0.9
    goal_decel: float = 0.5
    collision_horizon: float = 1.0
    search_window: float = 2.0


class PurePursuitPlanner:
    """Regulated pure pursuit (see module doc).

    Args:
        params: tuning; defaults suit the paper's 0.5 m/s indoor runs.
    """

    name = "pure_pursuit"

    def __init__(self, params: PurePursuitParams | None = None, **overrides: float) -> None:
        base = params or PurePursuitParams()
        for key, value in overrides.items():
            if not hasattr(base, key):
                raise ValueError(f"unknown pure_pursuit parameter '{key}'")
            setattr(base, key, float(value))
        self.params = base
        self.plan = np.zeros((0, 3))
        self._cumulative = np.zeros(0)
        self._progress = 0

    def reset(self, plan: np.ndarray, footprint: np.ndarray) -> None:
        """Start following ``plan``."""
        self.set_plan(plan)

    def set_plan(self, plan: np.ndarray) -> None:
        """Follow a new plan from its beginning."""
        self.plan = np.asarray(plan, dtype=np.float64)
        seg = np.hypot(*np.diff(self.plan[:, :2], axis=0).T) if len(self.plan) > 1 else np.zeros(0)
        self._cumulative = np.concatenate([[0.0], np.cumsum(seg)])
        self._progress = 0

    def _closest_index(self, x: float, y: float) -> int:
        s0 = self._cumulative[self._progress]
        hi = int(np.searchsorted(self._cumulative, s0 + self.params.search_window, side="right"))
        window = self.plan[self._progress : max(hi, self._progress + 1), :2]
        k = int(np.argmin(np.hypot(window[:, 0] - x, window[:, 1] - y)))
        self._progress += k
        return self._progress

    def compute(self, inp: PlannerInput) -> PlannerOutput:
        """One control cycle."""
        p = self.params
        if len(self.plan) == 0:
            return PlannerOutput(0.0, 0.0, {"mode": self.name, "reason": "no plan"})
        x, y, yaw = inp.pose
        i = self._closest_index(x, y)
        dists = np.hypot(self.plan[i:, 0] - x, self.plan[i:, 1] - y)
        ahead = np.nonzero(dists >= p.lookahead)[0]
        target = self.plan[i + int(ahead[0])] if len(ahead) else self.plan[-1]
        dx, dy = target[0] - x, target[1] - y
        c, s = math.cos(yaw), math.sin(yaw)
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        bearing = math.atan2(ly, lx)
        goal_dist = math.hypot(inp.goal[0] - x, inp.goal[1] - y)
        if abs(bearing) > p.rotate_threshold:
            w = math.copysign(p.rotate_speed, bearing)
            return PlannerOutput(0.0, w, {"mode": self.name, "rotating": True})
        dist_sq = lx * lx + ly * ly
        curvature = 2.0 * ly / dist_sq if dist_sq > 1e-9 else 0.0
        v = p.max_v
        if abs(curvature) > 1e-9 and 1.0 / abs(curvature) < p.min_curve_radius:
            v *= (1.0 / abs(curvature)) / p.min_curve_radius
        v = min(v, math.sqrt(2.0 * p.goal_decel * goal_dist))
        w = v * curvature
        if abs(w) > p.max_w:
            v *= p.max_w / abs(w)
            w = math.copysign(p.max_w, w)
        if self._arc_blocked(inp, v, w):
            return PlannerOutput(0.0, 0.0, {"mode": self.name, "blocked": True})
        return PlannerOutput(v, w, {"mode": self.name})

    def _arc_blocked(self, inp: PlannerInput, v: float, w: float) -> bool:
        cm = inp.costmap
        x, y, yaw = inp.pose
        n = 10
        t = np.linspace(cm.resolution / max(abs(v), 1e-3), self.params.collision_horizon, n)
        xs, ys = arc_positions(x, y, yaw, v, w, t)
        mx = np.floor((xs - cm.origin_x) / cm.resolution).astype(int)
        my = np.floor((ys - cm.origin_y) / cm.resolution).astype(int)
        inside = (mx >= 0) & (my >= 0) & (mx < cm.size_x) & (my < cm.size_y)
        if not inside.any():
            return False
        costs = cm.costs[my[inside], mx[inside]]
        return bool(np.any((costs >= INSCRIBED_INFLATED_OBSTACLE) & (costs != NO_INFORMATION)))
