"""The hybrid's launch, config and RViz files refer to what exists and agree with cfg/HybridPlanner.cfg."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml
from hybrid_local_planner.cfg import HybridPlannerConfig

REPO_ROOT = Path(__file__).resolve().parents[3]
PLANNER_TOPICS = {"mode", "waypoints", "clearance_path", "blocked_point", "sac_goal", "global_plan", "local_plan"}
LAUNCH_FILES = ["hybrid_sim_demo.launch", "move_base_hybrid.launch", "run_scenario.launch"]
FIND = re.compile(r"\$\(find hybrid_local_planner\)/([^\s\"]+)")


def test_hybrid_yaml_holds_cfg_parameters_at_their_defaults() -> None:
    values = yaml.safe_load((REPO_ROOT / "config" / "hybrid.yaml").read_text())
    assert values, "config/hybrid.yaml is empty"
    for name, value in values.items():
        assert name in HybridPlannerConfig.defaults, f"{name} is not a HybridPlanner.cfg parameter"
        assert HybridPlannerConfig.defaults[name] == value, name
    # Everything but the mode (which SACPlannerROS would refuse) and the button is written out.
    assert set(HybridPlannerConfig.defaults) - set(values) == {"mode", "restore_defaults"}


@pytest.mark.parametrize("launch", LAUNCH_FILES)
def test_launch_files_refer_to_files_that_exist(launch: str) -> None:
    text = (REPO_ROOT / "launch" / launch).read_text()
    ET.fromstring(text)
    for relative in FIND.findall(text):
        assert (REPO_ROOT / relative).exists(), f"{launch}: {relative} does not exist"


def test_demo_feeds_the_harness_from_the_simulator() -> None:
    root = ET.parse(REPO_ROOT / "launch" / "hybrid_sim_demo.launch").getroot()
    harness = next(n for n in root.iter("node") if n.get("type") == "local_planner_harness")
    params = {p.get("name"): p.get("value") for p in harness.findall("param")}
    assert params["plan_topic"] == "/nav_sim_bridge/plan"
    assert params["local_costmap/costmap_topic"] == "/nav_sim_bridge/local_costmap"
    assert params["base_local_planner"] == "hybrid_local_planner/$(arg planner)"


def test_rviz_shows_every_planner_topic() -> None:
    config = yaml.safe_load((REPO_ROOT / "rviz" / "hybrid.rviz").read_text())
    topics = {d.get("Topic") for d in config["Visualization Manager"]["Displays"]}
    shown = {t.rsplit("/", 1)[1] for t in topics if t and t.startswith("/move_base/HybridPlannerROS/")}
    assert shown == PLANNER_TOPICS - {"mode"}
    assert "/move_base/local_costmap/costmap" in topics


def test_plugins_are_exported() -> None:
    root = ET.parse(REPO_ROOT / "hybrid_local_planner_plugins.xml").getroot()
    names = {c.get("name") for c in root.iter("class")}
    assert {"hybrid_local_planner/HybridPlannerROS", "hybrid_local_planner/SACPlannerROS"} <= names


def test_move_base_launch_loads_parameters_under_the_name_move_base_gives_the_plugin() -> None:
    # move_base initialises the local planner with the class name after the package prefix
    # (hybrid_local_planner/HybridPlannerROS -> HybridPlannerROS), so its parameters must live
    # under move_base/<that name>/.
    root = ET.parse(REPO_ROOT / "launch" / "move_base_hybrid.launch").getroot()
    move_base = next(n for n in root.iter("node") if n.get("pkg") == "move_base")
    params = {p.get("name"): p.get("value") for p in move_base.findall("param")}
    assert params["base_local_planner"] == "hybrid_local_planner/$(arg planner)"
    loads = {Path(r.get("file")).name: r.get("ns") for r in move_base.findall("rosparam")}
    assert loads["dwa_jackal.yaml"] == "$(arg planner)"
    assert loads["hybrid.yaml"] == "$(arg planner)/hybrid"
    assert loads["move_base_jackal.yaml"] is None
    # The mode argument reaches only the hybrid (SACPlannerROS warns about a mode parameter).
    mode = next(p for p in move_base.findall("param") if p.get("name") == "$(arg planner)/hybrid/mode")
    assert mode.get("value") == "$(arg mode)"
    assert "'HybridPlannerROS'" in mode.get("if", "")


def test_move_base_launch_passes_only_arguments_the_bridge_launch_declares() -> None:
    root = ET.parse(REPO_ROOT / "launch" / "move_base_hybrid.launch").getroot()
    bridge = ET.parse(REPO_ROOT / "launch" / "nav_sim_bridge.launch").getroot()
    declared = {a.get("name") for a in bridge.findall("arg")}
    include = next(i for i in root.iter("include") if i.get("file").endswith("nav_sim_bridge.launch"))
    passed = {a.get("name") for a in include.findall("arg")}
    assert passed <= declared, passed - declared
    # The simulator's pace and time limit are the user's to set (a loaded machine needs a slower clock).
    assert {"scenario", "seed", "real_time_factor", "time_limit"} <= passed
    own = {a.get("name") for a in root.findall("arg")}
    assert passed <= own


def test_run_scenario_launch_sets_only_parameters_the_bridge_reads() -> None:
    from nav_sim.ros_bridge import PARAMETERS

    root = ET.parse(REPO_ROOT / "launch" / "run_scenario.launch").getroot()
    bridge = next(n for n in root.iter("node") if n.get("type") == "nav_sim_bridge")
    names = [p.get("name") for p in bridge.iter("param")] + [p.get("param") for p in bridge.iter("rosparam")]
    assert names and set(names) <= set(PARAMETERS), set(names) - set(PARAMETERS)
    assert "lock_step" in names and "exit_on_outcome" in names
