"""Fuzzing the SAC service request handler: it never raises, fails only with a named problem, and
every successful answer is a finite command. With the shipped polar-v1 model, and with a
random-weight polar-v2 model fed sequences of requests (its per-client frame history: gaps,
clocks going back, jumps, resolution changes)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import event, given
from hypothesis import strategies as st
from strategies import cost_grids, resolutions, wild_floats

from sac_inference.env import EnvConfig
from sac_inference.export import save_torchscript, write_card
from sac_inference.networks import ActorHead, DeterministicActor, PolarEncoder
from sac_inference.observation import VECTOR_SIZE
from sac_inference.policy import load_policy, sha256_of
from sac_inference.service_handler import CommandRequest, SacCommandHandler

MODEL = Path(__file__).resolve().parents[3] / "sac_inference" / "models" / "sacplanner_polar_v1.pt"

# numpy's overflow and invalid-cast warnings mean undefined values were computed: fail on them.
pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")


@pytest.fixture(scope="module")
def handler() -> SacCommandHandler:
    return SacCommandHandler(load_policy(MODEL))


@pytest.fixture(scope="module")
def handler_v2(tmp_path_factory: pytest.TempPathFactory) -> SacCommandHandler:
    """A handler with a random-weight polar-v2 model (3 cost frames)."""
    import torch

    config = EnvConfig().with_history_frames(3)
    torch.manual_seed(0)
    actor = DeterministicActor(PolarEncoder(config.polar.image_shape, feature_dim=16), ActorHead(16, VECTOR_SIZE, 2, 32),
                               torch.from_numpy(config.limits.action_scale()), torch.from_numpy(config.limits.action_bias())).eval()
    path = tmp_path_factory.mktemp("model_v2") / "fuzz_actor_v2.pt"
    save_torchscript(actor, path, config.polar)
    sha = sha256_of(path)
    write_card({"model_id": f"fuzz-{sha[:8]}", "file": path.name, "sha256": sha,
                "observation_version": config.polar.version, "polar_spec": config.polar.to_dict()}, path)
    return SacCommandHandler(load_policy(path), clock=lambda: 1000.0)


junk = st.one_of(st.none(), st.text(max_size=5), st.lists(st.integers(), max_size=3), st.booleans(), st.binary(max_size=4),
                st.integers(), st.just(10**400))
sizes = st.one_of(st.integers(-2, 64), st.integers(), wild_floats(64.0), junk)


FIELDS = ("costmap_data", "costmap_width", "costmap_height", "costmap_resolution", "costmap_origin_x", "costmap_origin_y",
          "robot_x", "robot_y", "robot_yaw", "goal_x", "goal_y", "current_linear_velocity", "current_angular_velocity",
          "stamp", "observation_version")


@st.composite
def requests(draw) -> CommandRequest:
    """A well-formed request, one with a single wild field, or one whose every field may be wild or junk."""
    mode = draw(st.sampled_from(["valid", "one_wild", "all_wild"]))
    bad = draw(st.sampled_from(FIELDS)) if mode == "one_wild" else None

    def pick(name: str, plausible: st.SearchStrategy, wild: st.SearchStrategy):
        return draw(wild if mode == "all_wild" or name == bad else plausible)

    grid = draw(cost_grids(64))
    height, width = grid.shape
    data = pick("costmap_data", st.sampled_from([grid.tobytes(), grid.ravel().tolist()]), st.one_of(
        st.just(grid.tobytes()[:-1]),
        st.lists(st.integers(-300, 300), max_size=width * height + 1),
        st.lists(wild_floats(), max_size=8),
        junk,
    ))
    resolution = pick("costmap_resolution", st.floats(0.02, 0.2), st.one_of(resolutions(), junk))
    good_resolution = resolution if isinstance(resolution, float) and math.isfinite(resolution) and resolution > 0 else 0.05
    half_x, half_y = width * good_resolution / 2, height * good_resolution / 2

    def inside(half: float) -> st.SearchStrategy[float]:
        return st.floats(-0.99 * half, 0.99 * half)

    return CommandRequest(
        costmap_data=data,
        costmap_width=pick("costmap_width", st.just(width), sizes),
        costmap_height=pick("costmap_height", st.just(height), sizes),
        costmap_resolution=resolution,
        costmap_origin_x=pick("costmap_origin_x", st.just(-half_x), st.one_of(wild_floats(10.0), junk)),
        costmap_origin_y=pick("costmap_origin_y", st.just(-half_y), st.one_of(wild_floats(10.0), junk)),
        robot_x=pick("robot_x", inside(half_x), st.one_of(wild_floats(3.0), junk)),
        robot_y=pick("robot_y", inside(half_y), st.one_of(wild_floats(3.0), junk)),
        robot_yaw=pick("robot_yaw", st.floats(-math.pi, math.pi), st.one_of(wild_floats(math.pi), junk)),
        goal_x=pick("goal_x", inside(half_x), st.one_of(wild_floats(3.0), junk)),
        goal_y=pick("goal_y", inside(half_y), st.one_of(wild_floats(3.0), junk)),
        current_linear_velocity=pick("current_linear_velocity", st.floats(-0.2, 0.6), st.one_of(wild_floats(1.0), junk)),
        current_angular_velocity=pick("current_angular_velocity", st.floats(-1.5, 1.5), st.one_of(wild_floats(2.0), junk)),
        stamp=pick("stamp", st.one_of(st.just(0.0), st.floats(0.0, 2000.0)), st.one_of(wild_floats(100.0), junk)),
        observation_version=pick("observation_version", st.sampled_from(["", "polar-v1", "polar-v2"]),
                                 st.one_of(st.just("polar-v9"), junk)),
    )


def check_reply(handler: SacCommandHandler, reply) -> None:
    assert math.isfinite(reply.inference_time_s) and reply.inference_time_s >= 0
    assert reply.model_id == handler.policy.model_id
    event("answered" if reply.success else "refused")  # the share of each shows in --hypothesis-show-statistics
    if reply.success:
        assert reply.error_message == ""
        assert math.isfinite(reply.linear_velocity) and math.isfinite(reply.angular_velocity)
        limits = np.abs([reply.linear_velocity, reply.angular_velocity])
        assert (limits < 10.0).all(), reply
    else:
        assert reply.error_message, "a failed reply must say why"
        assert not reply.error_message.startswith("internal error"), reply.error_message
        assert (reply.linear_velocity, reply.angular_velocity) == (0.0, 0.0)


@given(request=requests())
def test_handler_answers_every_request(handler: SacCommandHandler, request: CommandRequest) -> None:
    check_reply(handler, handler.compute(request))


@given(sequence=st.lists(requests(), min_size=1, max_size=5), client=st.sampled_from(["a", "b", ""]))
def test_polar_v2_handler_answers_every_request_of_a_sequence(handler_v2: SacCommandHandler, sequence, client) -> None:
    for request in sequence:
        check_reply(handler_v2, handler_v2.compute(request, client=client))
