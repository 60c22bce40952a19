"""Planner names the CLI and the batch runner understand."""

from __future__ import annotations

import importlib
import inspect
from typing import Any

from nav_sim.planners.dwa_adapter import DwaCorePlanner, PlannerUnavailable
from nav_sim.planners.hybrid_adapter import make_hybrid, make_sac
from nav_sim.planners.moving_guard import make_guarded
from nav_sim.planners.protocol import CallablePlanner, LocalPlanner
from nav_sim.planners.pure_pursuit import PurePursuitPlanner

_BUILT_IN = {"pure_pursuit": PurePursuitPlanner, "dwa": DwaCorePlanner, "hybrid": make_hybrid, "sac": make_sac}

GUARDED = {"dwa_guarded": "dwa", "sac_guarded": "sac", "hybrid_guarded": "hybrid"}
"""Built-in planners wrapped in the moving-obstacle guard (nav_sim.planners.moving_guard)."""


def available_planners() -> list[str]:
    """Names of the built-in planners (any ``module:attribute`` works too)."""
    return sorted([*_BUILT_IN, *GUARDED])


def make_planner(spec: str, params: dict[str, Any] | None = None) -> LocalPlanner:
    """Create a planner from a name or a ``package.module:attribute`` path.

    The attribute may be a class (instantiated with ``params`` as keyword arguments), a
    factory function returning a planner, or a plain function ``f(PlannerInput)`` returning
    (v, w[, info]), which is wrapped in :class:`CallablePlanner`.
    """
    params = dict(params or {})
    if spec == "dwa":
        sim_period = float(params.pop("sim_period", 0.2))
        return DwaCorePlanner(params, sim_period=sim_period)
    if spec in GUARDED:
        return make_guarded(GUARDED[spec], params)
    if spec in _BUILT_IN:
        return _BUILT_IN[spec](**params)
    if ":" not in spec:
        raise ValueError(f"unknown planner '{spec}'; use one of {available_planners()} or 'module:attribute'")
    module_name, attr = spec.split(":", 1)
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise PlannerUnavailable(f"planner '{spec}': cannot import module '{module_name}' ({exc})") from exc
    target = getattr(module, attr, None)
    if target is None:
        raise PlannerUnavailable(f"planner '{spec}': module '{module_name}' has no attribute '{attr}'")
    if inspect.isclass(target):
        planner = target(**params)
    else:
        params_of_target = inspect.signature(target).parameters
        if len(params_of_target) == 1 and not params:
            return CallablePlanner(target, name=attr)
        planner = target(**params)
    if not isinstance(planner, LocalPlanner):
        raise TypeError(f"planner '{spec}' does not provide name, reset, set_plan and compute")
    return planner
