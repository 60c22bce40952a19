#!/usr/bin/env python3
"""rostest node: checks local_planner_harness with the probe plugin (mode from ~mode)."""

from __future__ import annotations

import os
import sys
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import harness_fixture as fx

FREQUENCY = 10.0


class NominalCycle(unittest.TestCase):
    """A well-fed harness publishes the plugin's answers at controller_frequency."""

    @classmethod
    def setUpClass(cls) -> None:
        cls.h = fx.HarnessFixture()
        cls.h.publish_tf()
        cls.h.stream_grid(fx.raw_cost_grid())
        cls.h.plan_pub.publish(fx.plan(poses=5))
        if not cls.h.wait_for_state("running", 20.0):
            raise AssertionError(f"harness never ran the planner; state: {cls.h.current_state()!r}")

    def test_1_answers_report_plan_costmap_pose_and_footprint(self) -> None:
        cmd = self.h.latest_cmd()
        self.assertIsNotNone(cmd)
        self.assertEqual(cmd.linear.x, 5.0, "plugin saw the wrong number of plan poses")
        self.assertEqual(cmd.linear.y, float(fx.ROBOT_CELL_COST), "cost under the robot not from the fed grid")
        self.assertEqual(cmd.linear.z, 4.0, "footprint from ~local_costmap/footprint not passed")
        self.assertAlmostEqual(cmd.angular.z, fx.ROBOT_YAW, places=6)

    def test_2_cmd_vel_arrives_at_the_configured_rate(self) -> None:
        window = 4.0
        count = self.h.count_cmds_over(window)
        rate = count / window
        self.assertGreater(rate, 0.7 * FREQUENCY, f"cmd_vel at {rate:.1f} Hz, configured {FREQUENCY} Hz")
        self.assertLess(rate, 1.3 * FREQUENCY, f"cmd_vel at {rate:.1f} Hz, configured {FREQUENCY} Hz")

    def test_3_failing_plugin_gives_zero_velocity(self) -> None:
        rospy.set_param("/harness/ProbePlanner/fail", True)
        try:
            self.assertTrue(self.h.wait_for_state("planner_failed"), self.h.current_state())
            self.assertTrue(self.h.wait_for(lambda: self.h.is_zero(self.h.latest_cmd())))
        finally:
            rospy.set_param("/harness/ProbePlanner/fail", False)
        self.assertTrue(self.h.wait_for_state("running"), self.h.current_state())

    def test_4_goal_reached_stops_the_robot(self) -> None:
        rospy.set_param("/harness/ProbePlanner/goal_reached", True)
        self.assertTrue(self.h.wait_for_state("goal_reached"), self.h.current_state())
        self.assertTrue(self.h.wait_for(lambda: self.h.is_zero(self.h.latest_cmd())))
        rospy.set_param("/harness/ProbePlanner/goal_reached", False)
        # A new plan starts the next goal.
        self.h.plan_pub.publish(fx.plan(poses=3))
        self.assertTrue(self.h.wait_for(lambda: (c := self.h.latest_cmd()) is not None and c.linear.x == 3.0))


class BadInput(unittest.TestCase):
    """Every bad input gives zero velocity and a named error, and the harness keeps running."""

    @classmethod
    def setUpClass(cls) -> None:
        cls.h = fx.HarnessFixture()
        cls.h.publish_tf()

    def assert_stopped_with(self, text: str) -> None:
        self.assertTrue(
            self.h.wait_for(lambda: text in self.h.current_state()),
            f"expected state containing {text!r}, got {self.h.current_state()!r}",
        )
        self.assertTrue(self.h.wait_for(lambda: self.h.is_zero(self.h.latest_cmd())))
        self.assertGreater(self.h.count_cmds_over(1.0), 3, "harness stopped publishing")

    def test_1_missing_costmap(self) -> None:
        self.assert_stopped_with("no current costmap on /costmap")

    def test_2_malformed_costmap_is_refused(self) -> None:
        self.h.grid_pub.publish(fx.raw_cost_grid(bad_length=True))
        self.assert_stopped_with("grid data has 1599 cells but width*height is 1600")

    def test_3_plan_in_unknown_frame(self) -> None:
        self.h.stream_grid(fx.raw_cost_grid())
        self.h.plan_pub.publish(fx.plan(frame="nowhere"))
        self.assert_stopped_with("plan frame 'nowhere' cannot be transformed to 'odom'")

    def test_4_empty_plan(self) -> None:
        self.h.plan_pub.publish(fx.plan(poses=0))
        self.assert_stopped_with("empty plan")

    def test_5_recovers_with_a_good_plan_then_stops_when_the_costmap_goes_stale(self) -> None:
        self.h.plan_pub.publish(fx.plan(poses=4))
        self.assertTrue(self.h.wait_for_state("running"), self.h.current_state())
        # The state topic and cmd_vel are separate streams: wait for the cycle's command too.
        self.assertTrue(self.h.wait_for(lambda: getattr(self.h.latest_cmd(), "linear", None) is not None
                                        and self.h.latest_cmd().linear.x == 4.0),
                        f"latest command {self.h.latest_cmd()}")
        # No new grid: after costmap_timeout the costmap is stale.
        self.h.stream_grid(None)
        self.assert_stopped_with("no current costmap")


class InputWait(unittest.TestCase):
    """With ~input_wait on a stepped clock, a cycle runs on the grid of its own time, even when that grid
    arrives after the clock tick (the lock-step bridge publishes it just before the tick)."""

    PERIOD = 0.2

    def setUp(self) -> None:
        from rosgraph_msgs.msg import Clock

        self.h = fx.HarnessFixture()
        self.clock_pub = rospy.Publisher("/clock", Clock, queue_size=1, latch=True)
        self.clock_type = Clock
        self.t = 1.0
        self.tick()
        self.h.publish_tf()

    def tick(self) -> None:
        self.clock_pub.publish(self.clock_type(clock=rospy.Time.from_sec(self.t)))

    def grid(self, cost: int):
        grid = fx.raw_cost_grid()
        grid.header.stamp = rospy.Time.from_sec(self.t)
        mx, my = fx.robot_cell()
        grid.data[my * fx.GRID_SIZE + mx] = cost
        return grid

    def commands(self) -> int:
        with self.h.lock:
            return len(self.h.cmds)

    def test_a_cycle_waits_for_the_grid_stamped_at_its_time(self) -> None:
        self.h.plan_pub.publish(fx.plan(poses=5))
        running = False
        for _ in range(100):  # periods with the grid sent before the tick, until the plugin drives
            self.t += self.PERIOD
            self.h.grid_pub.publish(self.grid(fx.ROBOT_CELL_COST))
            time.sleep(0.05)
            self.tick()
            time.sleep(0.3)
            cmd = self.h.latest_cmd()
            if self.h.current_state() == "running" and cmd is not None and cmd.linear.y == fx.ROBOT_CELL_COST:
                running = True
                break
        self.assertTrue(running, f"the harness never ran the plugin; state {self.h.current_state()!r}")
        # The next period's tick comes first, its grid (another cost under the robot) 0.5 s later.
        before = self.commands()
        self.t += self.PERIOD
        self.tick()
        time.sleep(0.5)
        late = fx.ROBOT_CELL_COST + 1
        self.h.grid_pub.publish(self.grid(late))
        self.assertTrue(self.h.wait_for(lambda: self.commands() > before, 5.0), "no command for the period")
        with self.h.lock:
            first = self.h.cmds[before][1]
        self.assertEqual(first.linear.y, float(late), "the cycle ran on the grid of the period before")


class UnknownPlugin(unittest.TestCase):
    """An unknown plugin name is reported and the robot is held still."""

    def test_unknown_plugin_gives_zero_velocity_and_names_it(self) -> None:
        h = fx.HarnessFixture()
        self.assertTrue(h.wait_for(lambda: "unknown local planner plugin 'no_such_pkg/NoSuchPlanner'" in h.current_state()),
                        h.current_state())
        self.assertIn("hybrid_local_planner_test/ProbePlanner", h.current_state(), "known plugins not listed")
        self.assertTrue(h.wait_for(lambda: h.is_zero(h.latest_cmd())))
        self.assertGreater(h.count_cmds_over(1.0), 3)


if __name__ == "__main__":
    rospy.init_node("harness_checker")
    mode = rospy.get_param("~mode", "nominal")
    cases = {"nominal": NominalCycle, "bad_input": BadInput, "unknown_plugin": UnknownPlugin, "input_wait": InputWait}
    rostest.rosrun("hybrid_local_planner", f"harness_{mode}", cases[mode])
