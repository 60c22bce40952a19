"""Moving discs in the training environment: generation, motion, costmap drawing, collisions, reward."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from sac_inference.env import EnvConfig, SacPlannerEnv
from sac_inference.scenario import MovingDisc, ScenarioGenerator

DEFAULT = EnvConfig()
MOVING = dataclasses.replace(DEFAULT, scenario=dataclasses.replace(DEFAULT.scenario, moving_obstacles_max=3))
RECKLESS = dataclasses.replace(MOVING, scenario=dataclasses.replace(MOVING.scenario, moving_yield_gap=-1.0))
RES = DEFAULT.scenario.resolution
LIMITS = DEFAULT.limits
STOP = ((np.zeros(2, dtype=np.float32) - LIMITS.action_bias()) / LIMITS.action_scale()).astype(np.float32)


def env_with(movers: tuple[MovingDisc, ...], start=(6.4, 6.4, 0.0), goal=(9.0, 6.4), config: EnvConfig = MOVING) -> SacPlannerEnv:
    """Env on an obstacle-free world with the given moving discs."""
    env = SacPlannerEnv(config)
    cells = env.generator.cells
    env.load_scenario(env.generator.from_obstacles(np.zeros((cells, cells), dtype=bool), start, goal, movers))
    return env


def cost_at(env: SacPlannerEnv, x: float, y: float) -> int:
    return int(env._costmap.costs[math.floor(y / RES), math.floor(x / RES)])


def rasterised_disc(cells: int, x: float, y: float, radius: float) -> np.ndarray:
    centres = (np.arange(cells) + 0.5) * RES
    return (centres[None, :] - x) ** 2 + (centres[:, None] - y) ** 2 <= radius**2


def test_default_scenarios_have_no_moving_discs_and_keep_a_static_costmap() -> None:
    env = SacPlannerEnv(DEFAULT)
    env.reset(seed=3)
    assert env.scenario.movers == ()
    for _ in range(3):
        env.step(np.array([0.2, 0.3], dtype=np.float32))
    assert env._costmap.costs is env.scenario.costs


def test_moving_disc_advances_at_its_velocity() -> None:
    env = env_with((MovingDisc(3.0, 3.0, 0.5, -0.25, 0.2),))
    env.step(STOP)
    env.step(STOP)
    np.testing.assert_allclose(env.movers[0, :2], [3.0 + 0.5 * 0.4, 3.0 - 0.25 * 0.4], atol=1e-12)


def test_moving_disc_is_drawn_into_the_costmap_as_a_static_one_would_be() -> None:
    env = env_with((MovingDisc(3.0, 3.0, 0.5, 0.0, 0.2),))
    assert cost_at(env, 2.85, 3.0) == 254
    env.step(STOP)
    assert cost_at(env, 2.85, 3.0) != 254
    assert cost_at(env, 3.25, 3.0) == 254
    generator = ScenarioGenerator(MOVING.scenario)
    static = generator.from_obstacles(rasterised_disc(generator.cells, 3.1, 3.0, 0.2), (6.4, 6.4, 0.0), (9.0, 6.4))
    np.testing.assert_array_equal(env._costmap.costs, static.costs)
    np.testing.assert_array_equal(env._occupancy, static.lethal.astype(np.float32))


def test_disc_that_does_not_yield_running_into_a_standing_robot_is_a_collision() -> None:
    # Gap between the disc's edge and the robot's: 1.0 - 0.2 - 0.22 = 0.58 m, closed at 0.8 m/s after 0.725 s (step 4).
    env = env_with((MovingDisc(5.4, 6.4, 0.8, 0.0, 0.2),), config=RECKLESS)
    for step in range(1, 4):
        _, _, terminated, _, info = env.step(STOP)
        assert not terminated, f"collision reported too early, at step {step}"
    _, reward, terminated, _, info = env.step(STOP)
    assert terminated and info["collision"]
    assert reward < -DEFAULT.reward.r_max + 0.6


def test_disc_stops_short_of_a_standing_robot_then_steps_aside_and_passes() -> None:
    env = env_with((MovingDisc(5.4, 6.4, 0.8, 0.0, 0.2),))
    scenario = DEFAULT.scenario
    for _ in range(5):  # 1 s: it reaches the gap at about 0.7 s and stands there
        _, _, terminated, _, _ = env.step(STOP)
        assert not terminated
    gap = env.pose[0] - env.movers[0, 0] - 0.2 - scenario.robot_radius
    # It stops at the last substep (0.8 m/s x 0.05 s) that keeps it outside the gap.
    step = 0.8 * DEFAULT.control_period / DEFAULT.integration_substeps
    assert scenario.moving_yield_gap <= gap <= scenario.moving_yield_gap + step + 1e-9
    assert env.movers[0, 1] == 6.4
    # After moving_yield_patience it steps aside (the robot stands on its line: either side) and passes.
    for _ in range(40):
        _, _, terminated, _, _ = env.step(STOP)
        assert not terminated
    assert env.movers[0, 0] > env.pose[0] + 1.0
    assert abs(env.movers[0, 1] - 6.4) >= scenario.robot_radius + 0.2 + scenario.moving_yield_gap - 0.05


def test_disc_that_would_pass_close_beside_the_robot_steps_away_from_it() -> None:
    env = env_with((MovingDisc(5.4, 6.6, 0.8, 0.0, 0.2),))
    for _ in range(30):
        _, _, terminated, _, _ = env.step(STOP)
        assert not terminated
    assert env.movers[0, 0] > env.pose[0] + 1.0
    assert env.movers[0, 1] > 6.6  # it stepped to the side away from the robot


def test_robot_driving_into_a_yielding_disc_is_still_a_collision() -> None:
    env = env_with((MovingDisc(7.2, 6.4, 0.0, 0.0, 0.2),))
    ahead = ((np.array([0.5, 0.0], dtype=np.float32) - LIMITS.action_bias()) / LIMITS.action_scale()).astype(np.float32)
    for _ in range(20):
        _, _, terminated, _, info = env.step(ahead)
        if terminated:
            break
    assert terminated and info["collision"]


def test_proximity_penalty_counts_moving_discs() -> None:
    env = env_with((MovingDisc(6.4, 7.2, 0.0, -1.0, 0.2),))
    _, _, terminated, _, info = env.step(STOP)
    assert not terminated
    assert info["proximity"] > 0.0
    _, _, _, _, far = env_with((MovingDisc(6.4, 9.4, 0.0, 1.0, 0.2),)).step(STOP)
    assert far["proximity"] == 0.0


def test_generated_moving_discs_start_clear_and_cross_the_start_goal_segment() -> None:
    params = MOVING.scenario
    generator = ScenarioGenerator(params)
    counts = []
    for seed in range(40):
        scenario = generator.generate(np.random.default_rng(seed))
        counts.append(len(scenario.movers))
        sx, sy, _ = scenario.start
        gx, gy = scenario.goal
        for m in scenario.movers:
            assert math.hypot(m.x - sx, m.y - sy) >= m.radius + params.robot_radius + params.moving_start_clearance
            assert params.moving_speed_min <= math.hypot(m.vx, m.vy) <= params.moving_speed_max
            assert params.moving_radius_min <= m.radius <= params.moving_radius_max
            t = np.linspace(0.0, params.moving_crossing_time_max, 6001)[:, None]
            points = np.hstack([m.x + m.vx * t, m.y + m.vy * t])
            seg = np.array([gx - sx, gy - sy])
            along = np.clip(((points - [sx, sy]) @ seg) / (seg @ seg), 0.0, 1.0)
            distance = np.linalg.norm(points - ([sx, sy] + along[:, None] * seg), axis=1)
            assert distance.min() < 0.01
    assert max(counts) <= 3
    assert sum(counts) > 20


def test_environment_with_moving_discs_passes_gymnasium_env_checker() -> None:
    check_env(SacPlannerEnv(MOVING), skip_render_check=True)


def test_moving_discs_follow_difficulty() -> None:
    generator = ScenarioGenerator(MOVING.scenario)
    assert all(generator.generate(np.random.default_rng(seed), difficulty=0.0).movers == () for seed in range(10))


@pytest.mark.parametrize("count", [1, 3])
def test_episodes_with_moving_discs_are_reproducible(count: int) -> None:
    config = dataclasses.replace(DEFAULT, scenario=dataclasses.replace(DEFAULT.scenario, moving_obstacles_max=count))
    a, b = SacPlannerEnv(config), SacPlannerEnv(config)
    a.reset(seed=11)
    b.reset(seed=11)
    for _ in range(5):
        obs_a, *_ = a.step(np.array([0.5, 0.1], dtype=np.float32))
        obs_b, *_ = b.step(np.array([0.5, 0.1], dtype=np.float32))
        np.testing.assert_array_equal(obs_a["image"], obs_b["image"])
    np.testing.assert_array_equal(a.movers, b.movers)


def test_moving_disc_outside_the_world_leaves_the_costmap_static() -> None:
    env = env_with((MovingDisc(-3.0, -2.0, 0.1, 0.0, 0.3),))
    env.step(STOP)
    np.testing.assert_array_equal(env._costmap.costs, env.scenario.costs)
    assert env._occupancy.sum() == 0.0


OBLIVIOUS = dataclasses.replace(MOVING, scenario=dataclasses.replace(MOVING.scenario, moving_speed_min=0.5, moving_speed_max=1.6, moving_oblivious_fraction=1.0))


def test_an_oblivious_disc_never_waits_for_the_robot_while_a_yielding_one_does() -> None:
    yielding = env_with((MovingDisc(5.4, 6.4, 0.8, 0.0, 0.2),))
    oblivious = env_with((MovingDisc(5.4, 6.4, 0.8, 0.0, 0.2, oblivious=True),))
    for step in range(1, 4):
        _, _, terminated, _, _ = oblivious.step(STOP)
        assert not terminated
        np.testing.assert_allclose(oblivious.movers[0, :2], [5.4 + 0.8 * 0.2 * step, 6.4], atol=1e-12)  # never held
    _, _, terminated, _, info = oblivious.step(STOP)
    assert terminated and info["collision"]
    for _ in range(5):
        _, _, terminated, _, _ = yielding.step(STOP)
        assert not terminated
    assert yielding.movers[0, 0] < 5.4 + 0.8 * 1.0 - 0.1  # held short of the robot


def test_a_disc_with_a_stop_time_stands_still_from_then_on() -> None:
    env = env_with((MovingDisc(3.0, 3.0, 1.0, 0.0, 0.2, oblivious=True, stop_time=0.5),))
    for _ in range(6):
        env.step(STOP)
    np.testing.assert_allclose(env.movers[0, :2], [3.5, 3.0], atol=1e-12)


def test_oblivious_discs_are_drawn_only_where_a_standing_robot_is_safe_and_the_goal_reachable() -> None:
    params = OBLIVIOUS.scenario
    generator = ScenarioGenerator(params)
    oblivious = stopping = 0
    for seed in range(150):
        scenario = generator.generate(np.random.default_rng(seed))
        sx, sy, _ = scenario.start
        gx, gy = scenario.goal
        for m in scenario.movers:
            if not m.oblivious:
                assert m.stop_time == math.inf
                continue
            oblivious += 1
            reach = m.radius + params.robot_radius
            end = min(m.stop_time, 60.0)
            t = np.linspace(0.0, end, 3001)[:, None]
            route = np.hstack([m.x + m.vx * t, m.y + m.vy * t])
            assert np.min(np.hypot(route[:, 0] - sx, route[:, 1] - sy)) >= reach + params.moving_oblivious_clearance - 1e-6
            if m.stop_time < math.inf:
                stopping += 1
                stop = route[-1]
                assert math.hypot(stop[0] - gx, stop[1] - gy) >= reach + params.moving_oblivious_goal_clearance - 1e-6
                # the robot, straight along the line at the guessed speed, is still short of it when it stops
                assert math.hypot(stop[0] - sx, stop[1] - sy) - params.moving_robot_speed_guess * m.stop_time >= reach + params.moving_oblivious_short_min - 1e-6
    assert oblivious > 20 and stopping > 3
    without = ScenarioGenerator(MOVING.scenario)
    assert not any(m.oblivious for seed in range(30) for m in without.generate(np.random.default_rng(seed)).movers)


def test_oblivious_fraction_must_be_a_share() -> None:
    with pytest.raises(ValueError, match="moving_oblivious_fraction must be in"):
        dataclasses.replace(MOVING.scenario, moving_oblivious_fraction=-0.1)
