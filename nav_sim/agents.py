"""Dynamic obstacles: discs that follow scripted waypoint paths.

An agent is absent before ``appear_time`` and after ``vanish_time``; while present it stands
at its first waypoint until ``start_time``, then walks the polyline at ``speed`` and stops at
the last waypoint (or loops). Agents are not part of the known map: only the LiDAR sees them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass
class DiscAgent:
    """A disc-shaped moving (or standing) obstacle.

    Attributes:
        name: label used in results and plots.
        radius: disc radius (m).
        waypoints: (K >= 1, 2) polyline in the map frame.
        speed: walking speed (m/s) along the polyline.
        start_time: time (s) at which it starts walking.
        appear_time: time (s) from which it exists.
        vanish_time: time (s) from which it no longer exists.
        loop: walk the polyline back and forth forever instead of stopping at its end.
    """

    name: str
    radius: float
    waypoints: np.ndarray
    speed: float = 0.0
    start_time: float = 0.0
    appear_time: float = 0.0
    vanish_time: float = math.inf
    loop: bool = False
    _cumulative: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:

        """Check the fields; raise ValueError naming a bad one."""
        pts = np.asarray(self.waypoints, dtype=np.float64).reshape(-1, 2)
        if len(pts) == 0 or not np.all(np.isfinite(pts)):
            raise ValueError(f"agent '{self.name}': waypoints must be a non-empty finite (K, 2) array")
        if not math.isfinite(self.radius) or self.radius <= 0:
            raise ValueError(f"agent '{self.name}': radius must be > 0, got {self.radius!r}")
        if not math.isfinite(self.speed) or self.speed < 0:
            raise ValueError(f"agent '{self.name}': speed must be >= 0, got {self.speed!r}")
        for name in ("start_time", "appear_time"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"agent '{self.name}': {name} must be finite")
        self.waypoints = pts
        seg = np.hypot(*np.diff(pts, axis=0).T) if len(pts) > 1 else np.zeros(0)
        self._cumulative = np.concatenate([[0.0], np.cumsum(seg)])

    @property
    def path_length(self) -> float:
        """Length (m) of the waypoint polyline."""
        return float(self._cumulative[-1])

    def is_present(self, t: float) -> bool:
        """True if the agent exists at time ``t``."""
        return self.appear_time <= t < self.vanish_time

    def position(self, t: float) -> np.ndarray:
        """Position (2,) at time ``t`` (also defined while absent)."""
        total = self._cumulative[-1]
        s = max(0.0, t - self.start_time) * self.speed
        if total <= 0:
            return self.waypoints[0].copy()
        if self.loop:
            s = s % (2 * total)
            if s > total:
                s = 2 * total - s
        s = min(s, total)
        x = np.interp(s, self._cumulative, self.waypoints[:, 0])
        y = np.interp(s, self._cumulative, self.waypoints[:, 1])
        return np.array([x, y])


def agent_discs(agents: list[DiscAgent], t: float) -> tuple[np.ndarray, np.ndarray]:
    """Centres (M, 2) and radii (M,) of the agents present at time ``t``."""
    present = [a for a in agents if a.is_present(t)]
    if not present:
        return np.zeros((0, 2)), np.zeros(0)
    return np.array([a.position(t) for a in present]), np.array([a.radius for a in present])
