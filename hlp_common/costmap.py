"""The costmap grid handed to planners and to the observation: costs with their geometry."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Costmap:
    """A costmap_2d-style grid of cost values (see hlp_common.costs).

    Attributes:
        costs: uint8 array indexed [my, mx] (row-major, as costmap_2d stores its char map), so the
            flat index is ``my * size_x + mx``.
        resolution: cell size (m).
        origin_x: x (m) of the lower-left corner of cell (0, 0) in the costmap frame.
        origin_y: y (m) of the lower-left corner of cell (0, 0) in the costmap frame.

    Raises:
        ValueError: when the costs are not a non-empty 2-D uint8 array, or the resolution or the
            origin is not finite (the resolution must also be > 0).
    """

    costs: np.ndarray
    resolution: float
    origin_x: float
    origin_y: float

    def __post_init__(self) -> None:
        costs = self.costs
        if not isinstance(costs, np.ndarray) or costs.ndim != 2 or costs.dtype != np.uint8:
            raise ValueError(
                f"costmap costs must be a 2-D uint8 array, got {type(costs).__name__} "
                f"shape {getattr(costs, 'shape', None)} dtype {getattr(costs, 'dtype', None)}"
            )
        if costs.size == 0:
            raise ValueError("costmap is empty (width or height is 0)")
        if not math.isfinite(self.resolution) or self.resolution <= 0:
            raise ValueError(f"costmap resolution must be finite and > 0, got {self.resolution!r}")
        if not (math.isfinite(self.origin_x) and math.isfinite(self.origin_y)):
            raise ValueError(f"costmap origin must be finite, got ({self.origin_x!r}, {self.origin_y!r})")

    @property
    def size_x(self) -> int:
        """Cells along x."""
        return int(self.costs.shape[1])

    @property
    def size_y(self) -> int:
        """Cells along y."""
        return int(self.costs.shape[0])

    def contains(self, x: float, y: float) -> bool:
        """Whether the point (x, y) in the costmap frame lies on the grid."""
        # Compared as floats: a far point overflows to inf and NaN compares false, neither may raise.
        fx = (x - self.origin_x) / self.resolution
        fy = (y - self.origin_y) / self.resolution
        return 0.0 <= fx < self.size_x and 0.0 <= fy < self.size_y
