#!/usr/bin/env python3
"""rostest node: DWAPlannerROS, loaded in the harness by its pluginlib name, drives the point robot to the goal."""

from __future__ import annotations

import itertools
import math
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import String

# An L-shaped plan in odom: 2 m ahead, then 1.5 m to the left; the goal faces +y.
WAYPOINTS = [(0.0, 0.0), (2.0, 0.0), (2.0, 1.5)]
GOAL_YAW = math.pi / 2
XY_TOLERANCE = 0.15
YAW_TOLERANCE = 0.2


def l_shaped_plan(step: float = 0.05) -> Path:
    path = Path()
    path.header.frame_id = "odom"
    for (x0, y0), (x1, y1) in itertools.pairwise(WAYPOINTS):
        n = round(math.hypot(x1 - x0, y1 - y0) / step)
        yaw = math.atan2(y1 - y0, x1 - x0)
        for i in range(n):
            p = PoseStamped()
            p.header.frame_id = "odom"
            p.pose.position.x = x0 + (x1 - x0) * i / n
            p.pose.position.y = y0 + (y1 - y0) * i / n
            p.pose.orientation.z, p.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            path.poses.append(p)
    last = PoseStamped()
    last.header.frame_id = "odom"
    last.pose.position.x, last.pose.position.y = WAYPOINTS[-1]
    last.pose.orientation.z, last.pose.orientation.w = math.sin(GOAL_YAW / 2), math.cos(GOAL_YAW / 2)
    path.poses.append(last)
    return path


class DwaDrivesToGoal(unittest.TestCase):
    def setUp(self) -> None:
        self.lock = threading.Lock()
        self.state = ""
        self.odom: Odometry | None = None
        self.local_plans = 0
        self.global_plans = 0
        rospy.Subscriber("/harness/state", String, self.on_state)
        rospy.Subscriber("odom", Odometry, self.on_odom)
        rospy.Subscriber("/harness/DWAPlannerROS/local_plan", Path, self.on_local_plan)
        rospy.Subscriber("/harness/DWAPlannerROS/global_plan", Path, self.on_global_plan)
        self.plan_pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)

    def on_state(self, msg: String) -> None:
        with self.lock:
            self.state = msg.data

    def on_odom(self, msg: Odometry) -> None:
        with self.lock:
            self.odom = msg

    def on_local_plan(self, msg: Path) -> None:
        with self.lock:
            self.local_plans += bool(msg.poses)

    def on_global_plan(self, msg: Path) -> None:
        with self.lock:
            self.global_plans += bool(msg.poses)

    def test_reaches_the_goal_along_the_plan(self) -> None:
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline and not self.state.startswith("idle"):
            time.sleep(0.1)
        self.assertTrue(self.state.startswith("idle"), f"harness not ready: {self.state!r}")
        self.plan_pub.publish(l_shaped_plan())
        max_deviation = 0.0
        deadline = time.monotonic() + 60.0
        while time.monotonic() < deadline and self.state != "goal_reached":
            with self.lock:
                odom = self.odom
            if odom is not None:
                x, y = odom.pose.pose.position.x, odom.pose.pose.position.y
                # distance to the L: the first leg (y = 0, 0 <= x <= 2) or the second (x = 2, 0 <= y <= 1.5)
                d1 = math.hypot(x - min(max(x, 0.0), 2.0), y)
                d2 = math.hypot(x - 2.0, y - min(max(y, 0.0), 1.5))
                max_deviation = max(max_deviation, min(d1, d2))
            time.sleep(0.05)
        self.assertEqual(self.state, "goal_reached", f"goal not reached in 60 s; last state {self.state!r}")
        pos = self.odom.pose.pose
        yaw = 2 * math.atan2(pos.orientation.z, pos.orientation.w)
        self.assertLessEqual(math.hypot(pos.position.x - 2.0, pos.position.y - 1.5), XY_TOLERANCE + 0.02)
        self.assertLessEqual(abs(math.atan2(math.sin(yaw - GOAL_YAW), math.cos(yaw - GOAL_YAW))), YAW_TOLERANCE + 0.02)
        self.assertLess(max_deviation, 0.5, f"strayed {max_deviation:.2f} m from the plan")
        self.assertGreater(self.local_plans, 5, "local_plan never published")
        self.assertGreater(self.global_plans, 5, "global_plan never published")


if __name__ == "__main__":
    rospy.init_node("dwa_goal_checker")
    rostest.rosrun("hybrid_local_planner", "dwa_drives_to_goal", DwaDrivesToGoal)
