"""The seed paper's SACPlanner reward.

R(s, a) = (d_old - d_new) * (1 if d_old - d_new >= 0 else 2)
        + (|th_old| - |th_new|) * (1 if |th_old| - |th_new| >= 0 else 2)
        - R_max * [collision]
        + R_max * [waypoint reached]
        - G(s')

G(s') is the sum of a truncated Gaussian kernel centred on the robot times the occupancy grid.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RewardParams:
    """Constants of the reward.

    Attributes:
        r_max: reward for reaching the waypoint and penalty for a collision.
        kernel_sigma: standard deviation (m) of the Gaussian kernel of G.
        kernel_half_width: the kernel is truncated to a square of side 2 * kernel_half_width (m).
        kernel_weight: the kernel is normalised to sum to this value, so G is at most kernel_weight.
    """

    r_max: float = 10.0
    kernel_sigma: float = 0.25
    kernel_half_width: float = 0.5
    kernel_weight: float = 0.5


def signed_progress(old: float, new: float) -> float:
    """(old - new), doubled when negative: the seed's factor 1 when improving, 2 when worsening."""
    delta = old - new
    return delta if delta >= 0 else 2.0 * delta


def progress_reward(d_old: float, d_new: float, bearing_old: float, bearing_new: float) -> float:
    """Distance and bearing progress terms of the reward (distances m, bearings rad)."""
    return signed_progress(d_old, d_new) + signed_progress(abs(bearing_old), abs(bearing_new))


def gaussian_kernel(params: RewardParams, resolution: float) -> np.ndarray:
    """Square truncated Gaussian kernel on the grid, (2k + 1) cells a side, summing to kernel_weight."""
    k = math.floor(params.kernel_half_width / resolution + 1e-9)
    offsets = np.arange(-k, k + 1) * resolution
    squared = offsets[None, :] ** 2 + offsets[:, None] ** 2
    kernel = np.exp(-squared / (2.0 * params.kernel_sigma**2))
    return kernel * (params.kernel_weight / kernel.sum())


def proximity_penalty(occupancy: np.ndarray, resolution: float, x: float, y: float, kernel: np.ndarray) -> float:
    """G(s'): sum of ``kernel`` centred on the cell holding (x, y) times ``occupancy`` (grid origin at 0, 0).

    Cells of the kernel that fall outside the grid count as free.
    """
    k = kernel.shape[0] // 2
    cx = math.floor(x / resolution)
    cy = math.floor(y / resolution)
    height, width = occupancy.shape
    x0, x1 = max(0, cx - k), min(width, cx + k + 1)
    y0, y1 = max(0, cy - k), min(height, cy + k + 1)
    if x0 >= x1 or y0 >= y1:
        return 0.0
    patch = occupancy[y0:y1, x0:x1]
    kpatch = kernel[y0 - (cy - k) : y1 - (cy - k), x0 - (cx - k) : x1 - (cx - k)]
    return float(np.sum(patch * kpatch))


def step_reward(
    d_old: float,
    d_new: float,
    bearing_old: float,
    bearing_new: float,
    collided: bool,
    reached: bool,
    proximity: float,
    params: RewardParams,
) -> float:
    """Full reward of one step; ``proximity`` is G(s')."""
    reward = progress_reward(d_old, d_new, bearing_old, bearing_new)
    if collided:
        reward -= params.r_max
    if reached:
        reward += params.r_max
    return reward - proximity
