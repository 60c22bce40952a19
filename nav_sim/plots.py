"""Figures like the paper's: trajectories over the map (Fig. 3) and time series (Fig. 4).

Matplotlib runs with the Agg backend; figures are written as PNG.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection

from nav_sim.grid import GridMap
from nav_sim.simulation import RunResult

#: Modes drawn as "the learned planner drove here" markers.
LEARNED_MODES = ("sac", "sacplanner", "learned")


def _is_learned(mode: str) -> bool:
    return any(tag in mode.lower() for tag in LEARNED_MODES)


def plot_trajectories(
    world: GridMap,
    results: Sequence[RunResult],
    path: str | Path,
    title: str = "",
    max_speed: float | None = None,
    view: tuple[float, float, float, float] | None = None,
) -> Path:
    """Trajectories coloured by linear speed over the map, with collisions, learned-planner
    markers, agents' positions over time in grey, start and goal.

    Args:
        world: the static map (drawn in grey).
        results: runs to draw (their traces).
        path: PNG file to write.
        title: figure title.
        max_speed: top of the speed colour scale (default: fastest sample).
        view: (x0, x1, y0, y1) to show (default: the whole map).
    """
    path = Path(path)
    fig, ax = plt.subplots(figsize=(9, 6))
    x0, x1, y0, y1 = world.extent
    ax.imshow(
        np.where(world.occupied, 0.35, 1.0), origin="lower", extent=(x0, x1, y0, y1), cmap="gray", vmin=0, vmax=1
    )
    traces = [r.trace for r in results if r.trace is not None and len(r.trace.states) > 1]
    vmax = max_speed or max([float(np.max(np.abs(t.states[:, 4]))) for t in traces] + [0.1])
    norm = plt.Normalize(0.0, vmax)
    line = None
    for r in results:
        t = r.trace
        if t is None or len(t.states) < 2:
            continue
        if len(t.agents):
            ax.scatter(t.agents[:, 2], t.agents[:, 3], s=25, c="0.6", alpha=0.25, linewidths=0, zorder=2)
        xy = t.states[:, 1:3]
        segs = np.stack([xy[:-1], xy[1:]], axis=1)
        line = LineCollection(segs, cmap="jet", norm=norm, linewidths=2.0, zorder=3)
        line.set_array(np.abs(t.states[1:, 4]))
        ax.add_collection(line)
        learned = [i for i, m in enumerate(t.modes) if _is_learned(m)]
        if learned:
            c = t.cycles[learned]
            ax.scatter(c[:, 1], c[:, 2], s=40, facecolors="none", edgecolors="k", linewidths=1.8, zorder=4)
        ax.plot(xy[0, 0], xy[0, 1], "o", color="lime", mec="k", zorder=5)
        if len(t.plan):
            ax.plot(t.plan[-1, 0], t.plan[-1, 1], "*", color="gold", mec="k", ms=12, zorder=5)
        if r.collision:
            ax.plot(r.collision["x"], r.collision["y"], "x", color="red", ms=10, mew=3, zorder=6)
    if line is not None:
        fig.colorbar(line, ax=ax, label="linear speed (m/s)")
    if view:
        ax.set_xlim(view[0], view[1])
        ax.set_ylim(view[2], view[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_timeseries(results: Sequence[RunResult], path: str | Path, title: str = "") -> Path:
    """Linear velocity, angular velocity and nearest front obstacle distance (+-45 degrees)
    over time, one line per run (labelled by planner and seed)."""
    path = Path(path)
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for r in results:
        t = r.trace
        if t is None or len(t.states) < 2:
            continue
        label = f"{r.planner} seed {r.seed}"
        axes[0].plot(t.states[:, 0], t.states[:, 4], label=label)
        axes[1].plot(t.states[:, 0], t.states[:, 5], label=label)
        if len(t.front):
            axes[2].plot(t.front[:, 0], t.front[:, 1], label=label)
        if r.collision:
            for ax in axes:
                ax.axvline(r.collision["t"], color="red", ls="--", lw=1)
    axes[0].set_ylabel("v (m/s)")
    axes[1].set_ylabel("w (rad/s)")
    axes[2].set_ylabel("front obstacle (m)")
    axes[2].set_xlabel("time (s)")
    axes[0].legend(fontsize=7, loc="best")
    axes[0].set_title(title)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
