#!/usr/bin/env python3
"""rostest node: HybridPlannerROS while SAC drives, the SAC service's answers made bad by test/ros/sac_fault_proxy.py.

The robot stands before an obstacle on its plan, so every cycle is SAC's turn. For each fault the
cycles from the one after the proxy confirmed it: an unusable answer (NaN, refused, failed call)
gives DWA's command of the same cycle (or zero when DWA has none), ~mode says sac_fallback with
the SAC status, and each such cycle counts as a fallback; a finite absurd answer is clamped to the
velocity and acceleration limits by the command guard, which ~mode reports. The planner keeps its
control rate, and SAC drives again (answers ok, no fallback) once the fault ends.
"""

from __future__ import annotations

import time
import unittest

import hybrid_fixture
import rospy
import rostest
from harness_fixture import HarnessFixture
from hybrid_mode_recorder import ModeRecorder
from std_msgs.msg import String

PLANNER = "/harness/HybridPlannerROS"
CYCLES = 8


def twist(t) -> tuple[float, float, float]:
    return t.linear.x, t.linear.y, t.angular.z


class HybridSacFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls.fixture = HarnessFixture()
        cls.recorder = ModeRecorder(PLANNER + "/mode")
        cls.fault_pub = rospy.Publisher("/sac_fault_proxy/fault", String, queue_size=1, latch=True)
        cls.active = ""
        rospy.Subscriber("/sac_fault_proxy/active", String, cls.on_active)
        cls.fixture.publish_tf()
        cls.fixture.stream_grid(hybrid_fixture.grid())
        cls.fixture.plan_pub.publish(hybrid_fixture.plan())

    @classmethod
    def on_active(cls, msg: String) -> None:
        cls.active = msg.data

    def setUp(self) -> None:
        self.set_fault("none")
        self.sac_drives()

    def tearDown(self) -> None:
        self.set_fault("none")
        self.sac_drives()

    def last_cycle(self) -> int:
        snapshot = self.recorder.snapshot()
        return snapshot[-1].cycle if snapshot else 0

    def sac_drives(self) -> None:
        """Wait for a cycle from now on where SAC drives on a good answer."""
        start = self.last_cycle()
        msg = self.recorder.wait_for(lambda m: m.cycle > start and m.mode == "sac" and m.sac_status == "ok"
                                     and not m.fallback, 300.0)
        self.assertIsNotNone(msg, f"SAC never drove; last: {self.recorder.snapshot()[-1:]}")

    def set_fault(self, name: str) -> None:
        self.fault_pub.publish(String(name))
        deadline = time.monotonic() + 5.0
        while self.active != name and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertEqual(self.active, name, "the proxy did not confirm the fault")

    def cycles_under(self, fault: str) -> list:
        """CYCLES consecutive cycles, all asked after ``fault`` was in force."""
        self.set_fault(fault)
        start = self.last_cycle() + 1  # that cycle may have asked before the fault
        self.recorder.wait_for(lambda m: m.cycle >= start + CYCLES, 60.0)
        got = [m for m in self.recorder.snapshot() if m.cycle > start][:CYCLES]
        self.assertEqual([m.cycle for m in got], list(range(start + 1, start + 1 + CYCLES)),
                         "the planner stopped cycling, or cycles were lost")
        self.assertTrue(self.fixture.current_state() in ("running", "planner_failed: no valid command"),
                        self.fixture.current_state())
        return got

    def assert_falls_back(self, cycles: list, statuses: tuple[str, ...], words: str) -> None:
        for m in cycles:
            self.assertTrue(m.path_blocked, f"cycle {m.cycle}: the path is no longer blocked")
            self.assertIn(m.sac_status, statuses, (m.cycle, m.sac_message))
            self.assertEqual(m.reason, "sac_fallback", (m.cycle, m.sac_message))
            self.assertIn(words, m.sac_message)
            self.assertTrue(m.fallback)
            if m.dwa_valid:
                self.assertEqual(m.mode, "dwa")
                self.assertEqual(twist(m.command), twist(m.dwa_command))
            else:
                self.assertEqual((m.mode, m.valid, twist(m.command)), ("stop", False, (0.0, 0.0, 0.0)))
        counts = [m.fallback_count for m in cycles]
        self.assertEqual(counts, list(range(counts[0], counts[0] + len(counts))), "fallbacks not counted per cycle")
        failures = [m.sac_failure_count for m in cycles]
        self.assertEqual(failures, list(range(failures[0], failures[0] + len(failures))))

    def test_nan_answer_falls_back_to_dwa(self) -> None:
        self.assert_falls_back(self.cycles_under("nan"), ("non_finite",), "non-finite")

    def test_refused_request_falls_back_to_dwa(self) -> None:
        self.assert_falls_back(self.cycles_under("refuse"), ("rejected",), "fault: refused")

    def test_failing_call_falls_back_to_dwa(self) -> None:
        # A failed call drops the connection; until it is made again the service counts as unavailable.
        self.assert_falls_back(self.cycles_under("exception"), ("failed", "unavailable"), "/sac_fault_proxy/sac_command")

    def test_garbage_answer_is_held_to_the_limits(self) -> None:
        cycles = self.cycles_under("garbage")
        max_vel_x = rospy.get_param(PLANNER + "/max_vel_x")
        max_vel_theta = rospy.get_param(PLANNER + "/max_vel_theta")
        acc_lim_theta = rospy.get_param(PLANNER + "/acc_lim_theta")
        period = 1.0 / rospy.get_param("/harness/controller_frequency")
        for m in cycles:
            self.assertEqual(twist(m.sac_command)[::2], (1e9, -1e9))
            self.assertEqual(m.sac_status, "ok")
            self.assertEqual(m.mode, "sac")
            self.assertTrue(m.guard_clamped and m.guard_reason, (m.cycle, m.guard_reason))
            vx, vy, wz = twist(m.command)
            self.assertTrue(0.0 <= vx <= max_vel_x + 1e-9 and vy == 0.0 and -max_vel_theta - 1e-9 <= wz <= 0.0,
                            (m.cycle, vx, vy, wz))
        # The robot stands (its odometry says zero), so each command is within one period's acceleration.
        self.assertTrue(all(abs(m.command.angular.z) <= acc_lim_theta * period + 1e-9 for m in cycles),
                        [m.command.angular.z for m in cycles])


if __name__ == "__main__":
    rospy.init_node("hybrid_sac_fault_checker")
    rostest.rosrun("hybrid_local_planner", "hybrid_sac_faults", HybridSacFaults)
