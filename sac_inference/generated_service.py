"""Python classes of ``srv/SacCommand.srv`` for source checkouts without a catkin build.

A catkin build installs them as ``hybrid_local_planner.srv``; when that import fails,
:func:`service_types` generates them with genpy into a folder and imports them from there,
so tests and benchmarks can run a real ROS round trip before the package is built.
"""

from __future__ import annotations

import importlib
import sys
import tempfile
from pathlib import Path

PACKAGE = "hybrid_local_planner"
"""ROS package that owns the service definition."""

SRV_FILE = Path(__file__).resolve().parent.parent / "srv" / "SacCommand.srv"
"""The service definition in the source tree."""


def _generate(output_dir: Path) -> None:
    import genpy.generator

    srv_dir = output_dir / PACKAGE / "srv"
    srv_dir.mkdir(parents=True, exist_ok=True)
    if genpy.generator.SrvGenerator().generate_messages(PACKAGE, [str(SRV_FILE)], str(srv_dir), {}) != 0:
        raise RuntimeError(f"genpy could not generate Python classes from {SRV_FILE}")
    (srv_dir / "__init__.py").write_text("from ._SacCommand import *\n")
    (output_dir / PACKAGE / "__init__.py").write_text("")


def service_types(output_dir: str | Path | None = None) -> tuple[type, type, type]:
    """(SacCommand, SacCommandRequest, SacCommandResponse), built or generated.

    Args:
        output_dir: where generated classes go (default: a new temporary folder).
    """
    try:
        module = importlib.import_module(f"{PACKAGE}.srv")
        return module.SacCommand, module.SacCommandRequest, module.SacCommandResponse
    except ImportError:
        pass
    if not SRV_FILE.is_file():
        raise RuntimeError(f"service definition not found: {SRV_FILE}")
    target = Path(output_dir) if output_dir is not None else Path(tempfile.mkdtemp(prefix="sac_srv_"))
    _generate(target)
    for name in [n for n in sys.modules if n == PACKAGE or n.startswith(PACKAGE + ".")]:
        del sys.modules[name]
    sys.path.insert(0, str(target))
    module = importlib.import_module(f"{PACKAGE}.srv")
    return module.SacCommand, module.SacCommandRequest, module.SacCommandResponse
