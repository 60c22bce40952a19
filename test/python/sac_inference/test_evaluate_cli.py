"""The evaluation command: any seed, last line ``success_rate: X``, clear failure on a bad model."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from sac_inference.evaluate_model import main
from sac_inference.evaluation import Purpose, evaluate

REPO_ROOT = Path(__file__).resolve().parents[3]


def test_prints_success_rate_last_for_any_seed(random_model: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--model", str(random_model), "--episodes", "3", "--seed", "987654"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[-1].startswith("success_rate: ")
    assert 0.0 <= float(lines[-1].split(": ")[1]) <= 1.0
    assert "episodes: 3 seed: 987654" in lines[-3]


def test_moving_obstacles_flag_is_reported_and_checked(random_model: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--model", str(random_model), "--episodes", "2", "--seed", "1", "--moving-obstacles", "3"]) == 0
    assert "moving_obstacles: 3" in capsys.readouterr().out
    with pytest.raises(SystemExit):
        main(["--model", str(random_model), "--episodes", "2", "--moving-obstacles", "-1"])
    assert "--moving-obstacles must be >= 0" in capsys.readouterr().err


def test_people_and_goal_rule_flags_are_checked(random_model: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--model", str(random_model), "--episodes", "2", "--seed", "1", "--moving-obstacles", "3", "--moving-oblivious-fraction", "1"]) == 0
    assert capsys.readouterr().out.strip().splitlines()[-1].startswith("success_rate: ")
    for flags, message in (
        (["--handover-oblivious-fraction", "2"], "--handover-oblivious-fraction must be in [0, 1]"),
        (["--moving-oblivious-fraction", "-1"], "--moving-oblivious-fraction must be in [0, 1]"),
        (["--handover-goal-rules", "first_free,farthest"], "--handover-goal-rules must be a comma-separated list"),
    ):
        with pytest.raises(SystemExit):
            main(["--model", str(random_model), "--episodes", "2", *flags])
        assert message in capsys.readouterr().err


def test_evaluation_is_reproducible_and_seed_dependent() -> None:
    # A policy that drives straight at full speed: the outcome depends only on the episodes drawn.
    def straight(images, vectors):
        return [[1.0, 0.0]] * len(images)

    a = evaluate(straight, 12, seed=4, purpose=Purpose.EVALUATION)
    b = evaluate(straight, 12, seed=4, purpose=Purpose.EVALUATION, parallel=3)
    c = evaluate(straight, 12, seed=5, purpose=Purpose.EVALUATION)
    assert (a.successes, a.collisions, a.timeouts) == (b.successes, b.collisions, b.timeouts)
    assert a.successes + a.collisions + a.timeouts == 12
    assert (a.successes, a.collisions, a.timeouts, a.mean_steps) != (c.successes, c.collisions, c.timeouts, c.mean_steps)


def test_missing_model_exits_with_status_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--model", str(tmp_path / "none.pt"), "--episodes", "1"]) == 2
    assert "model file not found" in capsys.readouterr().err


def test_script_runs_from_a_source_checkout(random_model: Path) -> None:
    result = subprocess.run(
        [sys.executable, str(REPO_ROOT / "scripts" / "evaluate_sac"), "--model", str(random_model), "--episodes", "2", "--seed", "3"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip().splitlines()[-1].startswith("success_rate: ")
