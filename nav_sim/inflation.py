"""Inflation of lethal cells into costmap_2d cost values.

The cost of a cell depends on its Euclidean distance d (metres) to the nearest lethal cell:

* d == 0                      -> 254 (LETHAL_OBSTACLE)
* d <= inscribed_radius       -> 253 (INSCRIBED_INFLATED_OBSTACLE)
* d <= inflation_radius       -> floor(252 * exp(-cost_scaling_factor * (d - inscribed_radius)))
* farther                     -> left as it was (0 on a fresh map)

Distances are measured between cell centres, in whole cells times the resolution, and cells
farther than ceil(inflation_radius / resolution) cells are not touched, as costmap_2d's
inflation layer does. Inflation only raises costs; unknown (255) cells stay unknown unless
they are within the inflated region of a lethal cell and the caller asks otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

FREE_SPACE = 0
INSCRIBED_INFLATED_OBSTACLE = 253
LETHAL_OBSTACLE = 254
NO_INFORMATION = 255


@dataclass(frozen=True)
class InflationParams:
    """Parameters of costmap_2d's inflation layer.

    Attributes:
        inscribed_radius: radius (m) of the largest circle inside the footprint.
        inflation_radius: distance (m) from a lethal cell up to which costs are raised.
        cost_scaling_factor: decay rate (1/m) of the exponential cost outside the inscribed radius.
    """

    inscribed_radius: float
    inflation_radius: float = 0.55
    cost_scaling_factor: float = 10.0

    def __post_init__(self) -> None:
        for name in ("inscribed_radius", "inflation_radius", "cost_scaling_factor"):
            value = getattr(self, name)
            if not np.isfinite(value) or value < 0:
                raise ValueError(f"InflationParams.{name} must be finite and >= 0, got {value!r}")


def cost_of_distance(distance_m: np.ndarray, params: InflationParams) -> np.ndarray:
    """Cost values (uint8) for distances in metres to the nearest lethal cell (no radius cut)."""
    d = np.asarray(distance_m, dtype=np.float64)
    factor = np.exp(-params.cost_scaling_factor * (d - params.inscribed_radius))
    cost = np.floor((INSCRIBED_INFLATED_OBSTACLE - 1) * factor)
    cost = np.where(d <= params.inscribed_radius, INSCRIBED_INFLATED_OBSTACLE, cost)
    cost = np.where(d == 0.0, LETHAL_OBSTACLE, cost)
    return np.clip(cost, 0, LETHAL_OBSTACLE).astype(np.uint8)


def inflate(costs: np.ndarray, resolution: float, params: InflationParams) -> np.ndarray:
    """Inflate every LETHAL_OBSTACLE cell of ``costs`` (uint8 grid indexed [my, mx]).

    Returns a new grid: each cell keeps max(its cost, the inflation cost), except that
    NO_INFORMATION cells are kept as they are.
    """
    grid = np.asarray(costs)
    if grid.ndim != 2 or grid.dtype != np.uint8:
        raise ValueError(f"costs must be a 2-D uint8 array, got shape {grid.shape} dtype {grid.dtype}")
    if not np.isfinite(resolution) or resolution <= 0:
        raise ValueError(f"resolution must be > 0, got {resolution!r}")
    lethal = grid == LETHAL_OBSTACLE
    out = grid.copy()
    if not lethal.any():
        return out
    cell_distance = ndimage.distance_transform_edt(~lethal)
    radius_cells = max(0.0, np.ceil(params.inflation_radius / resolution))
    inflated = cost_of_distance(cell_distance * resolution, params)
    inflated[cell_distance > radius_cells] = 0
    unknown = grid == NO_INFORMATION
    out = np.maximum(out, inflated)
    out[unknown] = NO_INFORMATION
    return out


def footprint_radii(footprint: np.ndarray) -> tuple[float, float]:
    """(inscribed, circumscribed) radius of a footprint polygon given as (N, 2) robot-frame points.

    The inscribed radius is the smallest distance from the origin to any edge, the
    circumscribed radius the largest distance to a vertex, as costmap_2d computes them.
    """
    pts = np.asarray(footprint, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 3:
        raise ValueError(f"footprint must be an (N >= 3, 2) array, got shape {pts.shape}")
    circumscribed = float(np.max(np.hypot(pts[:, 0], pts[:, 1])))
    a = pts
    b = np.roll(pts, -1, axis=0)
    ab = b - a
    length_sq = np.einsum("ij,ij->i", ab, ab)
    t = np.where(length_sq > 0, np.clip(np.einsum("ij,ij->i", -a, ab) / np.where(length_sq > 0, length_sq, 1), 0, 1), 0)
    closest = a + ab * t[:, None]
    inscribed = float(np.min(np.hypot(closest[:, 0], closest[:, 1])))
    return inscribed, circumscribed
