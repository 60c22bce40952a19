"""tools/setup.sh must stop with a plain explanation where it cannot work."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]
SETUP = REPO / "tools" / "setup.sh"


def tool_dir(tmp_path: Path, tools: list[str]) -> Path:
    """A folder holding links to only the named commands, to stand in for PATH."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for tool in tools:
        found = shutil.which(tool)
        assert found, f"{tool} missing on this machine"
        (bin_dir / tool).symlink_to(found)
    return bin_dir


def run_setup(env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["/bin/bash", str(SETUP)], env=env, capture_output=True, text=True, timeout=60, check=False)


BASIC_TOOLS = ["bash", "dirname", "nproc", "grep", "cat", "sha256sum", "cut", "id", "readlink", "mkdir", "rm", "ln"]


def test_without_apt_get_it_says_so_and_stops(tmp_path: Path) -> None:
    env = {"PATH": str(tool_dir(tmp_path, BASIC_TOOLS)), "HOME": str(tmp_path)}
    result = run_setup(env)
    assert result.returncode == 1
    assert "apt-get is not available" in result.stderr
    assert "HLP_SKIP_APT=1" in result.stderr  # the way out is named


def test_with_another_python_it_says_so_and_stops(tmp_path: Path) -> None:
    fake_python = tmp_path / "python3"
    fake_python.write_text('#!/bin/sh\necho 3.12\n')
    fake_python.chmod(0o755)
    env = dict(os.environ, HLP_SKIP_APT="1", HLP_SYSTEM_PYTHON=str(fake_python))
    result = run_setup(env)
    assert result.returncode == 1
    assert "is Python 3.12; Debian 12's ROS 1 modules need 3.11" in result.stderr


def test_with_a_missing_python_it_says_so_and_stops(tmp_path: Path) -> None:
    env = dict(os.environ, HLP_SKIP_APT="1", HLP_SYSTEM_PYTHON=str(tmp_path / "nope"))
    result = run_setup(env)
    assert result.returncode == 1
    assert "not found" in result.stderr
