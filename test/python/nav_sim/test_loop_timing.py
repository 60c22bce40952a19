"""The ROS loop's timing in the simulated loop: phases, scan and command delays, presets."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from nav_sim.loop_timing import RANDOM, LoopTiming, resolve
from nav_sim.planners.protocol import CallablePlanner, PlannerOutput
from nav_sim.scenario import ScenarioFormatError, load_scenario
from nav_sim.simulation import Simulation


def test_resolve_gives_steps_and_draws_random_phases_from_the_seed():
    r = resolve(LoopTiming(), 50.0, 5.0, seed=0)
    assert (r.control_every, r.control_phase, r.costmap_every, r.scan_delay, r.command_delay) == (10, 9, 10, 1, 0)
    phases = {resolve(LoopTiming(), 50.0, 5.0, seed=s).costmap_phase for s in range(40)}
    assert phases <= set(range(10)) and len(phases) >= 6  # spread over the period
    assert resolve(LoopTiming(), 50.0, 5.0, 3) == resolve(LoopTiming(), 50.0, 5.0, 3)
    ideal = resolve(LoopTiming.ideal(), 50.0, 5.0, 3)
    assert (ideal.control_phase, ideal.costmap_phase, ideal.scan_delay, ideal.command_delay) == (0, 0, 0, 0)


def test_bad_timing_is_a_clear_error():
    with pytest.raises(ValueError, match="control_phase"):
        LoopTiming(control_phase="sometimes")
    with pytest.raises(ValueError, match="command_delay"):
        LoopTiming(command_delay=-0.02)
    with pytest.raises(ValueError, match="costmap_update_frequency"):
        LoopTiming(costmap_update_frequency=0.0)
    with pytest.raises(ValueError, match="less than one period"):
        resolve(LoopTiming(control_phase=0.2), 50.0, 5.0, 0)
    with pytest.raises(ValueError, match="costmap update rate 7"):
        resolve(LoopTiming(costmap_update_frequency=7.0), 50.0, 5.0, 0)
    with pytest.raises(ValueError, match="ROS path"):
        LoopTiming.of_ros_path("gazebo")


def test_presets_of_the_ros_paths():
    assert LoopTiming.of_ros_path("move_base") == LoopTiming()
    h = LoopTiming.of_ros_path("harness")
    assert h.control_phase == RANDOM and h.costmap_phase == 0.0 and h.scan_delay == 0.0 and h.start_delay == 0.6
    # HybridPlannerROS (sac, hybrid) commands from its first cycle; DWAPlannerROS about 0.6 s late
    assert LoopTiming.of_ros_path("harness", planner="hybrid").start_delay == 0.0
    assert LoopTiming.of_ros_path("harness", planner="sac") == LoopTiming.of_ros_path("harness", planner="hybrid")
    assert LoopTiming.of_ros_path("harness", planner="dwa") == h


class Recorder:
    """Drives forward; records each cycle's time and the costmap it was given."""

    def __init__(self) -> None:
        self.cycles: list[tuple[float, float, float]] = []

    def __call__(self, inp):
        self.cycles.append((inp.time, inp.costmap.origin_x, float(inp.costmap.costs.sum())))
        return PlannerOutput(0.5, 0.0, {})


def _run(timing: LoopTiming, executive: str = "move_base", time_limit: float = 1.5):
    episode = load_scenario("C4").episode(0)
    episode.config.time_limit = time_limit
    episode.timing = timing
    episode.move_base = dataclasses.replace(episode.move_base, executive=executive)
    rec = Recorder()
    sim = Simulation(episode)
    result = sim.run(CallablePlanner(rec, "recorder"))
    return result, rec, sim


def test_move_base_cycles_at_the_goal_then_at_the_control_phase():
    result, rec, _ = _run(LoopTiming(control_phase=0.18, costmap_phase=0.0))
    times = [round(t, 6) for t, _x, _c in rec.cycles]
    assert times[:3] == [0.18, 0.38, 0.58]  # the goal's cycle at 0 only plans
    assert np.allclose(np.diff(result.trace.cycles[:, 0]), 0.2)


def test_harness_loop_cycles_only_at_its_phase():
    _, rec, _ = _run(LoopTiming(control_phase=0.06, costmap_phase=0.0), executive="controller")
    assert [round(t, 6) for t, _x, _c in rec.cycles[:3]] == [0.06, 0.26, 0.46]


def test_start_delay_holds_the_first_cycles_back():
    _, rec, _ = _run(LoopTiming(control_phase=0.04, costmap_phase=0.0, start_delay=0.6), executive="controller")
    assert [round(t, 6) for t, _x, _c in rec.cycles[:2]] == [0.64, 0.84]
    with pytest.raises(ValueError, match="start_delay"):
        LoopTiming(start_delay=float("nan"))


def test_the_controller_sees_the_costmap_of_the_last_update_not_a_fresher_one():
    class Spy(Simulation):
        def __init__(self, episode):
            self.updates: list[float] = []
            super().__init__(episode)

        def update_costmap(self, *args, **kwargs):
            self.updates.append(round(self.time, 6))
            return super().update_costmap(*args, **kwargs)

    episode = load_scenario("C4").episode(0)
    episode.config.time_limit = 1.5
    episode.timing = LoopTiming(control_phase=0.0, costmap_phase=0.1, scan_delay=0.0)
    rec = Recorder()
    sim = Spy(episode)
    sim.run(CallablePlanner(rec, "recorder"))
    assert sim.updates[:4] == [0.0, 0.1, 0.3, 0.5]  # once at the goal, then on its own phase
    for t, _x, _c in rec.cycles:
        assert max(u for u in sim.updates if u <= t + 1e-9) == pytest.approx(t - 0.1)


def test_scan_delay_makes_an_update_use_the_previous_scan():
    # an update in a scan's own step: with a one-step delay it uses the scan before
    timing = LoopTiming(control_phase=0.0, costmap_phase=0.0, scan_delay=0.02)
    episode = load_scenario("C4").episode(0)
    episode.timing = timing
    sim = Simulation(episode)
    sim.take_scan()
    first = sim.scan
    for _ in range(5):
        sim.step_physics()
    sim.take_scan()
    scan, _pose = sim.costmap_scan()
    assert scan is first
    sim.step_physics()
    assert sim.costmap_scan()[0] is sim.scan


def test_command_delay_shifts_when_a_command_acts():
    def first_motion(timing):
        result, _, _ = _run(timing, time_limit=1.0)
        states = result.trace.states
        return float(states[np.argmax(states[:, 4] > 0), 0])

    now = first_motion(LoopTiming(control_phase=0.0, costmap_phase=0.0, command_delay=0.0))
    later = first_motion(LoopTiming(control_phase=0.0, costmap_phase=0.0, command_delay=0.06))
    assert now == pytest.approx(0.22) and later == pytest.approx(now + 0.06)


def test_ideal_timing_is_the_lockstep_loop():
    result, rec, _ = _run(LoopTiming.ideal())
    assert [round(t, 6) for t, _x, _c in rec.cycles[:2]] == [0.2, 0.4]
    assert result.trace.cycles[0, 0] == pytest.approx(0.2)


def test_scenarios_state_their_timing_and_reject_unknown_keys(tmp_path):
    import yaml

    base = yaml.safe_load(load_scenario("C4").path.read_text())
    base["world"] = str((load_scenario("C4").path.parent / base["world"]).resolve())
    base["timing"] = {"control_phase": 0.0, "costmap_phase": "random", "command_delay": 0.04}
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(base))
    sc = load_scenario(path)
    assert sc.timing.command_delay == 0.04 and sc.episode(1).timing == sc.timing
    base["timing"] = {"latency": 0.1}
    path.write_text(yaml.safe_dump(base))
    with pytest.raises(ScenarioFormatError, match="timing"):
        load_scenario(path)
