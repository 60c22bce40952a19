"""Adapter for the project's DWA through its Python bindings (module ``dwa_core``).

The module is imported only when the planner is created, so everything else works without
it; a missing module gives a :class:`PlannerUnavailable` error that says how to get it.
"""

from __future__ import annotations

import importlib
from typing import Any

import numpy as np

from nav_sim.planners.protocol import PlannerInput, PlannerOutput


class PlannerUnavailable(RuntimeError):
    """A planner's implementation cannot be loaded (the message says why and what to do)."""


def load_dwa_core() -> Any:
    """Import ``dwa_core`` or raise :class:`PlannerUnavailable`."""
    try:
        return importlib.import_module("dwa_core")
    except ImportError as exc:
        raise PlannerUnavailable(
            "planner 'dwa' needs the Python module 'dwa_core' (pybind11 bindings built from "
            "hybrid_local_planner/python); build the catkin package and put its devel/lib/python3 "
            f"folder on PYTHONPATH ({exc})"
        ) from exc


JACKAL_DIFF_DRIVE_PARAMS: dict[str, Any] = {
    "max_vel_trans": 0.5,
    "min_vel_trans": 0.1,
    "max_vel_x": 0.5,
    "min_vel_x": 0.0,
    "max_vel_y": 0.0,
    "min_vel_y": 0.0,
    "max_vel_theta": 1.57,
    "min_vel_theta": 0.3,
    "acc_lim_x": 2.5,
    "acc_lim_y": 0.0,
    "acc_lim_theta": 3.2,
    "xy_goal_tolerance": 0.15,
    "yaw_goal_tolerance": 0.2,
    "sim_time": 1.7,
    "vx_samples": 6,
    "vy_samples": 1,
    "vth_samples": 20,
    "path_distance_bias": 0.6,
    "goal_distance_bias": 0.8,
    "occdist_scale": 0.01,
    "forward_point_distance": 0.325,
}
"""DWA parameters for the simulated Jackal-like differential drive: the values of the package's
``config/dwa_jackal.yaml`` (a test keeps the two equal). The cfg defaults sample sideways
velocities, which a differential drive cannot follow."""


class DwaCorePlanner:
    """The project's DWA (DWAPlannerROS semantics) driven from the simulator.

    Args:
        params: DWAPlanner.cfg parameters; they override :data:`JACKAL_DIFF_DRIVE_PARAMS`, and
            keys in neither take the cfg defaults.
        sim_period: control period (s), 1 / controller_frequency.
    """

    name = "dwa"

    def __init__(self, params: dict[str, Any] | None = None, sim_period: float = 0.2) -> None:
        module = load_dwa_core()
        self._planner = module.DWAPlanner({**JACKAL_DIFF_DRIVE_PARAMS, **(params or {})}, sim_period=sim_period)
        self.warnings: list[str] = list(getattr(self._planner, "warnings", []))

    def reset(self, plan: np.ndarray, footprint: np.ndarray) -> None:
        """Hand the padded footprint and the plan to the planner."""
        self._planner.set_footprint(np.asarray(footprint, dtype=np.float64))
        self.set_plan(plan)

    def set_plan(self, plan: np.ndarray) -> None:
        """Hand a new plan to the planner (resets its latches, as setPlan does)."""
        self._planner.set_plan(np.asarray(plan, dtype=np.float64))

    def compute(self, inp: PlannerInput) -> PlannerOutput:
        """One DWAPlannerROS cycle on the simulator's costmap."""
        cm = inp.costmap
        self._planner.set_costmap(np.ascontiguousarray(cm.costs, dtype=np.uint8), cm.resolution, cm.origin_x, cm.origin_y)
        result = self._planner.compute(pose=tuple(inp.pose), velocity=(inp.velocity[0], 0.0, inp.velocity[1]))
        info: dict[str, Any] = {"mode": str(getattr(result, "mode", "dwa")), "valid": bool(result.valid)}
        info["cost"] = float(result.cost)
        if not result.valid:
            info["message"] = str(result.message)
            return PlannerOutput(0.0, 0.0, info)
        vx, _vy, vth = result.cmd
        return PlannerOutput(float(vx), float(vth), info)
