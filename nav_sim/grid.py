"""Static occupancy grid of a world, with costmap_2d's cell conventions.

Cells are indexed ``[my, mx]`` (row = y), so the flat index is ``my * size_x + mx``. The
origin is the outer corner of cell (0, 0); the centre of cell (mx, my) is
``origin + (m + 0.5) * resolution``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hlp_common.costs import FREE_SPACE, LETHAL_OBSTACLE, NO_INFORMATION

#: Occupancy values, as nav_msgs/OccupancyGrid uses them.
OCC_FREE = 0
OCC_OCCUPIED = 100
OCC_UNKNOWN = -1


@dataclass
class GridMap:
    """A static occupancy grid.

    Attributes:
        occupancy: int8 array (size_y, size_x): 0 free, 100 occupied, -1 unknown; values in
            1..99 (map_server's "scale" mode) count as occupied from ``lethal_threshold`` up.
        resolution: cell size in metres.
        origin_x: world x (m) of the outer corner of cell (0, 0).
        origin_y: world y (m) of the outer corner of cell (0, 0).
        lethal_threshold: occupancy value from which a cell is an obstacle (static layer's
            ``lethal_cost_threshold``, default 100).
    """

    occupancy: np.ndarray
    resolution: float
    origin_x: float = 0.0
    origin_y: float = 0.0
    lethal_threshold: int = 100
    _occupied: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:

        """Check the fields; raise ValueError naming a bad one."""
        occ = np.asarray(self.occupancy)
        if occ.ndim != 2 or occ.size == 0:
            raise ValueError(f"GridMap.occupancy must be a non-empty 2-D array, got shape {occ.shape}")
        if not np.issubdtype(occ.dtype, np.integer):
            raise ValueError(f"GridMap.occupancy must hold integers, got dtype {occ.dtype}")
        if occ.min() < -1 or occ.max() > 100:
            raise ValueError("GridMap.occupancy values must lie in -1..100")
        if not np.isfinite(self.resolution) or self.resolution <= 0:
            raise ValueError(f"GridMap.resolution must be > 0, got {self.resolution!r}")
        if not (np.isfinite(self.origin_x) and np.isfinite(self.origin_y)):
            raise ValueError("GridMap.origin must be finite")
        self.occupancy = occ.astype(np.int8)
        self.resolution = float(self.resolution)
        self._occupied = self.occupancy >= self.lethal_threshold

    @classmethod
    def from_occupied(
        cls, occupied: np.ndarray, resolution: float, origin_x: float = 0.0, origin_y: float = 0.0
    ) -> GridMap:
        """Build a fully known map from a boolean (or 0/1) array indexed [my, mx]."""
        occ = np.where(np.asarray(occupied).astype(bool), OCC_OCCUPIED, OCC_FREE).astype(np.int8)
        return cls(occ, resolution, origin_x, origin_y)

    @property
    def size_x(self) -> int:
        """Number of cells along x."""
        return int(self.occupancy.shape[1])

    @property
    def size_y(self) -> int:
        """Number of cells along y."""
        return int(self.occupancy.shape[0])

    @property
    def occupied(self) -> np.ndarray:
        """Boolean array [my, mx], True where the cell is an obstacle."""
        return self._occupied

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) of the map in metres."""
        return (
            self.origin_x,
            self.origin_x + self.size_x * self.resolution,
            self.origin_y,
            self.origin_y + self.size_y * self.resolution,
        )

    def world_to_map(self, wx: np.ndarray, wy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Cell indices (mx, my) of world points and a mask of the points inside the map."""
        fx = (np.asarray(wx, dtype=np.float64) - self.origin_x) / self.resolution
        fy = (np.asarray(wy, dtype=np.float64) - self.origin_y) / self.resolution
        mx = np.floor(fx).astype(np.int64)
        my = np.floor(fy).astype(np.int64)
        inside = (mx >= 0) & (my >= 0) & (mx < self.size_x) & (my < self.size_y)
        return mx, my, inside

    def map_to_world(self, mx: np.ndarray, my: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World coordinates of cell centres."""
        return (
            self.origin_x + (np.asarray(mx) + 0.5) * self.resolution,
            self.origin_y + (np.asarray(my) + 0.5) * self.resolution,
        )

    def is_occupied_at(self, wx: float, wy: float) -> bool:
        """True if the world point lies in an obstacle cell (points off the map are free)."""
        mx, my, inside = self.world_to_map(np.array([wx]), np.array([wy]))
        return bool(inside[0] and self._occupied[my[0], mx[0]])

    def static_costs(self, track_unknown_space: bool = True) -> np.ndarray:
        """Cost values of the static layer: 254 for obstacles, 0 free, 255 unknown.

        With ``track_unknown_space`` false, unknown cells become free, as costmap_2d's static
        layer does.
        """
        costs = np.full(self.occupancy.shape, FREE_SPACE, dtype=np.uint8)
        if track_unknown_space:
            costs[self.occupancy == OCC_UNKNOWN] = NO_INFORMATION
        costs[self._occupied] = LETHAL_OBSTACLE
        return costs
