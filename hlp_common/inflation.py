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
from functools import lru_cache

import numpy as np
from scipy import ndimage

from hlp_common.costs import FREE_SPACE, INSCRIBED_INFLATED_OBSTACLE, LETHAL_OBSTACLE, NO_INFORMATION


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

        """Check the fields; raise ValueError naming a bad one."""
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


@lru_cache(maxsize=64)
def _cost_table(resolution: float, params: InflationParams) -> np.ndarray:
    """Inflation cost (uint8) indexed by squared cell distance, 0 beyond the inflation radius."""
    radius_cells = int(max(0.0, np.ceil(params.inflation_radius / resolution)))
    squared = np.arange(radius_cells * radius_cells + 1, dtype=np.float64)
    return cost_of_distance(np.sqrt(squared) * resolution, params)


def inflate(
    costs: np.ndarray, resolution: float, params: InflationParams, *, inflate_unknown: bool | None = None
) -> np.ndarray:
    """Inflate every LETHAL_OBSTACLE cell of ``costs`` (uint8 grid indexed [my, mx]).

    Returns a new grid in which each cell keeps max(its cost, the inflation cost).

    Args:
        costs: uint8 grid [my, mx].
        resolution: cell size (m).
        params: inflation parameters.
        inflate_unknown: how NO_INFORMATION cells are treated. None (default) keeps them
            unknown. False does what costmap_2d's inflation layer does by default: an unknown
            cell takes the inflation cost only when it is >= 253. True: an unknown cell takes
            any non-zero inflation cost (costmap_2d's ``inflate_unknown: true``).
    """
    grid = np.asarray(costs)
    if grid.ndim != 2 or grid.dtype != np.uint8:
        raise ValueError(f"costs must be a 2-D uint8 array, got shape {grid.shape} dtype {grid.dtype}")
    if not np.isfinite(resolution) or resolution <= 0:
        raise ValueError(f"resolution must be > 0, got {resolution!r}")
    lethal = grid == LETHAL_OBSTACLE
    if not lethal.any():
        return grid.copy()
    cell_distance = ndimage.distance_transform_edt(~lethal)
    table = _cost_table(float(resolution), params)
    squared = np.rint(cell_distance * cell_distance)
    inflated = table[np.minimum(squared, len(table) - 1).astype(np.intp)]
    inflated[squared > len(table) - 1] = 0
    unknown = grid == NO_INFORMATION
    out = np.maximum(grid, inflated)
    if inflate_unknown is None:
        out[unknown] = NO_INFORMATION
    else:
        threshold = FREE_SPACE + 1 if inflate_unknown else INSCRIBED_INFLATED_OBSTACLE
        keep = unknown & (inflated < threshold)
        out[keep] = NO_INFORMATION
        out[unknown & ~keep] = inflated[unknown & ~keep]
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
