"""Shared fixtures: the repository root and test/support on sys.path, and the shared data folder."""

from __future__ import annotations

import os
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]
for folder in (REPO, REPO / "test" / "support"):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))
os.environ.setdefault("HLP_SHARED_DIR", str(REPO.parent / "shared"))
