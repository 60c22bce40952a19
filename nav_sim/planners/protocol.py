"""The planner protocol: (costmap, pose, velocity, plan) -> (v, w, info)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from hlp_common.costmap import Costmap


@dataclass
class PlannerInput:
    """What a local planner sees in one control cycle (all in the odom frame).

    Attributes:
        costmap: the local costmap (raw costmap_2d values) and its geometry.
        pose: robot pose (x, y, yaw).
        velocity: measured body velocity (v, w).
        plan: global plan (N, 3) of [x, y, yaw].
        goal: final goal (x, y, yaw).
        time: simulated time (s).
        footprint: padded robot footprint (N, 2), robot frame.
        scan: latest LiDAR ranges (REP 117 conventions) and their beam angles.
    """

    costmap: Costmap
    pose: tuple[float, float, float]
    velocity: tuple[float, float]
    plan: np.ndarray
    goal: tuple[float, float, float]
    time: float
    footprint: np.ndarray
    scan: tuple[np.ndarray, np.ndarray] | None = None


@dataclass
class PlannerOutput:
    """A planner's answer.

    Attributes:
        v: linear velocity command (m/s).
        w: angular velocity command (rad/s).
        info: per-cycle details; the key ``"mode"`` (str) names the planner that drove.
    """

    v: float
    w: float
    info: dict[str, Any] = field(default_factory=dict)


@runtime_checkable
class LocalPlanner(Protocol):
    """A local planner the simulator can drive.

    ``reset`` is called once per run with the global plan and the padded footprint before the
    first ``compute``; ``set_plan`` whenever the plan changes (replanning).
    """

    name: str

    def reset(self, plan: np.ndarray, footprint: np.ndarray) -> None:
        """Start a new run with this plan and footprint."""

    def set_plan(self, plan: np.ndarray) -> None:
        """Replace the global plan."""

    def compute(self, inp: PlannerInput) -> PlannerOutput:
        """One control cycle."""


class CallablePlanner:
    """Adapter that turns any function ``f(PlannerInput) -> (v, w[, info])`` into a planner.

    Args:
        func: the function; it may return a :class:`PlannerOutput`, a (v, w) pair or (v, w, info).
        name: planner name used in results.
    """

    def __init__(self, func: Callable[[PlannerInput], Any], name: str = "callable") -> None:
        self.func = func
        self.name = name
        self.plan = np.zeros((0, 3))

    def reset(self, plan: np.ndarray, footprint: np.ndarray) -> None:
        """Remember the plan; the function receives it in every input."""
        self.plan = plan

    def set_plan(self, plan: np.ndarray) -> None:
        """Remember the new plan."""
        self.plan = plan

    def compute(self, inp: PlannerInput) -> PlannerOutput:
        """Call the function and normalise its answer."""
        out = self.func(inp)
        if isinstance(out, PlannerOutput):
            return out
        if isinstance(out, tuple) and len(out) in (2, 3):
            info = dict(out[2]) if len(out) == 3 else {}
            info.setdefault("mode", self.name)
            return PlannerOutput(float(out[0]), float(out[1]), info)
        raise TypeError(f"planner '{self.name}' returned {type(out).__name__}; expected (v, w[, info])")
