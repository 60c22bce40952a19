#!/usr/bin/env python3
"""rostest node: HybridPlannerROS with another nav_core planner (the probe plugin) as its classical side.

The probe's command reports what it was given (plan size in linear.x, robot yaw in angular.z):
the hybrid must hand it move_base's plan, publish its command, and stop with its reason when it
finds none.
"""

from __future__ import annotations

import unittest

import hybrid_fixture
import rospy
import rostest
from harness_fixture import ROBOT_YAW, HarnessFixture
from hybrid_mode_recorder import ModeRecorder

PLANNER = "/harness/HybridPlannerROS"


class HybridWrapsPlugin(unittest.TestCase):
    def test_the_wrapped_planner_drives(self) -> None:
        fixture = HarnessFixture()
        recorder = ModeRecorder(PLANNER + "/mode")
        fixture.publish_tf()
        fixture.stream_grid(hybrid_fixture.grid(obstacle=False))
        plan = hybrid_fixture.plan()
        fixture.plan_pub.publish(plan)

        msg = recorder.wait_for(lambda m: m.dwa_valid, 30.0)
        self.assertIsNotNone(msg, f"the wrapped planner never answered; last: {recorder.snapshot()[-1:]}")
        self.assertEqual((msg.mode, msg.reason, msg.configured_mode), ("dwa", "forced_dwa", "dwa"))
        self.assertEqual(msg.dwa_command.linear.x, len(plan.poses))
        self.assertAlmostEqual(msg.dwa_command.angular.z, ROBOT_YAW, places=5)
        self.assertEqual(msg.command, msg.dwa_command)
        self.assertGreater(msg.waypoint_count, 0)
        self.assertTrue(fixture.wait_for(lambda: fixture.latest_cmd().linear.x == len(plan.poses), 5.0))

        rospy.set_param(PLANNER + "/ProbePlanner/fail", True)
        last = recorder.snapshot()[-1].cycle
        msg = recorder.wait_for(lambda m: m.cycle > last and not m.dwa_valid, 30.0)
        self.assertIsNotNone(msg)
        self.assertEqual((msg.mode, msg.reason, msg.valid), ("stop", "no_command", False))
        self.assertIn("ProbePlanner found no valid command", msg.message)
        self.assertEqual((msg.command.linear.x, msg.command.angular.z), (0.0, 0.0))


if __name__ == "__main__":
    rospy.init_node("hybrid_wraps_plugin_checker")
    rostest.rosrun("hybrid_local_planner", "hybrid_wraps_plugin", HybridWrapsPlugin)
