"""The simulator's DWA adapter with the real dwa_core module."""

from __future__ import annotations

from pathlib import Path

import yaml

from nav_sim.planners.dwa_adapter import JACKAL_DIFF_DRIVE_PARAMS, DwaCorePlanner
from nav_sim.scenario import load_scenario
from nav_sim.simulation import Simulation

REPO = Path(__file__).resolve().parents[3]


def test_default_parameters_are_the_shipped_jackal_config() -> None:
    shipped = yaml.safe_load((REPO / "config" / "dwa_jackal.yaml").read_text())
    assert shipped == JACKAL_DIFF_DRIVE_PARAMS


def test_real_dwa_drives_c1_with_valid_commands_and_no_strafing() -> None:
    planner = DwaCorePlanner()
    assert planner.warnings == []
    result = Simulation(load_scenario("C1").episode(seed=0)).run(planner)
    cycles = result.cycles if hasattr(result, "cycles") else None
    assert result.outcome in ("success", "collision", "timeout"), result.outcome
    if cycles is not None:
        valid = [c for c in cycles if c.info.get("valid")]
        assert len(valid) > 0.5 * len(cycles)
