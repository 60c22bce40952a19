"""Golden cases of the polar observation: known geometry -> known bins."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hlp_common.costmap import Costmap
from sac_inference.observation import (
    PolarSpec,
    build_observation,
    goal_bin,
    goal_in_robot_frame,
)

SPEC = PolarSpec()  # 48 angle bins of 7.5 deg, 30 range bins of 0.1 m, heading row 24


def empty_costmap(value: int = 0, cells: int = 160, resolution: float = 0.05) -> Costmap:
    """Square costmap of ``cells`` cells filled with ``value``, centred on (0, 0)."""
    half = cells * resolution / 2
    return Costmap(np.full((cells, cells), value, dtype=np.uint8), resolution, -half, -half)


def costmap_with_block(x0: float, x1: float, y0: float, y1: float, cost: int = 254) -> Costmap:
    """Empty costmap with the cells whose centres lie in [x0, x1) x [y0, y1) set to ``cost``."""
    costmap = empty_costmap()
    res = costmap.resolution
    centres = costmap.origin_x + (np.arange(costmap.costs.shape[1]) + 0.5) * res
    xs = (centres >= x0) & (centres < x1)
    ys = (centres >= y0) & (centres < y1)
    costmap.costs[np.ix_(ys, xs)] = cost
    return costmap


def test_spec_geometry() -> None:
    assert SPEC.image_shape == (2, 48, 30)
    assert SPEC.heading_row == 24
    assert SPEC.range_bin_size == pytest.approx(0.1)
    assert SPEC.angle_bin_size == pytest.approx(math.radians(7.5))


@pytest.mark.parametrize(
    ("goal", "yaw", "expected_row", "expected_column"),
    [
        ((1.05, 0.0), 0.0, 24, 10),  # straight ahead, 1.05 m -> bin [1.0, 1.1)
        ((0.0, 0.55), 0.0, 36, 5),  # left, +90 deg = 12 bins counter-clockwise
        ((0.0, -0.55), 0.0, 12, 5),  # right, -90 deg
        ((-2.0, 0.0), 0.0, 0, 20),  # behind, 180 deg wraps to row 0
        ((-0.55, 0.0), math.pi / 2, 36, 5),  # robot faces +y, goal at -x is to its left
        ((5.0, 0.0), 0.0, 24, 29),  # beyond max_range -> last column
    ],
)
def test_goal_cell(goal: tuple[float, float], yaw: float, expected_row: int, expected_column: int) -> None:
    obs = build_observation(empty_costmap(), (0.0, 0.0, yaw), goal, (0.0, 0.0), SPEC)
    goal_channel = obs.image[1]
    assert goal_channel.sum() == 1.0
    assert goal_channel[expected_row, expected_column] == 1.0


def test_goal_bearing_and_distance() -> None:
    distance, bearing = goal_in_robot_frame(1.0, 1.0, math.pi / 2, 0.0, 1.0)
    assert distance == pytest.approx(1.0)
    assert bearing == pytest.approx(math.pi / 2)
    assert goal_bin(0.349, math.radians(-7.4), SPEC) == (23, 3)
    assert goal_bin(0.35, math.radians(3.7), SPEC) == (24, 3)


def test_lethal_block_lands_in_one_bin() -> None:
    # Cells covering x in [1.0, 1.1), |y| < 0.05: only bin (row 24, column 10) sees them.
    costmap = costmap_with_block(1.0, 1.1, -0.05, 0.05)
    obs = build_observation(costmap, (0.0, 0.0, 0.0), (2.0, 0.0), (0.0, 0.0), SPEC)
    nonzero = np.argwhere(obs.image[0] > 0)
    assert nonzero.tolist() == [[24, 10]]
    assert obs.image[0, 24, 10] == 1.0


def test_block_follows_robot_heading() -> None:
    # The same block seen by a robot turned +90 deg is on its right: row 24 - 12 = 12.
    costmap = costmap_with_block(1.0, 1.1, -0.05, 0.05)
    obs = build_observation(costmap, (0.0, 0.0, math.pi / 2), (2.0, 0.0), (0.0, 0.0), SPEC)
    assert np.argwhere(obs.image[0] > 0).tolist() == [[12, 10]]


def test_cost_scaling() -> None:
    obs = build_observation(empty_costmap(127), (0.0, 0.0, 0.0), (1.0, 0.0), (0.0, 0.0), SPEC)
    np.testing.assert_allclose(obs.image[0], 127 / 254)
    inscribed = costmap_with_block(-5, 5, -5, 5, cost=253)
    obs = build_observation(inscribed, (0.0, 0.0, 0.0), (1.0, 0.0), (0.0, 0.0), SPEC)
    np.testing.assert_allclose(obs.image[0], 253 / 254)


def test_unknown_cells_and_outside_points_use_unknown_cost() -> None:
    unknown = empty_costmap(255)
    obs = build_observation(unknown, (0.0, 0.0, 0.0), (1.0, 0.0), (0.0, 0.0), SPEC)
    assert obs.image[0].max() == 0.0
    spec = PolarSpec(unknown_cost=100)
    obs = build_observation(unknown, (0.0, 0.0, 0.0), (1.0, 0.0), (0.0, 0.0), spec)
    np.testing.assert_allclose(obs.image[0], 100 / 254)
    # A 2 m x 2 m free costmap: bins beyond 1 m straight ahead fall outside it.
    small = Costmap(np.zeros((40, 40), dtype=np.uint8), 0.05, -1.0, -1.0)
    obs = build_observation(small, (0.0, 0.0, 0.0), (0.5, 0.0), (0.0, 0.0), spec)
    assert obs.image[0, 24, 5] == 0.0
    assert obs.image[0, 24, 15] == pytest.approx(100 / 254)


def test_vector_scaling_and_clipping() -> None:
    obs = build_observation(empty_costmap(), (0.0, 0.0, 0.0), (0.0, 1.5), (0.275, -0.5), SPEC)
    np.testing.assert_allclose(obs.vector, [0.5, 1.0, 0.0, 0.5, -0.5], atol=1e-6)
    far = build_observation(empty_costmap(), (0.0, 0.0, 0.0), (10.0, 0.0), (5.0, 0.0), SPEC)
    assert far.vector[0] == pytest.approx(6.0 / 3.0)  # goal distance saturates at goal_distance_clip
    assert far.vector[3] == pytest.approx(3.0)  # clipped to VECTOR_LIMIT


@pytest.mark.parametrize(
    ("pose", "goal", "velocity", "words"),
    [
        ((math.nan, 0.0, 0.0), (1.0, 0.0), (0.0, 0.0), "robot pose"),
        ((0.0, 0.0, math.inf), (1.0, 0.0), (0.0, 0.0), "robot pose"),
        ((0.0, 0.0, 0.0), (1.0, math.nan), (0.0, 0.0), "goal"),
        ((0.0, 0.0, 0.0), (1.0, 0.0), (math.nan, 0.0), "velocity"),
    ],
)
def test_non_finite_inputs_are_rejected(pose, goal, velocity, words: str) -> None:
    with pytest.raises(ValueError, match=words):
        build_observation(empty_costmap(), pose, goal, velocity, SPEC)


def test_invalid_spec_is_rejected() -> None:
    with pytest.raises(ValueError, match="num_range_bins"):
        PolarSpec(num_range_bins=0)
    with pytest.raises(ValueError, match="max_range"):
        PolarSpec(max_range=-1.0)
