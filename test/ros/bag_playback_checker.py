#!/usr/bin/env python3
"""rostest node: a recorded bag (test/bags/, tools/record_test_bags.py) played into the hybrid planner.

Waits for the SAC service and the planner's host (local_planner_harness or move_base), plays the
bag with ``rosbag play --clock`` and records every HybridMode message, every published command,
and the played costmaps and odometry. Then checks, against the bag's JSON:

* SAC's first turn comes at the filter's third blocked verdict, within the expected cycles after
  the obstacle first lay on the plan ahead, and within two cycles of the simulated hybrid's; on
  SAC's turns SAC drives, or its unusable answer is a counted fallback to DWA's command;
* DWA takes back over at the first clear verdict after it, within two cycles of the simulated
  hybrid's return;
* every command is finite and within the velocity limits;
* no command's arc (the unicycle at the command for the planner's sim_time, from the cycle's
  pose) enters a lethal cell of the costmap the cycle was computed on;
* cmd_vel keeps the controller rate.

Private parameters: ``bag``, ``meta`` (the JSON; default: the bag's path with .json),
``planner_ns`` (default /move_base/HybridPlannerROS), ``cmd_topic`` (/cmd_vel),
``costmap_topic`` (/nav_sim_bridge/local_costmap), ``lethal_cost`` (its lethal value: 254 for raw
costs, 100 for costmap_2d's published grid), ``odom_topic`` (/odom),
``sac_service``, ``host_state_topic`` (a topic of the host to wait for; empty: none),
``ready_timeout``, ``play_rate``, ``max_gap`` (longest pause of cmd_vel allowed, ROS s), ``play_delay`` (wall s before the clock starts), ``rate_tolerance`` (fraction of the controller rate cmd_vel
may fall short by), ``switch_cycles`` (cycles allowed after the third blocked verdict),
``reference_cycles`` (allowed difference from the simulated hybrid's switches, cycles),
``costmap_after`` (grids published up to so many after the cycle may be the cycle's: move_base
publishes its grid on its own timer), ``host`` (``harness``: the bag's plan drives the planner;
``move_base``: the real move_base, which gets the bag's goal once it is up and must be
installed, otherwise the test fails saying so).
"""

from __future__ import annotations

import bisect
import json
import math
import subprocess
import threading
import time
import unittest
from pathlib import Path
from typing import Any

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import Twist
from hybrid_mode_recorder import ModeRecorder, switching_violations
from nav_msgs.msg import OccupancyGrid, Odometry

SAC_TURN = ("path_blocked", "sac_fallback")


class Playback:
    """One playback of the bag and everything recorded during it (shared by the test methods)."""

    def __init__(self) -> None:
        self.bag = str(rospy.get_param("~bag"))
        self.meta = json.loads(Path(rospy.get_param("~meta", str(Path(self.bag).with_suffix(".json")))).read_text())
        self.planner_ns = str(rospy.get_param("~planner_ns", "/move_base/HybridPlannerROS"))
        self.lock = threading.Lock()
        self.commands: list[tuple[float, Twist]] = []
        self.costmaps: list[tuple[float, np.ndarray, float, float, float]] = []
        self.odom: list[tuple[float, float, float, float]] = []
        self.modes = ModeRecorder(self.planner_ns + "/mode")
        rospy.Subscriber(str(rospy.get_param("~cmd_topic", "/cmd_vel")), Twist, self._on_cmd, queue_size=100)
        costmap_topic = str(rospy.get_param("~costmap_topic", "/nav_sim_bridge/local_costmap"))
        if costmap_topic:
            rospy.Subscriber(costmap_topic, OccupancyGrid, self._on_costmap, queue_size=20)
        rospy.Subscriber(str(rospy.get_param("~odom_topic", "/odom")), Odometry, self._on_odom, queue_size=200)
        self.play_log = ""
        self.play_status: int | None = None

    def _on_cmd(self, msg: Twist) -> None:
        with self.lock:
            self.commands.append((rospy.get_rostime().to_sec(), msg))

    def _on_costmap(self, msg: OccupancyGrid) -> None:
        info = msg.info
        costs = np.array(msg.data, dtype=np.int8).view(np.uint8).reshape(info.height, info.width)
        with self.lock:
            self.costmaps.append((msg.header.stamp.to_sec(), costs, info.resolution, info.origin.position.x, info.origin.position.y))

    def _on_odom(self, msg: Odometry) -> None:
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
        with self.lock:
            self.odom.append((msg.header.stamp.to_sec(), p.x, p.y, yaw))

    def wait_until_ready(self) -> None:
        """The SAC service and the host are up (the node started by roslaunch may load for a while).

        Fails at once when this node runs on wall time: it stamps each cmd_vel it receives with its
        own ROS time, and the rate is judged against the bag's window, whose times are the bag's."""
        if rospy.rostime.is_wallclock():
            raise AssertionError("the checker runs on wall time, not on the bag's /clock: /use_sim_time was not true "
                                 "when it started (set it before any node starts, as the .test files do), so its "
                                 "cmd_vel receipts would be wall times that never fall inside the bag's window")
        timeout = float(rospy.get_param("~ready_timeout", 600.0))
        service = str(rospy.get_param("~sac_service", "/sac_planner_service/sac_command"))
        if rospy.get_param("~host", "harness") == "move_base":
            import rospkg

            try:
                rospkg.RosPack().get_path("move_base")
            except rospkg.ResourceNotFound:
                raise AssertionError("move_base is not installed: this test needs the real navigation stack "
                                     "(CMakeLists.txt registers it only in builds against it)") from None
        rospy.wait_for_service(service, timeout=timeout)
        state_topic = str(rospy.get_param("~host_state_topic", "/move_base/state") or "")
        if state_topic:
            from std_msgs.msg import String

            rospy.wait_for_message(state_topic, String, timeout=timeout)
        time.sleep(1.0)

    def play(self) -> None:
        """Play the bag to its end (rosbag play --clock), then let the last messages arrive.

        With move_base as the host, the bag's goal is sent once the bag's clock runs."""
        rate = float(rospy.get_param("~play_rate", 1.0))
        window = self.meta["window"][1] - self.meta["window"][0]
        # The delay (wall s) lets every subscriber connect before the clock starts.
        delay = float(rospy.get_param("~play_delay", 5.0))
        cmd = ["rosbag", "play", "--clock", "--quiet", f"--rate={rate}", f"--delay={delay}", self.bag]
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if rospy.get_param("~host", "harness") == "move_base":
            self.send_goal(proc)
        try:
            out, _ = proc.communicate(timeout=60.0 + delay + 4.0 * window / rate)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, _ = proc.communicate()
        self.play_status, self.play_log = proc.returncode, out[-2000:]
        time.sleep(1.5)

    def send_goal(self, proc: subprocess.Popen) -> None:
        """Publish the bag's goal on /move_base_simple/goal once move_base's action server is up."""
        from geometry_msgs.msg import PoseStamped

        pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
        # move_base takes goals once its costmaps are up, which needs the bag's tf: wait for its action server.
        while proc.poll() is None and not rospy.is_shutdown():
            if any(name == "/move_base/status" for name, _ in rospy.get_published_topics()):
                break
            time.sleep(0.1)
        time.sleep(0.5)
        x, y, yaw = self.meta["goal"]
        goal = PoseStamped()
        goal.header.frame_id = "map"
        goal.header.stamp = rospy.get_rostime()
        goal.pose.position.x, goal.pose.position.y = x, y
        goal.pose.orientation.z, goal.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        pub.publish(goal)
        self.goal_time = goal.header.stamp.to_sec()

    def cycles(self) -> list[Any]:
        """HybridMode messages of the cycles inside the bag's window, in order."""
        start, end = self.meta["window"]
        return [m for m in self.modes.snapshot() if start <= m.header.stamp.to_sec() <= end + 1e-6]


PLAYBACK: Playback | None = None


class BagPlayback(unittest.TestCase):
    """The checks of the module doc on one playback of the bag."""

    @classmethod
    def setUpClass(cls) -> None:
        global PLAYBACK
        if PLAYBACK is None:
            PLAYBACK = Playback()
            PLAYBACK.wait_until_ready()
            PLAYBACK.play()
        cls.p = PLAYBACK
        cls.meta = PLAYBACK.meta
        cls.period = float(cls.meta["controller_period"])
        cls.reference_cycles = int(rospy.get_param("~reference_cycles", 2))
        cls.name = f"{cls.meta['name']} ({cls.meta['scenario']} seed {cls.meta['seed']}, {cls.meta['obstacle']})"

    def setUp(self) -> None:
        self.assertEqual(self.p.play_status, 0, f"rosbag play failed: {self.p.play_log}")
        self.cycles = self.p.cycles()
        self.assertGreater(len(self.cycles), 10, f"{self.name}: only {len(self.cycles)} cycles on {self.p.planner_ns}/mode")

    def param(self, name: str) -> float:
        return float(rospy.get_param(f"{self.p.planner_ns}/{name}"))

    def rel(self, t: float) -> str:
        return f"{t - self.meta['time_offset']:.2f} s"

    def first_sac_turn(self) -> int:
        """The first cycle the switch gave SAC (the moving-obstacle guard may have replaced its command)."""
        index = next((i for i, m in enumerate(self.cycles)
                      if m.reason in SAC_TURN or (m.reason == "moving_obstacle" and m.path_blocked)), None)
        self.assertIsNotNone(index, f"{self.name}: the path never counted as blocked")
        return index

    def test_sac_takes_over_within_the_expected_cycles_of_the_obstacle(self) -> None:
        self.assertEqual(switching_violations(self.cycles, int(self.param("hybrid/filter_window"))), [])
        i = self.first_sac_turn()
        first = self.cycles[i]
        t_sac, t_obs = first.header.stamp.to_sec(), float(self.meta["obstacle_on_plan"])
        window = int(self.param("hybrid/filter_window"))
        slack = int(rospy.get_param("~switch_cycles", 2))
        # The costmap that first shows the obstacle on the plan is seen by the next cycle (within one period);
        # SAC's turn is the filter_window-th blocked verdict; the detector traces straight lines between
        # waypoints, so it may see the obstacle a cycle before or `slack` cycles after the plan oracle.
        earliest = t_obs + (window - 2) * self.period - 0.05
        latest = t_obs + (window + slack) * self.period + 0.05
        self.assertTrue(earliest <= t_sac <= latest,
                        f"{self.name}: SAC's first turn at {self.rel(t_sac)}, obstacle on the plan at {self.rel(t_obs)}: "
                        f"expected between {self.rel(earliest)} and {self.rel(latest)}")
        self.assertGreaterEqual(i, window, f"{self.name}: SAC's turn came in the window's first cycles")
        before = self.cycles[i - window : i + 1]
        self.assertEqual([m.clearance_blocked for m in before], [False] + [True] * window,
                         f"{self.name}: verdicts before SAC's first turn")
        self.check_sac_turns()
        reference = float(self.meta["reference_first_sac"])
        rospy.loginfo("%s: SAC's first turn at %s (cycle %d), obstacle on the plan at %s, reference %s", self.name,
                      self.rel(t_sac), first.cycle, self.rel(t_obs), self.rel(reference))
        self.assertLessEqual(abs(t_sac - reference), self.reference_cycles * self.period + 0.05,
                             f"{self.name}: SAC's first turn at {self.rel(t_sac)}, the simulated hybrid's at {self.rel(reference)}")

    def check_sac_turns(self) -> None:
        """On SAC's turns SAC drove, or its answer was unusable and DWA's command was published,
        counted and said (an answer later than sac_timeout on a loaded machine is such a case)."""
        bad = []
        for m in self.cycles:
            if m.reason == "path_blocked" and not (m.mode == "sac" and m.sac_status == "ok" and not m.fallback):
                bad.append(f"cycle {m.cycle}: path_blocked but {m.mode} drove (SAC {m.sac_status})")
            if m.reason == "sac_fallback":
                dwa, cmd = m.dwa_command, m.command
                if not (m.fallback and m.mode in ("dwa", "stop") and m.sac_status != "ok" and m.sac_message
                        and (m.mode == "stop" or (cmd.linear.x, cmd.angular.z) == (dwa.linear.x, dwa.angular.z))):
                    bad.append(f"cycle {m.cycle}: fallback without DWA's command or a reason ({m.mode}, {m.sac_status})")
        self.assertEqual(bad, [], f"{self.name}: SAC's turns")
        fallbacks = [m.cycle for m in self.cycles if m.fallback]
        if fallbacks:
            counts = [m.fallback_count for m in self.cycles]
            self.assertEqual(counts[-1] - counts[0], len(fallbacks) - (1 if self.cycles[0].fallback else 0),
                             f"{self.name}: fallbacks not counted one by one")
            rospy.logwarn("%s: SAC answers unusable in %d cycles (%s): DWA's command was used", self.name,
                          len(fallbacks), sorted({m.sac_status for m in self.cycles if m.fallback}))

    def test_dwa_takes_back_over_after_the_obstacle(self) -> None:
        i = self.first_sac_turn()
        back = next((k for k in range(i, len(self.cycles)) if self.cycles[k].reason == "path_clear"), None)
        self.assertIsNotNone(back, f"{self.name}: DWA never took back over after SAC's turn at {self.rel(self.cycles[i].header.stamp.to_sec())}")
        m = self.cycles[back]
        self.assertEqual(m.mode, "dwa")
        self.assertFalse(m.clearance_blocked)
        t_back, reference = m.header.stamp.to_sec(), float(self.meta["reference_back_to_dwa"])
        rospy.loginfo("%s: DWA back at %s, reference %s", self.name, self.rel(t_back), self.rel(reference))
        self.assertLessEqual(abs(t_back - reference), self.reference_cycles * self.period + 0.05,
                             f"{self.name}: DWA back at {self.rel(t_back)}, the simulated hybrid at {self.rel(reference)}")
        self.check_sac_turns()

    def test_every_command_is_finite_and_within_the_limits(self) -> None:
        with self.p.lock:
            commands = list(self.p.commands)
        self.assertGreater(len(commands), 10)
        max_x, min_x = self.param("max_vel_x"), min(self.param("min_vel_x"), self.param("hybrid/sac_min_vel_x"))
        max_th, max_y, min_y = self.param("max_vel_theta"), self.param("max_vel_y"), self.param("min_vel_y")
        max_trans = self.param("max_vel_trans")
        bad = []
        for t, c in commands:
            values = (c.linear.x, c.linear.y, c.linear.z, c.angular.x, c.angular.y, c.angular.z)
            if not all(math.isfinite(v) for v in values):
                bad.append(f"{self.rel(t)}: non-finite {values}")
            elif not (min_x - 1e-6 <= c.linear.x <= max_x + 1e-6 and min_y - 1e-6 <= c.linear.y <= max_y + 1e-6
                      and abs(c.angular.z) <= max_th + 1e-6 and math.hypot(c.linear.x, c.linear.y) <= max_trans + 1e-6
                      and c.linear.z == 0.0 and c.angular.x == 0.0 and c.angular.y == 0.0):
                bad.append(f"{self.rel(t)}: out of the limits {values}")
        self.assertEqual(bad, [], f"{self.name}: {len(bad)} of {len(commands)} commands")

    def test_no_command_arc_enters_a_lethal_cell(self) -> None:
        with self.p.lock:
            costmaps, odom = list(self.p.costmaps), list(self.p.odom)
        self.assertTrue(costmaps and odom, f"{self.name}: no costmap or odometry received")
        sim_time = self.param("sim_time")
        lethal = int(rospy.get_param("~lethal_cost", 254))
        after = int(rospy.get_param("~costmap_after", 0))
        cm_stamps, od_stamps = [c[0] for c in costmaps], [o[0] for o in odom]
        checked, bad = 0, []
        for m in self.cycles:
            v, w = m.command.linear.x, m.command.angular.z
            if v == 0.0 and w == 0.0:
                continue
            t = m.header.stamp.to_sec()
            k, j = bisect.bisect_right(cm_stamps, t + 1e-6) - 1, bisect.bisect_right(od_stamps, t + 1e-6) - 1
            if k < 0 or j < 0:
                continue
            x, y, yaw = odom[j][1:]
            # The host may not have taken the newest grid yet: the cycle's grid is this one or the one before
            # (or, where the host publishes its grid on its own timer, one published just after).
            candidates = range(max(0, k - 1), min(len(costmaps), k + 1 + after))
            hits = [arc_lethal_point(costmaps[c], x, y, yaw, v, w, sim_time, lethal) for c in candidates]
            checked += 1
            if all(h is not None for h in hits):
                bad.append(f"cycle {m.cycle} at {self.rel(t)} ({m.mode}, v={v:.3f} w={w:.3f}) from ({x:.2f}, {y:.2f}) "
                           f"reaches lethal cell at {hits[-1]}")
        self.assertGreater(checked, 10, f"{self.name}: too few cycles with a costmap and a pose")
        self.assertEqual(bad, [], f"{self.name}: {len(bad)} of {checked} arcs")

    def test_cmd_vel_keeps_the_controller_rate(self) -> None:
        with self.p.lock:
            commands = list(self.p.commands)
        start, end = self.cycles[0].header.stamp.to_sec(), self.meta["window"][1]
        stamps = [t for t, _ in commands if start <= t <= end]
        received = f"{commands[0][0]:.2f}-{commands[-1][0]:.2f} s" if commands else "none"
        self.assertGreater(len(stamps), 10, f"{self.name}: {len(stamps)} cmd_vel receipts between the first cycle at "
                           f"{start:.2f} s and the window's end at {end:.2f} s (ROS time; {len(commands)} received, at {received})")
        rate = (len(stamps) - 1) / (stamps[-1] - stamps[0])
        wanted = 1.0 / self.period
        tolerance = float(rospy.get_param("~rate_tolerance", 0.2))
        gaps = np.diff(stamps)
        rospy.loginfo("%s: cmd_vel %.2f Hz over %.1f s (wanted %.1f), longest gap %.3f s, %d cycles",
                      self.name, rate, stamps[-1] - stamps[0], wanted, float(gaps.max()), len(self.cycles))
        self.assertGreaterEqual(rate, (1.0 - tolerance) * wanted, f"{self.name}: cmd_vel at {rate:.2f} Hz, wanted {wanted:.1f} Hz")
        self.assertLessEqual(rate, (1.0 + tolerance) * wanted, f"{self.name}: cmd_vel at {rate:.2f} Hz, wanted {wanted:.1f} Hz")
        max_gap = float(rospy.get_param("~max_gap", 3.0))
        self.assertLess(float(gaps.max()), max_gap, f"{self.name}: cmd_vel paused for {gaps.max():.3f} s")
        cycles = [m.cycle for m in self.cycles]
        self.assertEqual(cycles, list(range(cycles[0], cycles[0] + len(cycles))), "mode messages were lost")


def arc_lethal_point(costmap: tuple[float, np.ndarray, float, float, float], x: float, y: float, yaw: float,
                     v: float, w: float, sim_time: float, lethal: int) -> tuple[float, float] | None:
    """The first point of the unicycle arc at (v, w) for sim_time from (x, y, yaw) that lies in a
    cell of cost ``lethal`` (exact arc, sampled every quarter cell), or None."""
    _, costs, res, ox, oy = costmap
    length = max(abs(v) * sim_time, abs(w) * sim_time * 0.3)
    n = max(2, math.ceil(length / (res / 4)) + 1)
    s = np.linspace(0.0, sim_time, n)
    if abs(w) < 1e-9:
        px, py = x + v * s * math.cos(yaw), y + v * s * math.sin(yaw)
    else:
        px = x + v / w * (np.sin(yaw + w * s) - math.sin(yaw))
        py = y - v / w * (np.cos(yaw + w * s) - math.cos(yaw))
    mx, my = np.floor((px - ox) / res).astype(int), np.floor((py - oy) / res).astype(int)
    h, wd = costs.shape
    on = (mx >= 0) & (my >= 0) & (mx < wd) & (my < h)
    idx = np.flatnonzero(on)
    hit = idx[costs[my[idx], mx[idx]] == lethal]
    if len(hit) == 0:
        return None
    return round(float(px[hit[0]]), 3), round(float(py[hit[0]]), 3)


if __name__ == "__main__":
    rospy.init_node("bag_playback_checker")
    rostest.rosrun("hybrid_local_planner", "bag_playback", BagPlayback)
