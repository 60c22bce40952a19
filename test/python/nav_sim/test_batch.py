"""Batch runs: worker processes give the jobs' results in order; scenario planner parameters."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from nav_sim.batch import BatchRunner, Job
from nav_sim.scenario import ScenarioFormatError, load_scenario

REPO = Path(__file__).resolve().parents[3]
OPEN_ROOM = REPO / "nav_sim" / "scenarios" / "open_room.yaml"


def write_scenario(tmp_path: Path, **extra) -> Path:
    doc = {
        "name": "short",
        "world": str(OPEN_ROOM),
        "start": [2.0, 5.0, 0.0],
        "goal": [5.0, 5.0, 0.0],
        "sim": {"time_limit": 30.0},
        **extra,
    }
    path = tmp_path / "short.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def test_workers_give_the_same_results_in_job_order(tmp_path: Path) -> None:
    scenario = str(write_scenario(tmp_path))
    jobs = [Job(scenario, "pure_pursuit", 0, {"max_v": v}) for v in (0.3, 0.6, 0.45)]
    serial = BatchRunner().run_all(jobs, progress=False)
    parallel = BatchRunner(workers=2).run_all(jobs, progress=False)
    assert [r.planner for r in parallel] == [r.planner for r in serial]
    for a, b in zip(serial, parallel, strict=True):
        assert a.outcome == b.outcome == "success"
        assert a.time == b.time
        assert np.array_equal(a.trace.states, b.trace.states)
    assert serial[0].time > serial[2].time > serial[1].time


def test_worker_count_must_be_positive() -> None:
    with pytest.raises(ValueError, match="workers must be >= 1, got 0"):
        BatchRunner(workers=0)


def test_scenario_planner_params_apply_and_the_job_overrides_them(tmp_path: Path) -> None:
    scenario = str(write_scenario(tmp_path, planner_params={"pure_pursuit": {"max_v": 0.3, "lookahead": 0.6}}))
    runner = BatchRunner()
    assert runner.planner_params(Job(scenario, "pure_pursuit", 0)) == {"max_v": 0.3, "lookahead": 0.6}
    assert runner.planner_params(Job(scenario, "pure_pursuit", 0, {"max_v": 0.6})) == {"max_v": 0.6, "lookahead": 0.6}
    assert runner.planner_params(Job(scenario, "dwa", 0)) == {}
    slow = runner.run(Job(scenario, "pure_pursuit", 0))
    fast = runner.run(Job(scenario, "pure_pursuit", 0, {"max_v": 0.6}))
    assert slow.outcome == fast.outcome == "success"
    assert slow.time > fast.time


@pytest.mark.parametrize("value", [[1, 2], {"hybrid": 3}])
def test_malformed_planner_params_name_the_field(tmp_path: Path, value) -> None:
    with pytest.raises(ScenarioFormatError, match="field 'planner_params' must map planner names"):
        load_scenario(write_scenario(tmp_path, planner_params=value))
