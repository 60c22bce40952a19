"""Shared fixtures of the sac_inference tests; the repository root and test/support on sys.path."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
import torch

REPO_ROOT = Path(__file__).resolve().parents[3]
for folder in (REPO_ROOT, REPO_ROOT / "test" / "support"):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))

from sac_inference.env import EnvConfig
from sac_inference.export import (
    save_torchscript,
    write_card,
)
from sac_inference.networks import ActorHead, DeterministicActor, PolarEncoder
from sac_inference.observation import VECTOR_SIZE, PolarSpec
from sac_inference.policy import sha256_of

POLAR_V2_SPEC = EnvConfig().with_history_frames(3).polar
"""The polar-v2 spec the tests use: 3 cost frames, 0.2 s apart."""


def make_actor(seed: int = 0, spec: PolarSpec | None = None) -> DeterministicActor:
    """Eager actor with random weights and the default robot limits, for ``spec`` (default: polar-v1)."""
    torch.manual_seed(seed)
    config = EnvConfig()
    encoder = PolarEncoder((spec or config.polar).image_shape, feature_dim=64)
    head = ActorHead(64, VECTOR_SIZE, 2, 256)
    limits = config.limits
    return DeterministicActor(encoder, head, torch.from_numpy(limits.action_scale()), torch.from_numpy(limits.action_bias())).eval()


def write_model(actor: DeterministicActor, path: Path, spec: PolarSpec | None = None) -> Path:
    """Export ``actor`` to ``path`` with a minimal valid card beside it (``spec`` default: polar-v1)."""
    spec = spec or EnvConfig().polar
    save_torchscript(actor, path, spec)
    sha = sha256_of(path)
    card = {
        "model_id": f"test-{sha[:8]}",
        "file": path.name,
        "sha256": sha,
        "observation_version": spec.version,
        "polar_spec": spec.to_dict(),
    }
    write_card(card, path)
    return path


@pytest.fixture(scope="session")
def random_model(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Path of an exported random-weight model with its card."""
    return write_model(make_actor(), tmp_path_factory.mktemp("model") / "random_actor.pt")


@pytest.fixture(scope="session")
def random_model_v2(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Path of an exported random-weight polar-v2 model with its card."""
    return write_model(make_actor(seed=1, spec=POLAR_V2_SPEC), tmp_path_factory.mktemp("model_v2") / "random_actor_v2.pt", POLAR_V2_SPEC)
