"""navfn-like planning: weights, potential, gradient path, plan conventions."""

from __future__ import annotations

import numpy as np
import pytest

from nav_sim.global_planner import PlanningError, path_length, plan_path
from nav_sim.navfn import NEUTRAL, POT_HIGH, navfn_plan, navfn_weights, potential


def test_weights_translate_costs_as_navfn_does():
    costs = np.array([[0, 100, 252], [253, 254, 255]], dtype=np.uint8)
    w = navfn_weights(np.pad(costs, 1), allow_unknown=True)[1:-1, 1:-1]
    assert w.tolist() == [[50, 130, 251], [254, 254, 253]]
    assert navfn_weights(np.pad(costs, 1), allow_unknown=False)[2, 3] == 254
    assert navfn_weights(np.zeros((5, 5), np.uint8))[0].tolist() == [254] * 5  # the border is blocked


def test_potential_grows_about_one_weight_per_cell_and_faster_diagonally_than_manhattan():
    pot = potential(navfn_weights(np.zeros((40, 40), np.uint8)), (5, 5))
    assert pot[5, 5] == 0.0
    assert pot[5, 15] == pytest.approx(10 * NEUTRAL, rel=0.05)
    diagonal = pot[15, 15]
    assert 10 * np.sqrt(2) * NEUTRAL * 0.95 < diagonal < 20 * NEUTRAL * 0.8  # Euclidean-like, not Manhattan
    walled = np.zeros((40, 40), np.uint8)
    walled[:, 20] = 254
    assert potential(navfn_weights(walled), (5, 5))[5, 30] == POT_HIGH  # beyond a full wall: unreached


def test_plan_follows_navfn_conventions_and_is_nearly_straight_in_open_space():
    costs = np.zeros((60, 100), np.uint8)
    plan = navfn_plan(costs, 0.05, 0.0, 0.0, (0.52, 0.51), (4.0, 2.51, 0.3))
    assert plan[0, :2] == pytest.approx([0.50, 0.50])  # the robot's cell in cell coordinates (its corner)
    assert plan[-1].tolist() == pytest.approx([4.0, 2.51, 0.3])  # the exact goal last
    steps = np.hypot(*np.diff(plan[:-1, :2], axis=0).T)
    assert np.median(steps) == pytest.approx(0.025, abs=0.003)  # half a cell per step
    straight = np.hypot(4.0 - 0.52, 2.51 - 0.51)
    dijkstra = plan_path(costs, 0.05, 0.0, 0.0, (0.52, 0.51), (4.0, 2.51, 0.3))
    assert path_length(plan) < 1.03 * straight < path_length(dijkstra)


def test_plan_keeps_out_of_inscribed_cells_and_fails_without_a_way():
    costs = np.zeros((60, 100), np.uint8)
    costs[0:45, 48:52] = 254
    costs[0:48, 45:55] = np.maximum(costs[0:48, 45:55], 253)
    plan = navfn_plan(costs, 0.05, 0.0, 0.0, (1.0, 0.5), (4.0, 0.5, 0.0))
    cells = np.floor(plan[1:-1, :2] / 0.05 + 1e-9).astype(int)
    assert costs[cells[:, 1], cells[:, 0]].max() < 254
    assert plan[:, 1].max() > 2.3  # over the wall's end
    costs[:, 48:52] = 254
    with pytest.raises(PlanningError, match="no path"):
        navfn_plan(costs, 0.05, 0.0, 0.0, (1.0, 0.5), (4.0, 0.5, 0.0))
