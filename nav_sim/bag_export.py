"""Write a simulator run as a ROS 1 bag, with the topics a move_base robot records.

The bag holds what ``nav_sim.bag_metrics`` reads, under its default topic names
(:data:`nav_sim.bag_metrics.DEFAULT_TOPICS`): ``/odom`` and ``/tf`` (odom -> base_link) at the
physics rate, ``/scan`` at the LiDAR rate, ``/cmd_vel``, the mode (std_msgs/String) and the local
costmap (raw costmap_2d values, as the bridge publishes them) at the planner rate, and once at
the start the map, the global plan and the goal (frame ``map``; map -> odom is the identity on
``/tf_static``, with base_link -> laser when the LiDAR is mounted off the robot origin). The
outcome (as the bridge's ``~outcome``) is written when the run ends.

The run is driven again from its job: runs are deterministic per seed, so the bag holds exactly
the run :class:`nav_sim.batch.BatchRunner` gives for the same job. Stamps are simulated time
plus ``time_offset`` seconds. Needs the ``rosbags`` package; no ROS installation.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hlp_common.costmap import Costmap
from nav_sim.batch import BatchRunner, Job, job_label
from nav_sim.planners.protocol import PlannerInput
from nav_sim.planners.registry import make_planner
from nav_sim.simulation import RunResult, Simulation

TF_MESSAGE_DEFINITION = "geometry_msgs/TransformStamped[] transforms\n"


def typestore() -> Any:
    """The ROS 1 Noetic type store of rosbags, with tf2_msgs/TFMessage registered."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS1_NOETIC)
    if "tf2_msgs/msg/TFMessage" not in store.types:
        store.register(get_types_from_msg(TF_MESSAGE_DEFINITION, "tf2_msgs/msg/TFMessage"))
    return store


class RecordingSimulation(Simulation):
    """A :class:`Simulation` that also keeps every scan (time, pose, ranges) and every costmap
    handed to the planner, for writing bags."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.scans: list[tuple[float, np.ndarray]] = []
        self.costmaps: list[tuple[float, Costmap]] = []

    def take_scan(self) -> np.ndarray:
        """Scan, and keep a copy."""
        scan = super().take_scan()
        self.scans.append((self.time, np.array(scan, dtype=np.float64)))
        return scan

    def planner_input(self, costmap: Costmap) -> PlannerInput:
        """The planner's input; keeps its costmap."""
        self.costmaps.append((self.time, costmap))
        return super().planner_input(costmap)


@dataclass
class BagTopics:
    """Topic names a bag is written with (the defaults are those nav_sim.bag_metrics reads).

    Attributes:
        odom, cmd_vel, scan, tf, tf_static, plan, mode, costmap, map, goal, outcome: topics.
        map_frame, odom_frame, base_frame, laser_frame: frames (the laser frame only when the
            LiDAR is mounted off the robot origin; otherwise scans are in the base frame).
    """

    odom: str = "/odom"
    cmd_vel: str = "/cmd_vel"
    scan: str = "/scan"
    tf: str = "/tf"
    tf_static: str = "/tf_static"
    plan: str = "/move_base/NavfnROS/plan"
    mode: str = "/move_base/HybridPlannerROS/mode"
    costmap: str = "/move_base/local_costmap/costmap"
    map: str = "/map"
    goal: str = "/move_base_simple/goal"
    outcome: str = "/nav_sim_bridge/outcome"
    map_frame: str = "map"
    odom_frame: str = "odom"
    base_frame: str = "base_link"
    laser_frame: str = "laser"


class _Msgs:
    def __init__(self, store: Any) -> None:
        self.store = store
        t = store.types
        self.Time = t["builtin_interfaces/msg/Time"]
        self.Header = t["std_msgs/msg/Header"]
        self.Point = t["geometry_msgs/msg/Point"]
        self.Quaternion = t["geometry_msgs/msg/Quaternion"]
        self.Pose = t["geometry_msgs/msg/Pose"]
        self.Vector3 = t["geometry_msgs/msg/Vector3"]
        self.Twist = t["geometry_msgs/msg/Twist"]
        self.seq = 0

    def stamp(self, t: float) -> Any:
        ns = round(t * 1e9)
        return self.Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)

    def header(self, t: float, frame: str) -> Any:
        self.seq += 1
        return self.Header(seq=self.seq, stamp=self.stamp(t), frame_id=frame)

    def pose(self, x: float, y: float, yaw: float) -> Any:
        return self.Pose(
            position=self.Point(x=float(x), y=float(y), z=0.0),
            orientation=self.Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2)),
        )

    def twist(self, v: float, w: float) -> Any:
        return self.Twist(linear=self.Vector3(x=float(v), y=0.0, z=0.0), angular=self.Vector3(x=0.0, y=0.0, z=float(w)))

    def transform(self, t: float, parent: str, child: str, x: float, y: float, yaw: float) -> Any:
        T = self.store.types
        return T["geometry_msgs/msg/TransformStamped"](
            header=self.header(t, parent),
            child_frame_id=child,
            transform=T["geometry_msgs/msg/Transform"](
                translation=self.Vector3(x=float(x), y=float(y), z=0.0),
                rotation=self.Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2)),
            ),
        )

    def grid(self, t: float, frame: str, data: np.ndarray, resolution: float, ox: float, oy: float) -> Any:
        T = self.store.types
        h, w = data.shape
        info = T["nav_msgs/msg/MapMetaData"](
            map_load_time=self.stamp(t), resolution=float(resolution), width=int(w), height=int(h),
            origin=self.pose(ox, oy, 0.0),
        )
        return T["nav_msgs/msg/OccupancyGrid"](
            header=self.header(t, frame), info=info, data=np.ascontiguousarray(data.reshape(-1)).astype(np.int8)
        )


def run_recorded(job: Job) -> tuple[RunResult, RecordingSimulation]:
    """Drive a job like :meth:`BatchRunner.run`, keeping its scans and costmaps."""
    episode = BatchRunner().episode(job)
    sim = RecordingSimulation(episode)
    result = sim.run(make_planner(job.planner, job.planner_params), planner_name=job_label(job))
    return result, sim


def write_run_bag(
    result: RunResult,
    sim: RecordingSimulation,
    path: str | Path,
    topics: BagTopics | None = None,
    time_offset: float = 1000.0,
    keep: Callable[[str, float], bool] | None = None,
) -> Path:
    """Write one recorded run as a ROS 1 bag (see the module doc); returns the bag's path.

    Args:
        result, sim: the run (:func:`run_recorded`).
        path: bag file to write (replaced if it exists).
        topics: topic and frame names.
        time_offset: stamp of simulated time 0 (s).
        keep: ``keep(topic, t)`` says whether the message on ``topic`` at simulated time ``t``
            is written (default: all), e.g. to make a bag that lacks a topic or has a gap.
    """
    from rosbags.rosbag1 import Writer

    topics = topics or BagTopics()
    store = typestore()
    m = _Msgs(store)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.exists():
        path.unlink()
    trace = result.trace
    if trace is None:
        raise ValueError(f"run {result.scenario} {result.planner} seed {result.seed} has no trace to write")
    episode = sim.episode
    messages: list[tuple[float, str, str, Any]] = []

    t0 = time_offset

    def add(t: float, topic: str, msgtype: str, msg: Any) -> None:
        if keep is None or keep(topic, t - t0):
            messages.append((t, topic, msgtype, msg))

    mount = episode.lidar.mount_x
    static = [m.transform(t0, topics.map_frame, topics.odom_frame, 0.0, 0.0, 0.0)]
    scan_frame = topics.base_frame
    if mount != 0.0:
        static.append(m.transform(t0, topics.base_frame, topics.laser_frame, mount, 0.0, 0.0))
        scan_frame = topics.laser_frame
    tf_type = "tf2_msgs/msg/TFMessage"
    add(t0, topics.tf_static, tf_type, store.types[tf_type](transforms=static))
    world = episode.world
    add(t0, topics.map, "nav_msgs/msg/OccupancyGrid", m.grid(
        t0, topics.map_frame, np.where(world.occupied, 100, 0), world.resolution, world.origin_x, world.origin_y
    ))
    PoseStamped = store.types["geometry_msgs/msg/PoseStamped"]
    plan_poses = [PoseStamped(header=m.header(t0, topics.map_frame), pose=m.pose(*p[:3])) for p in trace.plan]
    add(t0, topics.plan, "nav_msgs/msg/Path", store.types["nav_msgs/msg/Path"](
        header=m.header(t0, topics.map_frame), poses=plan_poses
    ))
    add(t0, topics.goal, "geometry_msgs/msg/PoseStamped", PoseStamped(
        header=m.header(t0, topics.map_frame), pose=m.pose(*episode.goal)
    ))
    Odometry = store.types["nav_msgs/msg/Odometry"]
    PoseCov = store.types["geometry_msgs/msg/PoseWithCovariance"]
    TwistCov = store.types["geometry_msgs/msg/TwistWithCovariance"]
    cov = np.zeros(36)
    for t, x, y, yaw, v, w in trace.states:
        ts = t0 + t
        add(ts, topics.odom, "nav_msgs/msg/Odometry", Odometry(
            header=m.header(ts, topics.odom_frame), child_frame_id=topics.base_frame,
            pose=PoseCov(pose=m.pose(x, y, yaw), covariance=cov), twist=TwistCov(twist=m.twist(v, w), covariance=cov),
        ))
        add(ts, topics.tf, tf_type, store.types[tf_type](
            transforms=[m.transform(ts, topics.odom_frame, topics.base_frame, x, y, yaw)]
        ))
    lidar = episode.lidar
    angles = sim.lidar.angles
    increment = float(angles[1] - angles[0]) if len(angles) > 1 else 0.0
    LaserScan = store.types["sensor_msgs/msg/LaserScan"]
    for t, ranges in sim.scans:
        ts = t0 + t
        add(ts, topics.scan, "sensor_msgs/msg/LaserScan", LaserScan(
            header=m.header(ts, scan_frame), angle_min=float(angles[0]), angle_max=float(angles[-1]),
            angle_increment=increment, time_increment=0.0, scan_time=1.0 / lidar.rate,
            range_min=float(lidar.range_min), range_max=float(lidar.range_max),
            ranges=np.asarray(ranges, dtype=np.float32), intensities=np.zeros(0, dtype=np.float32),
        ))
    String = store.types["std_msgs/msg/String"]
    for k, (t, *_rest) in enumerate(trace.cycles):
        ts = t0 + t
        add(ts, topics.cmd_vel, "geometry_msgs/msg/Twist", m.twist(trace.cycles[k, 6], trace.cycles[k, 7]))
        add(ts, topics.mode, "std_msgs/msg/String", String(data=trace.modes[k]))
    for t, cm in sim.costmaps:
        ts = t0 + t
        add(ts, topics.costmap, "nav_msgs/msg/OccupancyGrid", m.grid(
            ts, topics.odom_frame, cm.costs.astype(np.uint8).view(np.int8), cm.resolution, cm.origin_x, cm.origin_y
        ))
    text = result.outcome if not result.collision else f"collision at t={result.collision['t']:.2f} s"
    add(t0 + result.time, topics.outcome, "std_msgs/msg/String", String(data=text))
    messages.sort(key=lambda item: item[0])
    with Writer(path) as writer:
        connections: dict[str, Any] = {}
        for t, topic, msgtype, msg in messages:
            if topic not in connections:
                latching = 1 if topic in (topics.tf_static, topics.map, topics.plan, topics.outcome) else None
                connections[topic] = writer.add_connection(topic, msgtype, typestore=store, latching=latching)
            writer.write(connections[topic], round(t * 1e9), store.serialize_ros1(msg, msgtype))
    return path


def record_job_bag(job: Job, path: str | Path, topics: BagTopics | None = None) -> tuple[RunResult, Path]:
    """Run a job and write its bag; returns the run's result (as the batch runner gives it) and the bag."""
    result, sim = run_recorded(job)
    return result, write_run_bag(result, sim, path, topics)
