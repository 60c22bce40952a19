"""ROS 1 bridge: runs a simulation in (scaled) real time and speaks ROS.

Publishes ``/clock`` (rosgraph_msgs/Clock) every physics step, ``/odom``
(nav_msgs/Odometry) and tf odom->base_link every physics step, ``/scan``
(sensor_msgs/LaserScan, REP 117 ranges) at the LiDAR rate, a static map->odom transform
(identity: odometry is exact), ``/map`` (nav_msgs/OccupancyGrid, latched), ``~plan``
(nav_msgs/Path, latched, the simulator's global plan), ``~outcome`` (std_msgs/String,
latched) once the run ends, and ``~result`` (std_msgs/String, latched, JSON: outcome, time
and distance as in-process metrics define them). Subscribes ``/cmd_vel`` (geometry_msgs/Twist). With
``~publish_costmap`` it also publishes ``~local_costmap`` (nav_msgs/OccupancyGrid) whose
int8 data carry the raw costmap_2d values 0..255 reinterpreted as int8 (254 -> -2).

The scenario clock (agents, appearing obstacles, time limit) starts when the robot receives
its goal, as in-process: until then the bridge holds the world at t = 0 (ROS time runs on,
/odom, tf and a noise-free scan of the t = 0 world are published, /cmd_vel is ignored) and
starts it on the first message on ``~goal_topic`` (move_base's action goal) or on ``~start``
(std_msgs/Empty, for a loop without move_base). ROS time is then ``~start_offset`` (latched
std_msgs/Float64) plus the scenario time; ``~outcome`` reports scenario times, and ``~plan``
is published when the clock starts.

Private parameters: ``scenario`` (C1..C4, a scenario file, or ``barn:<i>``), ``seed``,
``real_time_factor`` (simulated seconds per wall second; 0 runs as fast as possible),
``publish_costmap``, ``map_frame``, ``odom_frame``, ``base_frame``, ``laser_frame``,
``freeze_on_outcome`` (stop the robot when it collides or reaches the goal, default true),
``time_limit`` (s, default 3600; 0: the scenario's own), ``start_trigger`` ("goal", the default: hold until the goal
or ``~start``; "node": start with the node; "cmd_vel": start with the first command, i.e. once
the controller's loop runs), ``goal_topic`` (default ``/move_base/goal``), ``send_goal`` (publish
the episode's goal once on ``/move_base_simple/goal`` when it has a subscriber, for move_base;
default false), ``exit_on_outcome`` (shut the node down ``exit_delay`` wall seconds after the
outcome, default false: a ``required`` bridge then ends its launch), ``exit_delay`` (default 2.0),
``await_subscribers`` (node names that must subscribe to /odom before the world starts, e.g.
a bag recorder; default none), ``await_services`` (services that must be offered before the world
starts, e.g. the SACPlanner service, whose model takes a while to load; default none),
``lock_step`` (default false), ``lock_step_settle`` (wall s, default 0.05) and
``lock_step_timeout`` (wall s, default 10).

Lock-step (``~lock_step``): the simulated clock advances one control period (1 /
``planner_rate``, 0.2 s) only after the controller's ``cmd_vel`` for the period has arrived, so
a run through ROS is the in-process run of the same episode with the controller-only loop, step
for step, however slow the machine. At each period's start the bridge publishes the scan (when
due), ``~local_costmap``, /odom and tf of that instant with the clock still at the previous
period, waits ``lock_step_settle`` wall seconds for them to be delivered, then advances /clock
to the period's start (one jump of a whole period: a loop at the control rate, such as
local_planner_harness's, runs exactly one cycle) and waits for the first ``cmd_vel`` after it
(at most ``lock_step_timeout`` wall seconds; without one the robot gets zero and a warning
names the time). The command drives the period's physics steps, published as they are computed
(their /odom and tf ahead of the clock). ``real_time_factor`` does not apply while locked. After
the outcome the bridge runs freely (held robot, real time). The clock steps to the end of the
run before ``~outcome`` is sent, in both modes, so a recorder stamps the outcome with the run's
end.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import threading
import time
from typing import Any

import numpy as np

from nav_sim.batch import BatchRunner, Job
from nav_sim.simulation import Simulation

#: The node's private parameters (see the module doc).
PARAMETERS = ("scenario", "seed", "real_time_factor", "publish_costmap", "map_frame", "odom_frame",
              "base_frame", "laser_frame", "freeze_on_outcome", "time_limit", "start_trigger", "goal_topic",
              "send_goal", "await_subscribers", "await_services", "exit_on_outcome", "exit_delay", "lock_step", "lock_step_settle",
              "lock_step_timeout")

#: When the scenario clock starts: at the robot's goal (or ~start), or with the node.
START_TRIGGERS = ("goal", "node", "cmd_vel")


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
        self.start_trigger = str(params.get("start_trigger", "goal"))
        if self.start_trigger not in START_TRIGGERS:
            raise ValueError(f"start_trigger must be one of {START_TRIGGERS}, got {self.start_trigger!r}")
        self.goal_topic = str(params.get("goal_topic", "/move_base/goal"))
        self.send_goal = bool(params.get("send_goal", False))
        self.exit_on_outcome = bool(params.get("exit_on_outcome", False))
        self.exit_delay = float(params.get("exit_delay", 2.0))
        self.lock_step = bool(params.get("lock_step", False))
        self.lock_step_settle = float(params.get("lock_step_settle", 0.05))
        self.lock_step_timeout = float(params.get("lock_step_timeout", 10.0))
        for name in ("exit_delay", "lock_step_settle", "lock_step_timeout"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")
        if self.lock_step and not self.publish_costmap:
            raise ValueError("lock_step needs publish_costmap (the controller's cycle is paced by the costmap it gets)")
        awaited = params.get("await_subscribers", [])
        self.await_subscribers = [awaited] if isinstance(awaited, str) else [str(n) for n in awaited]
        services = params.get("await_services", [])
        self.await_services = [services] if isinstance(services, str) else [str(n) for n in services]
        self._subscribers_ready = not self.await_subscribers and not self.await_services and not self.lock_step
        self.missed_commands = 0
        self._command_arrived = threading.Event()
        self._outcome_wall: float | None = None
        self.offset = 0.0
        self.started = threading.Event()
        self._lock = threading.Lock()
        self._pending: tuple[float, float] | None = None
        self._bad_commands = 0
        self.clock_pub = rospy.Publisher("/clock", Clock, queue_size=10)
        # A locked period publishes its physics steps in a burst: keep them all.
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=100)
        self.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=5)
        self.map_pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        self.plan_pub = rospy.Publisher("~plan", Path, queue_size=1, latch=True)
        self.outcome_pub = rospy.Publisher("~outcome", String, queue_size=1, latch=True)
        self.result_pub = rospy.Publisher("~result", String, queue_size=1, latch=True)
        self.distance = 0.0
        # Latched in lock-step: a subscriber that connects late still gets the period's grid.
        self.costmap_pub = (rospy.Publisher("~local_costmap", OccupancyGrid, queue_size=2, latch=self.lock_step)
                            if self.publish_costmap else None)
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self._msgs = {"Clock": Clock, "Odometry": Odometry, "LaserScan": LaserScan, "OccupancyGrid": OccupancyGrid, "Path": Path, "String": String}
        self.cmd_sub = rospy.Subscriber("cmd_vel", Twist, self._on_cmd_vel, queue_size=5)
        self._outcome_sent = False
        self._start_subs: list[Any] = []
        if self.start_trigger == "goal":
            from std_msgs.msg import Empty

            self._start_subs = [
                rospy.Subscriber("~start", Empty, self._on_start, queue_size=1),
                rospy.Subscriber(self.goal_topic, rospy.AnyMsg, self._on_start, queue_size=1),
            ]
        elif self.start_trigger == "node":
            self.started.set()
        self.goal_pub = None
        if self.send_goal:
            from geometry_msgs.msg import PoseStamped

            self.goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)

    # -- input ---------------------------------------------------------------------------
    def _on_start(self, _msg: Any) -> None:
        if not self.started.is_set():
            self.started.set()

    def _on_cmd_vel(self, msg: Any) -> None:
        v, w = float(msg.linear.x), float(msg.angular.z)
        if not (math.isfinite(v) and math.isfinite(w)):
            self._bad_commands += 1
            self.rospy.logwarn_throttle(5.0, f"nav_sim_bridge: ignoring non-finite cmd_vel ({v}, {w})")
            return
        with self._lock:
            self._pending = (v, w)
        self._command_arrived.set()
        if self.start_trigger == "cmd_vel" and not self.started.is_set():
            self.started.set()

    # -- messages ------------------------------------------------------------------------
    def _stamp(self) -> Any:
        return ros_time(self.rospy, self.offset + self.sim.time)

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
        """map->odom and /map (latched)."""
        from geometry_msgs.msg import TransformStamped

        t = TransformStamped()
        t.header.stamp = self._stamp()
        t.header.frame_id = self.map_frame
        t.child_frame_id = self.odom_frame
        t.transform.rotation.w = 1.0
        self.static_tf.sendTransform(t)
        w = self.sim.world
        self.map_pub.publish(self._grid_msg(w.occupancy, w.resolution, w.origin_x, w.origin_y, self.map_frame))

    def publish_plan(self) -> None:
        """The simulator's global plan (latched)."""
        from geometry_msgs.msg import PoseStamped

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
        self.publish_clock()
        self.publish_odometry()

    def publish_clock(self) -> None:
        """/clock at the current step."""
        clock = self._msgs["Clock"]()
        clock.clock = self._stamp()
        self.clock_pub.publish(clock)

    def publish_goal(self) -> None:
        """The episode's goal on /move_base_simple/goal (map frame)."""
        from geometry_msgs.msg import PoseStamped

        x, y, yaw = self.sim.episode.goal
        goal = PoseStamped()
        goal.header.stamp = self._stamp()
        goal.header.frame_id = self.map_frame
        goal.pose.position.x, goal.pose.position.y = float(x), float(y)
        q = yaw_to_quaternion(float(yaw))
        goal.pose.orientation.z, goal.pose.orientation.w = q[2], q[3]
        self.goal_pub.publish(goal)

    def publish_odometry(self) -> None:
        """/odom and tf odom->base_link for the current step."""
        from geometry_msgs.msg import TransformStamped

        stamp = self._stamp()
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
            before = sim.state
            sim.step_physics()
            self.distance += math.hypot(sim.state.x - before.x, sim.state.y - before.y)
            if sim.done and sim.outcome == "timeout" and not self.freeze_on_outcome:
                sim.outcome = None
        self.publish_state()
        if sim.done and not self._outcome_sent:
            self.report_outcome()
        self._maybe_exit()

    def report_outcome(self) -> None:
        """``~outcome`` and ``~result`` of the ended run; the clock already shows its end."""
        sim = self.sim
        self._outcome_sent = True
        time.sleep(self.lock_step_settle)  # the clock of the end reaches a recorder first
        text = sim.outcome if not sim.collision else f"collision at t={sim.collision['t']:.2f} s"
        self.outcome_pub.publish(self._msgs["String"](data=text))
        end = sim.collision["t"] if sim.collision else sim.time
        result = {"outcome": sim.outcome, "time": round(end, 4), "distance": round(self.distance, 4)}
        if self.lock_step:
            result["missed_commands"] = self.missed_commands
        self.result_pub.publish(self._msgs["String"](data=json.dumps(result)))
        self.rospy.loginfo(f"nav_sim_bridge: run ended: {text}")
        self._outcome_wall = time.monotonic()

    def _maybe_exit(self) -> None:
        if self.exit_on_outcome and self._outcome_wall is not None and time.monotonic() - self._outcome_wall >= self.exit_delay:
            self.rospy.signal_shutdown("the run ended (exit_on_outcome)")

    # -- lock-step -----------------------------------------------------------------------
    def _await_command(self) -> tuple[float, float]:
        """The first cmd_vel after the clock tick, or zero (with a warning) after lock_step_timeout."""
        deadline = time.monotonic() + self.lock_step_timeout
        while not self.rospy.is_shutdown():
            if self._command_arrived.wait(min(0.1, max(0.0, deadline - time.monotonic()))):
                with self._lock:
                    pending, self._pending = self._pending, None
                    self._command_arrived.clear()
                if pending is not None:
                    return pending
            if time.monotonic() >= deadline:
                break
        self.missed_commands += 1
        self.rospy.logwarn(
            f"nav_sim_bridge: no cmd_vel within {self.lock_step_timeout:g} s (wall) for the period at t={self.sim.time:.2f} s; "
            f"the robot gets zero ({self.missed_commands} missed)"
        )
        return 0.0, 0.0

    def locked_period(self) -> None:
        """One control period in lock-step (see the module doc)."""
        sim = self.sim
        if sim.step_index % sim.lidar_every == 0:
            self.publish_scan(sim.take_scan())
        self.publish_local_costmap()
        # Before the first period a cycle of the held world may still be running: let its command pass.
        time.sleep(self.lock_step_settle if sim.step_index else max(self.lock_step_settle, 1.0))
        with self._lock:
            self._pending = None
            self._command_arrived.clear()
        self.publish_clock()
        command = self._await_command()
        if self.rospy.is_shutdown():
            return
        sim.set_command(*command)
        for i in range(sim.planner_every):
            if i > 0 and sim.step_index % sim.lidar_every == 0:
                self.publish_scan(sim.take_scan())
            before = sim.state
            sim.step_physics()
            self.distance += math.hypot(sim.state.x - before.x, sim.state.y - before.y)
            if sim.done:
                self.publish_state()
                self.report_outcome()
                return
            self.publish_odometry()

    def hold(self) -> None:
        """Publish the t = 0 world with a running ROS clock until the goal (or ~start) arrives."""
        sim = self.sim
        s = sim.state
        centres, radii = sim.agent_discs()
        scan = sim.lidar.measure(s.x, s.y, s.yaw, centres, radii, None)  # noise-free: the run's draws stay untouched
        wall_start, k = time.monotonic(), 0
        while not (self.started.is_set() and self._awaited_ready(k)) and not self.rospy.is_shutdown():
            if k % sim.lidar_every == 0:
                self.publish_scan(scan)
            self.publish_state()
            k += 1
            self.offset = k * sim.dt
            self._pace(wall_start, self.offset, held=True)
            if self.goal_pub is not None and k % sim.lidar_every == 0 and self.goal_pub.get_num_connections() > 0:
                self.publish_goal()
                self.goal_pub = None
        with self._lock:
            self._pending = None  # commands sent while held are not part of the run

    def _awaited_ready(self, k: int) -> bool:
        """True once every node of ``await_subscribers`` subscribes to /odom, every service of
        ``await_services`` is offered and, in lock-step, every subscriber of /odom, tf, /scan and the
        costmap is connected (asked every 10 held steps)."""
        if self._subscribers_ready or k % 10:
            return self._subscribers_ready
        import rosgraph

        odom = self.odom_pub.resolved_name
        try:
            _, subscriptions, offered = rosgraph.Master(self.rospy.get_name()).getSystemState()
        except Exception:  # noqa: BLE001 - the master is busy: ask again later
            return False
        subscribers = {topic: names for topic, names in subscriptions}
        resolved = [self.rospy.resolve_name(n) for n in self.await_subscribers]
        ready = all(n in subscribers.get(odom, []) for n in resolved)
        services = [self.rospy.resolve_name(n) for n in self.await_services]
        offered_names = {name for name, _ in offered}
        ready = ready and all(n in offered_names for n in services)
        if ready and self.lock_step:
            # A message sent before a subscriber's connection is up is lost to it: the first
            # period's costmap, odometry and tf must reach everyone who asked for them.
            pubs = [self.odom_pub, self.scan_pub, self.costmap_pub, getattr(self.tf, "pub_tf", None)]
            ready = all(p.get_num_connections() >= len(subscribers.get(p.resolved_name, [])) for p in pubs if p is not None)
        self._subscribers_ready = ready
        if ready and resolved:
            self.rospy.loginfo(f"nav_sim_bridge: {', '.join(resolved)} subscribed to {odom}")
        if ready and services:
            self.rospy.loginfo(f"nav_sim_bridge: {', '.join(services)} offered")
        return ready

    def _pace(self, wall_start: float, simulated: float, held: bool = False) -> None:
        """Sleep until ``simulated`` seconds are due; a held world without a factor runs in real time."""
        factor = self.real_time_factor if self.real_time_factor > 0 else (1.0 if held else 0.0)
        if factor > 0:
            delay = wall_start + simulated / factor - time.monotonic()
            if delay > 0:
                time.sleep(delay)

    def spin(self) -> None:
        """Hold until the goal, then step at the physics rate, paced by ``real_time_factor``, until ROS shuts down."""
        from std_msgs.msg import Float64

        self.publish_static()
        self.publish_state()
        self.hold()
        if self.rospy.is_shutdown():
            return
        if self.lock_step:
            # The first period's clock tick lies a whole period after the last held one.
            self.offset += (self.sim.planner_every - 1) * self.sim.dt
        self.rospy.Publisher("~start_offset", Float64, queue_size=1, latch=True).publish(Float64(self.offset))
        self.rospy.loginfo(f"nav_sim_bridge: the scenario clock starts at ROS time {self.offset:.2f} s")
        self.publish_plan()
        if self.lock_step:
            self.publish_odometry()  # the clock follows with the first period's costmap
            while not self.rospy.is_shutdown() and not self.sim.done:
                self.locked_period()
            self.rospy.loginfo(f"nav_sim_bridge: lock-step ended; {self.missed_commands} periods without a command")
        else:
            self.publish_state()
        wall_start = time.monotonic()
        sim_start = self.sim.time
        while not self.rospy.is_shutdown():
            self.step()
            self._pace(wall_start, self.sim.time - sim_start, held=self.lock_step)


def ros_time(rospy: Any, seconds: float) -> Any:
    """``seconds`` as a rospy Time, to the nearest nanosecond.

    ``rospy.Time.from_sec`` truncates: 5.58 s becomes 5.579999999 s, while a controller's
    ``ros::Rate`` adds its period in whole nanoseconds; a lock-step clock tick that falls a
    nanosecond short of the time the loop waits for does not wake it, and the period passes
    without a command.
    """
    nanoseconds = round(seconds * 1e9)
    return rospy.Time(nanoseconds // 1_000_000_000, nanoseconds % 1_000_000_000)


def build_simulation(params: dict[str, Any]) -> Simulation:
    """The simulation of the node's ``scenario`` and ``seed`` parameters."""
    scenario = str(params.get("scenario", "C1"))
    seed = int(params.get("seed", 0))
    episode = BatchRunner().episode(Job(scenario, "pure_pursuit", seed))
    limit = float(params.get("time_limit", 3600.0))
    if limit > 0:  # 0: the scenario's own limit (90 s for C1-C4, 100 s for BARN)
        episode.config.time_limit = limit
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
    names = PARAMETERS
    params = {n: rospy.get_param("~" + n) for n in names if rospy.has_param("~" + n)}
    try:
        sim = build_simulation(params)
    except (ValueError, OSError) as exc:
        rospy.logfatal(f"nav_sim_bridge: cannot set up the simulation: {exc}")
        return 1
    rospy.loginfo(f"nav_sim_bridge: {sim.episode.name} seed {sim.episode.seed}, start {sim.episode.start}, goal {sim.episode.goal}")
    rospy.set_param("~episode_goal", [float(v) for v in sim.episode.goal])
    try:
        bridge = SimBridge(sim, params)
    except ValueError as exc:
        rospy.logfatal(f"nav_sim_bridge: {exc}")
        return 1
    bridge.spin()
    return 0
