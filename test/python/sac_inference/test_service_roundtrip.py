"""Round trip through a real ROS master and the service node process, on loopback."""

from __future__ import annotations

import copy
import math
import shutil
from pathlib import Path

import pytest
from sac_test_support.reference_request import reference_command, reference_request
from sac_test_support.ros_loopback import ServiceLoopback

from sac_inference.generated_service import service_types
from sac_inference.policy import load_policy

pytestmark = pytest.mark.skipif(shutil.which("rosmaster") is None, reason="ROS 1 (rosmaster) not installed")


def test_round_trip_matches_in_process_policy_and_survives_bad_requests(random_model: Path) -> None:
    _, request_type, _ = service_types()
    policy = load_policy(random_model)
    request = reference_request()
    expected_v, expected_w = reference_command(policy, request)
    with ServiceLoopback(random_model) as loopback:
        call = loopback.proxy()
        reply = call(request_type(**vars(request)))
        assert reply.success, reply.error_message
        assert reply.linear_velocity == pytest.approx(expected_v, abs=1e-5)
        assert reply.angular_velocity == pytest.approx(expected_w, abs=1e-5)
        assert reply.model_id == policy.model_id
        bad = copy.copy(request)
        bad.robot_yaw = math.nan
        rejected = call(request_type(**vars(bad)))
        assert not rejected.success and "robot_yaw must be finite" in rejected.error_message
        short = copy.copy(request)
        short.costmap_data = request.costmap_data[:-5]
        rejected = call(request_type(**vars(short)))
        assert not rejected.success and "costmap_data has 14395 values" in rejected.error_message
        assert loopback.node_alive()
        assert call(request_type(**vars(request))).linear_velocity == pytest.approx(expected_v, abs=1e-5)
