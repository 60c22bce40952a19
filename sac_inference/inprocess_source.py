"""SAC commands computed in this process: the service's request handling without the transport.

The simulator's SAC and hybrid planners ask SAC through :class:`InProcessSacSource`. It builds the
same request the ROS client sends (the fields of ``srv/SacCommand.srv``) and answers it with
:class:`~sac_inference.service_handler.SacCommandHandler`, so validation, observation and policy are
those of ``sac_service_node``. Nothing here raises on bad input: a request that cannot be answered
gets a reply with ``success = False`` and an ``error_message`` naming the problem, exactly as the
service would send it.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from sac_inference.policy import LoadedPolicy, load_policy
from sac_inference.service_handler import CommandReply, CommandRequest, SacCommandHandler


def command_request(
    costs: Any,
    resolution: float,
    origin: Sequence[float],
    pose: Sequence[float],
    goal: Sequence[float],
    velocity: Sequence[float],
    stamp: float = 0.0,
) -> CommandRequest:
    """The service request for one SAC query.

    Args:
        costs: local costmap, 2-D (height, width) cost values indexed [my, mx].
        resolution: cell size (m).
        origin: (x, y) of the lower-left corner of cell (0, 0) (m).
        pose: robot (x, y, yaw) in the costmap frame.
        goal: goal waypoint (x, y) in the costmap frame.
        velocity: current (v m/s, w rad/s).
        stamp: time (s) of the costmap and pose (the simulated clock); 0: the handler's clock.

    Raises:
        ValueError: the costs are not a 2-D array, or a vector has the wrong length.
    """
    grid = np.asarray(costs)
    if grid.ndim != 2:
        raise ValueError(f"costs must be a 2-D (height, width) array, got shape {grid.shape}")
    for name, value, size in (("origin", origin, 2), ("pose", pose, 3), ("goal", goal, 2), ("velocity", velocity, 2)):
        if len(value) != size:
            raise ValueError(f"{name} must have {size} values, got {len(value)}")
    height, width = grid.shape
    return CommandRequest(
        costmap_data=np.ascontiguousarray(grid).reshape(-1),
        costmap_width=int(width),
        costmap_height=int(height),
        costmap_resolution=resolution,
        costmap_origin_x=origin[0],
        costmap_origin_y=origin[1],
        robot_x=pose[0],
        robot_y=pose[1],
        robot_yaw=pose[2],
        goal_x=goal[0],
        goal_y=goal[1],
        current_linear_velocity=velocity[0],
        current_angular_velocity=velocity[1],
        stamp=stamp,
    )


class InProcessSacSource:
    """Answers SAC queries with a loaded policy in this process.

    Args:
        policy: the policy to answer with; default: the model at ``model_path``.
        model_path: a model file (``.pt`` with its card beside it); default: the shipped model.

    Attributes:
        handler: the service's request handling around the policy.
        requests: queries answered so far.
        failures: queries answered with ``success = False``.
        last_error: the error message of the latest failed query ("" before any).
        client: the caller name under which the handler keeps this source's earlier costmaps
            (``polar-v2``); unique per source, so one source per run gives one history per run.
    """

    _instances = 0

    def __init__(self, policy: LoadedPolicy | None = None, model_path: str | Path | None = None) -> None:
        self.handler = SacCommandHandler(policy if policy is not None else load_policy(model_path))
        self.requests = 0
        self.failures = 0
        self.last_error = ""
        InProcessSacSource._instances += 1
        self.client = f"inprocess-{InProcessSacSource._instances}"

    @property
    def model_id(self) -> str:
        """Identifier of the answering model."""
        return self.handler.policy.model_id

    def compute(
        self,
        costs: Any,
        resolution: float,
        origin: Sequence[float],
        pose: Sequence[float],
        goal: Sequence[float],
        velocity: Sequence[float],
        stamp: float = 0.0,
    ) -> CommandReply:
        """The reply to one query (arguments as for :func:`command_request`); never raises."""
        started = time.perf_counter()
        self.requests += 1
        try:
            request = command_request(costs, resolution, origin, pose, goal, velocity, stamp)
        except (TypeError, ValueError) as error:
            reply = CommandReply(False, f"malformed request: {error}", 0.0, 0.0, time.perf_counter() - started, self.model_id)
        else:
            reply = self.handler.compute(request, client=self.client)
        if not reply.success:
            self.failures += 1
            self.last_error = reply.error_message
        return reply

    __call__ = compute
