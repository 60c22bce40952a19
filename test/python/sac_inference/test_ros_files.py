"""The launch file, the rostest file and the service definition refer to files that exist and agree."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

from sac_inference.generated_service import service_types
from sac_inference.service_handler import CommandReply, CommandRequest

REPO_ROOT = Path(__file__).resolve().parents[3]


def test_launch_file_starts_the_node_script() -> None:
    root = ET.parse(REPO_ROOT / "launch" / "sac_service.launch").getroot()
    node = root.find("node")
    assert node is not None and node.get("pkg") == "hybrid_local_planner"
    script = REPO_ROOT / "scripts" / node.get("type")
    assert script.is_file() and os.access(script, os.X_OK)
    assert {p.get("name") for p in node.findall("param")} == {"model_path", "card_path", "service_name", "torch_threads"}


def test_rostest_file_runs_an_executable_checker() -> None:
    root = ET.parse(REPO_ROOT / "test" / "ros" / "sac_service.test").getroot()
    assert root.find("include").get("file").endswith("/launch/sac_service.launch")
    test = root.find("test")
    checker = REPO_ROOT / "test" / "ros" / test.get("type")
    assert checker.is_file() and os.access(checker, os.X_OK)
    assert test.find("param").get("value") == "sac_planner_service/sac_command"


def test_service_fields_match_the_plain_mirrors() -> None:
    service, request_type, response_type = service_types()
    assert service._type == "hybrid_local_planner/SacCommand"
    assert list(request_type.__slots__) == list(CommandRequest.__dataclass_fields__)
    assert set(response_type.__slots__) == set(CommandReply.__dataclass_fields__)
