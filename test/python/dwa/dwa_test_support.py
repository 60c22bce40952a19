"""Support for the DWA core tests: locating the fixtures and the check command, importing the compiled module."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import pytest

REPO_ROOT = Path(__file__).resolve().parents[3]
CHECK_SCRIPT = REPO_ROOT / "scripts" / "check_dwa_reference"


def shared_dir() -> Path:
    """The shared folder: HLP_SHARED_DIR, default <repo>/../shared."""
    return Path(os.environ.get("HLP_SHARED_DIR", REPO_ROOT.parent / "shared"))


def reference_cases_path() -> Path:
    """The DWA reference set."""
    return shared_dir() / "fixtures" / "dwa_reference" / "cases.jsonl"


def require_dwa_core() -> Any:
    """The compiled module; the calling test fails (never skips) when it cannot be imported."""
    try:
        import dwa_core as module
    except ImportError as error:
        pytest.fail(
            "cannot import dwa_core: build hybrid_local_planner/python and add the directory holding "
            f"dwa_core*.so to PYTHONPATH ({error})",
            pytrace=False,
        )
    return module
