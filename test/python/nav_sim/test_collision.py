"""Footprint collision and clearance against cells and agents."""

import math

import numpy as np
import pytest

from nav_sim.agents import DiscAgent
from nav_sim.collision import (
    CollisionChecker,
    polygon_disc_distances,
    polygon_square_distances,
)
from nav_sim.grid import GridMap
from nav_sim.planners.protocol import CallablePlanner
from nav_sim.robot import JACKAL_FOOTPRINT, transform_footprint
from nav_sim.simulation import Episode, SimConfig, Simulation

UNIT = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])


def test_square_distances_hand_computed():
    centres = np.array([[3.5, 0.0], [3.5, 3.5], [1.4, 0.0], [0.0, 0.0]])
    d = polygon_square_distances(UNIT, centres, 0.5)
    assert d[0] == pytest.approx(2.0)  # face to face
    assert d[1] == pytest.approx(math.hypot(2.0, 2.0))  # corner to corner
    assert d[2] == 0.0 and d[3] == 0.0  # overlapping / inside


def test_rotated_footprint_touches_a_cell_its_box_would_miss():
    diamond = transform_footprint(UNIT, 0.0, 0.0, math.pi / 4)  # corners at distance sqrt(2)
    d = polygon_square_distances(diamond, np.array([[1.8, 0.0]]), 0.5)
    assert d[0] == 0.0  # corner at x = 1.414 reaches into [1.3, 2.3]
    d = polygon_square_distances(diamond, np.array([[2.0, 0.0]]), 0.5)
    assert d[0] == pytest.approx(1.5 - math.sqrt(2))


def test_disc_distances():
    d = polygon_disc_distances(UNIT, np.array([[3.0, 0.0], [0.5, 0.5], [2.0, 2.0]]), np.array([0.5, 0.1, 0.5]))
    assert d.tolist() == pytest.approx([1.5, 0.0, math.sqrt(2) - 0.5])


def test_checker_finds_the_nearest_cell():
    occ = np.zeros((50, 50), bool)
    occ[25, 40] = True  # cell spans x [4.0, 4.1], y [2.5, 2.6]
    checker = CollisionChecker(GridMap.from_occupied(occ, 0.1), math.hypot(0.254, 0.215))
    poly = transform_footprint(JACKAL_FOOTPRINT, 3.0, 2.55, 0.0)
    contact = checker.nearest(poly, 3.0, 2.55, np.zeros((0, 2)), np.zeros(0), 2.0)
    assert contact.distance == pytest.approx(4.0 - 3.254)
    assert contact.point == pytest.approx((4.05, 2.55))
    assert checker.nearest(poly, 3.0, 2.55, np.zeros((0, 2)), np.zeros(0), 0.5) is None


def run_straight(grid, agents, speed=0.5, limit=10.0):
    ep = Episode("t", grid, agents, (1.0, 2.5, 0.0), (4.5, 2.5, 0.0), config=SimConfig(time_limit=limit))
    return Simulation(ep).run(CallablePlanner(lambda inp: (speed, 0.0)))


def test_driving_into_a_wall_ends_as_a_collision_with_time_and_place():
    occ = np.zeros((50, 60), bool)
    occ[10:, 40] = True  # wall x in [4.0, 4.1], open below y = 1 m so a plan exists
    r = run_straight(GridMap.from_occupied(occ, 0.1), [], limit=20.0)
    assert r.outcome == "collision"
    assert r.collision["kind"] == "cell"
    assert r.collision["x"] == pytest.approx(4.0 - 0.254, abs=0.011)  # front face reached the wall
    assert r.collision["contact_x"] == pytest.approx(4.05)
    assert r.min_clearance == 0.0


def test_agent_collision_is_recorded():
    grid = GridMap.from_occupied(np.zeros((50, 80), bool), 0.1)
    walker = DiscAgent("walker", 0.3, np.array([[6.0, 2.5], [1.0, 2.5]]), speed=1.0, start_time=0.0)
    r = run_straight(grid, [walker])
    assert r.outcome == "collision"
    assert r.collision["kind"] == "agent" and r.collision["agent"] == "walker"
    # The first command comes at 0.2 s (the goal's cycle plans); the robot reaches 0.5 m/s
    # 0.2 s later (2.5 m/s^2), losing 0.05 m: its front is at 1.204 + 0.5 (t - 0.2) and meets
    # the disc edge at 5.7 - t when t = 3.064 s.
    assert r.collision["t"] == pytest.approx(3.064, abs=0.021)


def test_agent_invisible_before_it_appears():
    grid = GridMap.from_occupied(np.zeros((50, 80), bool), 0.1)
    ghost = DiscAgent("ghost", 0.3, np.array([[2.0, 2.5]]), appear_time=100.0)
    r = run_straight(grid, [ghost], limit=3.0)
    assert r.outcome == "timeout"
