"""LiDAR geometry, minimum range, agents and noise."""

import math

import numpy as np
import pytest

from nav_sim.grid import GridMap
from nav_sim.lidar import Lidar, LidarParams, front_distance

NO_AGENTS = (np.zeros((0, 2)), np.zeros(0))


def box_room(size_cells=100, res=0.1):
    occ = np.zeros((size_cells, size_cells), bool)
    occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
    return GridMap.from_occupied(occ, res)


def test_beam_angles_full_turn_and_partial_fov():
    full = LidarParams(beams=360)
    angles = full.beam_angles()
    assert angles[0] == pytest.approx(-math.pi)
    assert angles[180] == pytest.approx(0.0)
    assert full.angle_increment == pytest.approx(math.radians(1.0))
    part = LidarParams(fov=math.radians(270), beams=721)
    a = part.beam_angles()
    assert a[0] == pytest.approx(-math.radians(135))
    assert a[-1] == pytest.approx(math.radians(135))


def test_ranges_to_walls_are_exact_cell_faces():
    # Room 10 m x 10 m at 0.1 m; inner wall faces at 0.1 and 9.9.
    lidar = Lidar(LidarParams(range_max=20.0, range_min=0.0), box_room())
    r = lidar.true_ranges(3.0, 4.0, 0.0, *NO_AGENTS)
    assert r[180] == pytest.approx(6.9)  # +x: 9.9 - 3.0
    assert r[0] == pytest.approx(2.9)  # -x: 3.0 - 0.1
    assert r[270] == pytest.approx(5.9)  # +y: 9.9 - 4.0
    assert r[90] == pytest.approx(3.9)  # -y
    # 45 degrees: hits x = 9.9 face first? From (3, 4): y face 9.9 at t = 5.9*sqrt2.
    assert r[225] == pytest.approx(5.9 * math.sqrt(2))
    # Yaw rotates the beams: beam 180 now points along +y.
    r = lidar.true_ranges(3.0, 4.0, math.pi / 2, *NO_AGENTS)
    assert r[180] == pytest.approx(5.9)


def test_oblique_beam_hits_where_the_line_enters_the_cell():
    lidar = Lidar(LidarParams(range_max=20.0, range_min=0.0, beams=3600), box_room())
    r = lidar.true_ranges(5.0, 5.0, 0.0, *NO_AGENTS)
    angles = lidar.angles
    k = 1800 + 300  # 30 degrees
    assert angles[k] == pytest.approx(math.radians(30))
    assert r[k] == pytest.approx(4.9 / math.cos(math.radians(30)))


def test_minimum_range_blind_zone_and_max_range():
    lidar = Lidar(LidarParams(range_min=0.4, range_max=5.0, noise_std=0.0), box_room())
    scan = lidar.measure(0.35, 5.0, 0.0, *NO_AGENTS)
    assert scan[0] == -np.inf  # wall face 0.25 m behind: inside the blind zone
    assert scan[180] == np.inf  # 9.55 m ahead: beyond range_max
    assert scan[270] == pytest.approx(4.9)


def test_agent_disc_is_seen_and_occludes():
    lidar = Lidar(LidarParams(range_min=0.0, range_max=20.0), box_room())
    centres, radii = np.array([[6.0, 5.0]]), np.array([0.5])
    r = lidar.true_ranges(3.0, 5.0, 0.0, centres, radii)
    assert r[180] == pytest.approx(2.5)
    # Tangent geometry: beam at angle a hits the disc at d*cos(a) - sqrt(r^2 - d^2 sin^2 a).
    a = math.radians(5)
    expected = 3.0 * math.cos(a) - math.sqrt(0.25 - 9.0 * math.sin(a) ** 2)
    assert r[185] == pytest.approx(expected)
    # Beams that miss the disc see the wall.
    assert r[200] == pytest.approx(6.9 / math.cos(math.radians(20)))


def test_noise_is_seeded_and_has_the_configured_spread():
    lidar = Lidar(LidarParams(range_min=0.0, noise_std=0.05), box_room())
    a = lidar.measure(5.0, 5.0, 0.0, *NO_AGENTS, rng=np.random.default_rng(3))
    b = lidar.measure(5.0, 5.0, 0.0, *NO_AGENTS, rng=np.random.default_rng(3))
    assert np.array_equal(a, b)
    errors = a - lidar.true_ranges(5.0, 5.0, 0.0, *NO_AGENTS)
    assert 0.03 < float(np.std(errors)) < 0.07


def test_sensor_inside_an_obstacle_sees_nothing_valid():
    lidar = Lidar(LidarParams(range_min=0.1), box_room())
    assert np.all(lidar.measure(0.05, 5.0, 0.0, *NO_AGENTS) == -np.inf)


def test_front_distance_uses_plus_minus_45_degrees():
    angles = np.radians(np.arange(-180, 180, 1.0))
    ranges = np.full(360, np.inf, dtype=np.float32)
    ranges[180 + 50] = 0.5  # outside the sector
    ranges[180 - 40] = 2.0
    ranges[180 + 10] = -np.inf  # blind return: not valid
    assert front_distance(ranges, angles) == pytest.approx(2.0)
    assert math.isnan(front_distance(np.full(360, np.inf), angles))


def test_bad_parameters_are_named():
    with pytest.raises(ValueError, match="range_min"):
        LidarParams(range_min=2.0, range_max=1.0)
    with pytest.raises(ValueError, match="beams"):
        LidarParams(beams=0)


def reference_ranges(grid, x, y, yaw, angles, range_max):
    """One beam at a time: samples every resolution from the sensor, first occupied cell, entry point."""
    res = grid.resolution
    out = np.full(len(angles), np.inf)
    n = math.ceil(range_max / res)
    for b, a in enumerate(yaw + angles):
        c, s = math.cos(a), math.sin(a)
        for k in range(1, n + 1):
            r = k * res
            mx = math.floor((x + c * r - grid.origin_x) / res)
            my = math.floor((y + s * r - grid.origin_y) / res)
            if 0 <= mx < grid.size_x and 0 <= my < grid.size_y and grid.occupied[my, mx]:
                x0, y0 = grid.origin_x + mx * res, grid.origin_y + my * res
                tx = min((x0 - x) / c, (x0 + res - x) / c) if abs(c) > 1e-12 else -math.inf
                ty = min((y0 - y) / s, (y0 + res - y) / s) if abs(s) > 1e-12 else -math.inf
                out[b] = min(max(max(tx, ty), r - res), r)
                break
    return out


def test_vectorised_casting_matches_the_beam_by_beam_reference():
    rng = np.random.default_rng(5)
    for _ in range(6):
        occ = rng.random((60, 80)) < rng.uniform(0.005, 0.06)
        occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
        grid = GridMap.from_occupied(occ, 0.05, -1.0, 0.5)
        lidar = Lidar(LidarParams(beams=90, range_max=float(rng.uniform(1.0, 5.0)), range_min=0.0), grid)
        for _ in range(3):
            x, y, yaw = rng.uniform(-0.9, 2.9), rng.uniform(0.6, 3.4), rng.uniform(-3, 3)
            if grid.is_occupied_at(x, y):
                continue
            got = lidar.true_ranges(x, y, yaw, *NO_AGENTS)
            expected = reference_ranges(grid, x, y, yaw, lidar.angles, lidar.params.range_max)
            assert np.allclose(got, expected, atol=1e-9, equal_nan=False)
