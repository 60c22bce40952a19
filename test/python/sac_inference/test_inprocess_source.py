"""The in-process SAC source: the service's answers without the transport, errors as replies."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest
from sac_test_support.reference_request import reference_command, reference_costmap, reference_request

from sac_inference.inprocess_source import InProcessSacSource, command_request
from sac_inference.policy import load_policy

RESOLUTION = 0.05
ORIGIN = (-3.0, -3.0)
POSE = (0.0, 0.0, 0.1)
GOAL = (2.0, -0.3)
VELOCITY = (0.3, 0.0)


@pytest.fixture(scope="module")
def source(random_model: Path) -> InProcessSacSource:
    return InProcessSacSource(load_policy(random_model))


def test_request_carries_the_service_fields() -> None:
    costs = reference_costmap()
    request = command_request(costs, RESOLUTION, ORIGIN, POSE, GOAL, VELOCITY)
    expected = reference_request()
    assert bytes(np.asarray(request.costmap_data, dtype=np.uint8)) == expected.costmap_data
    for name in ("costmap_width", "costmap_height", "costmap_resolution", "costmap_origin_x", "costmap_origin_y",
                 "robot_x", "robot_y", "robot_yaw", "goal_x", "goal_y", "current_linear_velocity",
                 "current_angular_velocity"):
        assert getattr(request, name) == pytest.approx(getattr(expected, name)), name


def test_answer_is_the_services_answer(source: InProcessSacSource) -> None:
    reply = source(reference_costmap(), RESOLUTION, ORIGIN, POSE, GOAL, VELOCITY)
    assert reply.success, reply.error_message
    v, w = reference_command(source.handler.policy)
    assert reply.linear_velocity == pytest.approx(v, abs=1e-6)
    assert reply.angular_velocity == pytest.approx(w, abs=1e-6)
    assert reply.model_id == source.model_id
    assert source.handler.compute(reference_request()).linear_velocity == pytest.approx(reply.linear_velocity)


@pytest.mark.parametrize(
    ("arguments", "words"),
    [
        ({"goal": (9.0, 0.0)}, "goal (9.000, 0.000) lies outside the costmap"),
        ({"pose": (math.nan, 0.0, 0.0)}, "robot_x must be finite"),
        ({"velocity": (0.2, math.inf)}, "current_angular_velocity must be finite"),
        ({"resolution": 0.0}, "costmap_resolution must be > 0"),
        ({"costs": np.zeros(10, dtype=np.uint8)}, "malformed request: costs must be a 2-D"),
        ({"pose": (0.0, 0.0)}, "malformed request: pose must have 3 values"),
    ],
)
def test_bad_queries_get_failure_replies(source: InProcessSacSource, arguments: dict, words: str) -> None:
    query = {"costs": reference_costmap(), "resolution": RESOLUTION, "origin": ORIGIN, "pose": POSE, "goal": GOAL,
             "velocity": VELOCITY}
    query.update(arguments)
    failures = source.failures
    reply = source.compute(**query)
    assert not reply.success
    assert words in reply.error_message
    assert (reply.linear_velocity, reply.angular_velocity) == (0.0, 0.0)
    assert source.failures == failures + 1
    assert source.last_error == reply.error_message


def test_non_finite_policy_output_is_a_failure_reply(source: InProcessSacSource) -> None:
    broken = InProcessSacSource(copy.copy(source.handler.policy))
    broken.handler.policy.command = lambda _observation: (math.nan, 0.0)
    reply = broken(reference_costmap(), RESOLUTION, ORIGIN, POSE, GOAL, VELOCITY)
    assert not reply.success
    assert "non-finite command" in reply.error_message


def test_shipped_model_loads_by_default() -> None:
    source = InProcessSacSource()
    assert source.model_id == source.handler.policy.card["model_id"]
    reply = source(reference_costmap(), RESOLUTION, ORIGIN, POSE, GOAL, VELOCITY)
    assert reply.success and np.isfinite([reply.linear_velocity, reply.angular_velocity]).all()
