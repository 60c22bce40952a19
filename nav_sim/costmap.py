"""Local and global costmaps built the way costmap_2d builds them.

A costmap is a rolling window in the odom frame whose origin moves in whole cells (the local
costmap) or a fixed grid over the whole known map (the global costmap), with the layers a
move_base setup chooses: a static layer copied from the known map, an obstacle layer that
clears along every valid LiDAR return by Bresenham ray tracing (up to ``raytrace_range``)
and then marks the returns nearer than ``obstacle_range`` as lethal, the robot's footprint
cleared in the obstacle layer, and the inflation layer. Values are costmap_2d's (0 free .. 252, 253 inscribed,
254 lethal, 255 unknown); arrays are indexed ``[my, mx]`` so the flat index is
``my * size_x + mx``; the origin is the outer corner of cell (0, 0).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from hlp_common.costs import FREE_SPACE, LETHAL_OBSTACLE, NO_INFORMATION
from hlp_common.inflation import InflationParams, footprint_radii, inflate
from nav_sim.grid import GridMap
from nav_sim.raytrace import convex_fill_cells_small, line_flat_indices


@dataclass
class CostmapParams:
    """Layers and parameters of one costmap (costmap_2d's names and defaults where they exist).

    The defaults are a standard move_base local costmap for a Jackal-like robot: a 6 x 6 m
    rolling window built from the laser alone (obstacle and inflation layers, no static
    layer). :func:`global_costmap_params` gives the matching global costmap.

    Attributes:
        width: window width (m); rolling windows only (a fixed costmap covers the known map).
        height: window height (m); rolling windows only.
        resolution: cell size (m).
        rolling_window: the costmap is a window that follows the robot (else it covers the map).
        use_static_layer: the static layer: the known map copied in (254 occupied, 0 free,
            255 unknown, as a trinary static layer with track_unknown_space true).
        use_obstacle_layer: the obstacle layer fed by the LiDAR.
        marking: the LiDAR marks obstacles (observation source ``marking``).
        clearing: the LiDAR clears free space by ray tracing (observation source ``clearing``).
        obstacle_range: returns nearer than this (m) are marked.
        raytrace_range: free space is cleared up to this distance (m).
        track_unknown_space: the obstacle layer starts unknown (255) instead of free.
        footprint_clearing_enabled: clear the footprint's cells in the obstacle layer.
        inflation_radius: inflation layer radius (m).
        cost_scaling_factor: inflation decay (1/m).
        footprint_padding: padding (m) added to the footprint before the inscribed radius is computed.
    """

    width: float = 6.0
    height: float = 6.0
    resolution: float = 0.05
    rolling_window: bool = True
    use_static_layer: bool = False
    use_obstacle_layer: bool = True
    marking: bool = True
    clearing: bool = True
    obstacle_range: float = 2.5
    raytrace_range: float = 3.0
    track_unknown_space: bool = False
    footprint_clearing_enabled: bool = True
    inflation_radius: float = 0.55
    cost_scaling_factor: float = 10.0
    footprint_padding: float = 0.01

    def __post_init__(self) -> None:

        """Check the fields; raise ValueError naming a bad one."""
        for name in ("width", "height", "resolution"):
            value = getattr(self, name)
            if not math.isfinite(value) or value <= 0:
                raise ValueError(f"CostmapParams.{name} must be > 0, got {value!r}")
        for name in ("obstacle_range", "raytrace_range", "inflation_radius", "cost_scaling_factor", "footprint_padding"):
            value = getattr(self, name)
            if not math.isfinite(value) or value < 0:
                raise ValueError(f"CostmapParams.{name} must be finite and >= 0, got {value!r}")
        for name in ("rolling_window", "use_static_layer", "use_obstacle_layer", "marking", "clearing",
                     "track_unknown_space", "footprint_clearing_enabled"):
            if not isinstance(getattr(self, name), bool):
                message = f"CostmapParams.{name} must be true or false, got {getattr(self, name)!r}"
                raise ValueError(message)  # noqa: TRY004 - a bad field value, as for the other fields


def global_costmap_params(**overrides: object) -> CostmapParams:
    """The standard move_base global costmap: the whole known map, static + obstacle + inflation layers."""
    return dataclasses.replace(CostmapParams(rolling_window=False, use_static_layer=True), **overrides)


def pad_footprint(footprint: np.ndarray, padding: float) -> np.ndarray:
    """Move every footprint coordinate away from zero by ``padding`` (costmap_2d's padFootprint)."""
    fp = np.asarray(footprint, dtype=np.float64)
    return fp + np.sign(fp) * padding


@dataclass
class CostmapGeometry:
    """Size, resolution and origin of a costmap, with costmap_2d's conversions."""

    size_x: int
    size_y: int
    resolution: float
    origin_x: float
    origin_y: float

    def world_to_map(self, wx: float, wy: float) -> tuple[int, int] | None:
        """Cell (mx, my) of a world point, or None when it lies off the map (costmap_2d worldToMap)."""
        if wx < self.origin_x or wy < self.origin_y:
            return None
        mx = int((wx - self.origin_x) / self.resolution)
        my = int((wy - self.origin_y) / self.resolution)
        if mx >= self.size_x or my >= self.size_y:
            return None
        return mx, my

    def map_to_world(self, mx: int, my: int) -> tuple[float, float]:
        """World coordinates of a cell centre."""
        return self.origin_x + (mx + 0.5) * self.resolution, self.origin_y + (my + 0.5) * self.resolution

    def index(self, mx: int, my: int) -> int:
        """Flat index my * size_x + mx."""
        return my * self.size_x + mx


class LayeredCostmap:
    """A costmap_2d-like costmap: static, obstacle and inflation layers as its parameters choose.

    A rolling window follows the robot (the local costmap); otherwise the costmap covers the
    known map, or ``extent`` when there is none (the global costmap).

    Args:
        params: costmap parameters.
        footprint: robot footprint (N, 2), robot frame, unpadded.
        static_map: the known map (its frame is the odom frame here), or None.
        extent: grid whose size and origin a fixed costmap takes when there is no static map.

    Raises:
        ValueError: a fixed (not rolling) costmap without a static map or an extent.
    """

    def __init__(
        self,
        params: CostmapParams,
        footprint: np.ndarray,
        static_map: GridMap | None = None,
        extent: GridMap | None = None,
    ) -> None:
        self.params = params
        res = params.resolution
        if params.rolling_window:
            size_x = int(params.width / res + 0.5)
            size_y = int(params.height / res + 0.5)
            self.geometry = CostmapGeometry(size_x, size_y, res, 0.0, 0.0)
        else:
            bounds = static_map if static_map is not None else extent
            if bounds is None:
                raise ValueError("a costmap without rolling_window needs the known map or an extent to cover")
            size_x = round(bounds.size_x * bounds.resolution / res)
            size_y = round(bounds.size_y * bounds.resolution / res)
            self.geometry = CostmapGeometry(size_x, size_y, res, bounds.origin_x, bounds.origin_y)
        self.footprint = pad_footprint(footprint, params.footprint_padding)
        inscribed, circumscribed = footprint_radii(self.footprint)
        self.inscribed_radius = inscribed
        self.circumscribed_radius = circumscribed
        self.inflation = InflationParams(inscribed, params.inflation_radius, params.cost_scaling_factor)
        self._default = NO_INFORMATION if params.track_unknown_space else FREE_SPACE
        self.obstacles = np.full((size_y, size_x), self._default, dtype=np.uint8)
        self.static_map = static_map if params.use_static_layer else None
        self._static_costs = self.static_map.static_costs(True) if self.static_map is not None else None
        self.costs = np.zeros((size_y, size_x), dtype=np.uint8)
        self._initialised = False

    # -- rolling window -------------------------------------------------------------------
    def update_origin(self, new_origin_x: float, new_origin_y: float) -> None:
        """Move the window to a new lower-left corner, in whole cells, keeping overlapping obstacle cells."""
        g = self.geometry
        if not self.params.rolling_window:
            return
        cell_ox = int((new_origin_x - g.origin_x) / g.resolution)
        cell_oy = int((new_origin_y - g.origin_y) / g.resolution)
        if cell_ox == 0 and cell_oy == 0:
            return
        shifted = np.full_like(self.obstacles, self._default)
        sx, sy = g.size_x, g.size_y
        src_x0, src_x1 = max(cell_ox, 0), min(sx + cell_ox, sx)
        src_y0, src_y1 = max(cell_oy, 0), min(sy + cell_oy, sy)
        if src_x0 < src_x1 and src_y0 < src_y1:
            shifted[src_y0 - cell_oy : src_y1 - cell_oy, src_x0 - cell_ox : src_x1 - cell_ox] = self.obstacles[
                src_y0:src_y1, src_x0:src_x1
            ]
        self.obstacles = shifted
        g.origin_x += cell_ox * g.resolution
        g.origin_y += cell_oy * g.resolution

    # -- layers ---------------------------------------------------------------------------
    def _clear_and_mark(self, sensor_x: float, sensor_y: float, points: np.ndarray) -> None:
        g = self.geometry
        p = self.params
        origin_cell = g.world_to_map(sensor_x, sensor_y)
        if origin_cell is None or len(points) == 0:
            return
        if p.clearing:
            self._raytrace(origin_cell, sensor_x, sensor_y, points)
        if p.marking:
            self._mark(sensor_x, sensor_y, points)

    def _raytrace(self, origin_cell: tuple[int, int], sensor_x: float, sensor_y: float, points: np.ndarray) -> None:
        """Clear the cells from the sensor to every return (its end clipped to the window)."""
        g = self.geometry
        p = self.params
        wx = points[:, 0].astype(np.float64).copy()
        wy = points[:, 1].astype(np.float64).copy()
        a = wx - sensor_x
        b = wy - sensor_y
        end_x = g.origin_x + g.size_x * g.resolution
        end_y = g.origin_y + g.size_y * g.resolution
        with np.errstate(divide="ignore", invalid="ignore"):
            m = wx < g.origin_x
            t = (g.origin_x - sensor_x) / a[m]
            wx[m] = g.origin_x
            wy[m] = sensor_y + b[m] * t
            m = wy < g.origin_y
            t = (g.origin_y - sensor_y) / b[m]
            wx[m] = sensor_x + a[m] * t
            wy[m] = g.origin_y
            m = wx > end_x
            t = (end_x - sensor_x) / a[m]
            wx[m] = end_x - 0.001
            wy[m] = sensor_y + b[m] * t
            m = wy > end_y
            t = (end_y - sensor_y) / b[m]
            wx[m] = sensor_x + a[m] * t
            wy[m] = end_y - 0.001
        ok = (wx >= g.origin_x) & (wy >= g.origin_y)
        mx1 = ((wx - g.origin_x) / g.resolution).astype(np.int64)
        my1 = ((wy - g.origin_y) / g.resolution).astype(np.int64)
        ok &= (mx1 < g.size_x) & (my1 < g.size_y)
        if ok.any():
            cell_range = max(0.0, math.ceil(p.raytrace_range / g.resolution))
            flat = line_flat_indices(origin_cell[0], origin_cell[1], mx1[ok], my1[ok], g.size_x, cell_range)
            self.obstacles.reshape(-1)[flat] = FREE_SPACE

    def _mark(self, sensor_x: float, sensor_y: float, points: np.ndarray) -> None:
        """Mark the returns nearer than obstacle_range that fall inside the window."""
        g = self.geometry
        p = self.params
        px = points[:, 0].astype(np.float64)
        py = points[:, 1].astype(np.float64)
        near = (px - sensor_x) ** 2 + (py - sensor_y) ** 2 < p.obstacle_range**2
        near &= (px >= g.origin_x) & (py >= g.origin_y)
        mx = ((px - g.origin_x) / g.resolution).astype(np.int64)
        my = ((py - g.origin_y) / g.resolution).astype(np.int64)
        near &= (mx < g.size_x) & (my < g.size_y)
        self.obstacles[my[near], mx[near]] = LETHAL_OBSTACLE

    def _clear_footprint(self, x: float, y: float, yaw: float) -> None:
        g = self.geometry
        c, s = math.cos(yaw), math.sin(yaw)
        fx = x + c * self.footprint[:, 0] - s * self.footprint[:, 1]
        fy = y + s * self.footprint[:, 0] + c * self.footprint[:, 1]
        vertices = []
        for px, py in zip(fx.tolist(), fy.tolist(), strict=True):
            cell = g.world_to_map(px, py)
            if cell is None:
                return
            vertices.append(cell)
        cx, cy = convex_fill_cells_small(vertices)
        inside = (cx >= 0) & (cy >= 0) & (cx < g.size_x) & (cy < g.size_y)
        self.obstacles[cy[inside], cx[inside]] = FREE_SPACE

    def _static_window(self) -> np.ndarray | None:
        if self._static_costs is None:
            return None
        g = self.geometry
        sm = self.static_map
        kx = (g.origin_x - sm.origin_x) / sm.resolution
        ky = (g.origin_y - sm.origin_y) / sm.resolution
        aligned = (
            abs(sm.resolution - g.resolution) < 1e-12
            and abs(kx - round(kx)) < 1e-6
            and abs(ky - round(ky)) < 1e-6
        )
        if aligned:
            return self._aligned_window(round(kx), round(ky))
        centres_x = g.origin_x + (np.arange(g.size_x) + 0.5) * g.resolution
        centres_y = g.origin_y + (np.arange(g.size_y) + 0.5) * g.resolution
        mx = np.floor((centres_x - sm.origin_x) / sm.resolution).astype(np.int64)
        my = np.floor((centres_y - sm.origin_y) / sm.resolution).astype(np.int64)
        okx = (mx >= 0) & (mx < sm.size_x)
        oky = (my >= 0) & (my < sm.size_y)
        window = np.full((g.size_y, g.size_x), self._default, dtype=np.uint8)
        if okx.any() and oky.any():
            window[np.ix_(oky, okx)] = self._static_costs[np.ix_(my[oky], mx[okx])]
        return window

    def _aligned_window(self, kx: int, ky: int) -> np.ndarray:
        """Window copy when the window's cells coincide with the map's (a plain slice)."""
        g = self.geometry
        sm = self.static_map
        window = np.full((g.size_y, g.size_x), self._default, dtype=np.uint8)
        x0, x1 = max(kx, 0), min(kx + g.size_x, sm.size_x)
        y0, y1 = max(ky, 0), min(ky + g.size_y, sm.size_y)
        if x0 < x1 and y0 < y1:
            window[y0 - ky : y1 - ky, x0 - kx : x1 - kx] = self._static_costs[y0:y1, x0:x1]
        return window

    # -- recovery -------------------------------------------------------------------------
    def reset_outside(self, x: float, y: float, reset_distance: float) -> None:
        """Forget the obstacle layer outside the square of side ``reset_distance`` centred on (x, y).

        What move_base's clearing recoveries (ClearCostmapRecovery) do: the cells outside the
        square become unknown to the obstacle layer (so they no longer count) until the
        LiDAR sees them again.
        """
        g = self.geometry
        start_x = int((x - reset_distance / 2.0 - g.origin_x) / g.resolution)
        start_y = int((y - reset_distance / 2.0 - g.origin_y) / g.resolution)
        end_x = int((x + reset_distance / 2.0 - g.origin_x) / g.resolution)
        end_y = int((y + reset_distance / 2.0 - g.origin_y) / g.resolution)
        keep = np.zeros_like(self.obstacles, dtype=bool)
        xs = np.arange(g.size_x)
        ys = np.arange(g.size_y)
        keep[np.ix_((ys > start_y) & (ys < end_y), (xs > start_x) & (xs < end_x))] = True
        self.obstacles[~keep] = NO_INFORMATION

    # -- update ---------------------------------------------------------------------------
    def update_layers(
        self, robot_pose: tuple[float, float, float], sensor_origin: tuple[float, float], points: np.ndarray
    ) -> None:
        """Move a rolling window onto the robot and update the obstacle layer from the returns.

        Args:
            robot_pose: (x, y, yaw) in the odom frame.
            sensor_origin: (x, y) of the LiDAR in the odom frame.
            points: (P, 2) valid LiDAR returns in the odom frame.
        """
        x, y, yaw = robot_pose
        g = self.geometry
        self.update_origin(x - g.size_x * g.resolution / 2.0, y - g.size_y * g.resolution / 2.0)
        if self.params.use_obstacle_layer:
            self._clear_and_mark(sensor_origin[0], sensor_origin[1], np.asarray(points).reshape(-1, 2))
            if self.params.footprint_clearing_enabled:
                self._clear_footprint(x, y, yaw)

    def combine(self) -> np.ndarray:
        """Master grid from the layers (static, then obstacle by maximum, then inflation); kept as ``costs``."""
        g = self.geometry
        master = self._static_window()
        if master is None:
            master = np.full((g.size_y, g.size_x), self._default, dtype=np.uint8)
        if self.params.use_obstacle_layer:
            layer = self.obstacles
            take = (layer != NO_INFORMATION) & ((master == NO_INFORMATION) | (master < layer))
            master[take] = layer[take]
        self.costs = inflate(master, g.resolution, self.inflation, inflate_unknown=False)
        self._initialised = True
        return self.costs

    def update(
        self, robot_pose: tuple[float, float, float], sensor_origin: tuple[float, float], points: np.ndarray
    ) -> np.ndarray:
        """One costmap update (:meth:`update_layers`, then :meth:`combine`); returns the master grid.

        Args:
            robot_pose: (x, y, yaw) in the odom frame.
            sensor_origin: (x, y) of the LiDAR in the odom frame.
            points: (P, 2) valid LiDAR returns in the odom frame.

        Returns:
            The master cost array (size_y, size_x), uint8, also kept as ``self.costs``.
        """
        self.update_layers(robot_pose, sensor_origin, points)
        return self.combine()


#: The local costmap is a :class:`LayeredCostmap` with a rolling window (the default parameters).
LocalCostmap = LayeredCostmap


def global_costmap(grid: GridMap, inflation: InflationParams, track_unknown_space: bool = True) -> np.ndarray:
    """Cost array of the known map: static layer (trinary) plus inflation, costmap_2d values."""
    return inflate(grid.static_costs(track_unknown_space), grid.resolution, inflation, inflate_unknown=False)
