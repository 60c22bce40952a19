"""The paper's table beside ours, the hybrid relative to SAC and DWA, and `nav_sim evaluate`."""

import json
import math

import pytest

from nav_sim.cli import main
from nav_sim.paper_table import PAPER_TABLE, paper_markdown, relative_differences, relative_markdown


def entry(time, distance, collision=0.0):
    stat = lambda m: {"mean": m, "std": 0.0}
    return {
        "time": stat(time), "distance": stat(distance), "speed": stat(distance / time), "collision_pct": collision,
        "success_pct": 100.0 - collision, "timeout_pct": 0.0, "failures": 0, "runs": 10,
        "min_clearance": stat(0.2), "accel_v": stat(0.1), "accel_w": stat(0.2), "jerk": stat(0.3),
        "compute_ms_mean": stat(2.0), "compute_ms_max": stat(9.0), "modes": {"dwa": 0.75, "sac": 0.25},
    }


def fake_aggregates():
    return {
        "C1": {"dwa": entry(20.0, 7.0, 50.0), "sac": entry(40.0, 10.0), "hybrid": entry(20.0, 8.0)},
        "C4": {"dwa": entry(10.0, 9.0), "sac": entry(16.0, 12.0), "hybrid": entry(12.0, 9.0)},
    }


def test_paper_headline_is_the_mean_of_per_scenario_differences():
    rel = relative_differences(fake_aggregates())
    # The paper's own figures: 26 % less time and 18 % shorter paths than SAC over C1-C3.
    assert rel["sac"]["time"]["paper_mean"] == pytest.approx(-26.2, abs=0.1)
    assert rel["sac"]["distance"]["paper_mean"] == pytest.approx(-18.3, abs=0.1)
    assert rel["sac"]["time"]["scenarios"] == pytest.approx({"C1": -50.0, "C4": -25.0})
    assert rel["sac"]["time"]["mean"] == pytest.approx(-37.5)
    assert math.isnan(rel["sac"]["time"]["mean_c1_c3"])  # C2 and C3 were not run
    assert rel["dwa"]["distance"]["scenarios"]["C4"] == pytest.approx(0.0)
    lines = relative_markdown(rel).splitlines()
    assert lines[0] == "| hybrid vs | C1 | C2 | C3 | C4 | mean C1-C3 | mean, all |"
    assert "| time vs sac | -50% | n/a | n/a | -25% | n/a | -38% |" in lines
    assert "| time vs sac, paper | -43% | -17% | -18% | — | -26% | — |" in lines


def test_missing_baseline_is_named():
    agg = {"C1": {"dwa": entry(20.0, 7.0), "hybrid": entry(20.0, 8.0)}}
    rel = relative_differences(agg)
    assert rel["sac"]["time"]["missing"] == ["C1: sac"]
    assert relative_markdown(rel).splitlines()[-1] == "- no runs of sac in C1"


def test_paper_numbers_sit_under_ours():
    md = paper_markdown(fake_aggregates())
    lines = md.splitlines()
    assert lines[0] == "| | C1 DWA | C1 SAC | C1 Hybrid | C4 DWA | C4 SAC | C4 Hybrid |"
    assert lines[2].startswith("| Time (s) | 20.00 ± 0.00 | 40.00 ± 0.00 |")
    assert lines[3] == "| Time (s), paper | 21.80 | 37.20 | 21.10 | — | — | — |"
    assert "| Collision (%), paper | 50% | 0% | 0% | — | — | — |" in md
    assert "| Cycles in mode sac (%) | 25% |" in md
    assert PAPER_TABLE["C2"]["dwa"]["collision_pct"] == 100.0


def test_evaluate_skips_unavailable_planners_with_a_message(tmp_path, capsys):
    out = tmp_path / "eval"
    args = ["evaluate", "--planner", "pure_pursuit", "--planner", "nowhere_xyz:Planner", "--scenario", "C4",
            "--seeds", "2", "--out", str(out), "--quiet", "--no-plots"]
    assert main(args) == 0
    err = capsys.readouterr().err
    assert "skipping planner 'nowhere_xyz:Planner'" in err and "cannot import module" in err
    doc = json.loads((out / "summary.json").read_text())
    assert doc["planners_skipped"] == ["nowhere_xyz:Planner"]
    assert doc["aggregates"]["C4"]["pure_pursuit"]["runs"] == 2
    assert doc["wall_time_s"] > 0
    with pytest.raises(SystemExit, match="none of the planners"):
        main(["evaluate", "--planner", "nowhere_xyz:Planner", "--scenario", "C4", "--out", str(out)])
