#!/usr/bin/env python3
"""rostest node: DWAPlannerROS in the harness under injected faults (test/ros/fault_relay.py).

For each fault: every command is zero or finite within the limits, cmd_vel keeps the controller
rate, the harness says why it stopped where it stops, and the robot drives again once the fault ends.
"""

from __future__ import annotations

import os
import sys
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fault_checks import FaultDriver, VelocityLimits

FREQUENCY = 10.0


class DwaFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls.d = FaultDriver(VelocityLimits.from_params("/harness/DWAPlannerROS"))

    def setUp(self) -> None:
        self.d.set_fault("none")
        self.d.plan_ahead()
        self.assertTrue(self.d.wait_for(self.d.driving, 20.0), f"not driving before the fault: {self.d.current_state()!r}")

    def tearDown(self) -> None:
        self.d.set_fault("none")
        self.d.plan_ahead()
        self.assertTrue(self.d.wait_for(self.d.driving, 15.0), f"did not recover: state {self.d.current_state()!r}")
        self.assertEqual(self.d.bad_commands(), [])

    def keeps_publishing(self) -> None:
        count = self.d.cmd_count_over(1.0)
        self.assertGreater(count, 0.6 * FREQUENCY, f"only {count} commands in 1 s: the harness stopped publishing")

    def stops_with(self, fault: str, state_prefix: str, seconds: float = 5.0) -> None:
        self.d.set_fault(fault)
        self.assertTrue(self.d.wait_for(lambda: self.d.current_state().startswith(state_prefix), seconds),
                        f"{fault}: state {self.d.current_state()!r}, expected {state_prefix!r}")
        self.assertTrue(self.d.zero_within(2.0), f"{fault}: the command did not become zero")
        self.keeps_publishing()

    def test_costmap_stopping_stops_the_robot(self) -> None:
        self.stops_with("costmap_stop", "error: no current costmap")

    def test_garbage_costmap_is_refused_and_stops_the_robot(self) -> None:
        self.stops_with("costmap_garbage", "error: no current costmap")
        self.assertIn("last grid refused", self.d.current_state())

    def test_missing_tf_stops_the_robot(self) -> None:
        self.stops_with("tf_stop", "planner_failed")

    def test_plan_in_a_wrong_frame_stops_the_robot(self) -> None:
        self.d.plan_ahead(frame="map")
        self.assertTrue(self.d.wait_for(lambda: "plan frame 'map' cannot be transformed" in self.d.current_state(), 5.0),
                        self.d.current_state())
        self.assertTrue(self.d.zero_within(2.0))
        self.keeps_publishing()

    def test_nan_odometry_is_dropped_and_planning_goes_on(self) -> None:
        self.d.set_fault("odom_nan")
        self.keeps_publishing()
        self.keeps_publishing()
        self.assertTrue(self.d.driving(), f"state {self.d.current_state()!r}")

    def test_odometry_stopping_keeps_valid_commands(self) -> None:
        # Like dwa_local_planner, DWAPlannerROS plans from the last odometry it received.
        self.d.set_fault("odom_stop")
        self.keeps_publishing()
        self.keeps_publishing()
        self.assertTrue(self.d.driving(), f"state {self.d.current_state()!r}")

    def test_tf_jump_gives_valid_or_zero_commands(self) -> None:
        self.d.set_fault("tf_jump")
        self.keeps_publishing()
        self.keeps_publishing()
        self.assertTrue(self.d.current_state().startswith(("running", "planner_failed")), self.d.current_state())


if __name__ == "__main__":
    rospy.init_node("dwa_fault_checker")
    rostest.rosrun("hybrid_local_planner", "dwa_faults", DwaFaults)
