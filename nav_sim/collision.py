"""Collision and clearance of the footprint polygon against obstacle cells and agent discs.

Obstacle cells are solid squares. A broad phase uses the distance transform of the map to
skip the exact test when the nearest obstacle is far; the narrow phase measures the exact
distance between the convex footprint and every obstacle square nearby (0 when they touch).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from nav_sim.grid import GridMap

_SQRT2 = math.sqrt(2.0)


@dataclass
class Contact:
    """Where a distance query found the nearest obstacle.

    Attributes:
        distance: distance (m) between the footprint and the obstacle, 0 when touching.
        point: (x, y) of the obstacle: the cell centre or the agent centre.
        kind: "cell" or "agent".
        agent_index: index among the agents passed in, -1 for cells.
    """

    distance: float
    point: tuple[float, float]
    kind: str
    agent_index: int = -1


def point_segment_distance(points: np.ndarray, seg_a: np.ndarray, seg_b: np.ndarray) -> np.ndarray:
    """Distances (P, S) from points (P, 2) to segments a->b given as (S, 2) arrays."""
    ab = seg_b - seg_a
    length_sq = ab[:, 0] * ab[:, 0] + ab[:, 1] * ab[:, 1]
    length_sq = np.where(length_sq > 0, length_sq, 1.0)
    apx = points[:, 0:1] - seg_a[None, :, 0]
    apy = points[:, 1:2] - seg_a[None, :, 1]
    t = np.clip((apx * ab[None, :, 0] + apy * ab[None, :, 1]) / length_sq[None, :], 0.0, 1.0)
    dx = apx - t * ab[None, :, 0]
    dy = apy - t * ab[None, :, 1]
    return np.sqrt(dx * dx + dy * dy)


def _next_vertices(polygon: np.ndarray) -> np.ndarray:
    return np.concatenate([polygon[1:], polygon[:1]], axis=0)


def points_in_convex_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Mask (P,) of points inside or on a convex polygon (any winding)."""
    a = polygon
    edge = _next_vertices(polygon) - a
    relx = points[:, 0:1] - a[None, :, 0]
    rely = points[:, 1:2] - a[None, :, 1]
    cross = edge[None, :, 0] * rely - edge[None, :, 1] * relx
    return np.all(cross >= -1e-12, axis=1) | np.all(cross <= 1e-12, axis=1)


def polygon_square_distances(polygon: np.ndarray, centres: np.ndarray, half: float) -> np.ndarray:
    """Distances (K,) between a convex polygon and axis-aligned squares (0 when they overlap)."""
    if len(centres) == 0:
        return np.zeros(0)
    nxt = _next_vertices(polygon)
    # Separating axes: the square's two axes and the polygon's edge normals.
    edges = nxt - polygon
    normals = np.stack([-edges[:, 1], edges[:, 0]], axis=1)
    axes = np.concatenate([np.array([[1.0, 0.0], [0.0, 1.0]]), normals], axis=0)
    poly_proj = polygon @ axes.T
    pmin, pmax = poly_proj.min(axis=0), poly_proj.max(axis=0)
    centre_proj = centres @ axes.T
    radius = half * (np.abs(axes[:, 0]) + np.abs(axes[:, 1]))
    separated = (centre_proj - radius > pmax + 1e-12) | (centre_proj + radius < pmin - 1e-12)
    overlap = ~np.any(separated, axis=1)
    # Exact distance: polygon vertices to squares, square corners to polygon edges.
    d = np.abs(polygon[None, :, :] - centres[:, None, :]) - half
    vert_dist = np.hypot(np.maximum(d[..., 0], 0.0), np.maximum(d[..., 1], 0.0)).min(axis=1)
    offsets = np.array([[half, half], [-half, half], [-half, -half], [half, -half]])
    corners = (centres[:, None, :] + offsets[None, :, :]).reshape(-1, 2)
    corner_dist = point_segment_distance(corners, polygon, nxt).min(axis=1)
    corner_dist = corner_dist.reshape(-1, 4).min(axis=1)
    dist = np.minimum(vert_dist, corner_dist)
    return np.where(overlap, 0.0, dist)


def polygon_point_distance(polygon: list[tuple[float, float]], px: float, py: float) -> float:
    """Distance from a point to a convex polygon given as a list of vertices (0 inside)."""
    n = len(polygon)
    best = math.inf
    positive = negative = False
    for k in range(n):
        ax, ay = polygon[k]
        bx, by = polygon[(k + 1) % n]
        ex, ey = bx - ax, by - ay
        rx, ry = px - ax, py - ay
        cross = ex * ry - ey * rx
        positive |= cross > 1e-12
        negative |= cross < -1e-12
        length_sq = ex * ex + ey * ey
        t = 0.0 if length_sq <= 0 else min(max((rx * ex + ry * ey) / length_sq, 0.0), 1.0)
        dx, dy = rx - t * ex, ry - t * ey
        best = min(best, dx * dx + dy * dy)
    if not (positive and negative):
        return 0.0
    return math.sqrt(best)


def polygon_disc_distances(polygon: np.ndarray, centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Distances (M,) between a convex polygon and discs (0 when they overlap)."""
    if len(centres) == 0:
        return np.zeros(0)
    if len(centres) <= 8:
        verts = [(float(a), float(b)) for a, b in polygon]
        return np.array(
            [
                max(polygon_point_distance(verts, float(c[0]), float(c[1])) - float(r), 0.0)
                for c, r in zip(centres, radii, strict=True)
            ]
        )
    edge_dist = point_segment_distance(centres, polygon, _next_vertices(polygon)).min(axis=1)
    inside = points_in_convex_polygon(centres, polygon)
    return np.where(inside, 0.0, np.maximum(edge_dist - radii, 0.0))


class CollisionChecker:
    """Footprint distance queries against a static map (and agents passed per query).

    Args:
        grid: the world's static map; its occupied cells are solid squares.
        circumscribed_radius: radius (m) of the circle around the robot origin that holds the footprint.
    """

    def __init__(self, grid: GridMap, circumscribed_radius: float) -> None:
        self.grid = grid
        self.circumscribed_radius = float(circumscribed_radius)
        occupied = grid.occupied
        if occupied.any():
            self._centre_distance = ndimage.distance_transform_edt(~occupied) * grid.resolution
        else:
            self._centre_distance = np.full(occupied.shape, np.inf)
        self._occupied_index = np.argwhere(occupied)

    def static_lower_bound(self, x: float, y: float) -> float:
        """A lower bound (m) on the distance from any footprint pose at (x, y) to an obstacle cell."""
        grid = self.grid
        mx = math.floor((x - grid.origin_x) / grid.resolution)
        my = math.floor((y - grid.origin_y) / grid.resolution)
        if not (0 <= mx < grid.size_x and 0 <= my < grid.size_y):
            return 0.0 if len(self._occupied_index) else math.inf
        return float(self._centre_distance[my, mx]) - _SQRT2 * grid.resolution - self.circumscribed_radius

    def nearest_cell(self, polygon: np.ndarray, x: float, y: float, search_radius: float) -> Contact | None:
        """Nearest obstacle cell to ``polygon`` among cells within ``search_radius`` of the polygon.

        ``(x, y)`` is the robot origin; returns None when no obstacle cell is that close.
        """
        grid = self.grid
        res = grid.resolution
        reach = self.circumscribed_radius + search_radius + res
        x0 = max(math.floor((x - reach - grid.origin_x) / res), 0)
        x1 = min(math.floor((x + reach - grid.origin_x) / res) + 1, grid.size_x)
        y0 = max(math.floor((y - reach - grid.origin_y) / res), 0)
        y1 = min(math.floor((y + reach - grid.origin_y) / res) + 1, grid.size_y)
        if x0 >= x1 or y0 >= y1:
            return None
        my, mx = np.nonzero(grid.occupied[y0:y1, x0:x1])
        if len(mx) == 0:
            return None
        centres = np.stack(
            [grid.origin_x + (mx + x0 + 0.5) * res, grid.origin_y + (my + y0 + 0.5) * res], axis=1
        )
        dist = polygon_square_distances(polygon, centres, res / 2.0)
        k = int(np.argmin(dist))
        if dist[k] > search_radius:
            return None
        return Contact(float(dist[k]), (float(centres[k, 0]), float(centres[k, 1])), "cell")

    def nearest(
        self,
        polygon: np.ndarray,
        x: float,
        y: float,
        agent_centres: np.ndarray,
        agent_radii: np.ndarray,
        search_radius: float,
    ) -> Contact | None:
        """Nearest obstacle (cell or agent) within ``search_radius`` of the footprint, or None."""
        best: Contact | None = None
        if self.static_lower_bound(x, y) <= search_radius:
            best = self.nearest_cell(polygon, x, y, search_radius)
        if len(agent_centres):
            # Broad phase: discs farther than the circumscribed circle plus the search radius.
            centre_gap = np.hypot(agent_centres[:, 0] - x, agent_centres[:, 1] - y) - agent_radii
            near = centre_gap - self.circumscribed_radius <= search_radius
            if not near.any():
                return best
            dist = np.full(len(agent_centres), np.inf)
            dist[near] = polygon_disc_distances(polygon, agent_centres[near], agent_radii[near])
            k = int(np.argmin(dist))
            if dist[k] <= search_radius and (best is None or dist[k] < best.distance):
                best = Contact(float(dist[k]), (float(agent_centres[k, 0]), float(agent_centres[k, 1])), "agent", k)
        return best
