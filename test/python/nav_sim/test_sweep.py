"""Sweep backends: local worker processes and Ray give the serial results per seed; a hung or
crashing run is recorded as failed with its reason and the sweep goes on."""

import numpy as np
import pytest

from nav_sim.batch import Job
from nav_sim.sweep import LocalBackend, RayBackend, SerialBackend, SweepProgress, make_backend

SHORT = {"time_limit": 4.0}
SWITCHING = "nav_sim_test_support.planners:ModeSwitchingPlanner"


def jobs():
    return [Job("C4", "pure_pursuit", 1, {}, SHORT), Job("C3", SWITCHING, 2, {"near": 7.5}, SHORT), Job("C4", "pure_pursuit", 3, {}, SHORT)]


def assert_same_runs(a, b):
    assert [(r.scenario, r.planner, r.seed, r.outcome, r.time) for r in a] == [
        (r.scenario, r.planner, r.seed, r.outcome, r.time) for r in b
    ]
    for x, y in zip(a, b, strict=True):
        assert np.array_equal(x.trace.states, y.trace.states)
        assert x.trace.modes == y.trace.modes


@pytest.fixture(scope="module")
def serial_results():
    return SerialBackend().run(jobs(), SweepProgress(enabled=False))


def test_local_workers_reproduce_the_serial_runs(serial_results):
    seen = []
    results = LocalBackend(workers=2, timeout=120).run(jobs(), SweepProgress(enabled=False, on_result=seen.append))
    assert_same_runs(results, serial_results)
    assert len(seen) == 3
    assert "sac" in results[1].trace.modes


def test_local_hang_and_crash_are_failures_and_the_sweep_goes_on():
    batch = [
        Job("C4", "nav_sim_test_support.planners:HangingPlanner", 0, {}, SHORT),
        Job("C4", "nav_sim_test_support.planners:CrashingPlanner", 0, {}, SHORT),
        Job("C4", "pure_pursuit", 5, {}, SHORT),
    ]
    hang, crash, ok = LocalBackend(workers=2, timeout=8).run(batch, SweepProgress(enabled=False))
    assert hang.outcome == "failure" and "timed out after 8 s" in hang.message
    assert crash.outcome == "failure" and "exit code 3" in crash.message
    assert ok.outcome != "failure" and ok.trace is not None


def test_backend_names_and_bad_timeout():
    assert isinstance(make_backend("local", workers=2), LocalBackend)
    assert isinstance(make_backend("local", address="auto"), RayBackend)
    with pytest.raises(ValueError, match="unknown backend"):
        make_backend("cluster")
    with pytest.raises(ValueError, match="timeout"):
        LocalBackend(timeout=0)


def test_ray_backend_on_a_local_instance(serial_results):
    import ray

    try:
        backend = RayBackend(address=None, timeout=20, num_cpus=2)
        results = backend.run(jobs(), SweepProgress(enabled=False))
        assert_same_runs(results, serial_results)
        batch = [
            Job("C4", "nav_sim_test_support.planners:CrashingPlanner", 0, {}, SHORT),
            Job("C4", "nav_sim_test_support.planners:HangingPlanner", 0, {}, SHORT),
            Job("C4", "pure_pursuit", 1, {}, SHORT),
        ]
        crash, hang, ok = backend.run(batch, SweepProgress(enabled=False))
        assert crash.outcome == "failure" and "Ray task failed" in crash.message
        assert hang.outcome == "failure" and "timed out after 20 s" in hang.message
        assert ok.outcome == serial_results[0].outcome and np.array_equal(ok.trace.states, serial_results[0].trace.states)
    finally:
        ray.shutdown()
