#!/usr/bin/env python3
"""rostest node: the SAC fault proxy injects each fault as documented, and the service node survives a kill.

The hybrid planner's fault tests rely on test/ros/sac_fault_proxy.py; this test pins its behaviour,
and checks that the real service node, killed, is respawned and answers as before, through the
proxy too.
"""

from __future__ import annotations

import math
import subprocess
import sys
import time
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
from sac_test_support.reference_request import reference_request
from std_msgs.msg import String

from sac_inference.generated_service import service_types

SacCommand, SacCommandRequest, _ = service_types()
DIRECT = "/sac_planner_service/sac_command"
PROXY = "/sac_fault_proxy/sac_command"


class SacFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("sac_fault_checker")
        rospy.wait_for_service(DIRECT, timeout=60.0)
        rospy.wait_for_service(PROXY, timeout=60.0)
        cls.request = SacCommandRequest(**vars(reference_request()))
        cls.fault_pub = rospy.Publisher("/sac_fault_proxy/fault", String, queue_size=1, latch=True)
        cls.active = ""
        rospy.Subscriber("/sac_fault_proxy/active", String, cls.on_active)
        cls.expected = rospy.ServiceProxy(DIRECT, SacCommand)(cls.request)

    @classmethod
    def on_active(cls, msg: String) -> None:
        cls.active = msg.data

    def set_fault(self, name: str) -> None:
        self.fault_pub.publish(String(name))
        deadline = time.monotonic() + 5.0
        while self.active != name and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertEqual(self.active, name, "the proxy did not confirm the fault")

    def call_proxy(self, timeout: float = 10.0):
        rospy.wait_for_service(PROXY, timeout=timeout)
        return rospy.ServiceProxy(PROXY, SacCommand)(self.request)

    def assert_answers_as_the_service(self) -> None:
        reply = self.call_proxy()
        self.assertTrue(reply.success, reply.error_message)
        self.assertAlmostEqual(reply.linear_velocity, self.expected.linear_velocity, places=6)
        self.assertAlmostEqual(reply.angular_velocity, self.expected.angular_velocity, places=6)

    def tearDown(self) -> None:
        self.set_fault("none")
        self.assert_answers_as_the_service()

    def test_nan(self) -> None:
        self.set_fault("nan")
        reply = self.call_proxy()
        self.assertTrue(reply.success and math.isnan(reply.linear_velocity) and math.isnan(reply.angular_velocity))

    def test_garbage(self) -> None:
        self.set_fault("garbage")
        reply = self.call_proxy()
        self.assertTrue(reply.success)
        self.assertEqual((reply.linear_velocity, reply.angular_velocity), (1e9, -1e9))

    def test_refuse(self) -> None:
        self.set_fault("refuse")
        reply = self.call_proxy()
        self.assertFalse(reply.success)
        self.assertEqual(reply.error_message, "fault: refused")

    def test_exception(self) -> None:
        self.set_fault("exception")
        with self.assertRaises(rospy.ServiceException):
            self.call_proxy()

    def test_slow(self) -> None:
        self.set_fault("slow:0.6")
        started = time.monotonic()
        reply = self.call_proxy()
        self.assertGreaterEqual(time.monotonic() - started, 0.6)
        self.assertTrue(reply.success)

    def test_down(self) -> None:
        self.set_fault("down")
        with self.assertRaises((rospy.ServiceException, rospy.ROSException)):
            rospy.wait_for_service(PROXY, timeout=1.0)
            rospy.ServiceProxy(PROXY, SacCommand)(self.request)

    def test_service_node_killed_is_respawned_and_answers_as_before(self) -> None:
        subprocess.run(["rosnode", "kill", "/sac_planner_service"], check=True, capture_output=True, timeout=30)
        refused = False
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and not refused:
            try:
                rospy.ServiceProxy(DIRECT, SacCommand)(self.request)
                time.sleep(0.05)
            except (rospy.ServiceException, rospy.ROSException):
                refused = True
        self.assertTrue(refused, "the service still answered after the node was killed")
        with self.assertRaises((rospy.ServiceException, rospy.ROSException)):
            self.call_proxy(timeout=0.5)  # the proxy stays up and reports the upstream failure
        rospy.wait_for_service(DIRECT, timeout=90.0)
        reply = rospy.ServiceProxy(DIRECT, SacCommand)(self.request)
        self.assertTrue(reply.success, reply.error_message)
        self.assertAlmostEqual(reply.linear_velocity, self.expected.linear_velocity, places=6)


if __name__ == "__main__":
    rostest.rosrun("hybrid_local_planner", "sac_faults", SacFaults)
