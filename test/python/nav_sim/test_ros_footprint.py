"""The footprints the ROS launch files give the costmap are the simulator's, corner for corner.

DWA's footprint check walks each edge of the polygon from one corner to the next, cell by cell;
the cells of a line depend on its direction, so the same rectangle listed clockwise or from
another corner can accept a trajectory that the simulator's rejects (a lock-step C1 run through
ROS once left the in-process run at 8.0 s this way).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

from nav_sim.robot import JACKAL_FOOTPRINT

REPO_ROOT = Path(__file__).resolve().parents[3]
HARNESS_LAUNCHES = ["run_scenario.launch", "hybrid_sim_demo.launch"]


@pytest.mark.parametrize("launch", HARNESS_LAUNCHES)
def test_harness_launch_footprint_is_the_simulators_in_order(launch: str) -> None:
    root = ET.parse(REPO_ROOT / "launch" / launch).getroot()
    values = [p.get("value") for p in root.iter("param") if p.get("name") == "local_costmap/footprint"]
    assert values, f"{launch} sets no local_costmap/footprint"
    for value in values:
        np.testing.assert_array_equal(np.array(yaml.safe_load(value), dtype=np.float64), JACKAL_FOOTPRINT)


def test_simulator_move_base_costmaps_use_the_simulators_footprint_in_order() -> None:
    common = yaml.safe_load((REPO_ROOT / "config" / "move_base" / "costmap_common.yaml").read_text())
    np.testing.assert_array_equal(np.array(common["footprint"], dtype=np.float64), JACKAL_FOOTPRINT)

