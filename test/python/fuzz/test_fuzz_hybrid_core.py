"""Fuzzing the bound hybrid core (module hlp_core.hybrid): random hybrid and DWA parameters, costmaps,
footprints, plans, poses, velocities, clock readings and SAC answers, NaN and infinities included.

Every call either raises ValueError (the bindings' documented error for bad input) or returns; no SAC
answer, however bad (NaN, absurd, of the wrong type, an exception, a refusal), escapes the cycle;
every command is finite, a cycle that is not valid commands zero and says why, a command SAC drives
is within the velocity limits in use, and SAC is never asked with a non-finite pose or goal.
"""

from __future__ import annotations

import math
from typing import Any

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

hlp_core = pytest.importorskip("hlp_core", reason="hlp_core is built by the catkin build (make setup)")
hybrid = hlp_core.hybrid

# Hybrid counts stay plausible for the same reason as DWA's sample counts (the work of a cycle).
BOUNDED_HYBRID_PARAMETERS = {"num_waypoints": st.integers(-3, 70), "filter_window": st.integers(-3, 12)}
HYBRID_PARAMS = parameter_dicts(hybrid.parameter_table(), BOUNDED_HYBRID_PARAMETERS)
DWA_PARAMS = parameter_dicts(hlp_core.dwa.parameter_table(), BOUNDED_DWA_PARAMETERS)
FOOTPRINTS = st.one_of(
    st.just(np.array([[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]])),
    st.integers(0, 6).flatmap(lambda n: hnp.arrays(np.float64, (n, 2), elements=wild_floats(0.5))),
)
VELOCITIES = st.tuples(wild_floats(1.0), wild_floats(0.5), wild_floats(2.0))


@st.composite
def worlds(draw: st.DrawFn) -> tuple[np.ndarray, float, tuple[float, float], np.ndarray, tuple[float, float, float]]:
    """(costs, resolution, origin, plan, pose): half the time all wild, half the time a coherent scene
    (the robot inside the costmap, the plan starting at it, some values still wild), so that cycles
    get as far as the switch, the SAC request and the guard."""
    costs = draw(cost_grids(60))
    if draw(st.booleans()):
        return costs, draw(resolutions()), draw(st.tuples(wild_floats(3.0), wild_floats(3.0))), draw(plans()), draw(poses())
    resolution = draw(st.floats(0.02, 0.2))
    x, y, yaw = draw(st.tuples(st.floats(-3.0, 3.0), st.floats(-3.0, 3.0), st.floats(-math.pi, math.pi)))
    origin = (x - costs.shape[1] * resolution / 2, y - costs.shape[0] * resolution / 2)
    length, turn = draw(st.floats(0.0, 4.0)), draw(st.floats(-1.0, 1.0))
    along = np.linspace(0.0, length, draw(st.integers(1, 40)))
    heading = yaw + turn * along / max(length, 1e-9)
    steps = np.diff(along, prepend=0.0)
    plan = np.column_stack([x + np.cumsum(steps * np.cos(heading)), y + np.cumsum(steps * np.sin(heading)), heading])
    pose = draw(st.one_of(st.just((x, y, yaw)), poses()))
    return costs, resolution, origin, plan, pose


DRIVERS = ("dwa", "sac", "stop")
SAC_STATUSES = ("ok", "not_asked", "late", "failed", "unavailable", "rejected", "non_finite")
# What a SAC callable may do: answer (linear, angular) of any value, something else, raise, refuse.
PLAUSIBLE_ANSWERS = st.tuples(st.floats(-1.0, 1.0), st.floats(-2.0, 2.0))
SAC_ANSWERS = st.one_of(
    PLAUSIBLE_ANSWERS,
    st.tuples(wild_floats(1.0), wild_floats(2.0)),
    st.sampled_from(["raise", "reject", "none", "string", "triple", "strings", "huge_int"]),
)


class FuzzSac:
    """A SAC callable answering a drawn sequence of answers (the last one repeats); keeps the requests."""

    def __init__(self, answers: list[Any]) -> None:
        self.answers = answers
        self.requests: list[dict[str, Any]] = []

    def __call__(self, request: dict[str, Any]) -> Any:
        self.requests.append({"pose": tuple(request["pose"]), "goal": tuple(request["goal"])})
        answer = self.answers[min(len(self.requests) - 1, len(self.answers) - 1)]
        if answer == "raise":
            raise RuntimeError("fuzzed SAC failure")
        if answer == "reject":
            raise hybrid.SacRejected("fuzzed refusal")
        return {"none": None, "string": "fast", "triple": (0.1, 0.2, 0.3), "strings": ("a", "b"),
                "huge_int": (10**400, 1)}.get(answer, answer) if isinstance(answer, str) else answer


def assert_cycle(decision: dict[str, Any], planner: Any) -> None:
    command = decision["command"]
    assert len(command) == 3 and all(math.isfinite(v) for v in command), decision
    assert decision["driver"] in DRIVERS, decision["driver"]
    assert decision["sac"]["status"] in SAC_STATUSES, decision["sac"]["status"]
    if not decision["valid"]:
        assert command == (0.0, 0.0, 0.0), decision
        assert decision["message"], decision
        assert decision["driver"] == "stop"
    if decision["driver"] == "sac":
        limits = planner.dwa_parameters
        lowest = min(limits["min_vel_x"], planner.parameters["sac_min_vel_x"], 0.0)
        vx, vy, vth = command
        assert lowest - 1e-9 <= vx <= max(limits["max_vel_x"], 0.0) + 1e-9, (command, limits)
        assert vy == 0.0 and abs(vth) <= limits["max_vel_theta"] + 1e-9, (command, limits)
    assert decision["fallback_count"] == planner.fallback_count


@given(
    params=HYBRID_PARAMS,
    dwa_params=DWA_PARAMS,
    sim_period=st.one_of(st.floats(0.01, 0.5), st.sampled_from(SPECIAL_FLOATS)),
    world=worlds(),
    footprint=FOOTPRINTS,
    velocity=st.one_of(st.just((0.0, 0.0, 0.0)), VELOCITIES),
    answers=st.one_of(st.lists(PLAUSIBLE_ANSWERS, min_size=1, max_size=2), st.lists(SAC_ANSWERS, min_size=1, max_size=4)),
    clock=st.one_of(st.floats(0.0, 1e6), st.sampled_from(SPECIAL_FLOATS)),
    steps=st.lists(st.one_of(st.floats(0.0, 1.0), st.sampled_from(SPECIAL_FLOATS)), min_size=1, max_size=5),
    with_sac=st.sampled_from([True, True, True, False]),
    mode=st.sampled_from([None, "sac", "hybrid"]),
    new_params=st.one_of(st.none(), HYBRID_PARAMS),
)
def test_hybrid_cycles_give_a_finite_command_or_a_value_error(
    params, dwa_params, sim_period, world, footprint, velocity, answers, clock, steps, with_sac, mode, new_params,
) -> None:
    costs, resolution, origin, plan, pose = world
    if mode is not None:
        params = {**params, "mode": mode}
    sac = FuzzSac(answers) if with_sac else None
    try:
        planner = hybrid.HybridPlanner(params, dwa_params, sim_period, sac)
    except ValueError:
        event("refused parameters")
        return
    for value in list(planner.parameters.values()) + list(planner.dwa_parameters.values()):
        assert not (isinstance(value, float) and math.isnan(value)), (planner.parameters, planner.dwa_parameters)
    try:
        planner.set_costmap(costs, resolution, *origin)
        planner.set_footprint(footprint)
        planner.set_plan(plan)
    except ValueError:
        event("refused costmap, footprint or plan")
        return
    now = clock
    for index, step in enumerate(steps):
        now += step
        decision = planner.compute(pose, velocity, now)
        event(f"driver {decision['driver']}, SAC {decision['sac']['status']}")
        assert_cycle(decision, planner)
        planner.is_goal_reached(pose, velocity)
        if index == 0 and new_params is not None:
            try:
                planner.set_parameters(new_params)
            except ValueError:
                pass
        if index == 1:
            planner.update_plan(plan[::-1].copy() if len(plan) else plan)
    for request in sac.requests if sac else []:
        assert all(math.isfinite(v) for v in request["pose"] + request["goal"]), request
