"""Figures like the paper's: trajectories over the map (Fig. 3) and time series (Fig. 4).

Both figures have one panel (column) per planner, so every planner's runs stay readable:

* Fig. 3 (``plot_trajectories``): the map in grey, each run's path coloured by linear speed on
  one shared scale, a thin black underlay along the stretches where the learned planner (a mode
  containing "sac" or "learned") drove, red crosses at collisions with the robot's footprint
  outlined in red where it touched, the people's tracks in grey and every agent (people, the
  static cut-out) drawn to scale as a grey disc where it stood when the run ended, the start
  (green) and the goal (star).
* Fig. 4 (``plot_timeseries``): v, w and the nearest front obstacle (valid LiDAR returns within
  +-45 degrees of the heading) over time for one run per planner, the stretches driven by the
  learned planner shaded, a dashed red line at a collision.

Matplotlib runs with the Agg backend; figures are written as PNG.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch, Polygon

from nav_sim.grid import GridMap
from nav_sim.paper_table import PAPER_PLANNERS, base_planner, planner_order
from nav_sim.robot import transform_footprint
from nav_sim.simulation import RunResult, RunTrace

#: Mode names (substrings, lower case) that mean "the learned planner drove this cycle".
LEARNED_MODES = ("sac", "learned")

#: Colour of the learned-planner shading in Fig. 4.
LEARNED_SHADE = "#f4a259"


def is_learned(mode: str) -> bool:
    """True when a cycle's mode names the learned planner."""
    return any(tag in mode.lower() for tag in LEARNED_MODES)


def learned_per_state(trace: RunTrace) -> np.ndarray:
    """For each physics-rate state, whether the learned planner's command was in force (the mode
    of the latest planner cycle at or before it; False before the first cycle)."""
    n = len(trace.states)
    if not len(trace.cycles) or not trace.modes:
        return np.zeros(n, dtype=bool)
    learned = np.array([is_learned(m) for m in trace.modes], dtype=bool)
    k = np.searchsorted(trace.cycles[:, 0], trace.states[:, 0], side="right") - 1
    return np.where(k >= 0, learned[np.clip(k, 0, len(learned) - 1)], False)


def learned_intervals(trace: RunTrace) -> list[tuple[float, float]]:
    """(start, end) times of the stretches in which the learned planner's command was in force."""
    if not len(trace.cycles) or not trace.modes:
        return []
    t = trace.cycles[:, 0]
    end_time = float(trace.states[-1, 0]) if len(trace.states) else float(t[-1])
    out: list[tuple[float, float]] = []
    start = None
    for k, mode in enumerate(trace.modes):
        if is_learned(mode) and start is None:
            start = float(t[k])
        elif not is_learned(mode) and start is not None:
            out.append((start, float(t[k])))
            start = None
    if start is not None:
        out.append((start, end_time))
    return out


def _broken(xy: np.ndarray, max_step: float = 0.5) -> np.ndarray:
    """A polyline with a gap (a nan row) wherever two consecutive points lie farther apart than
    ``max_step`` (m), so separate things seen at one instant are not joined."""
    if len(xy) < 2:
        return xy
    jumps = np.flatnonzero(np.hypot(*np.diff(xy, axis=0).T) > max_step) + 1
    return np.insert(xy.astype(np.float64), jumps, np.nan, axis=0)


def draw_run_obstacles(ax: Axes, result: RunResult, track_alpha: float) -> list[Patch]:
    """Draw a run's agents and collision on ``ax``: each agent's track in grey, a to-scale grey
    disc at its last recorded position (where it stood when the run ended, or when the robot hit
    it) when the trace knows its radius, and at a collision a red cross at the robot's origin and
    the footprint outlined in red at the pose where it touched. Returns the patches drawn."""
    t = result.trace
    patches: list[Patch] = []
    if t is not None and len(t.agents):
        for agent in np.unique(t.agents[:, 1]):
            rows = t.agents[t.agents[:, 1] == agent]
            track = _broken(rows[:, 2:4])
            ax.plot(
                track[:, 0], track[:, 1], "-o", color="0.45", lw=5, ms=9, mew=0, alpha=track_alpha,
                solid_capstyle="round", zorder=1,
            )
            k = int(agent)
            if 0 <= k < len(t.agent_radii):
                disc = Circle(
                    (float(rows[-1, 2]), float(rows[-1, 3])), float(t.agent_radii[k]),
                    facecolor="0.45", edgecolor="0.25", alpha=0.6, lw=0.8, zorder=4,
                )
                ax.add_patch(disc)
                patches.append(disc)
    if result.collision:
        c = result.collision
        ax.plot(c["x"], c["y"], "x", color="red", ms=11, mew=3, zorder=6)
        if t is not None and len(t.footprint) >= 3 and "yaw" in c:
            outline = Polygon(
                transform_footprint(t.footprint, c["x"], c["y"], c["yaw"]), closed=True, fill=False,
                edgecolor="red", lw=1.2, zorder=6,
            )
            ax.add_patch(outline)
            patches.append(outline)
    return patches


def _label(planner: str) -> str:
    name = PAPER_PLANNERS.get(base_planner(planner))
    return name + planner[len(base_planner(planner)):] if name else planner


def _by_planner(results: Sequence[RunResult]) -> dict[str, list[RunResult]]:
    groups: dict[str, list[RunResult]] = {}
    for r in results:
        if r.trace is not None and len(r.trace.states) > 1:
            groups.setdefault(r.planner, []).append(r)
    return {p: groups[p] for p in planner_order(list(groups))}


def _view(world: GridMap, results: Sequence[RunResult], margin: float = 0.8) -> tuple[float, float, float, float]:
    """The part of the map the runs use: their paths, plans and people, plus a margin."""
    pts = []
    for r in results:
        t = r.trace
        if t is None:
            continue
        pts.append(t.states[:, 1:3])
        if len(t.plan):
            pts.append(t.plan[:, :2])
        if len(t.agents):
            pts.append(t.agents[:, 2:4])
    x0, x1, y0, y1 = world.extent
    if not pts:
        return x0, x1, y0, y1
    xy = np.vstack(pts)
    lo, hi = xy.min(axis=0) - margin, xy.max(axis=0) + margin
    # Never flatter than 1 : 3, so a straight run still shows its surroundings.
    for axis in (0, 1):
        other = 1 - axis
        need = (hi[other] - lo[other]) / 3.0
        if hi[axis] - lo[axis] < need:
            mid = 0.5 * (hi[axis] + lo[axis])
            lo[axis], hi[axis] = mid - need / 2, mid + need / 2
    return max(x0, lo[0]), min(x1, hi[0]), max(y0, lo[1]), min(y1, hi[1])


def plot_trajectories(
    world: GridMap,
    results: Sequence[RunResult],
    path: str | Path,
    title: str = "",
    max_speed: float | None = None,
    view: tuple[float, float, float, float] | None = None,
) -> Path:
    """Fig. 3: one panel per planner with all its runs over the map (see the module doc).

    Args:
        world: the static map (drawn in grey).
        results: runs to draw (their traces), any planners.
        path: PNG file to write.
        title: figure title.
        max_speed: top of the speed colour scale (default: the fastest sample of all runs).
        view: (x0, x1, y0, y1) to show (default: the region the runs use).
    """
    path = Path(path)
    groups = _by_planner(results)
    n = max(1, len(groups))
    x0, x1, y0, y1 = view or _view(world, results)
    aspect = (y1 - y0) / max(x1 - x0, 1e-6)
    # Wide views stack the planners' panels vertically, tall ones side by side.
    rows, cols = (n, 1) if aspect < 0.75 else (1, n)
    panel_w = 8.0 if rows > 1 else 4.2
    fig, grid = plt.subplots(
        rows, cols, figsize=(panel_w * cols + 1.4, panel_w * aspect * rows + 1.4), squeeze=False,
        sharex=True, sharey=True, layout="constrained",
    )
    axes = grid.reshape(1, -1)
    speeds = [float(np.max(np.abs(r.trace.states[:, 4]))) for rs in groups.values() for r in rs]
    norm = plt.Normalize(0.0, max_speed or max(speeds + [0.1]))
    mx0, mx1, my0, my1 = world.extent
    mappable = None
    any_learned = any_collision = any_people = False
    for ax, (planner, runs) in zip(axes[0], groups.items(), strict=False):
        ax.imshow(
            np.where(world.occupied, 0.3, 1.0), origin="lower", extent=(mx0, mx1, my0, my1),
            cmap="gray", vmin=0, vmax=1, interpolation="nearest", zorder=0,
        )
        track_alpha = max(0.03, 0.16 / len(runs))  # overlapping runs darken the tracks
        for r in runs:
            t = r.trace
            any_people = any_people or bool(len(t.agents))
            any_collision = any_collision or bool(r.collision)
            draw_run_obstacles(ax, r, track_alpha)
            xy = t.states[:, 1:3]
            segs = np.stack([xy[:-1], xy[1:]], axis=1)
            learned = learned_per_state(t)[1:]
            if learned.any():
                any_learned = True
                under = LineCollection(segs[learned], colors="k", linewidths=3.6, zorder=2, capstyle="round")
                ax.add_collection(under)
            line = LineCollection(segs, cmap="jet", norm=norm, linewidths=1.8, zorder=3)
            line.set_array(np.abs(t.states[1:, 4]))
            ax.add_collection(line)
            mappable = line
            ax.plot(xy[0, 0], xy[0, 1], "o", color="lime", mec="k", ms=6, zorder=5)
            if len(t.plan):
                ax.plot(t.plan[-1, 0], t.plan[-1, 1], "*", color="gold", mec="k", ms=13, zorder=5)
        outcomes = [r.outcome for r in runs]
        summary = ", ".join(f"{outcomes.count(o)} {o}" for o in ("success", "collision", "timeout", "failure") if o in outcomes)
        ax.set_title(f"{_label(planner)} ({summary})", fontsize=10)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
    for ax in grid[-1, :]:
        ax.set_xlabel("x (m)")
    for ax in grid[:, 0]:
        ax.set_ylabel("y (m)")
    handles = [
        Line2D([], [], marker="o", color="lime", mec="k", ls="", label="start"),
        Line2D([], [], marker="*", color="gold", mec="k", ms=12, ls="", label="goal"),
    ]
    if any_learned:
        handles.append(Line2D([], [], color="k", lw=4, label="SAC drove (black underlay)"))
    if any_collision:
        handles.append(Line2D([], [], marker="x", color="red", mew=3, ls="", label="collision (robot origin, footprint)"))
    if any_people:
        handles.append(Line2D([], [], color="0.55", lw=5, alpha=0.35, label="people's tracks and discs"))
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles), fontsize=8, frameon=False)
    if mappable is not None:
        fig.colorbar(mappable, ax=list(grid.ravel()), label="linear speed (m/s)", shrink=0.9)
    fig.suptitle(title)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_timeseries(results: Sequence[RunResult], path: str | Path, title: str = "") -> Path:
    """Fig. 4: v, w and the nearest front obstacle over time, one column per run given (one run
    per planner is the intent), the learned planner's stretches shaded."""
    path = Path(path)
    runs = [r for rs in _by_planner(results).values() for r in rs]
    n = max(1, len(runs))
    fig, axes = plt.subplots(
        3, n, figsize=(3.6 * n + 0.6, 7.0), squeeze=False, sharex=True, sharey="row", layout="constrained"
    )
    for col, r in enumerate(runs):
        t = r.trace
        column = axes[:, col]
        for start, end in learned_intervals(t):
            for ax in column:
                ax.axvspan(start, end, color=LEARNED_SHADE, alpha=0.35, lw=0)
        column[0].plot(t.states[:, 0], t.states[:, 4], color="C0", lw=1.2)
        column[1].plot(t.states[:, 0], t.states[:, 5], color="C2", lw=1.2)
        if len(t.front):
            column[2].plot(t.front[:, 0], t.front[:, 1], color="C3", lw=1.2)
        if r.collision:
            for ax in column:
                ax.axvline(r.collision["t"], color="red", ls="--", lw=1)
        column[0].set_title(f"{_label(r.planner)}\nseed {r.seed}: {r.outcome} at {r.time:.1f} s", fontsize=9)
        column[2].set_xlabel("time (s)")
        for ax in column:
            ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("v (m/s)")
    axes[1][0].set_ylabel("w (rad/s)")
    axes[2][0].set_ylabel("front obstacle (m)")
    handles: list[Patch | Line2D] = []
    if any(learned_intervals(r.trace) for r in runs):
        handles.append(Patch(color=LEARNED_SHADE, alpha=0.5, label="SAC drove"))
    if any(r.collision for r in runs):
        handles.append(Line2D([], [], color="red", ls="--", label="collision"))
    if handles:
        fig.legend(handles=handles, loc="outside lower center", ncol=len(handles), fontsize=8, frameon=False)
    fig.suptitle(title)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def representative_runs(results: Sequence[RunResult]) -> list[RunResult]:
    """One run per planner for Fig. 4: the lowest seed that every planner ran (else each
    planner's first run)."""
    groups = _by_planner(results)
    if not groups:
        return []
    common = set.intersection(*({r.seed for r in rs} for rs in groups.values()))
    pick = []
    for runs in groups.values():
        chosen = [r for r in runs if r.seed == min(common)] if common else runs
        pick.append(min(chosen, key=lambda r: r.seed))
    return pick


def plot_scenario_figures(world: GridMap, results: Sequence[RunResult], out_dir: Path, scenario: str) -> dict[str, Path]:
    """Write ``<scenario>_trajectories.png`` (Fig. 3, every run) and ``<scenario>_timeseries.png``
    (Fig. 4, one run per planner) into ``out_dir``."""
    runs = list(results)
    shown = representative_runs(runs)
    seed_text = f"seed {shown[0].seed}" if shown and len({r.seed for r in shown}) == 1 else "first run per planner"
    return {
        "trajectories": plot_trajectories(world, runs, out_dir / f"{scenario}_trajectories.png", title=f"{scenario}: trajectories"),
        "timeseries": plot_timeseries(shown, out_dir / f"{scenario}_timeseries.png", title=f"{scenario}, {seed_text}"),
    }
