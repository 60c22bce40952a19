"""People for the hand-over scenarios: discs that walk, stop and walk on, on a timetable.

A :class:`Walker` is a sequence of legs, each a straight segment walked at constant
velocity or a pause; its position is an exact function of time, so an episode's people are
fixed when the episode is drawn. The generators place walkers relative to the robot's path:
head-on (walking the path backwards), overtaking (walking it forwards beside the robot,
faster), crossing (a straight line across the path, timed to meet the robot), each with an
optional stop and start again.

Walkers keep their distance from the robot (the environment holds them) unless they are
*oblivious*: those walk their timetable whatever the robot does. Only kinds a careful robot
can avoid are drawn oblivious: head-on walkers that stop for good on the plan ahead of the
robot (like the evaluation's pedestrian that walks at the robot and stops on its path), and
crossing walkers that cross before the robot, at the speed the timing assumes, reaches the
crossing point; neither comes near the robot's start.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Leg:
    """One piece of a walker's timetable.

    Attributes:
        start_time: time (s) the leg begins.
        duration: length (s) of the leg.
        x: position x (m) at the start of the leg.
        y: position y (m) at the start of the leg.
        vx: velocity x (m/s) during the leg (0 for a pause).
        vy: velocity y (m/s) during the leg (0 for a pause).
    """

    start_time: float
    duration: float
    x: float
    y: float
    vx: float
    vy: float


@dataclass(frozen=True)
class Walker:
    """A disc person following a timetable of legs; it stands still before the first and after the last.

    Attributes:
        radius: disc radius (m).
        legs: the timetable, in time order, each leg starting where the previous one ends.
        kind: how it was placed (``head_on``, ``overtaking``, ``crossing``), for statistics.
        oblivious: walks its timetable whatever the robot does (never stands still or steps aside for it).
    """

    radius: float
    legs: tuple[Leg, ...]
    kind: str = ""
    oblivious: bool = False

    def position(self, t: float) -> tuple[float, float]:
        """Centre (x, y) at time ``t`` (s)."""
        first = self.legs[0]
        if t <= first.start_time:
            return first.x, first.y
        for leg in self.legs:
            if t <= leg.start_time + leg.duration:
                dt = t - leg.start_time
                return leg.x + leg.vx * dt, leg.y + leg.vy * dt
        last = self.legs[-1]
        return last.x + last.vx * last.duration, last.y + last.vy * last.duration

    def speed(self, t: float) -> float:
        """Speed (m/s) at time ``t`` (0 while standing)."""
        for leg in self.legs:
            if leg.start_time < t <= leg.start_time + leg.duration:
                return math.hypot(leg.vx, leg.vy)
        return 0.0


def walk_polyline(points: np.ndarray, speed: float, start_time: float, pause: tuple[float, float] | None = None) -> tuple[Leg, ...]:
    """Legs that walk ``points`` (K, 2) at ``speed`` from ``start_time``.

    Args:
        points: the polyline.
        speed: walking speed (m/s), > 0.
        start_time: when walking begins (s).
        pause: (arc length m at which to stop, pause duration s), or None for no stop.
    """
    if speed <= 0:
        raise ValueError(f"walking speed must be > 0, got {speed!r}")
    pts = np.asarray(points, dtype=np.float64)
    if pause is not None:
        pts = _split_at(pts, pause[0])
    legs: list[Leg] = []
    t = start_time
    travelled = 0.0
    paused = pause is None
    for a, b in itertools.pairwise(pts):
        length = float(math.hypot(*(b - a)))
        if length <= 1e-9:
            continue
        if not paused and travelled >= pause[0] - 1e-9:
            legs.append(Leg(t, pause[1], float(a[0]), float(a[1]), 0.0, 0.0))
            t += pause[1]
            paused = True
        duration = length / speed
        legs.append(Leg(t, duration, float(a[0]), float(a[1]), float((b[0] - a[0]) / duration), float((b[1] - a[1]) / duration)))
        t += duration
        travelled += length
    if not legs:
        legs.append(Leg(start_time, 0.0, float(pts[0, 0]), float(pts[0, 1]), 0.0, 0.0))
    return tuple(legs)


def _split_at(points: np.ndarray, arc: float) -> np.ndarray:
    """The polyline with a vertex inserted at arc length ``arc`` (if inside it)."""
    seg = np.hypot(*np.diff(points, axis=0).T)
    cumulative = np.concatenate([[0.0], np.cumsum(seg)])
    if arc <= 0 or arc >= cumulative[-1]:
        return points
    k = int(np.searchsorted(cumulative, arc, side="right")) - 1
    frac = (arc - cumulative[k]) / seg[k] if seg[k] > 0 else 0.0
    point = points[k] + frac * (points[k + 1] - points[k])
    return np.vstack([points[: k + 1], point[None, :], points[k + 1 :]])


@dataclass(frozen=True)
class PeopleParams:
    """How people are drawn.

    Attributes:
        max_count: walkers per episode at difficulty 1 (the count is drawn up to this).
        speed_min: slowest walking speed (m/s).
        speed_max: fastest walking speed (m/s).
        radius_min: smallest disc radius (m).
        radius_max: largest disc radius (m).
        stop_probability: chance that a walker stops once and walks on.
        stop_duration_min: shortest stop (s).
        stop_duration_max: longest stop (s).
        head_on_weight: relative frequency of head-on walkers.
        crossing_weight: relative frequency of crossing walkers.
        overtaking_weight: relative frequency of overtaking walkers.
        robot_speed_guess: speed (m/s) assumed for the robot when timing encounters.
        start_clearance: a walker whose disc would start closer than this (m) to the robot's footprint circle is dropped.
        far_limit: walkers start at most this far (m) beyond the plan's end (head-on) or 2 m more from the crossing
            point (crossing); one that would need to start farther out waits there and leaves later.
        oblivious_fraction: chance that a head-on or crossing walker is drawn oblivious (never yields to the robot);
            0 draws nothing extra, so episodes stay exactly those drawn without the option. Overtaking walkers,
            which come from behind, are never oblivious.
        oblivious_clearance: an oblivious walker's whole route keeps its centre at least its radius + this (m)
            from the robot's start (the Jackal's circumscribed radius 0.34 m and a margin), so a robot that stays
            where it starts is never touched; a draw that comes nearer stays a yielding walker.
        oblivious_stop_min: nearest stop of an oblivious head-on walker, arc length (m) along the plan.
        oblivious_stop_max: farthest stop of an oblivious head-on walker (m along the plan; at most the plan's
            length less goal_margin).
        oblivious_short_min: an oblivious head-on walker reaches its stop when the robot, driving the plan at
            robot_speed_guess, is still at least this much (m of plan) short of it; an oblivious crossing walker has
            left the robot's way (its centre its radius + robot_circumscribed beyond the plan) when that robot is
            still at least this much short of the walker's band (its radius + robot_circumscribed on either side
            of its line).
        oblivious_short_max: at most this much (m) short.
        oblivious_lateral: an oblivious head-on walker walks and stops up to this far (m) beside the plan.
        goal_margin: an oblivious head-on walker stops at least its radius + this (m) of plan before the goal.
        robot_circumscribed: the robot's circumscribed radius (m) for the clearances above.
    """

    max_count: int = 3
    speed_min: float = 0.5
    speed_max: float = 1.6
    radius_min: float = 0.2
    radius_max: float = 0.3
    stop_probability: float = 0.4
    stop_duration_min: float = 0.5
    stop_duration_max: float = 3.0
    head_on_weight: float = 0.4
    crossing_weight: float = 0.4
    overtaking_weight: float = 0.2
    robot_speed_guess: float = 0.4
    start_clearance: float = 0.8
    far_limit: float = 3.0
    oblivious_fraction: float = 0.0
    oblivious_clearance: float = 0.5
    oblivious_stop_min: float = 2.0
    oblivious_stop_max: float = 6.0
    oblivious_short_min: float = 0.5
    oblivious_short_max: float = 2.0
    oblivious_lateral: float = 0.15
    goal_margin: float = 0.7
    robot_circumscribed: float = 0.34

    def __post_init__(self) -> None:
        if not 0.0 <= self.oblivious_fraction <= 1.0:
            raise ValueError(f"oblivious_fraction must be in [0, 1], got {self.oblivious_fraction!r}")


def path_point(path: np.ndarray, cumulative: np.ndarray, arc: float) -> tuple[np.ndarray, np.ndarray]:
    """Point (2,) and unit tangent (2,) of ``path`` at arc length ``arc`` (clipped to the path)."""
    arc = min(max(arc, 0.0), float(cumulative[-1]))
    k = min(int(np.searchsorted(cumulative, arc, side="right")) - 1, len(path) - 2)
    seg = path[k + 1] - path[k]
    length = float(np.hypot(*seg))
    tangent = seg / length if length > 0 else np.array([1.0, 0.0])
    frac = (arc - cumulative[k]) / length if length > 0 else 0.0
    return path[k] + frac * seg, tangent


def offset_polyline(path: np.ndarray, lateral: float) -> np.ndarray:
    """``path`` (K, 2) shifted sideways by ``lateral`` m (positive to the left of its direction)."""
    d = np.gradient(path, axis=0)
    norm = np.hypot(d[:, 0], d[:, 1])
    norm[norm == 0] = 1.0
    left = np.stack([-d[:, 1] / norm, d[:, 0] / norm], axis=1)
    return path + lateral * left


def draw_walkers(
    rng: np.random.Generator,
    params: PeopleParams,
    path: np.ndarray,
    robot_xy: tuple[float, float],
    difficulty: float,
    crossing_allowed: bool = True,
    overtaking_allowed: bool = True,
    standing_allowed: Callable[[float, float, float], bool] | None = None,
) -> tuple[Walker, ...]:
    """People for an episode whose robot follows ``path`` (K, 2) from ``robot_xy``.

    Args:
        rng: source of randomness.
        params: how people are drawn.
        path: the robot's global plan (x, y), starting at the robot.
        robot_xy: robot start position.
        difficulty: in [0, 1], scales the count.
        crossing_allowed: crossing walkers walk straight lines that ignore walls; leave them out in walled layouts.
        overtaking_allowed: overtaking walkers pass 0.65-0.9 m beside the path; leave them out where that is inside a wall.
        standing_allowed: ``standing_allowed(x, y, radius)`` says whether a person standing there for good leaves the
            world solvable; an oblivious head-on walker whose stop fails it stays a yielding walker (None: any stop).
    """
    path = np.asarray(path, dtype=np.float64)[:, :2]
    seg = np.hypot(*np.diff(path, axis=0).T)
    cumulative = np.concatenate([[0.0], np.cumsum(seg)])
    total = float(cumulative[-1])
    count = int(rng.integers(0, round(params.max_count * difficulty) + 1))
    kinds = ["head_on", "crossing", "overtaking"]
    weights = np.array(
        [params.head_on_weight, params.crossing_weight if crossing_allowed else 0.0, params.overtaking_weight if overtaking_allowed else 0.0]
    )
    walkers = []
    for _ in range(count):
        kind = kinds[int(rng.choice(3, p=weights / weights.sum()))]
        speed = rng.uniform(params.speed_min, params.speed_max)
        radius = rng.uniform(params.radius_min, params.radius_max)
        pause = None
        if rng.random() < params.stop_probability:
            pause_at = rng.uniform(0.5, 4.0)
            pause = (pause_at, rng.uniform(params.stop_duration_min, params.stop_duration_max))
        if kind == "head_on":
            # Walk the path backwards towards the robot, slightly to one side, timed to meet it;
            # a walker that would have to start far beyond the plan's end waits there instead.
            meet_arc = rng.uniform(1.5, max(1.6, min(total, 6.0)))
            meet_time = max(meet_arc / params.robot_speed_guess + rng.uniform(-2.0, 2.0), 0.5)
            start_arc = min(meet_arc + speed * meet_time, total + params.far_limit)
            start_time = max(0.0, meet_time - (start_arc - meet_arc) / speed)
            back = _reversed_path_from(path, cumulative, start_arc)
            lateral = rng.uniform(-0.3, 0.3)
            legs = walk_polyline(offset_polyline(back, lateral), speed, start_time, pause)
        elif kind == "overtaking":
            # Start behind the robot, walk the path forwards faster than it, passing beside it.
            speed = max(speed, 1.0)
            behind = rng.uniform(1.5, 3.0)
            _, tangent = path_point(path, cumulative, 0.0)
            tail = path[0] - tangent * behind
            route = np.vstack([tail[None, :], path])
            side = 1.0 if rng.random() < 0.5 else -1.0
            lateral = side * rng.uniform(0.65, 0.9)
            legs = walk_polyline(offset_polyline(route, lateral), speed, rng.uniform(0.0, 2.0), pause)
        else:
            cross_arc = rng.uniform(1.2, max(1.3, min(total, 6.0)))
            point, tangent = path_point(path, cumulative, cross_arc)
            angle = math.atan2(tangent[1], tangent[0]) + (1 if rng.random() < 0.5 else -1) * rng.uniform(math.pi / 4, 3 * math.pi / 4)
            direction = np.array([math.cos(angle), math.sin(angle)])
            cross_time = max(cross_arc / params.robot_speed_guess + rng.uniform(-2.5, 1.5), 0.5)
            lead = min(speed * cross_time, params.far_limit + rng.uniform(0.0, 2.0))
            start = point - direction * lead
            end = point + direction * rng.uniform(2.0, 4.0)
            legs = walk_polyline(np.vstack([start, end]), speed, max(0.0, cross_time - lead / speed), pause)
        walker = Walker(radius, legs, kind)
        if params.oblivious_fraction > 0.0 and kind != "overtaking" and rng.random() < params.oblivious_fraction:
            if kind == "head_on":
                candidate = _oblivious_head_on(rng, params, radius, speed, path, cumulative, standing_allowed)
            else:
                candidate = _oblivious_crossing(rng, params, radius, speed, point, tangent, direction, cross_arc, end)
            if candidate is not None and _route_distance(candidate, robot_xy) >= radius + params.oblivious_clearance:
                walker = candidate
        x0, y0 = walker.position(0.0)
        if math.hypot(x0 - robot_xy[0], y0 - robot_xy[1]) >= radius + params.start_clearance:
            walkers.append(walker)
    return tuple(walkers)


def _oblivious_head_on(
    rng: np.random.Generator,
    params: PeopleParams,
    radius: float,
    speed: float,
    path: np.ndarray,
    cumulative: np.ndarray,
    standing_allowed: Callable[[float, float, float], bool] | None,
) -> Walker | None:
    """A walker that walks the plan backwards at the robot and stops for good on it, ahead of the robot; None if
    the plan is too short or the stop would make the world unsolvable."""
    total = float(cumulative[-1])
    upper = min(params.oblivious_stop_max, total - radius - params.goal_margin)
    if upper < params.oblivious_stop_min:
        return None
    stop_arc = rng.uniform(params.oblivious_stop_min, upper)
    short = rng.uniform(params.oblivious_short_min, params.oblivious_short_max)
    arrival = max((stop_arc - short) / params.robot_speed_guess, 0.5)
    start_arc = min(stop_arc + speed * arrival, total + params.far_limit)
    lateral = rng.uniform(-params.oblivious_lateral, params.oblivious_lateral)
    route = offset_polyline(_reversed_between(path, cumulative, start_arc, stop_arc), lateral)
    stop = route[-1]
    if standing_allowed is not None and not standing_allowed(float(stop[0]), float(stop[1]), radius):
        return None
    return Walker(radius, walk_polyline(route, speed, arrival - (start_arc - stop_arc) / speed), "head_on", oblivious=True)


def _oblivious_crossing(
    rng: np.random.Generator,
    params: PeopleParams,
    radius: float,
    speed: float,
    point: np.ndarray,
    tangent: np.ndarray,
    direction: np.ndarray,
    cross_arc: float,
    end: np.ndarray,
) -> Walker | None:
    """A walker on the crossing line through ``point`` (``cross_arc`` along the plan) that has left the robot's way
    before the robot, at robot_speed_guess, is within ``oblivious_short_*`` of the walker's band; None if too early."""
    sin_angle = abs(float(tangent[0] * direction[1] - tangent[1] * direction[0]))
    band = radius + params.robot_circumscribed
    enter = cross_arc - band / sin_angle
    short = rng.uniform(params.oblivious_short_min, params.oblivious_short_max)
    cross_time = (enter - short) / params.robot_speed_guess - band / (speed * sin_angle)
    if cross_time < 0.5:
        return None
    lead = min(speed * cross_time, params.far_limit + rng.uniform(0.0, 2.0))
    start = point - direction * lead
    return Walker(radius, walk_polyline(np.vstack([start, end]), speed, cross_time - lead / speed), "crossing", oblivious=True)


def _route_distance(walker: Walker, xy: tuple[float, float]) -> float:
    """Smallest distance (m) from ``xy`` to the walker's whole route (its legs' segments)."""
    best = math.inf
    p = np.asarray(xy, dtype=np.float64)
    for leg in walker.legs:
        a = np.array([leg.x, leg.y])
        ab = np.array([leg.vx, leg.vy]) * leg.duration
        length_sq = float(ab @ ab)
        t = min(max(float((p - a) @ ab) / length_sq, 0.0), 1.0) if length_sq > 0 else 0.0
        best = min(best, float(np.hypot(*(a + t * ab - p))))
    return best


def _reversed_between(path: np.ndarray, cumulative: np.ndarray, from_arc: float, to_arc: float) -> np.ndarray:
    """The path walked backwards from arc ``from_arc`` (extended straight beyond its end) to arc ``to_arc`` < from_arc."""
    back = _reversed_path_from(path, cumulative, from_arc)
    seg = np.hypot(*np.diff(back, axis=0).T)
    walked = np.concatenate([[0.0], np.cumsum(seg)])
    length = from_arc - to_arc
    k = int(np.searchsorted(walked, length, side="right")) - 1
    k = min(k, len(back) - 2)
    frac = (length - walked[k]) / seg[k] if seg[k] > 0 else 0.0
    end = back[k] + frac * (back[k + 1] - back[k])
    return np.vstack([back[: k + 1], end[None, :]])


def _reversed_path_from(path: np.ndarray, cumulative: np.ndarray, start_arc: float) -> np.ndarray:
    """The path walked backwards from arc ``start_arc`` (extended straight beyond its end) to its start."""
    total = float(cumulative[-1])
    if start_arc > total:
        end, tangent = path_point(path, cumulative, total)
        head = end + tangent * (start_arc - total)
        return np.vstack([head[None, :], path[::-1]])
    point, _ = path_point(path, cumulative, start_arc)
    k = int(np.searchsorted(cumulative, start_arc, side="right"))
    return np.vstack([point[None, :], path[:k][::-1]])
