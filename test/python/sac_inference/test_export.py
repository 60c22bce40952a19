"""TorchScript export equivalence and the loader's checks."""

from __future__ import annotations

import hashlib
import json
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest
import torch
from conftest import make_actor, write_model

from sac_inference.env import EnvConfig
from sac_inference.networks import ActorHead, DeterministicActor, PolarEncoder, encoder_channels_of
from sac_inference.observation import VECTOR_SIZE
from sac_inference.policy import (
    ModelLoadError,
    card_path_for,
    default_model_path,
    load_policy,
)

LIMITS = EnvConfig().limits


def random_inputs(count: int, seed: int = 0) -> tuple[torch.Tensor, torch.Tensor]:
    """Observation-like inputs: sparse costs in [0, 1], one goal cell, vector in [-1, 1]."""
    g = torch.Generator().manual_seed(seed)
    images = torch.zeros(count, 2, 48, 30)
    images[:, 0] = (torch.rand(count, 48, 30, generator=g) < 0.2).float() * torch.rand(count, 48, 30, generator=g)
    rows = torch.randint(0, 48, (count,), generator=g)
    cols = torch.randint(0, 30, (count,), generator=g)
    images[torch.arange(count), 1, rows, cols] = 1.0
    vectors = torch.rand(count, VECTOR_SIZE, generator=g) * 2 - 1
    return images, vectors


def test_exported_module_matches_eager_network(tmp_path: Path) -> None:
    actor = make_actor(seed=3)
    path = write_model(actor, tmp_path / "actor.pt")
    reloaded = torch.jit.load(str(path), map_location="cpu")
    images, vectors = random_inputs(100)
    with torch.no_grad():
        eager = actor(images, vectors)
        scripted = reloaded(images, vectors)
    assert eager.shape == (100, 2)
    assert torch.max(torch.abs(eager - scripted)).item() <= 1e-6


def archive_holds_machine_paths(path: Path) -> list[str]:
    """Names of archive records that mention the source checkout's absolute path or are debug records."""
    checkout = str(Path(__file__).resolve().parents[3]).encode()
    with zipfile.ZipFile(path) as archive:
        return [n for n in archive.namelist() if n.endswith(".debug_pkl") or checkout in archive.read(n)]


def test_export_keeps_no_machine_paths_and_still_loads(tmp_path: Path) -> None:
    actor = make_actor(seed=4)
    path = write_model(actor, tmp_path / "model.pt")
    assert archive_holds_machine_paths(path) == []
    images, vectors = random_inputs(10, seed=5)
    with torch.no_grad():
        expected = actor(images, vectors)
    assert torch.max(torch.abs(load_policy(path).module(images, vectors) - expected)).item() <= 1e-6


@pytest.mark.skipif(not default_model_path().is_file(), reason="no shipped model in this checkout")
def test_shipped_model_keeps_no_machine_paths() -> None:
    assert archive_holds_machine_paths(default_model_path()) == []


def test_rescaling_lives_inside_the_module(tmp_path: Path) -> None:
    actor = make_actor(seed=4)
    policy = load_policy(write_model(actor, tmp_path / "actor.pt"))
    buffers = dict(policy.module.named_buffers())
    np.testing.assert_allclose(buffers["action_scale"].numpy(), [0.375, 1.0])
    np.testing.assert_allclose(buffers["action_bias"].numpy(), [0.175, 0.0])
    images, vectors = random_inputs(50, seed=1)
    commands = policy.commands(images.numpy(), vectors.numpy())
    with torch.no_grad():
        mean, _ = actor.head.distribution(actor.encoder(images), vectors)
    np.testing.assert_allclose(commands, (torch.tanh(mean) * torch.tensor([0.375, 1.0]) + torch.tensor([0.175, 0.0])).numpy(), atol=1e-6)
    assert np.all(commands[:, 0] >= LIMITS.min_linear) and np.all(commands[:, 0] <= LIMITS.max_linear)
    assert np.all(np.abs(commands[:, 1]) <= LIMITS.max_angular)


@pytest.mark.parametrize("name", ["sacplanner_polar_v1.pt", "sacplanner_polar_v2.pt"])
def test_shipped_model_matches_eager_network_with_its_weights(name: str) -> None:
    policy = load_policy(default_model_path().with_name(name))
    options = policy.card["training_options"]
    encoder = PolarEncoder(policy.spec.image_shape, channels=encoder_channels_of(options), feature_dim=options["feature_dim"])
    head = ActorHead(options["feature_dim"], VECTOR_SIZE, 2, options["hidden"])
    eager = DeterministicActor(encoder, head, torch.zeros(2), torch.zeros(2))
    eager.load_state_dict(policy.module.state_dict())
    eager.eval()
    images, vectors = random_inputs(100, seed=2)
    if policy.spec.image_shape[0] > 2:  # polar-v2: history channels, here a faded copy of the cost channel
        history = images[:, :1].expand(-1, policy.spec.image_shape[0] - 2, -1, -1) * 0.5
        images = torch.cat([images, history], dim=1)
    with torch.no_grad():
        difference = torch.max(torch.abs(eager(images, vectors) - policy.module(images, vectors))).item()
    assert difference <= 1e-6
    evaluation = policy.card["evaluation"]
    assert evaluation["episodes"] == 500
    assert evaluation["successes"] + evaluation["collisions"] + evaluation["timeouts"] == 500
    assert evaluation["success_rate"] == evaluation["successes"] / 500


def copy_model(source: Path, folder: Path) -> Path:
    """Copy a model and its card into ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / source.name
    shutil.copy(source, target)
    shutil.copy(card_path_for(source), card_path_for(target))
    return target


def test_missing_model_file(tmp_path: Path) -> None:
    with pytest.raises(ModelLoadError, match="model file not found"):
        load_policy(tmp_path / "absent.pt")


def test_missing_card(random_model: Path, tmp_path: Path) -> None:
    target = tmp_path / "lonely.pt"
    shutil.copy(random_model, target)
    with pytest.raises(ModelLoadError, match="model card not found"):
        load_policy(target)


def test_wrong_checksum(random_model: Path, tmp_path: Path) -> None:
    target = copy_model(random_model, tmp_path)
    with target.open("ab") as f:
        f.write(b"\0")
    with pytest.raises(ModelLoadError, match="checksum mismatch"):
        load_policy(target)


def test_corrupt_archive_with_matching_checksum(random_model: Path, tmp_path: Path) -> None:
    target = copy_model(random_model, tmp_path)
    target.write_bytes(b"this is not a TorchScript archive")
    card_path = card_path_for(target)
    card = json.loads(card_path.read_text())
    card["sha256"] = hashlib.sha256(target.read_bytes()).hexdigest()
    card_path.write_text(json.dumps(card))
    with pytest.raises(ModelLoadError, match="not a loadable TorchScript archive"):
        load_policy(target)


def test_unknown_observation_version(random_model: Path, tmp_path: Path) -> None:
    target = copy_model(random_model, tmp_path)
    card_path = card_path_for(target)
    card = json.loads(card_path.read_text())
    card["observation_version"] = "polar-v0"
    card_path.write_text(json.dumps(card))
    with pytest.raises(ModelLoadError, match="observation version 'polar-v0'"):
        load_policy(target)


def test_card_that_is_not_json(random_model: Path, tmp_path: Path) -> None:
    target = copy_model(random_model, tmp_path)
    card_path_for(target).write_text("{ not json")
    with pytest.raises(ModelLoadError, match="not valid JSON"):
        load_policy(target)


def test_card_missing_keys(random_model: Path, tmp_path: Path) -> None:
    target = copy_model(random_model, tmp_path)
    card_path_for(target).write_text(json.dumps({"model_id": "x"}))
    with pytest.raises(ModelLoadError, match="lacks the keys"):
        load_policy(target)


def test_loaded_model_runs_on_cpu(random_model: Path) -> None:
    policy = load_policy(random_model)
    assert all(p.device.type == "cpu" for p in policy.module.parameters())
    assert policy.model_id.startswith("test-")


def test_card_of_a_fine_tuned_model_names_the_model_it_started_from(tmp_path: Path) -> None:
    from sac_inference.export import card_markdown, started_from, write_card

    started = write_model(make_actor(seed=8), tmp_path / "started.pt")
    started_card = json.loads(card_path_for(started).read_text())
    started_card["training"] = {"wall_s": 600.0}
    card_path_for(started).write_text(json.dumps(started_card))
    record = started_from(str(started))
    assert record == {"file": "started.pt", "model_id": started_card["model_id"], "wall_s": 600.0}
    card = dict(started_card, training={"wall_s": 300.0, "env_steps": 10, "selected_env_steps": 10, "validation_success": None,
                                        "started_from": record})
    markdown = card_markdown(card)
    assert f"- started from: `started.pt` ({started_card['model_id']}), itself trained in 10.0 min; both runs together 15.0 min" in markdown
    assert "(the final actor; its file records no validation)" in markdown
    assert "validation success None" not in markdown
    # A started model without a card is named by its file alone; no init_from, no record.
    assert started_from(str(tmp_path / "gone.pt")) == {"file": "gone.pt"}
    assert started_from(None) is None and started_from("") is None
    write_card(card, tmp_path / "tuned.pt")
    assert "started from" in (tmp_path / "tuned.md").read_text()
    # A run started from the fine-tuned model counts the whole lineage: 10 + 5 min before it, 2 min of its own.
    shutil.copy(started, tmp_path / "tuned.pt")
    lineage = started_from(str(tmp_path / "tuned.pt"))
    assert lineage["wall_s"] == 300.0 and lineage["lineage_wall_s"] == 900.0
    card = dict(card, training=dict(card["training"], wall_s=120.0, started_from=lineage))
    assert "itself trained in 5.0 min (15.0 min with the runs it started from); all runs together 17.0 min" in card_markdown(card)
