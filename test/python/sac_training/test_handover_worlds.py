"""Hand-over worlds: every layout solvable, unmapped obstacles unknown to the map, plans on the known map."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sac_training.handover_world import LAYOUTS, WorldGenerator, WorldParams

GENERATOR = WorldGenerator(WorldParams())


@pytest.mark.parametrize("layout", LAYOUTS)
def test_every_layout_is_solvable_and_planned_on_the_known_map(layout: str) -> None:
    for seed in range(4):
        world = GENERATOR.generate(np.random.default_rng(seed), 1.0, layout)
        assert world.layout == layout
        assert GENERATOR.connected(world.true_occupied, world.start[:2], world.goal)
        np.testing.assert_allclose(world.plan[0, :2], world.start[:2])
        np.testing.assert_allclose(world.plan[-1, :2], world.goal)
        # the plan avoids the known walls (inscribed radius)
        clearance = GENERATOR.clearance(world.known_occupied)
        cells = (world.plan[:, :2] / world.resolution).astype(int)
        assert clearance[cells[:, 1], cells[:, 0]].min() > 0.2
        # everything the map knows is real; unmapped obstacles are real but unknown
        assert not (world.known_occupied & ~world.true_occupied).any()
        assert (world.unmapped > 0) == bool((world.true_occupied & ~world.known_occupied).any())


def test_u_turn_plans_turn_around_and_dead_ends_block_the_plan() -> None:
    for seed in range(4):
        world = GENERATOR.generate(np.random.default_rng(seed), 1.0, "uturn")
        headings = np.arctan2(np.diff(world.plan[:, 1]), np.diff(world.plan[:, 0]))
        turn = np.angle(np.exp(1j * (headings[-5:].mean() - headings[:5].mean())))
        assert abs(turn) > 2.0  # about 180 degrees
        pocket = GENERATOR.generate(np.random.default_rng(seed), 1.0, "dead_end")
        cells = (pocket.plan[:, :2] / pocket.resolution).astype(int)
        assert pocket.true_occupied[cells[:, 1], cells[:, 0]].any()  # the plan runs through the unmapped pocket


def test_appearing_obstacles_lie_on_the_plan_and_keep_the_world_solvable() -> None:
    found = 0
    for seed in range(40):
        world = GENERATOR.generate(np.random.default_rng(seed), 1.0)
        for a in world.appearing:
            found += 1
            assert np.min(np.hypot(world.plan[:, 0] - a.x, world.plan[:, 1] - a.y)) <= 0.26
            with_it = world.true_occupied.copy()
            GENERATOR.disc(with_it, a.x, a.y, a.radius)
            assert GENERATOR.connected(with_it, world.start[:2], world.goal)
            assert a.trigger_progress >= 0.0
    assert found >= 5


def test_worlds_are_a_function_of_the_seed_and_difficulty_zero_is_plain() -> None:
    a = GENERATOR.generate(np.random.default_rng(11), 1.0)
    b = GENERATOR.generate(np.random.default_rng(11), 1.0)
    assert a.layout == b.layout and np.array_equal(a.true_occupied, b.true_occupied) and a.walkers == b.walkers
    for seed in range(10):
        plain = GENERATOR.generate(np.random.default_rng(seed), 0.0, "open")
        assert plain.walkers == () and plain.appearing == () and plain.unmapped == 0


def test_bad_arguments() -> None:
    with pytest.raises(ValueError, match="unknown layout"):
        GENERATOR.generate(np.random.default_rng(0), 1.0, "maze")
    with pytest.raises(ValueError, match="difficulty"):
        GENERATOR.generate(np.random.default_rng(0), 1.5)
    with pytest.raises(ValueError, match="layout_weights"):
        WorldGenerator(WorldParams(layout_weights=(1.0, 1.0)))
    assert math.isclose(sum(WorldParams().layout_weights), 1.0)
