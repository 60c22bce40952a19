"""Vectorised Bresenham line cells, as costmap_2d's raytraceLine visits them.

For a line from cell (x0, y0) to (x1, y1), the major axis is the one with the larger
absolute delta (x on ties); the minor offset of step i is
floor((abs_major // 2 + i * abs_minor) / abs_major). Both end cells are visited. With a
maximum length L (cells), only the first trunc(min(1, L / hypot(dx, dy)) * abs_major) steps
are taken, and the cell reached after them is the last one visited.
"""

from __future__ import annotations

import numpy as np


def line_cells(
    x0: int | np.ndarray, y0: int | np.ndarray, x1: np.ndarray, y1: np.ndarray, max_length: float = np.inf
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cells visited by lines from start cells (one, or one per line) to end cells.

    Returns (mx, my, valid), each of shape (lines, steps): cell coordinates and a mask of
    the entries that belong to each line.
    """
    x1 = np.asarray(x1, dtype=np.int64).ravel()
    y1 = np.asarray(y1, dtype=np.int64).ravel()
    x0 = np.broadcast_to(np.asarray(x0, dtype=np.int64).ravel(), x1.shape)
    y0 = np.broadcast_to(np.asarray(y0, dtype=np.int64).ravel(), y1.shape)
    dx = x1 - x0
    dy = y1 - y0
    abs_dx = np.abs(dx)
    abs_dy = np.abs(dy)
    sign_x = np.where(dx > 0, 1, -1)
    sign_y = np.where(dy > 0, 1, -1)
    dist = np.hypot(dx, dy)
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(dist == 0, 1.0, np.minimum(1.0, max_length / np.where(dist == 0, 1.0, dist)))
    x_major = abs_dx >= abs_dy
    abs_a = np.where(x_major, abs_dx, abs_dy)
    abs_b = np.where(x_major, abs_dy, abs_dx)
    end = np.minimum((scale * abs_a).astype(np.int64), abs_a)
    steps = int(end.max()) + 1 if len(end) else 1
    i = np.arange(steps, dtype=np.int64)[None, :]
    safe_a = np.where(abs_a == 0, 1, abs_a)[:, None]
    minor = (safe_a[:, 0:1] // 2 + i * abs_b[:, None]) // safe_a
    minor = np.where(abs_a[:, None] == 0, 0, minor)
    major = i
    off_x = np.where(x_major[:, None], major, minor) * sign_x[:, None]
    off_y = np.where(x_major[:, None], minor, major) * sign_y[:, None]
    valid = i <= end[:, None]
    return x0[:, None] + off_x, y0[:, None] + off_y, valid


def polygon_outline_cells(vertex_mx: np.ndarray, vertex_my: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cells on the closed outline through the given vertex cells (duplicates possible)."""
    ax = np.asarray(vertex_mx, dtype=np.int64)
    ay = np.asarray(vertex_my, dtype=np.int64)
    mx, my, valid = line_cells(ax, ay, np.roll(ax, -1), np.roll(ay, -1))
    return mx[valid], my[valid]


def convex_fill_cells(vertex_mx: np.ndarray, vertex_my: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cells of a convex polygon given by its vertex cells: every column of the outline filled
    from its lowest to its highest outline cell."""
    ox, oy = polygon_outline_cells(vertex_mx, vertex_my)
    cols = np.unique(ox)
    lo = np.full(len(cols), np.iinfo(np.int64).max)
    hi = np.full(len(cols), np.iinfo(np.int64).min)
    idx = np.searchsorted(cols, ox)
    np.minimum.at(lo, idx, oy)
    np.maximum.at(hi, idx, oy)
    counts = hi - lo + 1
    out_x = np.repeat(cols, counts)
    starts = np.repeat(lo, counts)
    within = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    return out_x, starts + within


def line_flat_indices(
    x0: int, y0: int, x1: np.ndarray, y1: np.ndarray, size_x: int, max_length: float = np.inf
) -> np.ndarray:
    """Flat indices ``my * size_x + mx`` of all cells visited by lines from one start cell.

    Same cells as :func:`line_cells`, computed with per-line index offsets (cheaper); the
    result is a 1-D array (cells of all lines, duplicates possible).
    """
    x1 = np.asarray(x1, dtype=np.int64).ravel()
    y1 = np.asarray(y1, dtype=np.int64).ravel()
    dx = x1 - x0
    dy = y1 - y0
    abs_dx = np.abs(dx)
    abs_dy = np.abs(dy)
    step_x = np.where(dx > 0, 1, -1)
    step_y = np.where(dy > 0, size_x, -size_x)
    dist = np.hypot(dx, dy)
    safe_dist = np.where(dist == 0, 1.0, dist)
    scale = np.where(dist == 0, 1.0, np.minimum(1.0, max_length / safe_dist))
    x_major = abs_dx >= abs_dy
    abs_a = np.where(x_major, abs_dx, abs_dy)
    abs_b = np.where(x_major, abs_dy, abs_dx)
    step_a = np.where(x_major, step_x, step_y)
    step_b = np.where(x_major, step_y, step_x)
    end = np.minimum((scale * abs_a).astype(np.int64), abs_a)
    steps = int(end.max()) + 1 if len(end) else 1
    # Float arithmetic is exact here (small integers) and much faster than integer division.
    i = np.arange(steps, dtype=np.float64)[None, :]
    safe_a = np.where(abs_a == 0, 1, abs_a)
    minor = np.floor(((safe_a // 2)[:, None] + i * abs_b[:, None]) / safe_a[:, None])
    flat = float(y0 * size_x + x0) + i * step_a[:, None] + minor * step_b[:, None]
    return flat[i <= end[:, None]].astype(np.int64)


def bresenham_cells(x0: int, y0: int, x1: int, y1: int) -> list[tuple[int, int]]:
    """Cells of one line, both ends included (scalar version of :func:`line_cells`)."""
    dx, dy = x1 - x0, y1 - y0
    abs_dx, abs_dy = abs(dx), abs(dy)
    sx = 1 if dx > 0 else -1
    sy = 1 if dy > 0 else -1
    cells = []
    if abs_dx >= abs_dy:
        error = abs_dx // 2
        x, y = x0, y0
        for _ in range(abs_dx):
            cells.append((x, y))
            x += sx
            error += abs_dy
            if error >= abs_dx:
                y += sy
                error -= abs_dx
    else:
        error = abs_dy // 2
        x, y = x0, y0
        for _ in range(abs_dy):
            cells.append((x, y))
            y += sy
            error += abs_dx
            if error >= abs_dy:
                x += sx
                error -= abs_dy
    cells.append((x, y))
    return cells


def convex_fill_cells_small(vertices: list[tuple[int, int]]) -> tuple[np.ndarray, np.ndarray]:
    """Same cells as :func:`convex_fill_cells`, computed in plain Python (faster for small polygons)."""
    lo: dict[int, int] = {}
    hi: dict[int, int] = {}
    n = len(vertices)
    for k in range(n):
        (ax, ay), (bx, by) = vertices[k], vertices[(k + 1) % n]
        for x, y in bresenham_cells(ax, ay, bx, by):
            if x in lo:
                if y < lo[x]:
                    lo[x] = y
                elif y > hi[x]:
                    hi[x] = y
            else:
                lo[x] = hi[x] = y
    xs: list[int] = []
    ys: list[int] = []
    for x, y0 in lo.items():
        count = hi[x] - y0 + 1
        xs.extend([x] * count)
        ys.extend(range(y0, y0 + count))
    return np.array(xs, dtype=np.int64), np.array(ys, dtype=np.int64)
