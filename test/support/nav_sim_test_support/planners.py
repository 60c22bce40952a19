"""Test planners: one that reports a learned mode near obstacles, one that hangs, one that kills its process.

Use them by ``module:attribute`` name (``nav_sim_test_support.planners:ModeSwitchingPlanner``)
with ``test/support`` on ``sys.path`` (the nav_sim tests' conftest puts it there).
"""

from __future__ import annotations

import math
import os
import time

import numpy as np

from nav_sim.planners.protocol import PlannerInput, PlannerOutput
from nav_sim.planners.pure_pursuit import PurePursuitPlanner


class ModeSwitchingPlanner:
    """Pure pursuit that says it is in mode ``sac`` while a LiDAR return lies within ``near`` m
    ahead (+-45 degrees), ``dwa`` otherwise: the trace of a planner that switches, for the
    metrics and figures."""

    name = "switching"

    def __init__(self, near: float = 2.5) -> None:
        self.near = near
        self._inner = PurePursuitPlanner()

    def reset(self, plan: np.ndarray, footprint: np.ndarray) -> None:
        """Start a run."""
        self._inner.reset(plan, footprint)

    def set_plan(self, plan: np.ndarray) -> None:
        """New plan."""
        self._inner.set_plan(plan)

    def compute(self, inp: PlannerInput) -> PlannerOutput:
        """Pure pursuit's command, with the mode."""
        out = self._inner.compute(inp)
        mode = "dwa"
        if inp.scan is not None:
            ranges, angles = inp.scan
            ahead = np.abs(angles) <= math.pi / 4
            valid = np.isfinite(ranges) & ahead
            if np.any(valid) and float(np.min(ranges[valid])) < self.near:
                mode = "sac"
        return PlannerOutput(out.v, out.w, {**out.info, "mode": mode})


class HangingPlanner(ModeSwitchingPlanner):
    """Sleeps ``hang_s`` seconds in its first cycle (a planner that hangs)."""

    name = "hanging"

    def __init__(self, hang_s: float = 3600.0) -> None:
        super().__init__()
        self.hang_s = hang_s

    def compute(self, inp: PlannerInput) -> PlannerOutput:
        """Hang."""
        time.sleep(self.hang_s)
        return super().compute(inp)


class CrashingPlanner(ModeSwitchingPlanner):
    """Ends its whole process in its first cycle, as a crash in native code would."""

    name = "crashing"

    def compute(self, inp: PlannerInput) -> PlannerOutput:
        """Crash."""
        os._exit(3)
