"""Test helper: a static robot in front of an obstacle on its plan, for the hybrid planner's rostests.

The robot stands at the harness fixture's pose; the plan runs 1.5 m straight ahead; a lethal
box with its inscribed ring sits 0.7 m ahead on the plan, so the path is blocked from the first
cycle. Grids are 4 x 4 m at 0.05 m with raw costmap_2d values.
"""

from __future__ import annotations

import math

import rospy
from geometry_msgs.msg import PoseStamped
from harness_fixture import ROBOT_X, ROBOT_Y, ROBOT_YAW
from nav_msgs.msg import OccupancyGrid, Path

SIZE, RES, ORIGIN = 80, 0.05, (-1.0, 0.0)
BOX_AHEAD, BOX_HALF, INSCRIBED = 0.7, 0.1, 0.225
PLAN_LENGTH = 1.5


def ahead(distance: float) -> tuple[float, float]:
    """The point `distance` m straight ahead of the robot."""
    return ROBOT_X + distance * math.cos(ROBOT_YAW), ROBOT_Y + distance * math.sin(ROBOT_YAW)


def grid(obstacle: bool = True, unknown: bool = False) -> OccupancyGrid:
    """Free (or all unknown) cells, with the box ahead when `obstacle`."""
    cells = [255 if unknown else 0] * (SIZE * SIZE)
    if obstacle:
        bx, by = ahead(BOX_AHEAD)
        for my in range(SIZE):
            for mx in range(SIZE):
                x, y = ORIGIN[0] + (mx + 0.5) * RES, ORIGIN[1] + (my + 0.5) * RES
                d = math.hypot(x - bx, y - by)
                if d <= BOX_HALF:
                    cells[my * SIZE + mx] = 254
                elif d <= BOX_HALF + INSCRIBED:
                    cells[my * SIZE + mx] = 253
    msg = OccupancyGrid()
    msg.header.frame_id = "odom"
    msg.header.stamp = rospy.Time.now()
    msg.info.width = msg.info.height = SIZE
    msg.info.resolution = RES
    msg.info.origin.position.x, msg.info.origin.position.y = ORIGIN
    msg.info.origin.orientation.w = 1.0
    msg.data = [c - 256 if c > 127 else c for c in cells]
    return msg


def plan(offset: tuple[float, float] = (0.0, 0.0), length: float = PLAN_LENGTH, step: float = 0.05) -> Path:
    """A straight plan ahead of the robot (shifted by `offset`, m)."""
    path = Path()
    path.header.frame_id = "odom"
    path.header.stamp = rospy.Time.now()
    for i in range(round(length / step) + 1):
        x, y = ahead(i * step)
        p = PoseStamped()
        p.header.frame_id = "odom"
        p.pose.position.x, p.pose.position.y = x + offset[0], y + offset[1]
        p.pose.orientation.z, p.pose.orientation.w = math.sin(ROBOT_YAW / 2), math.cos(ROBOT_YAW / 2)
        path.poses.append(p)
    return path
