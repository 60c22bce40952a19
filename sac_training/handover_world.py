"""Procedural worlds of the hand-over scenarios: the places where the hybrid planner lets SAC drive.

Layouts (one per episode, drawn by weight):

* ``open``: an open room; the plan runs straight across it.
* ``corridor``: a corridor 1.2-2.4 m wide, straight or with one 90 degree bend.
* ``doorway``: one or two walls across the way, each with a doorway 0.8-1.2 m wide (two
  doorways on opposite sides make a serpentine path).
* ``uturn``: start and goal on both sides of a wall stem; the plan turns 180 degrees around
  its end, often inside a channel whose passage around the end is 0.8-1.4 m wide.
* ``dead_end``: an open room or corridor in which an unmapped U-shaped pocket, opening
  towards the robot, stands on the plan: the robot has to back out and go around it.

On top of any layout: unmapped static obstacles on the plan (the map does not know them,
only the LiDAR sees them), obstacles that appear on the plan ahead of the robot during the
episode, and people (people.py; an oblivious person that stops for good on the plan is
kept only where the world stays solvable around it). The plan is computed on the known map
only, with the simulator's Dijkstra planner, so it runs through everything the map does not
know. Every world is solvable among its static obstacles (start and goal connected in the space a disc
of ``passage_radius`` fits through); the seed of the episode fixes everything.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from hlp_common.inflation import InflationParams
from nav_sim.costmap import global_costmap
from nav_sim.global_planner import DijkstraParams, PlanningError, plan_path
from nav_sim.grid import GridMap
from sac_training.people import PeopleParams, Walker, draw_walkers, path_point

LAYOUTS = ("open", "corridor", "doorway", "uturn", "dead_end")
"""The layout kinds, in the order of WorldParams.layout_weights."""


@dataclass(frozen=True)
class WorldParams:
    """How hand-over worlds are drawn.

    Attributes:
        world_size: side (m) of the square world (walled at its border).
        resolution: cell size (m).
        layout_weights: relative frequency of each of LAYOUTS.
        path_distance_min: shortest straight start-goal distance (m) of the straight layouts.
        path_distance_max: longest straight start-goal distance (m) of the straight layouts.
        wall_thickness: thickness (m) of drawn walls.
        corridor_width_min: narrowest corridor (m).
        corridor_width_max: widest corridor (m).
        doorway_width_min: narrowest doorway (m).
        doorway_width_max: widest doorway (m).
        unmapped_probability: chance (at difficulty 1) of unmapped obstacles on the plan.
        appearing_probability: chance (at difficulty 1) of an obstacle appearing on the plan during the episode.
        inscribed_radius: inscribed radius (m) of the robot, for the global costmap the plan is made on.
        circumscribed_radius: circumscribed radius (m) of the robot, for the start clearance.
        passage_radius: a disc of this radius must fit all the way from start to goal.
        people: how people are drawn.
    """

    world_size: float = 12.8
    resolution: float = 0.05
    layout_weights: tuple[float, ...] = (0.2, 0.2, 0.2, 0.25, 0.15)
    path_distance_min: float = 4.0
    path_distance_max: float = 8.0
    wall_thickness: float = 0.15
    corridor_width_min: float = 1.2
    corridor_width_max: float = 2.4
    doorway_width_min: float = 0.8
    doorway_width_max: float = 1.2
    unmapped_probability: float = 0.4
    appearing_probability: float = 0.4
    inscribed_radius: float = 0.225
    circumscribed_radius: float = 0.34
    passage_radius: float = 0.27
    people: PeopleParams = field(default_factory=PeopleParams)


@dataclass(frozen=True)
class AppearingObstacle:
    """A static disc that appears on the plan once the robot's progress along the plan reaches ``trigger_progress``.

    Attributes:
        x: centre x (m).
        y: centre y (m).
        radius: disc radius (m).
        trigger_progress: plan arc length (m) of the robot's nearest plan point at which it appears.
    """

    x: float
    y: float
    radius: float
    trigger_progress: float


@dataclass
class HandoverWorld:
    """One drawn hand-over episode.

    Attributes:
        layout: one of LAYOUTS.
        true_occupied: bool [my, mx], every static obstacle (what the LiDAR sees).
        known_occupied: bool [my, mx], the static map the robot knows (no unmapped obstacles).
        resolution: cell size (m); the origin is (0, 0).
        plan: (K, 3) global plan (x, y, yaw) on the known map, from the start to the goal.
        start: robot start pose (x, y, yaw).
        goal: final goal (x, y).
        walkers: the people.
        appearing: obstacles that appear during the episode.
        unmapped: number of unmapped static obstacles (the dead-end pocket counts as one).
    """

    layout: str
    true_occupied: np.ndarray
    known_occupied: np.ndarray
    resolution: float
    plan: np.ndarray
    start: tuple[float, float, float]
    goal: tuple[float, float]
    walkers: tuple[Walker, ...] = ()
    appearing: tuple[AppearingObstacle, ...] = ()
    unmapped: int = 0


class WorldGenerator:
    """Draws hand-over worlds from a numpy random generator."""

    def __init__(self, params: WorldParams) -> None:
        """Args: params: how worlds are drawn."""
        if len(params.layout_weights) != len(LAYOUTS) or min(params.layout_weights) < 0 or sum(params.layout_weights) <= 0:
            raise ValueError(f"layout_weights needs {len(LAYOUTS)} non-negative weights, not all 0, got {params.layout_weights!r}")
        self.params = params
        self.cells = round(params.world_size / params.resolution)
        centres = (np.arange(self.cells) + 0.5) * params.resolution
        self._x = np.broadcast_to(centres[None, :], (self.cells, self.cells))
        self._y = np.broadcast_to(centres[:, None], (self.cells, self.cells))
        self._inflation = InflationParams(params.inscribed_radius, 0.55, 10.0)

    # -- drawing -------------------------------------------------------------------------
    def segment_distance(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Distance (m) from every cell centre to the segment a-b."""
        ab = b - a
        length_sq = float(ab @ ab)
        px = self._x - a[0]
        py = self._y - a[1]
        t = np.clip((px * ab[0] + py * ab[1]) / length_sq, 0.0, 1.0) if length_sq > 0 else np.zeros_like(px)
        return np.hypot(px - t * ab[0], py - t * ab[1])

    def wall(self, grid: np.ndarray, a, b, thickness: float | None = None) -> None:
        """Mark a wall (a capsule of the wall thickness) from a to b."""
        half = (self.params.wall_thickness if thickness is None else thickness) / 2
        grid |= self.segment_distance(np.asarray(a, float), np.asarray(b, float)) <= half

    def disc(self, grid: np.ndarray, cx: float, cy: float, radius: float) -> None:
        """Mark a disc."""
        grid |= (self._x - cx) ** 2 + (self._y - cy) ** 2 <= radius**2

    def box(self, grid: np.ndarray, cx: float, cy: float, half_w: float, half_h: float, angle: float) -> None:
        """Mark a rotated rectangle."""
        dx = self._x - cx
        dy = self._y - cy
        u = dx * math.cos(angle) + dy * math.sin(angle)
        v = -dx * math.sin(angle) + dy * math.cos(angle)
        grid |= (np.abs(u) <= half_w) & (np.abs(v) <= half_h)

    def _border(self, grid: np.ndarray) -> None:
        k = max(1, round(0.1 / self.params.resolution))
        grid[:k, :] = grid[-k:, :] = True
        grid[:, :k] = grid[:, -k:] = True

    # -- layouts -------------------------------------------------------------------------
    def _straight(self, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Start, goal and unit direction of a straight layout through the world centre."""
        p = self.params
        c = np.full(2, p.world_size / 2) + rng.uniform(-0.8, 0.8, 2)
        length = rng.uniform(p.path_distance_min, p.path_distance_max)
        theta = rng.uniform(-math.pi, math.pi)
        u = np.array([math.cos(theta), math.sin(theta)])
        return c - u * length / 2, c + u * length / 2, u

    def _layout(self, rng: np.random.Generator, layout: str, grid: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool, bool]:
        """Draw the mapped walls of ``layout`` into ``grid``; returns start, goal and whether crossing / overtaking people fit."""
        p = self.params
        if layout in ("open", "dead_end") and (layout == "open" or rng.random() < 0.6):
            start, goal, _ = self._straight(rng)
            return start, goal, True, True
        if layout in ("corridor", "dead_end"):
            width = rng.uniform(p.corridor_width_min, p.corridor_width_max)
            start, goal, u = self._straight(rng)
            points = [start - u * 1.5, goal + u * 1.5]
            if layout == "corridor" and rng.random() < 0.4:
                first = rng.uniform(2.0, 4.0)
                second = rng.uniform(2.0, 4.0)
                v = np.array([-u[1], u[0]]) * (1 if rng.random() < 0.5 else -1)
                corner = start + u * first
                goal = corner + v * second
                points = [start - u * 1.5, corner, goal + v * 1.5]
            distance = np.min([self.segment_distance(a, b) for a, b in itertools.pairwise(points)], axis=0)
            grid |= (distance > width / 2) & (distance <= width / 2 + p.wall_thickness)
            return start, goal, False, width >= 2.0
        if layout == "doorway":
            start, goal, u = self._straight(rng)
            n = np.array([-u[1], u[0]])
            length = float(np.hypot(*(goal - start)))
            walls = 2 if rng.random() < 0.3 and length >= 5.0 else 1
            fractions = [rng.uniform(0.4, 0.6)] if walls == 1 else [rng.uniform(0.3, 0.4), rng.uniform(0.6, 0.7)]
            side = 1.0 if rng.random() < 0.5 else -1.0
            for k, frac in enumerate(fractions):
                centre = start + u * frac * length
                door = rng.uniform(p.doorway_width_min, p.doorway_width_max)
                offset = (side if walls == 2 and k == 0 else -side if walls == 2 else rng.uniform(-1, 1)) * rng.uniform(0.0, 0.8)
                door_centre = centre + n * offset
                far = p.world_size * 1.5
                self.wall(grid, door_centre + n * door / 2, door_centre + n * far)
                self.wall(grid, door_centre - n * door / 2, door_centre - n * far)
            return start, goal, True, False
        # U-turn around the end of a wall stem.
        stem = rng.uniform(2.0, 4.5)
        theta = rng.uniform(-math.pi, math.pi)
        u = np.array([math.cos(theta), math.sin(theta)])
        n = np.array([-u[1], u[0]])
        base = np.full(2, p.world_size / 2) - u * stem / 2 + rng.uniform(-0.5, 0.5, 2)
        tip = base + u * stem
        self.wall(grid, base - u * 2.0, tip)
        d1, d2 = rng.uniform(0.55, 1.1, 2)
        start = base + u * rng.uniform(0.3, max(0.35, stem - 1.2)) + n * d1
        goal = base + u * rng.uniform(0.3, max(0.35, stem - 1.2)) - n * d2
        if rng.random() < 0.6:
            gap = rng.uniform(0.8, 1.4)
            left = d1 + rng.uniform(0.45, 0.9)
            right = d2 + rng.uniform(0.45, 0.9)
            end = tip + u * gap
            self.wall(grid, base - u * 2.0 + n * left, end + n * left)
            self.wall(grid, base - u * 2.0 - n * right, end - n * right)
            self.wall(grid, end + n * left, end - n * right)
        return start, goal, False, False

    def _pocket(self, grid: np.ndarray, rng: np.random.Generator, path: np.ndarray, cumulative: np.ndarray) -> bool:
        """Draw an unmapped U-shaped pocket on the plan, opening towards the robot; False if the plan is too short."""
        total = float(cumulative[-1])
        if total < 3.5:
            return False
        arc = rng.uniform(2.0, total - 1.5)
        centre, tangent = path_point(path, cumulative, arc)
        normal = np.array([-tangent[1], tangent[0]])
        width = rng.uniform(1.0, 1.8)
        depth = rng.uniform(0.8, 1.5)
        centre = centre + normal * rng.uniform(-0.2, 0.2)
        back = centre + tangent * depth / 2
        front = centre - tangent * depth / 2
        self.wall(grid, back + normal * width / 2, back - normal * width / 2)
        self.wall(grid, back + normal * width / 2, front + normal * width / 2)
        self.wall(grid, back - normal * width / 2, front - normal * width / 2)
        return True

    def _unmapped_obstacle(self, grid: np.ndarray, rng: np.random.Generator, path: np.ndarray, cumulative: np.ndarray) -> bool:
        """Draw a disc or box on the plan (up to 0.3 m to its side); False if the plan is too short."""
        total = float(cumulative[-1])
        if total < 2.5:
            return False
        point, tangent = path_point(path, cumulative, rng.uniform(1.5, total - 1.0))
        normal = np.array([-tangent[1], tangent[0]])
        point = point + normal * rng.uniform(-0.3, 0.3)
        if rng.random() < 0.5:
            self.disc(grid, point[0], point[1], rng.uniform(0.2, 0.45))
        else:
            self.box(grid, point[0], point[1], rng.uniform(0.15, 0.45), rng.uniform(0.15, 0.45), rng.uniform(0, math.pi))
        return True

    # -- checks --------------------------------------------------------------------------
    def _cell(self, x: float, y: float) -> tuple[int, int]:
        res = self.params.resolution
        return min(max(int(y / res), 0), self.cells - 1), min(max(int(x / res), 0), self.cells - 1)

    def clearance(self, occupied: np.ndarray) -> np.ndarray:
        """Distance (m) from each cell centre to the nearest occupied cell centre."""
        return ndimage.distance_transform_edt(~occupied) * self.params.resolution

    def connected(self, occupied: np.ndarray, a: tuple[float, float], b: tuple[float, float], clearance: np.ndarray | None = None) -> bool:
        """Whether a disc of passage_radius fits from a to b among ``occupied``."""
        clearance = self.clearance(occupied) if clearance is None else clearance
        labels, _ = ndimage.label(clearance > self.params.passage_radius)
        la = labels[self._cell(*a)]
        return la != 0 and la == labels[self._cell(*b)]

    def plan(self, known: np.ndarray, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
        """Global plan on the known map (raises PlanningError when there is none)."""
        grid = GridMap.from_occupied(known, self.params.resolution)
        costs = global_costmap(grid, self._inflation)
        yaw = 0.0
        return plan_path(costs, self.params.resolution, 0.0, 0.0, (float(start[0]), float(start[1])), (float(goal[0]), float(goal[1]), yaw), DijkstraParams())

    # -- episode -------------------------------------------------------------------------
    def generate(self, rng: np.random.Generator, difficulty: float = 1.0, layout: str | None = None, max_attempts: int = 30) -> HandoverWorld:
        """Draw one solvable world.

        Args:
            rng: source of randomness (the world is a function of its state).
            difficulty: in [0, 1]; scales the people count and the unmapped, pocket and appearing chances.
            layout: force one of LAYOUTS (default: drawn by weight).
            max_attempts: draws before giving up.

        Raises:
            RuntimeError: no solvable world in ``max_attempts`` draws.
        """
        if not 0.0 <= difficulty <= 1.0:
            raise ValueError(f"difficulty must be in [0, 1], got {difficulty!r}")
        if layout is not None and layout not in LAYOUTS:
            raise ValueError(f"unknown layout {layout!r}; known: {', '.join(LAYOUTS)}")
        p = self.params
        weights = np.asarray(p.layout_weights, dtype=float)
        for _ in range(max_attempts):
            kind = layout or LAYOUTS[int(rng.choice(len(LAYOUTS), p=weights / weights.sum()))]
            known = np.zeros((self.cells, self.cells), dtype=bool)
            self._border(known)
            start, goal, crossing_ok, overtaking_ok = self._layout(rng, kind, known)
            margin = 0.5
            if not all(margin <= c <= p.world_size - margin for c in (*start, *goal)):
                continue
            known_clear = self.clearance(known)
            if known_clear[self._cell(*start)] < p.circumscribed_radius + 0.1 or known_clear[self._cell(*goal)] < p.circumscribed_radius:
                continue
            try:
                plan = self.plan(known, start, goal)
            except PlanningError:
                continue
            path = plan[:, :2]
            cumulative = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
            true = known.copy()
            unmapped = 0
            if kind == "dead_end":
                unmapped += int(self._pocket(true, rng, path, cumulative))
            if rng.random() < p.unmapped_probability * difficulty:
                for _ in range(int(rng.integers(1, 3))):
                    unmapped += int(self._unmapped_obstacle(true, rng, path, cumulative))
            clear = self.clearance(true)
            if clear[self._cell(*start)] < p.circumscribed_radius + 0.1 or clear[self._cell(*goal)] < p.circumscribed_radius + 0.05:
                continue
            if not self.connected(true, tuple(start), tuple(goal), clear):
                continue
            appearing = self._appearing(rng, difficulty, true, path, cumulative, start, goal)
            k = min(len(path) - 1, max(1, round(0.3 / p.resolution)))
            heading = math.atan2(path[k, 1] - path[0, 1], path[k, 0] - path[0, 0])
            yaw = heading + rng.normal(0.0, 0.3) if rng.random() < 0.8 else rng.uniform(-math.pi, math.pi)
            yaw = math.atan2(math.sin(yaw), math.cos(yaw))
            walkers = draw_walkers(
                rng,
                p.people,
                path,
                (float(start[0]), float(start[1])),
                difficulty,
                crossing_ok,
                overtaking_ok,
                lambda x, y, radius, true=true, start=start, goal=goal, appearing=appearing: self._standing_allowed(true, appearing, start, goal, x, y, radius),
            )
            return HandoverWorld(
                kind, true, known, p.resolution, plan, (float(start[0]), float(start[1]), yaw), (float(goal[0]), float(goal[1])), walkers, appearing, unmapped
            )
        raise RuntimeError(f"no solvable hand-over world in {max_attempts} draws (layout {layout!r})")

    def _standing_allowed(
        self, true: np.ndarray, appearing: tuple[AppearingObstacle, ...], start: np.ndarray, goal: np.ndarray, x: float, y: float, radius: float
    ) -> bool:
        """Whether the world stays solvable with a person standing for good at (x, y) (and the appearing obstacles)."""
        with_it = true.copy()
        for obstacle in appearing:
            self.disc(with_it, obstacle.x, obstacle.y, obstacle.radius)
        self.disc(with_it, x, y, radius)
        return self.connected(with_it, tuple(start), tuple(goal))

    def _appearing(
        self, rng: np.random.Generator, difficulty: float, true: np.ndarray, path: np.ndarray, cumulative: np.ndarray, start: np.ndarray, goal: np.ndarray
    ) -> tuple[AppearingObstacle, ...]:
        """At most one obstacle to appear on the plan, kept only if the world stays solvable with it."""
        p = self.params
        total = float(cumulative[-1])
        if total < 3.0 or rng.random() >= p.appearing_probability * difficulty:
            return ()
        arc = rng.uniform(2.0, total - 1.0)
        point, tangent = path_point(path, cumulative, arc)
        normal = np.array([-tangent[1], tangent[0]])
        point = point + normal * rng.uniform(-0.25, 0.25)
        radius = rng.uniform(0.2, 0.4)
        if math.hypot(point[0] - goal[0], point[1] - goal[1]) < radius + p.circumscribed_radius + 0.3:
            return ()
        with_it = true.copy()
        self.disc(with_it, point[0], point[1], radius)
        if not self.connected(with_it, tuple(start), tuple(goal)):
            return ()
        ahead = rng.uniform(1.2, 3.0)
        return (AppearingObstacle(float(point[0]), float(point[1]), radius, max(0.0, arc - ahead)),)
