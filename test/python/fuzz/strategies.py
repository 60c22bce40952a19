"""Hypothesis strategies shared by the fuzz targets: wild floats, costmaps, poses, plans."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

SPECIAL_FLOATS = (math.nan, math.inf, -math.inf, 0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, 5e-324)


def wild_floats(typical: float = 10.0) -> st.SearchStrategy[float]:
    """Mostly plausible values within +-typical, sometimes any float, NaN, infinity or an extreme."""
    return st.one_of(
        st.floats(-typical, typical, allow_nan=False),
        st.floats(allow_nan=True, allow_infinity=True),
        st.sampled_from(SPECIAL_FLOATS),
    )


COST_PALETTE = np.array([0, 1, 128, 252, 253, 254, 255], dtype=np.uint8)
"""costmap_2d's landmark values: free, lowest, mid, near-inscribed, inscribed, lethal, unknown."""


def cost_grids(max_side: int = 48) -> st.SearchStrategy[np.ndarray]:
    """uint8 [my, mx] grids of 1..max_side cells a side.

    The cells come from a seeded numpy generator (drawing thousands of cells one by one through
    hypothesis would make generation, not the target, the cost of a case): all one value, a
    sparse or dense scatter of costmap_2d's landmark values over free space, or uniform noise.
    """
    shapes = st.tuples(st.integers(1, max_side), st.integers(1, max_side))
    kinds = st.sampled_from(["constant", "sparse", "dense", "noise"])
    return st.tuples(shapes, kinds, st.integers(0, 2**32 - 1), st.sampled_from(COST_PALETTE.tolist())).map(_grid)


def _grid(args: tuple[tuple[int, int], str, int, int]) -> np.ndarray:
    shape, kind, seed, value = args
    rng = np.random.default_rng(seed)
    if kind == "constant":
        return np.full(shape, value, dtype=np.uint8)
    if kind == "noise":
        return rng.integers(0, 256, size=shape, dtype=np.uint8)
    grid = np.zeros(shape, dtype=np.uint8)
    mask = rng.random(shape) < (0.05 if kind == "sparse" else 0.5)
    grid[mask] = rng.choice(COST_PALETTE, size=int(mask.sum()))
    return grid


def resolutions() -> st.SearchStrategy[float]:
    """Cell sizes: mostly plausible, sometimes zero, negative, tiny, huge or not finite."""
    return st.one_of(st.floats(0.01, 0.5), wild_floats(1.0))


def poses(typical: float = 3.0) -> st.SearchStrategy[tuple[float, float, float]]:
    """(x, y, yaw) with wild values."""
    return st.tuples(wild_floats(typical), wild_floats(typical), wild_floats(math.pi))


def plans(typical: float = 3.0, max_poses: int = 40) -> st.SearchStrategy[np.ndarray]:
    """(N, 3) plans: straight lines near the robot, or any wild poses, N may be 0."""
    straight = st.tuples(st.floats(-typical, typical), st.floats(-typical, typical), st.floats(-math.pi, math.pi),
                         st.floats(0.0, 2 * typical), st.integers(1, max_poses)).map(_line)
    wild = st.integers(0, max_poses).flatmap(lambda n: hnp.arrays(np.float64, (n, 3), elements=wild_floats(typical)))
    return st.one_of(straight, wild)


def _line(args: tuple[float, float, float, float, int]) -> np.ndarray:
    x, y, yaw, length, n = args
    s = np.linspace(0.0, length, n)
    return np.column_stack([x + s * math.cos(yaw), y + s * math.sin(yaw), np.full(n, yaw)])


# Sample counts and horizons of DWAPlanner.cfg stay plausible: their product is the work of one
# cycle, and a ten-million-sample window is slow, not wrong. Every other parameter takes any value.
BOUNDED_DWA_PARAMETERS = {
    "vx_samples": st.integers(-3, 12),
    "vy_samples": st.integers(-3, 6),
    "vth_samples": st.integers(-3, 16),
    "sim_time": st.one_of(st.floats(0.0, 3.0), st.sampled_from([math.nan, -1.0, 0.0])),
    "sim_granularity": st.one_of(st.floats(0.005, 0.5), st.sampled_from([math.nan, -0.1, 0.0])),
    "angular_sim_granularity": st.one_of(st.floats(0.005, 0.5), st.sampled_from([math.nan, -0.1, 0.0])),
}


def table_value(row: dict, bounded: dict[str, st.SearchStrategy] | None = None) -> st.SearchStrategy:
    """Values for one row of a bound parameter table (name, type, min, max[, choices]): mostly in range,
    sometimes wild; a choice takes one of its names or an unknown one."""
    if bounded and row["name"] in bounded:
        return bounded[row["name"]]
    if row["type"] == "bool":
        return st.booleans()
    if row["type"] == "int":
        return st.integers(-5, 50)
    if row["type"] == "choice":
        # One draw in ten is a name that is not a choice.
        return st.tuples(st.integers(0, 9), st.sampled_from(list(row["choices"]))).map(
            lambda drawn: "no_such_choice" if drawn[0] == 0 else drawn[1])
    lo, hi = row["min"], row["max"]
    plausible = st.floats(max(lo, -5.0), min(hi, 5.0)) if lo < hi else st.just(lo)
    return st.one_of(plausible, wild_floats(5.0))


def parameter_dicts(table: list[dict], bounded: dict[str, st.SearchStrategy] | None = None) -> st.SearchStrategy[dict]:
    """Dicts with any subset of the table's parameters (``restore_defaults`` left out)."""
    return st.fixed_dictionaries(
        {}, optional={row["name"]: table_value(row, bounded) for row in table if row["name"] != "restore_defaults"}
    )
