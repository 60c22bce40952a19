"""Metrics and figures from a ROS 1 bag of a move_base robot, without ROS.

``python -m nav_sim.bag_metrics RUN.bag [RUN.bag ...] --out DIR`` reads bags with the
``rosbags`` library and computes the simulator's metrics (:mod:`nav_sim.metrics`) and figures
(:mod:`nav_sim.plots`) from them, for the simulator's bags (``nav_sim.bag_export``, or a
recording of the ROS bridge) and for a real robot's. Topic names are configurable
(``--topic NAME=/topic``); the defaults are :data:`DEFAULT_TOPICS`.

What each metric comes from:

* the run starts at the first plan message (else the first odometry message) and ends at the
  outcome message when the bag has one (``success``, ``collision ...``, ``timeout``), at the
  time the simulator bridge's result message reports when the bag also has that (the outcome
  message, unstamped, carries its receipt time, which a recorder whose clock lagged makes a
  physics step late); without an outcome message,
  at the first odometry sample within ``goal_radius`` of the goal (success), or the first
  sample where the footprint touches an obstacle (collision), else at the last odometry sample
  (timeout: the goal was not reached);
* time, distance (the odometry path), speed; smoothness from the odometry velocity at the
  ``/cmd_vel`` instants (the planner cycles);
* min clearance: smallest distance between the footprint and the obstacles, capped at 2 m: the
  occupied cells of the map topic (when the bag has one) at every odometry pose, and at each
  scan's instant the pose then and the scan's returns (ranges through a 7-beam median, so the
  minimum over many scans is not the tail of the range noise) that are not the map's walls
  (farther than 0.05 m from an occupied map cell), plus the earlier returns that lie inside the scan's blind
  zone (nearer than ``range_min`` to the sensor, where it cannot see them); 0 at the end of a
  run whose outcome is a collision. A moving obstacle is so compared only with poses it was seen
  from, at the scan rate (the simulator checks every physics step: near a minimum the two agree
  closely);
* mode shares from the mode topic (a ``mode`` field, as hybrid_local_planner/HybridMode, or a
  std_msgs/String); the front-obstacle distance of Fig. 4 from the scans; with a map, the scan
  returns off it (people, unexpected obstacles) are Fig. 3's grey tracks.

Bad input gives an error (:class:`BagError`) or a warning that names the topic and the time: a
missing topic that a metric needs, odometry in another frame than ``odom_frame``, a scan frame
with no transform from the base frame, a plan, goal or map in a frame with no transform to the
odometry frame, odometry stamps that go backwards, and gaps in the odometry longer than
``max_odom_gap`` (a warning; an error with ``--strict``).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy.ndimage import median_filter

from hlp_common.costs import LETHAL_OBSTACLE
from hlp_common.inflation import footprint_radii
from nav_sim.collision import CollisionChecker
from nav_sim.grid import GridMap
from nav_sim.lidar import front_distance
from nav_sim.metrics import aggregate, run_metrics
from nav_sim.robot import RobotParams, transform_footprint
from nav_sim.simulation import RunResult, RunTrace

#: Default topic names: what ``nav_sim.bag_export`` writes and a move_base robot records.
DEFAULT_TOPICS = {
    "odom": "/odom",
    "cmd_vel": "/cmd_vel",
    "scan": "/scan",
    "tf": "/tf",
    "tf_static": "/tf_static",
    "plan": "/move_base/NavfnROS/plan",
    "mode": "/move_base/HybridPlannerROS/mode",
    "costmap": "/move_base/local_costmap/costmap",
    "map": "/map",
    "goal": "/move_base_simple/goal",
    "outcome": "/nav_sim_bridge/outcome",
    "result": "/nav_sim_bridge/result",
}


class BagError(ValueError):
    """A bag cannot be analysed (the message names the topic, and the time where it applies)."""


@dataclass
class BagOptions:
    """How a bag is read.

    Attributes:
        topics: topic names (keys of :data:`DEFAULT_TOPICS`).
        odom_frame: frame the odometry must be in (poses, clearance and plots are in it).
        base_frame: the robot's frame (odometry child frame; scans are transformed from it).
        goal: goal (x, y) in the odometry frame; default: the goal topic, else the plan's end.
        goal_radius: success distance (m) when the bag has no outcome topic.
        max_odom_gap: odometry gaps longer than this (s) are reported.
        strict: gaps are errors instead of warnings.
        footprint: robot footprint (N, 2) in the base frame; default the simulator's Jackal.
        clearance_cap: clearances above this (m) are reported as this value.
    """

    topics: dict[str, str] = field(default_factory=lambda: dict(DEFAULT_TOPICS))
    odom_frame: str = "odom"
    base_frame: str = "base_link"
    goal: tuple[float, float] | None = None
    goal_radius: float = 0.3
    max_odom_gap: float = 0.2
    strict: bool = False
    footprint: np.ndarray | None = None
    clearance_cap: float = 2.0


@dataclass
class _Stamped:
    t: float
    msg: Any


def _stamp(msg: Any, bag_time_ns: int) -> float:
    header = getattr(msg, "header", None)
    if header is not None:
        s = header.stamp
        value = s.sec + s.nanosec * 1e-9
        if value > 0:
            return value
    return bag_time_ns * 1e-9


def _yaw(q: Any) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def read_bag(path: str | Path, options: BagOptions) -> dict[str, list[_Stamped]]:
    """Messages of the topics in ``options.topics`` (key -> time-ordered stamped messages)."""
    from rosbags.highlevel import AnyReader

    from nav_sim.bag_export import typestore

    path = Path(path)
    if not path.is_file():
        raise BagError(f"{path}: no such bag file")
    wanted = {topic: key for key, topic in options.topics.items()}
    out: dict[str, list[_Stamped]] = {key: [] for key in options.topics}
    try:
        with AnyReader([path], default_typestore=typestore()) as reader:
            connections = [c for c in reader.connections if c.topic in wanted]
            present = sorted({c.topic for c in reader.connections})
            for conn, bag_time, raw in reader.messages(connections=connections):
                msg = reader.deserialize(raw, conn.msgtype)
                out[wanted[conn.topic]].append(_Stamped(_stamp(msg, bag_time), msg))
    except BagError:
        raise
    except Exception as exc:  # noqa: BLE001 - any reader problem is a bad bag
        raise BagError(f"{path}: cannot read the bag ({type(exc).__name__}: {exc})") from None
    for items in out.values():
        items.sort(key=lambda s: s.t)
    out["_present"] = present  # type: ignore[assignment]
    return out


def _reported_end(items: list[_Stamped]) -> float | None:
    """The end (scenario time, s) in the first bridge result message (JSON with a finite "time"), or None."""
    for item in items:
        try:
            end = float(json.loads(str(getattr(item.msg, "data", "")))["time"])
        except (ValueError, KeyError, TypeError):
            continue
        if math.isfinite(end) and end >= 0:
            return end
    return None


class _Transforms:
    """Transforms between frames from /tf_static and /tf: direct edges, either direction."""

    def __init__(self, data: dict[str, list[_Stamped]]) -> None:
        self.edges: dict[tuple[str, str], list[tuple[float, tuple[float, float, float]]]] = {}
        for key in ("tf_static", "tf"):
            for item in data.get(key, []):
                for tr in item.msg.transforms:
                    p = tr.transform.translation
                    edge = (tr.header.frame_id.lstrip("/"), tr.child_frame_id.lstrip("/"))
                    self.edges.setdefault(edge, []).append((item.t, (p.x, p.y, _yaw(tr.transform.rotation))))

    def lookup(self, parent: str, child: str) -> tuple[float, float, float] | None:
        """The first transform parent -> child (pose of child in parent), or None."""
        parent, child = parent.lstrip("/"), child.lstrip("/")
        if parent == child:
            return (0.0, 0.0, 0.0)
        if (parent, child) in self.edges:
            return self.edges[(parent, child)][0][1]
        if (child, parent) in self.edges:
            x, y, yaw = self.edges[(child, parent)][0][1]
            c, s = math.cos(yaw), math.sin(yaw)
            return (-(c * x + s * y), s * x - c * y, -yaw)
        return None

    def moves(self, parent: str, child: str, tolerance: float = 0.01) -> bool:
        """True when the parent -> child transform changes by more than ``tolerance`` (m or rad)."""
        series = self.edges.get((parent, child)) or self.edges.get((child, parent)) or []
        if len(series) < 2:
            return False
        values = np.array([v for _, v in series])
        return bool(np.any(np.ptp(values, axis=0) > tolerance))


def _apply(tf: tuple[float, float, float], xy: np.ndarray) -> np.ndarray:
    x, y, yaw = tf
    c, s = math.cos(yaw), math.sin(yaw)
    return np.column_stack([x + c * xy[:, 0] - s * xy[:, 1], y + s * xy[:, 0] + c * xy[:, 1]])


@dataclass
class BagRun:
    """A bag turned into a run: the result (with a trace, so metrics and plots apply), the world
    for the plots, and the warnings met."""

    result: RunResult
    world: GridMap
    warnings: list[str]


def _to_odom(
    frame: str, what: str, t: float, transforms: _Transforms, options: BagOptions, warnings: list[str]
) -> tuple[float, float, float]:
    tf = transforms.lookup(options.odom_frame, frame)
    if tf is None:
        raise BagError(
            f"{what}: frame '{frame}' at t={t:.3f} s has no transform to the odometry frame '{options.odom_frame}' "
            "in /tf_static or /tf"
        )
    if transforms.moves(options.odom_frame, frame):
        warnings.append(f"{what}: the transform {options.odom_frame} -> {frame} moves during the bag; the first one is used")
    return tf


def _grid_from_occupancy(msg: Any, occupied_threshold: int = 65) -> tuple[np.ndarray, float, float, float]:
    info = msg.info
    data = np.asarray(msg.data, dtype=np.int8).reshape(info.height, info.width)
    return data, float(info.resolution), float(info.origin.position.x), float(info.origin.position.y)


def analyse(data: dict[str, list[_Stamped]], options: BagOptions, name: str = "bag", planner: str = "bag") -> BagRun:
    """Turn read messages into a :class:`BagRun` (see the module doc for the definitions)."""
    warnings: list[str] = []
    topics = options.topics
    present = data.get("_present", [])
    odom = data.get("odom", [])
    if not odom:
        raise BagError(
            f"{name}: no messages on {topics['odom']} (odometry, needed for every metric); topics in the bag: "
            + (", ".join(present) or "none")
        )
    for item in odom:
        frame = item.msg.header.frame_id.lstrip("/")
        if frame != options.odom_frame.lstrip("/"):
            raise BagError(
                f"{topics['odom']}: frame '{frame}' at t={item.t:.3f} s, expected '{options.odom_frame}' (--odom-frame)"
            )
    child = odom[0].msg.child_frame_id.lstrip("/")
    if child and child != options.base_frame.lstrip("/"):
        warnings.append(f"{topics['odom']}: child frame '{child}', expected '{options.base_frame}' (--base-frame)")
    transforms = _Transforms(data)

    # Start time, plan and goal.
    plan_items = data.get("plan", [])
    start = plan_items[0].t if plan_items else odom[0].t
    if not plan_items:
        warnings.append(f"{topics['plan']}: no plan in the bag; the run starts at the first odometry message")
    plan = np.zeros((0, 3))
    if plan_items and plan_items[0].msg.poses:
        msg = plan_items[0].msg
        tf = _to_odom(msg.header.frame_id, topics["plan"], plan_items[0].t - start, transforms, options, warnings)
        raw = np.array([[p.pose.position.x, p.pose.position.y, _yaw(p.pose.orientation)] for p in msg.poses])
        plan = np.column_stack([_apply(tf, raw[:, :2]), raw[:, 2] + tf[2]])
    goal = options.goal
    if goal is None and data.get("goal"):
        g = data["goal"][0]
        tf = _to_odom(g.msg.header.frame_id, topics["goal"], g.t - start, transforms, options, warnings)
        goal = tuple(_apply(tf, np.array([[g.msg.pose.position.x, g.msg.pose.position.y]]))[0])
    if goal is None and len(plan):
        goal = (float(plan[-1, 0]), float(plan[-1, 1]))
    if goal is None:
        warnings.append(f"{topics['goal']}: no goal and no plan in the bag; success cannot be judged (pass --goal X,Y)")

    # Odometry states.
    rows = []
    for item in odom:
        p, tw = item.msg.pose.pose, item.msg.twist.twist
        rows.append((item.t - start, p.position.x, p.position.y, _yaw(p.orientation), tw.linear.x, tw.angular.z))
    states = np.array(rows, dtype=np.float64)
    states = states[states[:, 0] >= -1e-9]
    if len(states) == 0:
        raise BagError(f"{topics['odom']}: no odometry at or after the start (t={start:.3f} s)")
    dt = np.diff(states[:, 0])
    if np.any(dt <= 0):
        k = int(np.argmax(dt <= 0))
        raise BagError(f"{topics['odom']}: stamps do not increase at t={states[k + 1, 0]:.3f} s after the start")
    for k in np.flatnonzero(dt > options.max_odom_gap):
        text = (
            f"{topics['odom']}: gap of {dt[k]:.3f} s from t={states[k, 0]:.3f} s to t={states[k + 1, 0]:.3f} s "
            f"after the start (longer than {options.max_odom_gap:g} s): distance and clearance are bridged across it"
        )
        if options.strict:
            raise BagError(text)
        warnings.append(text)

    # Obstacles: the map and the scans.
    footprint = np.asarray(options.footprint if options.footprint is not None else RobotParams().footprint, dtype=np.float64)
    _, circumscribed = footprint_radii(footprint)
    world = None
    checker = None
    if data.get("map"):
        m = data["map"][0]
        grid, res, ox, oy = _grid_from_occupancy(m.msg)
        tf = _to_odom(m.msg.header.frame_id, topics["map"], m.t - start, transforms, options, warnings)
        if abs(tf[2]) > 1e-9:
            raise BagError(f"{topics['map']}: the map frame is rotated against '{options.odom_frame}'; not supported")
        world = GridMap.from_occupied(grid >= 65, res, ox + tf[0], oy + tf[1])
        checker = CollisionChecker(world, circumscribed)
    scans = _scan_points(data.get("scan", []), start, transforms, options, states, world)
    if not scans and checker is None:
        warnings.append(f"{topics['scan']}, {topics['map']}: neither scans nor a map in the bag; clearance and collisions are unknown")

    # Outcome and end.
    outcome, end = None, None
    end_tolerance = 1e-9  # how far a sample may lie past `end` and still belong to the run
    if data.get("outcome"):
        o = data["outcome"][0]
        text = str(getattr(o.msg, "data", ""))
        outcome = "collision" if text.startswith("collision") else text.split()[0] if text else "timeout"
        end = o.t - start
        reported = _reported_end(data.get("result", []))
        if reported is not None:
            # The report is rounded to 0.1 ms: the samples of the end instant are kept within that.
            end, end_tolerance = reported, 1e-4
    clear = _clearances(states, footprint, checker, scans, options.clearance_cap)
    if end is None:
        reached = np.flatnonzero(np.hypot(states[:, 1] - goal[0], states[:, 2] - goal[1]) <= options.goal_radius) if goal else []
        touched = np.flatnonzero(clear <= 0.0)
        candidates = []
        if len(reached):
            candidates.append((reached[0], "success"))
        if len(touched):
            candidates.append((touched[0], "collision"))
        if candidates:
            k, outcome = min(candidates)
            end = float(states[k, 0])
        else:
            outcome, end = "timeout", float(states[-1, 0])
        warnings.append(
            f"{topics['outcome']}: no outcome message; outcome '{outcome}' at t={end:.3f} s inferred from the odometry "
            + ("and the obstacles" if (scans or checker) else "only")
        )
    keep = states[:, 0] <= end + end_tolerance
    states, clear = states[keep], clear[keep]
    if outcome != "collision" and len(clear) and clear.min() <= 0.0:
        k = int(np.argmax(clear <= 0.0))
        warnings.append(f"footprint touches an obstacle at t={states[k, 0]:.3f} s although the outcome is '{outcome}'")
    collision = None
    if outcome == "collision":
        # The footprint touched something at the end, whether or not the sensors saw it.
        k = int(np.argmax(clear <= 0.0)) if np.any(clear <= 0.0) else len(states) - 1
        clear[k] = 0.0
        collision = {"t": float(states[k, 0]), "x": float(states[k, 1]), "y": float(states[k, 2]), "yaw": float(states[k, 3]),
                     "contact_x": float(states[k, 1]), "contact_y": float(states[k, 2]), "kind": "obstacle"}

    # Planner cycles (the /cmd_vel instants), their modes, the front distance.
    cmd = []
    repeated: list[float] = []
    for c in data.get("cmd_vel", []):
        if -1e-9 <= c.t - start < end - end_tolerance:
            if cmd and c.t <= cmd[-1].t + 1e-9:
                repeated.append(c.t - start)  # an unstamped message recorded at the previous one's time
                continue
            cmd.append(c)
    if repeated:
        warnings.append(
            f"{topics['cmd_vel']}: {len(repeated)} commands recorded at the same time as the one before (first at "
            f"t={repeated[0]:.3f} s; the recorder's clock lagged): each counts once, for smoothness and mode shares"
        )
    if not data.get("cmd_vel"):
        warnings.append(f"{topics['cmd_vel']}: no velocity commands; smoothness and mode shares are unknown")
    cycles = []
    for c in cmd:
        t = c.t - start
        k = max(0, int(np.searchsorted(states[:, 0], t + 1e-9, side="right")) - 1)
        s = states[k]
        cycles.append((t, s[1], s[2], s[3], s[4], s[5], c.msg.linear.x, c.msg.angular.z))
    cycles_arr = np.array(cycles, dtype=np.float64).reshape(-1, 8)
    modes: list[str] = []
    mode_items = data.get("mode", [])
    if mode_items and len(cycles_arr):
        mt = np.array([m.t - start for m in mode_items])
        names = [str(getattr(m.msg, "mode", None) or getattr(m.msg, "data", "")) for m in mode_items]
        for t in cycles_arr[:, 0]:
            k = int(np.searchsorted(mt, t + 1e-6, side="right")) - 1
            modes.append(names[k] if k >= 0 else "unknown")
    elif not mode_items:
        warnings.append(f"{topics['mode']}: no mode messages; mode shares are unknown")
    front = np.array([(t, f) for t, f in scans.fronts if t <= end + end_tolerance], dtype=np.float64).reshape(-1, 2)
    # With a map, the returns off it (people, unexpected obstacles) are drawn as the grey tracks.
    seen = [np.zeros((0, 4))]
    if checker is not None and scans:
        for j, (t, pts) in enumerate(zip(scans.times, scans.off_map, strict=True)):
            if t <= end + end_tolerance and len(pts):
                seen.append(np.column_stack([np.full(len(pts), t), np.full(len(pts), float(j)), pts]))
    trace = RunTrace(
        states=states, cycles=cycles_arr, modes=modes, compute_ms=np.full(len(cycles_arr), math.nan),
        infos=[{} for _ in cycles], front=front, agents=np.vstack(seen), plan=plan,
    )
    result = RunResult(
        scenario=name, planner=planner, seed=0, outcome=outcome, time=float(end), collision=collision,
        min_clearance=float(clear.min()) if len(clear) else math.nan, trace=trace,
        meta={"bag_start": start, "goal": list(goal) if goal else None},
    )
    if world is None:
        world = _world_from_costmaps(data.get("costmap", []), states, transforms, options, warnings)
    return BagRun(result, world, warnings)


@dataclass
class _Scans:
    times: np.ndarray
    points: list[np.ndarray]
    fronts: list[tuple[float, float]]
    off_map: list[np.ndarray]

    def __bool__(self) -> bool:
        return len(self.times) > 0


#: Beams of the median filter applied to the ranges before they count for the clearance.
SCAN_MEDIAN_BEAMS = 7

#: Largest change (m) the median may make to a range; a larger one is geometry, not noise.
SCAN_MEDIAN_MAX_SHIFT = 0.05

#: Returns this close (m) to an occupied map cell are that cell seen by the LiDAR (with its noise):
#: the map, exact, stands for them in the clearance.
MAP_RETURN_TOLERANCE = 0.05


def _scan_points(
    scans: list[_Stamped], start: float, transforms: _Transforms, options: BagOptions, odom_states: np.ndarray,
    world: GridMap | None,
) -> _Scans:
    """Per scan: the obstacle points known then (odom frame) and the front distance."""
    near_map = None
    if world is not None:
        from scipy.ndimage import distance_transform_edt

        near_map = distance_transform_edt(~world.occupied) * world.resolution <= MAP_RETURN_TOLERANCE + world.resolution / 2
    times, points, fronts, off_map = [], [], [], []
    memory = np.zeros((0, 2))
    offset_cache: dict[str, tuple[float, float, float]] = {}
    for item in scans:
        msg = item.msg
        t = item.t - start
        if t < -1e-9:
            continue
        frame = msg.header.frame_id.lstrip("/")
        if frame not in offset_cache:
            tf = transforms.lookup(options.base_frame, frame)
            if tf is None:
                raise BagError(
                    f"{options.topics['scan']}: frame '{frame}' at t={t:.3f} s has no transform from the base frame "
                    f"'{options.base_frame}' in /tf_static or /tf"
                )
            offset_cache[frame] = tf
        mount = offset_cache[frame]
        ranges = np.asarray(msg.ranges, dtype=np.float64)
        angles = msg.angle_min + msg.angle_increment * np.arange(len(ranges))
        base_angles = angles + mount[2]
        fronts.append((t, front_distance(ranges, base_angles)))
        k = max(0, int(np.searchsorted(odom_states[:, 0], t + 1e-9, side="right")) - 1)
        pose = odom_states[k, 1:4]
        sensor = _apply((pose[0], pose[1], pose[2]), np.array([[mount[0], mount[1]]]))[0]
        valid = np.isfinite(ranges) & (ranges >= msg.range_min) & (ranges <= msg.range_max)
        # A 7-beam median takes the range noise out of the minimum over many scans; where it moves
        # a range by more than noise (corners, edges, next to beams without a return) the beam's
        # own range stays.
        median = median_filter(np.where(valid, ranges, np.inf), size=SCAN_MEDIAN_BEAMS, mode="wrap")
        with np.errstate(invalid="ignore"):  # inf - inf where neither has a return
            smooth = np.where(np.abs(median - ranges) <= SCAN_MEDIAN_MAX_SHIFT, median, ranges)
        r, a = smooth[valid], pose[2] + base_angles[valid]
        new = np.column_stack([sensor[0] + r * np.cos(a), sensor[1] + r * np.sin(a)])
        if near_map is not None and len(new):
            mx, my, inside = world.world_to_map(new[:, 0], new[:, 1])
            on_map = ~inside  # the map's border stops the beams as a wall would
            on_map[inside] = near_map[my[inside], mx[inside]]
            new = new[~on_map]
        # Returns the new scan cannot see (inside its minimum range) stay known.
        if len(memory):
            memory = memory[np.hypot(memory[:, 0] - sensor[0], memory[:, 1] - sensor[1]) < msg.range_min]
        known = np.vstack([new, memory])
        off_map.append(new)
        times.append(t)
        points.append(known)
        memory = known
    return _Scans(np.array(times), points, fronts, off_map)


def _clearances(
    states: np.ndarray, footprint: np.ndarray, checker: CollisionChecker | None, scans: _Scans, cap: float
) -> np.ndarray:
    """Per odometry state: the footprint's distance to the obstacles known then (capped).

    The map is checked at every state; the scan returns only at the state of the scan's own
    instant, so a moving obstacle is never compared with a pose it was not seen from.
    """
    out = np.full(len(states), cap)
    if checker is None and not scans:
        out[:] = math.nan
        return out
    empty = np.zeros((0, 2))
    if checker is not None:
        for k, (_t, x, y, yaw, _v, _w) in enumerate(states):
            contact = checker.nearest(transform_footprint(footprint, x, y, yaw), x, y, empty, np.zeros(0), cap)
            if contact is not None:
                out[k] = min(cap, contact.distance)
    if scans:
        index = np.searchsorted(states[:, 0], scans.times + 1e-9, side="right") - 1
        for k, pts in zip(index, scans.points, strict=True):
            if k < 0:
                continue
            _t, x, y, yaw, _v, _w = states[k]
            distance = _points_only(transform_footprint(footprint, x, y, yaw), x, y, pts, cap, footprint)
            if distance is not None:
                out[k] = min(out[k], distance)
    return out


def _points_only(polygon: np.ndarray, x: float, y: float, pts: np.ndarray, cap: float, footprint: np.ndarray) -> float | None:
    from nav_sim.collision import polygon_disc_distances

    if not len(pts):
        return None
    _, circumscribed = footprint_radii(footprint)
    near = np.hypot(pts[:, 0] - x, pts[:, 1] - y) - circumscribed <= cap
    if not near.any():
        return None
    return float(np.min(polygon_disc_distances(polygon, pts[near], np.zeros(int(near.sum())))))


def _world_from_costmaps(
    costmaps: list[_Stamped], states: np.ndarray, transforms: _Transforms, options: BagOptions, warnings: list[str]
) -> GridMap:
    """A background for the plots without a map: every cell any local costmap held as lethal."""
    res = 0.05
    points = [states[:, 1:3]]
    lethal_points = []
    for item in costmaps:
        grid, res, ox, oy = _grid_from_occupancy(item.msg)
        raw = grid.view(np.uint8)
        my, mx = np.nonzero((raw == LETHAL_OBSTACLE) | (grid == 100))
        if len(mx):
            xy = np.column_stack([ox + (mx + 0.5) * res, oy + (my + 0.5) * res])
            tf = transforms.lookup(options.odom_frame, item.msg.header.frame_id) or (0.0, 0.0, 0.0)
            lethal_points.append(_apply(tf, xy))
    if lethal_points:
        points.extend(lethal_points)
    xy = np.vstack(points)
    x0, y0 = xy.min(axis=0) - 1.0
    x1, y1 = xy.max(axis=0) + 1.0
    w, h = math.ceil((x1 - x0) / res), math.ceil((y1 - y0) / res)
    occupied = np.zeros((h, w), dtype=bool)
    for pts in lethal_points:
        mx = np.clip(((pts[:, 0] - x0) / res).astype(int), 0, w - 1)
        my = np.clip(((pts[:, 1] - y0) / res).astype(int), 0, h - 1)
        occupied[my, mx] = True
    if not costmaps:
        warnings.append(f"{options.topics['map']}, {options.topics['costmap']}: no map and no costmap; the plots show no obstacles")
    return GridMap.from_occupied(occupied, res, x0, y0)


def analyse_bag(path: str | Path, options: BagOptions | None = None, name: str | None = None, planner: str = "bag") -> BagRun:
    """Read and analyse one bag."""
    options = options or BagOptions()
    return analyse(read_bag(path, options), options, name or Path(path).stem, planner)


def _parse_xy(text: str) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise SystemExit(f"error: --goal needs X,Y, got '{text}'") from None
    return x, y


def build_parser() -> argparse.ArgumentParser:
    """Argument parser of ``python -m nav_sim.bag_metrics``."""
    p = argparse.ArgumentParser(prog="python -m nav_sim.bag_metrics", description="metrics and figures from ROS 1 bags, without ROS")
    p.add_argument("bags", nargs="+", help="bag files (each is one run)")
    p.add_argument("--out", required=True, help="output folder (summary.md/.csv/.json, runs.csv, figures)")
    p.add_argument("--scenario", default="bag", help="scenario label of the runs (default 'bag')")
    p.add_argument("--planner", default="bag", help="planner label of the runs (default 'bag')")
    p.add_argument(
        "--topic", action="append", default=[], metavar="NAME=/topic",
        help="topic name for one of: " + ", ".join(f"{k} ({v})" for k, v in DEFAULT_TOPICS.items()),
    )
    p.add_argument("--odom-frame", default="odom", help="frame of the odometry (default odom)")
    p.add_argument("--base-frame", default="base_link", help="robot frame (default base_link)")
    p.add_argument("--goal", default=None, help="goal X,Y in the odometry frame (default: goal topic, else the plan's end)")
    p.add_argument("--goal-radius", type=float, default=0.3, help="success radius (m) without an outcome topic")
    p.add_argument("--max-odom-gap", type=float, default=0.2, help="report odometry gaps longer than this (s)")
    p.add_argument("--strict", action="store_true", help="odometry gaps are errors")
    p.add_argument("--footprint", default=None, help="footprint [[x, y], ...] in the base frame (default the Jackal's)")
    p.add_argument("--no-plots", action="store_true")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point: analyse the bags, print the table and the warnings, write the files."""
    from nav_sim.plots import plot_scenario_figures
    from nav_sim.report import markdown_table, write_summary

    args = build_parser().parse_args(argv)
    topics = dict(DEFAULT_TOPICS)
    for item in args.topic:
        key, _, value = item.partition("=")
        if key not in DEFAULT_TOPICS or not value:
            raise SystemExit(f"error: --topic needs NAME=/topic with NAME one of {', '.join(DEFAULT_TOPICS)}, got '{item}'")
        topics[key] = value
    footprint = None
    if args.footprint:
        try:
            footprint = np.asarray(json.loads(args.footprint), dtype=np.float64).reshape(-1, 2)
        except (ValueError, json.JSONDecodeError):
            raise SystemExit(f"error: --footprint needs [[x, y], ...], got '{args.footprint}'") from None
    options = BagOptions(
        topics=topics, odom_frame=args.odom_frame, base_frame=args.base_frame,
        goal=_parse_xy(args.goal) if args.goal else None, goal_radius=args.goal_radius,
        max_odom_gap=args.max_odom_gap, strict=args.strict, footprint=footprint,
    )
    runs = []
    for k, bag in enumerate(args.bags):
        try:
            run = analyse_bag(bag, options, name=args.scenario, planner=args.planner)
        except BagError as exc:
            print(f"error: {bag}: {exc}", file=sys.stderr)
            return 2
        run.result.seed = k
        for w in run.warnings:
            print(f"warning: {bag}: {w}", file=sys.stderr)
        runs.append(run)
    out = Path(args.out)
    rows = [run_metrics(r.result) for r in runs]
    for row, bag in zip(rows, args.bags, strict=True):
        row["bag"] = str(bag)
    aggregates = aggregate(rows)
    write_summary(aggregates, rows, out, {"bags": [str(b) for b in args.bags], "warnings": {str(b): r.warnings for b, r in zip(args.bags, runs, strict=True)}})
    if not args.no_plots:
        plot_scenario_figures(runs[0].world, [r.result for r in runs], out, args.scenario)
    print(markdown_table(aggregates))
    print(f"results written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
