"""Test helper: records the HybridMode messages of a planner and checks the switching rule."""

from __future__ import annotations

import threading
from typing import Any

import rospy
from hybrid_local_planner.msg import HybridMode

#: Reasons of cycles where the switch between DWA and SAC was decided by the path's state.
SWITCHING_REASONS = ("path_clear", "path_blocked", "sac_fallback", "guard_replaced")


class ModeRecorder:
    """Keeps every HybridMode message of one topic, in order."""

    def __init__(self, topic: str) -> None:
        self.lock = threading.Lock()
        self.messages: list[Any] = []
        self.sub = rospy.Subscriber(topic, HybridMode, self._on_mode, queue_size=200)

    def _on_mode(self, msg: Any) -> None:
        with self.lock:
            self.messages.append(msg)

    def snapshot(self) -> list[Any]:
        """A copy of the messages so far."""
        with self.lock:
            return list(self.messages)

    def wait_for(self, predicate: Any, timeout: float) -> Any | None:
        """The first message (from now on, or already received) for which ``predicate`` holds."""
        deadline = rospy.Time.now().to_sec() + timeout if rospy.get_param("/use_sim_time", False) else None
        import time

        wall_deadline = time.monotonic() + timeout
        seen = 0
        while time.monotonic() < wall_deadline and not rospy.is_shutdown():
            messages = self.snapshot()
            for msg in messages[seen:]:
                if predicate(msg):
                    return msg
            seen = len(messages)
            time.sleep(0.02)
        del deadline
        return None


def switching_violations(messages: list[Any], window: int = 3) -> list[str]:
    """Cycles that break the rule "SAC's turn exactly when the last `window` verdicts were all blocked".

    Only cycles decided by the path's state (SWITCHING_REASONS) are judged; a cycle counts only
    when the `window - 1` cycles before it were received too.
    """
    by_cycle = {m.cycle: m for m in messages}
    problems = []
    for msg in messages:
        if msg.reason not in SWITCHING_REASONS:
            continue
        previous = [by_cycle.get(msg.cycle - k) for k in range(1, window)]
        if any(p is None for p in previous):
            continue
        all_blocked = msg.clearance_blocked and all(p.clearance_blocked for p in previous)
        sac_turn = msg.reason != "path_clear"
        if all_blocked != sac_turn:
            verdicts = [p.clearance_blocked for p in reversed(previous)] + [msg.clearance_blocked]
            problems.append(f"cycle {msg.cycle}: verdicts {verdicts} but reason {msg.reason} (mode {msg.mode})")
        if msg.reason == "path_blocked" and msg.mode != "sac":
            problems.append(f"cycle {msg.cycle}: path_blocked but {msg.mode} drove")
        if msg.reason == "path_clear" and msg.mode != "dwa":
            problems.append(f"cycle {msg.cycle}: path_clear but {msg.mode} drove")
    return problems
