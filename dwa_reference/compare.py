"""Comparison rules against the reference and the check of one case."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from dwa_reference.cases import case_plan, make_planner

COMMAND_TOLERANCE = 1e-9
COST_RELATIVE_TOLERANCE = 1e-6


def f32(value: float) -> float:
    """The value rounded to single precision, as a Python float."""
    return float(np.float32(value))


def same_command(ours: tuple[float, ...] | list[float], theirs: list[float]) -> bool:
    """Commands agree to COMMAND_TOLERANCE once both are rounded to single precision."""
    return len(ours) == len(theirs) and all(abs(f32(a) - f32(b)) <= COMMAND_TOLERANCE for a, b in zip(ours, theirs))


def same_cost(ours: float, theirs: float) -> bool:
    """Costs agree within COST_RELATIVE_TOLERANCE relative (exactly for the negative codes)."""
    if theirs < 0 or ours < 0:
        return ours == theirs
    return abs(ours - theirs) <= COST_RELATIVE_TOLERANCE * max(abs(theirs), 1e-12)


@dataclass
class CaseCheck:
    """Outcome of one case: the mismatches found (empty when it matches)."""

    case_id: str
    mismatches: list[str] = field(default_factory=list)

    @property
    def matched(self) -> bool:
        """True when nothing differed."""
        return not self.mismatches


def check_samples(check: CaseCheck, samples: np.ndarray, expected: list[list[float]]) -> None:
    """Compare the full per-sample list: count, velocities (single precision) and costs."""
    if len(samples) != len(expected):
        check.mismatches.append(f"sample count {len(samples)} != {len(expected)}")
        return
    wrong = []
    for index, (row, reference) in enumerate(zip(samples, expected)):
        if not same_command(row[:3], reference[:3]):
            wrong.append(f"#{index} velocity {tuple(row[:3])} != {tuple(reference[:3])}")
        elif not same_cost(float(row[3]), reference[3]):
            wrong.append(f"#{index} {tuple(reference[:3])} cost {row[3]!r} != {reference[3]!r}")
    if wrong:
        check.mismatches.append(f"{len(wrong)} sample(s) differ, first: {wrong[0]}")


def check_sample_commands(check: CaseCheck, commands: np.ndarray, expected: list[Any]) -> None:
    """Compare the per-sample commanded velocities (rollout mode)."""
    if len(commands) != len(expected):
        check.mismatches.append(f"samples_cmd count {len(commands)} != {len(expected)}")
        return
    for index, (row, reference) in enumerate(zip(commands, expected)):
        if reference is None:
            if not np.all(np.isnan(row)):
                check.mismatches.append(f"samples_cmd #{index}: expected a rejected sample")
                return
        elif not same_command(row, reference):
            check.mismatches.append(f"samples_cmd #{index} {tuple(row)} != {tuple(reference)}")
            return


def check_case(dwa_core: Any, case: dict[str, Any]) -> CaseCheck:
    """Run one case through the core and compare everything the reference records."""
    check = CaseCheck(str(case.get("id", "?")))
    expected = case["expected"]
    planner = make_planner(dwa_core, case)
    if planner.warnings:
        check.mismatches.append(f"parameters were clamped: {planner.warnings}")
    plan = case_plan(case)
    best = planner.find_best_path(case["pose"], case["velocity"], plan=plan, all_samples=True)
    if best.valid != expected["valid"]:
        check.mismatches.append(f"valid {best.valid} != {expected['valid']}")
    if not same_command(best.cmd, expected["cmd"]):
        check.mismatches.append(f"cmd {tuple(best.cmd)} != {tuple(expected['cmd'])}")
    if not same_cost(best.cost, expected["cost"]):
        check.mismatches.append(f"cost {best.cost!r} != {expected['cost']!r}")
    if expected.get("traj_points") is not None and best.valid and len(best.trajectory) != expected["traj_points"]:
        check.mismatches.append(f"trajectory points {len(best.trajectory)} != {expected['traj_points']}")
    has_end = expected.get("traj_end") is not None and best.valid and len(best.trajectory) > 0
    if has_end and not same_command(best.trajectory[-1], expected["traj_end"]):
        check.mismatches.append(f"trajectory end {tuple(best.trajectory[-1])} != {tuple(expected['traj_end'])}")
    if expected.get("samples") is not None:
        check_samples(check, best.samples, expected["samples"])
    if expected.get("samples_cmd") is not None:
        check_sample_commands(check, best.sample_commands, expected["samples_cmd"])
    goal = plan[-1]
    pose = case["pose"]
    reached = math.hypot(goal[0] - pose[0], goal[1] - pose[1]) <= planner.parameters["xy_goal_tolerance"]
    if expected.get("position_reached") is not None and reached != expected["position_reached"]:
        check.mismatches.append(f"position_reached {reached} != {expected['position_reached']}")
    reference_stop = expected.get("stop_rotate")
    if reference_stop is not None:
        ours = planner.stop_rotate(case["pose"], case["velocity"])
        if ours.ok != reference_stop["ok"]:
            check.mismatches.append(f"stop_rotate ok {ours.ok} != {reference_stop['ok']}")
        if not same_command(ours.cmd, reference_stop["cmd"]):
            check.mismatches.append(f"stop_rotate cmd {tuple(ours.cmd)} != {tuple(reference_stop['cmd'])}")
    return check
