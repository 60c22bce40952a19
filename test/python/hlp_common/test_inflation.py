"""costmap_2d inflation: cost formula, radius cut, unknown cells, footprint radii."""

import math

import numpy as np
import pytest

from hlp_common.costs import INSCRIBED_INFLATED_OBSTACLE, LETHAL_OBSTACLE, NO_INFORMATION
from hlp_common.inflation import (
    InflationParams,
    cost_of_distance,
    footprint_radii,
    inflate,
)

PARAMS = InflationParams(inscribed_radius=0.2, inflation_radius=0.5, cost_scaling_factor=10.0)


def test_cost_of_distance_values():
    d = np.array([0.0, 0.1, 0.2, 0.25, 0.3, 0.5])
    # floor(252 * exp(-10 (d - 0.2))): 0.25 -> 152.8, 0.3 -> 92.7, 0.5 -> 12.5
    assert cost_of_distance(d, PARAMS).tolist() == [254, 253, 253, 152, 92, 12]


def test_inflate_single_cell_and_radius():
    grid = np.zeros((21, 21), np.uint8)
    grid[10, 10] = LETHAL_OBSTACLE
    out = inflate(grid, 0.05, PARAMS)
    assert out[10, 10] == LETHAL_OBSTACLE
    assert out[10, 14] == INSCRIBED_INFLATED_OBSTACLE  # 0.2 m
    assert out[10, 15] == 152  # 0.25 m
    assert out[13, 14] == math.floor(252 * math.exp(-10 * (0.25 - 0.2)))  # 3-4-5 triangle: 0.25 m
    assert out[10, 20] == 12  # 10 cells = the radius
    assert out[18, 16] == 12  # (8, 6) cells: exactly 10 cells, still inside the radius
    assert out[17, 18] == 0  # sqrt(49 + 64) = 10.6 cells: beyond


def test_inflation_never_lowers_costs():
    grid = np.full((5, 5), 200, np.uint8)
    grid[0, 0] = LETHAL_OBSTACLE
    out = inflate(grid, 0.05, PARAMS)
    assert out.min() == 200


def test_unknown_cell_modes():
    grid = np.zeros((11, 11), np.uint8)
    grid[5, 5] = LETHAL_OBSTACLE
    grid[5, 7] = NO_INFORMATION  # 0.1 m: inscribed
    grid[5, 10] = NO_INFORMATION  # 0.25 m: 152
    kept = inflate(grid, 0.05, PARAMS)
    assert kept[5, 7] == NO_INFORMATION and kept[5, 10] == NO_INFORMATION
    default = inflate(grid, 0.05, PARAMS, inflate_unknown=False)
    assert default[5, 7] == INSCRIBED_INFLATED_OBSTACLE and default[5, 10] == NO_INFORMATION
    everything = inflate(grid, 0.05, PARAMS, inflate_unknown=True)
    assert everything[5, 10] == 152


def test_footprint_radii_of_the_jackal():
    fp = np.array([[0.254, 0.215], [-0.254, 0.215], [-0.254, -0.215], [0.254, -0.215]])
    inscribed, circumscribed = footprint_radii(fp)
    assert inscribed == pytest.approx(0.215)
    assert circumscribed == pytest.approx(math.hypot(0.254, 0.215))


def test_bad_input():
    with pytest.raises(ValueError, match="uint8"):
        inflate(np.zeros((3, 3)), 0.05, PARAMS)
    with pytest.raises(ValueError, match="resolution"):
        inflate(np.zeros((3, 3), np.uint8), 0.0, PARAMS)
    with pytest.raises(ValueError, match="inflation_radius"):
        InflationParams(0.2, float("nan"))
