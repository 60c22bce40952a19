#!/usr/bin/env python3
"""rostest node: calls the SACPlanner service and compares with the policy run in-process."""

import copy
import math
import sys
import unittest
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
try:
    import sac_inference  # noqa: F401
except ImportError:
    sys.path.insert(0, str(REPO_ROOT))
sys.path.insert(0, str(REPO_ROOT / "test" / "support"))

import rospy
import rostest
from sac_test_support.reference_request import reference_command, reference_request

from sac_inference.generated_service import service_types
from sac_inference.policy import load_policy

SacCommand, SacCommandRequest, _ = service_types()


def to_ros(request) -> SacCommandRequest:
    """Copy a CommandRequest into the generated request type."""
    return SacCommandRequest(**vars(request))


class SacServiceTest(unittest.TestCase):
    """Round trips through the running service."""

    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("sac_service_checker")
        name = rospy.get_param("~service_name", "sac_planner_service/sac_command")
        rospy.wait_for_service(name, timeout=60.0)
        cls.call = rospy.ServiceProxy(name, SacCommand)
        cls.policy = load_policy()

    def test_known_costmap_matches_in_process_policy(self) -> None:
        request = reference_request()
        reply = self.call(to_ros(request))
        self.assertTrue(reply.success, reply.error_message)
        v, w = reference_command(self.policy, request)
        self.assertAlmostEqual(reply.linear_velocity, v, delta=1e-5)
        self.assertAlmostEqual(reply.angular_velocity, w, delta=1e-5)
        self.assertEqual(reply.model_id, self.policy.model_id)
        self.assertGreater(reply.inference_time_s, 0.0)

    def _rejected(self, request, expected_words: str) -> None:
        reply = self.call(to_ros(request))
        self.assertFalse(reply.success)
        self.assertIn(expected_words, reply.error_message)
        self.assertEqual((reply.linear_velocity, reply.angular_velocity), (0.0, 0.0))

    def test_bad_requests_get_error_responses_and_node_survives(self) -> None:
        base = reference_request()
        short = copy.copy(base)
        short.costmap_data = base.costmap_data[:-1]
        self._rejected(short, "costmap_data has")
        for field in ("robot_x", "robot_yaw", "goal_x", "goal_y"):
            bad = copy.copy(base)
            setattr(bad, field, math.nan)
            self._rejected(bad, field)
        far = copy.copy(base)
        far.goal_x = 100.0
        self._rejected(far, "outside the costmap")
        zero = copy.copy(base)
        zero.costmap_resolution = 0.0
        self._rejected(zero, "costmap_resolution")
        self.assertTrue(self.call(to_ros(base)).success)


if __name__ == "__main__":
    rostest.rosrun("hybrid_local_planner", "sac_service_checker", SacServiceTest)
