"""navfn-like global planning: a potential field grown from the robot, then a gradient path.

What ROS's navfn does, re-derived from its documented behaviour: each cell weighs
``int(50 + 0.8 * cost)`` (at most 253), cells of cost 253/254 (and the map border) are
blocked, unknown cells weigh 253 when allowed. The potential grows from the robot's cell
(potential 0) with navfn's interpolated update: from the smaller of the horizontal and of the
vertical neighbours' potentials, ``ta + h`` when they differ by at least the cell weight ``h``,
else ``ta + h * (0.7040 + 0.5307 d - 0.2301 d^2)`` with ``d`` their difference over ``h``; it
stops once the goal's cell has a potential. The path descends the potential from the goal's
cell in steps of half a cell along the bilinearly interpolated normalised gradient, stepping
to the lowest neighbour instead next to blocked or unexplored cells (and when it oscillates),
until it reaches a cell of potential below 50. Points are cell coordinates mapped to the
world as ``origin + coordinate * resolution`` (navfn's convention), ordered robot to goal,
followed by the exact goal.
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from hlp_common.costs import INSCRIBED_INFLATED_OBSTACLE, NO_INFORMATION
from nav_sim.global_planner import PlanningError, with_orientations

NEUTRAL = 50
FACTOR = 0.8
BLOCKED = 254
POT_HIGH = 1.0e10
PATH_STEP = 0.5


def navfn_weights(costs: np.ndarray, allow_unknown: bool = True) -> np.ndarray:
    """Cell weights as navfn translates costmap values (254 = blocked), the border blocked."""
    c = costs.astype(np.int64)
    w = np.minimum((NEUTRAL + FACTOR * c).astype(np.int64), BLOCKED - 1)
    w[c >= INSCRIBED_INFLATED_OBSTACLE] = BLOCKED
    if allow_unknown:
        w[c == NO_INFORMATION] = BLOCKED - 1
    w[0, :] = w[-1, :] = BLOCKED
    w[:, 0] = w[:, -1] = BLOCKED
    return w


def potential(weights: np.ndarray, source: tuple[int, int], target: tuple[int, int] | None = None) -> np.ndarray:
    """Potential (size_y, size_x) grown from ``source`` (mx, my); POT_HIGH where not reached.

    Stops once ``target`` (mx, my) has a potential and every cell below it is settled.
    """
    ny, nx = weights.shape
    w = weights.ravel().tolist()
    pot = [POT_HIGH] * (nx * ny)
    src = source[1] * nx + source[0]
    tgt = target[1] * nx + target[0] if target is not None else -1
    pot[src] = 0.0
    heap: list[tuple[float, int]] = []
    for n in (src - 1, src + 1, src - nx, src + nx):
        if w[n] < BLOCKED:
            heap.append((0.0, n))
    heapq.heapify(heap)
    push, pop = heapq.heappush, heapq.heappop
    while heap:
        key, n = pop(heap)
        if tgt >= 0 and pot[tgt] < POT_HIGH and key > pot[tgt]:
            break
        h = w[n]
        if h >= BLOCKED:
            continue
        left, right, up, down = pot[n - 1], pot[n + 1], pot[n - nx], pot[n + nx]
        tc = min(right, left)
        ta = min(down, up)
        dc = tc - ta
        if dc < 0:
            dc = -dc
            ta = tc
        if dc >= h:
            new = ta + h
        else:
            d = dc / h
            new = ta + h * (-0.2301 * d * d + 0.5307 * d + 0.7040)
        if new < pot[n]:
            pot[n] = new
            for m in (n - 1, n + 1, n - nx, n + nx):
                if w[m] < BLOCKED and pot[m] > new + 1e-9:
                    push(heap, (new, m))
    return np.array(pot, dtype=np.float64).reshape(ny, nx)


def _gradient(pot: list[float], n: int, nx: int, ns: int, cache: dict[int, tuple[float, float]]) -> tuple[float, float]:
    if n in cache:
        return cache[n]
    if n < nx or n > ns - nx:
        return 0.0, 0.0
    cv = pot[n]
    dx = dy = 0.0
    if cv >= POT_HIGH:
        if pot[n - 1] < POT_HIGH:
            dx = -float(BLOCKED)
        elif pot[n + 1] < POT_HIGH:
            dx = float(BLOCKED)
        if pot[n - nx] < POT_HIGH:
            dy = -float(BLOCKED)
        elif pot[n + nx] < POT_HIGH:
            dy = float(BLOCKED)
    else:
        if pot[n - 1] < POT_HIGH:
            dx += pot[n - 1] - cv
        if pot[n + 1] < POT_HIGH:
            dx += cv - pot[n + 1]
        if pot[n - nx] < POT_HIGH:
            dy += pot[n - nx] - cv
        if pot[n + nx] < POT_HIGH:
            dy += cv - pot[n + nx]
    norm = math.hypot(dx, dy)
    g = (dx / norm, dy / norm) if norm > 0 else (0.0, 0.0)
    cache[n] = g
    return g


def gradient_path(
    potential_grid: np.ndarray, start: tuple[int, int], source: tuple[int, int], max_steps: int
) -> list[tuple[float, float]] | None:
    """Cell-coordinate path from ``start`` (mx, my) down the potential to its ``source`` cell, or None."""
    ny, nx = potential_grid.shape
    ns = nx * ny
    pot = potential_grid.ravel().tolist()
    stc = start[1] * nx + start[0]
    dx = dy = 0.0
    path: list[tuple[float, float]] = []
    cache: dict[int, tuple[float, float]] = {}
    for _ in range(max_steps):
        nearest = max(0, min(ns - 1, stc + round(dx) + nx * round(dy)))
        if pot[nearest] < NEUTRAL:
            path.append((float(source[0]), float(source[1])))
            return path
        if stc < nx or stc > ns - nx:
            return None
        path.append((stc % nx + dx, stc // nx + dy))
        oscillating = len(path) > 2 and path[-1] == path[-3]
        around = (stc, stc + 1, stc - 1, stc + nx, stc + nx + 1, stc + nx - 1, stc - nx, stc - nx + 1, stc - nx - 1)
        if oscillating or any(pot[m] >= POT_HIGH for m in around):
            best, best_pot = stc, int(min(pot[stc], 2**31 - 1))
            for m in (stc - nx - 1, stc - nx, stc - nx + 1, stc - 1, stc + 1, stc + nx - 1, stc + nx, stc + nx + 1):
                if pot[m] < best_pot:
                    best, best_pot = m, int(pot[m])
            stc, dx, dy = best, 0.0, 0.0
            if pot[stc] >= POT_HIGH:
                return None
            continue
        g00 = _gradient(pot, stc, nx, ns, cache)
        g10 = _gradient(pot, stc + 1, nx, ns, cache)
        g01 = _gradient(pot, stc + nx, nx, ns, cache)
        g11 = _gradient(pot, stc + nx + 1, nx, ns, cache)
        gx = (1 - dy) * ((1 - dx) * g00[0] + dx * g10[0]) + dy * ((1 - dx) * g01[0] + dx * g11[0])
        gy = (1 - dy) * ((1 - dx) * g00[1] + dx * g10[1]) + dy * ((1 - dx) * g01[1] + dx * g11[1])
        if gx == 0.0 and gy == 0.0:
            return None
        step = PATH_STEP / math.hypot(gx, gy)
        dx += gx * step
        dy += gy * step
        if dx > 1.0:
            stc += 1
            dx -= 1.0
        if dx < -1.0:
            stc -= 1
            dx += 1.0
        if dy > 1.0:
            stc += nx
            dy -= 1.0
        if dy < -1.0:
            stc -= nx
            dy += 1.0
    return None


def navfn_plan(
    costs: np.ndarray,
    resolution: float,
    origin_x: float,
    origin_y: float,
    start: tuple[float, float],
    goal: tuple[float, float, float],
    allow_unknown: bool = True,
) -> np.ndarray:
    """Global plan (N, 3) [x, y, yaw] from ``start`` to ``goal`` the way navfn makes it.

    The robot's cell counts as free (navfn clears it). Raises :class:`PlanningError` when the
    start or goal is off the map or no path joins them.
    """
    ny, nx = costs.shape

    def cell_of(name: str, wx: float, wy: float) -> tuple[int, int]:
        mx = math.floor((wx - origin_x) / resolution)
        my = math.floor((wy - origin_y) / resolution)
        if not (0 <= mx < nx and 0 <= my < ny):
            raise PlanningError(f"{name} ({wx:.3f}, {wy:.3f}) lies outside the global costmap")
        return mx, my

    s = cell_of("start", start[0], start[1])
    g = cell_of("goal", goal[0], goal[1])
    weights = navfn_weights(costs, allow_unknown)
    weights[s[1], s[0]] = NEUTRAL
    pot = potential(weights, s, g)
    if pot[g[1], g[0]] >= POT_HIGH:
        raise PlanningError(
            f"no path from start ({start[0]:.3f}, {start[1]:.3f}) to goal ({goal[0]:.3f}, {goal[1]:.3f})"
        )
    cells = gradient_path(pot, g, s, 4 * nx)
    if not cells:
        raise PlanningError(f"no gradient path from goal ({goal[0]:.3f}, {goal[1]:.3f}) down to the start")
    pts = np.array(cells[::-1], dtype=np.float64) * resolution + np.array([origin_x, origin_y])
    pts = np.vstack([pts, [goal[0], goal[1]]])
    return with_orientations(pts, goal[2])
