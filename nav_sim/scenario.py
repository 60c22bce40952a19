"""Scenarios as data files, and the builder that turns one into an episode per seed.

A scenario file (YAML or JSON) has: ``name``, ``description``, ``world`` (a world
description file, see :mod:`nav_sim.world_builder`, or a map_server YAML when
``world_format: map_server``), ``start`` and ``goal`` [x, y, yaw], ``swap_start_goal``
(odd seeds swap them), ``noise`` {start_xy, start_yaw, lidar}, optional ``robot``,
``lidar``, ``local_costmap`` (``costmap`` is the same), ``global_costmap``, ``move_base`` and
``sim`` overrides (field names of the parameter classes; the costmaps' defaults are a
standard move_base setup, see :class:`nav_sim.costmap.CostmapParams`),
``timing`` (:class:`nav_sim.loop_timing.LoopTiming`: when the costmaps are updated and
commands act; the default is the measured timing of move_base on the ROS bridge), and
``agents``: each with ``name``, ``radius``, then either ``waypoints`` + ``speed`` +
``start_time``, or ``place_on_plan`` (fraction of the global plan's length from the start),
or ``place_on_plan_near`` [x, y] (the point of the global plan nearest to (x, y): one spot of
the room that plans in either direction pass, whichever end the seed starts from), plus optional ``appear_time``, ``vanish_time``, ``loop`` and ``jitter`` {start_time
(+- s), speed (+- fraction), offset [+- dx, +- dy]}. An optional ``planner_params`` maps a
planner name to parameters that planner gets in this scenario (e.g. ``{hybrid:
{sac_goal_rule: first_free}}``); parameters given on the command line override them.
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass
from functools import cached_property, lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hlp_common.inflation import footprint_radii
from nav_sim.agents import DiscAgent
from nav_sim.collision import CollisionChecker
from nav_sim.costmap import CostmapParams, global_costmap_params
from nav_sim.global_planner import path_length
from nav_sim.grid import GridMap
from nav_sim.lidar import LidarParams
from nav_sim.loop_timing import LoopTiming
from nav_sim.map_io import MapFormatError, load_map_yaml
from nav_sim.move_base import MoveBaseParams
from nav_sim.robot import RobotParams
from nav_sim.simulation import Episode, ScenarioError, SimConfig, Simulation, pose_problem
from nav_sim.world_builder import WorldFormatError, build_world

#: The paper's scenarios, shipped with the package.
BUILT_IN = ("C1", "C2", "C3", "C4")

#: How often the start noise is drawn again when a draw puts the robot's footprint on an obstacle.
START_REDRAWS = 100


class ScenarioFormatError(ValueError):
    """A scenario file is missing, unreadable or has a malformed field (the message names it)."""


def _read_doc(path: Path) -> dict[str, Any]:
    if not path.is_file():
        raise ScenarioFormatError(f"{path}: file not found")
    text = path.read_text()
    try:
        doc = json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)
    except (json.JSONDecodeError, yaml.YAMLError) as exc:
        raise ScenarioFormatError(f"{path}: cannot parse ({exc})") from None
    if not isinstance(doc, dict):
        raise ScenarioFormatError(f"{path}: expected a mapping, got {type(doc).__name__}")
    return doc


def scenario_path(name_or_path: str | Path) -> Path:
    """File of a built-in scenario name (C1..C4, any case) or the given path."""
    name = str(name_or_path)
    if name.upper() in BUILT_IN:
        return Path(str(resources.files("nav_sim.scenarios").joinpath(f"{name.lower()}.yaml")))
    return Path(name)


def _pose(doc: dict[str, Any], key: str, path: Path) -> tuple[float, float, float]:
    value = doc.get(key)
    if value is None:
        raise ScenarioFormatError(f"{path}: missing field '{key}'")
    try:
        pose = tuple(float(v) for v in value)
    except (TypeError, ValueError):
        raise ScenarioFormatError(f"{path}: field '{key}' must be [x, y, yaw], got {value!r}") from None
    if len(pose) != 3 or not all(math.isfinite(v) for v in pose):
        raise ScenarioFormatError(f"{path}: field '{key}' must be three finite numbers [x, y, yaw], got {value!r}")
    return pose  # type: ignore[return-value]


def _override(cls: type, values: Any, path: Path, key: str, base: Any = None) -> Any:
    if values is None:
        return base if base is not None else cls()
    if not isinstance(values, dict):
        raise ScenarioFormatError(f"{path}: field '{key}' must be a mapping")
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(values) - names)
    if unknown:
        raise ScenarioFormatError(f"{path}: field '{key}' has unknown keys {unknown}; known: {sorted(names)}")
    kwargs = dict(values)
    if "footprint" in kwargs:
        kwargs["footprint"] = np.asarray(kwargs["footprint"], dtype=np.float64)
    try:
        return dataclasses.replace(base, **kwargs) if base is not None else cls(**kwargs)
    except (TypeError, ValueError) as exc:
        raise ScenarioFormatError(f"{path}: field '{key}': {exc}") from None


@lru_cache(maxsize=16)
def _load_world(path_str: str, fmt: str) -> GridMap:
    path = Path(path_str)
    if fmt == "map_server":
        return load_map_yaml(path)
    if not path.is_file():
        raise ScenarioFormatError(f"{path}: world file not found")
    try:
        doc = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ScenarioFormatError(f"{path}: cannot parse ({exc})") from None
    return build_world(doc, path)


@dataclass
class Scenario:
    """A loaded scenario; :meth:`episode` draws one run of it.

    Attributes:
        name: scenario name.
        description: one-line description.
        path: file it came from.
        world: the static map.
        start: nominal start pose.
        goal: nominal goal pose.
        swap_start_goal: odd seeds swap start and goal.
        noise: start_xy (m, std), start_yaw (rad, std), lidar (m, std).
        agents: agent specifications as in the file.
        robot: robot parameters.
        lidar: LiDAR parameters (noise_std replaced by noise.lidar).
        costmap: local costmap layers and parameters.
        global_costmap: global costmap layers and parameters.
        move_base: the executive and its options.
        sim: loop configuration.
        timing: the ROS loop's timing within the simulated loop.
        planner_params: planner name -> parameters for that planner in this scenario.
    """

    name: str
    description: str
    path: Path
    world: GridMap
    start: tuple[float, float, float]
    goal: tuple[float, float, float]
    swap_start_goal: bool
    noise: dict[str, float]
    agents: list[dict[str, Any]]
    robot: RobotParams
    lidar: LidarParams
    costmap: CostmapParams
    global_costmap: CostmapParams
    move_base: MoveBaseParams
    sim: SimConfig
    timing: LoopTiming = dataclasses.field(default_factory=LoopTiming)
    planner_params: dict[str, dict[str, Any]] = dataclasses.field(default_factory=dict)

    def episode(self, seed: int) -> Episode:
        """The run of this scenario for ``seed``: swapped ends, start noise, agent jitter."""
        rng = np.random.default_rng([int(seed), 0])
        swapped = bool(self.swap_start_goal and seed % 2 == 1)
        start, goal = (self.goal, self.start) if swapped else (self.start, self.goal)
        if swapped:
            start = (start[0], start[1], _facing(start, goal))
        start = self._noisy_start(start, rng, int(seed))
        lidar = dataclasses.replace(self.lidar, noise_std=float(self.noise.get("lidar", self.lidar.noise_std)))
        episode = Episode(
            name=self.name,
            world=self.world,
            agents=[],
            start=start,
            goal=goal,
            seed=int(seed),
            robot=self.robot,
            lidar=lidar,
            costmap=self.costmap,
            global_costmap=self.global_costmap,
            move_base=self.move_base,
            config=self.sim,
            timing=self.timing,
            meta={"swapped": swapped, "description": self.description},
        )
        plan: np.ndarray | None = None
        for i, spec in enumerate(self.agents):
            if ("place_on_plan" in spec or "place_on_plan_near" in spec) and plan is None:
                plan = Simulation(episode).plan
            episode.agents.append(self._agent(i, spec, rng, plan))
        return episode

    def _start_draw(self, start: tuple[float, float, float], rng: np.random.Generator) -> tuple[float, float, float]:
        """``start`` with one draw of the start noise."""
        sx = start[0] + rng.normal(0.0, self.noise.get("start_xy", 0.0))
        sy = start[1] + rng.normal(0.0, self.noise.get("start_xy", 0.0))
        syaw = start[2] + rng.normal(0.0, self.noise.get("start_yaw", 0.0))
        return (float(sx), float(sy), float(math.atan2(math.sin(syaw), math.cos(syaw))))

    @cached_property
    def _checker(self) -> CollisionChecker:
        return CollisionChecker(self.world, footprint_radii(self.robot.footprint)[1])

    def _start_problem(self, pose: tuple[float, float, float]) -> str | None:
        return pose_problem(self.world, self._checker, self.robot.footprint, pose)

    def _noisy_start(
        self, start: tuple[float, float, float], rng: np.random.Generator, seed: int
    ) -> tuple[float, float, float]:
        """The seed's start: ``start`` plus the start noise, redrawn until the robot can stand there.

        The first draw comes from the episode's generator ``rng``, as always, so a seed whose
        first draw is clear keeps its episode. A draw that puts the footprint on an obstacle
        (or off the map) is drawn again from a second generator of the seed, up to
        :data:`START_REDRAWS` times; ``rng`` is not touched by the redraws, so the agents' draws
        stay those of the seed.

        Raises:
            ScenarioError: no draw was clear (noise far larger than the free space around the start).
        """
        pose = self._start_draw(start, rng)
        if self._start_problem(pose) is None:
            return pose
        redraws = np.random.default_rng([seed, 1])
        for _ in range(START_REDRAWS):
            pose = self._start_draw(start, redraws)
            if self._start_problem(pose) is None:
                return pose
        raise ScenarioError(
            f"scenario {self.name}: no clear start within {START_REDRAWS} draws of the start noise around "
            f"({start[0]:.3f}, {start[1]:.3f}) for seed {seed}: {self._start_problem(pose)}"
        )

    def _agent(self, i: int, spec: dict[str, Any], rng: np.random.Generator, plan: np.ndarray | None) -> DiscAgent:
        where = f"{self.path}: agents[{i}]"
        jitter = spec.get("jitter", {}) or {}
        try:
            start_time = float(spec.get("start_time", 0.0)) + rng.uniform(-1, 1) * float(jitter.get("start_time", 0.0))
            speed = float(spec.get("speed", 0.0)) * (1.0 + rng.uniform(-1, 1) * float(jitter.get("speed", 0.0)))
            offset = np.asarray(jitter.get("offset", [0.0, 0.0]), dtype=np.float64) * rng.uniform(-1, 1, size=2)
            if "place_on_plan" in spec and "place_on_plan_near" in spec:
                raise ValueError("give either place_on_plan or place_on_plan_near, not both")
            if "place_on_plan" in spec:
                fraction = float(spec["place_on_plan"])
                if not 0.0 <= fraction <= 1.0:
                    raise ValueError("place_on_plan must lie in [0, 1]")
                waypoints = point_along(plan[:, :2], fraction * path_length(plan))[None, :]
            elif "place_on_plan_near" in spec:
                near = np.asarray(spec["place_on_plan_near"], dtype=np.float64)
                if near.shape != (2,) or not np.all(np.isfinite(near)):
                    raise ValueError(f"place_on_plan_near must be a finite [x, y], got {spec['place_on_plan_near']!r}")
                waypoints = nearest_on_polyline(plan[:, :2], near)[None, :]
            else:
                waypoints = np.asarray(spec["waypoints"], dtype=np.float64).reshape(-1, 2)
            return DiscAgent(
                name=str(spec.get("name", f"agent{i}")),
                radius=float(spec["radius"]),
                waypoints=waypoints + offset,
                speed=max(speed, 0.0),
                start_time=start_time,
                appear_time=float(spec.get("appear_time", 0.0)),
                vanish_time=float(spec.get("vanish_time", math.inf)),
                loop=bool(spec.get("loop", False)),
            )
        except KeyError as exc:
            raise ScenarioFormatError(f"{where}: missing field {exc}") from None
        except (TypeError, ValueError) as exc:
            raise ScenarioFormatError(f"{where}: {exc}") from None


def _facing(start: tuple[float, float, float], goal: tuple[float, float, float]) -> float:
    """Keep the file's yaw for a swapped start, turned around (the robot leaves the way it came)."""
    return math.atan2(math.sin(start[2] + math.pi), math.cos(start[2] + math.pi))


def point_along(points: np.ndarray, distance: float) -> np.ndarray:
    """The point at arc length ``distance`` along a polyline."""
    seg = np.hypot(*np.diff(points, axis=0).T)
    cumulative = np.concatenate([[0.0], np.cumsum(seg)])
    return np.array([np.interp(distance, cumulative, points[:, 0]), np.interp(distance, cumulative, points[:, 1])])


def nearest_on_polyline(points: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The point of a polyline (K >= 1, 2) nearest to ``target`` (2,)."""
    if len(points) == 1:
        return points[0].astype(np.float64).copy()
    a, b = points[:-1], points[1:]
    ab = b - a
    length2 = np.einsum("ij,ij->i", ab, ab)
    along = np.clip(np.einsum("ij,ij->i", target - a, ab) / np.where(length2 > 0, length2, 1.0), 0.0, 1.0)
    foot = a + along[:, None] * ab
    return foot[int(np.argmin(np.hypot(*(foot - target).T)))].copy()


def load_scenario(name_or_path: str | Path) -> Scenario:
    """Load a scenario by built-in name (C1..C4) or file path."""
    path = scenario_path(name_or_path)
    doc = _read_doc(path)
    world_name = doc.get("world")
    if not isinstance(world_name, str):
        raise ScenarioFormatError(f"{path}: missing field 'world' (a world or map file next to the scenario)")
    world_path = Path(world_name) if Path(world_name).is_absolute() else path.parent / world_name
    fmt = str(doc.get("world_format", "world"))
    if fmt not in ("world", "map_server"):
        raise ScenarioFormatError(f"{path}: field 'world_format' must be 'world' or 'map_server', got {fmt!r}")
    try:
        world = _load_world(str(world_path.resolve()), fmt)
    except (WorldFormatError, MapFormatError) as exc:
        raise ScenarioFormatError(str(exc)) from None
    agents = doc.get("agents", []) or []
    if not isinstance(agents, list) or not all(isinstance(a, dict) for a in agents):
        raise ScenarioFormatError(f"{path}: field 'agents' must be a list of mappings")
    noise = doc.get("noise", {}) or {}
    if not isinstance(noise, dict):
        raise ScenarioFormatError(f"{path}: field 'noise' must be a mapping")
    unknown_noise = sorted(set(noise) - {"start_xy", "start_yaw", "lidar"})
    if unknown_noise:
        raise ScenarioFormatError(f"{path}: field 'noise' has unknown keys {unknown_noise}")
    scenario = Scenario(
        name=str(doc.get("name", path.stem)),
        description=str(doc.get("description", "")),
        path=path,
        world=world,
        start=_pose(doc, "start", path),
        goal=_pose(doc, "goal", path),
        swap_start_goal=bool(doc.get("swap_start_goal", False)),
        noise={k: float(v) for k, v in noise.items()},
        agents=agents,
        robot=_override(RobotParams, doc.get("robot"), path, "robot"),
        lidar=_override(LidarParams, doc.get("lidar"), path, "lidar"),
        costmap=_override(CostmapParams, _local_costmap_doc(doc, path), path, "local_costmap"),
        global_costmap=_override(CostmapParams, doc.get("global_costmap"), path, "global_costmap", global_costmap_params()),
        move_base=_override(MoveBaseParams, doc.get("move_base"), path, "move_base"),
        sim=_override(SimConfig, doc.get("sim"), path, "sim"),
        timing=_override(LoopTiming, doc.get("timing"), path, "timing"),
        planner_params=_planner_params(doc.get("planner_params"), path),
    )
    validate_scenario(scenario)
    return scenario


def _local_costmap_doc(doc: dict[str, Any], path: Path) -> Any:
    if "costmap" in doc and "local_costmap" in doc:
        raise ScenarioFormatError(f"{path}: give the local costmap as 'local_costmap' or 'costmap', not both")
    return doc.get("local_costmap", doc.get("costmap"))


def _planner_params(value: Any, path: Path) -> dict[str, dict[str, Any]]:
    if value is None:
        return {}
    if not isinstance(value, dict) or not all(isinstance(v, dict) for v in value.values()):
        raise ScenarioFormatError(f"{path}: field 'planner_params' must map planner names to mappings of parameters")
    return {str(name): {str(k): v for k, v in params.items()} for name, params in value.items()}


def validate_scenario(scenario: Scenario) -> None:
    """Check that start and goal are free and connected; raises ScenarioError naming the field."""
    for key in ("start", "goal"):
        pose = getattr(scenario, key)
        episode = Episode(scenario.name, scenario.world, [], pose, pose, robot=scenario.robot)
        try:
            Simulation(episode)
        except ScenarioError as exc:
            raise ScenarioError(f"{scenario.path}: field '{key}': {exc}") from None
    Simulation(Episode(scenario.name, scenario.world, [], scenario.start, scenario.goal, robot=scenario.robot))
