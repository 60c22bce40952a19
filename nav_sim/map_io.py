"""Reading and writing map_server maps (YAML description + PGM/PNG image).

The YAML fields are map_server's: ``image`` (path relative to the YAML file), ``resolution``,
``origin`` [x, y, yaw], ``negate``, ``occupied_thresh``, ``free_thresh`` and optional ``mode``
(trinary, scale or raw). Image row 0 is the top of the map (largest y), so rows are flipped
into the [my, mx] order of :class:`~nav_sim.grid.GridMap`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml
from PIL import Image, UnidentifiedImageError

from nav_sim.grid import OCC_FREE, OCC_OCCUPIED, OCC_UNKNOWN, GridMap


class MapFormatError(ValueError):
    """A map file is missing, unreadable or has a malformed field (the message names it)."""


def _field(doc: dict, name: str, path: Path, kind: type, default: object = None) -> object:
    if name not in doc:
        if default is None:
            raise MapFormatError(f"{path}: missing field '{name}'")
        return default
    value = doc[name]
    try:
        if kind is float:
            value = float(value)
            if not np.isfinite(value):
                raise ValueError
        elif kind is int:
            value = int(value)
        elif kind is str and not isinstance(value, str):
            raise ValueError
    except (TypeError, ValueError):
        raise MapFormatError(f"{path}: field '{name}' must be a {kind.__name__}, got {value!r}") from None
    return value


def load_map_yaml(yaml_path: str | Path) -> GridMap:
    """Load a map_server map. Raises :class:`MapFormatError` naming the file and field on bad input."""
    path = Path(yaml_path)
    if not path.is_file():
        raise MapFormatError(f"{path}: map file not found")
    try:
        doc = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise MapFormatError(f"{path}: not valid YAML ({exc})") from None
    if not isinstance(doc, dict):
        raise MapFormatError(f"{path}: expected a mapping of map fields, got {type(doc).__name__}")
    image_name = _field(doc, "image", path, str)
    resolution = _field(doc, "resolution", path, float)
    if resolution <= 0:
        raise MapFormatError(f"{path}: field 'resolution' must be > 0, got {resolution}")
    origin = doc.get("origin")
    if not isinstance(origin, (list, tuple)) or len(origin) != 3:
        raise MapFormatError(f"{path}: field 'origin' must be a list [x, y, yaw], got {origin!r}")
    try:
        ox, oy, oyaw = (float(v) for v in origin)
    except (TypeError, ValueError):
        raise MapFormatError(f"{path}: field 'origin' must hold three numbers, got {origin!r}") from None
    if not np.all(np.isfinite([ox, oy, oyaw])):
        raise MapFormatError(f"{path}: field 'origin' must be finite, got {origin!r}")
    if abs(oyaw) > 1e-9:
        raise MapFormatError(f"{path}: field 'origin' has yaw {oyaw}; rotated maps are not supported")
    negate = _field(doc, "negate", path, int, 0)
    occupied_thresh = _field(doc, "occupied_thresh", path, float)
    free_thresh = _field(doc, "free_thresh", path, float)
    if not 0.0 <= free_thresh <= occupied_thresh <= 1.0:
        raise MapFormatError(
            f"{path}: need 0 <= free_thresh <= occupied_thresh <= 1, got {free_thresh}, {occupied_thresh}"
        )
    mode = _field(doc, "mode", path, str, "trinary")
    if mode not in ("trinary", "scale", "raw"):
        raise MapFormatError(f"{path}: field 'mode' must be trinary, scale or raw, got {mode!r}")
    image_path = Path(image_name) if Path(image_name).is_absolute() else path.parent / image_name
    pixels = _read_image(image_path)
    occupancy = occupancy_from_pixels(pixels, bool(negate), occupied_thresh, free_thresh, mode)
    return GridMap(np.flipud(occupancy).copy(), resolution, ox, oy)


def _read_image(image_path: Path) -> np.ndarray:
    if not image_path.is_file():
        raise MapFormatError(f"{image_path}: map image not found")
    try:
        with Image.open(image_path) as img:
            img.load()
            if img.mode in ("RGB", "RGBA", "LA", "P"):
                rgb = np.asarray(img.convert("RGB"), dtype=np.float64)
                return rgb.mean(axis=2)
            if img.mode not in ("L", "I", "I;16", "1"):
                raise MapFormatError(f"{image_path}: unsupported image mode {img.mode}")
            data = np.asarray(img.convert("L"), dtype=np.float64)
    except (UnidentifiedImageError, OSError) as exc:
        raise MapFormatError(f"{image_path}: cannot read map image ({exc})") from None
    if data.ndim != 2 or data.size == 0:
        raise MapFormatError(f"{image_path}: map image is empty")
    return data


def occupancy_from_pixels(
    pixels: np.ndarray, negate: bool, occupied_thresh: float, free_thresh: float, mode: str = "trinary"
) -> np.ndarray:
    """Occupancy values (int8, image row order) from grey levels 0..255, as map_server maps them."""
    value = np.asarray(pixels, dtype=np.float64)
    if mode == "raw":
        raw = np.clip(np.rint(value), 0, 255).astype(np.int16)
        return np.where(raw > 100, OCC_UNKNOWN, raw).astype(np.int8)
    p = value / 255.0 if negate else (255.0 - value) / 255.0
    occ = np.full(value.shape, OCC_UNKNOWN, dtype=np.int8)
    occ[p > occupied_thresh] = OCC_OCCUPIED
    occ[p < free_thresh] = OCC_FREE
    if mode == "scale":
        middle = (p >= free_thresh) & (p <= occupied_thresh)
        span = max(occupied_thresh - free_thresh, 1e-12)
        occ[middle] = np.rint(99.0 * (p[middle] - free_thresh) / span).astype(np.int8)
    return occ


def save_map_yaml(grid: GridMap, yaml_path: str | Path) -> Path:
    """Write ``grid`` as a trinary map_server map (YAML + PGM beside it); returns the YAML path."""
    path = Path(yaml_path)
    path.parent.mkdir(parents=True, exist_ok=True)
    image_path = path.with_suffix(".pgm")
    pixels = np.full(grid.occupancy.shape, 205, dtype=np.uint8)
    pixels[grid.occupancy == OCC_FREE] = 254
    pixels[grid.occupied] = 0
    Image.fromarray(np.flipud(pixels)).save(image_path)
    doc = {
        "image": image_path.name,
        "resolution": grid.resolution,
        "origin": [grid.origin_x, grid.origin_y, 0.0],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
    }
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path
