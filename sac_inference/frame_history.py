"""Earlier costmaps for the ``polar-v2`` observation: one implementation for training and serving.

A :class:`FrameHistory` keeps the costmaps of the last moments (with their time stamps and
robot poses) and hands back, for an observation at time t, the earlier costmaps nearest to
``t - k * frame_interval`` for k = 1 .. history_frames - 1. When the history does not reach
that far back (the first frames after a start or a reset), the oldest available frame stands
in, and with no earlier frame at all the current costmap itself: the observation then shows
no motion.

The history starts over when the new frame does not continue the old ones: a gap longer
than ``max_gap`` since the previous frame, time going backwards, a different costmap
resolution, or a robot jump longer than ``max_jump`` between two frames (a relocalisation).
The goal is not part of the frames, so a new goal does not reset the history.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from hlp_common.costmap import Costmap
from sac_inference.observation import PolarSpec


@dataclass(frozen=True)
class HistoryLimits:
    """When a frame history starts over.

    Attributes:
        max_gap: longest time (s) between two frames that still continues the history.
        max_jump: longest robot displacement (m) between two frames that still continues the history.
    """

    max_gap: float = 0.5
    max_jump: float = 1.0

    def __post_init__(self) -> None:
        for name in ("max_gap", "max_jump"):
            value = getattr(self, name)
            if not math.isfinite(value) or value <= 0:
                raise ValueError(f"HistoryLimits.{name} must be finite and > 0, got {value!r}")


@dataclass(frozen=True)
class _Frame:
    stamp: float
    costmap: Costmap
    x: float
    y: float


class FrameHistory:
    """Time-stamped earlier costmaps of one robot (one client of the service, one training episode)."""

    def __init__(self, spec: PolarSpec, limits: HistoryLimits | None = None) -> None:
        """Args:
        spec: the observation spec (history_frames, frame_interval).
        limits: when the history starts over (defaults if None).
        """
        self.spec = spec
        self.limits = limits or HistoryLimits()
        self._frames: deque[_Frame] = deque()
        self.resets = 0
        """How many times the history started over because a frame did not continue it."""

    def clear(self) -> None:
        """Forget every frame (a new episode)."""
        self._frames.clear()

    def __len__(self) -> int:
        """Number of frames kept."""
        return len(self._frames)

    def _continues(self, stamp: float, costmap: Costmap, x: float, y: float) -> bool:
        last = self._frames[-1]
        if stamp < last.stamp or stamp - last.stamp > self.limits.max_gap:
            return False
        if abs(costmap.resolution - last.costmap.resolution) > 1e-9:
            return False
        return math.hypot(x - last.x, y - last.y) <= self.limits.max_jump

    def observe(self, stamp: float, costmap: Costmap, robot_pose: tuple[float, float, float]) -> tuple[Costmap, ...]:
        """Add the frame of time ``stamp`` (s) and return the earlier costmaps for its observation.

        Returns ``spec.history_frames - 1`` costmaps, most recent first (empty for ``polar-v1``).

        Raises:
            ValueError: when the stamp or the pose is not finite.
        """
        x, y = float(robot_pose[0]), float(robot_pose[1])
        if not (math.isfinite(stamp) and math.isfinite(x) and math.isfinite(y)):
            raise ValueError(f"frame stamp and robot position must be finite, got {stamp!r}, ({x!r}, {y!r})")
        lags = self.spec.history_frames - 1
        if lags == 0:
            return ()
        if self._frames and not self._continues(stamp, costmap, x, y):
            self._frames.clear()
            self.resets += 1
        earlier = list(self._frames)
        self._frames.append(_Frame(stamp, costmap, x, y))
        # Keep one frame older than the oldest lag needs, so that lag can still be matched.
        horizon = stamp - lags * self.spec.frame_interval
        while len(self._frames) > 2 and self._frames[1].stamp <= horizon:
            self._frames.popleft()
        past = []
        for k in range(1, lags + 1):
            if not earlier:
                past.append(costmap)
                continue
            target = stamp - k * self.spec.frame_interval
            # Nearest in time; on a tie the older frame.
            best = min(earlier, key=lambda f: (abs(f.stamp - target), f.stamp))
            past.append(best.costmap)
        return tuple(past)
