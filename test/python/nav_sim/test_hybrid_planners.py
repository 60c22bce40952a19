"""The simulator's ``hybrid`` and ``sac`` planners on the bound hybrid core with the shipped model."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from nav_sim.batch import BatchRunner, Job
from nav_sim.metrics import run_metrics
from nav_sim.planners.hybrid_adapter import SIMULATOR_HYBRID_DEFAULTS, HybridCorePlanner
from nav_sim.planners.registry import make_planner
from nav_sim.scenario import load_scenario
from nav_sim.simulation import Simulation
from sac_inference.service_handler import CommandReply

REPO = Path(__file__).resolve().parents[3]
OPEN_ROOM = REPO / "nav_sim" / "scenarios" / "open_room.yaml"


def scenario_file(tmp_path: Path, name: str, obstacle: bool, time_limit: float) -> str:
    """A 5 m straight run in the open room; with ``obstacle`` a person-sized disc appears halfway along the plan."""
    doc: dict[str, Any] = {
        "name": name,
        "world": str(OPEN_ROOM),
        "start": [2.0, 5.0, 0.0],
        "goal": [7.0, 5.0, 0.0],
        "sim": {"time_limit": time_limit},
    }
    if obstacle:
        doc["agents"] = [{"name": "cutout", "radius": 0.25, "place_on_plan": 0.5, "appear_time": 1.0}]
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(doc))
    return str(path)


@pytest.fixture(scope="module")
def blocked(tmp_path_factory: pytest.TempPathFactory) -> str:
    return scenario_file(tmp_path_factory.mktemp("scenarios"), "blocked", obstacle=True, time_limit=40.0)


@pytest.fixture(scope="module")
def hybrid_run(blocked: str):
    return BatchRunner().run(Job(blocked, "hybrid", 0))


def test_hybrid_switches_to_sac_after_three_blocked_verdicts_and_back(hybrid_run) -> None:
    result = hybrid_run
    assert result.outcome == "success", result.message
    infos = result.trace.infos
    modes = result.trace.modes
    assert modes == [info["mode"] for info in infos]
    first_sac = modes.index("sac")
    assert infos[first_sac]["reason"] == "path_blocked"
    assert [info["blocked"] for info in infos[first_sac - 2 : first_sac + 1]] == [True, True, True]
    assert not any(info["path_blocked"] for info in infos[: first_sac])
    streak = 0
    for info in infos[:first_sac]:
        streak = streak + 1 if info["blocked"] else 0
        assert streak < 3
    assert "dwa" in modes[:first_sac] and "dwa" in modes[first_sac:]
    assert all(info["sac_status"] == "ok" for info in infos)
    share = run_metrics(result)["modes"]["sac"]
    assert 0.0 < share < 0.5


def test_sac_planner_lets_sac_drive_every_cycle_until_the_goal(blocked: str) -> None:
    result = BatchRunner().run(Job(blocked, "sac", 0))
    assert result.outcome == "success", result.message
    infos = result.trace.infos
    driving = [info for info in infos if info["reason"] != "goal_handling"]
    assert len(driving) > 0.9 * len(infos)
    assert all(info["mode"] == "sac" and info["reason"] in ("forced_sac", "guard_replaced") for info in driving)
    assert all(info["sac_status"] == "ok" and info["sac_goal"] is not None for info in driving)


def test_parameters_go_to_the_hybrid_the_dwa_and_the_adapter() -> None:
    planner = make_planner("hybrid", {"sac_goal_rule": "first_free_after_blocked", "guard_rollout": True,
                                      "max_vel_x": 0.4, "sim_period": 0.1})
    assert planner.parameters["sac_goal_rule"] == "first_free_after_blocked"
    assert planner.parameters["guard_rollout"] is True
    assert planner.parameters["mode"] == "hybrid"
    assert planner.parameters["sac_timeout"] == SIMULATOR_HYBRID_DEFAULTS["sac_timeout"]
    assert len(planner.warnings) == 1 and "sac_timeout 10 s is not inside the control period" in planner.warnings[0]
    assert planner.dwa_parameters["max_vel_x"] == pytest.approx(0.4)
    assert planner.dwa_parameters["vx_samples"] == 6  # the Jackal configuration, as for 'dwa'
    assert make_planner("sac", {"sac_timeout": 0.05}).parameters == {
        **make_planner("hybrid").parameters, "mode": "sac", "sac_timeout": pytest.approx(0.05)}


@pytest.mark.parametrize(
    ("params", "words"),
    [
        ({"no_such_parameter": 1}, "unknown DWA parameter 'no_such_parameter'"),
        ({"sac_goal_rule": "nearest"}, "must be one of first_free, first_free_after_blocked, visible"),
        ({"guard_rollout": 1.0}, "hybrid parameter 'guard_rollout' must be a bool"),
        ({"mode": "dwa"}, "the mode is given by the planner name"),
    ],
)
def test_bad_parameters_name_the_problem(params: dict, words: str) -> None:
    with pytest.raises(ValueError, match=words):
        make_planner("hybrid", params)


class RefusingSource:
    """A SAC source that refuses every query, as the service does with an error reply."""

    def __init__(self) -> None:
        self.calls = 0
        self.stamps: list[float] = []

    def __call__(self, costs, resolution, origin, pose, goal, velocity, stamp=0.0) -> CommandReply:
        self.calls += 1
        self.stamps.append(stamp)
        return CommandReply(False, "model offline for maintenance", 0.0, 0.0, 0.0, "none")


def test_refused_sac_stops_the_sac_planner_and_says_why(tmp_path: Path) -> None:
    episode = load_scenario(scenario_file(tmp_path, "clear", obstacle=False, time_limit=3.0)).episode(0)
    source = RefusingSource()
    result = Simulation(episode).run(HybridCorePlanner(mode="sac", source=source))
    assert result.outcome == "timeout"
    infos = result.trace.infos
    assert source.calls == len(infos) > 10
    # Each query is stamped with the simulated time of its cycle (polar-v2 models keep frames by it).
    np.testing.assert_allclose(np.diff(source.stamps), 0.2, atol=1e-9)
    assert all(info["mode"] == "stop" and info["reason"] == "sac_fallback" for info in infos)
    assert all(info["sac_status"] == "rejected" and "model offline for maintenance" in info["sac_message"] for info in infos)
    assert run_metrics(result)["distance"] < 0.01


def test_refused_sac_leaves_the_clear_path_to_dwa(tmp_path: Path) -> None:
    episode = load_scenario(scenario_file(tmp_path, "clear", obstacle=False, time_limit=30.0)).episode(0)
    source = RefusingSource()
    result = Simulation(episode).run(HybridCorePlanner(mode="hybrid", source=source))
    assert result.outcome == "success"
    assert source.calls > 0
    assert set(result.trace.modes) <= {"dwa", "stop_rotate"}
    assert not any(info["fallback"] for info in result.trace.infos)


def test_a_hybrid_planner_is_freed_once_nothing_uses_it() -> None:
    # The bound core holds its SAC callable where Python's collector cannot see it; a callable
    # holding the planner would keep every run's planner (and its frame history) alive.
    import gc
    import weakref

    planner = HybridCorePlanner(mode="hybrid", source=RefusingSource())
    ref = weakref.ref(planner)
    del planner
    gc.collect()
    assert ref() is None
