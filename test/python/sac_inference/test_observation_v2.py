"""The polar-v2 observation: stacked cost frames that show motion, and the frame history behind them."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import POLAR_V2_SPEC

from hlp_common.costmap import Costmap
from hlp_common.costs import FREE_SPACE, LETHAL_OBSTACLE
from hlp_common.inflation import InflationParams, inflate
from sac_inference.frame_history import FrameHistory, HistoryLimits
from sac_inference.observation import POLAR_V1, POLAR_V2, PolarSpec, build_observation

RES = 0.05
SIZE = 120  # 6 m x 6 m, robot at the centre (0, 0)
ORIGIN = -SIZE * RES / 2


def disc_costmap(x: float, y: float, radius: float = 0.25) -> Costmap:
    """Local costmap with one inflated disc at (x, y) (robot-centred window)."""
    centres = ORIGIN + (np.arange(SIZE) + 0.5) * RES
    lethal = (centres[None, :] - x) ** 2 + (centres[:, None] - y) ** 2 <= radius**2
    raw = np.where(lethal, LETHAL_OBSTACLE, FREE_SPACE).astype(np.uint8)
    return Costmap(inflate(raw, RES, InflationParams(0.22)), RES, ORIGIN, ORIGIN)


def observe_sequence(xs: list[float], spec: PolarSpec = POLAR_V2_SPEC) -> np.ndarray:
    """Image of the last of a sequence of frames, 0.2 s apart, with a disc at x = xs[k] ahead of a robot at the origin."""
    history = FrameHistory(spec)
    image = None
    for k, x in enumerate(xs):
        costmap = disc_costmap(x, 0.0)
        past = history.observe(0.2 * k, costmap, (0.0, 0.0, 0.0))
        image = build_observation(costmap, (0.0, 0.0, 0.0), (2.5, 0.0), (0.0, 0.0), spec, past).image
    return image


def disc_column(channel: np.ndarray, row: int) -> int:
    """Nearest range column of the heading row whose cost is lethal."""
    return int(np.nonzero(channel[row] >= 1.0)[0][0])


def test_spec_versions_and_shapes() -> None:
    assert PolarSpec().version == POLAR_V1 and PolarSpec().image_shape == (2, 48, 30)
    assert POLAR_V2_SPEC.version == POLAR_V2 and POLAR_V2_SPEC.image_shape == (4, 48, 30)
    with pytest.raises(ValueError, match="history_frames"):
        PolarSpec(history_frames=0)
    with pytest.raises(ValueError, match="frame_interval"):
        PolarSpec(history_frames=3, frame_interval=0.0)


def test_disc_moving_towards_and_away_give_different_observations() -> None:
    """Golden case: the same last frame (disc 1.5 m ahead) reached by a disc walking at the robot or away from it."""
    towards = observe_sequence([2.1, 1.8, 1.5])  # 1.5 m/s towards the robot
    away = observe_sequence([0.9, 1.2, 1.5])  # 1.5 m/s away
    row = POLAR_V2_SPEC.heading_row
    # The current frame and the goal are identical; only the history channels tell the motion apart.
    np.testing.assert_array_equal(towards[0], away[0])
    np.testing.assert_array_equal(towards[1], away[1])
    assert not np.array_equal(towards[2:], away[2:])
    now = disc_column(towards[0], row)
    # Walking at the robot: 0.2 s and 0.4 s ago the disc's near edge was 0.3 m and 0.6 m farther.
    assert disc_column(towards[2], row) == now + 3
    assert disc_column(towards[3], row) == now + 6
    assert disc_column(away[2], row) == now - 3
    assert disc_column(away[3], row) == now - 6
    # A single polar-v1 frame cannot tell them apart.
    v1 = PolarSpec()
    costmap = disc_costmap(1.5, 0.0)
    a = build_observation(costmap, (0.0, 0.0, 0.0), (2.5, 0.0), (0.0, 0.0), v1).image
    np.testing.assert_array_equal(a, towards[:2])


def test_first_two_channels_are_the_polar_v1_image() -> None:
    costmap = disc_costmap(1.0, 0.4)
    pose, goal, velocity = (0.1, -0.2, 0.7), (1.5, 1.0), (0.2, -0.1)
    v1 = build_observation(costmap, pose, goal, velocity, PolarSpec())
    v2 = build_observation(costmap, pose, goal, velocity, POLAR_V2_SPEC, (costmap, costmap))
    np.testing.assert_array_equal(v2.image[:2], v1.image)
    np.testing.assert_array_equal(v2.image[2], v1.image[0])
    np.testing.assert_array_equal(v2.vector, v1.vector)


def test_past_frames_are_sampled_around_the_current_pose() -> None:
    """A static obstacle looks the same in every channel while the robot drives: only motion of the obstacle shows."""
    spec = POLAR_V2_SPEC
    history = FrameHistory(spec)
    static = disc_costmap(1.5, 0.5)
    for k, x in enumerate([0.0, 0.1, 0.2]):
        pose = (x, 0.0, 0.05 * k)
        past = history.observe(0.2 * k, static, pose)
        image = build_observation(static, pose, (2.5, 0.0), (0.5, 0.25), spec, past).image
    np.testing.assert_array_equal(image[2], image[0])
    np.testing.assert_array_equal(image[3], image[0])


def test_wrong_number_of_past_frames_is_an_error() -> None:
    costmap = disc_costmap(1.0, 0.0)
    with pytest.raises(ValueError, match="polar-v1 needs 0 past costmaps"):
        build_observation(costmap, (0.0, 0.0, 0.0), (1.0, 0.0), (0.0, 0.0), PolarSpec(), (costmap,))
    with pytest.raises(ValueError, match="polar-v2 needs 2 past costmaps"):
        build_observation(costmap, (0.0, 0.0, 0.0), (1.0, 0.0), (0.0, 0.0), POLAR_V2_SPEC, (costmap,))


def frames(history: FrameHistory, stamps: list[float], xs: list[float] | None = None) -> list[tuple[Costmap, ...]]:
    """Observe one distinct costmap per stamp; returns each call's past frames."""
    xs = xs or [0.0] * len(stamps)
    return [history.observe(t, marker(i), (x, 0.0, 0.0)) for i, (t, x) in enumerate(zip(stamps, xs))]


def marker(i: int) -> Costmap:
    """A costmap whose identity is frame i (its cell (0, 0) holds i)."""
    costs = np.zeros((4, 4), dtype=np.uint8)
    costs[0, 0] = i
    return Costmap(costs, RES, 0.0, 0.0)


def ids(past: tuple[Costmap, ...]) -> list[int]:
    return [int(c.costs[0, 0]) for c in past]


def test_history_picks_the_frames_one_and_two_intervals_back() -> None:
    history = FrameHistory(POLAR_V2_SPEC)
    out = frames(history, [0.0, 0.2, 0.4, 0.6, 0.8])
    assert ids(out[0]) == [0, 0]  # no earlier frame: the current one stands in
    assert ids(out[1]) == [0, 0]  # only one earlier frame: it serves both lags
    assert [ids(p) for p in out[2:]] == [[1, 0], [2, 1], [3, 2]]
    assert len(history) <= 4  # old frames are dropped


def test_history_at_a_faster_request_rate_picks_nearest_frames() -> None:
    history = FrameHistory(POLAR_V2_SPEC)
    out = frames(history, [0.1 * k for k in range(8)])
    assert ids(out[-1]) == [5, 3]  # t = 0.7: frames at 0.5 and 0.3 s


@pytest.mark.parametrize(
    ("stamps", "xs", "resolution_change"),
    [
        ([0.0, 0.2, 0.4, 1.2], None, False),  # gap of 0.8 s > max_gap 0.5 s
        ([0.0, 0.2, 0.4, 0.3], None, False),  # clock went back
        ([0.0, 0.2, 0.4, 0.6], [0.0, 0.05, 0.1, 1.5], False),  # robot jumped 1.4 m
        ([0.0, 0.2, 0.4, 0.6], None, True),  # new costmap resolution
    ],
)
def test_history_starts_over_when_frames_do_not_continue(stamps, xs, resolution_change) -> None:
    history = FrameHistory(POLAR_V2_SPEC, HistoryLimits(max_gap=0.5, max_jump=1.0))
    frames(history, stamps[:-1], (xs or [0.0] * len(stamps))[:-1])
    last = marker(9)
    if resolution_change:
        last = dataclasses.replace(last, resolution=0.1)
    past = history.observe(stamps[-1], last, ((xs or [0.0] * len(stamps))[-1], 0.0, 0.0))
    assert ids(past) == [9, 9]
    assert history.resets == 1


def test_polar_v1_history_keeps_nothing() -> None:
    history = FrameHistory(PolarSpec())
    assert frames(history, [0.0, 0.2]) == [(), ()]
    assert len(history) == 0


def test_history_rejects_non_finite_stamps() -> None:
    with pytest.raises(ValueError, match="finite"):
        FrameHistory(POLAR_V2_SPEC).observe(float("nan"), marker(0), (0.0, 0.0, 0.0))
