"""Synthetic obstacle maps for the training environment: boxes, discs, walls with doorways,
and optionally moving discs.

A scenario is a square world grid with a robot start pose and a goal waypoint 1-3 m away.
Every scenario is solvable among its static obstacles: the start and goal keep a clearance
from them and lie in the same connected region of the space the robot disc can occupy.

Moving discs (off by default, ``moving_obstacles_max``) stand for people and other robots:
each moves in a straight line at constant velocity, timed to cross the start-goal line, and
passes through static obstacles. They are not part of the static grids; the environment
draws them into the costmap at every step. They keep their distance from the robot unless
drawn oblivious (``moving_oblivious_fraction``); only discs a careful robot can avoid are:
head-on discs that stop for good on the start-goal line ahead of the robot, and crossing discs
that have left the robot's way before the robot, at the speed the timing assumes, gets there;
neither comes near the robot's start.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from hlp_common.costs import FREE_SPACE, LETHAL_OBSTACLE
from hlp_common.inflation import InflationParams, inflate


@dataclass(frozen=True)
class ScenarioParams:
    """How scenarios are drawn.

    Attributes:
        world_size: side (m) of the square world.
        resolution: cell size (m).
        robot_radius: radius (m) of the robot disc.
        goal_distance_min: smallest start-goal distance (m).
        goal_distance_max: largest start-goal distance (m).
        scatter_obstacles_max: scattered boxes/discs at difficulty 1 (the count is drawn up to this).
        scatter_radius: scattered obstacles are placed within this distance (m) of the start-goal midpoint.
        blocker_probability: chance (at difficulty 1) of an obstacle placed on the start-goal line.
        wall_probability: chance (at difficulty 1) of a wall with a doorway across the start-goal line.
        doorway_width_min: narrowest doorway (m).
        doorway_width_max: widest doorway (m).
        start_clearance: free distance (m) kept around the start beyond the robot radius.
        goal_clearance: free distance (m) kept around the goal beyond the robot radius.
        inflation_radius: costmap inflation radius (m).
        cost_scaling_factor: costmap inflation decay (1/m).
        moving_obstacles_max: moving discs per scenario at difficulty 1 (the count is drawn up to this); 0 disables them.
        moving_speed_min: slowest moving disc (m/s).
        moving_speed_max: fastest moving disc (m/s).
        moving_radius_min: smallest moving disc radius (m).
        moving_radius_max: largest moving disc radius (m).
        moving_crossing_time_max: latest time (s) at which a moving disc crosses the start-goal line.
        moving_start_clearance: free distance (m) kept between a moving disc's initial edge and the robot's.
        moving_yield_gap: moving discs are people, who do not walk into a robot: a disc stands still for a substep
            whenever that step would bring it nearer to the robot and its edge within this gap (m) of the robot's
            edge, and walks on once the robot has made room. Negative: discs move whatever the robot does.
        moving_yield_patience: a disc held this long (s) steps aside: it moves at right angles to its velocity, away
            from the robot, at moving_sidestep_speed until it can pass, and goes on along the shifted line.
        moving_sidestep_speed: speed (m/s) of that sideways step.
        moving_oblivious_fraction: chance that a moving disc is drawn oblivious: it never yields to the robot. A
            head-on one then stops for good on the start-goal line (at its crossing point), both are retimed so that
            the head-on one stops, and the crossing one leaves the robot's way, before the robot gets there; a draw that cannot be made so (too near the start,
            blocking the goal or the only way, no time) stays a yielding disc. 0 draws nothing extra, so the
            episodes stay exactly those drawn without the option.
        moving_oblivious_clearance: an oblivious disc's whole route keeps its centre at least its radius + the robot
            radius + this (m) from the robot's start, so a robot that stays where it starts is never touched.
        moving_oblivious_goal_clearance: an oblivious head-on disc stops at least its radius + the robot radius + this
            (m) from the goal.
        moving_oblivious_short_min: the robot, at moving_robot_speed_guess straight along the start-goal line, is
            still at least this much (m) short of an oblivious disc's way (its radius + the robot radius on either
            side of its line) when a crossing disc has left it, or of an oblivious head-on disc's stop when it stops.
        moving_oblivious_short_max: at most this much (m) short (crossing discs).
        moving_robot_speed_guess: speed (m/s) assumed for the robot when timing oblivious discs.
    """

    world_size: float = 12.8
    resolution: float = 0.05
    robot_radius: float = 0.22
    goal_distance_min: float = 1.0
    goal_distance_max: float = 3.0
    scatter_obstacles_max: int = 7
    scatter_radius: float = 3.5
    blocker_probability: float = 0.5
    wall_probability: float = 0.2
    doorway_width_min: float = 0.8
    doorway_width_max: float = 1.2
    start_clearance: float = 0.2
    goal_clearance: float = 0.1
    inflation_radius: float = 0.55
    cost_scaling_factor: float = 10.0
    moving_obstacles_max: int = 0
    moving_speed_min: float = 0.2
    moving_speed_max: float = 0.8
    moving_radius_min: float = 0.15
    moving_radius_max: float = 0.3
    moving_crossing_time_max: float = 6.0
    moving_start_clearance: float = 0.5
    moving_yield_gap: float = 0.1
    moving_yield_patience: float = 1.0
    moving_sidestep_speed: float = 0.5
    moving_oblivious_fraction: float = 0.0
    moving_oblivious_clearance: float = 0.2
    moving_oblivious_goal_clearance: float = 0.3
    moving_oblivious_short_min: float = 0.3
    moving_oblivious_short_max: float = 1.5
    moving_robot_speed_guess: float = 0.4

    def __post_init__(self) -> None:
        if not 0.0 <= self.moving_oblivious_fraction <= 1.0:
            raise ValueError(f"moving_oblivious_fraction must be in [0, 1], got {self.moving_oblivious_fraction!r}")


@dataclass(frozen=True)
class MovingDisc:
    """A disc obstacle moving at constant velocity, at time 0 of its episode.

    Attributes:
        x: initial centre x (m).
        y: initial centre y (m).
        vx: velocity along x (m/s).
        vy: velocity along y (m/s).
        radius: disc radius (m).
        oblivious: moves whatever the robot does (never stands still or steps aside for it).
        stop_time: from this time (s) on the disc stands still for good (inf: it never stops).
    """

    x: float
    y: float
    vx: float
    vy: float
    radius: float
    oblivious: bool = False
    stop_time: float = math.inf


@dataclass
class Scenario:
    """One drawn episode layout.

    Attributes:
        lethal: bool grid [my, mx], True where an obstacle is.
        costs: uint8 costmap_2d costs (lethal cells inflated).
        clearance: float grid, distance (m) from each cell centre to the nearest obstacle cell centre.
        resolution: cell size (m); the grid origin is (0, 0).
        start: (x, y, yaw) of the robot.
        goal: (x, y) of the waypoint.
        movers: moving discs (not in the grids above).
    """

    lethal: np.ndarray
    costs: np.ndarray
    clearance: np.ndarray
    resolution: float
    start: tuple[float, float, float]
    goal: tuple[float, float]
    movers: tuple[MovingDisc, ...] = ()


class ScenarioGenerator:
    """Draws solvable scenarios from a numpy random generator."""

    def __init__(self, params: ScenarioParams) -> None:
        """Args: params: how scenarios are drawn."""
        self.params = params
        self.cells = round(params.world_size / params.resolution)
        centres = (np.arange(self.cells) + 0.5) * params.resolution
        self._x = centres[None, :]
        self._y = centres[:, None]

    def _window(self, cx: float, cy: float, half: float) -> tuple[slice, slice]:
        """Rows and columns of the cells within ``half`` of (cx, cy), clipped to the grid (possibly empty)."""
        res = self.params.resolution
        lo_x = max(0, int((cx - half) / res))
        hi_x = max(lo_x, min(self.cells, int((cx + half) / res) + 2))
        lo_y = max(0, int((cy - half) / res))
        hi_y = max(lo_y, min(self.cells, int((cy + half) / res) + 2))
        return slice(lo_y, hi_y), slice(lo_x, hi_x)

    def disc_window(self, cx: float, cy: float, radius: float, margin: float = 0.0) -> tuple[tuple[slice, slice], np.ndarray]:
        """Grid window around a disc (extended by ``margin`` m) and the mask of the cells whose centre is in the disc."""
        ys, xs = self._window(cx, cy, radius + margin)
        return (ys, xs), (self._x[:, xs] - cx) ** 2 + (self._y[ys, :] - cy) ** 2 <= radius**2

    def _draw_disc(self, grid: np.ndarray, cx: float, cy: float, radius: float) -> None:
        window, disc = self.disc_window(cx, cy, radius)
        grid[window] |= disc

    def _draw_box(self, grid: np.ndarray, cx: float, cy: float, half_w: float, half_h: float, angle: float) -> None:
        ys, xs = self._window(cx, cy, math.hypot(half_w, half_h))
        dx = self._x[:, xs] - cx
        dy = self._y[ys, :] - cy
        u = dx * math.cos(angle) + dy * math.sin(angle)
        v = -dx * math.sin(angle) + dy * math.cos(angle)
        grid[ys, xs] |= (np.abs(u) <= half_w) & (np.abs(v) <= half_h)

    def _draw_wall(self, grid: np.ndarray, cx: float, cy: float, angle: float, length: float, thickness: float, gap_centre: float, gap_width: float) -> None:
        """Wall centred at (cx, cy) along ``angle``; the doorway spans gap_centre +- gap_width / 2 along it."""
        ys, xs = self._window(cx, cy, length / 2 + thickness)
        dx = self._x[:, xs] - cx
        dy = self._y[ys, :] - cy
        u = dx * math.cos(angle) + dy * math.sin(angle)
        v = -dx * math.sin(angle) + dy * math.cos(angle)
        solid = (np.abs(u) <= length / 2) & (np.abs(v) <= thickness / 2) & (np.abs(u - gap_centre) > gap_width / 2)
        grid[ys, xs] |= solid

    def _scatter(self, rng: np.random.Generator, grid: np.ndarray, cx: float, cy: float) -> None:
        if rng.random() < 0.5:
            self._draw_disc(grid, cx, cy, rng.uniform(0.1, 0.4))
        else:
            self._draw_box(grid, cx, cy, rng.uniform(0.1, 0.5), rng.uniform(0.1, 0.5), rng.uniform(0, math.pi))

    def _layout(self, rng: np.random.Generator, difficulty: float, start: tuple[float, float], goal: tuple[float, float]) -> np.ndarray:
        p = self.params
        grid = np.zeros((self.cells, self.cells), dtype=bool)
        sx, sy = start
        gx, gy = goal
        length = math.hypot(gx - sx, gy - sy)
        heading = math.atan2(gy - sy, gx - sx)
        mid_x, mid_y = (sx + gx) / 2, (sy + gy) / 2
        count = int(rng.integers(0, round(p.scatter_obstacles_max * difficulty) + 1))
        for _ in range(count):
            r = p.scatter_radius * math.sqrt(rng.random())
            a = rng.uniform(-math.pi, math.pi)
            self._scatter(rng, grid, mid_x + r * math.cos(a), mid_y + r * math.sin(a))
        if rng.random() < p.blocker_probability * difficulty:
            along = rng.uniform(0.35, 0.65) * length
            lateral = rng.uniform(-0.3, 0.3)
            bx = sx + along * math.cos(heading) - lateral * math.sin(heading)
            by = sy + along * math.sin(heading) + lateral * math.cos(heading)
            self._scatter(rng, grid, bx, by)
        if length >= 1.6 and rng.random() < p.wall_probability * difficulty:
            along = rng.uniform(0.4, 0.6) * length
            wx = sx + along * math.cos(heading)
            wy = sy + along * math.sin(heading)
            wall_angle = heading + math.pi / 2 + rng.uniform(-0.4, 0.4)
            wall_length = rng.uniform(2.0, 5.0)
            gap_width = rng.uniform(p.doorway_width_min, p.doorway_width_max)
            gap_centre = rng.uniform(-0.25, 0.25) * (wall_length - gap_width)
            self._draw_wall(grid, wx, wy, wall_angle, wall_length, rng.uniform(0.08, 0.2), gap_centre, gap_width)
        return grid

    def _cell(self, x: float, y: float) -> tuple[int, int]:
        res = self.params.resolution
        return int(y / res), int(x / res)

    def _solvable(self, clearance: np.ndarray, start: tuple[float, float], goal: tuple[float, float]) -> bool:
        p = self.params
        if clearance[self._cell(*start)] < p.robot_radius + p.start_clearance:
            return False
        if clearance[self._cell(*goal)] < p.robot_radius + p.goal_clearance:
            return False
        labels, _ = ndimage.label(clearance > p.robot_radius + 0.5 * p.resolution)
        start_label = labels[self._cell(*start)]
        return start_label != 0 and start_label == labels[self._cell(*goal)]

    def generate(self, rng: np.random.Generator, difficulty: float = 1.0, max_attempts: int = 30) -> Scenario:
        """Draw one solvable scenario.

        Args:
            rng: source of randomness (the scenario is a function of its state).
            difficulty: in [0, 1]; scales the obstacle count and the blocker and wall chances.
            max_attempts: layouts drawn before falling back to an obstacle-free world.
        """
        if not 0.0 <= difficulty <= 1.0:
            raise ValueError(f"difficulty must be in [0, 1], got {difficulty!r}")
        p = self.params
        centre = p.world_size / 2
        for _ in range(max_attempts):
            sx = centre + rng.uniform(-0.5, 0.5)
            sy = centre + rng.uniform(-0.5, 0.5)
            distance = rng.uniform(p.goal_distance_min, p.goal_distance_max)
            direction = rng.uniform(-math.pi, math.pi)
            gx = sx + distance * math.cos(direction)
            gy = sy + distance * math.sin(direction)
            yaw = rng.uniform(-math.pi, math.pi)
            lethal = self._layout(rng, difficulty, (sx, sy), (gx, gy))
            clearance = self._clearance(lethal)
            if self._solvable(clearance, (sx, sy), (gx, gy)):
                movers = self._movers(rng, difficulty, (sx, sy), (gx, gy), lethal) if p.moving_obstacles_max > 0 else ()
                return self._finish(lethal, clearance, (sx, sy, yaw), (gx, gy), movers)
        lethal = np.zeros((self.cells, self.cells), dtype=bool)
        return self._finish(lethal, self._clearance(lethal), (sx, sy, yaw), (gx, gy))

    def _movers(
        self, rng: np.random.Generator, difficulty: float, start: tuple[float, float], goal: tuple[float, float], lethal: np.ndarray | None = None
    ) -> tuple[MovingDisc, ...]:
        """Discs timed to cross the start-goal line; a draw that would start too near the robot is dropped."""
        p = self.params
        sx, sy = start
        gx, gy = goal
        heading = math.atan2(gy - sy, gx - sx)
        length = math.hypot(gx - sx, gy - sy)
        movers = []
        for _ in range(int(rng.integers(0, round(p.moving_obstacles_max * difficulty) + 1))):
            along = rng.uniform(0.2, 1.0) * length
            cross_x = sx + along * math.cos(heading)
            cross_y = sy + along * math.sin(heading)
            # Mostly across the line, sometimes head-on.
            head_on = rng.random() < 0.25
            direction = heading + math.pi if head_on else heading + rng.choice([-1.0, 1.0]) * rng.uniform(math.pi / 4, 3 * math.pi / 4)
            speed = rng.uniform(p.moving_speed_min, p.moving_speed_max)
            radius = rng.uniform(p.moving_radius_min, p.moving_radius_max)
            crossing_time = rng.uniform(0.5, p.moving_crossing_time_max)
            vx, vy = speed * math.cos(direction), speed * math.sin(direction)
            x0, y0 = cross_x - vx * crossing_time, cross_y - vy * crossing_time
            mover = MovingDisc(x0, y0, vx, vy, radius)
            if p.moving_oblivious_fraction > 0.0 and rng.random() < p.moving_oblivious_fraction:
                mover = self._oblivious(rng, mover, head_on, along, length, heading, direction, crossing_time, start, lethal) or mover
            if math.hypot(mover.x - sx, mover.y - sy) >= radius + p.robot_radius + p.moving_start_clearance:
                movers.append(mover)
        return tuple(movers)

    def _oblivious(
        self,
        rng: np.random.Generator,
        mover: MovingDisc,
        head_on: bool,
        along: float,
        length: float,
        heading: float,
        direction: float,
        crossing_time: float,
        start: tuple[float, float],
        lethal: np.ndarray | None,
    ) -> MovingDisc | None:
        """The oblivious version of ``mover`` (crossing the start-goal line ``along`` m from the start at
        ``crossing_time``), or None when no avoidable one can be made of it."""
        p = self.params
        sx, sy = start
        reach = mover.radius + p.robot_radius
        speed = math.hypot(mover.vx, mover.vy)
        cross_x, cross_y = sx + along * math.cos(heading), sy + along * math.sin(heading)
        if head_on:
            # Walks down the line at the robot and stops for good at its crossing point, retimed to get there while
            # the robot, at the guessed speed, is still the short distance from touching it.
            if along < reach + p.moving_oblivious_clearance or length - along < reach + p.moving_oblivious_goal_clearance:
                return None
            latest = (along - reach - p.moving_oblivious_short_min) / p.moving_robot_speed_guess
            if latest < 0.5:
                return None
            if lethal is not None:
                with_it = lethal.copy()
                self._draw_disc(with_it, cross_x, cross_y, mover.radius)
                goal = (sx + length * math.cos(heading), sy + length * math.sin(heading))
                if not self._solvable(self._clearance(with_it), start, goal):
                    return None
            crossing_time = rng.uniform(0.5, min(latest, p.moving_crossing_time_max))
            x0, y0 = cross_x - mover.vx * crossing_time, cross_y - mover.vy * crossing_time
            return MovingDisc(x0, y0, mover.vx, mover.vy, mover.radius, oblivious=True, stop_time=crossing_time)
        # Crosses, and has left the robot's way (its centre reach beyond the line) before the robot, straight along
        # the line at the guessed speed, is within the short distance of that way.
        sin_angle = abs(math.sin(direction - heading))
        if along * sin_angle < reach + p.moving_oblivious_clearance:
            return None
        enter = along - reach / sin_angle
        short = rng.uniform(p.moving_oblivious_short_min, p.moving_oblivious_short_max)
        latest = (enter - short) / p.moving_robot_speed_guess - reach / (speed * sin_angle)
        if latest < 0.5:
            return None
        crossing_time = rng.uniform(0.5, min(latest, p.moving_crossing_time_max))
        return MovingDisc(cross_x - mover.vx * crossing_time, cross_y - mover.vy * crossing_time, mover.vx, mover.vy, mover.radius, oblivious=True)

    def _clearance(self, lethal: np.ndarray) -> np.ndarray:
        if not lethal.any():
            return np.full(lethal.shape, np.inf)
        return ndimage.distance_transform_edt(~lethal) * self.params.resolution

    def from_obstacles(
        self, lethal: np.ndarray, start: tuple[float, float, float], goal: tuple[float, float], movers: tuple[MovingDisc, ...] = ()
    ) -> Scenario:
        """Scenario on a given obstacle grid (bool [my, mx], this generator's size), without solvability checks."""
        lethal = np.asarray(lethal, dtype=bool)
        if lethal.shape != (self.cells, self.cells):
            raise ValueError(f"obstacle grid must be {self.cells} x {self.cells}, got {lethal.shape}")
        return self._finish(lethal, self._clearance(lethal), start, goal, tuple(movers))

    def _finish(
        self, lethal: np.ndarray, clearance: np.ndarray, start: tuple[float, float, float], goal: tuple[float, float], movers: tuple[MovingDisc, ...] = ()
    ) -> Scenario:
        p = self.params
        raw = np.where(lethal, LETHAL_OBSTACLE, FREE_SPACE).astype(np.uint8)
        costs = inflate(raw, p.resolution, InflationParams(p.robot_radius, p.inflation_radius, p.cost_scaling_factor))
        return Scenario(lethal=lethal, costs=costs, clearance=clearance, resolution=p.resolution, start=start, goal=goal, movers=movers)
