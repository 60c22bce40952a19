#!/usr/bin/env python3
"""A SacCommand service for rostests whose behaviour the test switches at run time.

Private parameters: ~service_name (default "~sac_command"), ~behaviour (initial, default
"forward"), ~delay (s, for "slow", default 0.3). The topic ~behaviour (std_msgs/String) switches
it: "forward" (0.2 m/s, 0.1 rad/s), "nan", "absurd" (1e6 m/s, -1e6 rad/s), "reject", "slow"
(forward after ~delay) or "absent" (the service is unregistered until another behaviour comes, and
calls on connections made before fail, as they would on a dead node).
"""

from __future__ import annotations

import threading
import time

import rospy
from hybrid_local_planner.srv import SacCommand, SacCommandResponse
from std_msgs.msg import String

BEHAVIOURS = ("forward", "nan", "absurd", "reject", "slow", "absent")


class FakeSacService:
    def __init__(self) -> None:
        self.name = rospy.get_param("~service_name", "~sac_command")
        self.delay = float(rospy.get_param("~delay", 0.3))
        self.lock = threading.Lock()
        self.behaviour = "absent"
        self.service: rospy.Service | None = None
        self.calls = 0
        self.set_behaviour(str(rospy.get_param("~behaviour", "forward")))
        rospy.Subscriber("~behaviour", String, lambda msg: self.set_behaviour(msg.data))

    def set_behaviour(self, behaviour: str) -> None:
        if behaviour not in BEHAVIOURS:
            rospy.logerr(f"fake_sac_service: unknown behaviour {behaviour!r}; known: {', '.join(BEHAVIOURS)}")
            return
        with self.lock:
            self.behaviour = behaviour
            if behaviour == "absent" and self.service is not None:
                self.service.shutdown()
                self.service = None
            elif behaviour != "absent" and self.service is None:
                self.service = rospy.Service(self.name, SacCommand, self.handle)
        rospy.loginfo(f"fake_sac_service: {behaviour}")

    def handle(self, _request: object) -> SacCommandResponse:
        with self.lock:
            behaviour = self.behaviour
            self.calls += 1
        reply = SacCommandResponse(success=True, linear_velocity=0.2, angular_velocity=0.1, inference_time_s=0.001, model_id="fake")
        if behaviour == "absent":
            raise rospy.ServiceException("the service is gone")
        if behaviour == "nan":
            reply.linear_velocity = float("nan")
        elif behaviour == "absurd":
            reply.linear_velocity, reply.angular_velocity = 1e6, -1e6
        elif behaviour == "reject":
            reply.success, reply.linear_velocity, reply.angular_velocity = False, 0.0, 0.0
            reply.error_message = "goal (99.000, 99.000) lies outside the costmap"
        elif behaviour == "slow":
            time.sleep(self.delay)
        return reply


if __name__ == "__main__":
    rospy.init_node("fake_sac_service")
    FakeSacService()
    rospy.spin()
