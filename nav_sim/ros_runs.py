"""One scenario run through ROS: the simulator bridge plus local_planner_harness or move_base.

Each run gets its own roscore on a free port, the bridge (``scripts/nav_sim_bridge``, the
scenario clock held until the goal), and either

* ``harness``: ``local_planner_harness`` with the plugin, fed the bridge's local costmap and
  plan (``~start`` starts the clock once the harness is up), or
* ``move_base``: ``launch/nav_sim_move_base.launch`` (the real move_base, navfn and costmap_2d
  must be installed), whose goal starts the clock;

and, for ``sac`` and ``hybrid`` (``HybridPlannerROS`` in that mode), the SACPlanner service
(``scripts/sac_service_node``, the model of the in-process side, one inference thread), with the
hybrid's parameters as in-process (the core's defaults with the simulator's ``sac_timeout``);

then waits for the bridge's latched ``~result`` (outcome, time, distance), or move_base's
abort, and stops every process it started (by their process groups). Needs a sourced ROS
environment in which the package is found (``rospack find hybrid_local_planner``).
"""

from __future__ import annotations

import itertools
import json
import math
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from nav_sim.planners.dwa_adapter import JACKAL_DIFF_DRIVE_PARAMS
from nav_sim.robot import JACKAL_FOOTPRINT

REPO = Path(__file__).resolve().parents[1]
ROS_PATHS = ("harness", "move_base")

#: nav_sim planner name -> the move_base plugin that runs the same planner.
PLUGINS = {"dwa": "hybrid_local_planner/DWAPlannerROS", "sac": "hybrid_local_planner/HybridPlannerROS",
           "hybrid": "hybrid_local_planner/HybridPlannerROS"}

#: Plugins that ask the SACPlanner service; their hybrid parameters go under ``~<name>/hybrid/``.
LEARNED_PLUGINS = ("hybrid_local_planner/HybridPlannerROS", "hybrid_local_planner/SACPlannerROS")

#: Where the plugins ask SAC (HybridPlanner.cfg's default ``sac_service``).
SAC_SERVICE = "/sac_planner_service/sac_command"


class RosRunError(RuntimeError):
    """A ROS run could not be set up or did not finish (the message says which process and why)."""


@dataclass
class RosRunConfig:
    """How the ROS runs are made.

    Attributes:
        path: "harness" or "move_base".
        plugin: base_local_planner plugin (pluginlib name).
        planner: the nav_sim planner the plugin stands for; with a learned plugin (``LEARNED_PLUGINS``)
            "sac" or "hybrid" is the hybrid's mode.
        real_time_factor: the bridge's real_time_factor (simulated seconds per wall second).
        controller_frequency: control rate (Hz), the paper's 5.
        log_dir: where each run's process logs go (a temporary folder when None).
        startup_timeout: wall seconds roscore and the loop may take to come up (a loaded machine
            needs more than an idle one).
    """

    path: str = "harness"
    plugin: str = PLUGINS["dwa"]
    planner: str = "dwa"
    real_time_factor: float = 2.0
    controller_frequency: float = 5.0
    log_dir: Path | None = None
    startup_timeout: float = 120.0

    def __post_init__(self) -> None:

        """Check the fields; raise ValueError naming a bad one."""
        if self.path not in ROS_PATHS:
            raise ValueError(f"RosRunConfig.path must be one of {ROS_PATHS}, got {self.path!r}")
        if not (math.isfinite(self.real_time_factor) and self.real_time_factor > 0):
            raise ValueError(f"RosRunConfig.real_time_factor must be > 0, got {self.real_time_factor!r}")
        if self.learned and self.planner not in ("sac", "hybrid"):
            raise ValueError(f"RosRunConfig.planner must be 'sac' or 'hybrid' with the plugin {self.plugin}, "
                             f"got {self.planner!r}")

    @property
    def learned(self) -> bool:
        """Whether the plugin asks the SACPlanner service (and takes hybrid parameters)."""
        return self.plugin in LEARNED_PLUGINS


def free_port() -> int:
    """A TCP port on the loopback interface that was free a moment ago (for a run's own master)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _start(cmd: list[str], log: Path, env: dict[str, str]) -> subprocess.Popen:
    fh = open(log, "w")  # noqa: SIM115 - closed with the process
    return subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                            start_new_session=True)


def stop_process_group(proc: subprocess.Popen | None, interrupt_wait: float = 10.0) -> None:
    """SIGINT (waiting up to ``interrupt_wait`` s), then SIGTERM, then SIGKILL to a process group started
    with ``start_new_session``; then SIGKILL to what the group left behind."""
    if proc is None:
        return
    for sig, wait in ((signal.SIGINT, interrupt_wait), (signal.SIGTERM, 5.0), (signal.SIGKILL, 5.0)):
        if proc.poll() is not None:
            break
        try:
            os.killpg(proc.pid, sig)
            proc.wait(wait)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            pass
    try:
        os.killpg(proc.pid, signal.SIGKILL)  # what the group left behind
    except (ProcessLookupError, PermissionError):
        pass


def master_up(uri: str) -> bool:
    """Whether a ROS master answers at ``uri``."""
    import rosgraph

    try:
        rosgraph.Master("/nav_sim_ros_run", master_uri=uri).getPid()
        return True
    except Exception:  # noqa: BLE001 - not up yet
        return False


def plugin_parameters(config: RosRunConfig, planner_params: dict[str, Any]) -> tuple[dict[str, Any], str]:
    """(the plugin's parameters, as loaded under ``~<plugin name>/``; the SAC model path or "").

    DWA parameters over :data:`JACKAL_DIFF_DRIVE_PARAMS`, as in-process; for a learned plugin the
    hybrid's parameters (the core's defaults, the simulator's ``sac_timeout``, the given ones, the
    mode) under ``hybrid/``, and ``model`` taken out for the service. ``sim_period`` is DWA's.
    """
    if not config.learned:
        return {**JACKAL_DIFF_DRIVE_PARAMS, **planner_params}, ""
    from nav_sim.planners.hybrid_adapter import SIMULATOR_HYBRID_DEFAULTS, load_hybrid_core, split_parameters

    core = load_hybrid_core()
    defaults = dict(core.default_parameters())
    hybrid, dwa, adapter = split_parameters(dict(planner_params), set(defaults))
    if "mode" in hybrid:
        raise ValueError("the hybrid's mode is given by the planner name ('sac' or 'hybrid'), not by a parameter")
    if "sim_period" in adapter:
        dwa["sim_period"] = adapter["sim_period"]
    hybrid = {**defaults, **SIMULATOR_HYBRID_DEFAULTS, **hybrid, "mode": config.planner, "sac_service": SAC_SERVICE}
    model = str(Path(adapter["model"]).resolve()) if adapter.get("model") else ""
    return {**JACKAL_DIFF_DRIVE_PARAMS, **dwa, "hybrid": hybrid}, model


def _harness_params(plugin: str, frequency: float, plugin_params: dict[str, Any]) -> dict[str, Any]:
    name = plugin.split("/")[-1]
    return {
        "base_local_planner": plugin,
        "controller_frequency": frequency,
        "plan_topic": "/nav_sim_bridge/plan",
        "local_costmap": {
            "global_frame": "odom",
            "robot_base_frame": "base_link",
            "footprint": [[float(x), float(y)] for x, y in JACKAL_FOOTPRINT],
            "footprint_padding": 0.01,
            "costmap_topic": "/nav_sim_bridge/local_costmap",
            "rolling_window": True,
        },
        name: plugin_params,
    }


def run_ros(scenario: str, seed: int, config: RosRunConfig, planner_params: dict[str, Any] | None = None,
            time_limit: float | None = None) -> dict[str, Any]:
    """One run of ``scenario`` / ``seed`` through ROS; returns outcome, time, distance (and details).

    Raises:
        RosRunError: a process did not start or died, or the run did not end in time.
    """
    from nav_sim.scenario import load_scenario

    sc = load_scenario(scenario)
    params, model = plugin_parameters(config, planner_params or {})
    limit = float(time_limit if time_limit is not None else sc.sim.time_limit)
    port = free_port()
    uri = f"http://127.0.0.1:{port}"
    logs = Path(config.log_dir or tempfile.mkdtemp(prefix="nav_sim_ros_"))
    logs = logs / f"{config.path}_{Path(scenario).stem}_s{seed}"
    logs.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, ROS_MASTER_URI=uri, ROS_IP="127.0.0.1", ROS_HOME=str(logs / "ros_home"))
    env["PYTHONPATH"] = os.pathsep.join([str(REPO), env.get("PYTHONPATH", "")])
    procs: list[subprocess.Popen] = []
    try:
        procs.append(_start(["roscore", "-p", str(port)], logs / "roscore.log", env))
        deadline = time.monotonic() + config.startup_timeout
        while not master_up(uri):
            if time.monotonic() > deadline or procs[0].poll() is not None:
                raise RosRunError(f"roscore did not come up (see {logs / 'roscore.log'})")
            time.sleep(0.2)
        import rosgraph

        master = rosgraph.masterapi.Master("/nav_sim_ros_run", master_uri=uri)
        master.setParam("/use_sim_time", True)
        bridge = [sys.executable, str(REPO / "scripts" / "nav_sim_bridge"), "__name:=nav_sim_bridge",
                  f"_scenario:={scenario}", f"_seed:={seed}", f"_real_time_factor:={config.real_time_factor}",
                  f"_time_limit:={limit}", f"_publish_costmap:={'true' if config.path == 'harness' else 'false'}"]
        procs.append(_start(bridge, logs / "bridge.log", env))
        if config.learned:
            procs.append(_start([sys.executable, str(REPO / "scripts" / "sac_service_node"), "__name:=sac_planner_service",
                                 f"_model_path:={model}", "_torch_threads:=1"], logs / "sac_service.log", env))
        if config.path == "harness":
            for key, value in _flatten("/harness", _harness_params(config.plugin, config.controller_frequency, params)):
                master.setParam(key, value)
            procs.append(_start([_harness_executable(env), "__name:=harness"], logs / "harness.log", env))
        else:
            params_file = logs / "planner_params.yaml"
            params_file.write_text(yaml.safe_dump(params))
            procs.append(_start(["roslaunch", "--skip-log-check", str(REPO / "launch" / "nav_sim_move_base.launch"),
                                 f"base_local_planner:={config.plugin}", f"planner_params:={params_file}",
                                 f"controller_frequency:={config.controller_frequency}"], logs / "move_base.log", env))
        return _drive(config, uri, procs, logs, limit)
    finally:
        for proc in reversed(procs):
            stop_process_group(proc)


def _harness_executable(env: dict[str, str]) -> str:
    """The first local_planner_harness of the sourced workspaces (rosrun asks when it finds several)."""
    found = subprocess.run(["catkin_find", "--first-only", "--libexec", "hybrid_local_planner", "local_planner_harness"],
                           capture_output=True, text=True, env=env, check=False).stdout.split()
    if not found:
        raise RosRunError("local_planner_harness not found: build the package and source its workspace")
    return found[0]


def _flatten(prefix: str, value: Any) -> list[tuple[str, Any]]:
    if isinstance(value, dict):
        out: list[tuple[str, Any]] = []
        for k, v in value.items():
            out += _flatten(f"{prefix}/{k}", v)
        return out
    return [(prefix, value)]


def _drive(config: RosRunConfig, uri: str, procs: list[subprocess.Popen], logs: Path, limit: float) -> dict[str, Any]:
    """Start the clock (goal or ~start), wait for the result; runs in a child process of its own for rospy."""
    cmd = [sys.executable, "-m", "nav_sim.ros_runs", "--drive", config.path, "--limit", str(limit),
           "--rtf", str(config.real_time_factor), "--trajectory", str(logs / "odom.csv")]
    if config.learned:
        node = "/harness" if config.path == "harness" else "/move_base"
        cmd += ["--mode-topic", f"{node}/{config.plugin.split('/')[-1]}/mode", "--sac-service", SAC_SERVICE]
    env = dict(os.environ, ROS_MASTER_URI=uri, ROS_IP="127.0.0.1")
    env["PYTHONPATH"] = os.pathsep.join([str(REPO), env.get("PYTHONPATH", "")])
    wall_limit = limit / config.real_time_factor * 3 + 120
    driver = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, text=True,
                              start_new_session=True)
    try:
        out, _ = driver.communicate(timeout=wall_limit)
    except subprocess.TimeoutExpired:
        raise RosRunError(f"the run did not end within {wall_limit:.0f} s of wall time (logs in {logs})") from None
    finally:
        stop_process_group(driver)
    (logs / "driver.log").write_text(out)
    lines = [ln for ln in out.splitlines() if ln.startswith("RESULT ")]
    if not lines:
        dead = [p.args[0] if isinstance(p.args, list) else p.args for p in procs if p.poll() is not None]
        raise RosRunError(f"no result (exited: {dead}; logs in {logs}): {out[-400:]}")
    result = json.loads(lines[-1][len("RESULT "):])
    result["logs"] = str(logs)
    return result


def _driver_main(argv: list[str]) -> int:
    """Child process: wait for the loop, start the scenario clock, wait for the outcome."""
    import argparse

    import rospy
    from nav_msgs.msg import Odometry
    from std_msgs.msg import Empty, Float64, String

    p = argparse.ArgumentParser()
    p.add_argument("--drive", choices=ROS_PATHS, required=True)
    p.add_argument("--limit", type=float, required=True)
    p.add_argument("--rtf", type=float, required=True)
    p.add_argument("--mode-topic", default="", help="the hybrid plugin's ~mode topic (sac and hybrid)")
    p.add_argument("--sac-service", default="", help="the SACPlanner service to wait for before the start")
    p.add_argument("--trajectory", default="", help="CSV to write the run's /odom poses to (t on the scenario clock, x, y)")
    a = p.parse_args(argv)
    rospy.init_node("nav_sim_ros_run", anonymous=True, disable_signals=True)
    lock = threading.Lock()
    got: dict[str, Any] = {"result": None, "offset": None, "odom": [], "modes": []}

    def on_result(m: String) -> None:
        with lock:
            got["result"] = json.loads(m.data)

    def on_offset(m: Float64) -> None:
        with lock:
            got["offset"] = m.data

    def on_odom(m: Odometry) -> None:
        with lock:
            got["odom"].append((m.header.stamp.to_sec(), m.pose.pose.position.x, m.pose.pose.position.y))

    rospy.Subscriber("/nav_sim_bridge/result", String, on_result, queue_size=1)
    rospy.Subscriber("/nav_sim_bridge/start_offset", Float64, on_offset, queue_size=1)
    rospy.Subscriber("/odom", Odometry, on_odom, queue_size=1000)
    if a.mode_topic:
        from hybrid_local_planner.msg import HybridMode

        def on_mode(m: Any) -> None:
            with lock:
                got["modes"].append((m.header.stamp.to_sec(), m.mode, m.sac_status, m.fallback, m.sac_latency))

        rospy.Subscriber(a.mode_topic, HybridMode, on_mode, queue_size=100)
    if a.sac_service:
        try:
            rospy.wait_for_service(a.sac_service, timeout=120.0)
        except rospy.ROSException:
            print("RESULT " + json.dumps({"outcome": "error", "detail": f"no SAC service {a.sac_service}"}), flush=True)
            return 1
    wall0 = time.monotonic()
    client = None
    if a.drive == "harness":
        start_pub = rospy.Publisher("/nav_sim_bridge/start", Empty, queue_size=1, latch=True)
        states: list[str] = []
        rospy.Subscriber("/harness/state", String, lambda m: states.append(m.data), queue_size=10)
        deadline = time.monotonic() + 120
        # The harness is ready once its loop runs with the plugin loaded and the plan subscribed
        # (its first ~state); started earlier, the first commands would come late by however long
        # the harness still takes to load (about 0.6 s with DWA), which no ROS loop in use has.
        while not (states and _node_subscribed("/nav_sim_bridge/local_costmap", "/harness")
                   and _node_subscribed("/nav_sim_bridge/plan", "/harness")):
            if time.monotonic() > deadline:
                print("RESULT " + json.dumps({"outcome": "error", "detail": "the harness did not come up"}), flush=True)
                return 1
            time.sleep(0.1)
        time.sleep(0.5)  # the latched plan reaches the harness
        start_pub.publish(Empty())
    else:
        import actionlib
        from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

        client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        if not client.wait_for_server(rospy.Duration(0)) and not _wait_server(client, 120.0):
            print("RESULT " + json.dumps({"outcome": "error", "detail": "no move_base action server"}), flush=True)
            return 1
        goal = _bridge_goal()
        g = MoveBaseGoal()
        g.target_pose.header.frame_id = "map"
        g.target_pose.header.stamp = rospy.Time.now()
        g.target_pose.pose.position.x, g.target_pose.pose.position.y = goal[0], goal[1]
        g.target_pose.pose.orientation.z = math.sin(goal[2] / 2.0)
        g.target_pose.pose.orientation.w = math.cos(goal[2] / 2.0)
        client.send_goal(g)
    from actionlib_msgs.msg import GoalStatus

    wall_limit = a.limit / a.rtf * 3 + 90
    while time.monotonic() - wall0 < wall_limit:
        time.sleep(0.05)
        with lock:
            result, offset = got["result"], got["offset"]
        if result is not None:
            with lock:
                result.update(mode_summary(got["modes"], offset))
                _write_trajectory(a.trajectory, got["odom"], offset)
            print("RESULT " + json.dumps(result), flush=True)
            return 0
        if client is not None and offset is not None and client.get_state() == GoalStatus.ABORTED:
            time.sleep(0.3)
            with lock:
                pts = [(t - offset, x, y) for t, x, y in got["odom"] if t >= offset]
                modes = mode_summary(got["modes"], offset)
                _write_trajectory(a.trajectory, got["odom"], offset)
            length = sum(math.hypot(b[1] - q[1], b[2] - q[2]) for q, b in itertools.pairwise(pts))
            now = rospy.get_time() - offset
            print("RESULT " + json.dumps({"outcome": "aborted", "time": round(now, 4), "distance": round(length, 4), **modes}),
                  flush=True)
            return 0
    print("RESULT " + json.dumps({"outcome": "error", "detail": "no outcome in time"}), flush=True)
    return 1


def _write_trajectory(path: str, odom: list[tuple[float, float, float]], offset: float | None) -> None:
    """The run's odometry (from the scenario clock's start) as ``t,x,y`` lines, for cycle-level comparisons."""
    if not path:
        return
    start = offset or 0.0
    lines = ["t,x,y"] + [f"{t - start:.3f},{x:.5f},{y:.5f}" for t, x, y in odom if t >= start]
    Path(path).write_text("\n".join(lines) + "\n")


def mode_summary(modes: list[tuple[float, str, str, bool, float]], offset: float | None) -> dict[str, Any]:
    """What the hybrid plugin's ``~mode`` messages (stamp, mode, sac_status, fallback, sac_latency) of the
    run (from the scenario clock's start at ``offset``) say: cycles, the share SAC drove, fallbacks,
    SAC answers by status and the longest SAC latency (wall s). Empty without messages."""
    cycles = [m for m in modes if offset is None or m[0] >= offset]
    if not cycles:
        return {}
    statuses: dict[str, int] = {}
    for m in cycles:
        statuses[m[2]] = statuses.get(m[2], 0) + 1
    return {"cycles": len(cycles), "sac_share": round(sum(m[1] == "sac" for m in cycles) / len(cycles), 4),
            "fallbacks": sum(bool(m[3]) for m in cycles), "sac_status": statuses,
            "sac_latency_max": round(max(m[4] for m in cycles), 4)}


def _wait_server(client: Any, seconds: float) -> bool:
    waiter = threading.Thread(target=client.wait_for_server, daemon=True)
    waiter.start()
    waiter.join(seconds)
    return not waiter.is_alive()


def _bridge_goal() -> tuple[float, float, float]:
    """The goal of the bridge's episode (its parameter ~episode_goal: odd seeds may swap the ends)."""
    import rospy

    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        if rospy.has_param("/nav_sim_bridge/episode_goal"):
            return tuple(float(v) for v in rospy.get_param("/nav_sim_bridge/episode_goal"))  # type: ignore[return-value]
        time.sleep(0.1)
    raise RosRunError("the bridge did not publish its episode goal (~episode_goal)")


def _node_subscribed(topic: str, node: str) -> bool:
    import rosgraph

    try:
        _, subs, _ = rosgraph.Master("/nav_sim_ros_run").getSystemState()
    except Exception:  # noqa: BLE001 - master busy
        return False
    return any(t == topic and node in nodes for t, nodes in subs)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--drive":
        sys.exit(_driver_main(sys.argv[1:]))
    raise SystemExit("nav_sim.ros_runs is a library; use 'python -m nav_sim agree'")
