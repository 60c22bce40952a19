"""The on-robot SACPlanner code never loads the training-only package or the simulator."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]


def test_no_sac_inference_module_imports_sac_training() -> None:
    offenders = []
    for path in sorted((REPO / "sac_inference").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            offenders += [f"{path.name}: {n}" for n in names if n.split(".")[0] == "sac_training"]
    assert offenders == []


def test_serving_and_synthetic_training_envs_load_neither_sac_training_nor_nav_sim() -> None:
    script = (
        "import sys\n"
        f"sys.path[:0] = [{str(REPO)!r}, {str(REPO / 'test' / 'support')!r}]\n"
        "from sac_inference.policy import load_policy\n"
        "from sac_inference.service_handler import SacCommandHandler\n"
        "from sac_inference.env import EnvConfig\n"
        "from sac_inference.env_factory import make_env\n"
        "from sac_test_support.reference_request import reference_request\n"
        "assert SacCommandHandler(load_policy()).compute(reference_request()).success\n"
        "make_env(EnvConfig().with_history_frames(3)).reset(seed=0)\n"
        "print(sorted(m.split('.')[0] for m in sys.modules if m.split('.')[0] in ('nav_sim', 'sac_training')))\n"
    )
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=False, timeout=300)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip().splitlines()[-1] == "[]"


def test_hand_over_episodes_load_the_training_package_on_demand() -> None:
    from sac_inference.env import EnvConfig
    from sac_inference.env_factory import make_env
    from sac_training.handover_env import HandoverEnv

    assert isinstance(make_env(EnvConfig(scenarios="handover")), HandoverEnv)
