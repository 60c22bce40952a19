"""Training environment: gymnasium compliance, reset/step invariants, kinematics, episode ends."""

from __future__ import annotations

import math

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from sac_inference.env import EnvConfig, SacPlannerEnv
from sac_inference.evaluation import Purpose, episode_rng, reset_episode

CONFIG = EnvConfig()
LIMITS = CONFIG.limits


def action_for(v: float, w: float) -> np.ndarray:
    """Normalised action that commands (v, w)."""
    return ((np.array([v, w], dtype=np.float32) - LIMITS.action_bias()) / LIMITS.action_scale()).astype(np.float32)


def open_world_env(start=(6.4, 6.4, 0.0), goal=(9.0, 6.4), velocity=(0.0, 0.0), wall_x: float | None = None) -> SacPlannerEnv:
    """Env on an obstacle-free world, optionally with a wall of cells at x >= wall_x."""
    env = SacPlannerEnv(CONFIG)
    cells = env.generator.cells
    lethal = np.zeros((cells, cells), dtype=bool)
    if wall_x is not None:
        lethal[:, int(wall_x / CONFIG.scenario.resolution) :] = True
    env.load_scenario(env.generator.from_obstacles(lethal, start, goal), velocity)
    return env


def test_passes_gymnasium_env_checker() -> None:
    check_env(SacPlannerEnv(), skip_render_check=True)


def test_equal_seeds_give_equal_episodes_and_different_seeds_differ() -> None:
    a, b = SacPlannerEnv(), SacPlannerEnv()
    obs_a, _ = a.reset(seed=7)
    obs_b, _ = b.reset(seed=7)
    np.testing.assert_array_equal(obs_a["image"], obs_b["image"])
    np.testing.assert_array_equal(a.scenario.lethal, b.scenario.lethal)
    _obs_c, _ = b.reset(seed=8)
    assert not np.array_equal(a.scenario.lethal, b.scenario.lethal) or a.scenario.goal != b.scenario.goal


def test_episode_streams_are_keyed_by_purpose_seed_and_index() -> None:
    env = SacPlannerEnv()
    reset_episode(env, Purpose.EVALUATION, 0, 3)
    goal_eval = env.scenario.goal
    reset_episode(env, Purpose.TRAINING, 0, 3)
    assert env.scenario.goal != goal_eval
    reset_episode(env, Purpose.EVALUATION, 0, 3)
    assert env.scenario.goal == goal_eval
    with pytest.raises(ValueError, match="seed"):
        episode_rng(Purpose.EVALUATION, -1, 0)


def test_scenarios_are_solvable_and_start_is_clear() -> None:
    env = SacPlannerEnv()
    p = CONFIG.scenario
    for seed in range(20):
        obs, info = env.reset(seed=seed)
        sx, sy, _ = env.scenario.start
        assert env._clearance_at(sx, sy) >= p.robot_radius + p.start_clearance
        assert env._clearance_at(*env.scenario.goal) >= p.robot_radius + p.goal_clearance
        assert p.goal_distance_min <= info["distance"] <= p.goal_distance_max
        assert env.observation_space.contains(obs)


def test_steps_respect_velocity_and_acceleration_limits() -> None:
    env = SacPlannerEnv()
    env.reset(seed=3)
    rng = np.random.default_rng(0)
    dt = CONFIG.control_period
    for _ in range(200):
        before = env.velocity.copy()
        obs, reward, terminated, truncated, _info = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        assert env.observation_space.contains(obs)
        assert math.isfinite(reward)
        v, w = env.velocity
        assert LIMITS.min_linear - 1e-9 <= v <= LIMITS.max_linear + 1e-9
        assert abs(w) <= LIMITS.max_angular + 1e-9
        assert abs(v - before[0]) <= LIMITS.linear_acceleration * dt + 1e-9
        assert abs(w - before[1]) <= LIMITS.angular_acceleration * dt + 1e-9
        if terminated or truncated:
            env.reset()


def test_unicycle_arc_matches_closed_form() -> None:
    env = open_world_env(velocity=(0.5, 1.0))
    env.step(action_for(0.5, 1.0))
    x, y, yaw = env.pose
    # v / w * sin(w dt) = 0.5 * sin(0.2) = 0.0993347; v / w * (1 - cos(w dt)) = 0.0099667
    assert x - 6.4 == pytest.approx(0.0993347, abs=1e-6)
    assert y - 6.4 == pytest.approx(0.0099667, abs=1e-6)
    assert yaw == pytest.approx(0.2)


def test_acceleration_limit_from_rest() -> None:
    env = open_world_env()
    env.step(action_for(0.55, 1.0))
    # 2.5 m/s^2 * 0.2 s = 0.5 m/s; 3.2 rad/s^2 * 0.2 s = 0.64 rad/s
    assert env.velocity[0] == pytest.approx(0.5)
    assert env.velocity[1] == pytest.approx(0.64)


def test_reward_in_open_world_is_the_progress_terms() -> None:
    env = open_world_env(start=(6.4, 6.4, 0.3), velocity=(0.3, 0.0))
    d_old, b_old = env._goal_polar()
    _, reward, terminated, _, info = env.step(action_for(0.3, -0.5))
    d_new, b_new = env._goal_polar()
    expected = (d_old - d_new) * (1 if d_old >= d_new else 2) + (abs(b_old) - abs(b_new)) * (1 if abs(b_old) >= abs(b_new) else 2)
    assert not terminated
    assert info["proximity"] == 0.0
    assert reward == pytest.approx(expected)


def test_collision_ends_episode_with_penalty() -> None:
    env = open_world_env(start=(6.4, 6.4, 0.0), velocity=(0.5, 0.0), wall_x=6.85)
    for _ in range(5):
        _, reward, terminated, truncated, info = env.step(action_for(0.55, 0.0))
        if terminated:
            break
    assert terminated and not truncated
    assert info["collision"] and not info["is_success"]
    assert reward < -CONFIG.reward.r_max + 0.2


def test_reaching_the_waypoint_ends_episode_with_bonus() -> None:
    env = open_world_env(start=(6.4, 6.4, 0.0), goal=(7.0, 6.4), velocity=(0.5, 0.0))
    for _ in range(10):
        _, reward, terminated, _truncated, info = env.step(action_for(0.5, 0.0))
        if terminated:
            break
    assert terminated and info["is_success"] and not info["collision"]
    assert info["distance"] <= CONFIG.goal_tolerance
    assert reward > CONFIG.reward.r_max


def test_step_limit_truncates() -> None:
    env = open_world_env()
    for step in range(CONFIG.max_steps):
        _, _, terminated, truncated, info = env.step(action_for(0.0, 0.0))
        assert not terminated
        assert truncated == (step == CONFIG.max_steps - 1)
    assert not info["is_success"]


def test_bad_calls_raise_clear_errors() -> None:
    with pytest.raises(RuntimeError, match="reset"):
        SacPlannerEnv().step(np.zeros(2, np.float32))
    env = open_world_env()
    with pytest.raises(ValueError, match="action"):
        env.step(np.array([math.nan, 0.0], np.float32))
    with pytest.raises(ValueError, match="difficulty"):
        env.set_difficulty(1.5)


def test_action_from_command_inverts_the_action_mapping() -> None:
    env = SacPlannerEnv(CONFIG)
    actions = np.array([[-1.0, 1.0], [0.0, 0.0], [0.5, -0.25], [1.0, -1.0]], dtype=np.float32)
    commands = np.stack([env.command_from_action(a) for a in actions])
    np.testing.assert_allclose(LIMITS.action_from_command(commands), actions, atol=1e-6)
    np.testing.assert_allclose(LIMITS.action_from_command([0.55, 1.0]), [1.0, 1.0], atol=1e-6)
