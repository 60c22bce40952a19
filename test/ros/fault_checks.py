"""Shared checks of the fault-injection rostests: drive a planner in the harness, set faults, judge commands.

Used with test/ros/fault_relay.py; planner-agnostic, so the DWA and the hybrid plugin's fault tests
share it. Every command published while a fault is active must be zero or a finite command within
the velocity limits; cmd_vel must keep coming at the controller rate; after the fault ends the
planner must drive again.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass

import rospy
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import String


@dataclass(frozen=True)
class VelocityLimits:
    """Bounds a published command must respect (m/s, rad/s); a small tolerance is added when checking."""

    min_vel_x: float
    max_vel_x: float
    max_abs_vel_y: float
    max_vel_theta: float

    @classmethod
    def from_params(cls, namespace: str) -> VelocityLimits:
        """Read the DWAPlanner.cfg limits under ``namespace`` (e.g. /harness/DWAPlannerROS)."""
        get = lambda name, default: float(rospy.get_param(f"{namespace}/{name}", default))
        return cls(get("min_vel_x", 0.0), get("max_vel_x", 0.55),
                   max(abs(get("min_vel_y", 0.0)), abs(get("max_vel_y", 0.0))), get("max_vel_theta", 1.0))

    def problem(self, cmd: Twist, tolerance: float = 1e-6) -> str:
        """Why ``cmd`` is not acceptable ('' when it is zero, or finite and within the limits)."""
        values = (cmd.linear.x, cmd.linear.y, cmd.linear.z, cmd.angular.x, cmd.angular.y, cmd.angular.z)
        if not all(math.isfinite(v) for v in values):
            return f"non-finite command {values}"
        if all(v == 0.0 for v in values):
            return ""
        if cmd.linear.z or cmd.angular.x or cmd.angular.y:
            return f"command outside the plane {values}"
        if not (min(self.min_vel_x, 0.0) - tolerance <= cmd.linear.x <= self.max_vel_x + tolerance):
            return f"vx {cmd.linear.x} outside [{self.min_vel_x}, {self.max_vel_x}]"
        if abs(cmd.linear.y) > self.max_abs_vel_y + tolerance:
            return f"vy {cmd.linear.y} beyond {self.max_abs_vel_y}"
        if abs(cmd.angular.z) > self.max_vel_theta + tolerance:
            return f"wz {cmd.angular.z} beyond {self.max_vel_theta}"
        return ""


class FaultDriver:
    """Talks to the harness (state, cmd_vel, plan) and to the fault relay (fault, odometry)."""

    def __init__(self, limits: VelocityLimits, harness: str = "harness", relay: str = "fault_relay") -> None:
        self.limits = limits
        self.lock = threading.Lock()
        self.cmds: list[tuple[float, Twist, str]] = []  # (monotonic time, command, fault active then)
        self.state = ""
        self.states_seen: list[str] = []
        self.odom: Odometry | None = None
        self.fault = "none"
        self.fault_pub = rospy.Publisher(f"/{relay}/fault", String, queue_size=1, latch=True)
        self.plan_pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)
        rospy.Subscriber("cmd_vel", Twist, self._on_cmd)
        rospy.Subscriber(f"/{harness}/state", String, self._on_state)
        rospy.Subscriber("odom", Odometry, self._on_odom)
        self.relay_active = ""
        rospy.Subscriber(f"/{relay}/active", String, self._on_active)

    def _on_cmd(self, msg: Twist) -> None:
        with self.lock:
            self.cmds.append((time.monotonic(), msg, self.fault))

    def _on_state(self, msg: String) -> None:
        with self.lock:
            self.state = msg.data
            if not self.states_seen or self.states_seen[-1] != msg.data:
                self.states_seen.append(msg.data)

    def _on_odom(self, msg: Odometry) -> None:
        if math.isfinite(msg.pose.pose.position.x):
            with self.lock:
                self.odom = msg

    def _on_active(self, msg: String) -> None:
        with self.lock:
            self.relay_active = msg.data

    def wait_for(self, predicate, timeout: float = 10.0) -> bool:
        """Poll predicate() until it holds or ``timeout`` seconds pass."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if predicate():
                return True
            time.sleep(0.05)
        return predicate()

    def current_state(self) -> str:
        with self.lock:
            return self.state

    def latest_cmd(self) -> Twist | None:
        with self.lock:
            return self.cmds[-1][1] if self.cmds else None

    def set_fault(self, name: str) -> None:
        """Start fault ``name`` (``none`` ends it) and wait until the relay confirms it."""
        with self.lock:
            self.fault = name
            self.states_seen = []
        self.fault_pub.publish(String(name))
        if not self.wait_for(lambda: self.relay_active == name, 5.0):
            raise AssertionError(f"the fault relay did not confirm fault {name!r} (active: {self.relay_active!r})")

    def plan_ahead(self, length: float = 3.0, frame: str = "odom") -> None:
        """Publish a straight plan from the robot's last good odometry pose along its heading."""
        if not self.wait_for(lambda: self.odom is not None, 10.0):
            raise AssertionError("no odometry from the fault relay")
        with self.lock:
            pose = self.odom.pose.pose
        yaw = 2.0 * math.atan2(pose.orientation.z, pose.orientation.w)
        path = Path()
        path.header.frame_id = frame
        path.header.stamp = rospy.Time.now()
        for i in range(31):
            p = PoseStamped()
            p.header.frame_id = frame
            p.pose.position.x = pose.position.x + length * i / 30 * math.cos(yaw)
            p.pose.position.y = pose.position.y + length * i / 30 * math.sin(yaw)
            p.pose.orientation = pose.orientation
            path.poses.append(p)
        self.plan_pub.publish(path)

    def driving(self) -> bool:
        """The harness runs the planner and the last command moves the robot forward."""
        cmd = self.latest_cmd()
        return self.current_state() == "running" and cmd is not None and cmd.linear.x > 0.0

    def cmd_count_over(self, seconds: float) -> int:
        """cmd_vel messages received during the next ``seconds`` seconds."""
        with self.lock:
            start = len(self.cmds)
        time.sleep(seconds)
        with self.lock:
            return len(self.cmds) - start

    def bad_commands(self) -> list[str]:
        """Every command so far that was neither zero nor finite and within the limits."""
        with self.lock:
            cmds = list(self.cmds)
        return [f"under fault {fault}: {problem}" for _, cmd, fault in cmds if (problem := self.limits.problem(cmd))]

    def zero_within(self, seconds: float) -> bool:
        """The latest command becomes all zero within ``seconds`` and stays so for half a second."""
        def zero() -> bool:
            cmd = self.latest_cmd()
            return cmd is not None and self.limits.problem(cmd) == "" and cmd.linear.x == 0.0 and cmd.angular.z == 0.0
        if not self.wait_for(zero, seconds):
            return False
        time.sleep(0.5)
        return zero()
