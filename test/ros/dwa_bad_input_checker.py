#!/usr/bin/env python3
"""rostest node: DWAPlannerROS clamps out-of-range parameters with a warning and stops on bad input."""

from __future__ import annotations

import math
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry, Path
from rosgraph_msgs.msg import Log
from std_msgs.msg import String


def straight_plan(x0: float, y0: float, length: float = 1.0) -> Path:
    path = Path()
    path.header.frame_id = "odom"
    for i in range(21):
        p = PoseStamped()
        p.header.frame_id = "odom"
        p.pose.position.x = x0 + length * i / 20
        p.pose.position.y = y0
        p.pose.orientation.w = 1.0
        path.poses.append(p)
    return path


class DwaBadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls.lock = threading.Lock()
        cls.state = ""
        cls.cmd: Twist | None = None
        cls.logs: list[str] = []
        rospy.Subscriber("/rosout_agg", Log, cls.on_log)
        rospy.Subscriber("/rosout", Log, cls.on_log)
        rospy.Subscriber("/harness/state", String, cls.on_state)
        rospy.Subscriber("cmd_vel", Twist, cls.on_cmd)
        cls.plan_pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)
        cls.odom_pub = rospy.Publisher("odom", Odometry, queue_size=10)

    @classmethod
    def on_log(cls, msg: Log) -> None:
        with cls.lock:
            cls.logs.append(msg.msg)

    @classmethod
    def on_state(cls, msg: String) -> None:
        with cls.lock:
            cls.state = msg.data

    @classmethod
    def on_cmd(cls, msg: Twist) -> None:
        with cls.lock:
            cls.cmd = msg

    def wait_for(self, predicate, timeout: float = 20.0) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if predicate():
                return True
            time.sleep(0.05)
        return predicate()

    def test_1_out_of_range_parameters_are_clamped_with_a_warning(self) -> None:
        # dynamic_reconfigure writes the clamped values back one by one: wait for both.
        self.assertTrue(
            self.wait_for(
                lambda: rospy.get_param("/harness/DWAPlannerROS/acc_lim_x", None) == 20.0
                and rospy.get_param("/harness/DWAPlannerROS/vx_samples", None) == 1
            ),
            "clamped values not written back",
        )
        report = rospy.wait_for_message("/harness/DWAPlannerROS/parameter_warnings", String, timeout=20.0).data
        lines = report.splitlines()
        self.assertEqual(len(lines), 3, report)
        self.assertTrue(any("acc_lim_x = 50 is outside its range [0, 20]; it is clamped to 20" in m for m in lines), report)
        self.assertTrue(any("vx_samples = 0 is outside its range [1, " in m for m in lines), report)
        self.assertTrue(any("max_rot_vel is a deprecated name" in m for m in lines), report)

    def test_2_plan_off_the_costmap_gives_zero_velocity_and_a_reason(self) -> None:
        self.plan_pub.publish(straight_plan(50.0, 50.0))
        self.assertTrue(self.wait_for(lambda: self.state.startswith("planner_failed")), self.state)
        self.assertTrue(self.wait_for(lambda: any("no pose of the global plan lies within" in m for m in self.logs)))
        cmd = self.cmd
        self.assertEqual((cmd.linear.x, cmd.linear.y, cmd.angular.z), (0.0, 0.0, 0.0))

    def test_3_malformed_odometry_is_dropped_and_planning_goes_on(self) -> None:
        bad = Odometry()
        bad.header.frame_id = "odom"
        bad.twist.twist.linear.x = math.nan
        for _ in range(5):
            self.odom_pub.publish(bad)
            time.sleep(0.05)
        self.assertTrue(self.wait_for(lambda: any("non-finite twist" in m for m in self.logs)), "NaN odometry not reported")
        self.plan_pub.publish(straight_plan(0.0, 0.0))
        self.assertTrue(self.wait_for(lambda: self.state == "running"), self.state)
        self.assertTrue(self.wait_for(lambda: self.cmd is not None and self.cmd.linear.x > 0.0))


if __name__ == "__main__":
    rospy.init_node("dwa_bad_input_checker")
    rostest.rosrun("hybrid_local_planner", "dwa_bad_input", DwaBadInput)
