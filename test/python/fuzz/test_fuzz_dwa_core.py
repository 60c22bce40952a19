"""Fuzzing the bound DWA core (module dwa_core): random parameters, costmaps, footprints, plans, poses
and velocities, NaN and infinities included. Every call either raises ValueError (the binding's
documented error for bad input) or returns; every command is finite, and a cycle that is not
valid commands zero and says why."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import event, given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from strategies import (
    BOUNDED_DWA_PARAMETERS,
    SPECIAL_FLOATS,
    cost_grids,
    parameter_dicts,
    plans,
    poses,
    resolutions,
    wild_floats,
)

dwa_core = pytest.importorskip("dwa_core", reason="dwa_core is built by the catkin build (make setup)")

PARAMS = parameter_dicts(dwa_core.parameter_table(), BOUNDED_DWA_PARAMETERS)
FOOTPRINTS = st.one_of(
    st.just(np.array([[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]])),
    st.integers(0, 6).flatmap(lambda n: hnp.arrays(np.float64, (n, 2), elements=wild_floats(0.5))),
)
VELOCITIES = st.tuples(wild_floats(1.0), wild_floats(0.5), wild_floats(2.0))


def assert_finite_command(cmd: tuple) -> None:
    assert len(cmd) == 3 and all(math.isfinite(v) for v in cmd), cmd


@given(
    params=PARAMS,
    sim_period=st.one_of(st.floats(0.01, 0.5), st.sampled_from(SPECIAL_FLOATS)),
    costs=cost_grids(60),
    resolution=resolutions(),
    origin=st.tuples(wild_floats(3.0), wild_floats(3.0)),
    footprint=FOOTPRINTS,
    plan=plans(),
    pose=poses(),
    velocity=VELOCITIES,
    cycles=st.integers(1, 3),
)
def test_dwa_cycle_gives_a_finite_command_or_a_value_error(
    params, sim_period, costs, resolution, origin, footprint, plan, pose, velocity, cycles
) -> None:
    try:
        planner = dwa_core.DWAPlanner(params, sim_period)
    except ValueError:
        return
    for value in planner.parameters.values():
        assert not (isinstance(value, float) and math.isnan(value)), planner.parameters
    try:
        planner.set_costmap(costs, resolution, *origin)
        planner.set_footprint(footprint)
        planner.set_plan(plan)
    except ValueError:
        return
    for _ in range(cycles):
        result = planner.compute(pose, velocity)
        event("valid cycle" if result.valid else "invalid cycle")
        assert_finite_command(result.cmd)
        if not result.valid:
            assert result.cmd == (0.0, 0.0, 0.0)
            assert result.message
        assert np.isfinite(result.trajectory).all() or not result.valid
        planner.is_goal_reached(pose, velocity)


@given(
    costs=cost_grids(60),
    resolution=st.floats(0.02, 0.2),
    footprint=FOOTPRINTS,
    plan=plans(),
    pose=poses(),
    velocity=VELOCITIES,
    all_samples=st.booleans(),
)
def test_find_best_path_gives_a_finite_command_or_a_value_error(costs, resolution, footprint, plan, pose, velocity, all_samples) -> None:
    planner = dwa_core.DWAPlanner({}, 0.1)
    origin = (-costs.shape[1] * resolution / 2, -costs.shape[0] * resolution / 2)
    planner.set_costmap(costs, resolution, *origin)
    try:
        planner.set_footprint(footprint)
        best = planner.find_best_path(pose, velocity, plan, all_samples)
    except ValueError:
        return
    assert_finite_command(best.cmd)
    if not best.valid:
        assert best.cmd == (0.0, 0.0, 0.0)
    try:
        step = planner.stop_rotate(pose, velocity)
    except ValueError:
        return
    assert_finite_command(step.cmd)
