"""A moving-obstacle guard around any simulator planner (prototype of a hybrid core feature).

The local costmap is built from the laser alone, so a person walking at the robot shows up only
about a second before contact, and a check on the current costmap (the hybrid core's rollout
guard) sees no obstacle on the path the command sweeps: the person walks into it. This guard
compares the costmap of each cycle with one from ``history`` seconds before and treats as
*moving* the cells that are lethal now, were not lethal then although they lay within sensing
range of the robot's pose then, and lie at least ``min_shift`` from every cell that was lethal
then (sensor noise on a wall moves a return by a cell; a walking person moves by tenths of a
metre). A moving cell may be anywhere within ``obstacle_speed`` times the time that has passed
since it was seen: the guard follows the wrapped planner's command (held for one control period,
then braking at ``brake_decel``) and, where the footprint would come within that distance of a
moving cell before the robot stands, replaces the command by a stop; with ``back_off`` a robot
that a moving cell could reach even if it stopped now backs away at ``back_speed`` when the
costmap behind it is clear.

The planners ``dwa_guarded``, ``sac_guarded`` and ``hybrid_guarded`` are the built-in ones with the
guard; the guard's parameters carry the prefix ``mg_`` (see :class:`MovingGuardParams`), every
other parameter goes to the wrapped planner.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from hlp_common.costmap import Costmap
from hlp_common.costs import LETHAL_OBSTACLE, NO_INFORMATION
from nav_sim.planners.protocol import LocalPlanner, PlannerInput, PlannerOutput

PREFIX = "mg_"
"""Prefix of the guard's parameters among a guarded planner's parameters."""


@dataclass(frozen=True)
class MovingGuardParams:
    """The guard's settings.

    Attributes:
        enabled: run the guard (false passes every command through).
        history: age (s) of the earlier costmap the current one is compared with.
        min_history: the earlier costmap must be at least this old (s); younger ones are not used.
        min_shift: a moving cell lies at least this far (m) from every cell lethal in the earlier costmap.
        sensing_range: cells farther than this (m) from the robot's earlier pose could not have been
            seen then (the obstacle layer's ``obstacle_range`` less a margin) and are never moving.
        obstacle_speed: the speed (m/s) a moving obstacle is assumed to have, in any direction.
        anticipation: time (s) added to every moment of the braking path: the costmap's age when the
            command acts, and a margin for an obstacle that keeps coming after the robot stands.
        period: control period (s): how long the command is held before the robot could brake.
        brake_decel: deceleration (m/s^2) assumed when braking.
        clearance: extra distance (m) kept from a moving cell's reach.
        back_off: back away when even a stop now leaves the robot within a moving cell's reach.
        back_speed: speed (m/s, > 0) of backing away.
        confirm: a moving cell counts only when the previous cycle also had a moving cell within
            ``obstacle_speed`` times the time between the two cycles plus ``min_shift`` of it (a
            person keeps moving; a wall face revealed behind a corner is new once).
        advance: with ``confirm``, a moving cell counts only when it also lies at least ``min_shift``
            from every moving cell of the previous cycle: the obstacle has moved on since (a wall face
            revealed behind a corner stays moving for as long as the earlier costmap predates it, but
            in the same place).
    """

    enabled: bool = True
    history: float = 0.4
    min_history: float = 0.15
    min_shift: float = 0.15
    sensing_range: float = 2.4
    obstacle_speed: float = 1.5
    anticipation: float = 0.6
    period: float = 0.2
    brake_decel: float = 2.5
    clearance: float = 0.05
    back_off: bool = True
    back_speed: float = 0.3
    confirm: bool = True
    advance: bool = True

    def __post_init__(self) -> None:
        """Check the fields; raise ValueError naming a bad one."""
        for f in fields(self):
            value = getattr(self, f.name)
            if f.type in ("bool", bool):
                if not isinstance(value, bool):
                    raise ValueError(f"{PREFIX}{f.name} must be true or false, got {value!r}")
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
                raise ValueError(f"{PREFIX}{f.name} must be a finite number >= 0, got {value!r}")
        for name in ("brake_decel", "period", "back_speed"):
            if getattr(self, name) <= 0:
                raise ValueError(f"{PREFIX}{name} must be > 0, got {getattr(self, name)!r}")


@dataclass(frozen=True)
class _Frame:
    time: float
    costmap: Costmap
    pose: tuple[float, float, float]


def _disc_offsets(radius_cells: float) -> list[tuple[int, int]]:
    r = math.floor(radius_cells + 1e-9)
    return [(dx, dy) for dx in range(-r, r + 1) for dy in range(-r, r + 1) if dx * dx + dy * dy <= radius_cells**2 + 1e-9]


def _dilate(mask: np.ndarray, offsets: list[tuple[int, int]]) -> np.ndarray:
    """Cells within the offsets of a true cell (outside the grid counts false)."""
    out = np.zeros_like(mask)
    h, w = mask.shape
    for dx, dy in offsets:
        ys = slice(max(0, dy), h + min(0, dy))
        yd = slice(max(0, -dy), h + min(0, -dy))
        xs = slice(max(0, dx), w + min(0, dx))
        xd = slice(max(0, -dx), w + min(0, -dx))
        out[yd, xd] |= mask[ys, xs]
    return out


def moving_cells(now: _Frame, before: _Frame, params: MovingGuardParams) -> np.ndarray:
    """World centres (N, 2) of the cells of ``now`` that are moving against ``before`` (see the module doc)."""
    cm, old = now.costmap, before.costmap
    lethal = cm.costs == LETHAL_OBSTACLE
    my, mx = np.nonzero(lethal)
    if len(mx) == 0 or abs(cm.resolution - old.resolution) > 1e-9:
        return np.zeros((0, 2))
    wx = cm.origin_x + (mx + 0.5) * cm.resolution
    wy = cm.origin_y + (my + 0.5) * cm.resolution
    ox = np.floor((wx - old.origin_x) / old.resolution).astype(int)
    oy = np.floor((wy - old.origin_y) / old.resolution).astype(int)
    inside = (ox >= 0) & (ox < old.size_x) & (oy >= 0) & (oy < old.size_y)
    seen = np.hypot(wx - before.pose[0], wy - before.pose[1]) <= params.sensing_range
    keep = inside & seen
    if not np.any(keep):
        return np.zeros((0, 2))
    old_lethal = old.costs == LETHAL_OBSTACLE
    near_old = _dilate(old_lethal, _disc_offsets(params.min_shift / old.resolution))
    ox, oy, wx, wy = ox[keep], oy[keep], wx[keep], wy[keep]
    old_cost = old.costs[oy, ox]
    moving = ~near_old[oy, ox] & (old_cost != NO_INFORMATION)
    return np.stack([wx[moving], wy[moving]], axis=1)


def polygon_distance(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Distance (m) from each point (N, 2) to a convex polygon (K, 2) given counter-clockwise or
    clockwise; 0 inside."""
    a = polygon
    b = np.roll(polygon, -1, axis=0)
    ab = b - a
    ap = points[:, None, :] - a[None, :, :]
    t = np.clip(np.einsum("nkd,kd->nk", ap, ab) / np.maximum(np.einsum("kd,kd->k", ab, ab), 1e-12), 0.0, 1.0)
    closest = a[None, :, :] + t[..., None] * ab[None, :, :]
    d = np.min(np.hypot(*(points[:, None, :] - closest).transpose(2, 0, 1)), axis=1)
    cross = ab[None, :, 0] * ap[..., 1] - ab[None, :, 1] * ap[..., 0]
    inside = np.all(cross >= 0, axis=1) | np.all(cross <= 0, axis=1)
    return np.where(inside, 0.0, d)


def braking_poses(pose: tuple[float, float, float], v: float, w: float, hold: float, decel: float,
                  step: float = 0.05) -> list[tuple[float, tuple[float, float, float]]]:
    """(time, pose) along the command (v, w) held for ``hold`` seconds, then braking at ``decel`` to a
    stand (w scaled down with v)."""
    stop = abs(v) / decel
    total = min(hold + stop, 5.0)  # a tiny deceleration must not make the path endless
    n = max(1, math.ceil(total / step))
    x, y, yaw = pose
    out = [(0.0, pose)]
    dt = total / n
    for i in range(1, n + 1):
        t = i * dt
        mid = t - 0.5 * dt
        scale = 1.0 if mid <= hold or stop <= 0 else max(0.0, 1.0 - (mid - hold) / stop)
        vi, wi = v * scale, w * scale
        h = yaw + 0.5 * wi * dt
        x += vi * math.cos(h) * dt
        y += vi * math.sin(h) * dt
        yaw += wi * dt
        out.append((t, (x, y, yaw)))
    return out


def _footprint_at(footprint: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return np.stack([pose[0] + c * footprint[:, 0] - s * footprint[:, 1], pose[1] + s * footprint[:, 0] + c * footprint[:, 1]], axis=1)


def reach_violation(points: np.ndarray, footprint: np.ndarray, poses: list[tuple[float, tuple[float, float, float]]],
                    params: MovingGuardParams) -> float | None:
    """The first time along ``poses`` at which the footprint is within a moving cell's reach, or None."""
    for t, pose in poses:
        reach = params.obstacle_speed * (t + params.anticipation) + params.clearance
        if np.any(polygon_distance(points, _footprint_at(footprint, pose)) < reach):
            return t
    return None


def _rear_clear(costmap: Costmap, footprint: np.ndarray, pose: tuple[float, float, float], distance: float) -> bool:
    """No lethal cell under the footprint moved ``distance`` straight back."""
    x = pose[0] - distance * math.cos(pose[2])
    y = pose[1] - distance * math.sin(pose[2])
    poly = _footprint_at(footprint, (x, y, pose[2]))
    lo = np.floor((poly.min(axis=0) - (costmap.origin_x, costmap.origin_y)) / costmap.resolution).astype(int)
    hi = np.floor((poly.max(axis=0) - (costmap.origin_x, costmap.origin_y)) / costmap.resolution).astype(int)
    if lo[0] < 0 or lo[1] < 0 or hi[0] >= costmap.size_x or hi[1] >= costmap.size_y:
        return False
    ys, xs = np.mgrid[lo[1]:hi[1] + 1, lo[0]:hi[0] + 1]
    centres = np.stack([costmap.origin_x + (xs.ravel() + 0.5) * costmap.resolution,
                        costmap.origin_y + (ys.ravel() + 0.5) * costmap.resolution], axis=1)
    under = polygon_distance(centres, poly) <= 0.5 * costmap.resolution
    return not np.any(costmap.costs[ys.ravel()[under], xs.ravel()[under]] >= LETHAL_OBSTACLE)


class MovingGuardPlanner:
    """A planner whose commands pass the moving-obstacle guard.

    Args:
        inner: the wrapped planner.
        params: the guard's settings.
    """

    def __init__(self, inner: LocalPlanner, params: MovingGuardParams) -> None:
        self.inner = inner
        self.params = params
        self.name = f"{inner.name}_guarded"
        self.footprint = np.zeros((0, 2))
        self._frames: deque[_Frame] = deque()
        self._last_moving: tuple[float, np.ndarray] | None = None
        self.warnings: list[str] = list(getattr(inner, "warnings", []))

    def reset(self, plan: np.ndarray, footprint: np.ndarray) -> None:
        """Start a run: forget the earlier costmaps."""
        self.footprint = np.asarray(footprint, dtype=np.float64)
        self._frames.clear()
        self._last_moving = None
        self.inner.reset(plan, footprint)

    def set_plan(self, plan: np.ndarray) -> None:
        """Pass a new plan on."""
        self.inner.set_plan(plan)

    def _earlier(self, now: float) -> _Frame | None:
        """The kept frame nearest ``history`` before ``now`` and at least ``min_history`` old."""
        p = self.params
        candidates = [f for f in self._frames if now - f.time >= p.min_history - 1e-9]
        if not candidates:
            return None
        return min(candidates, key=lambda f: abs(now - f.time - p.history))

    def compute(self, inp: PlannerInput) -> PlannerOutput:
        """The wrapped planner's command, or a stop (or backing away) when a moving cell could reach the robot."""
        out = self.inner.compute(inp)
        p = self.params
        frame = _Frame(float(inp.time), inp.costmap, tuple(inp.pose))
        before = self._earlier(frame.time)
        while self._frames and frame.time - self._frames[0].time > p.history + p.period:
            self._frames.popleft()
        self._frames.append(frame)
        info = dict(out.info)
        info["moving_cells"] = 0
        if not p.enabled or before is None or not bool(info.get("valid", True)):
            return PlannerOutput(out.v, out.w, info)
        points = moving_cells(frame, before, p)
        last, self._last_moving = self._last_moving, (frame.time, points)
        if p.confirm and len(points):
            if last is None or len(last[1]) == 0:
                points = points[:0]
            else:
                reach = p.obstacle_speed * (frame.time - last[0]) + p.min_shift
                d = np.hypot(points[:, None, 0] - last[1][None, :, 0], points[:, None, 1] - last[1][None, :, 1])
                nearest = np.min(d, axis=1)
                keep = nearest <= reach
                if p.advance:
                    keep &= nearest >= p.min_shift
                points = points[keep]
        info["moving_cells"] = len(points)
        if len(points) == 0:
            return PlannerOutput(out.v, out.w, info)
        info["moving_gap"] = float(np.min(polygon_distance(points, _footprint_at(self.footprint, frame.pose))))
        hit = reach_violation(points, self.footprint, braking_poses(frame.pose, out.v, out.w, p.period, p.brake_decel), p)
        if hit is None:
            return PlannerOutput(out.v, out.w, info)
        info["base_mode"] = info.get("mode", self.inner.name)
        info["mode"] = "moving_guard"
        info["guard_time"] = hit
        v = 0.0
        if p.back_off:
            # Braking from the measured speed at once: where the robot would come to stand.
            stand = braking_poses(frame.pose, max(0.0, float(inp.velocity[0])), 0.0, 0.0, p.brake_decel)
            if reach_violation(points, self.footprint, stand, p) is not None and _rear_clear(
                inp.costmap, self.footprint, frame.pose, p.back_speed * (p.period + p.anticipation) + 0.05
            ):
                v = -p.back_speed
                info["mode"] = "moving_guard_back"
        return PlannerOutput(v, 0.0, info)


def split_guard_params(params: dict[str, Any]) -> tuple[MovingGuardParams, dict[str, Any]]:
    """(guard settings, the wrapped planner's parameters) of a guarded planner's parameters."""
    names = {f.name for f in fields(MovingGuardParams)}
    guard: dict[str, Any] = {}
    rest: dict[str, Any] = {}
    for key, value in params.items():
        if key.startswith(PREFIX):
            name = key[len(PREFIX):]
            if name not in names:
                raise ValueError(f"unknown moving-guard parameter '{key}'; known: {sorted(PREFIX + n for n in names)}")
            guard[name] = value
        else:
            rest[key] = value
    return MovingGuardParams(**guard), rest


def make_guarded(base: str, params: dict[str, Any]) -> MovingGuardPlanner:
    """The built-in planner ``base`` with the guard (``mg_`` parameters to the guard)."""
    from nav_sim.planners.registry import make_planner

    guard, rest = split_guard_params(params)
    planner = MovingGuardPlanner(make_planner(base, rest), guard)
    planner.name = f"{base}_guarded"
    return planner
