"""The ROS bridge for real: own roscore on a free port, the node as a subprocess, rospy client."""

from __future__ import annotations

import itertools
import math
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[3]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for_master(uri: str, timeout: float = 30.0) -> None:
    import xmlrpc.client

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            xmlrpc.client.ServerProxy(uri).getPid("/probe")
            return
        except OSError:
            time.sleep(0.2)
    raise RuntimeError(f"roscore at {uri} did not come up")


def stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=5)


@pytest.fixture(scope="module")
def ros_env(tmp_path_factory):
    port = free_port()
    uri = f"http://127.0.0.1:{port}"
    env = dict(os.environ)
    env["ROS_MASTER_URI"] = uri
    env["ROS_HOME"] = str(tmp_path_factory.mktemp("ros_home"))
    env["ROS_IP"] = "127.0.0.1"
    env["PYTHONPATH"] = os.pathsep.join([str(REPO), env.get("PYTHONPATH", "")])
    core = subprocess.Popen(["roscore", "-p", str(port)], env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    procs = [core]
    try:
        wait_for_master(uri)
        bridge = subprocess.Popen(
            [sys.executable, str(REPO / "scripts" / "nav_sim_bridge"), "_scenario:=C4", "_seed:=0",
             "_publish_costmap:=true", "_real_time_factor:=2.0"],
            env=env, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        )
        procs.append(bridge)
        os.environ["ROS_MASTER_URI"] = uri
        os.environ["ROS_IP"] = "127.0.0.1"
        os.environ["ROS_HOME"] = env["ROS_HOME"]
        yield {"uri": uri, "bridge": bridge}
    finally:
        for proc in reversed(procs):
            stop(proc)


def test_bridge_holds_until_the_goal_then_publishes_and_follows_cmd_vel(ros_env):
    import rospy
    from geometry_msgs.msg import Twist
    from move_base_msgs.msg import MoveBaseActionGoal
    from nav_msgs.msg import OccupancyGrid, Odometry, Path
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import LaserScan
    from std_msgs.msg import Float64
    from tf2_msgs.msg import TFMessage

    rospy.init_node("nav_sim_bridge_test", anonymous=True, disable_signals=True)
    got: dict[str, list] = {"scan": [], "odom": [], "clock": [], "tf": [], "tf_static": [], "costmap": [], "map": []}
    subs = [
        rospy.Subscriber("/scan", LaserScan, got["scan"].append),
        rospy.Subscriber("/odom", Odometry, got["odom"].append),
        rospy.Subscriber("/clock", Clock, got["clock"].append),
        rospy.Subscriber("/tf", TFMessage, got["tf"].append),
        rospy.Subscriber("/tf_static", TFMessage, got["tf_static"].append),
        rospy.Subscriber("/nav_sim_bridge/local_costmap", OccupancyGrid, got["costmap"].append),
        rospy.Subscriber("/map", OccupancyGrid, got["map"].append),
    ]
    cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
    deadline = time.monotonic() + 60
    while not (got["odom"] and got["scan"]) and time.monotonic() < deadline:
        if ros_env["bridge"].poll() is not None:
            pytest.fail("bridge exited: " + ros_env["bridge"].stdout.read().decode(errors="replace"))
        time.sleep(0.1)
    assert got["odom"], "no /odom from the bridge"
    # Held: ROS time runs, the world waits at t = 0 and ignores commands, no plan yet.
    offsets: list = []
    plans: list = []
    subs += [rospy.Subscriber("/nav_sim_bridge/start_offset", Float64, offsets.append),
             rospy.Subscriber("/nav_sim_bridge/plan", Path, plans.append)]
    push = Twist()
    push.linear.x = 0.4
    held_x = got["odom"][-1].pose.pose.position.x
    held_clock = got["clock"][-1].clock.to_sec()
    start = time.monotonic()
    while time.monotonic() - start < 1.5:
        cmd.publish(push)
        time.sleep(0.1)
    assert got["odom"][-1].pose.pose.position.x == held_x
    assert got["clock"][-1].clock.to_sec() > held_clock + 1.0
    assert not offsets and not plans and not got["costmap"]
    # A move_base goal starts the scenario clock: ROS time = start_offset + scenario time.
    goal_pub = rospy.Publisher("/move_base/goal", MoveBaseActionGoal, queue_size=1, latch=True)
    goal_pub.publish(MoveBaseActionGoal())
    deadline = time.monotonic() + 20
    while not (offsets and plans) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert offsets and offsets[0].data > held_clock + 1.0, "the goal did not start the scenario clock"
    assert plans and len(plans[0].poses) > 10
    bad = Twist()
    bad.linear.x = float("nan")  # malformed command: ignored, the node keeps running
    for _ in range(3):
        cmd.publish(bad)
        time.sleep(0.1)
    assert ros_env["bridge"].poll() is None
    x0 = got["odom"][-1].pose.pose.position.x
    twist = Twist()
    twist.linear.x = 0.4
    start = time.monotonic()
    while time.monotonic() - start < 3.0:
        cmd.publish(twist)
        time.sleep(0.1)
    x1 = got["odom"][-1].pose.pose.position.x
    for sub in subs:
        sub.unregister()

    assert ros_env["bridge"].poll() is None
    assert x1 - x0 > 0.5, f"robot moved only {x1 - x0:.3f} m"
    assert got["odom"][-1].twist.twist.linear.x == pytest.approx(0.4, abs=0.01)
    scan = got["scan"][-1]
    assert len(scan.ranges) == 360 and scan.range_min == pytest.approx(0.4)
    assert scan.angle_increment == pytest.approx(math.radians(1.0))
    clocks = [c.clock.to_sec() for c in got["clock"]]
    assert clocks[-1] > clocks[0] + 3.0 and all(b >= a for a, b in itertools.pairwise(clocks))
    frames = {(t.header.frame_id, t.child_frame_id) for m in got["tf"] for t in m.transforms}
    assert ("odom", "base_link") in frames
    static = {(t.header.frame_id, t.child_frame_id) for m in got["tf_static"] for t in m.transforms}
    assert ("map", "odom") in static
    costmap = got["costmap"][0]  # robot near the start (2, 5): the window reaches the west wall
    assert (costmap.info.width, costmap.info.height) == (120, 120)
    data = np.array(costmap.data, dtype=np.int8)
    assert -2 in data and -3 in data  # lethal 254 and inscribed 253 travel as int8 -2 and -3
    raw = data.view(np.uint8)
    assert raw.max() == 254
    assert set(np.unique(raw)) >= {0, 253, 254}
    assert got["map"] and got["map"][-1].info.width == 292
    rospy.signal_shutdown("test done")


def test_ros_times_are_the_nearest_nanosecond_so_lock_step_ticks_meet_the_controllers_rate():
    """A ros::Rate at 5 Hz waits for start + k * 200 000 000 ns; the lock-step ticks must land on exactly
    those instants (rospy.Time.from_sec truncates, e.g. 5.58 s to 5.579999999 s, and the loop then
    sleeps through the tick)."""
    import rospy

    from nav_sim.ros_bridge import ros_time

    offset = 89 * 0.02  # a start offset of whole physics steps, as the bridge's hold leaves it
    start_ns = ros_time(rospy, offset).to_nsec()
    ticks = [ros_time(rospy, offset + (10 * k) * 0.02).to_nsec() for k in range(450)]
    assert ticks == [start_ns + k * 200_000_000 for k in range(450)]
    assert ros_time(rospy, 5.58).to_nsec() == 5_580_000_000 and ros_time(rospy, 0.0).to_nsec() == 0
    truncated = [rospy.Time.from_sec(offset + (10 * k) * 0.02).to_nsec() for k in range(450)]
    assert truncated != ticks  # what the bridge sent before
