"""The hand-over environment: LiDAR-built costmap, appearing obstacles, goal hand-over, episodes."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest

from hlp_common.costs import LETHAL_OBSTACLE, NO_INFORMATION
from nav_sim.costmap import CostmapParams
from sac_inference.env import EnvConfig
from sac_inference.env_factory import make_env
from sac_inference.evaluation import Purpose, reset_episode
from sac_training.handover_env import HandoverEnv, MixedEnv
from sac_training.handover_world import AppearingObstacle, HandoverWorld, WorldGenerator, WorldParams
from sac_training.people import Walker, walk_polyline

V2 = EnvConfig(scenarios="handover").with_history_frames(3)
LIMITS = V2.limits
STOP = ((np.zeros(2, dtype=np.float32) - LIMITS.action_bias()) / LIMITS.action_scale()).astype(np.float32)
FORWARD = ((np.array([0.4, 0.0], dtype=np.float32) - LIMITS.action_bias()) / LIMITS.action_scale()).astype(np.float32)
GEN = WorldGenerator(WorldParams())


def open_world(walkers=(), appearing=(), plan_length: float = 6.0) -> HandoverWorld:
    """Bordered empty world with a straight plan along y = 6.4 from x = 3."""
    known = np.zeros((GEN.cells, GEN.cells), dtype=bool)
    GEN._border(known)
    start, goal = np.array([3.0, 6.4]), np.array([3.0 + plan_length, 6.4])
    plan = GEN.plan(known, start, goal)
    return HandoverWorld("open", known.copy(), known, 0.05, plan, (3.0, 6.4, 0.0), (float(goal[0]), 6.4), tuple(walkers), tuple(appearing))


def cost_near(env: HandoverEnv, x: float, y: float, radius: float = 0.1) -> int:
    """Largest local costmap cost within ``radius`` of (x, y)."""
    c = env.costmap
    best = 0
    for dx in np.linspace(-radius, radius, 5):
        for dy in np.linspace(-radius, radius, 5):
            mx = math.floor((x + dx - c.origin_x) / c.resolution)
            my = math.floor((y + dy - c.origin_y) / c.resolution)
            if 0 <= mx < c.costs.shape[1] and 0 <= my < c.costs.shape[0]:
                best = max(best, int(c.costs[my, mx]))
    return best


def test_people_are_seen_by_the_lidar_and_marked_in_the_costmap() -> None:
    person = Walker(0.25, walk_polyline(np.array([[5.0, 6.4]]), 1.0, 0.0))
    env = HandoverEnv(V2)
    env.load_world(open_world([person]))
    assert cost_near(env, 4.8, 6.4) == LETHAL_OBSTACLE  # its near edge, 1.75 m ahead
    assert cost_near(env, 5.25, 6.4, 0.0) < LETHAL_OBSTACLE  # its far side is occluded by its near side
    far = HandoverEnv(V2)
    far.load_world(open_world([Walker(0.25, walk_polyline(np.array([[6.0, 6.4]]), 1.0, 0.0))]))
    assert cost_near(far, 5.8, 6.4) < LETHAL_OBSTACLE  # 2.75 m away: beyond the 2.5 m obstacle range


def test_the_lidar_minimum_range_hides_what_is_very_close() -> None:
    # a person 0.35 m from the robot centre (its near edge at 0.1 m) is inside the 0.4 m blind zone
    person = Walker(0.25, walk_polyline(np.array([[3.0, 6.75 + 0.25]]), 1.0, 0.0))
    near = HandoverEnv(V2)
    near.load_world(open_world([person]))
    assert cost_near(near, 3.0, 6.8, 0.05) < LETHAL_OBSTACLE
    seen = HandoverEnv(V2)
    seen.load_world(open_world([Walker(0.25, walk_polyline(np.array([[3.0, 7.9]]), 1.0, 0.0))]))
    assert cost_near(seen, 3.0, 7.65) == LETHAL_OBSTACLE


def test_unknown_space_stays_unknown_until_seen() -> None:
    env = HandoverEnv(V2)
    params = dataclasses.replace(CostmapParams(), track_unknown_space=True, use_static_layer=False)
    env.load_world(open_world(), "first_free", params)
    known_fraction = np.mean(env.costmap.costs != NO_INFORMATION)
    assert 0.2 < known_fraction < 1.0  # only what the rays have crossed (3 m) is known
    assert env.costmap.costs[60, 60] != NO_INFORMATION and env.costmap.costs[0, 0] == NO_INFORMATION
    env2 = HandoverEnv(V2)
    env2.load_world(open_world(), "first_free", CostmapParams())
    assert not np.any(env2.costmap.costs == NO_INFORMATION)


def test_an_obstacle_appears_when_the_robot_has_progressed_and_then_blocks_the_waypoints() -> None:
    obstacle = AppearingObstacle(6.0, 6.4, 0.3, trigger_progress=0.8)
    env = HandoverEnv(V2)
    env.load_world(open_world(appearing=[obstacle]))
    assert cost_near(env, 5.7, 6.4) < LETHAL_OBSTACLE
    steps = 0
    while env.follower.progress < 0.8:
        env.step(FORWARD)
        steps += 1
        if env.follower.progress < 0.8:
            assert env.appeared == []
    assert env.appeared == [obstacle] and steps > 3
    assert cost_near(env, 5.7, 6.4) == LETHAL_OBSTACLE
    # the waypoint rules now differ: first_free stops short of the seen edge, after_blocked lies past it
    # (inside the disc's far half, which the LiDAR cannot see: the costmap holds it free)
    env.goal_rule = "first_free"
    env._sense()
    short = env.goal
    env.goal_rule = "after_blocked"
    env._sense()
    beyond = env.goal
    assert short[0] < 5.45 and beyond[0] > 5.95


def test_the_goal_is_a_waypoint_that_moves_on_along_the_plan() -> None:
    env = HandoverEnv(V2)
    env.load_world(open_world())
    goals = [env.goal]
    for _ in range(10):
        env.step(FORWARD)
        goals.append(env.goal)
    xs = [g[0] for g in goals]
    assert xs[0] == pytest.approx(3.375, abs=0.03)  # first waypoint, 0.375 m ahead
    assert all(b >= a for a, b in itertools.pairwise(xs)) and xs[-1] > xs[0] + 0.5
    assert all(abs(g[1] - 6.4) < 0.05 for g in goals)


def test_reaching_the_end_of_the_plan_succeeds_and_a_person_in_the_way_is_a_collision() -> None:
    env = HandoverEnv(V2)
    env.load_world(open_world(plan_length=1.5))
    for _ in range(40):
        _, reward, terminated, _, info = env.step(FORWARD)
        if terminated:
            break
    assert info["is_success"] and reward > 5.0
    person = Walker(0.25, walk_polyline(np.array([[6.0, 6.4], [2.0, 6.4]]), 1.2, 0.0))
    env.load_world(open_world([person]))
    for _ in range(40):
        _, reward, terminated, _, info = env.step(FORWARD)
        if terminated:
            break
    assert info["collision"] and reward < -5.0


def test_episodes_are_a_function_of_their_seed_and_the_observation_shows_motion() -> None:
    env_a, env_b = make_env(V2), make_env(V2)
    obs_a, _ = reset_episode(env_a, Purpose.TRAINING, 3, 7)
    obs_b, _ = reset_episode(env_b, Purpose.TRAINING, 3, 7)
    for _ in range(5):
        np.testing.assert_array_equal(obs_a["image"], obs_b["image"])
        obs_a, *_ = env_a.step(FORWARD)
        obs_b, *_ = env_b.step(FORWARD)
    assert obs_a["image"].shape == (4, 48, 30)
    person = Walker(0.25, walk_polyline(np.array([[5.2, 6.4], [3.5, 6.4]]), 1.5, 0.0))
    env = HandoverEnv(V2)
    obs, _ = env.load_world(open_world([person]))
    np.testing.assert_array_equal(obs["image"][2], obs["image"][0])  # first frame: no history yet
    for _ in range(2):
        obs, *_ = env.step(STOP)
    assert not np.array_equal(obs["image"][2], obs["image"][0])


def test_mixed_environment_draws_both_kinds_from_the_episode_stream() -> None:
    config = dataclasses.replace(V2, scenarios="mixed", handover_fraction=0.5)
    env = make_env(config)
    assert isinstance(env, MixedEnv)
    kinds = [reset_episode(env, Purpose.VALIDATION, 0, i)[1]["kind"] for i in range(12)]
    again = [reset_episode(env, Purpose.VALIDATION, 0, i)[1]["kind"] for i in range(12)]
    assert kinds == again and set(kinds) == {"handover", "synthetic"}
    with pytest.raises(ValueError, match="handover_fraction"):
        MixedEnv(dataclasses.replace(config, handover_fraction=2.0))


def test_proximity_penalty_counts_walls_and_people_near_the_robot() -> None:
    env = HandoverEnv(V2)
    env.load_world(open_world())
    assert env.proximity() == 0.0  # nothing within 0.5 m
    env.load_world(open_world([Walker(0.25, walk_polyline(np.array([[3.0, 6.9]]), 1.0, 0.0))]))
    near_person = env.proximity()
    assert 0.0 < near_person <= V2.reward.kernel_weight
    world = open_world()
    world.true_occupied[:, 62:64] = True  # a wall 0.1-0.2 m beside x = 3.0 (cells 62-63 span 3.1-3.2 m)
    env.load_world(world)
    assert env.proximity() > near_person


def test_a_person_walking_at_a_standing_robot_stops_short_then_steps_aside_and_walks_on() -> None:
    person = Walker(0.25, walk_polyline(np.array([[6.0, 6.4], [0.5, 6.4]]), 1.2, 0.0))
    env = HandoverEnv(V2)
    env.load_world(open_world([person]))
    for _ in range(12):  # 2.4 s: it walks at 1.2 m/s for about 1.9 s, then stands for the robot
        _, _, terminated, _, _ = env.step(STOP)
        assert not terminated
    centres, _ = env.discs()
    gap = centres[0, 0] - env.state.x - 0.25 - env.circumscribed
    step = 1.2 * V2.control_period / env.params.substeps
    assert env.params.yield_gap <= gap <= env.params.yield_gap + step + 1e-9
    assert env.walk_clock[0] < env.time - 0.2  # its timetable is behind the episode clock
    # Held longer than yield_patience, it steps aside and walks past the standing robot.
    for _ in range(40):
        _, _, terminated, _, _ = env.step(STOP)
        assert not terminated
    centres, _ = env.discs()
    assert centres[0, 0] < env.state.x - 1.0
    assert abs(centres[0, 1] - 6.4) >= 0.25 + env.circumscribed + env.params.yield_gap - 0.05


def test_people_that_do_not_yield_walk_into_a_standing_robot() -> None:
    person = Walker(0.25, walk_polyline(np.array([[6.0, 6.4], [0.5, 6.4]]), 1.2, 0.0))
    env = HandoverEnv(V2, params=dataclasses.replace(HandoverEnv(V2).params, yield_gap=-1.0))
    env.load_world(open_world([person]))
    for _ in range(25):
        _, _, terminated, _, info = env.step(STOP)
        if terminated:
            break
    assert info["collision"]
