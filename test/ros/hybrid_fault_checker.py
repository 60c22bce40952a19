#!/usr/bin/env python3
"""rostest node: HybridPlannerROS in the harness under injected faults (test/ros/fault_relay.py).

For each fault: every command is zero or finite within the limits, each cycle the plugin runs
publishes DWA's command or zero on ~mode with the reason, cmd_vel keeps the controller rate, the
harness or ~mode says why the robot stopped where it stops, and the robot drives again on DWA once
the fault ends.
"""

from __future__ import annotations

import os
import sys
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fault_checks import FaultDriver, VelocityLimits
from hybrid_mode_recorder import ModeRecorder

PLANNER = "/harness/HybridPlannerROS"
FREQUENCY = 5.0


def same_twist(a, b) -> bool:
    return (a.linear.x, a.linear.y, a.angular.z) == (b.linear.x, b.linear.y, b.angular.z)


class HybridFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls.d = FaultDriver(VelocityLimits.from_params(PLANNER))
        cls.modes = ModeRecorder(PLANNER + "/mode")
        # The simulator, the relay and the SAC service start slowly on a loaded machine.
        if not cls.d.wait_for(lambda: cls.d.odom is not None, 180.0):
            raise AssertionError("no odometry from the fault relay")

    def setUp(self) -> None:
        self.d.set_fault("none")
        self.d.plan_ahead()
        self.assertTrue(self.d.wait_for(self.d.driving, 120.0), f"not driving before the fault: {self.d.current_state()!r}")

    def tearDown(self) -> None:
        self.d.set_fault("none")
        self.d.plan_ahead()
        self.assertTrue(self.d.wait_for(self.d.driving, 60.0), f"did not recover: state {self.d.current_state()!r}")
        self.assert_dwa_or_zero(self.next_cycles(3))
        # A robot held still by the fault may have fired the progress watchdog (SAC's turn; the SAC
        # service answers or DWA's command is the fallback) until it moves along the plan again.
        start = self.last_cycle()
        clear = self.modes.wait_for(lambda m: m.cycle > start and m.mode == "dwa" and m.valid and m.reason == "path_clear", 60.0)
        self.assertIsNotNone(clear, f"DWA did not drive on a clear path again: {self.modes.snapshot()[-1:]}")
        self.assertEqual(self.d.bad_commands(), [])

    def last_cycle(self) -> int:
        snapshot = self.modes.snapshot()
        return snapshot[-1].cycle if snapshot else 0

    def next_cycles(self, count: int, timeout: float = 20.0) -> list:
        """The next ``count`` ~mode messages from now on."""
        start = self.last_cycle()
        self.modes.wait_for(lambda m: m.cycle >= start + count, timeout)
        got = [m for m in self.modes.snapshot() if m.cycle > start][:count]
        self.assertEqual(len(got), count, f"only {len(got)} cycles of {count}: the planner stopped cycling")
        return got

    def assert_dwa_or_zero(self, messages: list) -> None:
        """Every cycle published DWA's command, or zero with the reason in words."""
        for m in messages:
            if m.mode == "dwa":
                self.assertTrue(m.valid and same_twist(m.command, m.dwa_command), (m.cycle, m.reason, m.message))
            else:
                self.assertEqual(m.mode, "stop", (m.cycle, m.mode, m.reason))
                self.assertFalse(m.valid)
                self.assertEqual((m.command.linear.x, m.command.linear.y, m.command.angular.z), (0.0, 0.0, 0.0))
                self.assertNotEqual(m.message, "")

    def keeps_publishing(self) -> None:
        count = self.d.cmd_count_over(2.0)
        self.assertGreater(count, 0.6 * 2.0 * FREQUENCY, f"only {count} commands in 2 s: the harness stopped publishing")

    def stops_with_the_planner_silent(self, fault: str, state_prefix: str) -> None:
        """The harness refuses to run the planner (as move_base does): zero, the state says why, no ~mode cycle."""
        self.assertTrue(self.d.wait_for(lambda: self.d.current_state().startswith(state_prefix), 10.0),
                        f"{fault}: state {self.d.current_state()!r}, expected {state_prefix!r}")
        self.assertTrue(self.d.zero_within(2.0), f"{fault}: the command did not become zero")
        before = self.last_cycle()
        self.keeps_publishing()
        self.assertTrue(self.d.current_state().startswith(state_prefix), self.d.current_state())
        self.assertEqual(self.last_cycle(), before, f"{fault}: the planner was run although the harness refused")

    def test_costmap_stopping_stops_the_robot(self) -> None:
        self.d.set_fault("costmap_stop")
        self.stops_with_the_planner_silent("costmap_stop", "error: no current costmap")

    def test_plan_in_a_wrong_frame_stops_the_robot(self) -> None:
        self.d.plan_ahead(frame="map")
        self.stops_with_the_planner_silent("plan in map", "error: plan frame 'map' cannot be transformed")

    def test_missing_tf_stops_the_robot_and_mode_says_why(self) -> None:
        self.d.set_fault("tf_stop")
        self.assertTrue(self.d.wait_for(lambda: self.d.current_state().startswith("planner_failed"), 10.0),
                        self.d.current_state())
        self.assertTrue(self.d.zero_within(2.0), "tf_stop: the command did not become zero")
        stopped = self.next_cycles(5)
        self.assert_dwa_or_zero(stopped)
        self.assertTrue(all(m.mode == "stop" and m.reason == "bad_input" for m in stopped), [m.reason for m in stopped])
        self.assertIn("robot pose", stopped[-1].message)
        self.keeps_publishing()

    def test_tf_jump_gives_dwa_commands_or_zero(self) -> None:
        self.d.set_fault("tf_jump")
        time.sleep(0.5)
        self.assert_dwa_or_zero(self.next_cycles(10))
        self.keeps_publishing()
        self.assertTrue(self.d.current_state().startswith(("running", "planner_failed")), self.d.current_state())

    def test_nan_odometry_is_dropped_and_dwa_drives_on(self) -> None:
        self.d.set_fault("odom_nan")
        cycles = self.next_cycles(10)
        self.assert_dwa_or_zero(cycles)
        self.assertTrue(all(m.mode == "dwa" for m in cycles), [(m.mode, m.message) for m in cycles])
        self.keeps_publishing()
        self.assertTrue(self.d.driving(), f"state {self.d.current_state()!r}")

    def test_odometry_stopping_keeps_dwa_commands(self) -> None:
        # Like DWAPlannerROS, the hybrid plans from the last odometry it received; the pose is tf's.
        self.d.set_fault("odom_stop")
        cycles = self.next_cycles(10)
        self.assert_dwa_or_zero(cycles)
        self.assertTrue(all(m.mode == "dwa" for m in cycles), [(m.mode, m.message) for m in cycles])
        self.keeps_publishing()
        self.assertTrue(self.d.driving(), f"state {self.d.current_state()!r}")


if __name__ == "__main__":
    rospy.init_node("hybrid_fault_checker")
    rostest.rosrun("hybrid_local_planner", "hybrid_faults", HybridFaults)
