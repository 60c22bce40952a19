"""The CI version of the episode soak (bench/soak_episodes.py runs 1000): 50 mixed episodes through
the bound DWA core, and 50 through the bound hybrid core (DWA and the in-process SAC model), each in
one process, none failing, resident memory bounded after the warm-up, every cycle's latency recorded."""

from __future__ import annotations

import pytest

from nav_sim.soak import run_soak, soak_jobs

pytest.importorskip("dwa_core", reason="dwa_core is built by the catkin build (make setup)")

EPISODES = 50
WARMUP = 10
# Episodes are cut at 20 simulated seconds to bound the CI time; the soak is about repetition.
OVERRIDES = {"time_limit": 20.0}


@pytest.mark.parametrize("planner", ["dwa", "hybrid"])
def test_fifty_mixed_episodes_run_without_failure_or_memory_growth(planner: str) -> None:
    if planner == "hybrid":
        pytest.importorskip("hlp_core", reason="hlp_core is built by the catkin build (make setup)")
    jobs = soak_jobs(EPISODES, planner, seed=13)
    scenarios = {job.scenario.split(":")[0] for job in jobs}
    assert scenarios == {"barn", "C1", "C2", "C3", "C4"}, scenarios
    report = run_soak(jobs, WARMUP, OVERRIDES, window=10)
    assert report.episodes == EPISODES
    assert report.failures == [], report.failures
    assert sum(report.outcomes.values()) == EPISODES
    assert report.growth < 0.05, report.summary()
    # Latency is measured (bench/soak_episodes.py judges its drift), not judged here.
    assert [w.first_episode for w in report.latency] == [0, 10, 20, 30, 40]
    assert all(w.cycles > 0 and 0.0 < w.p50_ms <= w.p99_ms <= w.max_ms for w in report.latency), report.latency


def test_soak_records_an_episode_error_as_a_failure_and_goes_on() -> None:
    jobs = soak_jobs(3, "dwa", seed=1)
    jobs[1].scenario = "no_such_scenario"
    report = run_soak(jobs, 0, OVERRIDES)
    assert report.episodes == 3
    assert report.outcomes["failure"] == 1 and len(report.failures) == 1
    assert "no_such_scenario" in report.failures[0]


def test_warmup_must_leave_episodes_to_measure() -> None:
    with pytest.raises(ValueError, match="warmup"):
        run_soak(soak_jobs(2, "dwa"), 2)
    with pytest.raises(ValueError, match="window"):
        run_soak(soak_jobs(2, "dwa"), 0, window=0)
