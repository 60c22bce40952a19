"""Dijkstra global planner: optimality on small grids, blocked cells, errors."""

import heapq
import math

import numpy as np
import pytest

from nav_sim.global_planner import (
    DijkstraParams,
    PlanningError,
    dijkstra_grid,
    path_length,
    plan_path,
)


def reference_dijkstra(costs, start, params):
    """Plain priority-queue Dijkstra over the same weighted 8-connected graph."""
    h, w = costs.shape

    def weight(x, y):
        c = int(costs[y, x])
        if c == 255:
            return params.neutral_cost + params.cost_factor * 252
        if c >= 253:
            return math.inf
        return params.neutral_cost + params.cost_factor * c

    dist = np.full((h, w), math.inf)
    dist[start[1], start[0]] = 0.0
    queue = [(0.0, start)]
    while queue:
        d, (x, y) = heapq.heappop(queue)
        if d > dist[y, x]:
            continue
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                nx, ny = x + dx, y + dy
                if (dx or dy) and 0 <= nx < w and 0 <= ny < h:
                    step = math.hypot(dx, dy) * 0.5 * (weight(x, y) + weight(nx, ny))
                    if d + step < dist[ny, nx]:
                        dist[ny, nx] = d + step
                        heapq.heappush(queue, (d + step, (nx, ny)))
    return dist


def test_hand_computed_potentials_on_a_free_grid():
    costs = np.zeros((3, 3), np.uint8)
    dist, _ = dijkstra_grid(costs, (0, 0))
    assert dist[0, 2] == pytest.approx(100.0)  # two straight steps of weight 50
    assert dist[2, 2] == pytest.approx(2 * math.sqrt(2) * 50)
    assert dist[1, 2] == pytest.approx(50 * math.sqrt(2) + 50)


def test_costs_raise_the_weight_and_detours_win_when_cheaper():
    costs = np.zeros((3, 3), np.uint8)
    costs[0, 1] = 200  # weight 50 + 0.8 * 200 = 210
    dist, _ = dijkstra_grid(costs, (0, 0))
    direct = 0.5 * (50 + 210) * 2
    detour = 2 * math.sqrt(2) * 50
    assert dist[0, 2] == pytest.approx(min(direct, detour))


def test_matches_the_reference_on_random_grids():
    rng = np.random.default_rng(11)
    params = DijkstraParams()
    for _ in range(15):
        costs = rng.choice([0, 0, 0, 40, 120, 252, 253, 254, 255], size=(9, 11)).astype(np.uint8)
        costs[0, 0] = 0
        dist, _ = dijkstra_grid(costs, (0, 0), params)
        ref = reference_dijkstra(costs, (0, 0), params)
        assert np.allclose(np.where(np.isinf(ref), -1, ref), np.where(np.isinf(dist), -1, dist))


def test_plan_is_optimal_and_avoids_walls():
    costs = np.zeros((10, 10), np.uint8)
    costs[0:8, 5] = 254  # wall with a gap at the top rows 8-9
    plan = plan_path(costs, 1.0, 0.0, 0.0, (1.5, 1.5), (8.5, 1.5, 0.0))
    cells = {(int(x), int(y)) for x, y in plan[1:-1, :2]}
    assert not any(costs[y, x] >= 253 for x, y in cells)
    assert max(y for _, y in cells) >= 8  # went through the gap
    dist, _ = dijkstra_grid(costs, (1, 1))
    ref = reference_dijkstra(costs, (1, 1), DijkstraParams())
    assert dist[1, 8] == pytest.approx(ref[1, 8])
    assert plan[0, :2] == pytest.approx([1.5, 1.5])
    assert plan[-1] == pytest.approx([8.5, 1.5, 0.0])
    # Path points are cell centres 1 or sqrt(2) apart: the length is that of the cell path.
    steps = np.hypot(*np.diff(plan[:, :2], axis=0).T)
    assert np.all((np.isclose(steps, 1.0)) | np.isclose(steps, math.sqrt(2)))
    assert path_length(plan) == pytest.approx(steps.sum())


def test_orientations_follow_the_path():
    costs = np.zeros((5, 5), np.uint8)
    plan = plan_path(costs, 1.0, 0.0, 0.0, (0.5, 0.5), (4.5, 0.5, 1.0))
    assert plan[0, 2] == pytest.approx(0.0)
    assert plan[-1, 2] == pytest.approx(1.0)


def test_errors_name_start_goal_and_missing_path():
    costs = np.zeros((10, 10), np.uint8)
    costs[:, 5] = 254
    with pytest.raises(PlanningError, match="no path from start"):
        plan_path(costs, 1.0, 0.0, 0.0, (1.5, 1.5), (8.5, 1.5, 0.0))
    with pytest.raises(PlanningError, match="goal .* obstacle"):
        plan_path(costs, 1.0, 0.0, 0.0, (1.5, 1.5), (5.5, 1.5, 0.0))
    with pytest.raises(PlanningError, match="start .* outside"):
        plan_path(costs, 1.0, 0.0, 0.0, (-1.0, 1.5), (2.5, 1.5, 0.0))


class CountingPlanner:
    """Drives straight at 0.3 m/s and counts plan updates."""

    name = "counting"

    def __init__(self):
        self.resets = 0
        self.plans = []

    def reset(self, plan, footprint):
        self.resets += 1

    def set_plan(self, plan):
        self.plans.append(plan)

    def compute(self, inp):
        from nav_sim.planners.protocol import PlannerOutput

        return PlannerOutput(0.3, 0.0, {"mode": "counting"})


def test_plan_is_made_once_unless_replanning_is_asked_for():
    from nav_sim.scenario import load_scenario
    from nav_sim.simulation import Simulation

    episode = load_scenario("C4").episode(0)
    episode.config.time_limit = 3.0
    once = CountingPlanner()
    Simulation(episode).run(once)
    assert once.resets == 1 and len(once.plans) == 1  # move_base's plan for the goal, handed over at 0.2 s
    import dataclasses

    episode.config = dataclasses.replace(episode.config, replan_period=1.0)
    again = CountingPlanner()
    sim = Simulation(episode)
    sim.run(again)
    assert len(again.plans) == 3  # the goal's plan, then at t = 1 s and 2 s
    # navfn's plan starts at the corner of the robot's cell at 2 s (cell coordinates x resolution)
    robot_x = sim.trace().cycles[9, 1]
    assert again.plans[-1][0, 0] == pytest.approx(np.floor(robot_x / 0.05) * 0.05, abs=1e-9)
