"""Hypothesis profiles of the fuzz tests, and the repository root and test/support on sys.path.

Profiles (chosen by ``HLP_FUZZ_PROFILE``, default ``ci``):

* ``ci``: a bounded, reproducible run for ``make test`` (derandomised: the same cases each run).
* ``long``: 10 000 cases per target with fresh random seeds (see docs/reliability.md);
  ``HLP_FUZZ_EXAMPLES`` sets another number, e.g. to run the 10 000 in chunks on a busy machine.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from hypothesis import HealthCheck, settings

REPO_ROOT = Path(__file__).resolve().parents[3]
for folder in (REPO_ROOT, REPO_ROOT / "test" / "support"):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))

_COMMON = {
    "deadline": None,  # a shared CI machine makes per-case timing meaningless
    "database": None,  # no example database written into the source tree
    "suppress_health_check": [HealthCheck.too_slow, HealthCheck.data_too_large],
    "print_blob": True,
}
settings.register_profile("ci", max_examples=150, derandomize=True, **_COMMON)
PROFILE = os.environ.get("HLP_FUZZ_PROFILE", "ci")
if PROFILE not in ("ci", "long"):
    raise ValueError(f"HLP_FUZZ_PROFILE must be 'ci' or 'long', got {PROFILE!r}")
_LONG_EXAMPLES = os.environ.get("HLP_FUZZ_EXAMPLES", "10000")
if not _LONG_EXAMPLES.isdigit() or int(_LONG_EXAMPLES) < 1:
    raise ValueError(f"HLP_FUZZ_EXAMPLES must be a positive whole number of cases, got {_LONG_EXAMPLES!r}")
settings.register_profile("long", max_examples=int(_LONG_EXAMPLES), **_COMMON)
settings.load_profile(PROFILE)
