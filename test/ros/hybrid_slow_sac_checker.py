#!/usr/bin/env python3
"""rostest node: a SAC service slower than sac_timeout.

Every cycle on the blocked path must fall back to DWA (the late answer never drives, not even in
a later cycle), the wait for SAC must end at the deadline, and the control rate must hold.
"""

from __future__ import annotations

import itertools
import statistics
import time
import unittest

import hybrid_fixture
import rospy
import rostest
from harness_fixture import HarnessFixture
from hybrid_mode_recorder import ModeRecorder

MODE_TOPIC = "/harness/HybridPlannerROS/mode"


class SlowSacService(unittest.TestCase):
    def test_every_cycle_falls_back_within_the_deadline(self) -> None:
        fixture = HarnessFixture()
        recorder = ModeRecorder(MODE_TOPIC)
        fixture.publish_tf()
        fixture.stream_grid(hybrid_fixture.grid())
        fixture.plan_pub.publish(hybrid_fixture.plan())
        first = recorder.wait_for(lambda m: m.path_blocked, 60.0)
        self.assertIsNotNone(first, "the path never counted as blocked")
        time.sleep(4.0)
        timeout = rospy.get_param("/harness/HybridPlannerROS/hybrid/sac_timeout")
        period = 1.0 / rospy.get_param("/harness/controller_frequency")
        blocked = [m for m in recorder.snapshot() if m.cycle >= first.cycle]
        self.assertGreaterEqual(len(blocked), 10)
        self.assertEqual([m.mode for m in blocked if m.mode != "dwa"], [])
        self.assertTrue(all(m.reason == "sac_fallback" and m.sac_status == "late" for m in blocked),
                        {(m.reason, m.sac_status) for m in blocked})
        # Waiting ends at the deadline (plus scheduling slack on a loaded machine), never at the answer.
        self.assertLess(max(m.sac_wait for m in blocked), timeout + 0.05)
        self.assertLess(max(m.sac_latency for m in blocked), timeout + 0.1)
        busy = [m for m in blocked if "still unanswered" in m.sac_message]
        self.assertTrue(busy, "a request was sent while the previous one was on the wire")
        counts = [m.fallback_count for m in blocked]
        self.assertEqual(counts, list(range(counts[0], counts[0] + len(counts))))
        stamps = [m.header.stamp.to_sec() for m in blocked]
        interval = statistics.median(b - a for a, b in itertools.pairwise(stamps))
        self.assertLess(abs(interval - period), 0.25 * period, f"control period {interval:.3f} s, wanted {period:.3f} s")


if __name__ == "__main__":
    rospy.init_node("hybrid_slow_sac_checker")
    rostest.rosrun("hybrid_local_planner", "hybrid_slow_sac", SlowSacService)
