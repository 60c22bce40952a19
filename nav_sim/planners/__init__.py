"""Local planners the simulator can drive, behind one small protocol."""

from nav_sim.planners.protocol import (
    CallablePlanner,
    LocalPlanner,
    PlannerInput,
    PlannerOutput,
)
from nav_sim.planners.registry import available_planners, make_planner

__all__ = [
    "CallablePlanner",
    "LocalPlanner",
    "PlannerInput",
    "PlannerOutput",
    "available_planners",
    "make_planner",
]
