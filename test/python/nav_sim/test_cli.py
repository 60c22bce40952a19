"""The command line: a run with tables and plots, the baseline table, BARN, map export."""

import json

from nav_sim.cli import main


def test_run_writes_tables_and_plots(tmp_path, capsys):
    out = tmp_path / "res"
    assert main(["run", "--scenario", "C4", "--planner", "pure_pursuit", "--seeds", "2", "--out", str(out), "--quiet"]) == 0
    for name in ("summary.md", "summary.csv", "summary.json", "runs.csv", "C4_trajectories.png", "C4_timeseries.png"):
        assert (out / name).stat().st_size > 0
    assert (out / "C4_trajectories.png").read_bytes()[:4] == b"\x89PNG"
    doc = json.loads((out / "summary.json").read_text())
    assert doc["aggregates"]["C4"]["pure_pursuit"]["runs"] == 2
    assert "| Time (s) |" in capsys.readouterr().out


def test_baseline_covers_c1_to_c4(tmp_path):
    out = tmp_path / "baseline"
    assert main(["baseline", "--out", str(out), "--seeds", "1", "--quiet"]) == 0
    header = next(line for line in (out / "summary.md").read_text().splitlines() if line.startswith("| |"))
    assert header == "| | C1 pure_pursuit | C2 pure_pursuit | C3 pure_pursuit | C4 pure_pursuit |"
    assert all((out / f"C{k}_trajectories.png").exists() for k in range(1, 5))


def test_barn_and_export(tmp_path):
    out = tmp_path / "barn"
    assert main(["barn", "--planner", "pure_pursuit", "--planner-param", "max_v=1.0", "--worlds", "5", "--out", str(out), "--quiet"]) == 0
    doc = json.loads((out / "summary.json").read_text())
    (run,) = doc["runs"]
    assert run["world"] == 5 and "score" in run
    assert main(["export-map", "--scenario", "C1", "--out", str(tmp_path / "maps")]) == 0
    assert (tmp_path / "maps" / "C1.pgm").exists()


def test_unavailable_planner_exits_with_a_message(tmp_path, capsys):
    import pytest

    with pytest.raises(SystemExit, match="cannot import module"):
        main(["run", "--scenario", "C4", "--planner", "nowhere_xyz:P", "--out", str(tmp_path)])
