"""The shared unicycle integrator: velocity clamp, acceleration limit, exact arcs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hlp_common.unicycle import VelocityLimits, accelerate, advance_pose, arc_positions, limit_velocity

LIMITS = VelocityLimits(min_linear=-0.2, max_linear=0.5, max_angular=1.0, linear_acceleration=2.0, angular_acceleration=4.0)


def test_accelerate_reaches_a_near_target_exactly_and_steps_towards_a_far_one() -> None:
    assert accelerate(0.3, 0.35, 1.0, 0.1) == 0.35
    assert accelerate(0.3, 1.0, 1.0, 0.1) == pytest.approx(0.4)
    assert accelerate(0.3, -1.0, 1.0, 0.1) == pytest.approx(0.2)


def test_limit_velocity_clamps_the_command_before_accelerating() -> None:
    # Within one step of the limits: the clamped command is reached.
    assert limit_velocity((0.4, 0.8), (3.0, -5.0), LIMITS, 0.1) == pytest.approx((0.5, 0.4))
    assert limit_velocity((0.4, 0.8), (3.0, 5.0), LIMITS, 0.1) == pytest.approx((0.5, 1.0))
    # Far from the command: one acceleration step.
    assert limit_velocity((0.0, 0.0), (-3.0, 0.1), LIMITS, 0.05) == pytest.approx((-0.1, 0.1))
    assert limit_velocity((0.0, 0.0), (-3.0, 0.1), LIMITS, 0.2) == pytest.approx((-0.2, 0.1))


def test_advance_pose_straight_and_on_a_circle() -> None:
    assert advance_pose(1.0, 2.0, math.pi / 2, 0.5, 0.0, 2.0) == pytest.approx((1.0, 3.0, math.pi / 2))
    # Radius v / w = 1 m: a quarter circle from the origin heading +x ends at (1, 1) heading +y.
    assert advance_pose(0.0, 0.0, 0.0, 1.0, 1.0, math.pi / 2) == pytest.approx((1.0, 1.0, math.pi / 2))


def test_advance_pose_wraps_the_heading() -> None:
    _, _, yaw = advance_pose(0.0, 0.0, 3.0, 0.0, 1.0, 1.0)
    assert yaw == pytest.approx(4.0 - 2.0 * math.pi)


def test_arc_positions_agree_with_stepwise_integration() -> None:
    times = np.array([0.1, 0.5, 1.3])
    for w in (0.0, 0.7, -1.2):
        xs, ys = arc_positions(0.3, -0.4, 0.9, 0.45, w, times)
        for t, x, y in zip(times, xs, ys, strict=True):
            expected = advance_pose(0.3, -0.4, 0.9, 0.45, w, float(t))
            assert (x, y) == pytest.approx(expected[:2], abs=1e-12)
