"""The hybrid planner's goal hand-over, for training: waypoints along the plan and the SAC goal.

Rule (issue 10's core, written here for the training scenarios): the plan point nearest to
the robot is searched forwards from the previous one (within ``search_ahead`` m of arc
length, so that the robot's progress along a U-turn never jumps across a wall); from it,
``num_waypoints`` points at ``spacing`` m of arc length each, kept while they lie on the
local costmap; past the plan's end the goal itself. The SAC goal is either the first waypoint
whose cost is below ``blocked_cost`` (``first_free``, the seed's rule) or the first free one
after the first blocked stretch (``after_blocked``); with every waypoint blocked, the last one.
The hybrid's third rule, ``visible`` (:func:`visible_goal`, the core's ``chooseSacGoal`` under
``SacGoalRule::kVisible``), needs the costmap and the robot's position: the farthest waypoint in
the robot's line of sight within ``visible_max_distance``, judged on the clearance trace
robot -> w1 -> ... -> wN as the core traces it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

GOAL_RULES = ("first_free", "after_blocked", "visible")
"""The SAC goal rules."""

DEFAULT_GOAL_RULE_MIX = ("first_free", "after_blocked")
"""The rules one of which is drawn per hand-over episode unless another mix is asked for."""

NO_INFORMATION = 255
"""Cost of an unknown cell."""


@dataclass(frozen=True)
class WaypointParams:
    """Waypoints of the hand-over.

    Attributes:
        num_waypoints: waypoints taken along the plan (the hybrid's 8).
        spacing: arc length (m) between waypoints; 0.375 m makes 8 span 3 m, half a 6 m local costmap.
        blocked_cost: a waypoint on a cell of this cost or more is blocked (253: inscribed).
        search_ahead: arc length (m) ahead of the previous nearest plan point searched for the next one.
        visible_max_distance: rule ``visible``: waypoints farther than this (m, straight line) from the robot do not
            count as seen; 0: no limit (the hybrid's ``sac_goal_max_distance``, whose default this is).
        visible_approach_distance: rule ``visible``, blocked path, nothing seen beyond the blocked stretch: aim at the
            farthest waypoint seen before the blocked cell while that cell is farther than this (m along the trace)
            (the hybrid's ``sac_goal_approach_distance``).
    """

    num_waypoints: int = 8
    spacing: float = 0.375
    blocked_cost: int = 253
    search_ahead: float = 2.0
    visible_max_distance: float = 0.5
    visible_approach_distance: float = 1.0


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
            point = self.point_at(arc)
            if not costmap_contains(point[0], point[1]):
                break
            out.append(point)
            if arc >= self.length:
                break
        if not out:
            out.append(self.point_at(min(self.progress + p.spacing, self.length)))
        return np.array(out)

    def point_at(self, arc: float) -> np.ndarray:
        """The plan point at arc length ``arc`` (m), clipped to the plan."""
        k = min(int(np.searchsorted(self.cumulative, arc, side="right")) - 1, len(self.plan) - 2)
        seg = self.cumulative[k + 1] - self.cumulative[k]
        frac = (arc - self.cumulative[k]) / seg if seg > 0 else 0.0
        return self.plan[k] + frac * (self.plan[k + 1] - self.plan[k])


def sac_goal(blocked: np.ndarray, rule: str) -> int:
    """Index of the SAC goal among waypoints whose blocked flags (bool, in path order) are ``blocked``, under
    ``rule`` ``first_free`` or ``after_blocked`` (``visible`` needs the costmap: :func:`visible_goal`)."""
    if rule not in GOAL_RULES:
        raise ValueError(f"unknown goal rule {rule!r}; known: {', '.join(GOAL_RULES)}")
    if rule == "visible":
        raise ValueError("sac_goal takes the rules first_free and after_blocked; rule visible needs the costmap: visible_goal")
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


def line_cells(x0: int, y0: int, x1: int, y1: int) -> list[tuple[int, int]]:
    """Cells (mx, my) of the Bresenham line from (x0, y0) to (x1, y1), both ends included, as the core visits them."""
    dx, dy = abs(x1 - x0), abs(y1 - y0)
    step_x = 1 if x1 >= x0 else -1
    step_y = 1 if y1 >= y0 else -1
    x_major = dx >= dy
    major, minor = (dx, dy) if x_major else (dy, dx)
    error = major // 2
    x, y = x0, y0
    cells = []
    for _ in range(major + 1):
        cells.append((x, y))
        error += minor
        if error >= major:
            error -= major
            if x_major:
                y += step_y
            else:
                x += step_x
        if x_major:
            x += step_x
        else:
            y += step_y
    return cells


class _Grid:
    """A cost grid [my, mx] with costmap_2d's world/map conversion and the blocking rule (unknown never blocks)."""

    def __init__(self, costs: np.ndarray, resolution: float, origin_x: float, origin_y: float, blocked_cost: int) -> None:
        self.costs = costs
        self.resolution = resolution
        self.origin_x = origin_x
        self.origin_y = origin_y
        self.blocked_cost = blocked_cost

    def cell(self, x: float, y: float) -> tuple[int, int] | None:
        if not (x >= self.origin_x and y >= self.origin_y):
            return None
        cx = (x - self.origin_x) / self.resolution
        cy = (y - self.origin_y) / self.resolution
        height, width = self.costs.shape
        if not (cx < width and cy < height):
            return None
        return int(cx), int(cy)

    def centre(self, mx: int, my: int) -> tuple[float, float]:
        return self.origin_x + (mx + 0.5) * self.resolution, self.origin_y + (my + 0.5) * self.resolution

    def blocks(self, mx: int, my: int) -> bool:
        cost = int(self.costs[my, mx])
        return cost != NO_INFORMATION and cost >= self.blocked_cost

    def point_blocked(self, x: float, y: float) -> bool:
        cell = self.cell(x, y)
        return cell is not None and self.blocks(*cell)

    def visible(self, from_x: float, from_y: float, x: float, y: float) -> bool:
        """The core's waypointVisible: the point's cell neither blocks nor is unknown and the line from the robot's
        cell crosses no blocking cell once it has left the blocking cells the robot stands in."""
        start, target = self.cell(from_x, from_y), self.cell(x, y)
        if start is None or target is None:
            return False
        if int(self.costs[target[1], target[0]]) == NO_INFORMATION or self.blocks(*target):
            return False
        leaving_start = True
        for cx, cy in line_cells(*start, *target):
            blocks = self.blocks(cx, cy)
            if leaving_start:
                leaving_start = blocks
            elif blocks:
                return False
        return True


@dataclass(frozen=True)
class ClearanceTrace:
    """The core's clearance verdict for the trace robot -> w1 -> ... -> wN.

    Attributes:
        checked: a trace ran (the robot is on the costmap and there are waypoints).
        blocked: some traced cell blocks.
        blocked_distance: distance (m) along the trace to the first blocking cell (its centre projected on its segment).
        blocked_stretch_end: distance (m) along the trace to the last cell of the first run of blocking cells.
        along: distance (m) of each waypoint along the trace.
    """

    checked: bool
    blocked: bool
    blocked_distance: float
    blocked_stretch_end: float
    along: np.ndarray


def _trace(grid: _Grid, robot_xy: tuple[float, float], waypoints: np.ndarray) -> ClearanceTrace:
    """The core's checkClearance: Bresenham lines between the cells of consecutive trace points, both ends included."""
    robot_cell = grid.cell(*robot_xy)
    points = np.vstack([np.asarray(robot_xy, dtype=np.float64)[None, :], np.asarray(waypoints, dtype=np.float64)[:, :2]])
    along = np.cumsum(np.hypot(*np.diff(points, axis=0).T))
    if len(waypoints) == 0 or robot_cell is None:
        return ClearanceTrace(False, False, 0.0, 0.0, along)
    blocked = in_stretch = False
    blocked_distance = stretch_end = 0.0
    walked = 0.0
    here = robot_cell
    for s in range(len(points) - 1):
        a, b = points[s], points[s + 1]
        there = grid.cell(float(b[0]), float(b[1]))
        if there is None:
            break
        d = b - a
        sq_length = float(d @ d)
        length = math.sqrt(sq_length)
        for mx, my in line_cells(*here, *there):
            if not grid.blocks(mx, my):
                if in_stretch:
                    return ClearanceTrace(True, blocked, blocked_distance, stretch_end, along)
                continue
            wx, wy = grid.centre(mx, my)
            t = ((wx - a[0]) * d[0] + (wy - a[1]) * d[1]) / sq_length if sq_length > 0.0 else 0.0
            distance = walked + min(1.0, max(0.0, t)) * length
            if not blocked:
                blocked = in_stretch = True
                blocked_distance = distance
            stretch_end = max(stretch_end, distance)
        walked += length
        here = there
    return ClearanceTrace(True, blocked, blocked_distance, stretch_end, along)


def visible_goal(
    costs: np.ndarray,
    resolution: float,
    origin_x: float,
    origin_y: float,
    robot_xy: tuple[float, float],
    waypoints: np.ndarray,
    params: WaypointParams,
) -> int:
    """Index of the SAC goal under the hybrid's rule ``visible`` (the core's chooseSacGoal with kVisible).

    On a clear trace the farthest waypoint in sight (at most ``params.visible_max_distance`` from the robot, 0: no
    limit); on a blocked one the farthest in sight beyond the blocked stretch; with none there, the farthest in sight
    before the first blocked cell while that cell is more than ``params.visible_approach_distance`` along the trace,
    else the first free waypoint beyond the stretch. Nothing in sight on a clear trace: the first free waypoint.
    No qualifying free waypoint: the last one.

    Args:
        costs: uint8 cost grid [my, mx] (255 unknown, never blocking).
        resolution: cell size (m).
        origin_x: x (m) of the grid's lower-left corner.
        origin_y: y (m) of the grid's lower-left corner.
        robot_xy: the robot's position.
        waypoints: (N >= 1, 2+) waypoints in plan order.
        params: blocked_cost and the visible rule's distances.
    """
    waypoints = np.asarray(waypoints, dtype=np.float64)
    if len(waypoints) == 0:
        raise ValueError("visible_goal needs at least one waypoint")
    grid = _Grid(np.asarray(costs), resolution, origin_x, origin_y, params.blocked_cost)
    trace = _trace(grid, robot_xy, waypoints)

    def first_free(after_stretch: bool) -> int:
        for i, w in enumerate(waypoints):
            if after_stretch and not trace.along[i] > trace.blocked_stretch_end:
                continue
            if not grid.point_blocked(w[0], w[1]):
                return i
        return len(waypoints) - 1

    if not trace.checked:
        return first_free(False)
    seen = [
        i
        for i, w in enumerate(waypoints)
        if not (params.visible_max_distance > 0.0 and math.hypot(w[0] - robot_xy[0], w[1] - robot_xy[1]) > params.visible_max_distance)
        and grid.visible(robot_xy[0], robot_xy[1], w[0], w[1])
    ]
    if not trace.blocked:
        return seen[-1] if seen else first_free(False)
    beyond = [i for i in seen if trace.along[i] > trace.blocked_stretch_end]
    if beyond:
        return beyond[-1]
    if seen and trace.along[seen[-1]] <= trace.blocked_distance and trace.blocked_distance > params.visible_approach_distance:
        return seen[-1]
    return first_free(True)
