"""The hybrid's goal hand-over as the training scenarios do it."""

from __future__ import annotations

import numpy as np
import pytest

from sac_training.waypoints import PlanFollower, WaypointParams, line_cells, sac_goal, visible_goal, waypoint_blocked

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


# -- rule visible, against the hybrid core's chooseSacGoal (the hlp_core bindings) ------------------------------------


def hybrid_core():
    """The compiled hybrid core; the calling test fails (never skips) when it cannot be imported."""
    try:
        import hlp_core
    except ImportError as error:
        pytest.fail(f"cannot import hlp_core: build hybrid_local_planner/python ({error})", pytrace=False)
    return hlp_core


class StillSac:
    def __call__(self, _request):
        return (0.0, 0.0)


def core_choice(grid: np.ndarray, plan: np.ndarray, robot: tuple[float, float, float], max_distance: float, approach: float) -> tuple[int, np.ndarray, dict]:
    """The core's visible goal, its waypoints and its clearance verdict for a robot at ``robot`` on ``grid`` (0.05 m
    cells, origin 0) following ``plan``."""
    settings = {
        "num_waypoints": 8,
        "waypoint_spacing": 0.25,
        "mode": "sac",
        "sac_goal_rule": "visible",
        "sac_goal_max_distance": max_distance,
        "sac_goal_approach_distance": approach,
    }
    planner = hybrid_core().hybrid.HybridPlanner(settings, {}, sim_period=0.1, sac=StillSac())
    planner.set_costmap(grid, 0.05, 0.0, 0.0)
    planner.set_footprint(np.array([[-0.25, -0.2], [-0.25, 0.2], [0.25, 0.2], [0.25, -0.2]]))
    planner.set_plan(plan)
    decision = planner.compute(robot, (0.0, 0.0, 0.0), 0.1)
    assert decision["sac_goal"]["valid"], decision["sac_goal"]["reason"]
    return int(decision["sac_goal"]["index"]), np.asarray(decision["waypoints"])[:, :2], decision["verdict"]


def straight_plan(y: float = 1.5, x0: float = 0.3, x1: float = 2.8) -> np.ndarray:
    xs = np.arange(x0, x1, 0.05)
    return np.stack([xs, np.full_like(xs, y), np.zeros_like(xs)], axis=1)


def bent_plan() -> np.ndarray:
    """East along y = 0.5 to x = 1.5, then north along x = 1.5 (around the corner of a wall)."""
    first = np.stack([np.arange(0.3, 1.5, 0.05), np.full(24, 0.5)], axis=1)
    second = np.stack([np.full(30, 1.5), np.arange(0.5, 2.0, 0.05)], axis=1)
    points = np.vstack([first, second])
    return np.hstack([points, np.zeros((len(points), 1))])


def hand_made_cases() -> list[tuple[str, np.ndarray, np.ndarray]]:
    """(name, costs [my, mx] of a 3 x 3 m costmap at 0.05 m, plan)."""
    cases = []
    free = np.zeros((60, 60), dtype=np.uint8)
    cases.append(("clear", free, straight_plan()))
    box = free.copy()
    box[27:33, 25:29] = 254  # a box on the plan 0.95-1.2 m ahead of the robot
    box[25:35, 23:31] = np.maximum(box[25:35, 23:31], 253)
    cases.append(("box ahead", box, straight_plan()))
    near_box = free.copy()
    near_box[28:32, 14:17] = 254  # 0.4 m ahead
    cases.append(("box near", near_box, straight_plan()))
    corner = free.copy()
    corner[12:60, 22:27] = 254  # a wall west of the plan's second leg: its corner hides the waypoints beyond the bend
    cases.append(("corner", corner, bent_plan()))
    unknown = free.copy()
    unknown[:, 34:] = 255  # nothing known beyond x = 1.7 m
    cases.append(("unknown beyond", unknown, straight_plan()))
    inside = free.copy()
    inside[26:34, 4:9] = 253  # the robot stands in an inscribed zone
    inside[29:31, 40:44] = 254
    cases.append(("robot in an inscribed zone", inside, straight_plan()))
    rng = np.random.default_rng(4)
    for k in range(6):
        grid = free.copy()
        for _ in range(4):
            x, y = rng.integers(8, 56, 2)
            w, h = rng.integers(1, 6, 2)
            grid[y : y + h, x : x + w] = rng.choice([253, 254])
        grid[rng.integers(0, 60, 80), rng.integers(0, 60, 80)] = 255
        grid[28:33, 4:9] = 0  # the robot's cell stays free
        cases.append((f"random {k}", grid, straight_plan()))
    return cases


@pytest.mark.parametrize(("max_distance", "approach"), [(1.0, 1.0), (0.0, 1.0), (1.5, 0.3), (0.6, 2.0)])
def test_visible_rule_picks_what_the_hybrid_core_picks(max_distance: float, approach: float) -> None:
    params = WaypointParams(visible_max_distance=max_distance, visible_approach_distance=approach)
    picks = set()
    blocked = set()
    for name, grid, plan in hand_made_cases():
        robot = (float(plan[0, 0]), float(plan[0, 1]), 0.0)
        index, waypoints, verdict = core_choice(grid, plan, robot, max_distance, approach)
        assert len(waypoints) == 8, name
        assert visible_goal(grid, 0.05, 0.0, 0.0, robot[:2], waypoints, params) == index, name
        picks.add(index)
        blocked.add(bool(verdict["blocked"]))
    assert len(picks) >= 3 and blocked == {True, False}  # the cases exercise the rule's branches


def test_visible_rule_on_a_clear_row_and_in_the_shadow_of_a_box() -> None:
    waypoints = np.stack([0.5 + 0.25 * np.arange(1, 9), np.full(8, 1.5)], axis=1)
    free = np.zeros((60, 60), dtype=np.uint8)
    robot = (0.5, 1.5)
    assert visible_goal(free, 0.05, 0.0, 0.0, robot, waypoints, WaypointParams(visible_max_distance=0.0)) == 7
    assert visible_goal(free, 0.05, 0.0, 0.0, robot, waypoints, WaypointParams()) == 1  # 0.5 m at most (the hybrid default)
    assert visible_goal(free, 0.05, 0.0, 0.0, robot, waypoints, WaypointParams(visible_max_distance=1.0)) == 3
    grid = free.copy()
    grid[28:33, 20:23] = 254  # 0.5-0.65 m ahead: every waypoint behind it is in its shadow
    far = WaypointParams(visible_max_distance=0.0, visible_approach_distance=2.0)
    assert visible_goal(grid, 0.05, 0.0, 0.0, robot, waypoints, far) == 2  # the first free one beyond the stretch
    unknown = free.copy()
    unknown[:, 25:] = 255  # unknown from x = 1.25 m: the third waypoint on is not seen
    assert visible_goal(unknown, 0.05, 0.0, 0.0, robot, waypoints, WaypointParams(visible_max_distance=0.0)) == 1
    with pytest.raises(ValueError, match="sac_goal takes"):
        sac_goal(np.zeros(3, dtype=bool), "visible")


def test_line_cells_are_bresenham_lines_with_both_ends() -> None:
    assert line_cells(0, 0, 3, 1) == [(0, 0), (1, 0), (2, 1), (3, 1)]
    assert line_cells(2, 2, 2, 2) == [(2, 2)]
    assert line_cells(0, 0, -1, -3) == [(0, 0), (0, -1), (-1, -2), (-1, -3)]


def test_the_option_checks_know_the_same_goal_rules() -> None:
    from sac_inference.env_factory import HANDOVER_GOAL_RULES
    from sac_training.waypoints import DEFAULT_GOAL_RULE_MIX, GOAL_RULES

    assert HANDOVER_GOAL_RULES == GOAL_RULES
    assert "visible" not in DEFAULT_GOAL_RULE_MIX
