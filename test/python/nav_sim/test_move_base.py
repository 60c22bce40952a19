"""move_base's executive: cycle order, replanning, patience, recoveries, abort; the harness loop."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nav_sim.loop_timing import LoopTiming
from nav_sim.move_base import (
    CLEARING,
    CONTROLLING,
    PLANNING,
    ControllerOnly,
    MoveBase,
    MoveBaseParams,
    RotateRecovery,
    footprint_blocked,
)

PLAN = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])


class FakeHost:
    """Records what the executive does; the controller's answers are scripted by time."""

    def __init__(self, valid=lambda t: True, plan_ok=lambda t: True) -> None:
        self.time = 0.0
        self.pose = (0.0, 0.0, 0.0)
        self.valid = valid
        self.plan_ok = plan_ok
        self.log: list[tuple[float, str]] = []
        self.published: list[tuple[float, float, float]] = []
        self.resets: list[float] = []

    def robot_pose(self):
        return self.pose

    def make_global_plan(self):
        self.log.append((self.time, "make_plan"))
        return PLAN if self.plan_ok(self.time) else None

    def initial_plan(self):
        self.log.append((self.time, "initial_plan"))
        return PLAN

    def hand_plan(self, plan):
        self.log.append((self.time, "set_plan"))

    def control(self):
        self.log.append((self.time, "control"))
        return 0.3, 0.1, self.valid(self.time)

    def publish(self, v, w):
        self.published.append((self.time, v, w))

    def reset_costmaps(self, d):
        self.resets.append(d)

    def footprint_blocked(self, x, y, yaw):
        return False


def run_cycles(mb, host, seconds, period=0.2):
    for k in range(round(seconds / period)):
        host.time = round(k * period, 6)
        if k == 0:
            mb.goal_received()
        mb.cycle()
        while mb.behaviour is not None:  # a rotate recovery: pretend it turned at once
            mb.behaviour = None
        if mb.aborted:
            break


def test_the_first_plan_reaches_the_controller_one_cycle_after_the_goal():
    host = FakeHost()
    mb = MoveBase(MoveBaseParams(), host)
    run_cycles(mb, host, 0.6)
    assert host.log[:4] == [(0.0, "make_plan"), (0.2, "set_plan"), (0.2, "control"), (0.4, "control")]
    assert host.published[0] == (0.0, 0.0, 0.0)  # move_base stops the robot on a new goal
    assert host.published[1] == (0.2, 0.3, 0.1)
    assert mb.state == CONTROLLING
    assert [e for e in host.log if e[1] == "make_plan"] == [(0.0, "make_plan")]  # planner_frequency 0: once


def test_a_failed_control_cycle_stops_replans_and_controls_again_next_cycle():
    host = FakeHost(valid=lambda t: abs(t - 0.6) > 1e-9)
    mb = MoveBase(MoveBaseParams(), host)
    run_cycles(mb, host, 1.2)
    assert (0.6, "make_plan") in host.log and (0.8, "set_plan") in host.log
    assert (0.6, 0.0, 0.0) in host.published
    assert host.log.index((0.8, "set_plan")) < host.log.index((0.8, "control"))
    assert mb.recoveries == 0 and not mb.aborted


def test_controller_patience_then_every_recovery_then_abort():
    host = FakeHost(valid=lambda t: t < 1.0)
    params = MoveBaseParams(controller_patience=2.0)
    mb = MoveBase(params, host)
    names = []
    for k in range(200):
        host.time = round(k * 0.2, 6)
        if k == 0:
            mb.goal_received()
        mb.cycle()
        if mb.behaviour is not None:
            names.append("rotate")
            mb.behaviour = None
        if mb.aborted:
            break
    # Patience runs from the last valid command (t = 0.8): still replanning at 2.8, recovering after.
    assert any(what == "controller failed: replan" and t == pytest.approx(2.8) for t, what in mb.events)
    recoveries = [what for _t, what in mb.events if what in ("conservative_reset", "rotate_recovery", "aggressive_reset")]
    assert recoveries == ["conservative_reset", "rotate_recovery", "aggressive_reset", "rotate_recovery"]
    assert host.resets == [3.0, pytest.approx(4 * 0.46)]
    assert names == ["rotate", "rotate"]
    assert "a valid control could not be found" in mb.aborted
    assert host.published[-1][1:] == (0.0, 0.0)


def test_without_recovery_behaviours_patience_aborts_at_once():
    host = FakeHost(valid=lambda t: False)
    mb = MoveBase(MoveBaseParams(controller_patience=1.0, recovery_behavior_enabled=False), host)
    run_cycles(mb, host, 5.0)
    assert mb.aborted and mb.recoveries == 0
    assert max(t for t, _ in host.log) < 2.0


def test_no_rotation_when_clearing_rotation_is_not_allowed():
    mb = MoveBase(MoveBaseParams(clearing_rotation_allowed=False), FakeHost())
    assert mb._behaviour_names == ["conservative_reset", "aggressive_reset"]


def test_oscillation_timeout_starts_the_recoveries_when_the_robot_does_not_move():
    host = FakeHost()
    mb = MoveBase(MoveBaseParams(oscillation_timeout=1.0), host)
    run_cycles(mb, host, 2.0)
    assert any(what == "oscillation" for _t, what in mb.events)
    assert host.resets == [3.0]
    host2 = FakeHost()
    mb2 = MoveBase(MoveBaseParams(oscillation_timeout=0.0), host2)  # the default: never
    run_cycles(mb2, host2, 5.0)
    assert not any(what == "oscillation" for _t, what in mb2.events)


def test_planner_patience_and_planning_retries():
    host = FakeHost(plan_ok=lambda t: False)
    mb = MoveBase(MoveBaseParams(planner_patience=1.0, recovery_behavior_enabled=False), host)
    run_cycles(mb, host, 5.0)
    assert "a valid plan could not be found" in mb.aborted
    plans = [t for t, what in host.log if what == "make_plan"]
    assert plans[-1] == pytest.approx(1.2)  # the first attempt after the patience ran out
    host2 = FakeHost(plan_ok=lambda t: False)
    mb2 = MoveBase(MoveBaseParams(planner_patience=100.0, max_planning_retries=2, recovery_behavior_enabled=False), host2)
    run_cycles(mb2, host2, 5.0)
    assert len([1 for _t, what in host2.log if what == "make_plan"]) == 3 and mb2.aborted


def test_planner_frequency_replans_while_controlling():
    host = FakeHost()
    mb = MoveBase(MoveBaseParams(planner_frequency=1.0), host)
    run_cycles(mb, host, 3.0)
    plans = [t for t, what in host.log if what == "make_plan"]
    assert plans == pytest.approx([0.0, 1.0, 2.0])
    assert mb.state == CONTROLLING


def test_states_are_move_base_names():
    assert (PLANNING, CONTROLLING, CLEARING) == ("PLANNING", "CONTROLLING", "CLEARING")
    with pytest.raises(ValueError, match="executive"):
        MoveBaseParams(executive="nav2")
    with pytest.raises(ValueError, match="controller_patience"):
        MoveBaseParams(controller_patience=-1.0)
    with pytest.raises(ValueError, match="max_planning_retries"):
        MoveBaseParams(max_planning_retries=-2)


def test_controller_only_loop_never_replans_and_stops_on_failure():
    host = FakeHost(valid=lambda t: t > 0.5)
    loop = ControllerOnly(MoveBaseParams(executive="controller"), host)
    run_cycles(loop, host, 1.0)
    assert [what for _t, what in host.log[:3]] == ["initial_plan", "set_plan", "control"]
    assert not [1 for _t, what in host.log if what == "make_plan"]
    assert host.published[0] == (0.0, 0.0, 0.0) and host.published[-1] == (0.8, 0.3, 0.1)


def test_rotate_recovery_turns_once_and_stops_before_a_collision():
    params = MoveBaseParams()
    rot = RotateRecovery(params, 0.3)
    yaw, dt, turned = 0.3, 0.05, 0.0
    for _ in range(400):
        w = rot.command(0.0, 0.0, yaw, lambda x, y, th: False)
        if rot.done:
            break
        assert params.rotate_min_in_place_vel_theta <= w <= params.rotate_max_vel_theta
        yaw += w * dt
        turned += w * dt
    assert rot.done and not rot.message
    assert turned == pytest.approx(2 * math.pi, abs=params.rotate_yaw_goal_tolerance + 0.06)
    blocked = RotateRecovery(params, 0.0)
    assert blocked.command(0.0, 0.0, 0.0, lambda x, y, th: th > 1.0) == 0.0
    assert blocked.done and "collision" in blocked.message


def test_footprint_blocked_checks_the_outline_against_lethal_and_unknown_cells():
    costs = np.zeros((40, 40), dtype=np.uint8)
    square = np.array([[0.5, 0.5], [1.0, 0.5], [1.0, 1.0], [0.5, 1.0]])
    assert not footprint_blocked(costs, 0.05, (0.0, 0.0), square)
    costs[15, 20] = 254  # on the outline's right edge (x = 1.0 -> mx 20)
    assert footprint_blocked(costs, 0.05, (0.0, 0.0), square)
    costs[15, 20] = 253  # inscribed cells do not stop a rotation
    assert not footprint_blocked(costs, 0.05, (0.0, 0.0), square)
    costs[10, 15] = 255
    assert footprint_blocked(costs, 0.05, (0.0, 0.0), square)
    assert footprint_blocked(np.zeros((10, 10), dtype=np.uint8), 0.05, (0.0, 0.0), square)  # off the grid


def _scripted_planner(fail_at: float):
    """Pure pursuit that reports an invalid command in the cycle at ``fail_at``."""
    from nav_sim.planners import make_planner

    inner = make_planner("pure_pursuit")

    class Scripted:
        name = "scripted"

        def __init__(self) -> None:
            self.plans = 0

        def reset(self, plan, footprint):
            inner.reset(plan, footprint)

        def set_plan(self, plan):
            self.plans += 1
            inner.set_plan(plan)

        def compute(self, inp):
            out = inner.compute(inp)
            if abs(inp.time - fail_at) < 1e-6:
                out.info["valid"] = False
            return out

    return Scripted()


def test_in_the_simulation_move_base_controls_from_the_second_cycle_and_replans_after_a_failure():
    from nav_sim.scenario import load_scenario
    from nav_sim.simulation import Simulation

    episode = load_scenario("C4").episode(0)
    episode.config.time_limit = 3.0
    episode.timing = LoopTiming.ideal()  # cycles on the 0.2 s marks
    planner = _scripted_planner(fail_at=1.0)
    result = Simulation(episode).run(planner)
    cycles = result.trace.cycles
    assert cycles[0, 0] == pytest.approx(0.2)  # the goal's cycle only plans
    assert (1.0, "controller failed: replan") in [(round(t, 6), what) for t, what in result.trace.events]
    assert planner.plans == 2  # the first plan, and the one made after the failure
    failed = cycles[np.isclose(cycles[:, 0], 1.0)]
    assert failed[0, 6] == 0.0 and failed[0, 7] == 0.0  # the failed cycle commands zero


def test_in_the_simulation_the_harness_loop_controls_from_the_goal_and_never_replans():
    import dataclasses

    from nav_sim.scenario import load_scenario
    from nav_sim.simulation import Simulation

    episode = load_scenario("C4").episode(0)
    episode.config.time_limit = 3.0
    episode.move_base = dataclasses.replace(episode.move_base, executive="controller")
    episode.timing = LoopTiming.ideal()
    planner = _scripted_planner(fail_at=1.0)
    result = Simulation(episode).run(planner)
    assert result.trace.cycles[0, 0] == 0.0
    assert planner.plans == 1
    assert not any("failed" in what for _t, what in result.trace.events)


def test_an_aborted_goal_ends_the_run_as_aborted():
    import dataclasses

    from nav_sim.planners.protocol import CallablePlanner
    from nav_sim.scenario import load_scenario
    from nav_sim.simulation import Simulation

    episode = load_scenario("C4").episode(0)
    episode.move_base = dataclasses.replace(episode.move_base, controller_patience=0.5, recovery_behavior_enabled=False)
    episode.timing = LoopTiming.ideal()
    result = Simulation(episode).run(CallablePlanner(lambda inp: (0.0, 0.0, {"valid": False}), "never"))
    assert result.outcome == "aborted" and "valid control" in result.message
    assert result.time == pytest.approx(0.8)  # invalid from 0.2 s, patience out at 0.6 s, abort next cycle
