"""Local costmap: values against hand-computed cells, layers, rolling window, ray tracing."""

import numpy as np
import pytest

from hlp_common.inflation import InflationParams
from nav_sim.costmap import (
    CostmapParams,
    LayeredCostmap,
    LocalCostmap,
    global_costmap,
    global_costmap_params,
    pad_footprint,
)
from nav_sim.grid import GridMap
from nav_sim.raytrace import line_cells, line_flat_indices
from nav_sim.robot import JACKAL_FOOTPRINT

POSE = (5.01, 5.01, 0.0)  # window origin: trunc((5.01 - 3) / 0.05) * 0.05 = 2.0


def empty_map():
    return GridMap.from_occupied(np.zeros((200, 200), bool), 0.05)


def costmap(static=None, **kw):
    return LocalCostmap(CostmapParams(**kw), JACKAL_FOOTPRINT, static or empty_map())


def test_geometry_and_padding():
    cm = costmap()
    assert (cm.geometry.size_x, cm.geometry.size_y) == (120, 120)
    assert cm.inscribed_radius == pytest.approx(0.225)
    assert cm.circumscribed_radius == pytest.approx(np.hypot(0.264, 0.225))
    assert pad_footprint(np.array([[0.254, -0.215]]), 0.01) == pytest.approx(np.array([[0.264, -0.225]]))


def test_hand_computed_cells_around_one_return():
    cm = costmap()
    costs = cm.update(POSE, POSE[:2], np.array([[6.025, 5.025]]))
    g = cm.geometry
    assert (g.origin_x, g.origin_y) == pytest.approx((2.0, 2.0))
    # The return is in cell mx = 80, my = 60 (index my * size_x + mx).
    assert costs[60, 80] == 254
    assert costs.reshape(-1)[60 * 120 + 80] == 254
    assert costs[60, 84] == 253  # 0.20 m <= inscribed 0.225
    assert costs[63, 83] == 253  # 0.212 m
    assert costs[60, 85] == 196  # floor(252 exp(-10 (0.25 - 0.225)))
    assert costs[62, 86] == 101  # 0.3162 m
    assert costs[66, 87] == 23  # 0.4610 m
    assert costs[60, 91] == 9  # 0.55 m: the last ring (11 cells)
    assert costs[60, 92] == 0  # 12 cells: beyond the inflation radius
    assert costs[68, 88] == 0  # 11.3 cells
    # Only that obstacle: everything else is free or inflation of it.
    assert (costs == 254).sum() == 1


def test_world_to_map_and_map_to_world_follow_costmap_2d():
    cm = costmap()
    cm.update(POSE, POSE[:2], np.zeros((0, 2)))
    g = cm.geometry
    assert g.world_to_map(2.0, 2.0) == (0, 0)
    assert g.world_to_map(2.049, 2.051) == (0, 1)
    assert g.world_to_map(1.999, 3.0) is None
    assert g.world_to_map(8.0, 3.0) is None  # origin + size: off the map
    assert g.map_to_world(0, 0) == pytest.approx((2.025, 2.025))
    assert g.index(3, 2) == 2 * 120 + 3


def test_obstacle_range_limits_marking_and_ray_tracing_clears():
    cm = costmap()
    near, far = np.array([[6.025, 5.025]]), np.array([[7.625, 5.025]])  # 1.0 m and 2.6 m from the sensor
    cm.update(POSE, POSE[:2], near)
    assert cm.obstacles[60, 80] == 254
    costs = cm.update(POSE, POSE[:2], far)
    assert cm.obstacles[60, 80] == 0  # cleared: the new ray passes through it
    assert cm.obstacles[60, 112] == 0  # 2.6 m >= obstacle_range 2.5: not marked
    assert costs.max() == 0


def test_raytrace_range_stops_clearing():
    cm = costmap(raytrace_range=1.0)
    cm.update(POSE, POSE[:2], np.array([[6.525, 5.025]]))  # 1.5 m: marked
    assert cm.obstacles[60, 90] == 254
    cm.update(POSE, POSE[:2], np.array([[7.025, 5.025]]))  # ray longer, but clearing stops at 20 cells
    assert cm.obstacles[60, 90] == 254
    assert cm.obstacles[60, 100] == 254


def test_rolling_window_keeps_marks_in_world_coordinates():
    cm = costmap()
    cm.update(POSE, POSE[:2], np.array([[6.025, 5.025]]))
    moved = (5.13, 5.01, 0.0)  # +0.12 m: trunc(0.12 / 0.05) = 2 cells
    costs = cm.update(moved, (0.0, 0.0), np.zeros((0, 2)))  # sensor off the window: no ray tracing
    assert cm.geometry.origin_x == pytest.approx(2.1)
    assert costs[60, 78] == 254  # same world cell, index shifted by 2


def test_static_layer_and_unknown_cells():
    occ = np.zeros((200, 200), np.int8)
    occ[80, 60] = 100  # world cell centre (3.025, 4.025)
    occ[100, 150:160] = -1  # unknown strip
    cm = costmap(static=GridMap(occ, 0.05), use_static_layer=True)
    costs = cm.update(POSE, POSE[:2], np.zeros((0, 2)))
    assert costs[40, 20] == 254
    assert costs[40, 24] == 253
    # Unknown static cells become free: the obstacle layer (free by default) wins, as with
    # updateWithMax over NO_INFORMATION.
    assert costs[60, 110] == 0
    tracking = costmap(static=GridMap(occ, 0.05), use_static_layer=True, track_unknown_space=True)
    assert tracking.update(POSE, POSE[:2], np.zeros((0, 2)))[60, 110] == 255


def test_footprint_cells_are_cleared_in_the_obstacle_layer():
    cm = costmap()
    cm.update(POSE, (0.0, 0.0), np.zeros((0, 2)))
    cm.obstacles[60, 60] = 254  # under the robot (5.01, 5.01)
    cm.obstacles[60, 70] = 254  # 0.5 m ahead: outside the footprint
    cm.update(POSE, (0.0, 0.0), np.zeros((0, 2)))
    assert cm.obstacles[60, 60] == 0
    assert cm.obstacles[60, 70] == 254


def bresenham_reference(x0, y0, x1, y1, max_length=np.inf):
    """costmap_2d's raytraceLine written out step by step (scalar)."""
    dx, dy = x1 - x0, y1 - y0
    abs_dx, abs_dy = abs(dx), abs(dy)
    off_x = 1 if dx > 0 else -1
    off_y = 1 if dy > 0 else -1
    dist = np.hypot(dx, dy)
    scale = 1.0 if dist == 0 else min(1.0, max_length / dist)
    x, y = x0, y0
    cells = []
    if abs_dx >= abs_dy:
        err, n = abs_dx // 2, int(scale * abs_dx)
        for _ in range(min(n, abs_dx)):
            cells.append((x, y))
            x += off_x
            err += abs_dy
            if err >= abs_dx:
                y += off_y
                err -= abs_dx
    else:
        err, n = abs_dy // 2, int(scale * abs_dy)
        for _ in range(min(n, abs_dy)):
            cells.append((x, y))
            y += off_y
            err += abs_dx
            if err >= abs_dy:
                x += off_x
                err -= abs_dy
    cells.append((x, y))
    return cells


def test_line_cells_match_the_reference_bresenham():
    rng = np.random.default_rng(7)
    for _ in range(40):
        x0, y0 = (int(v) for v in rng.integers(0, 50, 2))
        x1, y1 = rng.integers(0, 50, 30), rng.integers(0, 50, 30)
        length = float(rng.uniform(1, 60))
        cx, cy, valid = line_cells(x0, y0, x1, y1, length)
        flat = line_flat_indices(x0, y0, x1, y1, 50, length)
        expected_flat = []
        for k in range(30):
            expected = bresenham_reference(x0, y0, int(x1[k]), int(y1[k]), length)
            assert list(zip(cx[k][valid[k]], cy[k][valid[k]], strict=True)) == expected
            expected_flat += [y * 50 + x for x, y in expected]
        assert sorted(flat.tolist()) == sorted(expected_flat)
    # A hand-checked line: (0, 0) -> (5, 2) visits these cells.
    cx, cy, valid = line_cells(0, 0, np.array([5]), np.array([2]))
    assert list(zip(cx[0][valid[0]], cy[0][valid[0]], strict=True)) == [(0, 0), (1, 0), (2, 1), (3, 1), (4, 2), (5, 2)]


def test_global_costmap_inflates_the_known_map():
    occ = np.zeros((20, 20), bool)
    occ[10, 10] = True
    costs = global_costmap(GridMap.from_occupied(occ, 0.05), InflationParams(0.225, 0.55, 10.0))
    assert costs[10, 10] == 254
    assert costs[10, 15] == 196


def test_the_default_local_costmap_knows_only_what_the_laser_saw():
    occ = np.zeros((200, 200), bool)
    occ[80, 60] = True  # a wall cell of the map at (3.025, 4.025), window cell (20, 40)
    world = GridMap.from_occupied(occ, 0.05)
    laser_only = costmap(static=world)
    assert not laser_only.params.use_static_layer and laser_only.params.rolling_window
    assert laser_only.update(POSE, POSE[:2], np.zeros((0, 2)))[40, 20] == 0
    assert laser_only.update(POSE, POSE[:2], np.array([[3.025, 4.025]]))[40, 20] == 254
    with_map = costmap(static=world, use_static_layer=True)
    assert with_map.update(POSE, POSE[:2], np.zeros((0, 2)))[40, 20] == 254


def test_marking_and_clearing_switches():
    no_marking = costmap(marking=False)
    assert not no_marking.update(POSE, POSE[:2], np.array([[6.025, 5.025]])).any()
    keeps = costmap(clearing=False)
    keeps.update(POSE, POSE[:2], np.array([[6.025, 5.025]]))
    # A later return behind the mark would clear it by ray tracing; without clearing it stays.
    assert keeps.update(POSE, POSE[:2], np.array([[7.025, 5.025]]))[60, 80] == 254
    clears = costmap()
    clears.update(POSE, POSE[:2], np.array([[6.025, 5.025]]))
    assert clears.update(POSE, POSE[:2], np.array([[7.025, 5.025]]))[60, 80] < 253
    off = costmap(use_obstacle_layer=False)
    assert not off.update(POSE, POSE[:2], np.array([[6.025, 5.025]])).any()
    with pytest.raises(ValueError, match="use_static_layer"):
        CostmapParams(use_static_layer="yes")


def test_the_global_costmap_covers_the_map_with_static_and_obstacle_layers():
    occ = np.zeros((100, 160), bool)
    occ[50, 20] = True
    world = GridMap.from_occupied(occ, 0.05, origin_x=-1.0, origin_y=-2.0)
    params = global_costmap_params()
    assert params.use_static_layer and params.use_obstacle_layer and not params.rolling_window
    cm = LayeredCostmap(params, JACKAL_FOOTPRINT, world)
    g = cm.geometry
    assert (g.size_x, g.size_y, g.origin_x, g.origin_y) == (160, 100, -1.0, -2.0)
    costs = cm.update((3.0, 0.5, 0.0), (3.0, 0.5), np.array([[5.0, 0.5]]))  # a box the map does not know
    assert costs[50, 20] == 254 and costs[50, 120] == 254
    assert cm.update((3.0, 0.5, 0.0), (3.0, 0.5), np.zeros((0, 2)))[50, 120] == 254  # kept until cleared
    with pytest.raises(ValueError, match="rolling_window"):
        LayeredCostmap(params, JACKAL_FOOTPRINT, None)
    blind = LayeredCostmap(global_costmap_params(use_static_layer=False), JACKAL_FOOTPRINT, world, extent=world)
    assert blind.update((3.0, 0.5, 0.0), (3.0, 0.5), np.zeros((0, 2)))[50, 20] == 0


def test_reset_outside_forgets_obstacles_outside_the_square():
    cm = costmap()
    near, far = np.array([[5.525, 5.025]]), np.array([[7.025, 5.025]])  # 0.5 m and 2 m east of the robot
    cm.update(POSE, POSE[:2], np.vstack([near, far]))
    assert cm.costs[60, 70] == 254 and cm.costs[60, 100] == 254
    cm.reset_outside(POSE[0], POSE[1], 3.0)
    costs = cm.combine()
    assert costs[60, 70] == 254 and costs[60, 100] == 0
    assert cm.obstacles[60, 100] == 255  # unknown to the obstacle layer until seen again
