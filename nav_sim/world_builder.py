"""Rasterise a world description (walls as thick segments, boxes, discs) into a GridMap.

A description is a mapping with ``resolution`` (m), ``size`` [width, height] (m),
``origin`` [x, y] (m, lower-left corner) and lists ``walls`` ({from, to, thickness}),
``boxes`` ([x0, y0, x1, y1]) and ``discs`` ({centre, radius}). A cell is occupied when its
centre lies within a wall's half-thickness of the segment, inside a box, or inside a disc.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from nav_sim.grid import GridMap


class WorldFormatError(ValueError):
    """A world description has a missing or malformed field (the message names file and field)."""


def _numbers(value: Any, count: int, where: str) -> list[float]:
    if not isinstance(value, (list, tuple)) or len(value) != count:
        raise WorldFormatError(f"{where} must be a list of {count} numbers, got {value!r}")
    try:
        out = [float(v) for v in value]
    except (TypeError, ValueError):
        raise WorldFormatError(f"{where} must be a list of {count} numbers, got {value!r}") from None
    if not np.all(np.isfinite(out)):
        raise WorldFormatError(f"{where} must be finite, got {value!r}")
    return out


def build_world(doc: dict[str, Any], source: str | Path = "<world>") -> GridMap:
    """GridMap of a world description (see module doc); errors name ``source`` and the field."""
    if not isinstance(doc, dict):
        raise WorldFormatError(f"{source}: a world must be a mapping, got {type(doc).__name__}")
    for key in ("resolution", "size"):
        if key not in doc:
            raise WorldFormatError(f"{source}: missing field '{key}'")
    resolution = _numbers([doc["resolution"]], 1, f"{source}: field 'resolution'")[0]
    if resolution <= 0:
        raise WorldFormatError(f"{source}: field 'resolution' must be > 0")
    width, height = _numbers(doc["size"], 2, f"{source}: field 'size'")
    if width <= 0 or height <= 0:
        raise WorldFormatError(f"{source}: field 'size' must be positive")
    ox, oy = _numbers(doc.get("origin", [0.0, 0.0]), 2, f"{source}: field 'origin'")
    size_x = round(width / resolution)
    size_y = round(height / resolution)
    occupied = np.zeros((size_y, size_x), dtype=bool)
    cx = ox + (np.arange(size_x) + 0.5) * resolution
    cy = oy + (np.arange(size_y) + 0.5) * resolution
    for i, wall in enumerate(doc.get("walls", []) or []):
        where = f"{source}: walls[{i}]"
        if not isinstance(wall, dict):
            raise WorldFormatError(f"{where} must be a mapping with from, to, thickness")
        a = np.array(_numbers(wall.get("from"), 2, f"{where}.from"))
        b = np.array(_numbers(wall.get("to"), 2, f"{where}.to"))
        thickness = _numbers([wall.get("thickness", 0.1)], 1, f"{where}.thickness")[0]
        if thickness <= 0:
            raise WorldFormatError(f"{where}.thickness must be > 0")
        _mark_segment(occupied, cx, cy, a, b, thickness / 2.0)
    for i, box in enumerate(doc.get("boxes", []) or []):
        x0, y0, x1, y1 = _numbers(box, 4, f"{source}: boxes[{i}]")
        mx = (cx >= min(x0, x1)) & (cx <= max(x0, x1))
        my = (cy >= min(y0, y1)) & (cy <= max(y0, y1))
        occupied |= my[:, None] & mx[None, :]
    for i, disc in enumerate(doc.get("discs", []) or []):
        where = f"{source}: discs[{i}]"
        if not isinstance(disc, dict):
            raise WorldFormatError(f"{where} must be a mapping with centre, radius")
        c = _numbers(disc.get("centre"), 2, f"{where}.centre")
        r = _numbers([disc.get("radius")], 1, f"{where}.radius")[0]
        occupied |= (cx[None, :] - c[0]) ** 2 + (cy[:, None] - c[1]) ** 2 <= r * r
    return GridMap.from_occupied(occupied, resolution, ox, oy)


def _mark_segment(
    occupied: np.ndarray, cx: np.ndarray, cy: np.ndarray, a: np.ndarray, b: np.ndarray, half: float
) -> None:
    lo = np.minimum(a, b) - half
    hi = np.maximum(a, b) + half
    ix = np.nonzero((cx >= lo[0]) & (cx <= hi[0]))[0]
    iy = np.nonzero((cy >= lo[1]) & (cy <= hi[1]))[0]
    if len(ix) == 0 or len(iy) == 0:
        return
    px = cx[ix][None, :]
    py = cy[iy][:, None]
    ab = b - a
    length_sq = float(ab @ ab)
    if length_sq > 0:
        t = np.clip(((px - a[0]) * ab[0] + (py - a[1]) * ab[1]) / length_sq, 0.0, 1.0)
    else:
        t = np.zeros((len(iy), len(ix)))
    dx = px - (a[0] + t * ab[0])
    dy = py - (a[1] + t * ab[1])
    inside = dx * dx + dy * dy <= half * half + 1e-12
    sub = occupied[np.ix_(iy, ix)]
    occupied[np.ix_(iy, ix)] = sub | inside
