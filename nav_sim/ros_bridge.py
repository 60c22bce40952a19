"""ROS 1 bridge: runs a simulation in (scaled) real time and speaks ROS.

Publishes ``/clock`` (rosgraph_msgs/Clock) every physics step, ``/odom``
(nav_msgs/Odometry) and tf odom->base_link every physics step, ``/scan``
(sensor_msgs/LaserScan, REP 117 ranges) at the LiDAR rate, a static map->odom transform
(identity: odometry is exact), ``/map`` (nav_msgs/OccupancyGrid, latched), ``~plan``
(nav_msgs/Path, latched, the simulator's global plan) and ``~outcome`` (std_msgs/String,
latched) once the run ends. Subscribes ``/cmd_vel`` (geometry_msgs/Twist). With
``~publish_costmap`` it also publishes ``~local_costmap`` (nav_msgs/OccupancyGrid) whose
int8 data carry the raw costmap_2d values 0..255 reinterpreted as int8 (254 -> -2).

Private parameters: ``scenario`` (C1..C4, a scenario file, or ``barn:<i>``), ``seed``,
``real_time_factor`` (simulated seconds per wall second; 0 runs as fast as possible),
``publish_costmap``, ``map_frame``, ``odom_frame``, ``base_frame``, ``laser_frame``,
``freeze_on_outcome`` (stop the robot when it collides or reaches the goal, default true),
``time_limit`` (s, default 3600).
"""

from __future__ import annotations

import argparse
import math
import sys
import threading
import time
from typing import Any

import numpy as np

from nav_sim.batch import BatchRunner, Job
from nav_sim.simulation import Simulation


def yaw_to_quaternion(yaw: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation by ``yaw`` about z."""
    return 0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)


def costs_as_int8(costs: np.ndarray) -> np.ndarray:
    """Raw uint8 cost values reinterpreted as int8 (the OccupancyGrid data type)."""
    return np.ascontiguousarray(costs, dtype=np.uint8).view(np.int8)


class SimBridge:
    """Owns one simulation and its ROS publishers and subscriber.

    Args:
        sim: the simulation to run.
        params: node parameters (see module doc).
    """

    def __init__(self, sim: Simulation, params: dict[str, Any]) -> None:
        import rospy
        import tf2_ros
        from geometry_msgs.msg import Twist
        from nav_msgs.msg import OccupancyGrid, Odometry, Path
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import LaserScan
        from std_msgs.msg import String

        self.rospy = rospy
        self.sim = sim
        sim.record = False  # the node may run for hours: keep no trace
        self.params = params
        self.map_frame = str(params.get("map_frame", "map"))
        self.odom_frame = str(params.get("odom_frame", "odom"))
        self.base_frame = str(params.get("base_frame", "base_link"))
        self.laser_frame = str(params.get("laser_frame", self.base_frame))
        self.real_time_factor = float(params.get("real_time_factor", 1.0))
        self.publish_costmap = bool(params.get("publish_costmap", False))
        self.freeze_on_outcome = bool(params.get("freeze_on_outcome", True))
        self._lock = threading.Lock()
        self._pending: tuple[float, float] | None = None
        self._bad_commands = 0
        self.clock_pub = rospy.Publisher("/clock", Clock, queue_size=10)
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=10)
        self.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=5)
        self.map_pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        self.plan_pub = rospy.Publisher("~plan", Path, queue_size=1, latch=True)
        self.outcome_pub = rospy.Publisher("~outcome", String, queue_size=1, latch=True)
        self.costmap_pub = rospy.Publisher("~local_costmap", OccupancyGrid, queue_size=2) if self.publish_costmap else None
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self._msgs = {"Clock": Clock, "Odometry": Odometry, "LaserScan": LaserScan, "OccupancyGrid": OccupancyGrid, "Path": Path, "String": String}
        self.cmd_sub = rospy.Subscriber("cmd_vel", Twist, self._on_cmd_vel, queue_size=5)
        self._outcome_sent = False

    # -- input ---------------------------------------------------------------------------
    def _on_cmd_vel(self, msg: Any) -> None:
        v, w = float(msg.linear.x), float(msg.angular.z)
        if not (math.isfinite(v) and math.isfinite(w)):
            self._bad_commands += 1
            self.rospy.logwarn_throttle(5.0, f"nav_sim_bridge: ignoring non-finite cmd_vel ({v}, {w})")
            return
        with self._lock:
            self._pending = (v, w)

    # -- messages ------------------------------------------------------------------------
    def _stamp(self) -> Any:
        return self.rospy.Time.from_sec(self.sim.time)

    def _grid_msg(self, data: np.ndarray, resolution: float, ox: float, oy: float, frame: str) -> Any:
        msg = self._msgs["OccupancyGrid"]()
        msg.header.stamp = self._stamp()
        msg.header.frame_id = frame
        msg.info.map_load_time = msg.header.stamp
        msg.info.resolution = resolution
        msg.info.width = int(data.shape[1])
        msg.info.height = int(data.shape[0])
        msg.info.origin.position.x = ox
        msg.info.origin.position.y = oy
        msg.info.origin.orientation.w = 1.0
        msg.data = data.astype(np.int8).ravel().tolist()
        return msg

    def publish_static(self) -> None:
        """map->odom, /map and the plan (latched)."""
        from geometry_msgs.msg import PoseStamped, TransformStamped

        t = TransformStamped()
        t.header.stamp = self._stamp()
        t.header.frame_id = self.map_frame
        t.child_frame_id = self.odom_frame
        t.transform.rotation.w = 1.0
        self.static_tf.sendTransform(t)
        w = self.sim.world
        self.map_pub.publish(self._grid_msg(w.occupancy, w.resolution, w.origin_x, w.origin_y, self.map_frame))
        path = self._msgs["Path"]()
        path.header.stamp = self._stamp()
        path.header.frame_id = self.map_frame
        for x, y, yaw in self.sim.plan:
            p = PoseStamped()
            p.header = path.header
            p.pose.position.x, p.pose.position.y = float(x), float(y)
            q = yaw_to_quaternion(float(yaw))
            p.pose.orientation.z, p.pose.orientation.w = q[2], q[3]
            path.poses.append(p)
        self.plan_pub.publish(path)

    def publish_state(self) -> None:
        """/clock, /odom and tf odom->base_link for the current step."""
        from geometry_msgs.msg import TransformStamped

        stamp = self._stamp()
        clock = self._msgs["Clock"]()
        clock.clock = stamp
        self.clock_pub.publish(clock)
        s = self.sim.state
        q = yaw_to_quaternion(s.yaw)
        odom = self._msgs["Odometry"]()
        odom.header.stamp = stamp
        odom.header.frame_id = self.odom_frame
        odom.child_frame_id = self.base_frame
        odom.pose.pose.position.x, odom.pose.pose.position.y = s.x, s.y
        odom.pose.pose.orientation.z, odom.pose.pose.orientation.w = q[2], q[3]
        odom.twist.twist.linear.x = s.v
        odom.twist.twist.angular.z = s.w
        self.odom_pub.publish(odom)
        t = TransformStamped()
        t.header.stamp = stamp
        t.header.frame_id = self.odom_frame
        t.child_frame_id = self.base_frame
        t.transform.translation.x, t.transform.translation.y = s.x, s.y
        t.transform.rotation.z, t.transform.rotation.w = q[2], q[3]
        self.tf.sendTransform(t)

    def publish_scan(self, ranges: np.ndarray) -> None:
        """One LaserScan of the latest ranges."""
        p = self.sim.lidar.params
        msg = self._msgs["LaserScan"]()
        msg.header.stamp = self._stamp()
        msg.header.frame_id = self.laser_frame
        msg.angle_min = p.angle_min
        msg.angle_increment = p.angle_increment
        msg.angle_max = p.angle_min + p.angle_increment * (p.beams - 1)
        msg.scan_time = 1.0 / p.rate
        msg.range_min = p.range_min
        msg.range_max = p.range_max
        msg.ranges = ranges.astype(float).tolist()
        self.scan_pub.publish(msg)

    def publish_local_costmap(self) -> None:
        """The local costmap with raw cost values."""
        snap = self.sim.update_costmap()
        msg = self._grid_msg(costs_as_int8(snap.costs), snap.resolution, snap.origin_x, snap.origin_y, self.odom_frame)
        self.costmap_pub.publish(msg)

    # -- loop ----------------------------------------------------------------------------
    def step(self) -> None:
        """One physics step with its sensing and publishing."""
        sim = self.sim
        with self._lock:
            pending, self._pending = self._pending, None
        if pending is not None and not (sim.done and self.freeze_on_outcome):
            sim.set_command(*pending)
        k = sim.step_index
        if k % sim.lidar_every == 0:
            self.publish_scan(sim.take_scan())
        if self.costmap_pub is not None and k % sim.planner_every == 0:
            self.publish_local_costmap()
        if sim.done and self.freeze_on_outcome:
            sim.step_index += 1  # time goes on, the robot stays where the run ended
            sim.state.v = sim.state.w = 0.0
        else:
            sim.step_physics()
            if sim.done and sim.outcome == "timeout" and not self.freeze_on_outcome:
                sim.outcome = None
        if sim.done and not self._outcome_sent:
            self._outcome_sent = True
            text = sim.outcome if not sim.collision else f"collision at t={sim.collision['t']:.2f} s"
            self.outcome_pub.publish(self._msgs["String"](data=text))
            self.rospy.loginfo(f"nav_sim_bridge: run ended: {text}")
        self.publish_state()

    def spin(self) -> None:
        """Step at the physics rate, paced by ``real_time_factor``, until ROS shuts down."""
        self.publish_static()
        self.publish_state()
        wall_start = time.monotonic()
        sim_start = self.sim.time
        while not self.rospy.is_shutdown():
            self.step()
            if self.real_time_factor > 0:
                due = wall_start + (self.sim.time - sim_start) / self.real_time_factor
                delay = due - time.monotonic()
                if delay > 0:
                    time.sleep(delay)


def build_simulation(params: dict[str, Any]) -> Simulation:
    """The simulation of the node's ``scenario`` and ``seed`` parameters."""
    scenario = str(params.get("scenario", "C1"))
    seed = int(params.get("seed", 0))
    episode = BatchRunner().episode(Job(scenario, "pure_pursuit", seed))
    episode.config.time_limit = float(params.get("time_limit", 3600.0))
    return Simulation(episode)


def parse_arguments(argv: list[str]) -> argparse.Namespace:
    """The node's command line, ROS remappings removed: only ``--help``; settings are private parameters."""
    parser = argparse.ArgumentParser(
        prog="nav_sim_bridge", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``nav_sim_bridge`` node; ``argv`` defaults to ``sys.argv``."""
    import rospy

    parse_arguments(rospy.myargv(sys.argv if argv is None else argv)[1:])
    rospy.init_node("nav_sim_bridge")
    names = ("scenario", "seed", "real_time_factor", "publish_costmap", "map_frame", "odom_frame",
             "base_frame", "laser_frame", "freeze_on_outcome", "time_limit")
    params = {n: rospy.get_param("~" + n) for n in names if rospy.has_param("~" + n)}
    try:
        sim = build_simulation(params)
    except (ValueError, OSError) as exc:
        rospy.logfatal(f"nav_sim_bridge: cannot set up the simulation: {exc}")
        return 1
    rospy.loginfo(f"nav_sim_bridge: {sim.episode.name} seed {sim.episode.seed}, start {sim.episode.start}, goal {sim.episode.goal}")
    SimBridge(sim, params).spin()
    return 0
