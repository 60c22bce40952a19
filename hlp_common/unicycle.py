"""Unicycle motion under velocity and acceleration limits: the one integrator of the robot's motion.

A command (v, w) is first clamped to the velocity limits; the velocity then moves towards it by
at most the acceleration limit times the time step. Over a step at constant (v, w) the robot
drives the exact arc: x += v / w * (sin(yaw + w t) - sin(yaw)), y -= v / w * (cos(yaw + w t) -
cos(yaw)), a straight line when |w| <= STRAIGHT_ANGULAR_SPEED.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

STRAIGHT_ANGULAR_SPEED = 1e-9
"""Angular speeds (rad/s) up to this magnitude drive a straight line."""


@dataclass(frozen=True)
class VelocityLimits:
    """Velocity and acceleration limits of a unicycle robot.

    Attributes:
        min_linear: smallest linear velocity (m/s); negative means reversing is allowed.
        max_linear: largest linear velocity (m/s).
        max_angular: largest absolute angular velocity (rad/s).
        linear_acceleration: largest |dv/dt| (m/s^2).
        angular_acceleration: largest |dw/dt| (rad/s^2).
    """

    min_linear: float
    max_linear: float
    max_angular: float
    linear_acceleration: float
    angular_acceleration: float


def accelerate(current: float, target: float, acceleration: float, dt: float) -> float:
    """``target`` when it is within ``acceleration * dt`` of ``current``, else the nearest value that is."""
    step = acceleration * dt
    return min(max(target, current - step), current + step)


def limit_velocity(
    velocity: tuple[float, float], command: tuple[float, float], limits: VelocityLimits, dt: float
) -> tuple[float, float]:
    """The (v, w) reached after ``dt`` from ``velocity`` towards ``command`` clamped to the velocity limits."""
    target_v = min(max(float(command[0]), limits.min_linear), limits.max_linear)
    target_w = min(max(float(command[1]), -limits.max_angular), limits.max_angular)
    v = accelerate(float(velocity[0]), target_v, limits.linear_acceleration, dt)
    w = accelerate(float(velocity[1]), target_w, limits.angular_acceleration, dt)
    return v, w


def advance_pose(x: float, y: float, yaw: float, v: float, w: float, dt: float) -> tuple[float, float, float]:
    """Pose (x, y, yaw) after driving (v, w) for ``dt`` seconds; yaw wrapped to (-pi, pi]."""
    new_yaw = yaw + w * dt
    if abs(w) > STRAIGHT_ANGULAR_SPEED:
        x += v / w * (math.sin(new_yaw) - math.sin(yaw))
        y -= v / w * (math.cos(new_yaw) - math.cos(yaw))
    else:
        x += v * dt * math.cos(yaw)
        y += v * dt * math.sin(yaw)
    return x, y, math.atan2(math.sin(new_yaw), math.cos(new_yaw))


def arc_positions(
    x: float, y: float, yaw: float, v: float, w: float, times: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Positions (xs, ys) reached after driving (v, w) from (x, y, yaw) for each of ``times`` seconds."""
    t = np.asarray(times, dtype=np.float64)
    if abs(w) > STRAIGHT_ANGULAR_SPEED:
        return x + v / w * (np.sin(yaw + w * t) - math.sin(yaw)), y - v / w * (np.cos(yaw + w * t) - math.cos(yaw))
    return x + v * t * math.cos(yaw), y + v * t * math.sin(yaw)
