"""The built-in pure-pursuit baseline: steering, rotation in place, stopping for obstacles."""

import math

import numpy as np
import pytest

from hlp_common.costmap import Costmap
from nav_sim.planners.protocol import PlannerInput
from nav_sim.planners.pure_pursuit import PurePursuitPlanner
from nav_sim.robot import JACKAL_FOOTPRINT


def make_input(plan, costs=None, pose=(0.0, 0.0, 0.0)):
    costs = np.zeros((120, 120), np.uint8) if costs is None else costs
    cm = Costmap(costs, 0.05, -3.0, -3.0)
    goal = tuple(plan[-1])
    return PlannerInput(cm, pose, (0.0, 0.0), plan, goal, 0.0, JACKAL_FOOTPRINT)


def straight_plan(y=0.0):
    xs = np.arange(0.0, 5.0, 0.05)
    return np.column_stack([xs, np.full_like(xs, y), np.zeros_like(xs)])


def test_drives_at_cruise_speed_on_a_straight_plan():
    planner = PurePursuitPlanner()
    plan = straight_plan()
    planner.reset(plan, JACKAL_FOOTPRINT)
    out = planner.compute(make_input(plan))
    assert out.v == pytest.approx(0.5) and out.w == pytest.approx(0.0)
    assert out.info["mode"] == "pure_pursuit"


def test_steers_towards_a_plan_on_its_left_with_pure_pursuit_curvature():
    planner = PurePursuitPlanner(min_curve_radius=0.0)
    plan = straight_plan(y=0.3)
    planner.reset(plan, JACKAL_FOOTPRINT)
    out = planner.compute(make_input(plan))
    # Look-ahead point: first plan point >= 0.6 m away, (0.55, 0.3) -> (0.55, 0.3) is 0.6265 m.
    lx, ly = 0.55, 0.3
    assert out.w == pytest.approx(out.v * 2 * ly / (lx * lx + ly * ly))
    assert out.w > 0


def test_rotates_in_place_when_the_plan_is_behind():
    planner = PurePursuitPlanner()
    plan = straight_plan()
    planner.reset(plan, JACKAL_FOOTPRINT)
    out = planner.compute(make_input(plan, pose=(0.0, 0.0, math.pi)))
    assert out.v == 0.0 and abs(out.w) == pytest.approx(1.0)


def test_stops_when_the_arc_ahead_is_blocked():
    costs = np.zeros((120, 120), np.uint8)
    costs[55:65, 68:72] = 253  # x in [0.4, 0.6] m ahead of the robot at the window centre
    planner = PurePursuitPlanner()
    plan = straight_plan()
    planner.reset(plan, JACKAL_FOOTPRINT)
    out = planner.compute(make_input(plan, costs))
    assert (out.v, out.w) == (0.0, 0.0) and out.info["blocked"]
