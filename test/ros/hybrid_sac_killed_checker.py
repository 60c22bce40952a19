#!/usr/bin/env python3
"""rostest node: the SAC service dies while SAC drives, then comes back.

From the cycle after the kill DWA's command must be published, every such cycle counted as a
fallback on ~mode; the planner keeps cycling; a restarted service is used again.
"""

from __future__ import annotations

import subprocess
import time
import unittest

import hybrid_fixture
import roslib.packages
import rosnode
import rospy
import rostest
from harness_fixture import HarnessFixture
from hybrid_mode_recorder import ModeRecorder

MODE_TOPIC = "/harness/HybridPlannerROS/mode"
SERVICE_NODE = "/sac_planner_service"


class SacServiceKilled(unittest.TestCase):
    def setUp(self) -> None:
        self.fixture = HarnessFixture()
        self.recorder = ModeRecorder(MODE_TOPIC)
        self.restarted: subprocess.Popen | None = None

    def tearDown(self) -> None:
        if self.restarted is not None:
            self.restarted.terminate()
            self.restarted.wait(timeout=10)

    def test_dwa_drives_from_the_next_cycle_and_sac_again_after_a_restart(self) -> None:
        self.fixture.publish_tf()
        self.fixture.stream_grid(hybrid_fixture.grid())
        self.fixture.plan_pub.publish(hybrid_fixture.plan())
        sac = self.recorder.wait_for(lambda m: m.mode == "sac" and m.sac_status == "ok", 90.0)
        self.assertIsNotNone(sac, f"SAC never drove; last: {self.recorder.snapshot()[-1:]}")

        rosnode.kill_nodes([SERVICE_NODE])
        killed_at = self.recorder.snapshot()[-1].cycle
        time.sleep(5.0)
        after = [m for m in self.recorder.snapshot() if m.cycle > killed_at + 1]
        self.assertGreaterEqual(len(after), 8, "the planner stopped cycling after the service died")
        self.assertEqual([m.mode for m in after if m.mode != "dwa"], [], "someone other than DWA drove")
        self.assertTrue(all(m.reason == "sac_fallback" and m.fallback for m in after), [m.reason for m in after])
        # A dying process may hold its socket for a while: its calls end late until the connection drops.
        self.assertTrue(all(m.sac_status in ("late", "failed", "unavailable") for m in after), [m.sac_status for m in after])
        self.assertIn(after[-1].sac_status, ("failed", "unavailable"), "the dead service was never noticed")
        self.assertTrue(all(m.valid == m.dwa_valid for m in after))
        counts = [m.fallback_count for m in after]
        self.assertEqual(counts, list(range(counts[0], counts[0] + len(counts))), "fallbacks not counted per cycle")
        self.assertIn(SERVICE_NODE + "/sac_command", after[-1].sac_message)

        script = roslib.packages.find_node("hybrid_local_planner", "sac_service_node")
        self.assertTrue(script, "sac_service_node not found")
        self.restarted = subprocess.Popen([script[0], f"__name:={SERVICE_NODE.lstrip('/')}"])
        last = self.recorder.snapshot()[-1].cycle
        back = self.recorder.wait_for(lambda m: m.cycle > last and m.mode == "sac" and m.sac_status == "ok", 90.0)
        self.assertIsNotNone(back, "SAC was not used again after the service came back")


if __name__ == "__main__":
    rospy.init_node("hybrid_sac_killed_checker")
    rostest.rosrun("hybrid_local_planner", "hybrid_sac_killed", SacServiceKilled)
