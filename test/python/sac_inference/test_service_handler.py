"""Service request handling: answers match the in-process policy, bad requests get clear errors."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest
from sac_test_support.reference_request import reference_command, reference_request

from sac_inference.policy import load_policy
from sac_inference.service_handler import SacCommandHandler


@pytest.fixture(scope="module")
def handler(random_model: Path) -> SacCommandHandler:
    return SacCommandHandler(load_policy(random_model))


def test_valid_request_matches_in_process_policy(handler: SacCommandHandler) -> None:
    request = reference_request()
    reply = handler.compute(request)
    assert reply.success, reply.error_message
    assert reply.error_message == ""
    v, w = reference_command(handler.policy, request)
    assert reply.linear_velocity == pytest.approx(v, abs=1e-6)
    assert reply.angular_velocity == pytest.approx(w, abs=1e-6)
    assert reply.model_id == handler.policy.model_id
    assert reply.inference_time_s > 0


def test_cost_values_as_a_list_are_accepted(handler: SacCommandHandler) -> None:
    request = reference_request()
    as_list = copy.copy(request)
    as_list.costmap_data = list(request.costmap_data)
    assert handler.compute(as_list).linear_velocity == pytest.approx(handler.compute(request).linear_velocity)


def test_answer_depends_on_the_costmap(handler: SacCommandHandler) -> None:
    request = reference_request()
    free = copy.copy(request)
    free.costmap_data = bytes(len(request.costmap_data))
    a, b = handler.compute(request), handler.compute(free)
    assert a.success and b.success
    assert (a.linear_velocity, a.angular_velocity) != (b.linear_velocity, b.angular_velocity)


def modified(**changes):
    request = reference_request()
    for name, value in changes.items():
        setattr(request, name, value)
    return request


@pytest.mark.parametrize(
    ("request_changes", "words"),
    [
        ({"costmap_data": bytes(100)}, "costmap_data has 100 values but costmap_width * costmap_height = 120 * 120 = 14400"),
        ({"costmap_width": 119}, "costmap_data has 14400 values"),
        ({"costmap_width": 0}, "costmap size must be positive"),
        ({"costmap_resolution": 0.0}, "costmap_resolution must be > 0"),
        ({"costmap_resolution": -0.05}, "costmap_resolution must be > 0"),
        ({"costmap_resolution": math.nan}, "costmap_resolution must be finite"),
        ({"costmap_origin_x": math.inf}, "costmap_origin_x must be finite"),
        ({"robot_x": math.nan}, "robot_x must be finite"),
        ({"robot_y": math.nan}, "robot_y must be finite"),
        ({"robot_yaw": math.nan}, "robot_yaw must be finite"),
        ({"goal_x": math.nan}, "goal_x must be finite"),
        ({"goal_y": math.inf}, "goal_y must be finite"),
        ({"current_linear_velocity": math.nan}, "current_linear_velocity must be finite"),
        ({"goal_x": 3.5}, "goal (3.500, -0.300) lies outside the costmap"),
        ({"robot_x": -3.01}, "robot position (-3.010, 0.000) lies outside the costmap"),
        ({"costmap_data": [300] * 14400}, "values must be in [0, 255]"),
        ({"costmap_data": [0.5] * 14400}, "flat sequence of integers"),
        ({"robot_x": "left"}, "robot_x is not a number"),
    ],
)
def test_bad_requests_get_error_replies(handler: SacCommandHandler, request_changes: dict, words: str) -> None:
    reply = handler.compute(modified(**request_changes))
    assert not reply.success
    assert words in reply.error_message
    assert (reply.linear_velocity, reply.angular_velocity) == (0.0, 0.0)
    assert reply.model_id == handler.policy.model_id


def test_policy_failure_becomes_an_error_reply(handler: SacCommandHandler) -> None:
    broken = SacCommandHandler(copy.copy(handler.policy))

    def explode(_observation):
        raise RuntimeError("boom")

    broken.policy.command = explode
    reply = broken.compute(reference_request())
    assert not reply.success
    assert "internal error: RuntimeError: boom" in reply.error_message


def test_handle_fills_the_response_type(handler: SacCommandHandler) -> None:
    class Response:
        def __init__(self, **fields):
            self.fields = fields

    response = handler.handle(reference_request(), Response)
    assert set(response.fields) == {"success", "error_message", "linear_velocity", "angular_velocity", "inference_time_s", "model_id"}
    assert response.fields["success"] is True
    assert np.isfinite(response.fields["linear_velocity"])
