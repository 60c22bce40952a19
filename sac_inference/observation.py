"""Polar observation of the local costmap: the single implementation used in training and serving.

The observation has two parts (see docs/observation.md for the exact specification):

* ``image``: float32 array of shape (C, num_angle_bins, num_range_bins). Rows are angles around
  the robot (row ``num_angle_bins // 2`` is the robot heading, angles grow counter-clockwise
  with the row index), columns are distances from the robot. Channel 0 holds costmap costs
  scaled to [0, 1], channel 1 holds the goal waypoint as a single cell set to 1. Version
  ``polar-v1`` has these two channels; ``polar-v2`` adds ``history_frames - 1`` channels with
  the costs of earlier costmaps, sampled around the robot's current pose, so that a moving
  obstacle shows where it was (most recent first).
* ``vector``: float32 array of shape (5,): goal distance, sine and cosine of the goal bearing,
  and the current linear and angular velocity, each scaled as documented.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from functools import lru_cache

import numpy as np

from hlp_common.costmap import Costmap
from hlp_common.costs import LETHAL_OBSTACLE, NO_INFORMATION

POLAR_V1 = "polar-v1"
"""One cost frame and the goal: the layout of the first shipped model."""

POLAR_V2 = "polar-v2"
"""``history_frames`` cost frames (the current one and earlier ones) and the goal."""

OBSERVATION_VERSIONS = (POLAR_V1, POLAR_V2)
"""Every observation version this code builds; a model carries one of them."""

OBSERVATION_VERSION = POLAR_V1
"""Version of the default PolarSpec (history_frames = 1)."""

VECTOR_SIZE = 5
"""Length of the observation's vector part."""

VECTOR_LIMIT = 3.0
"""Every vector component is clipped to [-VECTOR_LIMIT, VECTOR_LIMIT]."""


@dataclass(frozen=True)
class PolarSpec:
    """Geometry and scaling of the polar observation.

    Attributes:
        num_range_bins: number of distance bins (image columns).
        num_angle_bins: number of angle bins (image rows), covering the full circle.
        max_range: distance (m) covered by the range bins; bin j spans [j, j + 1) * max_range / num_range_bins.
        range_subsamples: sample points per bin along the range axis.
        angle_subsamples: sample points per bin along the angle axis.
        unknown_cost: cost value substituted for NO_INFORMATION (255) cells and for points outside the costmap.
        goal_distance_clip: distance (m) at which the vector's goal distance saturates.
        linear_speed_scale: linear velocity (m/s) that maps to 1 in the vector.
        angular_speed_scale: angular velocity (rad/s) that maps to 1 in the vector.
        history_frames: cost frames in the image: 1 is ``polar-v1``; 2 or more is ``polar-v2``
            (the current frame plus history_frames - 1 earlier ones).
        frame_interval: time (s) between the stacked cost frames (``polar-v2``; the training control period).
    """

    num_range_bins: int = 30
    num_angle_bins: int = 48
    max_range: float = 3.0
    range_subsamples: int = 2
    angle_subsamples: int = 4
    unknown_cost: int = 0
    goal_distance_clip: float = 6.0
    linear_speed_scale: float = 0.55
    angular_speed_scale: float = 1.0
    history_frames: int = 1
    frame_interval: float = 0.2

    def __post_init__(self) -> None:
        for name in ("num_range_bins", "num_angle_bins", "range_subsamples", "angle_subsamples", "history_frames"):
            value = getattr(self, name)
            if not isinstance(value, int) or value < 1:
                raise ValueError(f"PolarSpec.{name} must be a positive integer, got {value!r}")
        for name in ("max_range", "goal_distance_clip", "linear_speed_scale", "angular_speed_scale", "frame_interval"):
            value = getattr(self, name)
            if not math.isfinite(value) or value <= 0:
                raise ValueError(f"PolarSpec.{name} must be finite and > 0, got {value!r}")
        if not 0 <= self.unknown_cost <= LETHAL_OBSTACLE:
            raise ValueError(f"PolarSpec.unknown_cost must be in [0, 254], got {self.unknown_cost!r}")
        if not self.range_bin_size > 0:
            raise ValueError(f"PolarSpec.max_range / num_range_bins must be > 0, got {self.max_range!r} / {self.num_range_bins}")

    @property
    def range_bin_size(self) -> float:
        """Width (m) of one range bin."""
        return self.max_range / self.num_range_bins

    @property
    def angle_bin_size(self) -> float:
        """Width (rad) of one angle bin."""
        return 2.0 * math.pi / self.num_angle_bins

    @property
    def heading_row(self) -> int:
        """Image row whose angle bin is centred on the robot heading."""
        return self.num_angle_bins // 2

    @property
    def version(self) -> str:
        """Observation version of this layout: ``polar-v1`` for one cost frame, ``polar-v2`` for more."""
        return POLAR_V1 if self.history_frames == 1 else POLAR_V2

    @property
    def image_shape(self) -> tuple[int, int, int]:
        """(channels, rows, columns) of the image part: history_frames cost channels plus the goal channel."""
        return (self.history_frames + 1, self.num_angle_bins, self.num_range_bins)

    def to_dict(self) -> dict:
        """Plain dictionary of the fields, for model cards."""
        return asdict(self)


@dataclass(frozen=True)
class Observation:
    """One polar observation.

    Attributes:
        image: float32 (history_frames + 1, num_angle_bins, num_range_bins) polar image.
        vector: float32 (5,) goal and velocity features.
    """

    image: np.ndarray
    vector: np.ndarray


def _require_finite(name: str, *values: float) -> None:
    for value in values:
        if not math.isfinite(value):
            raise ValueError(f"{name} must be finite, got {values!r}")


@lru_cache(maxsize=16)
def _sample_offsets(spec: PolarSpec) -> tuple[np.ndarray, np.ndarray]:
    """Robot-frame ranges and angles of the sample points, each (A, R, S) with S sub-samples per bin."""
    dr = spec.range_bin_size
    da = spec.angle_bin_size
    sub_r = (np.arange(spec.range_subsamples) + 0.5) / spec.range_subsamples
    sub_a = (np.arange(spec.angle_subsamples) + 0.5) / spec.angle_subsamples - 0.5
    ranges = (np.arange(spec.num_range_bins)[:, None] + sub_r[None, :]) * dr  # (R, sr)
    centres = (np.arange(spec.num_angle_bins) - spec.heading_row) * da  # (A,)
    angles = centres[:, None] + sub_a[None, :] * da  # (A, sa)
    rr = np.broadcast_to(ranges[None, :, :, None], (spec.num_angle_bins, spec.num_range_bins, spec.range_subsamples, spec.angle_subsamples))
    aa = np.broadcast_to(angles[:, None, None, :], rr.shape)
    shape = (spec.num_angle_bins, spec.num_range_bins, spec.range_subsamples * spec.angle_subsamples)
    return np.ascontiguousarray(rr).reshape(shape), np.ascontiguousarray(aa).reshape(shape)


def polar_sample_points(robot_x: float, robot_y: float, robot_yaw: float, spec: PolarSpec) -> tuple[np.ndarray, np.ndarray]:
    """Costmap-frame (x, y) of every bin's sample points, each (A, R, S), for the robot pose."""
    _require_finite("robot pose", robot_x, robot_y, robot_yaw)
    ranges, angles = _sample_offsets(spec)
    world_angle = angles + robot_yaw
    return robot_x + ranges * np.cos(world_angle), robot_y + ranges * np.sin(world_angle)


def polar_costs_at(costmap: Costmap, x: np.ndarray, y: np.ndarray, spec: PolarSpec) -> np.ndarray:
    """The largest cost at each bin's sample points (x, y from :func:`polar_sample_points`), divided by 254."""
    with np.errstate(over="ignore", invalid="ignore"):  # far poses overflow to inf: outside the grid
        fx = np.floor((x - costmap.origin_x) / costmap.resolution)
        fy = np.floor((y - costmap.origin_y) / costmap.resolution)
    height, width = costmap.costs.shape
    # Compare as floats and convert only cells on the grid: a cast of inf or NaN to int is undefined.
    inside = (fx >= 0) & (fx < width) & (fy >= 0) & (fy < height)
    values = np.full(fx.shape, spec.unknown_cost, dtype=np.uint8)
    values[inside] = costmap.costs[fy[inside].astype(np.int64), fx[inside].astype(np.int64)]
    values[values == NO_INFORMATION] = spec.unknown_cost
    return values.max(axis=2).astype(np.float32) / np.float32(LETHAL_OBSTACLE)


def polar_cost_image(costmap: Costmap, robot_x: float, robot_y: float, robot_yaw: float, spec: PolarSpec) -> np.ndarray:
    """Channel 0 of the image: the largest cost found at each bin's sample points, divided by 254.

    Sample points outside the grid and NO_INFORMATION cells count as ``spec.unknown_cost``.
    Returns a float32 (num_angle_bins, num_range_bins) array in [0, 1].
    """
    x, y = polar_sample_points(robot_x, robot_y, robot_yaw, spec)
    return polar_costs_at(costmap, x, y, spec)


def goal_in_robot_frame(robot_x: float, robot_y: float, robot_yaw: float, goal_x: float, goal_y: float) -> tuple[float, float]:
    """(distance m, bearing rad in (-pi, pi]) of the goal as seen from the robot; bearing > 0 is to the left."""
    _require_finite("robot pose", robot_x, robot_y, robot_yaw)
    _require_finite("goal", goal_x, goal_y)
    dx = goal_x - robot_x
    dy = goal_y - robot_y
    distance = math.hypot(dx, dy)
    bearing = math.atan2(dy, dx) - robot_yaw
    bearing = math.atan2(math.sin(bearing), math.cos(bearing))
    return distance, bearing


def goal_bin(distance: float, bearing: float, spec: PolarSpec) -> tuple[int, int]:
    """(row, column) of the goal cell; goals beyond max_range go to the last column."""
    row = (round(bearing / spec.angle_bin_size) + spec.heading_row) % spec.num_angle_bins
    last = spec.num_range_bins - 1
    column = last if distance >= spec.max_range else min(int(distance / spec.range_bin_size), last)
    return row, column


def build_observation(
    costmap: Costmap,
    robot_pose: tuple[float, float, float],
    goal: tuple[float, float],
    velocity: tuple[float, float],
    spec: PolarSpec,
    past_costmaps: Sequence[Costmap] = (),
) -> Observation:
    """Build the full observation.

    Args:
        costmap: the local costmap (raw costmap_2d values).
        robot_pose: (x m, y m, yaw rad) of the robot in the costmap frame.
        goal: (x m, y m) of the goal waypoint in the costmap frame.
        velocity: current (linear m/s, angular rad/s) velocity of the robot.
        spec: the polar geometry and scaling.
        past_costmaps: ``polar-v2`` only: the earlier costmaps, most recent first, exactly
            ``spec.history_frames - 1`` of them (see frame_history.FrameHistory); each is sampled
            around the current pose, in the same (costmap) frame.

    Raises:
        ValueError: when any pose, goal or velocity value is NaN or infinite, or the number of
            past costmaps does not fit the spec's version.
    """
    expected = spec.history_frames - 1
    if len(past_costmaps) != expected:
        raise ValueError(
            f"observation version {spec.version} needs {expected} past costmaps (history_frames {spec.history_frames}), got {len(past_costmaps)}"
        )
    robot_x, robot_y, robot_yaw = (float(v) for v in robot_pose)
    goal_x, goal_y = (float(v) for v in goal)
    linear, angular = (float(v) for v in velocity)
    _require_finite("velocity", linear, angular)
    distance, bearing = goal_in_robot_frame(robot_x, robot_y, robot_yaw, goal_x, goal_y)
    image = np.zeros(spec.image_shape, dtype=np.float32)
    x, y = polar_sample_points(robot_x, robot_y, robot_yaw, spec)
    image[0] = polar_costs_at(costmap, x, y, spec)
    row, column = goal_bin(distance, bearing, spec)
    image[1, row, column] = 1.0
    for k, past in enumerate(past_costmaps):
        # The same costmap object as the current one (no earlier frame yet) gives the same channel.
        image[2 + k] = image[0] if past is costmap else polar_costs_at(past, x, y, spec)
    vector = np.array(
        [
            min(distance, spec.goal_distance_clip) / spec.max_range,
            math.sin(bearing),
            math.cos(bearing),
            linear / spec.linear_speed_scale,
            angular / spec.angular_speed_scale,
        ],
        dtype=np.float64,
    )
    # Clip before narrowing to float32, so a huge velocity saturates instead of overflowing to inf.
    return Observation(image=image, vector=np.clip(vector, -VECTOR_LIMIT, VECTOR_LIMIT).astype(np.float32))
