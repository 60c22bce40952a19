"""Hybrid cycle benchmark: waypoints + clearance + filter + DWA + SAC round trip over ROS.

Starts a private rosmaster and the SAC service node (the shipped model, or --model) on
loopback, then runs the C++ benchmark binary ``bench_hybrid_cycle`` (built with the package),
which times HybridPlanner::compute() back to back on a 6 x 6 m costmap with an obstacle on the
path, three ways: SAC through the service, SAC from an in-process source that answers at once
(the cycle without the service wait), and DWA alone; first back to back, then paced at
--period (move_base's rhythm: the process sleeps between cycles, so a loaded machine preempts it
less). Prints p50 / p99 / max per measurement. Goal: p99 of the whole cycle with the service
<= 10 ms.

    source tools/env.sh && python bench/bench_hybrid_cycle.py --cycles 2000 --paced-cycles 500
"""

from __future__ import annotations

import argparse
import os
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

SERVICE = "/sac_planner_service/sac_command"


def free_port() -> int:
    """A TCP port nobody listens on now."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def find_program(name: str) -> Path:
    """A program of the package in the devel space (or on PATH)."""
    import roslib.packages

    found = roslib.packages.find_node("hybrid_local_planner", name)
    if found:
        return Path(found[0])
    on_path = shutil.which(name)
    if on_path:
        return Path(on_path)
    raise SystemExit(f"{name} not found: build the package and source tools/env.sh")


def wait_for_service(env: dict[str, str], timeout: float) -> None:
    """Poll the master until the SAC service is registered."""
    import xmlrpc.client

    master = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"])
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            code, _, _ = master.lookupService("/bench", SERVICE)
            if code == 1:
                return
        except OSError:
            pass
        time.sleep(0.2)
    raise SystemExit(f"{SERVICE} did not come up in {timeout:.0f} s")


def main() -> int:
    """Run the benchmark; returns the exit status."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycles", type=int, default=2000, help="measured cycles per configuration")
    parser.add_argument("--paced-cycles", type=int, default=500, help="measured cycles per configuration, paced (0: skip)")
    parser.add_argument("--period", type=float, default=0.05, help="control period of the paced runs (s)")
    parser.add_argument("--sac-timeout", type=float, default=0.025, help="sac_timeout (s)")
    parser.add_argument("--model", default="", help="TorchScript model; empty = the shipped one")
    args = parser.parse_args()

    if shutil.which("rosmaster") is None:
        print("skipped: rosmaster is not installed")
        return 0
    env = dict(os.environ)
    env["ROS_MASTER_URI"] = f"http://127.0.0.1:{free_port()}"
    env["ROS_IP"] = "127.0.0.1"
    port = env["ROS_MASTER_URI"].rsplit(":", 1)[1]
    processes = []
    try:
        processes.append(subprocess.Popen(["rosmaster", "--core", "-p", port], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        node = find_program("sac_service_node")
        processes.append(
            subprocess.Popen([str(node), f"_model_path:={args.model}"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
        )
        wait_for_service(env, 120.0)
        print(f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}", flush=True)
        bench = find_program("bench_hybrid_cycle")
        status = subprocess.run([str(bench), str(args.cycles), SERVICE, str(args.sac_timeout)], env=env, check=False).returncode
        if status == 0 and args.paced_cycles > 0:
            command = [str(bench), str(args.paced_cycles), SERVICE, str(args.sac_timeout), str(args.period)]
            status = subprocess.run(command, env=env, check=False).returncode
        return status
    finally:
        for process in reversed(processes):
            process.terminate()
        for process in processes:
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()


if __name__ == "__main__":
    sys.exit(main())
