"""Support for the DWA core tests: locating the fixtures and loading the module and the check command."""

from __future__ import annotations

import importlib.machinery
import importlib.util
import os
import sys
from pathlib import Path
from types import ModuleType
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


def load_check_module() -> ModuleType:
    """scripts/check_dwa_reference loaded as a module (it has no .py suffix)."""
    loader = importlib.machinery.SourceFileLoader("check_dwa_reference", str(CHECK_SCRIPT))
    spec = importlib.util.spec_from_loader("check_dwa_reference", loader)
    assert spec is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["check_dwa_reference"] = module
    loader.exec_module(module)
    return module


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
