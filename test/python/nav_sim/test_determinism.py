"""Same seed, same run; different seeds, different runs."""

import numpy as np

from nav_sim.batch import BatchRunner, Job


def run(scenario, seed):
    return BatchRunner().run(Job(scenario, "pure_pursuit", seed))


def test_same_seed_gives_identical_traces():
    a, b = run("C4", 3), run("C4", 3)
    assert a.outcome == b.outcome and a.time == b.time
    assert np.array_equal(a.trace.states, b.trace.states)
    assert np.array_equal(a.trace.cycles, b.trace.cycles)
    assert np.array_equal(a.trace.front, b.trace.front, equal_nan=True)


def test_different_seeds_differ():
    a, b = run("C4", 3), run("C4", 4)
    assert not np.array_equal(a.trace.states[:50], b.trace.states[:50])
