"""Bad scenarios and misbehaving planners: clear errors, recorded failures, batches go on."""

import math

import numpy as np
import pytest
import yaml

from nav_sim.batch import BatchRunner, Job
from nav_sim.planners.dwa_adapter import PlannerUnavailable
from nav_sim.planners.registry import make_planner
from nav_sim.scenario import ScenarioFormatError, load_scenario
from nav_sim.simulation import ScenarioError


def write_scenario(tmp_path, **changes):
    source = load_scenario("C4").path
    doc = yaml.safe_load(source.read_text())
    world = yaml.safe_load((source.parent / doc["world"]).read_text())
    (tmp_path / "room.yaml").write_text(yaml.safe_dump(world))
    doc["world"] = "room.yaml"
    doc.update(changes)
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def test_start_or_goal_in_an_obstacle_names_the_field(tmp_path):
    with pytest.raises(ScenarioError, match="field 'start'.*lies in an obstacle"):
        load_scenario(write_scenario(tmp_path, start=[-0.05, 5.0, 0.0]))
    with pytest.raises(ScenarioError, match="field 'goal'.*lies in an obstacle"):
        load_scenario(write_scenario(tmp_path, goal=[14.05, 5.0, 0.0]))


def test_no_path_between_start_and_goal(tmp_path):
    path = write_scenario(tmp_path)
    world = yaml.safe_load((tmp_path / "room.yaml").read_text())
    world["walls"].append({"from": [7.0, -0.1], "to": [7.0, 10.1], "thickness": 0.2})
    (tmp_path / "room.yaml").write_text(yaml.safe_dump(world))
    with pytest.raises(ScenarioError, match="no path from start"):
        load_scenario(path)


def test_malformed_scenario_fields(tmp_path):
    with pytest.raises(ScenarioFormatError, match="field 'start'"):
        load_scenario(write_scenario(tmp_path, start=[1.0, "x"]))
    with pytest.raises(ScenarioFormatError, match="unknown keys"):
        load_scenario(write_scenario(tmp_path, robot={"max_speed": 1.0}))
    with pytest.raises(ScenarioFormatError, match="world file not found"):
        load_scenario(write_scenario(tmp_path, world="nowhere.yaml"))
    bad_agent = [{"name": "p", "waypoints": [[1, 1]], "speed": 1.0}]
    with pytest.raises(ScenarioFormatError, match=r"agents\[0\]: missing field 'radius'"):
        load_scenario(write_scenario(tmp_path, agents=bad_agent)).episode(0)
    (tmp_path / "broken.yaml").write_text("start: [1, 2\n")
    with pytest.raises(ScenarioFormatError, match="cannot parse"):
        load_scenario(tmp_path / "broken.yaml")


def nan_planner(inp):
    return (math.nan, 0.0) if inp.time > 0.5 else (0.2, 0.0)


def raising_planner(inp):
    raise RuntimeError("internal planner error")


def test_nan_command_is_a_recorded_failure_and_the_batch_goes_on():
    jobs = [
        Job("C4", f"{__name__}:nan_planner", 0),
        Job("C4", f"{__name__}:raising_planner", 0),
        Job("no_such_scenario.yaml", "pure_pursuit", 0),
        Job("C1", "pure_pursuit", 0),
    ]
    results = BatchRunner().run_all(jobs, progress=False)
    assert [r.outcome for r in results[:3]] == ["failure"] * 3
    # The first cycle after t = 0.5 s: 0.58 s with move_base's control phase of 0.18 s (LoopTiming's default).
    assert "non-finite command" in results[0].message and "t=0.58" in results[0].message
    assert "internal planner error" in results[1].message
    assert "no_such_scenario.yaml" in results[2].message
    assert results[3].outcome == "success"


def test_unknown_and_unavailable_planners():
    with pytest.raises(ValueError, match="unknown planner 'nope'"):
        make_planner("nope")
    with pytest.raises(PlannerUnavailable, match="cannot import module"):
        make_planner("no_such_module_xyz:Planner")
    with pytest.raises(ValueError, match="unknown pure_pursuit parameter"):
        make_planner("pure_pursuit", {"speed": 1})


def test_missing_dwa_core_gives_a_clear_error(monkeypatch):
    import importlib

    real = importlib.import_module

    def fake_import(name, *args):
        if name == "dwa_core":
            raise ImportError("No module named 'dwa_core'")
        return real(name, *args)

    monkeypatch.setattr(importlib, "import_module", fake_import)
    with pytest.raises(PlannerUnavailable, match="needs the Python module 'dwa_core'"):
        make_planner("dwa")


def test_grid_rejects_bad_arrays():
    from nav_sim.grid import GridMap

    with pytest.raises(ValueError, match="2-D"):
        GridMap(np.zeros(5, np.int8), 0.05)
    with pytest.raises(ValueError, match="-1..100"):
        GridMap(np.full((2, 2), 120, np.int16), 0.05)
    with pytest.raises(ValueError, match="resolution"):
        GridMap(np.zeros((2, 2), np.int8), float("nan"))
