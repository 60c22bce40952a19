"""The bridge holds the world until the services of ``~await_services`` are offered (run_scenario.launch
waits so for the SACPlanner service, whose model takes a while to load): own master on a free port,
the node as a subprocess, the service registered with the master by the test."""

from __future__ import annotations

import os
import subprocess
import sys
import time
import xmlrpc.client
from pathlib import Path

import pytest

from nav_sim.ros_runs import free_port, master_up, stop_process_group

REPO = Path(__file__).resolve().parents[3]
SERVICE = "/probe_planner/sac_command"


def publishers(uri: str, topic: str) -> list[str]:
    _code, _msg, (pubs, _subs, _services) = xmlrpc.client.ServerProxy(uri).getSystemState("/test")
    return next((nodes for name, nodes in pubs if name == topic), [])


def test_the_world_starts_only_once_the_awaited_service_is_offered(tmp_path):
    port = free_port()
    uri = f"http://127.0.0.1:{port}"
    env = dict(os.environ, ROS_MASTER_URI=uri, ROS_IP="127.0.0.1", ROS_HOME=str(tmp_path))
    env["PYTHONPATH"] = os.pathsep.join([str(REPO), env.get("PYTHONPATH", "")])
    master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env, start_new_session=True,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    bridge = None
    try:
        deadline = time.monotonic() + 60
        while not master_up(uri):
            assert time.monotonic() < deadline, "rosmaster did not come up"
            time.sleep(0.2)
        bridge = subprocess.Popen(
            [sys.executable, str(REPO / "scripts" / "nav_sim_bridge"), "_scenario:=C4", "_seed:=0",
             "_start_trigger:=node", f"_await_services:=[{SERVICE}]", "_real_time_factor:=1.0"],
            env=env, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        )
        deadline = time.monotonic() + 120
        while not publishers(uri, "/odom"):
            if bridge.poll() is not None:
                pytest.fail("bridge exited: " + bridge.stdout.read().decode(errors="replace"))
            assert time.monotonic() < deadline, "the bridge did not come up"
            time.sleep(0.2)
        time.sleep(3.0)  # held: several checks of the master have passed
        assert not publishers(uri, "/nav_sim_bridge/start_offset"), "the world started without the service"
        master_api = xmlrpc.client.ServerProxy(uri)
        code, msg, _ = master_api.registerService("/probe_planner", SERVICE, "rosrpc://127.0.0.1:1", "http://127.0.0.1:1/")
        assert code == 1, msg
        deadline = time.monotonic() + 30
        while not publishers(uri, "/nav_sim_bridge/start_offset"):
            assert time.monotonic() < deadline, "the world did not start once the service was offered"
            time.sleep(0.2)
        assert bridge.poll() is None
    finally:
        if bridge is not None:
            stop_process_group(bridge)
        stop_process_group(master)
