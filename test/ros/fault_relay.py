#!/usr/bin/env python3
"""rostest tool: relays a simulated robot's odometry, tf and costmap to a planner, injecting faults on demand.

The simulator publishes on ``sim/odom`` and ``sim/costmap`` (with its own tf broadcast turned off);
this node republishes them on ``odom`` and ``costmap`` and broadcasts ``odom -> base_link`` from the
odometry pose. A fault is set by publishing its name on ``~fault`` (std_msgs/String); ``none`` ends
it. The active fault is echoed, latched, on ``~active``. Planner-agnostic: the same relay serves any
nav_core plugin in local_planner_harness or move_base.

Faults:
  none              relay everything unchanged
  costmap_stop      stop relaying the costmap (it goes stale)
  costmap_garbage   relay grids whose data is one cell short of width * height
  odom_stop         stop relaying odometry (tf goes on)
  odom_nan          relay odometry with a NaN twist and pose
  tf_stop           stop broadcasting odom -> base_link
  tf_jump           broadcast odom -> base_link shifted by ~jump (default [1.5, 0.8, 1.0]: x m, y m, yaw rad)
"""

from __future__ import annotations

import copy
import math
import threading

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import OccupancyGrid, Odometry
from std_msgs.msg import String

FAULTS = ("none", "costmap_stop", "costmap_garbage", "odom_stop", "odom_nan", "tf_stop", "tf_jump")


class FaultRelay:
    """Republishes odometry, tf and costmap, altered by the active fault."""

    def __init__(self) -> None:
        self.jump = [float(v) for v in rospy.get_param("~jump", [1.5, 0.8, 1.0])]
        self.lock = threading.Lock()
        self.fault = "none"
        self.tf = tf2_ros.TransformBroadcaster()
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=5)
        self.grid_pub = rospy.Publisher("costmap", OccupancyGrid, queue_size=1)
        self.active_pub = rospy.Publisher("~active", String, queue_size=1, latch=True)
        self.active_pub.publish(String(self.fault))
        rospy.Subscriber("~fault", String, self.on_fault)
        rospy.Subscriber("sim/odom", Odometry, self.on_odom)
        rospy.Subscriber("sim/costmap", OccupancyGrid, self.on_grid)

    def on_fault(self, msg: String) -> None:
        if msg.data not in FAULTS:
            rospy.logerr("fault_relay: unknown fault %r; known: %s", msg.data, ", ".join(FAULTS))
            return
        with self.lock:
            self.fault = msg.data
        rospy.loginfo("fault_relay: fault %s", msg.data)
        self.active_pub.publish(String(msg.data))

    def current(self) -> str:
        with self.lock:
            return self.fault

    def on_odom(self, msg: Odometry) -> None:
        fault = self.current()
        if fault != "tf_stop":
            self.tf.sendTransform(self.transform(msg, shifted=fault == "tf_jump"))
        if fault == "odom_stop":
            return
        if fault == "odom_nan":
            msg = copy.deepcopy(msg)
            msg.twist.twist.linear.x = msg.twist.twist.angular.z = math.nan
            msg.pose.pose.position.x = math.nan
        self.odom_pub.publish(msg)

    def transform(self, odom: Odometry, shifted: bool) -> TransformStamped:
        t = TransformStamped()
        t.header.stamp = odom.header.stamp
        t.header.frame_id = odom.header.frame_id or "odom"
        t.child_frame_id = odom.child_frame_id or "base_link"
        q = odom.pose.pose.orientation
        x, y = odom.pose.pose.position.x, odom.pose.pose.position.y
        yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
        if shifted:
            x, y, yaw = x + self.jump[0], y + self.jump[1], yaw + self.jump[2]
        t.transform.translation.x, t.transform.translation.y = x, y
        t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        return t

    def on_grid(self, msg: OccupancyGrid) -> None:
        fault = self.current()
        if fault == "costmap_stop":
            return
        if fault == "costmap_garbage":
            msg = copy.copy(msg)
            msg.data = msg.data[:-1]
        self.grid_pub.publish(msg)


if __name__ == "__main__":
    rospy.init_node("fault_relay")
    FaultRelay()
    rospy.spin()
