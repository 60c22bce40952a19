"""Behaviour of the hlp_core bindings: module layout, hybrid parameters, the cycle's decision and the SAC callable."""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
import pytest

FOOTPRINT = np.array([[-0.1, -0.1], [-0.1, 0.1], [0.1, 0.1], [0.1, -0.1]])
ROBOT = (0.25, 1.05, 0.0)
STILL = (0.0, 0.0, 0.0)


def hlp_core() -> Any:
    """The compiled module; the calling test fails (never skips) when it cannot be imported."""
    try:
        import hlp_core as module
    except ImportError as error:
        pytest.fail(f"cannot import hlp_core: build hybrid_local_planner/python ({error})", pytrace=False)
    return module


class RecordingSac:
    """A SAC callable that answers a fixed command and keeps the requests."""

    def __init__(self, answer: Any = (0.2, -0.3)) -> None:
        self.answer = answer
        self.requests: list[dict[str, Any]] = []

    def __call__(self, request: dict[str, Any]) -> Any:
        self.requests.append(request)
        if isinstance(self.answer, BaseException):
            raise self.answer
        return self.answer


def row_grid() -> np.ndarray:
    """2 x 2 m at 10 cm (indexed [my, mx]), free."""
    return np.zeros((20, 20), dtype=np.uint8)


def row_plan() -> np.ndarray:
    """Along y = 1.05 from x = 0.25 to 1.95 every 10 cm."""
    xs = 0.25 + 0.1 * np.arange(18)
    return np.stack([xs, np.full_like(xs, 1.05), np.zeros_like(xs)], axis=1)


def make_planner(sac: Any = None, grid: np.ndarray | None = None, **params: Any) -> Any:
    """A hybrid planner with four waypoints 0.3 m apart (x = 0.55, 0.85, 1.15, 1.45) on the row grid."""
    settings = {"num_waypoints": 4, "waypoint_spacing": 0.3}
    settings.update(params)
    planner = hlp_core().hybrid.HybridPlanner(settings, {}, sim_period=0.1, sac=sac)
    planner.set_costmap(row_grid() if grid is None else grid, 0.1, 0.0, 0.0)
    planner.set_footprint(FOOTPRINT)
    planner.set_plan(row_plan())
    return planner


def blocked_grid() -> np.ndarray:
    grid = row_grid()
    grid[10, 10] = 254  # cell (mx 10, my 10): on the path between the second and third waypoints
    return grid


def run_cycles(planner: Any, count: int, start: float = 0.0) -> list[dict[str, Any]]:
    return [planner.compute(ROBOT, STILL, start + 0.1 * (i + 1)) for i in range(count)]


def test_one_module_with_both_cores_and_the_old_name() -> None:
    module = hlp_core()
    import dwa_core
    from hlp_core.hybrid import HybridPlanner

    assert dwa_core.DWAPlanner is module.dwa.DWAPlanner is module.DWAPlanner
    assert HybridPlanner is module.HybridPlanner
    assert dwa_core.default_parameters() == module.dwa.default_parameters()


def test_parameter_table_and_defaults() -> None:
    hybrid = hlp_core().hybrid
    defaults = hybrid.default_parameters()
    assert defaults["num_waypoints"] == 8
    assert defaults["clearance_cost_threshold"] == 253
    assert defaults["unknown_is_blocked"] is False
    assert defaults["filter_window"] == 3
    assert defaults["filter_threshold"] == 1.0
    assert defaults["mode"] == "hybrid"
    assert defaults["sac_goal_rule"] == "visible"
    assert defaults["moving_guard"] is True
    assert defaults["sac_goal_approach_distance"] == 1.0
    assert defaults["sac_goal_max_distance"] == 0.5
    rows = {row["name"]: row for row in hybrid.parameter_table()}
    assert rows["sac_goal_rule"]["choices"] == ["first_free", "first_free_after_blocked", "visible"]
    assert set(rows) == set(defaults)
    assert rows["mode"]["choices"] == ["hybrid", "dwa", "sac"]
    assert rows["mode"]["min"] is None
    assert rows["num_waypoints"]["min"] == 1.0 and rows["num_waypoints"]["max"] == 64.0
    assert all(row["meaning"] and row["group"] for row in rows.values())
    # The documented figure: 8 waypoints on a 6 x 6 m costmap are 0.375 m apart.
    assert hybrid.default_waypoint_spacing(120, 120, 0.05, 8) == pytest.approx(0.375)


def test_bad_parameters_are_named() -> None:
    hybrid = hlp_core().hybrid
    with pytest.raises(ValueError, match="unknown hybrid parameter 'num_waypoint'"):
        hybrid.HybridPlanner({"num_waypoint": 8})
    with pytest.raises(ValueError, match="unknown DWA parameter 'max_vel_xx'"):
        hybrid.HybridPlanner({}, {"max_vel_xx": 1.0})
    with pytest.raises(ValueError, match="'filter_window' must be an integer"):
        hybrid.HybridPlanner({"filter_window": 2.5})
    with pytest.raises(ValueError, match="'unknown_is_blocked' must be a bool"):
        hybrid.HybridPlanner({"unknown_is_blocked": 1})
    with pytest.raises(ValueError, match="'mode' must be one of hybrid, dwa, sac"):
        hybrid.HybridPlanner({"mode": "teb"})
    with pytest.raises(TypeError, match="callable"):
        hybrid.HybridPlanner({}, {}, 0.1, 42)
    planner = hybrid.HybridPlanner({"filter_threshold": 3.0, "num_waypoints": 0})
    assert planner.parameters["filter_threshold"] == 1.0
    assert planner.parameters["num_waypoints"] == 1
    assert any("filter_threshold" in w for w in planner.warnings)
    assert any("num_waypoints" in w for w in planner.warnings)


def test_switches_to_sac_after_three_blocked_cycles_and_back() -> None:
    sac = RecordingSac()
    planner = make_planner(sac, blocked_grid(), sac_goal_rule="first_free")  # the seed's rule
    first, second, third = run_cycles(planner, 3)
    assert [d["driver"] for d in (first, second, third)] == ["dwa", "dwa", "sac"]
    assert third["reason"] == "path_blocked"
    assert third["filter"]["history"] == [True, True, True]
    assert third["command"] == pytest.approx((0.2, 0.0, -0.3))
    assert first["verdict"]["blocked"] is True
    assert first["verdict"]["first_blocked"] == pytest.approx((1.05, 1.05))
    assert first["verdict"]["blocked_distance"] == pytest.approx(0.8)
    assert first["waypoints"].shape == (4, 3)
    assert first["waypoints"][:, 0] == pytest.approx([0.55, 0.85, 1.15, 1.45])
    assert first["verdict"]["path"].shape == (5, 2)
    assert first["sac_goal"]["index"] == 0
    # The request the callable saw.
    request = sac.requests[-1]
    assert request["goal"] == pytest.approx((0.55, 1.05))
    assert request["pose"] == pytest.approx(ROBOT)
    assert request["costmap"].shape == (20, 20) and request["costmap"].dtype == np.uint8
    assert request["costmap"][10, 10] == 254
    assert (request["resolution"], request["origin_x"], request["origin_y"]) == (0.1, 0.0, 0.0)
    assert request["sequence"] == 3
    assert third["sac"]["status"] == "ok"
    assert third["sac"]["inference_time_s"] >= 0.0
    # The obstacle goes: one clear verdict ends the all-blocked window.
    planner.set_costmap(row_grid(), 0.1, 0.0, 0.0)
    after = planner.compute(ROBOT, STILL, 0.4)
    assert after["driver"] == "dwa" and after["reason"] == "path_clear"
    assert after["filter"]["history"] == [True, True, False]


def test_second_goal_rule_aims_beyond_the_obstacle() -> None:
    grid = row_grid()
    grid[10, 7:12] = 254  # covers the second and third waypoints (cells 8 and 11)
    first = make_planner(RecordingSac(), grid, sac_goal_rule="first_free").compute(ROBOT, STILL, 0.1)
    after = make_planner(RecordingSac(), grid, sac_goal_rule="first_free_after_blocked").compute(ROBOT, STILL, 0.1)
    assert first["sac_goal"]["index"] == 0
    assert after["sac_goal"]["index"] == 3
    assert after["sac_goal"]["x"] == pytest.approx(1.45)


def test_visible_goal_rule_through_the_bindings() -> None:
    # A clear row: the farthest waypoint is in sight, and SAC is asked to go there.
    sac = RecordingSac()
    clear = make_planner(sac, row_grid(), mode="sac", sac_goal_rule="visible", sac_goal_max_distance=0.0)
    assert clear.compute(ROBOT, STILL, 0.1)["sac_goal"]["index"] == 3
    assert sac.requests[-1]["goal"] == pytest.approx((1.45, 1.05))
    # At most 0.7 m away: the second waypoint (0.6 m), not the third (0.9 m).
    capped = make_planner(RecordingSac(), row_grid(), sac_goal_rule="visible", sac_goal_max_distance=0.7)
    assert capped.compute(ROBOT, STILL, 0.1)["sac_goal"]["index"] == 1
    # Cells 7-11 block (the first blocked cell 0.5 m along); the waypoints behind it lie in its shadow.
    grid = row_grid()
    grid[10, 7:12] = 254
    near = make_planner(RecordingSac(), grid, sac_goal_rule="visible", sac_goal_approach_distance=1.0)
    far = make_planner(RecordingSac(), grid, sac_goal_rule="visible", sac_goal_approach_distance=0.3)
    assert near.parameters["sac_goal_approach_distance"] == 1.0
    assert near.compute(ROBOT, STILL, 0.1)["sac_goal"]["index"] == 3  # close: beyond the stretch
    assert far.compute(ROBOT, STILL, 0.1)["sac_goal"]["index"] == 0  # still far: the one seen before it


@pytest.mark.parametrize(
    ("answer", "status", "fragment"),
    [
        (RuntimeError("model not loaded"), "failed", "RuntimeError: model not loaded"),
        ((float("nan"), 0.0), "non_finite", "non-finite"),
        ((0.1, 0.2, 0.3), "failed", "must return (linear, angular)"),
        ("fast", "failed", "must return (linear, angular)"),
    ],
)
def test_unusable_answers_fall_back_to_dwa(answer: Any, status: str, fragment: str) -> None:
    planner = make_planner(RecordingSac(answer), blocked_grid())
    decisions = run_cycles(planner, 4)
    last = decisions[-1]
    assert last["sac"]["status"] == status
    assert fragment in last["sac"]["message"]
    assert last["driver"] == "dwa" and last["reason"] == "sac_fallback"
    assert last["fallback"] is True
    assert last["fallback_count"] == 2 and planner.fallback_count == 2
    assert last["command"] == decisions[-1]["dwa"]["command"]
    assert all(math.isfinite(v) for v in last["command"])
    assert [d["sac"]["outage_started"] for d in decisions] == [True, False, False, False]


def test_rejection_and_absence() -> None:
    hybrid = hlp_core().hybrid
    rejected = run_cycles(make_planner(RecordingSac(hybrid.SacRejected("goal off the costmap")), blocked_grid()), 3)
    assert rejected[-1]["sac"]["status"] == "rejected"
    assert "goal off the costmap" in rejected[-1]["sac"]["message"]
    absent = run_cycles(make_planner(None, blocked_grid()), 3)
    assert absent[-1]["sac"]["status"] == "unavailable"
    assert absent[-1]["driver"] == "dwa"
    alone = make_planner(None, mode="sac").compute(ROBOT, STILL, 0.1)
    assert alone["valid"] is False and alone["driver"] == "stop"
    assert alone["command"] == (0.0, 0.0, 0.0)


def test_slow_callable_is_late_and_its_time_is_reported() -> None:
    def slow(request: dict[str, Any]) -> tuple[float, float]:
        time.sleep(0.05)
        return (0.2, 0.0)

    planner = make_planner(slow, blocked_grid(), sac_timeout=0.01)
    last = run_cycles(planner, 3)[-1]
    assert last["sac"]["status"] == "late"
    assert last["sac"]["inference_time_s"] >= 0.05
    assert last["sac"]["latency_s"] >= 0.05
    assert last["driver"] == "dwa"
    # With a timeout the callable meets, the same answer drives.
    planner.set_parameters({"sac_timeout": 5.0})
    on_time = run_cycles(planner, 3, start=1.0)[-1]
    assert on_time["sac"]["status"] == "ok" and on_time["driver"] == "sac"


def test_forced_modes() -> None:
    sac = RecordingSac()
    planner = make_planner(sac, blocked_grid(), mode="dwa")
    decisions = run_cycles(planner, 4)
    assert {d["driver"] for d in decisions} == {"dwa"}
    assert {d["sac"]["status"] for d in decisions} == {"not_asked"}
    assert sac.requests == []
    forced = make_planner(RecordingSac(), mode="sac").compute(ROBOT, STILL, 0.1)
    assert forced["driver"] == "sac" and forced["reason"] == "forced_sac"


def test_same_command_as_the_dwa_binding_in_dwa_mode() -> None:
    module = hlp_core()
    dwa = module.dwa.DWAPlanner({}, sim_period=0.1)
    dwa.set_costmap(row_grid(), 0.1, 0.0, 0.0)
    dwa.set_footprint(FOOTPRINT)
    dwa.set_plan(row_plan())
    expected = dwa.compute(ROBOT, (0.1, 0.0, 0.0))
    assert expected.valid, expected.message
    decision = make_planner(None, mode="dwa").compute(ROBOT, (0.1, 0.0, 0.0), 0.0)
    assert decision["valid"] is True
    assert decision["command"] == expected.cmd
    assert decision["dwa"]["source"] == "dwa"
    assert decision["dwa"]["trajectory"].shape[1] == 3


def test_bad_input_gives_zero_and_the_reason() -> None:
    planner = make_planner(RecordingSac())
    decision = planner.compute((float("nan"), 1.0, 0.0), STILL, 0.1)
    assert decision["valid"] is False
    assert decision["reason"] == "bad_input"
    assert decision["command"] == (0.0, 0.0, 0.0)
    assert "pose is not finite" in decision["message"]
    planner.set_plan(np.empty((0, 3)))
    assert planner.compute(ROBOT, STILL, 0.2)["message"] == "the global plan is empty"
    planner.set_plan(np.array([[5.0, 5.0, 0.0], [6.0, 5.0, 0.0]]))
    off = planner.compute(ROBOT, STILL, 0.3)
    assert off["reason"] == "no_waypoints"
    assert off["valid"] is False  # our DWA cannot follow a plan off the costmap either
    assert "off the local costmap" in off["waypoints_message"]
    with pytest.raises(ValueError, match="uint8"):
        planner.set_costmap(np.zeros((4, 4)), 0.1, 0.0, 0.0)
    with pytest.raises(ValueError, match="plan"):
        planner.set_plan(np.zeros((3, 2)))


def test_unknown_cells_follow_the_parameter() -> None:
    unknown = np.full((20, 20), 255, dtype=np.uint8)
    # By default the path counts as clear, so DWA is asked to drive; on a map of unknown cells it cannot: zero.
    clear = run_cycles(make_planner(RecordingSac(), unknown), 3)[-1]
    assert clear["verdict"]["blocked"] is False
    assert clear["valid"] is False and clear["driver"] == "stop" and clear["reason"] == "no_command"
    assert "DWA has no command" in clear["message"]
    strict = run_cycles(make_planner(RecordingSac(), unknown, unknown_is_blocked=True), 3)[-1]
    assert strict["verdict"]["blocked"] is True
    assert strict["sac_goal"]["all_blocked"] is True
    assert strict["driver"] == "sac"


def arc_cells(grid: np.ndarray, cx: float, cy: float = 3.0) -> None:
    """Mark the robot-facing (west) arc of a 0.25 m disc on a 5 cm grid, as the laser marks a person."""
    for a in np.linspace(-1.2, 1.2, 25):
        grid[int((cy + 0.25 * math.sin(a)) / 0.05), int((cx - 0.25 * math.cos(a)) / 0.05)] = 254


@pytest.mark.parametrize("guard", [True, False])
def test_moving_guard_stops_or_backs_away_from_a_person_walking_at_the_robot(guard: bool) -> None:
    planner = hlp_core().hybrid.HybridPlanner({"mode": "dwa", "moving_guard": guard}, {}, sim_period=0.2)
    planner.set_footprint(FOOTPRINT)
    xs = np.arange(1.0, 5.0, 0.05)
    planner.set_plan(np.stack([xs, np.full_like(xs, 3.0), np.zeros_like(xs)], axis=1))
    grid = np.zeros((120, 120), dtype=np.uint8)
    decisions = []
    for t, person in ((0.0, None), (0.2, None), (0.4, 2.0), (0.6, 1.7)):
        if person is not None:
            arc_cells(grid, person)
        planner.set_costmap(grid.copy(), 0.05, 0.0, 0.0)
        decisions.append(planner.compute((1.0, 3.0, 0.0), (0.3, 0.0, 0.0), t))
    last = decisions[-1]
    assert decisions[2]["moving_guard"]["moving_cells"] == 0  # seen moving in one cycle only
    if guard:
        assert last["driver"] == "moving_guard" and last["reason"] == "moving_obstacle"
        assert last["moving_guard"]["checked"] and last["moving_guard"]["replaced"]
        assert last["moving_guard"]["moving_cells"] > 0 and last["moving_guard"]["gap"] < 1.0
        assert last["command"][0] <= 0.0 and last["command"][2] == 0.0
        assert "moving obstacle" in last["message"]
    else:
        assert last["driver"] == "dwa" and not last["moving_guard"]["checked"]
        assert last["moving_guard"]["gap"] is None
