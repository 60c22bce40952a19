"""Shared fixture of the harness rostests: publishes tf, a raw-cost grid and plans, records cmd_vel."""

from __future__ import annotations

import math
import threading
import time

import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from nav_msgs.msg import OccupancyGrid, Path
from std_msgs.msg import String

ROBOT_X, ROBOT_Y, ROBOT_YAW = 1.012, 2.013, 0.5  # away from cell borders (resolution is float32)
GRID_SIZE, GRID_RES, GRID_ORIGIN = 40, 0.05, (0.0, 1.0)
ROBOT_CELL_COST = 77


def robot_cell() -> tuple[int, int]:
    """The cell (mx, my) holding the robot, by costmap_2d's truncation rule."""
    return int((ROBOT_X - GRID_ORIGIN[0]) / GRID_RES), int((ROBOT_Y - GRID_ORIGIN[1]) / GRID_RES)


def raw_cost_grid(frame: str = "odom", bad_length: bool = False) -> OccupancyGrid:
    """A grid whose data bytes are raw costmap_2d costs: 0 everywhere but the robot's cell."""
    grid = OccupancyGrid()
    grid.header.frame_id = frame
    grid.header.stamp = rospy.Time.now()
    grid.info.width = GRID_SIZE
    grid.info.height = GRID_SIZE
    grid.info.resolution = GRID_RES
    grid.info.origin.position.x, grid.info.origin.position.y = GRID_ORIGIN
    grid.info.origin.orientation.w = 1.0
    cells = [0] * (GRID_SIZE * GRID_SIZE)
    mx, my = robot_cell()
    cells[my * GRID_SIZE + mx] = ROBOT_CELL_COST
    grid.data = cells[:-1] if bad_length else cells
    return grid


def plan(frame: str = "odom", poses: int = 5) -> Path:
    """A straight plan of `poses` poses ahead of the robot."""
    path = Path()
    path.header.frame_id = frame
    path.header.stamp = rospy.Time.now()
    for i in range(poses):
        p = PoseStamped()
        p.header.frame_id = frame
        p.pose.position.x = ROBOT_X + 0.1 * i
        p.pose.position.y = ROBOT_Y
        p.pose.orientation.w = 1.0
        path.poses.append(p)
    return path


class HarnessFixture:
    """Talks to a running local_planner_harness node."""

    def __init__(self, harness_name: str = "harness") -> None:
        self.lock = threading.Lock()
        self.cmds: list[tuple[float, Twist]] = []
        self.state = ""
        self.tf_broadcaster = tf2_ros.StaticTransformBroadcaster()
        self.grid_pub = rospy.Publisher("costmap", OccupancyGrid, queue_size=1, latch=True)
        self.plan_pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)
        rospy.Subscriber("cmd_vel", Twist, self._on_cmd)
        rospy.Subscriber(f"/{harness_name}/state", String, self._on_state)
        self.harness_name = harness_name
        self.streamed_grid: OccupancyGrid | None = None
        rospy.Timer(rospy.Duration(0.2), self._republish_grid)

    def stream_grid(self, grid: OccupancyGrid | None) -> None:
        """Publish `grid` now and every 0.2 s (with a fresh stamp) until called with None."""
        with self.lock:
            self.streamed_grid = grid
        if grid is not None:
            self.grid_pub.publish(grid)

    def _republish_grid(self, _event) -> None:
        with self.lock:
            grid = self.streamed_grid
        if grid is not None:
            grid.header.stamp = rospy.Time.now()
            self.grid_pub.publish(grid)

    def _on_cmd(self, msg: Twist) -> None:
        with self.lock:
            self.cmds.append((time.monotonic(), msg))

    def _on_state(self, msg: String) -> None:
        with self.lock:
            self.state = msg.data

    def publish_tf(self) -> None:
        t = TransformStamped()
        t.header.frame_id = "odom"
        t.child_frame_id = "base_link"
        t.transform.translation.x = ROBOT_X
        t.transform.translation.y = ROBOT_Y
        t.transform.rotation.z = math.sin(ROBOT_YAW / 2)
        t.transform.rotation.w = math.cos(ROBOT_YAW / 2)
        self.tf_broadcaster.sendTransform(t)

    def latest_cmd(self) -> Twist | None:
        with self.lock:
            return self.cmds[-1][1] if self.cmds else None

    def current_state(self) -> str:
        with self.lock:
            return self.state

    def wait_for(self, predicate, timeout: float = 10.0) -> bool:
        """Poll predicate() until it holds or timeout seconds pass."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if predicate():
                return True
            time.sleep(0.05)
        return predicate()

    def wait_for_state(self, prefix: str, timeout: float = 10.0) -> bool:
        return self.wait_for(lambda: self.current_state().startswith(prefix), timeout)

    def count_cmds_over(self, seconds: float) -> int:
        """Number of cmd_vel messages received during the next `seconds` seconds."""
        with self.lock:
            start = len(self.cmds)
        time.sleep(seconds)
        with self.lock:
            return len(self.cmds) - start

    @staticmethod
    def is_zero(cmd: Twist | None) -> bool:
        return cmd is not None and all(
            v == 0.0
            for v in (cmd.linear.x, cmd.linear.y, cmd.linear.z, cmd.angular.x, cmd.angular.y, cmd.angular.z)
        )
