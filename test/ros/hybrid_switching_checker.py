#!/usr/bin/env python3
"""rostest node: HybridPlannerROS in the harness, on the simulator, meets an obstacle on its path.

SAC must take over exactly at the third blocked verdict in a row, DWA must take back over at the
first clear one, and the robot must reach the goal without a collision.
"""

from __future__ import annotations

import threading
import time
import unittest

import rospy
import rostest
from hybrid_mode_recorder import ModeRecorder, switching_violations
from std_msgs.msg import String

MODE_TOPIC = "/move_base/HybridPlannerROS/mode"


class HybridSwitching(unittest.TestCase):
    def setUp(self) -> None:
        self.lock = threading.Lock()
        self.outcome: str | None = None
        self.recorder = ModeRecorder(MODE_TOPIC)
        rospy.Subscriber("/nav_sim_bridge/outcome", String, self.on_outcome)

    def on_outcome(self, msg: String) -> None:
        with self.lock:
            self.outcome = msg.data

    def test_sac_drives_past_the_obstacle_and_dwa_takes_back_over(self) -> None:
        deadline = time.monotonic() + float(rospy.get_param("~run_timeout", 150.0))
        while time.monotonic() < deadline and self.outcome is None and not rospy.is_shutdown():
            time.sleep(0.2)
        time.sleep(0.5)
        messages = self.recorder.snapshot()
        self.assertTrue(messages, f"nothing on {MODE_TOPIC}")
        drivers = [m.mode for m in messages]
        summary = f"{len(messages)} cycles, sac {drivers.count('sac')}, dwa {drivers.count('dwa')}, stop {drivers.count('stop')}"
        self.assertEqual(self.outcome, "success", f"run ended {self.outcome!r}; {summary}")

        cycles = [m.cycle for m in messages]
        self.assertEqual(cycles, list(range(cycles[0], cycles[0] + len(cycles))), "mode messages were lost")
        self.assertTrue(all(m.configured_mode == "hybrid" for m in messages))
        self.assertEqual(switching_violations(messages), [])

        first_turn = next((i for i, m in enumerate(messages) if m.reason in ("path_blocked", "sac_fallback")), None)
        self.assertIsNotNone(first_turn, f"the path never counted as blocked; {summary}")
        self.assertEqual(messages[first_turn].sac_status, "ok",
                         f"the SAC service was not answering when the obstacle came: {messages[first_turn].sac_message}")
        first_sac = next((i for i, m in enumerate(messages) if m.mode == "sac"), None)
        self.assertEqual(first_sac, first_turn, f"SAC did not drive at the first blocked turn; {summary}")
        self.assertGreaterEqual(first_sac, 3)
        before = messages[first_sac - 3 : first_sac + 1]
        self.assertEqual([m.clearance_blocked for m in before], [False, True, True, True])
        self.assertEqual([m.mode for m in before], ["dwa", "dwa", "dwa", "sac"])
        self.assertEqual(list(messages[first_sac].blocked_history), [True, True, True])
        self.assertGreater(messages[first_sac].first_blocked_distance, 0.0)
        self.assertGreaterEqual(messages[first_sac].sac_goal_index, 0)

        last_sac = max(i for i, m in enumerate(messages) if m.mode == "sac")
        self.assertLess(last_sac, len(messages) - 1, "SAC still drove at the end")
        back = messages[last_sac + 1]
        self.assertEqual(back.mode, "dwa")
        self.assertFalse(back.clearance_blocked)
        self.assertEqual(back.reason, "path_clear")
        self.assertEqual(messages[-1].fallback_count, 0, "SAC fell back although the service was up")


if __name__ == "__main__":
    rospy.init_node("hybrid_switching_checker")
    rostest.rosrun("hybrid_local_planner", "hybrid_switching", HybridSwitching)
