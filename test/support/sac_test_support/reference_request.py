"""A fixed, realistic service request (known costmap, pose, goal, velocity) for checks and benchmarks."""

from __future__ import annotations

import numpy as np

from hlp_common.costmap import Costmap
from hlp_common.costs import FREE_SPACE, LETHAL_OBSTACLE
from hlp_common.inflation import InflationParams, inflate
from sac_inference.observation import build_observation
from sac_inference.service_handler import CommandRequest


def reference_costmap(width: int = 120, height: int = 120, resolution: float = 0.05) -> np.ndarray:
    """Inflated uint8 costmap [my, mx]: a 0.4 m box 1 m ahead of the centre, a wall on the left, unknown corner."""
    grid = np.full((height, width), FREE_SPACE, dtype=np.uint8)
    cx, cy = width // 2, height // 2
    box = round(0.2 / resolution)
    ahead = round(1.0 / resolution)
    grid[cy - box : cy + box, cx + ahead - box : cx + ahead + box] = LETHAL_OBSTACLE
    grid[cy + round(1.2 / resolution), :] = LETHAL_OBSTACLE
    costs = inflate(grid, resolution, InflationParams(inscribed_radius=0.22))
    costs[:10, :10] = 255
    return costs


def reference_request() -> CommandRequest:
    """Request with the reference costmap centred on the robot, which heads +x towards a goal behind the box."""
    resolution = 0.05
    costs = reference_costmap(resolution=resolution)
    height, width = costs.shape
    return CommandRequest(
        costmap_data=costs.tobytes(),
        costmap_width=width,
        costmap_height=height,
        costmap_resolution=resolution,
        costmap_origin_x=-width * resolution / 2,
        costmap_origin_y=-height * resolution / 2,
        robot_x=0.0,
        robot_y=0.0,
        robot_yaw=0.1,
        goal_x=2.0,
        goal_y=-0.3,
        current_linear_velocity=0.3,
        current_angular_velocity=0.0,
    )


def reference_command(policy, request: CommandRequest | None = None) -> tuple[float, float]:
    """The policy's (v, w) for a request on the reference costmap, computed in-process (no service).

    For a ``polar-v2`` model this is the answer to a client's first request: no earlier frame
    yet, so every history channel repeats the current costmap.
    """
    request = request if request is not None else reference_request()
    costmap = Costmap(reference_costmap(), request.costmap_resolution, request.costmap_origin_x, request.costmap_origin_y)
    observation = build_observation(
        costmap,
        (request.robot_x, request.robot_y, request.robot_yaw),
        (request.goal_x, request.goal_y),
        (request.current_linear_velocity, request.current_angular_velocity),
        policy.spec,
        (costmap,) * (policy.spec.history_frames - 1),
    )
    return policy.command(observation)
