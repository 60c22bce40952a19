"""Behaviour of the dwa_core Python API: parameters, bad input, the full cycle and the check command."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from dwa_test_support import CHECK_SCRIPT, reference_cases_path, require_dwa_core

FOOTPRINT = np.array([[-0.2, -0.2], [-0.2, 0.2], [0.2, 0.2], [0.2, -0.2]])


def open_planner(**params: Any) -> Any:
    """A planner on a free 4 x 4 m map (0.05 m cells, origin 0, 0) with a square footprint."""
    dwa_core = require_dwa_core()
    planner = dwa_core.DWAPlanner(params, sim_period=0.1)
    planner.set_costmap(np.zeros((80, 80), dtype=np.uint8), 0.05, 0.0, 0.0)
    planner.set_footprint(FOOTPRINT)
    return planner


def straight_plan(x0: float = 2.0, x1: float = 3.5, y: float = 2.0) -> np.ndarray:
    """Poses every 5 cm along +x."""
    xs = np.arange(x0, x1 + 1e-9, 0.05)
    return np.stack([xs, np.full_like(xs, y), np.zeros_like(xs)], axis=1)


def test_defaults_are_the_cfg_defaults() -> None:
    dwa_core = require_dwa_core()
    defaults = dwa_core.default_parameters()
    assert defaults["max_vel_x"] == 0.55
    assert defaults["path_distance_bias"] == 0.6
    assert defaults["goal_distance_bias"] == 0.8
    assert defaults["vth_samples"] == 20
    assert defaults["use_dwa"] is True
    assert defaults["prune_plan"] is False
    table = {row["name"]: row for row in dwa_core.parameter_table()}
    assert table["acc_lim_x"]["max"] == 20.0
    assert table["vx_samples"]["min"] == 1.0


def test_unknown_parameter_raises_naming_it() -> None:
    dwa_core = require_dwa_core()
    with pytest.raises(ValueError, match="max_vel_xx"):
        dwa_core.DWAPlanner({"max_vel_xx": 1.0})


def test_wrong_type_raises_naming_the_parameter() -> None:
    dwa_core = require_dwa_core()
    with pytest.raises(ValueError, match="vx_samples"):
        dwa_core.DWAPlanner({"vx_samples": 2.5})
    with pytest.raises(ValueError, match="use_dwa"):
        dwa_core.DWAPlanner({"use_dwa": "yes"})


def test_out_of_range_values_are_clamped_with_warnings() -> None:
    dwa_core = require_dwa_core()
    planner = dwa_core.DWAPlanner({"acc_lim_x": 25.0, "vx_samples": 0, "max_vel_theta": -1.0})
    assert planner.parameters["acc_lim_x"] == 20.0
    assert planner.parameters["vx_samples"] == 1
    assert planner.parameters["max_vel_theta"] == 0.0
    joined = "\n".join(planner.warnings)
    assert "acc_lim_x" in joined and "vx_samples" in joined and "max_vel_theta" in joined
    assert len(planner.warnings) == 3


def test_invalid_sim_period_falls_back_with_warning() -> None:
    dwa_core = require_dwa_core()
    planner = dwa_core.DWAPlanner({}, sim_period=0.0)
    assert planner.sim_period == 0.05
    assert any("sim_period" in w for w in planner.warnings)


def test_compute_drives_along_a_free_straight_plan() -> None:
    planner = open_planner()
    planner.set_plan(straight_plan())
    result = planner.compute((2.0, 2.0, 0.0), (0.3, 0.0, 0.0))
    assert result.valid, result.message
    assert result.mode == "dwa"
    assert result.cmd[0] > 0.3  # speeds up along the plan
    assert result.trajectory.shape[1] == 3 and len(result.trajectory) > 1
    assert result.message == ""


@pytest.mark.parametrize(
    ("pose", "velocity", "fragment"),
    [
        ((math.nan, 2.0, 0.0), (0.0, 0.0, 0.0), "robot pose is not finite"),
        ((2.0, 2.0, math.inf), (0.0, 0.0, 0.0), "robot pose is not finite"),
        ((2.0, 2.0, 0.0), (math.nan, 0.0, 0.0), "robot velocity is not finite"),
        ((2.0, 2.0, 0.0), (0.0, 0.0, -math.inf), "robot velocity is not finite"),
        ((5.0, 2.0, 0.0), (0.0, 0.0, 0.0), "outside the costmap"),
        ((-0.01, 2.0, 0.0), (0.0, 0.0, 0.0), "outside the costmap"),
    ],
)
def test_bad_pose_or_velocity_gives_zero_command_and_message(pose: Any, velocity: Any, fragment: str) -> None:
    planner = open_planner()
    planner.set_plan(straight_plan())
    result = planner.compute(pose, velocity)
    assert not result.valid
    assert result.cmd == (0.0, 0.0, 0.0)
    assert fragment in result.message


def test_empty_plan_is_reported() -> None:
    planner = open_planner()
    planner.set_plan(np.zeros((0, 3)))
    result = planner.compute((2.0, 2.0, 0.0), (0.0, 0.0, 0.0))
    assert not result.valid and result.cmd == (0.0, 0.0, 0.0)
    assert "global plan is empty" in result.message


def test_empty_footprint_is_reported() -> None:
    planner = open_planner()
    planner.set_footprint(np.zeros((0, 2)))
    planner.set_plan(straight_plan())
    result = planner.compute((2.0, 2.0, 0.0), (0.0, 0.0, 0.0))
    assert not result.valid and result.cmd == (0.0, 0.0, 0.0)
    assert "footprint is empty" in result.message


def test_plan_outside_the_window_is_reported() -> None:
    planner = open_planner()
    planner.set_plan(straight_plan(x0=10.0, x1=11.0))
    result = planner.compute((2.0, 2.0, 0.0), (0.0, 0.0, 0.0))
    assert not result.valid
    assert "within 2 m of the robot" in result.message


def test_plan_off_the_costmap_is_reported() -> None:
    # The robot is 0.3 m inside the map corner; the plan lies just outside the map, within the window radius.
    planner = open_planner()
    plan = np.array([[-0.5, 0.3, 0.0], [-0.5, 1.0, 0.0]])
    planner.set_plan(plan)
    result = planner.compute((0.3, 0.3, 0.0), (0.0, 0.0, 0.0))
    assert not result.valid and result.cmd == (0.0, 0.0, 0.0)
    assert "no pose of the local plan lies on a known cell" in result.message


def test_bad_arrays_raise_value_errors() -> None:
    dwa_core = require_dwa_core()
    planner = dwa_core.DWAPlanner({})
    with pytest.raises(ValueError, match="uint8"):
        planner.set_costmap(np.zeros((4, 4), dtype=np.float32), 0.05, 0.0, 0.0)
    with pytest.raises(ValueError, match="resolution"):
        planner.set_costmap(np.zeros((4, 4), dtype=np.uint8), 0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="plan"):
        planner.set_plan(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="costmap"):
        planner.find_best_path((0, 0, 0), (0, 0, 0), plan=straight_plan())


def test_goal_reached_needs_position_heading_and_stop() -> None:
    planner = open_planner(xy_goal_tolerance=0.1, yaw_goal_tolerance=0.1)
    planner.set_plan(straight_plan(x1=2.5))
    goal_x = straight_plan(x1=2.5)[-1, 0]
    assert planner.is_goal_reached((goal_x - 0.05, 2.0, 0.05), (0.0, 0.0, 0.0))
    assert not planner.is_goal_reached((goal_x - 0.15, 2.0, 0.0), (0.0, 0.0, 0.0))  # too far
    assert not planner.is_goal_reached((goal_x, 2.0, 0.2), (0.0, 0.0, 0.0))  # heading off
    assert not planner.is_goal_reached((goal_x, 2.0, 0.0), (0.2, 0.0, 0.0))  # still moving


def test_stop_rotate_turns_in_place_at_the_goal() -> None:
    planner = open_planner()
    plan = straight_plan(x1=2.5)
    planner.set_plan(plan)
    # At the goal position, stopped, heading 1 rad off the goal yaw 0: rotate clockwise.
    result = planner.compute((plan[-1, 0], 2.0, 1.0), (0.0, 0.0, 0.0))
    assert result.mode == "stop_rotate"
    assert result.stop_rotate_action == "rotating"
    assert result.valid
    # |delta| = 1 -> clamp to [0.4, 1.0] = 1; accel window |0| + 3.2 * 0.1 = 0.32; sqrt(2 * 3.2 * 1) > 0.32;
    # then at least min_vel_theta 0.4.
    assert result.cmd[0] == 0.0 and result.cmd[1] == 0.0
    assert result.cmd[2] == pytest.approx(-0.4)


def test_check_command_counts_matches_and_mismatches(tmp_path: Path) -> None:
    require_dwa_core()
    source = reference_cases_path()
    if not source.is_file():
        pytest.fail(f"reference file {source} is missing (set HLP_SHARED_DIR)", pytrace=False)
    with source.open() as handle:
        cases = [json.loads(next(handle)) for _ in range(3)]
    cases[1]["expected"]["cost"] = cases[1]["expected"]["cost"] * 2 + 1
    subset = tmp_path / "subset.jsonl"
    subset.write_text("".join(json.dumps(case) + "\n" for case in cases))
    completed = subprocess.run(
        [sys.executable, str(CHECK_SCRIPT), str(subset)],
        capture_output=True,
        text=True,
        env=dict(os.environ),
        check=False,
    )
    lines = completed.stdout.strip().splitlines()
    assert lines[-1] == "matched 2 of 3"
    assert any(line.startswith(cases[1]["id"] + ": cost") for line in lines[:-1])
    assert completed.returncode == 1
