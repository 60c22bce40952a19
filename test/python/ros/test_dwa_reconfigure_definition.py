"""cfg/DWAPlanner.cfg and the core's parameter table must both be DWAPlanner.cfg's, exactly."""

from __future__ import annotations

import math

import dwa_core
import pytest
from hybrid_local_planner.cfg import DWAPlannerConfig

INF = math.inf
INT_MAX = 2**31 - 1
# name: (type, default, min, max) of ROS noetic's DWAPlanner.cfg (with the generic limits block).
EXPECTED = {
    "max_vel_trans": ("double", 0.55, 0, INF),
    "min_vel_trans": ("double", 0.1, 0, INF),
    "max_vel_x": ("double", 0.55, -INF, INF),
    "min_vel_x": ("double", 0.0, -INF, INF),
    "max_vel_y": ("double", 0.1, -INF, INF),
    "min_vel_y": ("double", -0.1, -INF, INF),
    "max_vel_theta": ("double", 1.0, 0, INF),
    "min_vel_theta": ("double", 0.4, 0, INF),
    "acc_lim_x": ("double", 2.5, 0, 20),
    "acc_lim_y": ("double", 2.5, 0, 20),
    "acc_lim_theta": ("double", 3.2, 0, 20),
    "acc_lim_trans": ("double", 0.1, 0, INF),
    "prune_plan": ("bool", False, None, None),
    "xy_goal_tolerance": ("double", 0.1, -INF, INF),
    "yaw_goal_tolerance": ("double", 0.1, -INF, INF),
    "trans_stopped_vel": ("double", 0.1, -INF, INF),
    "theta_stopped_vel": ("double", 0.1, -INF, INF),
    "sim_time": ("double", 1.7, 0, INF),
    "sim_granularity": ("double", 0.025, 0, INF),
    "angular_sim_granularity": ("double", 0.1, 0, INF),
    "path_distance_bias": ("double", 0.6, 0, INF),
    "goal_distance_bias": ("double", 0.8, 0, INF),
    "occdist_scale": ("double", 0.01, 0, INF),
    "twirling_scale": ("double", 0.0, 0, INF),
    "stop_time_buffer": ("double", 0.2, 0, INF),
    "oscillation_reset_dist": ("double", 0.05, 0, INF),
    "oscillation_reset_angle": ("double", 0.2, 0, INF),
    "forward_point_distance": ("double", 0.325, -INF, INF),
    "scaling_speed": ("double", 0.25, 0, INF),
    "max_scaling_factor": ("double", 0.2, 0, INF),
    "vx_samples": ("int", 3, 1, INT_MAX),
    "vy_samples": ("int", 10, 1, INT_MAX),
    "vth_samples": ("int", 20, 1, INT_MAX),
    "use_dwa": ("bool", True, None, None),
    "restore_defaults": ("bool", False, None, None),
}


def cfg_parameters() -> dict[str, dict]:
    params = {}

    def walk(group: dict) -> None:
        for p in group["parameters"]:
            params[p["name"]] = p
        for sub in group["groups"]:
            walk(sub)

    walk(DWAPlannerConfig.config_description)
    return params


def test_cfg_has_exactly_the_dwaplanner_cfg_parameters() -> None:
    assert set(cfg_parameters()) == set(EXPECTED)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_cfg_type_default_and_range(name: str) -> None:
    kind, default, low, high = EXPECTED[name]
    p = cfg_parameters()[name]
    assert p["type"] == kind
    assert p["level"] == 0
    assert DWAPlannerConfig.defaults[name] == default
    if kind != "bool":
        assert DWAPlannerConfig.min[name] == low
        assert DWAPlannerConfig.max[name] == high


def test_core_parameter_table_matches_the_cfg() -> None:
    table = {row["name"]: row for row in dwa_core.parameter_table()}
    for name, (kind, default, low, high) in EXPECTED.items():
        if name == "restore_defaults":
            continue
        row = table[name]
        assert row["type"] == kind, name
        assert row["default"] == default, name
        if kind == "double":
            assert (row["min"], row["max"]) == (low, high), name
        elif kind == "int":
            assert row["min"] == low and row["max"] >= INT_MAX, name
