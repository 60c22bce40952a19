"""Planar LiDAR: ray casting against the static grid and agent discs.

Ranges follow REP 117: a return nearer than ``range_min`` is reported as ``-inf`` (the
sensor's blind zone), no return within ``range_max`` as ``+inf``. Gaussian noise is added to
valid returns only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from nav_sim.grid import GridMap


@dataclass
class LidarParams:
    """LiDAR configuration.

    Attributes:
        fov: field of view (rad), centred on the robot's heading; 2*pi for a full turn.
        beams: number of beams.
        rate: scan rate (Hz).
        range_min: returns nearer than this (m) are invalid.
        range_max: largest measurable range (m).
        noise_std: standard deviation (m) of the Gaussian range noise.
        mount_x: forward offset (m) of the sensor from the robot origin.
        chunk: samples per ray in the first vectorised block; later blocks double (tuning only).
        jumps: free-radius jumps along each ray before marching (tuning only).
    """

    fov: float = 2.0 * math.pi
    beams: int = 360
    rate: float = 10.0
    range_min: float = 0.4
    range_max: float = 10.0
    noise_std: float = 0.01
    mount_x: float = 0.0
    chunk: int = 32
    jumps: int = 3

    def __post_init__(self) -> None:

        """Check the fields; raise ValueError naming a bad one."""
        if not (0 < self.fov <= 2 * math.pi + 1e-9):
            raise ValueError(f"LidarParams.fov must be in (0, 2*pi], got {self.fov!r}")
        if int(self.beams) < 1:
            raise ValueError(f"LidarParams.beams must be >= 1, got {self.beams!r}")
        self.beams = int(self.beams)
        if not (math.isfinite(self.rate) and self.rate > 0):
            raise ValueError(f"LidarParams.rate must be > 0, got {self.rate!r}")
        if not (0 <= self.range_min < self.range_max < math.inf):
            raise ValueError(
                f"LidarParams needs 0 <= range_min < range_max < inf, got {self.range_min!r}, {self.range_max!r}"
            )
        if not (math.isfinite(self.noise_std) and self.noise_std >= 0):
            raise ValueError(f"LidarParams.noise_std must be >= 0, got {self.noise_std!r}")

    @property
    def full_turn(self) -> bool:
        """True when the beams cover the whole circle (no beam repeated at +-pi)."""
        return self.fov >= 2 * math.pi - 1e-9

    @property
    def angle_increment(self) -> float:
        """Angle (rad) between neighbouring beams."""
        if self.beams == 1:
            return 0.0
        return self.fov / self.beams if self.full_turn else self.fov / (self.beams - 1)

    @property
    def angle_min(self) -> float:
        """Angle (rad) of the first beam, relative to the heading."""
        return -math.pi if self.full_turn else -self.fov / 2.0

    def beam_angles(self) -> np.ndarray:
        """Angles (beams,) of all beams relative to the heading."""
        return self.angle_min + self.angle_increment * np.arange(self.beams)


class Lidar:
    """Casts the beams of a :class:`LidarParams` sensor in a static map.

    Args:
        params: sensor configuration.
        grid: static map; its occupied cells reflect the beams.
    """

    def __init__(self, params: LidarParams, grid: GridMap) -> None:
        self.params = params
        self.grid = grid
        self.angles = params.beam_angles()
        self._occ = np.ascontiguousarray(grid.occupied.ravel())
        padded = np.zeros((grid.size_y + 2, grid.size_x + 2), dtype=bool)
        padded[1:-1, 1:-1] = grid.occupied
        self._occ_padded = padded.ravel()
        if grid.occupied.any():
            clear = ndimage.distance_transform_edt(~grid.occupied) * grid.resolution
            # Lower bound of the free distance around any point of a cell.
            self._free_radius = np.maximum(clear - math.sqrt(2.0) * grid.resolution, 0.0).ravel()
        else:
            self._free_radius = np.full(grid.size_x * grid.size_y, np.inf)
        self._step = grid.resolution
        n = math.ceil(params.range_max / self._step)
        self._samples = self._step * np.arange(1, n + 1, dtype=np.float64)

    def true_ranges(
        self, x: float, y: float, yaw: float, agent_centres: np.ndarray, agent_radii: np.ndarray
    ) -> np.ndarray:
        """Noise-free distance (beams,) to the first obstacle along each beam (inf when none)."""
        p = self.params
        ox = x + p.mount_x * math.cos(yaw)
        oy = y + p.mount_x * math.sin(yaw)
        theta = yaw + self.angles
        cos_t, sin_t = np.cos(theta), np.sin(theta)
        ranges = self._cast_static(ox, oy, cos_t, sin_t)
        if len(agent_centres):
            ranges = np.minimum(ranges, self._cast_discs(ox, oy, cos_t, sin_t, agent_centres, agent_radii))
        return ranges

    def measure(
        self,
        x: float,
        y: float,
        yaw: float,
        agent_centres: np.ndarray,
        agent_radii: np.ndarray,
        rng: np.random.Generator | None = None,
    ) -> np.ndarray:
        """One scan (float32, beams): noisy valid ranges, -inf under range_min, +inf without return."""
        p = self.params
        true = self.true_ranges(x, y, yaw, agent_centres, agent_radii)
        out = true.copy()
        valid = true <= p.range_max
        if p.noise_std > 0 and rng is not None:
            out[valid] += rng.normal(0.0, p.noise_std, size=int(valid.sum()))
            out[valid] = np.clip(out[valid], p.range_min, p.range_max)
        out[~valid] = np.inf
        out[true < p.range_min] = -np.inf
        return out.astype(np.float32)

    def _cast_static(self, ox: float, oy: float, cos_t: np.ndarray, sin_t: np.ndarray) -> np.ndarray:
        grid = self.grid
        res = grid.resolution
        inv = 1.0 / res
        size_x, size_y = grid.size_x, grid.size_y
        nbeams = len(cos_t)
        ranges = np.full(nbeams, np.inf)
        fx0 = (ox - grid.origin_x) * inv
        fy0 = (oy - grid.origin_y) * inv
        if 0 <= fx0 < size_x and 0 <= fy0 < size_y and self._occ[int(fy0) * size_x + int(fx0)]:
            ranges[:] = 0.0
            return ranges
        # Where each ray leaves the map for good (m), capped at range_max.
        with np.errstate(divide="ignore", invalid="ignore"):
            tx = np.where(cos_t > 1e-12, (size_x - fx0) / cos_t, np.where(cos_t < -1e-12, -fx0 / cos_t, np.inf))
            ty = np.where(sin_t > 1e-12, (size_y - fy0) / sin_t, np.where(sin_t < -1e-12, -fy0 / sin_t, np.inf))
        limit = np.minimum(np.minimum(tx, ty) * res, self._samples[-1])
        # Jump along each ray by the free radius of the cell it is in (a few times): the ray is
        # free over each jump, so marching can start beyond it.
        start = np.zeros(nbeams)
        for _ in range(self.params.jumps):
            jx = np.floor(fx0 + cos_t * start * inv).astype(np.int64)
            jy = np.floor(fy0 + sin_t * start * inv).astype(np.int64)
            inside = (jx >= 0) & (jy >= 0) & (jx < size_x) & (jy < size_y)
            free = np.where(inside, self._free_radius[np.where(inside, jy * size_x + jx, 0)], np.inf)
            start = np.minimum(start + free, limit + res)
        # Samples stay on multiples of the step along each ray, whatever the jumps.
        start = np.floor(start / self._step) * self._step
        active = np.nonzero(start < limit)[0]
        stride = size_x + 2
        occ = self._occ_padded
        # One cell of free padding: index = clip(trunc(f + 1), 0, size + 1).
        px0 = np.float32(fx0 + 1.0)
        py0 = np.float32(fy0 + 1.0)
        start_cells = (start * inv).astype(np.float32)
        chunk = max(int(self.params.chunk), 1)
        k0 = 0
        step = self._step
        while len(active):
            ks = np.arange(k0 + 1, k0 + chunk + 1, dtype=np.float32)
            k0 += chunk
            chunk *= 2
            r_cells = start_cells[active, None] + ks[None, :]
            fx = px0 + cos_t[active, None].astype(np.float32) * r_cells
            fy = py0 + sin_t[active, None].astype(np.float32) * r_cells
            ix = np.clip(fx.astype(np.int32), 0, size_x + 1)
            iy = np.clip(fy.astype(np.int32), 0, size_y + 1)
            hit = occ[iy * stride + ix]
            any_hit = hit.any(axis=1)
            if any_hit.any():
                rows = np.nonzero(any_hit)[0]
                first = hit[rows].argmax(axis=1)
                beams = active[rows]
                r_hit = start[beams] + step * (k0 - len(ks) + 1 + first)
                entry = self._cell_entry(
                    ox, oy, cos_t[beams], sin_t[beams], ix[rows, first] - 1, iy[rows, first] - 1, r_hit - step, r_hit
                )
                ranges[beams] = np.where(entry <= self._samples[-1], entry, np.inf)
                active = active[~any_hit]
            active = active[start[active] + step * k0 < limit[active]]
        return ranges

    def _cell_entry(
        self,
        ox: float,
        oy: float,
        cos_t: np.ndarray,
        sin_t: np.ndarray,
        mx: np.ndarray,
        my: np.ndarray,
        r_prev: np.ndarray,
        r_hit: np.ndarray,
    ) -> np.ndarray:
        """Distance at which each ray enters its hit cell, kept between the two samples around it."""
        g = self.grid
        x0 = g.origin_x + mx * g.resolution
        y0 = g.origin_y + my * g.resolution
        with np.errstate(divide="ignore", invalid="ignore"):
            tx1 = (x0 - ox) / cos_t
            tx2 = (x0 + g.resolution - ox) / cos_t
            ty1 = (y0 - oy) / sin_t
            ty2 = (y0 + g.resolution - oy) / sin_t
        tx = np.where(np.abs(cos_t) > 1e-12, np.minimum(tx1, tx2), -np.inf)
        ty = np.where(np.abs(sin_t) > 1e-12, np.minimum(ty1, ty2), -np.inf)
        entry = np.maximum(tx, ty)
        return np.clip(entry, np.maximum(r_prev, 0.0), r_hit)

    @staticmethod
    def _cast_discs(
        ox: float, oy: float, cos_t: np.ndarray, sin_t: np.ndarray, centres: np.ndarray, radii: np.ndarray
    ) -> np.ndarray:
        px = centres[:, 0] - ox
        py = centres[:, 1] - oy
        b = cos_t[:, None] * px[None, :] + sin_t[:, None] * py[None, :]
        c = (px * px + py * py - radii * radii)[None, :]
        disc = b * b - c
        root = np.sqrt(np.maximum(disc, 0.0))
        t = b - root
        hit = (disc >= 0) & (t >= 0)
        t = np.where(c < 0, 0.0, np.where(hit, t, np.inf))
        return t.min(axis=1)


def front_distance(ranges: np.ndarray, angles: np.ndarray, half_width: float = math.pi / 4) -> float:
    """Smallest valid range within +-half_width of the heading (nan when no valid return)."""
    sector = np.abs(np.arctan2(np.sin(angles), np.cos(angles))) <= half_width + 1e-12
    values = ranges[sector]
    values = values[np.isfinite(values)]
    return float(values.min()) if len(values) else math.nan
