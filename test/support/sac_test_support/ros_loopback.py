"""A private ROS master and SACPlanner service node on loopback, for round-trip tests and benchmarks.

Usage::

    with ServiceLoopback(model_path) as loopback:
        proxy = loopback.proxy()
        reply = proxy(request)

The master runs on a free local port; ``ROS_MASTER_URI`` of this process points at it while
the context is open. The node is ``scripts/sac_service_node`` from the source tree.
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Self

from sac_inference.generated_service import service_types

REPO_ROOT = Path(__file__).resolve().parents[3]
NODE_SCRIPT = REPO_ROOT / "scripts" / "sac_service_node"
SERVICE_NAME = "/sac_planner_service/sac_command"


def free_port() -> int:
    """A TCP port on 127.0.0.1 that was free a moment ago."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class ServiceLoopback:
    """Context manager owning a rosmaster and the service node subprocesses."""

    def __init__(self, model_path: str | Path, startup_timeout_s: float = 60.0) -> None:
        """Args:
        model_path: TorchScript model for the node (its card beside it).
        startup_timeout_s: how long to wait for the service to appear.
        """
        self.model_path = Path(model_path)
        self.startup_timeout_s = startup_timeout_s
        self._processes: list[subprocess.Popen] = []
        self._node_log = None
        self._saved_uri: str | None = None

    def __enter__(self) -> Self:
        if shutil.which("rosmaster") is None:
            raise RuntimeError("rosmaster is not installed")
        port = free_port()
        uri = f"http://127.0.0.1:{port}"
        env = dict(os.environ, ROS_MASTER_URI=uri, ROS_IP="127.0.0.1", PYTHONPATH=os.pathsep.join([str(REPO_ROOT), os.environ.get("PYTHONPATH", "")]))
        self._saved_uri = os.environ.get("ROS_MASTER_URI")
        os.environ["ROS_MASTER_URI"] = uri
        os.environ.setdefault("ROS_IP", "127.0.0.1")
        try:
            self._processes.append(subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
            self._wait_for_master()
            node = [sys.executable, str(NODE_SCRIPT), f"_model_path:={self.model_path}", "__name:=sac_planner_service"]
            self._node_log = tempfile.TemporaryFile()
            self._processes.append(subprocess.Popen(node, env=env, stdout=self._node_log, stderr=subprocess.STDOUT))
            self._wait_for_service()
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def _wait_for_master(self) -> None:
        import rosgraph

        deadline = time.monotonic() + self.startup_timeout_s
        while not rosgraph.is_master_online():
            if time.monotonic() > deadline:
                raise RuntimeError("rosmaster did not come up")
            time.sleep(0.1)

    def _wait_for_service(self) -> None:
        import rosservice

        deadline = time.monotonic() + self.startup_timeout_s
        while True:
            node = self._processes[-1]
            if node.poll() is not None:
                self._node_log.seek(0)
                output = self._node_log.read().decode(errors="replace")
                raise RuntimeError(f"service node exited with status {node.returncode}:\n{output}")
            try:
                if SERVICE_NAME in (rosservice.get_service_list() or []):
                    return
            except rosservice.ROSServiceIOException:
                pass  # the master may still be settling
            if time.monotonic() > deadline:
                raise RuntimeError(f"service {SERVICE_NAME} did not appear within {self.startup_timeout_s} s")
            time.sleep(0.2)

    def proxy(self, persistent: bool = True):
        """A rospy ServiceProxy to the node's service."""
        import rospy

        sac_command, _, _ = service_types()
        return rospy.ServiceProxy(SERVICE_NAME, sac_command, persistent=persistent)

    def node_pid(self) -> int:
        """Process id of the service node (for memory measurements)."""
        if len(self._processes) < 2:
            raise RuntimeError("the service node is not running")
        return self._processes[1].pid

    def node_alive(self) -> bool:
        """Whether the service node process is still running."""
        return len(self._processes) > 1 and self._processes[1].poll() is None

    def __exit__(self, *exc: object) -> None:
        for process in reversed(self._processes):
            if process.poll() is None:
                process.terminate()
                try:
                    process.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
        self._processes.clear()
        if self._node_log is not None:
            self._node_log.close()
            self._node_log = None
        if self._saved_uri is None:
            os.environ.pop("ROS_MASTER_URI", None)
        else:
            os.environ["ROS_MASTER_URI"] = self._saved_uri
