"""The BARN benchmark: 300 static worlds, the challenge's start, goal, rules and score.

Data come from ``$HLP_SHARED_DIR/data/barn/barn.npz`` (``HLP_SHARED_DIR`` defaults to the
``shared`` folder beside the repository). Each 30 x 30 grid of 0.15 m cells (cell (r, c)
centred at x = -4.425 + 0.15 r, y = 5.175 + 0.15 c) is drawn at 0.05 m into a map that also
holds the 5 m entry corridor (walls at x = -4.425 and x = -0.075 for y in [0.075, 5.025],
back wall at y = 0.075) and open space beyond y = 9.6.
"""

from __future__ import annotations

import math
import os
from functools import lru_cache
from pathlib import Path

import numpy as np

from nav_sim.agents import DiscAgent
from nav_sim.costmap import CostmapParams, global_costmap_params
from nav_sim.grid import GridMap
from nav_sim.lidar import LidarParams
from nav_sim.loop_timing import LoopTiming
from nav_sim.move_base import MoveBaseParams
from nav_sim.robot import RobotParams
from nav_sim.simulation import Episode, SimConfig

NUM_WORLDS = 300
CELL = 0.15
START = (-2.25, 3.0, 1.57)
GOAL = (-2.25, 13.0, 1.57)
SUCCESS_RADIUS = 1.0
TIME_LIMIT = 100.0
MAX_SPEED = 2.0
RESOLUTION = 0.05
#: Map extent (x0, y0, x1, y1) in the challenge's frame.
EXTENT = (-6.0, -0.5, 1.5, 15.5)


class BarnDataError(FileNotFoundError):
    """The BARN data file is missing or does not hold what is expected."""


def shared_dir() -> Path:
    """The shared data folder: ``$HLP_SHARED_DIR`` or ``<repo>/../shared``."""
    env = os.environ.get("HLP_SHARED_DIR")
    if env:
        return Path(env)
    repo = Path(__file__).resolve().parent.parent
    return repo.parent / "shared"


def barn_file() -> Path:
    """Path of barn.npz."""
    return shared_dir() / "data" / "barn" / "barn.npz"


@lru_cache(maxsize=1)
def _load(path_str: str) -> dict[str, np.ndarray]:
    path = Path(path_str)
    if not path.is_file():
        raise BarnDataError(f"{path}: BARN data not found (set HLP_SHARED_DIR to the shared folder)")
    try:
        with np.load(path) as data:
            out = {k: data[k] for k in data.files}
    except (OSError, ValueError) as exc:
        raise BarnDataError(f"{path}: cannot read BARN data ({exc})") from None
    grids = out.get("grids")
    if grids is None or grids.shape != (NUM_WORLDS, 30, 30):
        raise BarnDataError(f"{path}: field 'grids' must have shape (300, 30, 30)")
    return out


def barn_data() -> dict[str, np.ndarray]:
    """Arrays of barn.npz (grids and path_<i>)."""
    return _load(str(barn_file()))


def _check_index(world: int) -> int:
    if not 0 <= int(world) < NUM_WORLDS:
        raise ValueError(f"BARN world index must be in 0..{NUM_WORLDS - 1}, got {world}")
    return int(world)


def barn_world(world: int) -> GridMap:
    """The map of BARN world ``world`` (0..299)."""
    grid = barn_data()["grids"][_check_index(world)]
    x0, y0, x1, y1 = EXTENT
    size_x = round((x1 - x0) / RESOLUTION)
    size_y = round((y1 - y0) / RESOLUTION)
    cx = x0 + (np.arange(size_x) + 0.5) * RESOLUTION
    cy = y0 + (np.arange(size_y) + 0.5) * RESOLUTION
    occupied = np.zeros((size_y, size_x), dtype=bool)
    # Field cells: square of side 0.15 m around each obstacle cell centre.
    r = np.floor((cx - (-4.425 - CELL / 2)) / CELL).astype(int)
    c = np.floor((cy - (5.175 - CELL / 2)) / CELL).astype(int)
    in_r = (r >= 0) & (r < 30)
    in_c = (c >= 0) & (c < 30)
    sub = grid[np.ix_(np.clip(r, 0, 29), np.clip(c, 0, 29))].astype(bool)  # [x index, y index]
    occupied |= (sub & in_r[:, None] & in_c[None, :]).T
    # Entry corridor: walls 0.15 m thick centred on the given lines.
    half = CELL / 2
    side = (cy >= 0.075 - half) & (cy <= 5.025 + half)
    for wall_x in (-4.425, -0.075):
        occupied |= side[:, None] & (np.abs(cx - wall_x) <= half + 1e-9)[None, :]
    back = np.abs(cy - 0.075) <= half + 1e-9
    occupied |= back[:, None] & ((cx >= -4.425 - half) & (cx <= -0.075 + half))[None, :]
    return GridMap.from_occupied(occupied, RESOLUTION, x0, y0)


def reference_path_length(world: int) -> float:
    """Length (m) of the reference path: start -> path cells -> goal."""
    cells = barn_data()[f"path_{_check_index(world)}"].astype(np.float64)
    xs = 0.15 * cells[:, 0] - 4.575
    ys = 0.15 * cells[:, 1] + 5.075
    pts = np.vstack([[START[0], START[1]], np.column_stack([xs, ys]), [GOAL[0], GOAL[1]]])
    return float(np.hypot(*np.diff(pts, axis=0).T).sum())


def optimal_time(world: int) -> float:
    """OT: reference path length over the challenge's 2 m/s."""
    return reference_path_length(world) / MAX_SPEED


#: The challenge's clock starts once the robot is this far (m) from its start.
START_MOVE_DISTANCE = 0.1


def traversal_time(states: np.ndarray, end_time: float) -> float:
    """AT of the challenge: from the first moment the robot is :data:`START_MOVE_DISTANCE` from
    its first pose to ``end_time``; ``end_time`` itself when it never got that far.

    Args:
        states: (T, >= 3) rows [t, x, y, ...] of the run, the first row at the start.
        end_time: when the run ended (s).
    """
    states = np.asarray(states, dtype=np.float64)
    if len(states) == 0:
        return float(end_time)
    moved = np.hypot(states[:, 1] - states[0, 1], states[:, 2] - states[0, 2]) >= START_MOVE_DISTANCE
    if not np.any(moved):
        return float(end_time)
    return float(end_time - states[int(np.argmax(moved)), 0])


def barn_score(success: bool, traversal_time: float, optimal: float) -> float:
    """One trial's score, the BARN Challenge's navigation metric: success * OT / clip(AT, 2 OT, 8 OT).

    OT is the reference path length over 2 m/s (:func:`optimal_time`), AT the traversal time
    (:func:`traversal_time`). Source: the challenge's evaluation script ``run.py`` in the
    repository Daffan/the-barn-challenge on GitHub.
    """
    if not success:
        return 0.0
    if not (math.isfinite(traversal_time) and math.isfinite(optimal) and optimal > 0):
        raise ValueError(f"barn_score needs finite times and OT > 0, got AT={traversal_time}, OT={optimal}")
    return optimal / min(max(traversal_time, 2.0 * optimal), 8.0 * optimal)


#: Where people walk in the BARN variant with people: bands of y (m) across the route in the
#: entry corridor and in the open space behind the obstacle field, and the x range they cross.
PEOPLE_BANDS = ((4.0, 4.8), (10.0, 12.5))
PEOPLE_X = (-4.1, -0.4)
PEOPLE_RADIUS = 0.25
PEOPLE_SPEED = (0.5, 1.2)
PEOPLE_START = (0.0, 15.0)


def barn_people(world: int, seed: int, count: int) -> list[DiscAgent]:
    """``count`` people (discs of 0.25 m) walking back and forth across the robot's route.

    Each person picks (seeded by world and trial) one of :data:`PEOPLE_BANDS` - the entry corridor
    or the open space behind the obstacle field, so nobody walks through the field itself - a
    height in it, a direction, a speed in :data:`PEOPLE_SPEED` and a start time in
    :data:`PEOPLE_START`; they stand at their first end until then and never leave their line.
    """
    if count < 0:
        raise ValueError(f"BARN people count must be >= 0, got {count}")
    rng = np.random.default_rng([int(seed), _check_index(world), 0xBA27])
    people = []
    for k in range(count):
        lo, hi = PEOPLE_BANDS[int(rng.integers(len(PEOPLE_BANDS)))]
        y = float(rng.uniform(lo, hi))
        ends = [PEOPLE_X[0], PEOPLE_X[1]] if rng.random() < 0.5 else [PEOPLE_X[1], PEOPLE_X[0]]
        people.append(
            DiscAgent(
                name=f"person{k}",
                radius=PEOPLE_RADIUS,
                waypoints=np.array([[ends[0], y], [ends[1], y]]),
                speed=float(rng.uniform(*PEOPLE_SPEED)),
                start_time=float(rng.uniform(*PEOPLE_START)),
                loop=True,
            )
        )
    return people


def barn_scenario(world: int, people: int = 0) -> str:
    """The batch scenario string of a BARN world: ``barn:<i>`` or ``barn:<i>:people=<n>``."""
    return f"barn:{_check_index(world)}" + (f":people={int(people)}" if people else "")


def parse_barn_scenario(text: str) -> tuple[int, int]:
    """(world, people) of a ``barn:<i>[:people=<n>]`` string; ValueError naming the problem."""
    parts = text.split(":")
    if parts[0] != "barn" or len(parts) not in (2, 3):
        raise ValueError(f"BARN scenario must be 'barn:<world>' or 'barn:<world>:people=<n>', got '{text}'")
    try:
        world = int(parts[1])
        people = int(parts[2].removeprefix("people=")) if len(parts) == 3 else 0
    except ValueError:
        raise ValueError(f"BARN scenario must be 'barn:<world>' or 'barn:<world>:people=<n>', got '{text}'") from None
    if len(parts) == 3 and not parts[2].startswith("people="):
        raise ValueError(f"BARN scenario option must be 'people=<n>', got '{parts[2]}' in '{text}'")
    if people < 0:
        raise ValueError(f"BARN people count must be >= 0, got {people} in '{text}'")
    return _check_index(world), people


def barn_variant(people: int) -> str:
    """The name results of a BARN variant carry: ``BARN``, or ``BARN+<n>p`` with people."""
    return "BARN" if people == 0 else f"BARN+{people}p"


def barn_episode(
    world: int, seed: int = 0, known_map: bool = False, replan_period: float = 1.0, people: int = 0
) -> Episode:
    """Episode for one BARN trial: challenge start and goal, 1 m success radius, 100 s limit,
    a Jackal with a 270 degree planar laser (720 beams, 0.1 m minimum range).

    Args:
        world: world index 0..299.
        seed: trial seed (sensor noise, and the people's draws).
        known_map: give the robot the world's map. The challenge does not: by default both
            costmaps learn the obstacles from the laser and the global path is replanned every
            ``replan_period`` seconds on what has been seen.
        replan_period: replanning period (s) when the map is not known.
        people: people walking across the route (:func:`barn_people`); 0 is the challenge.
    """
    index = _check_index(world)
    return Episode(
        name=f"barn_{index:03d}",
        world=barn_world(index),
        agents=barn_people(index, seed, people),
        start=START,
        goal=GOAL,
        seed=int(seed),
        robot=RobotParams(),
        lidar=LidarParams(fov=math.radians(270.0), beams=720, range_min=0.1, range_max=10.0, noise_std=0.01),
        costmap=CostmapParams(),
        # Without a map the global costmap keeps every return it was shown (no clearing).
        global_costmap=global_costmap_params(clearing=False, footprint_clearing_enabled=False),
        move_base=MoveBaseParams(executive="controller"),
        # BARN's figures (docs/simulator.md) were measured with the lockstep loop.
        timing=LoopTiming.ideal(),
        config=SimConfig(
            time_limit=TIME_LIMIT,
            goal_radius=SUCCESS_RADIUS,
            known_map=known_map,
            replan_period=None if known_map else replan_period,
        ),
        meta={"world": index, "optimal_time": optimal_time(index), "known_map": known_map, "people": int(people)},
    )
