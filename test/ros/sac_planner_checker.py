#!/usr/bin/env python3
"""rostest node: SACPlannerROS, loaded by its pluginlib name, lets SAC drive on a clear path too.

Without a usable answer it stops (SAC alone has no classical fallback) and ~mode says why; the
hybrid/mode parameter is ignored with a warning.
"""

from __future__ import annotations

import time
import unittest

import hybrid_fixture
import rospy
import rostest
from harness_fixture import HarnessFixture
from hybrid_mode_recorder import ModeRecorder
from std_msgs.msg import String

PLANNER = "/harness/SACPlannerROS"


class SacPlannerAlone(unittest.TestCase):
    def test_sac_drives_and_stops_without_an_answer(self) -> None:
        fixture = HarnessFixture()
        recorder = ModeRecorder(PLANNER + "/mode")
        warnings: list[str] = []
        rospy.Subscriber(PLANNER + "/parameter_warnings", String, lambda m: warnings.append(m.data))
        behaviour = rospy.Publisher("/sac_planner_service/behaviour", String, queue_size=1, latch=True)
        fixture.publish_tf()
        fixture.stream_grid(hybrid_fixture.grid(obstacle=False))
        fixture.plan_pub.publish(hybrid_fixture.plan())

        msg = recorder.wait_for(lambda m: m.sac_status == "ok", 30.0)
        self.assertIsNotNone(msg, f"SAC never answered; last: {recorder.snapshot()[-1:]}")
        self.assertEqual(msg.configured_mode, "sac")
        self.assertFalse(msg.clearance_blocked)
        self.assertEqual((msg.mode, msg.reason), ("sac", "forced_sac"))
        self.assertAlmostEqual(msg.command.linear.x, 0.2)
        self.assertAlmostEqual(msg.command.angular.z, 0.1)
        self.assertGreaterEqual(msg.sac_goal_index, 0)
        self.assertTrue(fixture.wait_for(lambda: abs(fixture.latest_cmd().linear.x - 0.2) < 1e-9, 5.0))

        behaviour.publish(String(data="absent"))
        last = recorder.snapshot()[-1].cycle
        msg = recorder.wait_for(lambda m: m.cycle > last and m.sac_status in ("failed", "unavailable"), 30.0)
        self.assertIsNotNone(msg, "the lost service was not noticed")
        self.assertEqual((msg.mode, msg.reason), ("stop", "sac_fallback"))
        self.assertEqual((msg.command.linear.x, msg.command.angular.z), (0.0, 0.0))
        self.assertTrue(msg.fallback)
        self.assertNotEqual(msg.message, "")
        time.sleep(0.5)
        self.assertTrue(fixture.is_zero(fixture.latest_cmd()))
        self.assertTrue(any("is ignored" in w and "hybrid/mode" in w for w in warnings), warnings)


if __name__ == "__main__":
    rospy.init_node("sac_planner_checker")
    rostest.rosrun("hybrid_local_planner", "sac_planner", SacPlannerAlone)
