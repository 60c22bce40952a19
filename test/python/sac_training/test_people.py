"""People of the hand-over scenarios: timetables, stops, and placement relative to the path."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sac_training.people import PeopleParams, Walker, draw_walkers, walk_polyline

STRAIGHT = np.stack([np.linspace(0.0, 8.0, 81), np.zeros(81)], axis=1)


def test_walker_follows_its_polyline_at_its_speed() -> None:
    walker = Walker(0.25, walk_polyline(np.array([[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]]), 1.0, start_time=2.0))
    assert walker.position(0.0) == (0.0, 0.0)  # standing before it starts
    assert walker.position(2.0) == pytest.approx((0.0, 0.0))
    assert walker.position(3.5) == pytest.approx((1.5, 0.0))
    assert walker.position(6.0) == pytest.approx((3.0, 1.0))
    assert walker.position(100.0) == pytest.approx((3.0, 4.0))  # stays at the end
    assert walker.speed(3.0) == pytest.approx(1.0) and walker.speed(100.0) == 0.0


def test_walker_stops_and_walks_on() -> None:
    # stops 2 m along for 1.5 s, then walks on at 0.8 m/s
    walker = Walker(0.2, walk_polyline(np.array([[0.0, 0.0], [5.0, 0.0]]), 0.8, start_time=0.0, pause=(2.0, 1.5)))
    assert walker.position(2.5) == pytest.approx((2.0, 0.0))
    assert walker.position(3.0) == pytest.approx((2.0, 0.0))
    assert walker.position(3.9) == pytest.approx((2.0, 0.0))
    assert walker.speed(3.5) == 0.0
    assert walker.position(4.0 + 1.0) == pytest.approx((2.8, 0.0))
    assert walker.speed(4.5) == pytest.approx(0.8)


def test_bad_speed_is_refused() -> None:
    with pytest.raises(ValueError, match="walking speed must be > 0"):
        walk_polyline(STRAIGHT, 0.0, 0.0)


def draw_many(params: PeopleParams, count: int = 200) -> list[Walker]:
    walkers: list[Walker] = []
    for seed in range(count):
        walkers += draw_walkers(np.random.default_rng(seed), params, STRAIGHT, (0.0, 0.0), 1.0)
    return walkers


def test_drawn_people_walk_at_0_5_to_1_6_m_s_in_every_kind_and_some_stop() -> None:
    walkers = draw_many(PeopleParams())
    kinds = {w.kind for w in walkers}
    assert kinds == {"head_on", "crossing", "overtaking"}
    speeds = [math.hypot(leg.vx, leg.vy) for w in walkers for leg in w.legs if leg.vx or leg.vy]
    assert min(speeds) >= 0.5 - 1e-9 and max(speeds) <= 1.6 + 1e-9
    stopping = [w for w in walkers if any(leg.vx == 0 and leg.vy == 0 and leg.duration > 0 for leg in w.legs)]
    assert 0.2 < len(stopping) / len(walkers) < 0.6
    # several at once
    counts = [len(draw_walkers(np.random.default_rng(s), PeopleParams(), STRAIGHT, (0.0, 0.0), 1.0)) for s in range(100)]
    assert max(counts) == 3 and min(counts) == 0


def test_head_on_people_come_towards_the_robot_along_the_path() -> None:
    for w in [w for w in draw_many(PeopleParams()) if w.kind == "head_on"][:40]:
        x0, _y0 = w.position(0.0)
        later = w.legs[-1].start_time
        x1, _y1 = w.position(later)
        assert x1 < x0  # walks back along the path, towards the robot's start
        assert all(abs(leg.y) <= 0.3 + 1e-9 for leg in w.legs)  # within 0.3 m of the path


def test_crossing_people_cross_the_path_ahead_of_the_robot() -> None:
    crossing = [w for w in draw_many(PeopleParams()) if w.kind == "crossing"]
    assert crossing
    for w in crossing:
        ys = [w.position(t)[1] for t in np.linspace(0, 60, 601)]
        assert min(ys) < 0.0 < max(ys)  # from one side of the path to the other
        sides = np.sign(ys)
        k = int(np.nonzero(sides != sides[0])[0][0])
        x_cross = w.position(k * 0.1)[0]
        assert 1.0 <= x_cross <= 6.5


def test_overtaking_people_start_behind_and_pass_beside_the_robot() -> None:
    overtaking = [w for w in draw_many(PeopleParams()) if w.kind == "overtaking"]
    assert overtaking
    for w in overtaking:
        x0, y0 = w.position(0.0)
        assert x0 < 0.0 and 0.65 - 1e-6 <= abs(y0) <= 0.9 + 1e-6
        assert max(math.hypot(leg.vx, leg.vy) for leg in w.legs) >= 1.0
        assert w.position(60.0)[0] > 7.0


def test_walkers_never_start_on_the_robot() -> None:
    params = PeopleParams()
    for w in draw_many(params):
        x, y = w.position(0.0)
        assert math.hypot(x, y) >= w.radius + params.start_clearance - 1e-9


def test_difficulty_zero_has_no_people_and_walls_can_forbid_crossing() -> None:
    assert draw_walkers(np.random.default_rng(1), PeopleParams(), STRAIGHT, (0.0, 0.0), 0.0) == ()
    for seed in range(60):
        walkers = draw_walkers(np.random.default_rng(seed), PeopleParams(), STRAIGHT, (0.0, 0.0), 1.0, crossing_allowed=False, overtaking_allowed=False)
        assert all(w.kind == "head_on" for w in walkers)
