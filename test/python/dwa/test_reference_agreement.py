"""Agreement of the DWA core with the real ROS DWA planner on the recorded reference states.

One test per case (the case id is the test id): same validity, same command (float32, 1e-9), cost within 1e-6
relative, the full sample list, the winner's trajectory, the same decision with early exits on, and for
goal-reached states the stop/rotate result.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest
from dwa_test_support import reference_cases_path, require_dwa_core

from dwa_reference import compare
from dwa_reference.cases import make_planner

# Cases where the reference itself is believed wrong; each stays failing under an expected-failure test.
REFERENCE_BELIEVED_WRONG: dict[str, str] = {}


def _load_cases() -> list[Any]:
    path = reference_cases_path()
    if not path.is_file():
        return [pytest.param(None, id="reference-file-missing")]
    with path.open() as handle:
        cases = [json.loads(line) for line in handle if line.strip()]
    return [pytest.param(case, id=case["id"]) for case in cases if case["id"] not in REFERENCE_BELIEVED_WRONG]


CASES = _load_cases()


def _require(case: dict[str, Any] | None) -> dict[str, Any]:
    if case is None:
        pytest.fail(f"reference file {reference_cases_path()} is missing (set HLP_SHARED_DIR)", pytrace=False)
    return case


@pytest.mark.parametrize("case", CASES)
def test_reference_case(case: dict[str, Any] | None) -> None:
    """The core reproduces validity, command, cost, every sample cost and the stop/rotate result."""
    dwa_core = require_dwa_core()
    case = _require(case)
    expected = case["expected"]
    planner = make_planner(dwa_core, case)
    assert planner.warnings == []
    plan = np.asarray(case["plan"], dtype=float).reshape(-1, 3)
    best = planner.find_best_path(case["pose"], case["velocity"], plan=plan, all_samples=True)

    assert best.valid == expected["valid"]
    assert compare.same_command(best.cmd, expected["cmd"]), (best.cmd, expected["cmd"])
    assert compare.same_cost(best.cost, expected["cost"]), (best.cost, expected["cost"])
    if expected["samples"] is not None:
        samples = best.samples
        assert len(samples) == len(expected["samples"])
        reference = np.asarray(expected["samples"], dtype=float)
        assert np.array_equal(samples[:, :3].astype(np.float32), reference[:, :3].astype(np.float32))
        for ours, theirs in zip(samples[:, 3], reference[:, 3]):
            assert compare.same_cost(float(ours), float(theirs)), (ours, theirs)
    if expected["samples_cmd"] is not None:
        assert len(best.sample_commands) == len(expected["samples_cmd"])
        for ours, theirs in zip(best.sample_commands, expected["samples_cmd"]):
            if theirs is None:
                assert np.all(np.isnan(ours))
            else:
                assert compare.same_command(ours, theirs), (ours, theirs)
    if expected["valid"]:
        assert len(best.trajectory) == expected["traj_points"]
        assert compare.same_command(best.trajectory[-1], expected["traj_end"])

    # The normal search (early exits on) must decide exactly the same as the exhaustive one.
    fast = planner.find_best_path(case["pose"], case["velocity"], plan=plan, all_samples=False)
    assert fast.valid == best.valid
    assert fast.cmd == best.cmd
    assert fast.cost == best.cost
    assert np.array_equal(fast.trajectory, best.trajectory)

    if expected["position_reached"]:
        reference_stop = expected["stop_rotate"]
        ours = planner.stop_rotate(case["pose"], case["velocity"])
        assert ours.ok == reference_stop["ok"]
        assert compare.same_command(ours.cmd, reference_stop["cmd"]), (ours.cmd, reference_stop["cmd"])


if REFERENCE_BELIEVED_WRONG:

    @pytest.mark.parametrize(
        "case_id",
        [
            pytest.param(case_id, marks=pytest.mark.xfail(strict=True, reason=reason), id=case_id)
            for case_id, reason in REFERENCE_BELIEVED_WRONG.items()
        ],
    )
    def test_reference_believed_wrong(case_id: str) -> None:
        """Cases where the reference is believed wrong: they must keep failing (strict expected failure)."""
        dwa_core = require_dwa_core()
        with reference_cases_path().open() as handle:
            case = next(c for c in map(json.loads, handle) if c["id"] == case_id)
        assert compare.check_case(dwa_core, case).matched


def _position_reached_cases() -> list[Any]:
    return [p for p in CASES if p.values[0] is not None and p.values[0]["expected"]["position_reached"]] or [
        pytest.param(None, id="reference-file-missing")
    ]


@pytest.mark.parametrize("case", _position_reached_cases())
def test_full_cycle_uses_stop_rotate_when_position_reached(case: dict[str, Any] | None) -> None:
    """compute() on a fresh planner hands goal-reached states to stop/rotate with the reference's result."""
    dwa_core = require_dwa_core()
    case = _require(case)
    planner = make_planner(dwa_core, case)
    planner.set_plan(np.asarray(case["plan"], dtype=float).reshape(-1, 3))
    result = planner.compute(case["pose"], case["velocity"])
    reference_stop = case["expected"]["stop_rotate"]
    assert result.mode == "stop_rotate"
    assert result.valid == reference_stop["ok"]
    assert compare.same_command(result.cmd, reference_stop["cmd"]), (result.cmd, reference_stop["cmd"])


def _cropped_cases() -> list[Any]:
    """Cases whose plan was cut by the transformGlobalPlan rule and whose goal position is not reached."""
    skipped_tags = {"edge:uncropped", "edge:plan_off_map"}
    return [
        p
        for p in CASES
        if p.values[0] is not None
        and not skipped_tags.intersection(p.values[0]["tags"])
        and not p.values[0]["expected"]["position_reached"]
    ] or [pytest.param(None, id="reference-file-missing")]


@pytest.mark.parametrize("case", _cropped_cases())
def test_full_cycle_matches_reference_on_cropped_plans(case: dict[str, Any] | None) -> None:
    """compute() (crop, then DWA) decides as the reference; cropping an already cropped plan keeps all of it."""
    dwa_core = require_dwa_core()
    case = _require(case)
    expected = case["expected"]
    planner = make_planner(dwa_core, case)
    plan = np.asarray(case["plan"], dtype=float).reshape(-1, 3)
    planner.set_plan(plan)
    result = planner.compute(case["pose"], case["velocity"])
    assert result.mode == "dwa"
    assert result.valid == expected["valid"], result.message
    assert compare.same_command(result.cmd, expected["cmd"])
    if result.valid:
        assert compare.same_cost(result.cost, expected["cost"])
        assert np.array_equal(result.local_plan, plan)
    else:
        assert result.message != ""
