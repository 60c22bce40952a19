"""The DWA adapter drives a module with the dwa_core API (a stand-in module here)."""

import sys
import types
from typing import ClassVar

import numpy as np
import pytest

from nav_sim.batch import BatchRunner, Job
from nav_sim.planners.dwa_adapter import JACKAL_DIFF_DRIVE_PARAMS


class FakeResult:
    def __init__(self, valid, cmd):
        self.valid, self.cmd, self.cost = valid, cmd, 1.0 if valid else -7.0
        self.trajectory = np.zeros((0, 3))
        self.message = "" if valid else "no valid trajectory"
        self.mode = "dwa"


class FakeDWAPlanner:
    instances: ClassVar[list["FakeDWAPlanner"]] = []

    def __init__(self, params, sim_period):
        self.params, self.sim_period = params, sim_period
        self.calls = []
        self.warnings = []
        FakeDWAPlanner.instances.append(self)

    def set_costmap(self, costs, resolution, origin_x, origin_y):
        assert costs.dtype == np.uint8 and costs.ndim == 2
        self.calls.append(("costmap", costs.shape, resolution, origin_x, origin_y))

    def set_footprint(self, footprint):
        self.calls.append(("footprint", footprint.shape))

    def set_plan(self, plan):
        self.calls.append(("plan", plan.shape))

    def compute(self, pose, velocity):
        assert len(pose) == 3 and len(velocity) == 3
        valid = len([c for c in self.calls if c[0] == "costmap"]) > 1
        return FakeResult(valid, (0.3, 0.0, 0.1))


@pytest.fixture
def fake_dwa_core(monkeypatch):
    module = types.ModuleType("dwa_core")
    module.DWAPlanner = FakeDWAPlanner
    monkeypatch.setitem(sys.modules, "dwa_core", module)
    FakeDWAPlanner.instances.clear()
    return module


def test_adapter_passes_costmap_plan_footprint_and_maps_the_command(fake_dwa_core):
    job = Job("C4", "dwa", 0, {"max_vel_x": 0.5, "sim_period": 0.2}, {"time_limit": 2.0})
    result = BatchRunner().run(job)
    (planner,) = FakeDWAPlanner.instances
    assert planner.params == {**JACKAL_DIFF_DRIVE_PARAMS, "max_vel_x": 0.5} and planner.sim_period == 0.2
    kinds = [c[0] for c in planner.calls]
    # reset, then move_base's setPlan with the plan made at the goal, then the first cycle at 0.2 s
    assert kinds[:4] == ["footprint", "plan", "plan", "costmap"]
    assert planner.calls[3][1] == (120, 120) and planner.calls[3][2] == 0.05
    cmds = result.trace.cycles[:, 6:8]
    assert cmds[0].tolist() == [0.0, 0.0]  # invalid first cycle: stop
    assert cmds[1].tolist() == [0.3, 0.1]  # (vx, vth) of the result
    assert result.trace.infos[0]["message"] == "no valid trajectory"
    assert set(result.trace.modes) == {"dwa"}
