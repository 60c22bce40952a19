"""The moving-obstacle guard prototype (nav_sim.planners.moving_guard)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hlp_common.costmap import Costmap
from hlp_common.costs import LETHAL_OBSTACLE
from nav_sim.planners.moving_guard import (
    MovingGuardParams,
    MovingGuardPlanner,
    _Frame,
    braking_poses,
    moving_cells,
    polygon_distance,
    split_guard_params,
)
from nav_sim.planners.protocol import PlannerInput, PlannerOutput
from nav_sim.robot import JACKAL_FOOTPRINT

RES = 0.05


def grid(cells: list[tuple[float, float]], origin: tuple[float, float] = (0.0, 0.0), size: int = 120) -> Costmap:
    """A free costmap with lethal cells at the given world points."""
    costs = np.zeros((size, size), dtype=np.uint8)
    for x, y in cells:
        costs[int((y - origin[1]) / RES), int((x - origin[0]) / RES)] = LETHAL_OBSTACLE
    return Costmap(costs, RES, origin[0], origin[1])


def disc(cx: float, cy: float, r: float = 0.25) -> list[tuple[float, float]]:
    """The robot-facing (west) arc of a disc, as the laser marks it."""
    return [(cx - r * math.cos(a), cy + r * math.sin(a)) for a in np.linspace(-1.2, 1.2, 25)]


class Straight:
    """A planner that always drives straight at ``v``."""

    name = "straight"

    def __init__(self, v: float = 0.5) -> None:
        self.v = v

    def reset(self, plan: np.ndarray, footprint: np.ndarray) -> None:
        pass

    def set_plan(self, plan: np.ndarray) -> None:
        pass

    def compute(self, inp: PlannerInput) -> PlannerOutput:
        return PlannerOutput(self.v, 0.0, {"mode": "straight"})


def cycle(planner: MovingGuardPlanner, costmap: Costmap, t: float, x: float = 1.0, v: float = 0.5) -> PlannerOutput:
    inp = PlannerInput(costmap, (x, 3.0, 0.0), (v, 0.0), np.zeros((0, 3)), (5.0, 3.0, 0.0), t, JACKAL_FOOTPRINT)
    return planner.compute(inp)


def test_a_person_walking_at_the_robot_is_moving_and_a_wall_with_noise_is_not() -> None:
    params = MovingGuardParams()
    wall_before = [(2.5, 1.0 + 0.05 * k) for k in range(40)]
    wall_now = [(2.55 if k % 7 == 0 else 2.5, 1.0 + 0.05 * k) for k in range(40)]  # one cell of noise
    before = _Frame(0.0, grid(wall_before + disc(3.2, 3.0)), (1.0, 3.0, 0.0))
    now = _Frame(0.4, grid(wall_now + disc(3.2, 3.0) + disc(2.6, 3.0)), (1.2, 3.0, 0.0))
    points = moving_cells(now, before, params)
    assert len(points) > 5
    assert np.all(np.abs(points[:, 1] - 3.0) < 0.3)  # only the person's new arc
    assert np.all(points[:, 0] < 2.7)


def test_cells_beyond_the_earlier_sensing_range_are_not_moving() -> None:
    params = MovingGuardParams(sensing_range=2.0)
    before = _Frame(0.0, grid([]), (0.2, 3.0, 0.0))
    now = _Frame(0.4, grid(disc(2.6, 3.0)), (0.4, 3.0, 0.0))
    assert len(moving_cells(now, before, params)) == 0
    near = _Frame(0.4, grid(disc(1.8, 3.0)), (0.4, 3.0, 0.0))
    assert len(moving_cells(near, before, params)) > 0


def test_polygon_distance() -> None:
    square = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])
    d = polygon_distance(np.array([[0.0, 0.0], [3.0, 0.0], [2.0, 2.0]]), square)
    assert d == pytest.approx([0.0, 2.0, math.sqrt(2.0)])


def test_braking_poses_hold_then_stop() -> None:
    poses = braking_poses((0.0, 0.0, 0.0), 0.5, 0.0, hold=0.2, decel=2.5)
    t_end, end = poses[-1]
    assert t_end == pytest.approx(0.4)
    assert end[0] == pytest.approx(0.5 * 0.2 + 0.5 * 0.5 * 0.2, abs=1e-3)


SINGLE = MovingGuardParams(confirm=False, back_off=False, anticipation=0.1)
"""One cycle's moving cells count, no backing away, a short anticipation."""


def test_guard_stops_for_an_approaching_person_and_not_for_a_standing_one() -> None:
    guard = MovingGuardPlanner(Straight(), SINGLE)
    guard.reset(np.zeros((0, 3)), JACKAL_FOOTPRINT)
    out = cycle(guard, grid(disc(3.0, 3.0)), 0.0)
    assert out.v == 0.5  # no earlier frame yet
    out = cycle(guard, grid(disc(3.0, 3.0)), 0.2)
    assert out.v == 0.5 and out.info["moving_cells"] == 0  # it stands
    out = cycle(guard, grid(disc(3.0, 3.0) + disc(2.3, 3.0)), 0.4)
    assert out.v == 0.0 and out.info["mode"] == "moving_guard" and out.info["base_mode"] == "straight"


def test_guard_lets_the_robot_drive_when_the_moving_cells_are_far() -> None:
    guard = MovingGuardPlanner(Straight(), SINGLE)
    guard.reset(np.zeros((0, 3)), JACKAL_FOOTPRINT)
    cycle(guard, grid([]), 0.0)
    out = cycle(guard, grid(disc(2.4, 4.6)), 0.4)  # 1.2 m beside the path
    assert out.info["moving_cells"] > 0
    assert out.v == 0.5


def test_back_off_when_even_a_stop_is_within_reach() -> None:
    guard = MovingGuardPlanner(Straight(), MovingGuardParams(confirm=False, back_off=True, back_speed=0.3))
    guard.reset(np.zeros((0, 3)), JACKAL_FOOTPRINT)
    cycle(guard, grid([]), 0.0)
    out = cycle(guard, grid(disc(1.9, 3.0)), 0.4)
    assert out.v == -0.3 and out.info["mode"] == "moving_guard_back"
    # A wall right behind the robot: no backing away, a stop.
    guard.reset(np.zeros((0, 3)), JACKAL_FOOTPRINT)
    wall = [(0.6, 2.5 + 0.05 * k) for k in range(20)]
    cycle(guard, grid(wall), 0.0)
    out = cycle(guard, grid(wall + disc(1.9, 3.0)), 0.4)
    assert out.v == 0.0 and out.info["mode"] == "moving_guard"


def test_confirm_needs_moving_cells_in_two_cycles_running() -> None:
    guard = MovingGuardPlanner(Straight(), MovingGuardParams(back_off=False))
    guard.reset(np.zeros((0, 3)), JACKAL_FOOTPRINT)
    cycle(guard, grid([]), 0.0)
    cycle(guard, grid([]), 0.2)
    out = cycle(guard, grid(disc(2.6, 3.0)), 0.4)  # new cells for the first time: not yet moving
    assert out.v == 0.5 and out.info["moving_cells"] == 0
    out = cycle(guard, grid(disc(2.6, 3.0) + disc(2.3, 3.0)), 0.6)  # they moved on towards the robot
    assert out.info["moving_cells"] > 0 and out.v == 0.0
    # Cells that appear and then stand (a wall face seen behind a corner) do not count when they
    # first appear, and no longer once the earlier costmap holds them too.
    guard.reset(np.zeros((0, 3)), JACKAL_FOOTPRINT)
    cycle(guard, grid([]), 0.0)
    cycle(guard, grid([]), 0.2)
    wall = [(2.2, 2.5 + 0.05 * k) for k in range(20)]
    assert cycle(guard, grid(wall), 0.4).info["moving_cells"] == 0
    cycle(guard, grid(wall), 0.6)
    for t in (0.8, 1.0):
        out = cycle(guard, grid(wall), t)
        assert out.v == 0.5 and out.info["moving_cells"] == 0


def test_disabled_guard_passes_commands_through() -> None:
    guard = MovingGuardPlanner(Straight(), MovingGuardParams(enabled=False, confirm=False))
    guard.reset(np.zeros((0, 3)), JACKAL_FOOTPRINT)
    cycle(guard, grid([]), 0.0)
    assert cycle(guard, grid(disc(1.9, 3.0)), 0.4).v == 0.5


def test_guard_parameters_are_checked() -> None:
    guard, rest = split_guard_params({"mg_obstacle_speed": 1.2, "sim_time": 1.7})
    assert guard.obstacle_speed == 1.2 and rest == {"sim_time": 1.7}
    with pytest.raises(ValueError, match="mg_speed"):
        split_guard_params({"mg_speed": 1.0})
    with pytest.raises(ValueError, match="mg_history"):
        MovingGuardParams(history=-1.0)
    with pytest.raises(ValueError, match="mg_back_off"):
        MovingGuardParams(back_off=1)  # type: ignore[arg-type]


def test_advance_drops_cells_that_stay_where_they_appeared() -> None:
    params = MovingGuardParams(back_off=False, advance=True)
    wall = [(2.2, 2.5 + 0.05 * k) for k in range(20)]
    for cells, moving in ((wall, False), (disc(2.3, 3.0), True)):
        guard = MovingGuardPlanner(Straight(), params)
        guard.reset(np.zeros((0, 3)), JACKAL_FOOTPRINT)
        cycle(guard, grid([]), 0.0)
        cycle(guard, grid([]), 0.2)
        cycle(guard, grid(disc(2.6, 3.0) if moving else wall), 0.4)
        out = cycle(guard, grid(cells + disc(2.6, 3.0) if moving else cells), 0.6)
        assert (out.info["moving_cells"] > 0) == moving
        assert (out.v == 0.0) == moving


def test_the_core_guard_is_recorded_under_the_prototype_mode_names() -> None:
    from nav_sim.planners.hybrid_adapter import cycle_mode

    guard = {"backed_off": False}
    assert cycle_mode({"driver": "moving_guard", "moving_guard": guard, "dwa": {"source": "dwa"}}) == "moving_guard"
    guard["backed_off"] = True
    assert cycle_mode({"driver": "moving_guard", "moving_guard": guard, "dwa": {"source": "dwa"}}) == "moving_guard_back"
    assert cycle_mode({"driver": "dwa", "moving_guard": guard, "dwa": {"source": "stop_rotate"}}) == "stop_rotate"
