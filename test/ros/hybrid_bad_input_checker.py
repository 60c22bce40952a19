#!/usr/bin/env python3
"""rostest node: HybridPlannerROS given bad input, one case after another.

Each case must give a defined command (DWA's, or zero with the reason) and a ~mode message that
names it, and the planner must go on cycling: the service missing at start, NaN / absurd /
rejected SAC answers, the service dying later, a plan off the costmap, a costmap of unknown
cells, NaN odometry, and parameters out of range.
"""

from __future__ import annotations

import time
import unittest

import hybrid_fixture
import rospy
import rostest
from harness_fixture import HarnessFixture
from hybrid_mode_recorder import ModeRecorder
from nav_msgs.msg import Odometry
from std_msgs.msg import String

PLANNER = "/harness/HybridPlannerROS"
TIMEOUT = 30.0


class HybridBadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls.fixture = HarnessFixture()
        cls.recorder = ModeRecorder(PLANNER + "/mode")
        cls.behaviour = rospy.Publisher("/sac_planner_service/behaviour", String, queue_size=1, latch=True)
        cls.odom = rospy.Publisher("/odom", Odometry, queue_size=1)
        cls.warnings: list[str] = []
        rospy.Subscriber(PLANNER + "/parameter_warnings", String, lambda m: cls.warnings.append(m.data))
        cls.fixture.publish_tf()
        cls.fixture.stream_grid(hybrid_fixture.grid())
        cls.fixture.plan_pub.publish(hybrid_fixture.plan())

    def next_where(self, predicate, what: str):
        """The first cycle from now on for which predicate holds (fails the test after TIMEOUT)."""
        start = self.recorder.snapshot()[-1].cycle if self.recorder.snapshot() else 0
        msg = self.recorder.wait_for(lambda m: m.cycle > start + 1 and predicate(m), TIMEOUT)
        last = self.recorder.snapshot()[-1:]
        self.assertIsNotNone(msg, f"no cycle with {what}; last: {last}")
        return msg

    def assert_dwa_fallback(self, msg) -> None:
        self.assertEqual(msg.mode, "dwa" if msg.dwa_valid else "stop")
        self.assertEqual(msg.reason, "sac_fallback")
        self.assertTrue(msg.fallback)
        self.assertGreater(msg.fallback_count, 0)
        self.assertNotEqual(msg.sac_message, "")

    def set_sac(self, behaviour: str) -> None:
        self.behaviour.publish(String(data=behaviour))

    def test_1_service_missing_at_start(self) -> None:
        msg = self.next_where(lambda m: m.path_blocked, "a blocked path")
        self.assertEqual(msg.sac_status, "unavailable")
        self.assertIn("/sac_planner_service/sac_command", msg.sac_message)
        self.assert_dwa_fallback(msg)

    def test_2_nan_answer(self) -> None:
        self.set_sac("nan")
        msg = self.next_where(lambda m: m.sac_status == "non_finite", "a non-finite answer")
        self.assert_dwa_fallback(msg)
        self.assertIn("non-finite", msg.sac_message)

    def test_3_absurd_answer_is_clamped(self) -> None:
        self.set_sac("absurd")
        msg = self.next_where(lambda m: m.sac_status == "ok" and m.path_blocked, "an absurd answer")
        self.assertEqual(msg.mode, "sac")
        self.assertEqual(msg.sac_command.linear.x, 1e6)
        self.assertTrue(msg.guard_clamped)
        self.assertLessEqual(abs(msg.command.linear.x), rospy.get_param(PLANNER + "/max_vel_x") + 1e-9)
        self.assertLessEqual(abs(msg.command.angular.z), rospy.get_param(PLANNER + "/max_vel_theta") + 1e-9)
        self.assertNotEqual(msg.guard_reason, "")

    def test_4_rejected_request(self) -> None:
        self.set_sac("reject")
        msg = self.next_where(lambda m: m.sac_status == "rejected", "a rejected request")
        self.assert_dwa_fallback(msg)
        self.assertIn("outside the costmap", msg.sac_message)

    def test_5_good_answer_drives(self) -> None:
        self.set_sac("forward")
        msg = self.next_where(lambda m: m.sac_status == "ok" and m.path_blocked, "a good answer")
        self.assertEqual(msg.mode, "sac")
        self.assertFalse(msg.fallback)
        self.assertAlmostEqual(msg.command.linear.x, 0.2)
        self.assertAlmostEqual(msg.command.angular.z, 0.1)

    def test_6_service_dies_later(self) -> None:
        self.set_sac("absent")
        msg = self.next_where(lambda m: m.sac_status in ("failed", "unavailable") and m.path_blocked, "a lost service")
        self.assert_dwa_fallback(msg)
        self.set_sac("forward")
        self.next_where(lambda m: m.mode == "sac" and m.sac_status == "ok", "SAC back")

    def test_7_nan_odometry_is_ignored(self) -> None:
        odom = Odometry()
        odom.header.frame_id = "odom"
        odom.twist.twist.linear.x = float("nan")
        for _ in range(5):
            odom.header.stamp = rospy.Time.now()
            self.odom.publish(odom)
            time.sleep(0.05)
        msg = self.next_where(lambda m: True, "a cycle after NaN odometry")
        self.assertEqual(msg.mode, "sac")
        self.assertTrue(msg.valid)

    def test_8_plan_off_the_costmap(self) -> None:
        self.addCleanup(lambda: self.fixture.plan_pub.publish(hybrid_fixture.plan()))
        self.fixture.plan_pub.publish(hybrid_fixture.plan(offset=(20.0, 20.0)))
        msg = self.next_where(lambda m: m.waypoint_count == 0, "a plan off the costmap")
        # DWA decides without waypoints; here it has no command either (no plan pose near the robot).
        self.assertIn(msg.reason, ("no_waypoints", "no_command"))
        self.assertIn("no waypoints", msg.message)
        self.assertIn("off the local costmap", msg.message)
        self.assertFalse(msg.clearance_checked)
        if not msg.valid:
            self.assertEqual((msg.command.linear.x, msg.command.angular.z), (0.0, 0.0))
        self.fixture.plan_pub.publish(hybrid_fixture.plan())
        self.next_where(lambda m: m.waypoint_count > 0, "waypoints again")

    def test_9_costmap_of_unknown_cells(self) -> None:
        self.addCleanup(lambda: self.fixture.stream_grid(hybrid_fixture.grid()))
        self.fixture.stream_grid(hybrid_fixture.grid(obstacle=False, unknown=True))
        msg = self.next_where(lambda m: m.clearance_checked and not m.clearance_blocked, "a clear verdict on unknown cells")
        self.assertEqual(msg.reason, "path_clear" if msg.valid else "no_command", msg.message)
        if not msg.valid:
            self.assertEqual(msg.mode, "stop")
            self.assertEqual((msg.command.linear.x, msg.command.angular.z), (0.0, 0.0))
            self.assertNotEqual(msg.message, "")

    def test_parameters_out_of_range(self) -> None:
        deadline = time.monotonic() + TIMEOUT
        while time.monotonic() < deadline and not self.warnings:
            time.sleep(0.1)
        text = self.warnings[-1] if self.warnings else ""
        self.assertIn("filter_window", text)
        self.assertIn("sac_goal_rule 'nearest'", text)
        msg = self.next_where(lambda m: True, "a cycle")
        self.assertEqual(msg.configured_mode, "hybrid")
        self.assertLessEqual(len(msg.blocked_history), 1)
        self.assertEqual(rospy.get_param(PLANNER + "/hybrid/filter_window"), 1)


if __name__ == "__main__":
    rospy.init_node("hybrid_bad_input_checker")
    rostest.rosrun("hybrid_local_planner", "hybrid_bad_input", HybridBadInput)
