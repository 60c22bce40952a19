"""Training on the hand-over scenarios with the polar-v2 observation (oblivious people, the visible goal rule among the
rules drawn): a short real run, resumed, selected and exported with its options."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from sac_inference.evaluate_model import main as evaluate_main
from sac_inference.export import env_config_of, export
from sac_inference.policy import load_policy
from sac_inference.select_actor import validate_actor
from sac_inference.train import TrainOptions, train


def options(output_dir: Path, total: int) -> TrainOptions:
    return TrainOptions(
        seed=3,
        total_env_steps=total,
        num_envs=2,
        learning_starts=60,
        buffer_size=1_000,
        batch_size=16,
        hidden=32,
        validate_every=10_000,
        validation_episodes=2,
        checkpoint_every=100,
        log_every=40,
        curriculum_env_steps=100,
        output_dir=str(output_dir),
        torch_threads=1,
        progress=False,
        observation_version="polar-v2",
        scenarios="mixed",
        handover_fraction=0.5,
        moving_obstacles_max=3,
        moving_speed_min=0.5,
        moving_speed_max=1.6,
        handover_oblivious_fraction=0.5,
        moving_oblivious_fraction=0.5,
        handover_goal_rules="after_blocked,visible",
    )


def test_mixed_polar_v2_training_runs_resumes_and_exports(tmp_path: Path, capsys) -> None:
    run = tmp_path / "run"
    summary = train(options(run, 120))
    assert summary["env_steps"] == 120 and summary["updates"] == 31
    resumed = train(options(run, 160), resume=True)
    assert resumed["env_steps"] == 160
    records = [json.loads(line) for line in (run / "log.jsonl").read_text().splitlines()]
    assert sum("validation_success" in r for r in records) == 2
    assert (run / "learning_curve.png").is_file()
    config = env_config_of(run / "final_actor.pt")
    assert config.scenarios == "mixed" and config.polar.version == "polar-v2"
    assert config.handover_oblivious_fraction == 0.5 and config.scenario.moving_oblivious_fraction == 0.5
    assert config.handover_goal_rules == ("after_blocked", "visible")
    result = validate_actor(run / "final_actor.pt", 2, seed=1)
    assert result.episodes == 2
    card = export(run / "final_actor.pt", tmp_path / "model.pt", episodes=2, seed=0, training_dir=run, commit="test")
    assert card["observation_version"] == "polar-v2" and card["training_options"]["scenarios"] == "mixed"
    assert card["training_options"]["handover_goal_rules"] == "after_blocked,visible"
    assert card["training_options"]["handover_oblivious_fraction"] == 0.5
    policy = load_policy(tmp_path / "model.pt")
    assert policy.commands(np.zeros((1, 4, 48, 30), np.float32), np.zeros((1, 5), np.float32)).shape == (1, 2)
    capsys.readouterr()
    assert evaluate_main(["--model", str(tmp_path / "model.pt"), "--episodes", "2", "--seed", "1", "--scenarios", "handover"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert "scenarios: handover" in out[-3] and out[-1].startswith("success_rate: ")
