#!/usr/bin/env python3
"""A point robot for rostests: integrates cmd_vel, publishes odom + tf and a rolling raw-cost grid.

Parameters (private): ~rate (Hz, 50), ~cmd_timeout (s, 0.5), ~grid_size_m (6.0), ~resolution (0.05),
~boxes: list of [x0, y0, x1, y1] lethal boxes in odom, inflated with costmap_2d's formula,
~publish_tf (true): broadcast odom -> base_link (false when test/ros/fault_relay.py broadcasts it).
"""

from __future__ import annotations

import math
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry

from hlp_common.costs import LETHAL_OBSTACLE
from hlp_common.inflation import InflationParams, inflate


class PointRobot:
    """Unicycle-with-strafe kinematics driven by the latest command."""

    def __init__(self) -> None:
        self.rate = rospy.get_param("~rate", 50.0)
        self.cmd_timeout = rospy.get_param("~cmd_timeout", 0.5)
        self.grid_size = rospy.get_param("~grid_size_m", 6.0)
        self.resolution = rospy.get_param("~resolution", 0.05)
        self.boxes = rospy.get_param("~boxes", [])
        self.publish_tf = rospy.get_param("~publish_tf", True)
        self.x, self.y, self.yaw = 0.0, 0.0, 0.0
        self.cmd = Twist()
        self.cmd_time = rospy.Time(0)
        self.lock = threading.Lock()
        self.tf = tf2_ros.TransformBroadcaster()
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=1)
        self.grid_pub = rospy.Publisher("costmap", OccupancyGrid, queue_size=1)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)

    def on_cmd(self, msg: Twist) -> None:
        with self.lock:
            self.cmd = msg
            self.cmd_time = rospy.Time.now()

    def step(self, dt: float) -> Twist:
        with self.lock:
            cmd = self.cmd if (rospy.Time.now() - self.cmd_time).to_sec() <= self.cmd_timeout else Twist()
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        self.x += (cmd.linear.x * c - cmd.linear.y * s) * dt
        self.y += (cmd.linear.x * s + cmd.linear.y * c) * dt
        self.yaw = math.atan2(math.sin(self.yaw + cmd.angular.z * dt), math.cos(self.yaw + cmd.angular.z * dt))
        return cmd

    def publish_state(self, cmd: Twist) -> None:
        now = rospy.Time.now()
        t = TransformStamped()
        t.header.stamp = now
        t.header.frame_id = "odom"
        t.child_frame_id = "base_link"
        t.transform.translation.x, t.transform.translation.y = self.x, self.y
        t.transform.rotation.z, t.transform.rotation.w = math.sin(self.yaw / 2), math.cos(self.yaw / 2)
        if self.publish_tf:
            self.tf.sendTransform(t)
        odom = Odometry()
        odom.header = t.header
        odom.child_frame_id = "base_link"
        odom.pose.pose.position.x, odom.pose.pose.position.y = self.x, self.y
        odom.pose.pose.orientation = t.transform.rotation
        odom.twist.twist = cmd
        self.odom_pub.publish(odom)

    def publish_grid(self) -> None:
        cells = round(self.grid_size / self.resolution)
        ox = math.floor((self.x - self.grid_size / 2) / self.resolution) * self.resolution
        oy = math.floor((self.y - self.grid_size / 2) / self.resolution) * self.resolution
        costs = np.zeros((cells, cells), dtype=np.uint8)
        centres = ox + (np.arange(cells) + 0.5) * self.resolution, oy + (np.arange(cells) + 0.5) * self.resolution
        for x0, y0, x1, y1 in self.boxes:
            in_x = (centres[0] >= x0) & (centres[0] <= x1)
            in_y = (centres[1] >= y0) & (centres[1] <= y1)
            costs[np.ix_(in_y, in_x)] = LETHAL_OBSTACLE
        costs = inflate(costs, self.resolution, InflationParams(inscribed_radius=0.225, inflation_radius=0.55))
        grid = OccupancyGrid()
        grid.header.stamp = rospy.Time.now()
        grid.header.frame_id = "odom"
        grid.info.width = grid.info.height = cells
        grid.info.resolution = self.resolution
        grid.info.origin.position.x, grid.info.origin.position.y = ox, oy
        grid.info.origin.orientation.w = 1.0
        grid.data = costs.astype(np.int8).ravel().tolist()
        self.grid_pub.publish(grid)

    def run(self) -> None:
        rate = rospy.Rate(self.rate)
        ticks_per_grid = max(1, int(self.rate / 5))
        tick = 0
        last = rospy.Time.now()
        while not rospy.is_shutdown():
            now = rospy.Time.now()
            cmd = self.step((now - last).to_sec())
            last = now
            self.publish_state(cmd)
            if tick % ticks_per_grid == 0:
                self.publish_grid()
            tick += 1
            rate.sleep()


if __name__ == "__main__":
    rospy.init_node("point_robot_sim")
    try:
        PointRobot().run()
    except rospy.ROSInterruptException:
        pass
