"""tools/workspace_dir.sh places one catkin workspace per clone, outside the clone."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]
WORKSPACE_DIR = REPO / "tools" / "workspace_dir.sh"


def workspace_dir(env: dict[str, str], *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        ["/bin/bash", str(WORKSPACE_DIR), *args], env=env, capture_output=True, text=True, timeout=30, check=False
    )


def base_env(**extra: str) -> dict[str, str]:
    return {"PATH": os.environ["PATH"], **extra}


def test_default_is_under_the_cache_folder_named_after_the_clone(tmp_path: Path) -> None:
    result = workspace_dir(base_env(HOME=str(tmp_path)))
    assert result.returncode == 0, result.stderr
    folder = Path(result.stdout.strip())
    assert folder.parent == tmp_path / ".cache" / "hybrid_local_planner" / "workspaces"
    assert folder.name.startswith(REPO.name + "-")
    assert REPO not in folder.parents


def test_two_clones_with_one_name_get_two_workspaces(tmp_path: Path) -> None:
    env = base_env(HOME=str(tmp_path))
    first = workspace_dir(env, "/a/hybrid_local_planner").stdout.strip()
    second = workspace_dir(env, "/b/hybrid_local_planner").stdout.strip()
    assert first != second
    assert Path(first).name.startswith("hybrid_local_planner-")
    assert workspace_dir(env, "/a/hybrid_local_planner").stdout.strip() == first  # stable


def test_root_and_cache_variables_move_it(tmp_path: Path) -> None:
    root = workspace_dir(base_env(HOME="/nowhere", HLP_WORKSPACE_ROOT=str(tmp_path / "ws")), "/a/clone")
    assert Path(root.stdout.strip()).parent == tmp_path / "ws"
    cache = workspace_dir(base_env(HOME="/nowhere", XDG_CACHE_HOME=str(tmp_path / "c")), "/a/clone")
    assert Path(cache.stdout.strip()).parent == tmp_path / "c" / "hybrid_local_planner" / "workspaces"


def test_a_relative_root_or_no_home_is_refused_with_the_reason() -> None:
    relative = workspace_dir(base_env(HOME="/h", HLP_WORKSPACE_ROOT="relative/dir"), "/a/clone")
    assert relative.returncode == 1
    assert "'relative/dir' (from HLP_WORKSPACE_ROOT, XDG_CACHE_HOME or HOME) is not an absolute path" in relative.stderr
    homeless = workspace_dir(base_env(), "/a/clone")
    assert homeless.returncode == 1
    assert "HOME" in homeless.stderr


def test_setup_refuses_a_workspace_inside_the_clone() -> None:
    env = dict(os.environ, HLP_SKIP_APT="1", HLP_WORKSPACE_ROOT=str(REPO / "workspaces"))
    result = subprocess.run(
        ["/bin/bash", str(REPO / "tools" / "setup.sh")], env=env, capture_output=True, text=True, timeout=60, check=False
    )
    assert result.returncode == 1
    assert "would lie inside the clone" in result.stderr
    assert "HLP_WORKSPACE_ROOT" in result.stderr
    assert not (REPO / "workspaces").exists()
