"""Reference cases: reading the file, decoding a case's costmap, a planner set up for a case."""

from __future__ import annotations

import base64
import json
import os
import zlib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np


def load_dwa_core() -> Any:
    """Import the compiled module, with a message that says how to make it importable."""
    try:
        import dwa_core
    except ImportError as error:
        raise ImportError(
            "cannot import the dwa_core module: build hybrid_local_planner/python and put the directory "
            f"holding dwa_core*.so on PYTHONPATH ({error})"
        ) from error
    return dwa_core


def default_fixture_path() -> Path:
    """The reference set in the shared folder (HLP_SHARED_DIR, default <repo>/../shared)."""
    repo = Path(__file__).resolve().parent.parent
    shared = Path(os.environ.get("HLP_SHARED_DIR", repo.parent / "shared"))
    return shared / "fixtures" / "dwa_reference" / "cases.jsonl"


def read_cases(path: Path) -> Iterator[dict[str, Any]]:
    """Yield the cases of a JSON-lines file, skipping blank lines."""
    with path.open() as handle:
        for line_number, line in enumerate(handle, start=1):
            if line.strip():
                try:
                    yield json.loads(line)
                except json.JSONDecodeError as error:
                    raise ValueError(f"{path}:{line_number}: not valid JSON ({error})") from error


def decode_costmap(costmap: dict[str, Any]) -> np.ndarray:
    """Cells of a case's costmap as a (size_y, size_x) uint8 array indexed [my, mx]."""
    raw = zlib.decompress(base64.b64decode(costmap["data_b64z"]))
    return np.frombuffer(raw, dtype=np.uint8).reshape(costmap["size_y"], costmap["size_x"]).copy()


def case_plan(case: dict[str, Any]) -> np.ndarray:
    """The case's global plan as an (N, 3) array of [x, y, yaw]."""
    return np.asarray(case["plan"], dtype=float).reshape(-1, 3)


def make_planner(dwa_core: Any, case: dict[str, Any]) -> Any:
    """A planner set up with the case's parameters, costmap and footprint."""
    planner = dwa_core.DWAPlanner(case["params"], sim_period=case["sim_period"])
    costmap = case["costmap"]
    planner.set_costmap(decode_costmap(costmap), costmap["resolution"], costmap["origin_x"], costmap["origin_y"])
    planner.set_footprint(np.asarray(case["footprint"], dtype=float).reshape(-1, 2))
    return planner
