"""C1-C4 construction, the UNIX maze, seeded variation, BARN worlds and score."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from nav_sim import barn
from nav_sim.scenario import ScenarioFormatError, load_scenario
from nav_sim.simulation import ScenarioError, Simulation

REPO = Path(__file__).resolve().parents[3]


def occupied(world, x, y):
    return world.is_occupied_at(x, y)


def test_unix_maze_letters():
    world = load_scenario("C1").world
    # U: two stems and a bottom bar, open at the top.
    assert occupied(world, 1.0, 4.0) and occupied(world, 3.0, 4.0) and occupied(world, 2.0, 2.5)
    assert not occupied(world, 2.0, 6.5)
    # N: stems and the diagonal from the top of the left stem to the foot of the right one.
    assert occupied(world, 4.5, 4.0) and occupied(world, 6.5, 4.0) and occupied(world, 5.5, 4.5)
    assert not occupied(world, 5.5, 2.5) and not occupied(world, 5.5, 6.5)
    # I: stem and both serifs.
    assert occupied(world, 8.5, 4.0) and occupied(world, 7.6, 6.5) and occupied(world, 9.4, 2.5)
    # X: both diagonals cross at (11.5, 4.5).
    assert occupied(world, 11.5, 4.5) and occupied(world, 11.0, 3.5) and occupied(world, 11.0, 5.5)
    assert not occupied(world, 11.5, 3.0)
    # Room walls.
    assert occupied(world, 7.0, -0.05) and occupied(world, 7.0, 7.45)


def heading_change(plan):
    yaw = np.unwrap(plan[:-1, 2])
    return float(yaw.max() - yaw.min())


def test_c1_serpentine_through_the_doorway_with_a_180_degree_turn():
    sc = load_scenario("C1")
    ep = sc.episode(0)
    plan = Simulation(ep).plan
    assert heading_change(plan) >= math.radians(170)
    # It crosses over N's right stem through the 0.85 m doorway under the north wall.
    over = plan[np.abs(plan[:, 0] - 6.5) < 0.05]
    assert len(over) and np.all((over[:, 1] > 6.55) & (over[:, 1] < 7.4))
    assert not ep.meta["swapped"] and sc.episode(1).meta["swapped"]
    swapped = sc.episode(1)
    assert swapped.start[:2] == pytest.approx(sc.goal[:2], abs=0.3)
    assert swapped.goal == sc.start


def side_gaps(world, centre, radius, direction):
    """Free width (m) between a disc and the nearest obstacle cell (a solid square) on the left
    and on the right of ``direction``."""
    res = world.resolution
    my, mx = np.nonzero(world.occupied)
    rel = np.stack([world.origin_x + (mx + 0.5) * res, world.origin_y + (my + 0.5) * res], axis=1) - centre
    gap = np.hypot(np.maximum(np.abs(rel[:, 0]) - res / 2, 0), np.maximum(np.abs(rel[:, 1]) - res / 2, 0)) - radius
    side = rel @ np.array([-direction[1], direction[0]])
    return float(gap[side > 0].min()), float(gap[side < 0].min())


def test_c2_obstacle_is_placed_on_the_global_plan_after_planning():
    sc = load_scenario("C2")
    width = float(np.ptp(sc.robot.footprint[:, 1]))
    places = []
    for seed in (0, 1):
        ep = sc.episode(seed)
        (agent,) = ep.agents
        assert agent.appear_time == pytest.approx(1.0) and agent.speed == 0.0
        plan = Simulation(ep).plan
        gaps = np.hypot(plan[:, 0] - agent.waypoints[0, 0], plan[:, 1] - agent.waypoints[0, 1])
        assert gaps.min() < 0.05  # on the plan
        assert not Simulation(ep).world.is_occupied_at(*agent.waypoints[0])  # unknown to the map
        k = int(np.argmin(gaps))
        narrow, wide = sorted(side_gaps(ep.world, agent.waypoints[0], agent.radius, plan[k + 2, :2] - plan[k - 2, :2]))
        # The direct line is closed (the robot cannot squeeze past on the wall side), the other
        # side leaves the robot's centre more than the inflation radius from the disc and the wall.
        assert narrow < width
        assert wide > 2 * sc.costmap.inflation_radius
        places.append(agent.waypoints[0])
    # The same spot of the room below the X's left arm, whichever end the seed starts from.
    assert places[0] == pytest.approx(places[1], abs=0.05)
    assert places[0] == pytest.approx([10.48, 1.87], abs=0.05)


def test_place_on_plan_near_takes_the_nearest_point_of_the_plan(tmp_path):
    doc = (REPO / "nav_sim" / "scenarios" / "c2.yaml").read_text()
    world = REPO / "nav_sim" / "scenarios" / "unix_maze.yaml"
    doc = doc.replace("world: unix_maze.yaml", f"world: {world}")
    for near, bad in (("[10.48, 1.0]", None), ("[10.48, 1.87]\n    place_on_plan: 0.5", "not both"),
                      ("[10.48]", "finite \\[x, y\\]"), ("[.nan, 1.0]", "finite")):
        path = tmp_path / "c2.yaml"
        path.write_text(doc.replace("place_on_plan_near: [10.48, 1.87]", f"place_on_plan_near: {near}"))
        if bad:
            with pytest.raises(ScenarioFormatError, match=bad):
                load_scenario(path).episode(0)
            continue
        ep = load_scenario(path).episode(0)
        plan = Simulation(ep).plan
        placed = ep.agents[0].waypoints[0]
        # On the plan, straight above the given point (the plan runs east-west there).
        assert np.hypot(*(plan[:, :2] - placed).T).min() < 0.05
        assert placed[0] == pytest.approx(10.48, abs=0.05) and placed[1] > 1.8


def test_c3_pedestrian_walks_at_the_robot_then_stops():
    ep = load_scenario("C3").episode(0)
    (ped,) = ep.agents
    assert ped.start_time == pytest.approx(2.0, abs=0.5)
    assert ped.speed == pytest.approx(1.4, rel=0.1)
    p0, p_end = ped.position(0.0), ped.position(60.0)
    assert abs(p0[1] - ep.start[1]) < 0.2 and abs(p_end[1] - ep.start[1]) < 0.2  # on the robot's line
    assert p_end[0] < p0[0]  # towards the robot
    assert ped.position(59.0) == pytest.approx(p_end)  # stopped


def test_c4_pedestrian_crosses_perpendicularly():
    sc = load_scenario("C4")
    ep = sc.episode(0)
    (ped,) = ep.agents
    direction = ped.waypoints[-1] - ped.waypoints[0]
    robot_dir = np.array(sc.goal[:2]) - np.array(sc.start[:2])
    assert abs(direction @ robot_dir) / (np.linalg.norm(direction) * np.linalg.norm(robot_dir)) < 1e-9
    assert ped.waypoints[0, 1] < ep.start[1] < ped.waypoints[-1, 1]


def test_seeds_vary_start_and_agents_and_repeat_exactly():
    sc = load_scenario("C3")
    a, b, a2 = sc.episode(0), sc.episode(2), sc.episode(0)
    assert a.start != b.start
    assert a.agents[0].start_time != b.agents[0].start_time
    assert a.start == a2.start and a.agents[0].speed == a2.agents[0].speed



# Seeds whose first draw of the start noise put the footprint on an obstacle (C2's end in room
# X lies 0.2 m from its walls; C1's near a wall): the builder draws again until it is clear.
SEEDS_WITH_A_BLOCKED_FIRST_DRAW = (("C2", 785547), ("C2", 692737), ("C2", 227), ("C2", 241), ("C1", 108))


@pytest.mark.parametrize(("name", "seed"), SEEDS_WITH_A_BLOCKED_FIRST_DRAW)
def test_a_start_drawn_into_an_obstacle_is_drawn_again_until_clear(name, seed):
    sc = load_scenario(name)
    nominal = sc.start if seed % 2 == 0 else sc.goal
    rng = np.random.default_rng([seed, 0])
    first = [nominal[0] + rng.normal(0.0, 0.05), nominal[1] + rng.normal(0.0, 0.05)]
    ep = sc.episode(seed)
    assert ep.start[:2] != pytest.approx(first)  # the first draw was refused
    sim = Simulation(ep)  # raises ScenarioError when the footprint touches an obstacle
    assert sim.state.x == ep.start[0] and sim.state.y == ep.start[1]
    assert math.hypot(ep.start[0] - nominal[0], ep.start[1] - nominal[1]) < 5 * sc.noise["start_xy"]
    assert sc.episode(seed).start == ep.start  # the redraw is the seed's too


def test_a_clear_first_draw_keeps_the_episode_of_its_seed():
    # Starts and agents as the builder drew them before starts were redrawn (C2 seeds 0 and 1,
    # C1 seed 3, C3 seed 4): a seed whose first draw is clear keeps exactly its episode.
    c2 = load_scenario("C2")
    assert c2.episode(0).start == (9.00628651105467, 4.493394756835435, 0.032021132522164104)
    assert c2.episode(1).start == (11.51727920960324, 3.5410809071750577, -1.5542707997806238)
    assert c2.episode(1).agents[0].waypoints.tolist() == [[10.480113546810534, 1.8663027270579406]]
    assert load_scenario("C1").episode(3).start == (6.002045956069259, 4.772216748434292, 1.5916975959260822)
    (ped,) = load_scenario("C3").episode(4).agents
    assert load_scenario("C3").episode(4).start == (1.9674104423694154, 4.9912641353837115, 0.08318619956955985)
    assert (ped.speed, ped.start_time) == (1.4300596329586082, 1.580836023895602)
    assert ped.waypoints.tolist() == [[12.876486584377272, 5.060380241397161], [5.876486584377273, 5.060380241397161]]


def test_start_noise_that_never_gives_a_clear_start_is_refused_by_name():
    sc = load_scenario("C2")
    wild = dataclasses.replace(sc, noise={**sc.noise, "start_xy": 1000.0})  # every draw is off the map
    with pytest.raises(ScenarioError, match=r"scenario C2: no clear start within 100 draws .* seed 3: .* outside the map"):
        wild.episode(3)

def test_barn_world_geometry():
    world = barn.barn_world(0)
    grid = barn.barn_data()["grids"][0]
    r, c = np.argwhere(grid == 1)[5]
    x, y = -4.425 + 0.15 * r, 5.175 + 0.15 * c
    assert world.is_occupied_at(x, y) and world.is_occupied_at(x + 0.07, y - 0.07)
    free_r, free_c = np.argwhere(grid == 0)[len(np.argwhere(grid == 0)) // 2]
    assert not world.is_occupied_at(-4.425 + 0.15 * free_r, 5.175 + 0.15 * free_c)
    # Entry corridor walls and back wall, open beyond the field.
    assert world.is_occupied_at(-4.425, 2.0) and world.is_occupied_at(-0.075, 2.0)
    assert world.is_occupied_at(-2.25, 0.075)
    assert not world.is_occupied_at(-2.25, 12.0)
    assert not world.is_occupied_at(*barn.START[:2]) and not world.is_occupied_at(*barn.GOAL[:2])


def test_barn_episode_rules():
    ep = barn.barn_episode(17)
    assert ep.start == barn.START and ep.goal == barn.GOAL
    assert ep.config.goal_radius == 1.0 and ep.config.time_limit == 100.0
    assert ep.lidar.fov == pytest.approx(math.radians(270))
    assert Simulation(ep).plan is not None
    with pytest.raises(ValueError, match="0..299"):
        barn.barn_episode(300)


def test_barn_reference_path_and_score():
    cells = barn.barn_data()["path_3"].astype(float)
    pts = np.vstack([[-2.25, 3.0], np.column_stack([0.15 * cells[:, 0] - 4.575, 0.15 * cells[:, 1] + 5.075]), [-2.25, 13.0]])
    length = float(np.hypot(*np.diff(pts, axis=0).T).sum())
    assert barn.reference_path_length(3) == pytest.approx(length)
    ot = barn.optimal_time(3)
    assert ot == pytest.approx(length / 2.0)
    assert barn.barn_score(True, ot, ot) == pytest.approx(0.5)  # clipped at 2 OT
    assert barn.barn_score(True, 4 * ot, ot) == pytest.approx(0.25)
    assert barn.barn_score(True, 20 * ot, ot) == pytest.approx(0.125)  # clipped at 8 OT
    assert barn.barn_score(False, 4 * ot, ot) == 0.0


def test_barn_data_folder_comes_from_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("HLP_SHARED_DIR", str(tmp_path))
    assert barn.barn_file() == tmp_path / "data" / "barn" / "barn.npz"
    barn._load.cache_clear()
    with pytest.raises(barn.BarnDataError, match="BARN data not found"):
        barn.barn_world(0)
    barn._load.cache_clear()


def test_unknown_map_plans_straight_then_learns_obstacles():
    from nav_sim.planners.pure_pursuit import PurePursuitPlanner

    ep = barn.barn_episode(0)
    assert not ep.config.known_map and ep.config.replan_period == 1.0
    sim = Simulation(ep)
    # Nothing known yet: the first plan is the straight line to the goal.
    assert np.allclose(sim.plan[:, 0], barn.START[0], atol=0.08)
    assert not sim.local_costmap.update((*barn.START[:2], 1.57), barn.START[:2], np.zeros((0, 2))).any()
    ep.config.time_limit = 6.0
    sim.run(PurePursuitPlanner(max_v=1.0))
    seen = sim.global_costmap.obstacles == 254
    # Returns land on obstacle faces (plus noise): every learned cell touches a true obstacle.
    from scipy import ndimage

    near_truth = ndimage.binary_dilation(ep.world.occupied, structure=np.ones((3, 3), bool))
    assert seen.sum() > 100 and np.all(near_truth[seen])
    # The straight line ran into what was seen: the path was replanned around it.
    assert np.abs(sim.plan[:, 0] - barn.START[0]).max() > 0.5
    assert sim.plan[0, 1] > barn.START[1] + 1.0
    known = Simulation(barn.barn_episode(0, known_map=True))
    assert (known.global_costmap.combine() == 254).sum() == ep.world.occupied.sum()
