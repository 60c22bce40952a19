"""Planners ``hybrid`` and ``sac``: the hybrid core through its bindings, SAC answered in-process.

Both run the bound C++ hybrid core (module ``hlp_core``, submodule ``hybrid``) with our DWA as
the classical side; the core asks SAC through a Python callable, answered by
:class:`sac_inference.inprocess_source.InProcessSacSource` (the SAC service's request handling
and the loaded model, without the transport). ``hybrid`` switches as the paper does; ``sac`` is
the core's forced ``sac`` mode (SAC drives, with the hybrid's waypoints and goal choice; DWA only
does the final stop/rotate at the goal).

The module ``hlp_core`` and the model are loaded only when a planner is created; a missing
module gives a :class:`PlannerUnavailable` error that says how to get it.
"""

from __future__ import annotations

import importlib
import weakref
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from nav_sim.planners.dwa_adapter import JACKAL_DIFF_DRIVE_PARAMS, PlannerUnavailable
from nav_sim.planners.protocol import PlannerInput, PlannerOutput

SIMULATOR_HYBRID_DEFAULTS: dict[str, Any] = {"sac_timeout": 10.0}
"""Hybrid parameters the simulator sets unless given: the simulated clock stands still while the
planner computes, so SAC's answer is awaited for as long as the core allows (10 s) and never counts
as late. Give ``sac_timeout`` explicitly to study late answers (they then depend on the machine)."""

ADAPTER_KEYS = ("model", "sim_period")
"""Parameters the adapter itself takes: ``model`` (path of a SAC model ``.pt`` with its card;
default: the shipped model) and ``sim_period`` (control period, s)."""


def load_hybrid_core() -> Any:
    """Import ``hlp_core.hybrid`` or raise :class:`PlannerUnavailable`."""
    try:
        return importlib.import_module("hlp_core.hybrid")
    except ImportError as exc:
        raise PlannerUnavailable(
            "planners 'hybrid' and 'sac' need the Python module 'hlp_core' (pybind11 bindings built from "
            "hybrid_local_planner/python); build the catkin package and put its devel/lib/python3 folder on "
            f"PYTHONPATH ({exc})"
        ) from exc


@lru_cache(maxsize=4)
def _policy(model: str) -> Any:
    """The loaded, verified model (one per file and process: planners are created per run).

    Inference runs on one thread: a single observation gains nothing from more, runs do not
    depend on the machine's core count, and on a loaded machine a second thread spinning for a
    busy core makes each answer many times slower.
    """
    import torch

    from sac_inference.policy import load_policy

    torch.set_num_threads(1)
    return load_policy(model or None)


def split_parameters(params: dict[str, Any], hybrid_names: set[str]) -> tuple[dict[str, Any], dict[str, Any], dict[str, Any]]:
    """(hybrid, DWA, adapter) parameters: hybrid names go to the core, ``model``/``sim_period`` to
    the adapter, everything else to the DWA."""
    hybrid: dict[str, Any] = {}
    dwa: dict[str, Any] = {}
    adapter: dict[str, Any] = {}
    for key, value in params.items():
        if key in ADAPTER_KEYS:
            adapter[key] = value
        elif key in hybrid_names:
            hybrid[key] = value
        else:
            dwa[key] = value
    return hybrid, dwa, adapter


def cycle_mode(decision: dict[str, Any]) -> str:
    """Which planner drove in a cycle: "sac", "stop", the DWA side's source ("dwa" or
    "stop_rotate", the same names the ``dwa`` planner records), or the moving-obstacle guard's
    "moving_guard" (a stop) or "moving_guard_back" (backing away), as the ``*_guarded`` planners record."""
    driver = str(decision["driver"])
    if driver == "moving_guard":
        return "moving_guard_back" if decision["moving_guard"]["backed_off"] else "moving_guard"
    if driver == "dwa":
        return str(decision["dwa"]["source"] or "dwa")
    return driver


def cycle_info(decision: dict[str, Any]) -> dict[str, Any]:
    """The per-cycle record kept in the simulator's trace (small: a run has hundreds of cycles)."""
    sac = decision["sac"]
    info: dict[str, Any] = {
        "mode": cycle_mode(decision),
        "reason": str(decision["reason"]),
        "valid": bool(decision["valid"]),
        "blocked": bool(decision["verdict"]["blocked"]),
        "path_blocked": bool(decision["path_blocked"]),
        "stuck": bool(decision["watchdog"]["stuck"]),
        "sac_status": str(sac["status"]),
        "sac_command": tuple(float(v) for v in sac["command"][::2]) if sac["requested"] else None,
        "guard_replaced": bool(sac["replaced"]),
        "fallback": bool(decision["fallback"]),
        "moving_cells": int(decision["moving_guard"]["moving_cells"]),
        "sac_goal": (float(decision["sac_goal"]["x"]), float(decision["sac_goal"]["y"])) if decision["sac_goal"]["valid"] else None,
    }
    if decision["message"]:
        info["message"] = str(decision["message"])
    if sac["message"] and sac["status"] != "ok":
        info["sac_message"] = str(sac["message"])
    return info


def _weak_sac_callable(planner: HybridCorePlanner) -> Any:
    """The core's SAC callable for ``planner``, holding it only weakly.

    The bound core keeps its callable as a C++ reference that Python's collector cannot see, so a
    callable holding the planner (its bound method) would make a cycle that is never freed: one
    planner, its core and its SAC source's frame history leaked per run (about 0.6 MiB a run in
    the episode soak).
    """
    ref = weakref.ref(planner)

    def ask(request: dict[str, Any]) -> tuple[float, float]:
        owner = ref()
        if owner is None:
            raise RuntimeError("the planner this SAC callable belongs to no longer exists")
        return owner._ask_sac(request)

    return ask


class HybridCorePlanner:
    """The hybrid core (mode ``hybrid`` or forced ``sac``) driven from the simulator.

    Args:
        params: hybrid parameters (names of ``hlp_core.hybrid.parameter_table()``), DWAPlanner.cfg
            parameters (over :data:`JACKAL_DIFF_DRIVE_PARAMS`, as the ``dwa`` planner), ``model``
            and ``sim_period`` (see :data:`ADAPTER_KEYS`), in one mapping.
        mode: "hybrid" (the paper's switching) or "sac" (SAC always drives).
        source: answers SAC queries, called as ``source(costs, resolution, origin, pose, goal, velocity, stamp=t)``
            with the simulated time ``t`` of the cycle and returning a service reply; default: an in-process
            source (one per planner, so one frame history per run) on the ``model`` parameter.

    Raises:
        PlannerUnavailable: ``hlp_core`` cannot be imported.
        ValueError: an unknown parameter, a value of the wrong type, or a ``mode`` parameter.
        sac_inference.policy.ModelLoadError: the model cannot be loaded.
    """

    def __init__(self, params: dict[str, Any] | None = None, mode: str = "hybrid", source: Any = None) -> None:
        if mode not in ("hybrid", "sac"):
            raise ValueError(f"mode must be 'hybrid' or 'sac', got {mode!r}")
        core = load_hybrid_core()
        self._core = core
        self.name = mode
        hybrid_names = set(core.default_parameters())
        hybrid, dwa, adapter = split_parameters(dict(params or {}), hybrid_names)
        if "mode" in hybrid:
            raise ValueError(f"planner '{mode}': the mode is given by the planner name ('hybrid' or 'sac'), not by a parameter")
        hybrid = {**SIMULATOR_HYBRID_DEFAULTS, **hybrid, "mode": mode}
        if source is None:
            from sac_inference.inprocess_source import InProcessSacSource

            model = adapter.get("model")
            source = InProcessSacSource(_policy(str(Path(model)) if model else ""))
        self.source = source
        self._now = 0.0
        try:
            self._planner = core.HybridPlanner(
                hybrid,
                {**JACKAL_DIFF_DRIVE_PARAMS, **dwa},
                sim_period=float(adapter.get("sim_period", 0.2)),
                sac=_weak_sac_callable(self),
            )
        except ValueError as exc:
            raise ValueError(f"planner '{mode}': {exc} (hybrid parameters: {sorted(hybrid_names)}; others go to the DWA)") from None
        self.warnings: list[str] = list(self._planner.warnings)

    @property
    def parameters(self) -> dict[str, Any]:
        """Hybrid parameters in use (after clamping)."""
        return dict(self._planner.parameters)

    @property
    def dwa_parameters(self) -> dict[str, Any]:
        """DWA parameters in use (after clamping)."""
        return dict(self._planner.dwa_parameters)

    def _ask_sac(self, request: dict[str, Any]) -> tuple[float, float]:
        """The core's SAC callable: the in-process service answer, or SacRejected with its error."""
        v = request["velocity"]
        reply = self.source(
            request["costmap"],
            request["resolution"],
            (request["origin_x"], request["origin_y"]),
            request["pose"],
            request["goal"],
            (v[0], v[2]),
            stamp=self._now,
        )
        if not reply.success:
            raise self._core.SacRejected(reply.error_message)
        return reply.linear_velocity, reply.angular_velocity

    def reset(self, plan: np.ndarray, footprint: np.ndarray) -> None:
        """Hand the padded footprint and the plan to the planner."""
        self._planner.set_footprint(np.asarray(footprint, dtype=np.float64))
        self.set_plan(plan)

    def set_plan(self, plan: np.ndarray) -> None:
        """Hand a new plan to the planner (a changed goal restarts the filter, as setPlan does)."""
        self._planner.set_plan(np.asarray(plan, dtype=np.float64))

    def compute(self, inp: PlannerInput) -> PlannerOutput:
        """One hybrid cycle on the simulator's costmap; ``info["mode"]`` names who drove."""
        cm = inp.costmap
        self._planner.set_costmap(np.ascontiguousarray(cm.costs, dtype=np.uint8), cm.resolution, cm.origin_x, cm.origin_y)
        # The simulated time stamps SAC's request, so a polar-v2 model's earlier frames are 0.2 s of simulated time apart.
        self._now = float(inp.time)
        decision = self._planner.compute(pose=tuple(inp.pose), velocity=(inp.velocity[0], 0.0, inp.velocity[1]), now=inp.time)
        vx, _vy, vth = decision["command"]
        return PlannerOutput(float(vx), float(vth), cycle_info(decision))


def make_hybrid(**params: Any) -> HybridCorePlanner:
    """The ``hybrid`` planner (the paper's switching)."""
    return HybridCorePlanner(params, mode="hybrid")


def make_sac(**params: Any) -> HybridCorePlanner:
    """The ``sac`` planner (SAC always drives, with the hybrid's waypoints and goal choice)."""
    return HybridCorePlanner(params, mode="sac")
