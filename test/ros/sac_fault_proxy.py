#!/usr/bin/env python3
"""rostest tool: a SacCommand service in front of the real SACPlanner service, injecting faults on demand.

Serves ``~sac_command`` and forwards each request to ``~upstream`` (default
/sac_planner_service/sac_command). A fault is set by publishing on ``~fault`` (std_msgs/String);
``none`` ends it; the active fault is echoed, latched, on ``~active``. A planner under test points
its SAC service name at this proxy.

Faults:
  none          forward unchanged
  nan           answer success with NaN velocities
  garbage       answer success with absurd velocities (1e9, -1e9) and an unknown model id
  refuse        answer success = false with an error message
  exception     fail the call (the client gets a ServiceException)
  slow:SECONDS  wait SECONDS, then forward (a service slower than the caller's deadline)
  down          withdraw the service until the fault ends (the client cannot connect)
"""

from __future__ import annotations

import math
import sys
import threading
import time
from pathlib import Path

try:
    import sac_inference  # noqa: F401
except ImportError:
    sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

import rospy
from std_msgs.msg import String

from sac_inference.generated_service import service_types

SacCommand, _, SacCommandResponse = service_types()
PLAIN_FAULTS = ("none", "nan", "garbage", "refuse", "exception", "down")


def parse_fault(text: str) -> tuple[str, float]:
    """(name, delay s) of a fault string; ValueError for an unknown one."""
    if text.startswith("slow:"):
        delay = float(text.split(":", 1)[1])
        if not (math.isfinite(delay) and delay >= 0):
            raise ValueError(f"slow needs a delay >= 0 s, got {text!r}")
        return "slow", delay
    if text not in PLAIN_FAULTS:
        raise ValueError(f"unknown fault {text!r}; known: {', '.join(PLAIN_FAULTS)}, slow:SECONDS")
    return text, 0.0


class SacFaultProxy:
    """Forwards SacCommand calls, altered by the active fault."""

    def __init__(self) -> None:
        self.upstream_name = rospy.get_param("~upstream", "/sac_planner_service/sac_command")
        self.lock = threading.Lock()
        self.fault, self.delay = "none", 0.0
        self.upstream = rospy.ServiceProxy(self.upstream_name, SacCommand, persistent=False)
        self.service: rospy.Service | None = None
        self.active_pub = rospy.Publisher("~active", String, queue_size=1, latch=True)
        self.advertise()
        self.active_pub.publish(String("none"))
        rospy.Subscriber("~fault", String, self.on_fault)

    def advertise(self) -> None:
        if self.service is None:
            self.service = rospy.Service("~sac_command", SacCommand, self.handle)

    def withdraw(self) -> None:
        if self.service is not None:
            self.service.shutdown("fault: down")
            self.service = None

    def on_fault(self, msg: String) -> None:
        try:
            fault, delay = parse_fault(msg.data)
        except ValueError as error:
            rospy.logerr("sac_fault_proxy: %s", error)
            return
        with self.lock:
            self.fault, self.delay = fault, delay
        if fault == "down":
            self.withdraw()
        else:
            self.advertise()
        rospy.loginfo("sac_fault_proxy: fault %s", msg.data)
        self.active_pub.publish(String(msg.data))

    def handle(self, request):
        with self.lock:
            fault, delay = self.fault, self.delay
        if fault == "nan":
            return SacCommandResponse(True, "", math.nan, math.nan, 0.0, "fault-proxy")
        if fault == "garbage":
            return SacCommandResponse(True, "", 1e9, -1e9, -1.0, "\x00garbage")
        if fault == "refuse":
            return SacCommandResponse(False, "fault: refused", 0.0, 0.0, 0.0, "fault-proxy")
        if fault == "exception":
            raise rospy.ServiceException("fault: exception")
        if fault == "slow":
            time.sleep(delay)
        return self.upstream(request)


if __name__ == "__main__":
    rospy.init_node("sac_fault_proxy")
    SacFaultProxy()
    rospy.spin()
