"""Import layering of the Python packages: the on-robot code never depends on the simulator.

hlp_common is the bottom layer (it imports neither nav_sim nor sac_inference); sac_inference, which
runs on the robot, may import hlp_common but never nav_sim; nav_sim may import both. Every import
statement of every module is read, including imports inside functions, so a lazy import counts too.
Since only our own packages can import nav_sim, checking sac_inference and hlp_common together
also covers indirect imports.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]

FORBIDDEN: dict[str, set[str]] = {
    "hlp_common": {"nav_sim", "sac_inference"},
    "sac_inference": {"nav_sim"},
}
"""For each package, the top-level packages its modules must not import."""


def module_name(path: Path) -> str:
    """Dotted module name of a file below the repository root."""
    parts = list(path.relative_to(REPO).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imported_modules(source: str, module: str, is_package: bool = False) -> set[str]:
    """Absolute names of every module imported anywhere in ``source`` (relative imports resolved)."""
    names: set[str] = set()
    package = module if is_package else module.rpartition(".")[0]
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                prefix = ".".join(base)
                names.add(f"{prefix}.{node.module}" if node.module else prefix)
            elif node.module:
                names.add(node.module)
    return names


def violations(package: str) -> list[str]:
    """'module imports name' for every forbidden import in the package's modules."""
    found = []
    files = sorted((REPO / package).rglob("*.py"))
    assert files, f"no modules found under {REPO / package}"
    for path in files:
        module = module_name(path)
        for name in sorted(imported_modules(path.read_text(), module, path.name == "__init__.py")):
            if name.split(".")[0] in FORBIDDEN[package]:
                found.append(f"{module} imports {name}")
    return found


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_package_imports_nothing_above_its_layer(package: str) -> None:
    assert violations(package) == []


def test_the_import_walk_finds_direct_lazy_and_relative_imports() -> None:
    source = (
        "import nav_sim.robot\n"
        "from hlp_common import costs\n"
        "def later():\n"
        "    from nav_sim.costmap import LocalCostmap\n"
        "from . import sibling\n"
        "from ..other import thing\n"
    )
    names = imported_modules(source, "sac_inference.sub.module")
    assert {"nav_sim.robot", "nav_sim.costmap", "hlp_common", "sac_inference.sub", "sac_inference.other"} <= names


def test_importing_every_sac_inference_module_loads_no_simulator_module() -> None:
    modules = [module_name(path) for path in sorted((REPO / "sac_inference").rglob("*.py"))]
    script = (
        "import importlib, sys\n"
        f"for name in {modules!r}:\n"
        "    importlib.import_module(name)\n"
        "print(sorted(m for m in sys.modules if m == 'nav_sim' or m.startswith('nav_sim.')))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", script], cwd=REPO, capture_output=True, text=True, check=False, timeout=300
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip().splitlines()[-1] == "[]"
