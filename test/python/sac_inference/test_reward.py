"""Reward terms against hand-computed values."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sac_inference.reward import (
    RewardParams,
    gaussian_kernel,
    progress_reward,
    proximity_penalty,
    signed_progress,
    step_reward,
)


def test_signed_progress_factor_one_when_improving_two_when_worsening() -> None:
    assert signed_progress(2.0, 1.9) == pytest.approx(0.1)
    assert signed_progress(1.9, 2.0) == pytest.approx(-0.2)
    assert signed_progress(1.0, 1.0) == 0.0


def test_progress_reward_distance_and_bearing() -> None:
    # distance 2.0 -> 1.9 (+0.1); |bearing| 0.5 -> 0.6 (worse by 0.1, doubled: -0.2)
    assert progress_reward(2.0, 1.9, 0.5, -0.6) == pytest.approx(-0.1)
    # distance 1.0 -> 1.2 (-0.4); |bearing| 0.3 -> 0.1 (+0.2)
    assert progress_reward(1.0, 1.2, -0.3, 0.1) == pytest.approx(-0.2)


def test_step_reward_terminal_terms_and_proximity() -> None:
    params = RewardParams(r_max=10.0)
    assert step_reward(2.0, 1.9, 0.0, 0.0, False, False, 0.0, params) == pytest.approx(0.1)
    assert step_reward(2.0, 1.9, 0.0, 0.0, True, False, 0.0, params) == pytest.approx(-9.9)
    assert step_reward(0.3, 0.15, 0.2, 0.1, False, True, 0.05, params) == pytest.approx(0.15 + 0.1 + 10.0 - 0.05)


def test_kernel_values() -> None:
    # resolution 0.25, half width 0.25 -> 3 x 3 kernel; sigma 0.25:
    # centre exp(0) = 1, edge exp(-0.0625 / 0.125) = exp(-0.5), corner exp(-1)
    params = RewardParams(kernel_sigma=0.25, kernel_half_width=0.25, kernel_weight=1.0)
    kernel = gaussian_kernel(params, 0.25)
    total = 1 + 4 * math.exp(-0.5) + 4 * math.exp(-1.0)  # 4.897640
    assert kernel.shape == (3, 3)
    assert kernel[1, 1] == pytest.approx(1 / total)  # 0.204180
    assert kernel[1, 2] == pytest.approx(math.exp(-0.5) / total)  # 0.123841
    assert kernel[0, 0] == pytest.approx(math.exp(-1.0) / total)  # 0.075114
    default = gaussian_kernel(RewardParams(), 0.05)
    assert default.shape == (21, 21)
    assert default.sum() == pytest.approx(RewardParams().kernel_weight)


def test_proximity_penalty_sums_kernel_over_occupied_cells() -> None:
    params = RewardParams(kernel_sigma=0.25, kernel_half_width=0.25, kernel_weight=1.0)
    kernel = gaussian_kernel(params, 0.25)
    occupancy = np.zeros((5, 5), dtype=np.float32)
    occupancy[2, 3] = 1.0  # the cell right (+x) of the robot's cell (2, 2)
    robot_x, robot_y = 2.5 * 0.25, 2.5 * 0.25
    assert proximity_penalty(occupancy, 0.25, robot_x, robot_y, kernel) == pytest.approx(0.123841, abs=1e-6)
    occupancy[1, 1] = 1.0  # a diagonal neighbour adds 0.075114
    assert proximity_penalty(occupancy, 0.25, robot_x, robot_y, kernel) == pytest.approx(0.198955, abs=1e-6)
    assert proximity_penalty(np.ones((5, 5), np.float32), 0.25, robot_x, robot_y, kernel) == pytest.approx(1.0)
    assert proximity_penalty(np.zeros((5, 5), np.float32), 0.25, robot_x, robot_y, kernel) == 0.0


def test_proximity_penalty_clips_at_grid_edge() -> None:
    params = RewardParams(kernel_sigma=0.25, kernel_half_width=0.25, kernel_weight=1.0)
    kernel = gaussian_kernel(params, 0.25)
    ones = np.ones((5, 5), dtype=np.float32)
    # Robot in corner cell (0, 0): only the centre, two edges and one corner lie on the grid.
    expected = (1 + 2 * math.exp(-0.5) + math.exp(-1.0)) / (1 + 4 * math.exp(-0.5) + 4 * math.exp(-1.0))
    assert proximity_penalty(ones, 0.25, 0.1, 0.1, kernel) == pytest.approx(expected)
    assert proximity_penalty(ones, 0.25, -5.0, -5.0, kernel) == 0.0
