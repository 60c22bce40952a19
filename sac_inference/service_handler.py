"""Request handling of the SACPlanner inference service, independent of ROS.

The handler reads requests by field name (the fields of ``srv/SacCommand.srv``), so it
accepts the generated rospy request class as well as any object with the same attributes.
A malformed request never raises: it gets a reply with ``success = False``, zero velocities
and an ``error_message`` naming the problem.

A service call is stateless, but a ``polar-v2`` model needs the caller's earlier costmaps.
The handler keeps them: one :class:`~sac_inference.frame_history.FrameHistory` per client
(the caller id of the ROS connection, or the ``client`` argument of :meth:`compute`), stamped
with the request's ``stamp`` (or the handler's clock when it is 0). A history starts over
after a gap, a clock going back, a new costmap resolution or a robot jump (frame_history.py),
and a client silent for ``client_timeout`` seconds is forgotten.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from hlp_common.costmap import Costmap
from sac_inference.frame_history import FrameHistory, HistoryLimits
from sac_inference.observation import OBSERVATION_VERSIONS, build_observation
from sac_inference.policy import LoadedPolicy


class RequestError(ValueError):
    """A request that cannot be answered; the message is sent back to the caller."""


@dataclass
class CommandRequest:
    """Plain mirror of the service request (same field names and units as srv/SacCommand.srv).

    Attributes:
        costmap_data: raw cost values, row-major (index = my * width + mx).
        costmap_width: cells along x.
        costmap_height: cells along y.
        costmap_resolution: cell size (m).
        costmap_origin_x: x (m) of the lower-left corner of cell (0, 0).
        costmap_origin_y: y (m) of the lower-left corner of cell (0, 0).
        robot_x: robot x (m).
        robot_y: robot y (m).
        robot_yaw: robot heading (rad).
        goal_x: goal waypoint x (m).
        goal_y: goal waypoint y (m).
        current_linear_velocity: current v (m/s).
        current_angular_velocity: current w (rad/s).
        stamp: time (s) of the costmap and pose; 0 means "now" by the handler's clock.
        observation_version: version the caller expects; empty accepts the model's.
    """

    costmap_data: Any
    costmap_width: int
    costmap_height: int
    costmap_resolution: float
    costmap_origin_x: float
    costmap_origin_y: float
    robot_x: float
    robot_y: float
    robot_yaw: float
    goal_x: float
    goal_y: float
    current_linear_velocity: float = 0.0
    current_angular_velocity: float = 0.0
    stamp: float = 0.0
    observation_version: str = ""


@dataclass
class CommandReply:
    """Plain mirror of the service response.

    Attributes:
        success: True when the velocities are the policy's answer.
        error_message: why the request was rejected (empty on success).
        linear_velocity: commanded v (m/s), 0 on failure.
        angular_velocity: commanded w (rad/s), 0 on failure.
        inference_time_s: time spent on observation and policy (s).
        model_id: identifier of the answering model.
    """

    success: bool
    error_message: str
    linear_velocity: float
    angular_velocity: float
    inference_time_s: float
    model_id: str


def _finite(name: str, value: Any) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError, OverflowError) as error:  # OverflowError: an int beyond float's range
        raise RequestError(f"{name} is not a number: {value!r}") from error
    if not math.isfinite(number):
        raise RequestError(f"{name} must be finite, got {number}")
    return number


def _cell_count(name: str, value: Any) -> int:
    """An integer cell count; a float must be integral (int() would truncate 2.7 or raise on inf)."""
    if isinstance(value, bool):
        raise RequestError(f"{name} is not an integer: {value!r}")
    try:
        count = int(value)
        if count != value:
            raise ValueError("not integral")
    except (TypeError, ValueError, OverflowError) as error:
        raise RequestError(f"{name} is not an integer: {value!r}") from error
    return count


def _cost_array(data: Any, width: int, height: int) -> np.ndarray:
    if isinstance(data, (bytes, bytearray, memoryview)):
        values = np.frombuffer(bytes(data), dtype=np.uint8)
    else:
        try:
            raw = np.asarray(data)
        except (TypeError, ValueError) as error:
            raise RequestError(f"costmap_data is not a sequence of cost values: {error}") from error
        if raw.ndim != 1 or (raw.size and not np.issubdtype(raw.dtype, np.integer)):
            raise RequestError(f"costmap_data must be a flat sequence of integers, got dtype {raw.dtype} shape {raw.shape}")
        if raw.size and (raw.min() < 0 or raw.max() > 255):
            raise RequestError(f"costmap_data values must be in [0, 255], got [{raw.min()}, {raw.max()}]")
        values = raw.astype(np.uint8)
    if values.size != width * height:
        raise RequestError(f"costmap_data has {values.size} values but costmap_width * costmap_height = {width} * {height} = {width * height}")
    return values.reshape(height, width)


def costmap_from_request(request: Any) -> Costmap:
    """Validated costmap of a request; raises RequestError naming the first problem found."""
    width = _cell_count("costmap_width", request.costmap_width)
    height = _cell_count("costmap_height", request.costmap_height)
    if width <= 0 or height <= 0:
        raise RequestError(f"costmap size must be positive, got {width} x {height}")
    resolution = _finite("costmap_resolution", request.costmap_resolution)
    if resolution <= 0:
        raise RequestError(f"costmap_resolution must be > 0, got {resolution}")
    origin_x = _finite("costmap_origin_x", request.costmap_origin_x)
    origin_y = _finite("costmap_origin_y", request.costmap_origin_y)
    return Costmap(_cost_array(request.costmap_data, width, height), resolution, origin_x, origin_y)


def client_of(request: Any) -> str:
    """Caller id of a rospy request (from its connection header), or "" when it has none."""
    header = getattr(request, "_connection_header", None)
    if isinstance(header, dict):
        return str(header.get("callerid", ""))
    return ""


class SacCommandHandler:
    """Answers service requests with the loaded policy, keeping each client's earlier costmaps for ``polar-v2``."""

    def __init__(
        self,
        policy: LoadedPolicy,
        clock: Callable[[], float] = time.monotonic,
        history_limits: HistoryLimits | None = None,
        client_timeout: float = 30.0,
    ) -> None:
        """Args:
        policy: the verified model that answers every request.
        clock: time (s) used for requests whose stamp is 0, and to forget silent clients.
        history_limits: when a client's frame history starts over (polar-v2 only).
        client_timeout: a client silent this long (s, by ``clock``) loses its frame history.
        """
        self.policy = policy
        self.clock = clock
        self.history_limits = history_limits or HistoryLimits()
        self.client_timeout = client_timeout
        self._histories: dict[str, FrameHistory] = {}
        self._last_seen: dict[str, float] = {}

    def history_of(self, client: str) -> FrameHistory:
        """The frame history of ``client`` (created on first use)."""
        now = self.clock()
        for name in [c for c, seen in self._last_seen.items() if now - seen > self.client_timeout and c != client]:
            self._histories.pop(name, None)
            self._last_seen.pop(name, None)
        self._last_seen[client] = now
        if client not in self._histories:
            self._histories[client] = FrameHistory(self.policy.spec, self.history_limits)
        return self._histories[client]

    def _check_version(self, request: Any) -> None:
        expected = getattr(request, "observation_version", "") or ""
        if not isinstance(expected, str):
            raise RequestError(f"observation_version must be a string, got {expected!r}")
        if expected and expected not in OBSERVATION_VERSIONS:
            raise RequestError(f"unknown observation_version {expected!r}; known: {', '.join(OBSERVATION_VERSIONS)}")
        if expected and expected != self.policy.observation_version:
            raise RequestError(
                f"request expects observation version {expected!r} but model {self.policy.model_id} uses {self.policy.observation_version!r}"
            )

    def _stamp(self, request: Any) -> float:
        stamp = _finite("stamp", getattr(request, "stamp", 0.0) or 0.0)
        if stamp < 0:
            raise RequestError(f"stamp must be >= 0, got {stamp}")
        return stamp if stamp > 0 else self.clock()

    def compute(self, request: Any, client: str | None = None) -> CommandReply:
        """Reply to one request; never raises.

        Args:
            request: a SacCommand request (or any object with its fields).
            client: whose frame history the request continues (default: the ROS caller id).
        """
        started = time.perf_counter()
        try:
            self._check_version(request)
            stamp = self._stamp(request)
            costmap = costmap_from_request(request)
            pose = (_finite("robot_x", request.robot_x), _finite("robot_y", request.robot_y), _finite("robot_yaw", request.robot_yaw))
            goal = (_finite("goal_x", request.goal_x), _finite("goal_y", request.goal_y))
            velocity = (_finite("current_linear_velocity", request.current_linear_velocity), _finite("current_angular_velocity", request.current_angular_velocity))
            if not costmap.contains(*goal):
                raise RequestError(f"goal ({goal[0]:.3f}, {goal[1]:.3f}) lies outside the costmap")
            if not costmap.contains(pose[0], pose[1]):
                raise RequestError(f"robot position ({pose[0]:.3f}, {pose[1]:.3f}) lies outside the costmap")
            past = ()
            if self.policy.spec.history_frames > 1:
                past = self.history_of(client_of(request) if client is None else client).observe(stamp, costmap, pose)
            observation = build_observation(costmap, pose, goal, velocity, self.policy.spec, past)
            linear, angular = self.policy.command(observation)
            if not (math.isfinite(linear) and math.isfinite(angular)):
                raise RequestError(f"policy produced a non-finite command ({linear}, {angular})")
        except RequestError as error:
            return self._failure(str(error), started)
        except Exception as error:  # noqa: BLE001 - a bad request must never take the node down
            return self._failure(f"internal error: {type(error).__name__}: {error}", started)
        return CommandReply(True, "", linear, angular, time.perf_counter() - started, self.policy.model_id)

    def _failure(self, message: str, started: float) -> CommandReply:
        return CommandReply(False, message, 0.0, 0.0, time.perf_counter() - started, self.policy.model_id)

    def handle(self, request: Any, response_type: Callable[..., Any]) -> Any:
        """Reply to ``request`` as an instance of ``response_type`` (e.g. the generated SacCommandResponse)."""
        reply = self.compute(request)
        return response_type(
            success=reply.success,
            error_message=reply.error_message,
            linear_velocity=reply.linear_velocity,
            angular_velocity=reply.angular_velocity,
            inference_time_s=reply.inference_time_s,
            model_id=reply.model_id,
        )
