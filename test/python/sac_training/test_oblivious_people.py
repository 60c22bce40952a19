"""People that do not yield: which are drawn, that they never wait for the robot, and that the default is unchanged."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from sac_inference.env import EnvConfig, SacPlannerEnv
from sac_inference.evaluation import Purpose, reset_episode
from sac_inference.observation import goal_in_robot_frame
from sac_training.avoidability import CarefulRobot, run
from sac_training.avoidability import main as avoidability_main
from sac_training.handover_env import HandoverEnv, handover_params
from sac_training.handover_world import HandoverWorld, WorldGenerator, WorldParams
from sac_training.people import PeopleParams, Walker, draw_walkers, walk_polyline

GOLDEN = Path(__file__).parent / "data" / "default_people_trajectories.json"
STRAIGHT = np.stack([np.linspace(0.0, 8.0, 81), np.zeros(81)], axis=1)
OBLIVIOUS = PeopleParams(oblivious_fraction=1.0)
CONFIG = EnvConfig(scenarios="handover")
LIMITS = CONFIG.limits
STOP = LIMITS.action_from_command(np.zeros(2, dtype=np.float32))
GEN = WorldGenerator(WorldParams())


def draw_many(params: PeopleParams, count: int = 300) -> list[Walker]:
    walkers: list[Walker] = []
    for seed in range(count):
        walkers += draw_walkers(np.random.default_rng(seed), params, STRAIGHT, (0.0, 0.0), 1.0)
    return walkers


def route_points(walker: Walker, step: float = 0.05) -> np.ndarray:
    end = walker.legs[-1].start_time + walker.legs[-1].duration
    return np.array([walker.position(t) for t in np.arange(0.0, end + step, step)])


def test_only_head_on_and_crossing_walkers_are_oblivious_and_none_comes_near_the_start() -> None:
    walkers = draw_many(OBLIVIOUS)
    oblivious = [w for w in walkers if w.oblivious]
    assert {w.kind for w in oblivious} == {"head_on", "crossing"}
    assert not any(w.oblivious for w in walkers if w.kind == "overtaking")
    assert len(oblivious) > 0.5 * sum(w.kind != "overtaking" for w in walkers)
    for w in oblivious:
        distance = np.min(np.hypot(*route_points(w).T))
        assert distance >= w.radius + OBLIVIOUS.oblivious_clearance - 1e-9
    assert not any(w.oblivious for w in draw_many(PeopleParams(), 100))


def test_oblivious_head_on_walkers_stop_for_good_on_the_plan_before_the_robot_gets_there() -> None:
    p = OBLIVIOUS
    head_on = [w for w in draw_many(p) if w.oblivious and w.kind == "head_on"]
    assert len(head_on) > 50
    for w in head_on:
        last = w.legs[-1]
        arrival = last.start_time + last.duration
        stop = w.position(arrival)
        assert w.position(arrival + 100.0) == pytest.approx(stop)  # stands there for good
        assert abs(stop[1]) <= p.oblivious_lateral + 1e-9  # on the plan
        assert p.oblivious_stop_min - 1e-9 <= stop[0] <= 8.0 - w.radius - p.goal_margin + 1e-9
        # the robot, at the speed the timing assumes, is still short of the stop when the walker gets there
        assert p.robot_speed_guess * arrival <= stop[0] - p.oblivious_short_min + 1e-6 or arrival == pytest.approx(0.5)
        assert all(leg.vx < 0 for leg in w.legs)  # walks at the robot all the way


def test_oblivious_crossing_walkers_have_left_the_robots_way_before_it_gets_there() -> None:
    p = OBLIVIOUS
    crossing = [w for w in draw_many(p) if w.oblivious and w.kind == "crossing"]
    assert len(crossing) > 30
    for w in crossing:
        band = w.radius + p.robot_circumscribed
        leg = w.legs[0]
        # where its line crosses the plan (y = 0)
        cross_x = leg.x - leg.y * leg.vx / leg.vy
        sin_angle = abs(leg.vy) / math.hypot(leg.vx, leg.vy)
        for t in np.arange(0.0, 40.0, 0.05):
            _x, y = w.position(t)
            if abs(y) < band:  # in the robot's way
                assert p.robot_speed_guess * t <= cross_x - band / sin_angle - p.oblivious_short_min + 1e-6


def test_oblivious_fraction_must_be_a_share() -> None:
    with pytest.raises(ValueError, match="oblivious_fraction must be in"):
        PeopleParams(oblivious_fraction=1.5)


def open_world(walkers) -> HandoverWorld:
    known = np.zeros((GEN.cells, GEN.cells), dtype=bool)
    GEN._border(known)
    start, goal = np.array([3.0, 6.4]), np.array([9.0, 6.4])
    plan = GEN.plan(known, start, goal)
    return HandoverWorld("open", known.copy(), known, 0.05, plan, (3.0, 6.4, 0.0), (9.0, 6.4), tuple(walkers))


def test_oblivious_walkers_never_pause_for_the_robot_while_yielding_ones_do() -> None:
    route = np.array([[6.0, 6.4], [0.5, 6.4]])
    yielding = HandoverEnv(CONFIG)
    yielding.load_world(open_world([Walker(0.25, walk_polyline(route, 1.2, 0.0))]))
    oblivious = HandoverEnv(CONFIG)
    walker = Walker(0.25, walk_polyline(route, 1.2, 0.0), "head_on", oblivious=True)
    oblivious.load_world(open_world([walker]))
    hit = False
    for _ in range(15):
        _, _, terminated, _, _ = yielding.step(STOP)
        assert not terminated
        if not hit:
            _, _, hit, _, info = oblivious.step(STOP)
            assert oblivious.walk_clock[0] == pytest.approx(oblivious.time)  # never held
            assert tuple(oblivious.discs()[0][0]) == pytest.approx(walker.position(oblivious.time))
    assert hit and info["collision"]
    assert yielding.walk_clock[0] < yielding.time - 0.5  # held for the robot


def test_an_oblivious_walker_crossing_ahead_of_a_standing_robot_walks_past_unchanged() -> None:
    walker = Walker(0.25, walk_polyline(np.array([[4.5, 4.0], [4.5, 9.0]]), 1.0, 0.0), "crossing", oblivious=True)
    env = HandoverEnv(CONFIG)
    env.load_world(open_world([walker]))
    for _ in range(30):
        _, _, terminated, _, _ = env.step(STOP)
        assert not terminated
    assert tuple(env.discs()[0][0]) == pytest.approx(walker.position(env.time))


def test_the_environment_options_reach_the_walkers_and_the_goal_rule() -> None:
    config = dataclasses.replace(CONFIG, handover_oblivious_fraction=0.7, handover_goal_rules=("visible",))
    params = handover_params(config)
    assert params.world.people.oblivious_fraction == 0.7
    assert params.goal_rule == "visible"
    env = HandoverEnv(config)
    reset_episode(env, Purpose.EVALUATION, 11, 0)
    assert env.goal_rule == "visible" and env.params.world.people.oblivious_fraction == 0.7
    mixed = handover_params(dataclasses.replace(CONFIG, handover_goal_rules=("first_free", "visible")))
    assert (mixed.goal_rule, mixed.goal_rule_mix) == ("mixed", ("first_free", "visible"))
    drawn = set()
    env = HandoverEnv(dataclasses.replace(CONFIG, handover_goal_rules=("first_free", "visible")))
    for i in range(8):
        reset_episode(env, Purpose.EVALUATION, 11, i)
        drawn.add(env.goal_rule)
    assert drawn == {"first_free", "visible"}
    with pytest.raises(ValueError, match="goal_rule_mix"):
        HandoverEnv(CONFIG, params=dataclasses.replace(params, goal_rule_mix=("nearest",)))


def test_oblivious_episodes_hold_oblivious_walkers() -> None:
    env = HandoverEnv(dataclasses.replace(CONFIG, handover_oblivious_fraction=1.0))
    kinds = []
    for i in range(12):
        reset_episode(env, Purpose.EVALUATION, 11, i)
        kinds += [(w.kind, w.oblivious) for w in env.world.walkers]
    assert ("head_on", True) in kinds and ("overtaking", True) not in kinds


def test_a_standing_robot_is_never_hit_by_oblivious_walkers_but_is_by_walkers_that_ignore_it() -> None:
    # Short episodes (15 s) of the evaluation stream: the walkers meet the robot within that time.
    env = HandoverEnv(dataclasses.replace(CONFIG, handover_oblivious_fraction=1.0))
    env.params = dataclasses.replace(env.params, max_steps=75)
    result = run(env, "still", 12, 11)
    assert result.oblivious >= 5 and result.person_collisions == 0 and result.other_collisions == 0
    reckless = HandoverEnv(CONFIG)
    reckless.params = dataclasses.replace(reckless.params, yield_gap=-1.0, max_steps=75)
    assert run(reckless, "still", 12, 11).person_collisions > 0


def test_a_careful_robot_is_not_hit_by_oblivious_synthetic_discs() -> None:
    scenario = dataclasses.replace(EnvConfig().scenario, moving_obstacles_max=3, moving_speed_min=0.5, moving_speed_max=1.6, moving_oblivious_fraction=1.0)
    env = SacPlannerEnv(dataclasses.replace(EnvConfig(), scenario=scenario))
    result = run(env, "careful", 30, 11, CarefulRobot())
    assert result.oblivious >= 3 and result.person_collisions == 0 and result.successes > 10


def test_the_check_command_prints_the_person_collisions_last(capsys: pytest.CaptureFixture[str]) -> None:
    assert avoidability_main(["--scenarios", "synthetic", "--robot", "still", "--episodes", "6", "--no-yield"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert "robot: still episodes: 6" in lines[0] and lines[-1].startswith("person_collisions: ")
    with pytest.raises(SystemExit):
        avoidability_main(["--handover-oblivious-fraction", "1.5"])
    assert "--handover-oblivious-fraction must be in [0, 1]" in capsys.readouterr().err
    with pytest.raises(ValueError, match="unknown robot"):
        run(SacPlannerEnv(), "reckless", 1, 0)


# -- the default options keep the episodes: trajectories recorded before the oblivious options existed -------------


def goal_seeking_action(x: float, y: float, yaw: float, goal, limits) -> np.ndarray:
    """The scripted driver of the recording: 0.3 m/s when roughly facing the goal, turning towards it."""
    _, bearing = goal_in_robot_frame(x, y, yaw, *goal)
    v = 0.3 if abs(bearing) < 0.6 else 0.0
    return limits.action_from_command(np.array([v, max(-1.0, min(1.0, 1.5 * bearing))], np.float32))


def test_default_options_keep_the_hand_over_episodes_walker_by_walker() -> None:
    recorded = json.loads(GOLDEN.read_text())["handover"]
    env = HandoverEnv(EnvConfig())
    for episode in recorded:
        reset_episode(env, Purpose.EVALUATION, 11, episode["index"])
        assert env.world.layout == episode["layout"] and env.goal_rule == episode["goal_rule"]
        discs = [env.discs()[0].tolist()]
        robot = [[env.state.x, env.state.y, env.state.yaw]]
        for _ in range(len(episode["discs"]) - 1):
            s = env.state
            env.step(goal_seeking_action(s.x, s.y, s.yaw, env.goal, env.config.limits))
            discs.append(env.discs()[0].tolist())
            robot.append([env.state.x, env.state.y, env.state.yaw])
        for got, want in zip(discs, episode["discs"]):
            np.testing.assert_allclose(np.array(got).reshape(-1, 2), np.array(want).reshape(-1, 2), atol=1e-8)
        np.testing.assert_allclose(robot, episode["robot"], atol=1e-8)


def test_default_options_keep_the_synthetic_moving_discs() -> None:
    recorded = json.loads(GOLDEN.read_text())["synthetic"]
    config = EnvConfig().with_moving_obstacles(3)
    config = dataclasses.replace(config, scenario=dataclasses.replace(config.scenario, moving_speed_min=0.5, moving_speed_max=1.6))
    env = SacPlannerEnv(config)
    for episode in recorded:
        reset_episode(env, Purpose.EVALUATION, 11, episode["index"])
        movers = [env.movers[:, :2].tolist()]
        for _ in range(len(episode["movers"]) - 1):
            env.step(goal_seeking_action(*env.pose, env.scenario.goal, config.limits))
            movers.append(env.movers[:, :2].tolist())
        for got, want in zip(movers, episode["movers"]):
            np.testing.assert_allclose(np.array(got).reshape(-1, 2), np.array(want).reshape(-1, 2), atol=1e-8)
        np.testing.assert_allclose(env.pose, episode["pose"][-1], atol=1e-8)
