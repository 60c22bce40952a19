"""Dijkstra global planner on a costmap, in the manner of navfn.

Each traversable cell weighs ``neutral_cost + cost_factor * cost``; cells with a cost of 253
or more are blocked (255 too, unless ``allow_unknown``). Moving between 8-connected
neighbours costs the step length (1 or sqrt 2 cells) times the mean weight of the two cells.
The path runs through cell centres from the start cell to the goal cell; its first and last
points are the exact start and goal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from hlp_common.costs import INSCRIBED_INFLATED_OBSTACLE, NO_INFORMATION


class PlanningError(ValueError):
    """Start or goal unusable, or no path between them (the message says which)."""


@dataclass
class DijkstraParams:
    """Weights of the navfn-like planner.

    Attributes:
        neutral_cost: weight of a free cell (navfn COST_NEUTRAL).
        cost_factor: weight added per unit of cell cost (navfn COST_FACTOR).
        allow_unknown: let the path cross unknown (255) cells.
        eight_connected: allow diagonal steps.
    """

    neutral_cost: float = 50.0
    cost_factor: float = 0.8
    allow_unknown: bool = True
    eight_connected: bool = True


def cell_weights(costs: np.ndarray, params: DijkstraParams) -> np.ndarray:
    """Traversal weight per cell; inf where blocked."""
    c = costs.astype(np.float64)
    weight = params.neutral_cost + params.cost_factor * c
    blocked = (costs >= INSCRIBED_INFLATED_OBSTACLE) & (costs != NO_INFORMATION)
    unknown = costs == NO_INFORMATION
    weight[unknown] = params.neutral_cost + params.cost_factor * (INSCRIBED_INFLATED_OBSTACLE - 1)
    if not params.allow_unknown:
        blocked |= unknown
    weight[blocked] = np.inf
    return weight


def dijkstra_grid(
    costs: np.ndarray, start: tuple[int, int], params: DijkstraParams | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Shortest-path potentials from ``start`` (mx, my) to every cell, and predecessor indices.

    Returns (potential (size_y, size_x) float, inf where unreachable; predecessor flat
    indices, -9999 where none).
    """
    params = params or DijkstraParams()
    size_y, size_x = costs.shape
    weight = cell_weights(costs, params)
    idx = np.arange(size_x * size_y).reshape(size_y, size_x)
    moves = [(1, 0, 1.0), (0, 1, 1.0)]
    if params.eight_connected:
        moves += [(1, 1, math.sqrt(2.0)), (1, -1, math.sqrt(2.0))]
    rows, cols, vals = [], [], []
    for ddx, ddy, length in moves:
        ys = slice(max(0, -ddy), size_y - max(0, ddy))
        xs = slice(0, size_x - ddx)
        ys2 = slice(max(0, ddy), size_y - max(0, -ddy))
        xs2 = slice(ddx, size_x)
        w = length * 0.5 * (weight[ys, xs] + weight[ys2, xs2])
        ok = np.isfinite(w)
        rows.append(idx[ys, xs][ok])
        cols.append(idx[ys2, xs2][ok])
        vals.append(w[ok])
    r = np.concatenate(rows)
    c = np.concatenate(cols)
    v = np.concatenate(vals)
    n = size_x * size_y
    graph = coo_matrix((v, (r, c)), shape=(n, n)).tocsr()
    src = start[1] * size_x + start[0]
    dist, pred = dijkstra(graph, directed=False, indices=src, return_predecessors=True)
    return dist.reshape(size_y, size_x), pred


def plan_path(
    costs: np.ndarray,
    resolution: float,
    origin_x: float,
    origin_y: float,
    start: tuple[float, float],
    goal: tuple[float, float, float],
    params: DijkstraParams | None = None,
) -> np.ndarray:
    """Global plan (N, 3) of poses [x, y, yaw] from ``start`` (x, y) to ``goal`` (x, y, yaw).

    Raises :class:`PlanningError` when the start or goal is off the map or blocked, or when
    they are not connected.
    """
    params = params or DijkstraParams()
    size_y, size_x = costs.shape

    def cell_of(name: str, wx: float, wy: float) -> tuple[int, int]:
        mx = math.floor((wx - origin_x) / resolution)
        my = math.floor((wy - origin_y) / resolution)
        if not (0 <= mx < size_x and 0 <= my < size_y):
            raise PlanningError(f"{name} ({wx:.3f}, {wy:.3f}) lies outside the global costmap")
        cost = int(costs[my, mx])
        if cost >= INSCRIBED_INFLATED_OBSTACLE and (cost != NO_INFORMATION or not params.allow_unknown):
            raise PlanningError(
                f"{name} ({wx:.3f}, {wy:.3f}) lies in an obstacle or its inscribed radius (cost {cost})"
            )
        return mx, my

    s = cell_of("start", start[0], start[1])
    g = cell_of("goal", goal[0], goal[1])
    dist, pred = dijkstra_grid(costs, s, params)
    if not np.isfinite(dist[g[1], g[0]]):
        raise PlanningError(
            f"no path from start ({start[0]:.3f}, {start[1]:.3f}) to goal ({goal[0]:.3f}, {goal[1]:.3f})"
        )
    cells = [g[1] * size_x + g[0]]
    src = s[1] * size_x + s[0]
    while cells[-1] != src:
        cells.append(int(pred[cells[-1]]))
    cells.reverse()
    flat = np.array(cells)
    xs = origin_x + (flat % size_x + 0.5) * resolution
    ys = origin_y + (flat // size_x + 0.5) * resolution
    pts = np.stack([xs, ys], axis=1)
    pts[0] = start[0], start[1]
    if len(pts) == 1:
        pts = np.vstack([pts, [goal[0], goal[1]]])
    else:
        pts[-1] = goal[0], goal[1]
    return with_orientations(pts, goal[2])


def with_orientations(points: np.ndarray, final_yaw: float) -> np.ndarray:
    """Poses (N, 3): each point faces the next one; the last takes ``final_yaw``."""
    d = np.diff(points, axis=0)
    yaw = np.arctan2(d[:, 1], d[:, 0])
    yaw = np.append(yaw, final_yaw)
    return np.column_stack([points, yaw])


def path_length(points: np.ndarray) -> float:
    """Length (m) of a polyline (N, >=2)."""
    pts = np.asarray(points)[:, :2]
    return float(np.hypot(*np.diff(pts, axis=0).T).sum()) if len(pts) > 1 else 0.0
