"""Jackal-like differential-drive robot: velocity and acceleration limits, command timeout."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from hlp_common.unicycle import VelocityLimits, advance_pose, limit_velocity


def rectangle_footprint(length: float, width: float) -> np.ndarray:
    """Corners (4, 2) of a rectangle centred on the robot origin, x forward, counter-clockwise."""
    hl, hw = length / 2.0, width / 2.0
    return np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]], dtype=np.float64)


#: Clearpath Jackal: 0.508 m long, 0.430 m wide.
JACKAL_FOOTPRINT = rectangle_footprint(0.508, 0.430)


@dataclass
class RobotParams:
    """Physical limits of the simulated robot.

    Attributes:
        footprint: convex polygon (N, 2), robot frame, metres.
        max_v: largest forward speed (m/s).
        min_v: smallest (most negative) linear speed (m/s).
        max_w: largest angular speed magnitude (rad/s).
        acc_v: linear acceleration limit (m/s^2) applied to the commanded velocity.
        acc_w: angular acceleration limit (rad/s^2).
        cmd_timeout: a command older than this (s) is replaced by zero velocity.
    """

    footprint: np.ndarray = field(default_factory=lambda: JACKAL_FOOTPRINT.copy())
    max_v: float = 2.0
    min_v: float = -2.0
    max_w: float = 4.0
    acc_v: float = 2.5
    acc_w: float = 3.2
    cmd_timeout: float = 0.5

    def __post_init__(self) -> None:

        """Check the fields; raise ValueError naming a bad one."""
        fp = np.asarray(self.footprint, dtype=np.float64)
        if fp.ndim != 2 or fp.shape[1] != 2 or len(fp) < 3 or not np.all(np.isfinite(fp)):
            raise ValueError(f"RobotParams.footprint must be a finite (N >= 3, 2) array, got shape {fp.shape}")
        if not is_convex(fp):
            raise ValueError("RobotParams.footprint must be a convex polygon")
        self.footprint = fp
        for name in ("max_v", "max_w", "acc_v", "acc_w", "cmd_timeout"):
            value = getattr(self, name)
            if not math.isfinite(value) or value <= 0:
                raise ValueError(f"RobotParams.{name} must be finite and > 0, got {value!r}")
        if not math.isfinite(self.min_v) or self.min_v > 0:
            raise ValueError(f"RobotParams.min_v must be finite and <= 0, got {self.min_v!r}")

    def velocity_limits(self) -> VelocityLimits:
        """The velocity and acceleration limits as the shared integrator takes them."""
        return VelocityLimits(self.min_v, self.max_v, self.max_w, self.acc_v, self.acc_w)


def is_convex(polygon: np.ndarray) -> bool:
    """True if the polygon's vertices turn the same way everywhere (collinear points allowed)."""
    a = polygon
    b = np.roll(polygon, -1, axis=0)
    c = np.roll(polygon, -2, axis=0)
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - b[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - b[:, 0])
    return bool(np.all(cross >= -1e-12) or np.all(cross <= 1e-12))


@dataclass
class RobotState:
    """Pose and body velocity of the robot."""

    x: float
    y: float
    yaw: float
    v: float = 0.0
    w: float = 0.0


def step_robot(state: RobotState, cmd_v: float, cmd_w: float, dt: float, params: RobotParams) -> RobotState:
    """Advance the robot by ``dt``: clamp the command, apply acceleration limits, integrate the arc."""
    v, w = limit_velocity((state.v, state.w), (cmd_v, cmd_w), params.velocity_limits(), dt)
    x, y, yaw = advance_pose(state.x, state.y, state.yaw, v, w, dt)
    return RobotState(x, y, yaw, v, w)


def transform_footprint(footprint: np.ndarray, x: float, y: float, yaw: float) -> np.ndarray:
    """Footprint polygon in the world frame for the pose (x, y, yaw)."""
    c, s = math.cos(yaw), math.sin(yaw)
    out = np.empty_like(footprint)
    out[:, 0] = x + c * footprint[:, 0] - s * footprint[:, 1]
    out[:, 1] = y + s * footprint[:, 0] + c * footprint[:, 1]
    return out
