"""Both observation versions load, serve and export; a mismatch is a clear error."""

from __future__ import annotations

import copy
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import torch
from conftest import POLAR_V2_SPEC, make_actor, write_model
from sac_test_support.reference_request import reference_command, reference_request

from sac_inference.observation import POLAR_V1, POLAR_V2, PolarSpec
from sac_inference.policy import ModelLoadError, card_path_for, default_model_path, load_policy
from sac_inference.service_handler import SacCommandHandler

SHIPPED_V1 = default_model_path().with_name("sacplanner_polar_v1.pt")


def test_both_shipped_models_and_a_v2_model_load(random_model_v2: Path) -> None:
    v1 = load_policy(SHIPPED_V1)
    shipped_v2 = load_policy(default_model_path())
    v2 = load_policy(random_model_v2)
    assert v1.observation_version == POLAR_V1 and v1.spec.image_shape == (2, 48, 30)
    for model in (v2, shipped_v2):
        assert model.observation_version == POLAR_V2 and model.spec.image_shape == (4, 48, 30)
        assert model.spec.history_frames == 3 and model.spec.frame_interval == pytest.approx(0.2)


def test_v2_export_matches_the_eager_network(tmp_path: Path) -> None:
    actor = make_actor(seed=7, spec=POLAR_V2_SPEC)
    path = write_model(actor, tmp_path / "v2.pt", POLAR_V2_SPEC)
    policy = load_policy(path)
    g = torch.Generator().manual_seed(1)
    images = (torch.rand(50, 4, 48, 30, generator=g) < 0.2).float()
    vectors = torch.rand(50, 5, generator=g) * 2 - 1
    with torch.no_grad():
        eager = actor(images, vectors).numpy()
    scripted = policy.commands(images.numpy(), vectors.numpy())
    assert np.max(np.abs(eager - scripted)) <= 1e-6
    # the history channels matter to the network
    changed = images.clone()
    changed[:, 2:] = 1.0 - changed[:, 2:]
    assert not np.allclose(policy.commands(changed.numpy(), vectors.numpy()), scripted)


def test_images_of_the_other_version_are_refused(random_model: Path, random_model_v2: Path) -> None:
    v1, v2 = load_policy(random_model), load_policy(random_model_v2)
    with pytest.raises(ValueError, match=r"takes polar-v2 images of shape \(B, 4, 48, 30\), got shape \(1, 2, 48, 30\)"):
        v2.commands(np.zeros((1, 2, 48, 30), np.float32), np.zeros((1, 5), np.float32))
    with pytest.raises(ValueError, match="takes polar-v1 images"):
        v1.commands(np.zeros((1, 4, 48, 30), np.float32), np.zeros((1, 5), np.float32))


def copy_model(source: Path, folder: Path) -> Path:
    target = folder / source.name
    shutil.copyfile(source, target)
    shutil.copyfile(card_path_for(source), card_path_for(target))
    return target


def test_card_version_that_contradicts_its_spec(random_model_v2: Path, tmp_path: Path) -> None:
    target = copy_model(random_model_v2, tmp_path)
    card = json.loads(card_path_for(target).read_text())
    card["polar_spec"]["history_frames"] = 1
    card_path_for(target).write_text(json.dumps(card))
    with pytest.raises(ModelLoadError, match="says observation version 'polar-v2' but its polar_spec .* is 'polar-v1'"):
        load_policy(target)


def test_archive_version_that_contradicts_the_card(random_model: Path, tmp_path: Path) -> None:
    # a polar-v1 archive under a card that claims polar-v2
    target = copy_model(random_model, tmp_path)
    card = json.loads(card_path_for(target).read_text())
    card["observation_version"] = POLAR_V2
    card["polar_spec"] = POLAR_V2_SPEC.to_dict()
    card_path_for(target).write_text(json.dumps(card))
    with pytest.raises(ModelLoadError, match="carries observation version 'polar-v1' but its card says 'polar-v2'"):
        load_policy(target)


def test_v1_cards_without_history_fields_read_as_polar_v1() -> None:
    card = json.loads(card_path_for(SHIPPED_V1).read_text())
    assert "history_frames" not in card["polar_spec"]
    assert PolarSpec(**card["polar_spec"]).version == POLAR_V1


@pytest.fixture()
def clock() -> list[float]:
    return [100.0]


def test_request_that_expects_another_version_is_refused(random_model: Path, random_model_v2: Path) -> None:
    for model, other in ((random_model, POLAR_V2), (random_model_v2, POLAR_V1)):
        handler = SacCommandHandler(load_policy(model))
        request = reference_request()
        request.observation_version = other
        reply = handler.compute(request)
        assert not reply.success and (reply.linear_velocity, reply.angular_velocity) == (0.0, 0.0)
        assert f"request expects observation version {other!r} but model" in reply.error_message
        request.observation_version = handler.policy.observation_version
        assert handler.compute(request).success
    request.observation_version = "polar-v9"
    assert "unknown observation_version 'polar-v9'" in handler.compute(request).error_message


def test_v2_service_answers_a_first_request_like_the_in_process_policy(random_model_v2: Path) -> None:
    handler = SacCommandHandler(load_policy(random_model_v2))
    reply = handler.compute(reference_request(), client="a")
    assert reply.success, reply.error_message
    v, w = reference_command(handler.policy)
    assert (reply.linear_velocity, reply.angular_velocity) == pytest.approx((v, w), abs=1e-6)


def shifted_request(request, dx_cells: int, stamp: float):
    """The reference request with its costmap content moved by dx_cells along x and the given stamp."""
    out = copy.copy(request)
    costs = np.frombuffer(request.costmap_data, dtype=np.uint8).reshape(request.costmap_height, request.costmap_width)
    out.costmap_data = np.roll(costs, dx_cells, axis=1).tobytes()
    out.stamp = stamp
    return out


def test_v2_service_keeps_each_clients_history(random_model_v2: Path, clock: list[float]) -> None:
    handler = SacCommandHandler(load_policy(random_model_v2), clock=lambda: clock[0])
    base = reference_request()
    # client "walker" sees the obstacles come closer over 0.4 s; client "fresh" sends only the last frame
    for k, dx in enumerate((6, 3, 0)):
        moving = handler.compute(shifted_request(base, dx, 10.0 + 0.2 * k), client="walker")
    fresh = handler.compute(shifted_request(base, 0, 10.4), client="fresh")
    assert moving.success and fresh.success
    assert (moving.linear_velocity, moving.angular_velocity) != pytest.approx((fresh.linear_velocity, fresh.angular_velocity), abs=1e-7)
    # after a gap the walker's history starts over: its answer equals the fresh one
    again = handler.compute(shifted_request(base, 0, 20.0), client="walker")
    assert (again.linear_velocity, again.angular_velocity) == pytest.approx((fresh.linear_velocity, fresh.angular_velocity), abs=1e-6)


def test_stamp_zero_uses_the_handler_clock_and_a_negative_stamp_is_refused(random_model_v2: Path, clock: list[float]) -> None:
    handler = SacCommandHandler(load_policy(random_model_v2), clock=lambda: clock[0])
    assert handler.compute(reference_request(), client="c").success
    assert handler.history_of("c")._frames[-1].stamp == 100.0
    bad = reference_request()
    bad.stamp = -1.0
    reply = handler.compute(bad)
    assert not reply.success and "stamp must be >= 0" in reply.error_message


def test_silent_clients_are_forgotten(random_model_v2: Path, clock: list[float]) -> None:
    handler = SacCommandHandler(load_policy(random_model_v2), clock=lambda: clock[0], client_timeout=30.0)
    handler.compute(reference_request(), client="old")
    clock[0] += 31.0
    handler.compute(reference_request(), client="new")
    assert set(handler._histories) == {"new"}


def test_ros_caller_id_separates_clients(random_model_v2: Path) -> None:
    handler = SacCommandHandler(load_policy(random_model_v2))
    request = reference_request()
    request._connection_header = {"callerid": "/move_base"}
    assert handler.compute(request).success
    assert "/move_base" in handler._histories
