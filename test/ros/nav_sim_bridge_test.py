#!/usr/bin/env python3
"""rostest node: checks the nav_sim bridge's topics, tf and response to /cmd_vel."""

import sys
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Empty, Float64


class NavSimBridgeTest(unittest.TestCase):
    """Subscribes like a navigation stack would, drives forward, checks the robot moved."""

    def setUp(self):
        self.odom = []
        self.scans = []
        self.clock = []
        self.costmaps = []
        rospy.Subscriber("/odom", Odometry, self.odom.append)
        rospy.Subscriber("/scan", LaserScan, self.scans.append)
        rospy.Subscriber("/clock", Clock, self.clock.append)
        rospy.Subscriber("/nav_sim_bridge/local_costmap", OccupancyGrid, self.costmaps.append)
        self.offsets = []
        rospy.Subscriber("/nav_sim_bridge/start_offset", Float64, self.offsets.append)
        self.start = rospy.Publisher("/nav_sim_bridge/start", Empty, queue_size=1, latch=True)
        self.cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)

    def wait_for(self, predicate, timeout=30.0):
        deadline = time.monotonic() + timeout
        while not predicate() and time.monotonic() < deadline:
            time.sleep(0.05)
        return predicate()

    def test_topics_and_motion(self):
        self.assertTrue(self.wait_for(lambda: self.odom and self.scans), "no odom/scan while held")
        self.start.publish(Empty())  # the scenario clock starts (as with a move_base goal)
        self.assertTrue(self.wait_for(lambda: self.offsets and self.costmaps), "the bridge did not start")
        scan = self.scans[-1]
        self.assertEqual(len(scan.ranges), 360)
        self.assertAlmostEqual(scan.range_min, 0.4, places=6)
        x0 = self.odom[-1].pose.pose.position.x
        twist = Twist()
        twist.linear.x = 0.4
        start = time.monotonic()
        while time.monotonic() - start < 3.0:
            self.cmd.publish(twist)
            time.sleep(0.1)
        self.assertGreater(self.odom[-1].pose.pose.position.x - x0, 0.5)
        self.assertGreater(self.clock[-1].clock.to_sec(), self.clock[0].clock.to_sec() + 3.0)
        transform = self.tf_buffer.lookup_transform("map", "base_link", rospy.Time(0), rospy.Duration(5.0))
        self.assertAlmostEqual(transform.transform.translation.x, self.odom[-1].pose.pose.position.x, delta=0.2)
        raw = [v & 0xFF for v in self.costmaps[0].data]
        self.assertEqual(max(raw), 254)


if __name__ == "__main__":
    rospy.init_node("nav_sim_bridge_test")
    rostest.rosrun("hybrid_local_planner", "nav_sim_bridge_test", NavSimBridgeTest, sys.argv)
