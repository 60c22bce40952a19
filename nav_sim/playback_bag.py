"""A short window of a simulator run as a small ROS 1 bag for playback into a local planner.

The bag holds the streams a local planner is fed with, under the names the ROS bridge
(:mod:`nav_sim.ros_bridge`) publishes them, so a launch file that runs a planner on the bridge
runs it on the bag unchanged: ``/scan`` (LiDAR rate), ``/odom`` and ``/tf`` (odom -> base_link,
physics rate or every ``odom_every``-th step), the local costmap with raw costmap_2d values on
``/nav_sim_bridge/local_costmap`` (planner rate; the grid ``local_planner_harness`` reads in
compat builds), the global plan on ``/nav_sim_bridge/plan`` (latched; once at the window's
start and again whenever the simulator's executive replanned), and, latched at the window's
start, ``/tf_static`` (map -> odom, identity) and ``/map``. ``/clock`` is not stored:
``rosbag play --clock`` publishes it from the message times.

Every message inside ``[start, end]`` (simulated seconds) is written, stamped and timed at
``time_offset`` + simulated time; the messages are compressed in chunks (``bz2`` or ``lz4``,
both of which Debian's ``rosbag play`` reads). Needs the ``rosbags`` package, no ROS.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from nav_sim.bag_export import RecordingSimulation, _Msgs, typestore
from nav_sim.batch import BatchRunner, Job, job_label
from nav_sim.planners.protocol import LocalPlanner, PlannerInput, PlannerOutput
from nav_sim.planners.registry import make_planner
from nav_sim.simulation import RunResult

COMPRESSIONS = ("none", "bz2", "lz4")
"""Chunk compressions :func:`write_playback_bag` can write."""


class PlanRecordingSimulation(RecordingSimulation):
    """A :class:`RecordingSimulation` that also keeps every planner input and every global plan
    the planner was handed, with the simulated time of the first cycle that used it."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.plans: list[tuple[float, np.ndarray]] = []
        self.inputs: list[PlannerInput] = []

    def planner_input(self, costmap: Any) -> PlannerInput:
        """The planner's input; keeps it, and the plan when it changed since the last cycle."""
        if not self.plans or self.plans[-1][1] is not self.plan:
            self.plans.append((self.time, self.plan))
        inp = super().planner_input(costmap)
        self.inputs.append(inp)
        return inp


@dataclass
class PlaybackTopics:
    """Topic and frame names of a playback bag (defaults: the ROS bridge's)."""

    scan: str = "/scan"
    odom: str = "/odom"
    tf: str = "/tf"
    tf_static: str = "/tf_static"
    map: str = "/map"
    plan: str = "/nav_sim_bridge/plan"
    costmap: str = "/nav_sim_bridge/local_costmap"
    map_frame: str = "map"
    odom_frame: str = "odom"
    base_frame: str = "base_link"
    laser_frame: str = "laser"


def run_for_playback(job: Job) -> tuple[RunResult, PlanRecordingSimulation]:
    """Drive a job as :meth:`nav_sim.batch.BatchRunner.run` does, keeping scans, costmaps and plans.

    The run uses the lockstep loop's timing (``LoopTiming.ideal()``): the bags stand for the
    simulator bridge's streams, and the bridge publishes a costmap at every control period.
    """
    from nav_sim.loop_timing import LoopTiming

    runner = BatchRunner()
    episode = runner.episode(job)
    episode.timing = LoopTiming.ideal()
    sim = PlanRecordingSimulation(episode)
    result = sim.run(make_planner(job.planner, runner.planner_params(job)), planner_name=job_label(job))
    return result, sim


def replay(planner: LocalPlanner, inputs: list[PlannerInput]) -> list[PlannerOutput]:
    """Feed recorded cycles to a fresh planner, open loop, as a bag's playback does: ``reset``
    with the first cycle's plan, ``set_plan`` whenever the plan changes; its outputs in order."""
    if not inputs:
        return []
    planner.reset(inputs[0].plan, inputs[0].footprint)
    outputs, plan = [], inputs[0].plan
    for inp in inputs:
        if inp.plan is not plan:
            plan = inp.plan
            planner.set_plan(plan)
        outputs.append(planner.compute(inp))
    return outputs


def plan_at(sim: PlanRecordingSimulation, t: float) -> np.ndarray:
    """The plan the planner held at simulated time ``t``."""
    if not sim.plans:
        raise ValueError("the run recorded no plan")
    current = sim.plans[0][1]
    for since, plan in sim.plans:
        if since <= t + 1e-9:
            current = plan
    return current


def write_playback_bag(
    result: RunResult,
    sim: PlanRecordingSimulation,
    path: str | Path,
    start: float,
    end: float,
    topics: PlaybackTopics | None = None,
    odom_every: int = 1,
    compression: str = "bz2",
    time_offset: float = 1000.0,
) -> dict[str, int]:
    """Write the window ``[start, end]`` (simulated s) of a run as a playback bag (module doc).

    Args:
        result, sim: the run (:func:`run_for_playback`).
        path: bag file (replaced if it exists).
        start, end: the window; ``0 <= start < end``.
        topics: topic and frame names.
        odom_every: write odometry and tf at every so many physics steps (1: all).
        compression: one of :data:`COMPRESSIONS`.
        time_offset: ROS time of simulated time 0 (s).

    Returns:
        messages written per topic.

    Raises:
        ValueError: an empty or negative window, a window past the end of the run, ``odom_every``
            below 1, an unknown compression, or a run without a trace.
    """
    from rosbags.rosbag1 import Writer

    if not (0.0 <= start < end):
        raise ValueError(f"window [{start}, {end}] is empty or negative")
    if start >= result.time:
        raise ValueError(f"window starts at {start} s, after the run ended at {result.time:.2f} s")
    if odom_every < 1:
        raise ValueError(f"odom_every must be at least 1, got {odom_every}")
    if compression not in COMPRESSIONS:
        raise ValueError(f"compression must be one of {COMPRESSIONS}, got {compression!r}")
    trace = result.trace
    if trace is None:
        raise ValueError(f"run {result.scenario} {result.planner} seed {result.seed} has no trace to write")
    topics = topics or PlaybackTopics()
    store = typestore()
    m = _Msgs(store)
    types = store.types
    episode = sim.episode
    inside = lambda t: start - 1e-9 <= t <= end + 1e-9
    messages: list[tuple[float, str, str, Any]] = []
    ts0 = time_offset + start

    def add(t: float, topic: str, msgtype: str, msg: Any) -> None:
        messages.append((time_offset + t, topic, msgtype, msg))

    tf_type = "tf2_msgs/msg/TFMessage"
    static = [m.transform(ts0, topics.map_frame, topics.odom_frame, 0.0, 0.0, 0.0)]
    scan_frame = topics.base_frame
    if episode.lidar.mount_x != 0.0:
        static.append(m.transform(ts0, topics.base_frame, topics.laser_frame, episode.lidar.mount_x, 0.0, 0.0))
        scan_frame = topics.laser_frame
    add(start, topics.tf_static, tf_type, types[tf_type](transforms=static))
    world = episode.world
    add(start, topics.map, "nav_msgs/msg/OccupancyGrid", m.grid(
        ts0, topics.map_frame, np.where(world.occupied, 100, 0), world.resolution, world.origin_x, world.origin_y
    ))

    PoseStamped = types["geometry_msgs/msg/PoseStamped"]

    def add_plan(t: float, plan: np.ndarray) -> None:
        ts = time_offset + t
        poses = [PoseStamped(header=m.header(ts, topics.map_frame), pose=m.pose(*p[:3])) for p in plan]
        add(t, topics.plan, "nav_msgs/msg/Path", types["nav_msgs/msg/Path"](header=m.header(ts, topics.map_frame), poses=poses))

    add_plan(start, plan_at(sim, start))
    for since, plan in sim.plans:
        if start < since and inside(since):
            add_plan(since, plan)

    Odometry = types["nav_msgs/msg/Odometry"]
    PoseCov = types["geometry_msgs/msg/PoseWithCovariance"]
    TwistCov = types["geometry_msgs/msg/TwistWithCovariance"]
    cov = np.zeros(36)
    for k, (t, x, y, yaw, v, w) in enumerate(trace.states):
        if k % odom_every or not inside(t):
            continue
        ts = time_offset + t
        add(t, topics.odom, "nav_msgs/msg/Odometry", Odometry(
            header=m.header(ts, topics.odom_frame), child_frame_id=topics.base_frame,
            pose=PoseCov(pose=m.pose(x, y, yaw), covariance=cov), twist=TwistCov(twist=m.twist(v, w), covariance=cov),
        ))
        add(t, topics.tf, tf_type, types[tf_type](transforms=[m.transform(ts, topics.odom_frame, topics.base_frame, x, y, yaw)]))

    lidar = episode.lidar
    angles = sim.lidar.angles
    increment = float(angles[1] - angles[0]) if len(angles) > 1 else 0.0
    LaserScan = types["sensor_msgs/msg/LaserScan"]
    for t, ranges in sim.scans:
        if inside(t):
            add(t, topics.scan, "sensor_msgs/msg/LaserScan", LaserScan(
                header=m.header(time_offset + t, scan_frame), angle_min=float(angles[0]), angle_max=float(angles[-1]),
                angle_increment=increment, time_increment=0.0, scan_time=1.0 / lidar.rate,
                range_min=float(lidar.range_min), range_max=float(lidar.range_max),
                ranges=np.asarray(ranges, dtype=np.float32), intensities=np.zeros(0, dtype=np.float32),
            ))
    for t, cm in sim.costmaps:
        if inside(t):
            add(t, topics.costmap, "nav_msgs/msg/OccupancyGrid", m.grid(
                time_offset + t, topics.odom_frame, cm.costs.astype(np.uint8).view(np.int8), cm.resolution, cm.origin_x, cm.origin_y
            ))

    # Stable sort: at equal times the latched topics (added first) come first.
    messages.sort(key=lambda item: item[0])
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.exists():
        path.unlink()
    counts: dict[str, int] = {}
    latched = (topics.tf_static, topics.map, topics.plan)
    writer = Writer(path)
    if compression != "none":
        writer.set_compression(Writer.CompressionFormat[compression.upper()])
    with writer:
        connections: dict[str, Any] = {}
        for t, topic, msgtype, msg in messages:
            if topic not in connections:
                connections[topic] = writer.add_connection(
                    topic, msgtype, typestore=store, latching=1 if topic in latched else None
                )
            writer.write(connections[topic], round(t * 1e9), store.serialize_ros1(msg, msgtype))
            counts[topic] = counts.get(topic, 0) + 1
    return counts
