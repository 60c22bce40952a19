"""The hybrid's goal hand-over as the training scenarios do it."""

from __future__ import annotations

import numpy as np
import pytest

from sac_training.waypoints import PlanFollower, WaypointParams, sac_goal, waypoint_blocked

STRAIGHT = np.stack([np.linspace(0.0, 8.0, 161), np.zeros(161)], axis=1)


def everywhere(_x: float, _y: float) -> bool:
    return True


def test_eight_waypoints_span_three_metres_of_plan() -> None:
    follower = PlanFollower(STRAIGHT, WaypointParams())
    follower.update(0.0, 0.1)
    points = follower.waypoints(everywhere)
    assert len(points) == 8
    np.testing.assert_allclose(points[:, 0], 0.375 * np.arange(1, 9), atol=1e-9)


def test_waypoints_stop_at_the_edge_of_the_local_costmap_and_at_the_plan_end() -> None:
    follower = PlanFollower(STRAIGHT, WaypointParams())
    follower.update(0.0, 0.0)
    inside = follower.waypoints(lambda x, _y: x < 2.0)
    np.testing.assert_allclose(inside[:, 0], [0.375, 0.75, 1.125, 1.5, 1.875])
    for expected in (2.0, 4.0, 6.0, 7.0):  # each update searches at most 2 m ahead
        follower.update(7.0, 0.0)
        assert follower.progress == pytest.approx(expected)
    near_end = follower.waypoints(everywhere)
    assert near_end[-1, 0] == pytest.approx(8.0) and len(near_end) == 3


def test_the_goal_moves_on_as_the_robot_progresses() -> None:
    follower = PlanFollower(STRAIGHT, WaypointParams())
    firsts = []
    for x in (0.0, 0.5, 1.0, 1.5):
        follower.update(x, 0.2)
        firsts.append(follower.waypoints(everywhere)[0, 0])
    np.testing.assert_allclose(firsts, [0.375, 0.875, 1.375, 1.875])


def test_progress_never_jumps_across_a_u_turn() -> None:
    # out along y = 0, around, back along y = 0.6: the robot at the start is 0.6 m from the return leg
    out = np.stack([np.linspace(0, 3, 61), np.zeros(61)], axis=1)
    back = np.stack([np.linspace(3, 0, 61), np.full(61, 0.6)], axis=1)
    plan = np.vstack([out, back])
    follower = PlanFollower(plan, WaypointParams())
    follower.update(0.05, 0.45)  # nearer to the return leg's end than to the start of the plan? not searched
    assert follower.progress < 0.2
    global_nearest = int(np.argmin(np.hypot(plan[:, 0] - 0.05, plan[:, 1] - 0.45)))
    assert global_nearest > 61  # a global search would have jumped


def test_goal_rules() -> None:
    f, t = False, True
    assert sac_goal(np.array([f, f, t, t, f, f, f, f]), "first_free") == 0
    assert sac_goal(np.array([f, f, t, t, f, f, f, f]), "after_blocked") == 4
    assert sac_goal(np.array([t, t, f, f]), "first_free") == 2
    assert sac_goal(np.array([f, f, f]), "after_blocked") == 0
    assert sac_goal(np.array([f, t, t]), "after_blocked") == 0  # no free waypoint after the blockage
    assert sac_goal(np.array([t, t, t]), "first_free") == 2  # all blocked: the last one
    with pytest.raises(ValueError, match="unknown goal rule"):
        sac_goal(np.array([f]), "farthest")


def test_blocked_means_inscribed_or_lethal_and_unknown_is_free() -> None:
    costs = np.zeros((10, 10), dtype=np.uint8)
    costs[5, 1], costs[5, 2], costs[5, 3], costs[5, 4] = 252, 253, 254, 255
    points = np.array([[1.5, 5.5], [2.5, 5.5], [3.5, 5.5], [4.5, 5.5]])
    assert waypoint_blocked(costs, 1.0, 0.0, 0.0, points, 253).tolist() == [False, True, True, False]
