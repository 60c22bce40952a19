"""Kinematics, velocity and acceleration limits, command timeout."""

import math

import numpy as np
import pytest

from nav_sim.grid import GridMap
from nav_sim.loop_timing import LoopTiming
from nav_sim.planners.protocol import CallablePlanner
from nav_sim.robot import (
    RobotParams,
    RobotState,
    is_convex,
    rectangle_footprint,
    step_robot,
)
from nav_sim.simulation import Episode, SimConfig, Simulation


def test_acceleration_limit_ramps_the_commanded_velocity():
    p = RobotParams(acc_v=2.5, acc_w=3.2)
    s = RobotState(0.0, 0.0, 0.0)
    s = step_robot(s, 1.0, 1.0, 0.02, p)
    assert s.v == pytest.approx(0.05)
    assert s.w == pytest.approx(0.064)
    for _ in range(9):
        s = step_robot(s, 1.0, 1.0, 0.02, p)
    assert s.v == pytest.approx(0.5)
    for _ in range(100):
        s = step_robot(s, 1.0, 0.0, 0.02, p)
    assert s.v == pytest.approx(1.0)
    assert s.w == pytest.approx(0.0)


def test_deceleration_is_limited_too():
    p = RobotParams(acc_v=1.0)
    s = RobotState(0.0, 0.0, 0.0, v=1.0)
    s = step_robot(s, -1.0, 0.0, 0.1, p)
    assert s.v == pytest.approx(0.9)


def test_velocity_limits_clamp_the_command():
    p = RobotParams(max_v=0.5, min_v=-0.2, max_w=1.0, acc_v=1e6, acc_w=1e6)
    s = step_robot(RobotState(0, 0, 0), 3.0, -5.0, 0.02, p)
    assert s.v == pytest.approx(0.5)
    assert s.w == pytest.approx(-1.0)
    s = step_robot(s, -3.0, 0.0, 0.02, p)
    assert s.v == pytest.approx(-0.2)


def test_straight_and_arc_integration():
    p = RobotParams(acc_v=1e6, acc_w=1e6)
    s = RobotState(1.0, 2.0, math.pi / 2, v=0.5, w=0.0)
    s = step_robot(s, 0.5, 0.0, 2.0, p)
    assert (s.x, s.y) == pytest.approx((1.0, 3.0))
    # A full circle of radius v/w = 1 m returns to the start; a quarter ends at (1, 1).
    s = RobotState(0.0, 0.0, 0.0, v=1.0, w=1.0)
    q = step_robot(s, 1.0, 1.0, math.pi / 2, p)
    assert (q.x, q.y, q.yaw) == pytest.approx((1.0, 1.0, math.pi / 2))
    for _ in range(4):
        s = step_robot(s, 1.0, 1.0, math.pi / 2, p)
    assert (s.x, s.y) == pytest.approx((0.0, 0.0), abs=1e-9)


def test_command_timeout_stops_the_robot():
    grid = GridMap.from_occupied(np.zeros((100, 100), bool), 0.1)
    robot = RobotParams(cmd_timeout=0.5, acc_v=100.0)
    ep = Episode("open", grid, [], (2.0, 5.0, 0.0), (9.0, 5.0, 0.0), robot=robot, config=SimConfig(time_limit=5))
    sim = Simulation(ep)
    sim.set_command(0.5, 0.0)
    for _ in range(26):  # steps starting at t = 0 .. 0.50 s: command age <= timeout
        sim.step_physics()
    assert sim.state.v == pytest.approx(0.5)
    sim.step_physics()  # starts at 0.52 s: the command has timed out
    assert sim.state.v == pytest.approx(0.0)


def test_planner_commands_are_applied_at_the_planner_rate():
    grid = GridMap.from_occupied(np.zeros((100, 100), bool), 0.1)
    calls = []

    def planner(inp):
        calls.append(inp.time)
        return 0.3, 0.0

    ep = Episode("open", grid, [], (2.0, 5.0, 0.0), (9.0, 5.0, 0.0), config=SimConfig(time_limit=2.0), timing=LoopTiming.ideal())
    Simulation(ep).run(CallablePlanner(planner))
    # move_base: the goal's cycle (t = 0) plans, the controller runs from the next one on (lockstep loop).
    assert calls == pytest.approx([0.2 * k for k in range(1, 10)])


def test_footprint_checks():
    fp = rectangle_footprint(0.508, 0.430)
    assert fp[0] == pytest.approx([0.254, 0.215])
    assert is_convex(fp)
    with pytest.raises(ValueError, match="convex"):
        RobotParams(footprint=np.array([[1, 0], [0, 0.2], [-1, 0], [0, 1]]))
    with pytest.raises(ValueError, match="max_v"):
        RobotParams(max_v=0)
