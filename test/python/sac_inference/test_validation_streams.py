"""Validation on the training, static and moving streams: their environments, the score, training and selection."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from sac_inference.env import EnvConfig
from sac_inference.env_factory import make_env
from sac_inference.evaluation import Purpose, evaluate, reset_episode
from sac_inference.select_actor import main as select_main
from sac_inference.select_actor import validate_actor_on_streams
from sac_inference.train import TrainOptions, train
from sac_inference.validation_streams import parse_streams, stream_config, validate_streams


def goal_seeker(images: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """Full speed, turning towards the goal: succeeds in open episodes, collides in cluttered ones."""
    turn = np.clip(2.0 * vectors[:, 1], -1.0, 1.0)
    return np.stack([np.ones(len(vectors)), turn], axis=1).astype(np.float32)


def run_config() -> EnvConfig:
    """A run's environment: polar-v2, up to 3 movers at 0.5-1.6 m/s, a quarter of them oblivious."""
    config = EnvConfig().with_moving_obstacles(3).with_history_frames(3)
    return dataclasses.replace(
        config, scenario=dataclasses.replace(config.scenario, moving_speed_min=0.5, moving_speed_max=1.6, moving_oblivious_fraction=0.25)
    )


def test_stream_names_are_checked() -> None:
    assert parse_streams("training") == ("training",)
    assert parse_streams(" static , moving,training") == ("static", "moving", "training")
    for bad in ("", "static,,moving", "handover", "static,static"):
        with pytest.raises(ValueError, match="validation streams"):
            parse_streams(bad)


def test_each_stream_derives_its_environment_from_the_run() -> None:
    config = dataclasses.replace(run_config(), scenarios="mixed", handover_fraction=0.4)
    assert stream_config(config, "training") is config
    static = stream_config(config, "static")
    assert static.scenarios == "synthetic" and static.scenario.moving_obstacles_max == 0
    assert static.polar == config.polar  # the run's observation, history frames included
    moving = stream_config(config, "moving")
    assert moving.scenarios == "synthetic" and moving.scenario.moving_obstacles_max == 3
    assert (moving.scenario.moving_speed_min, moving.scenario.moving_speed_max) == (0.5, 1.6)
    assert moving.scenario.moving_oblivious_fraction == 0.0  # as the evaluation draws them
    with pytest.raises(ValueError, match="moving discs"):
        stream_config(EnvConfig(), "moving")
    with pytest.raises(ValueError, match="unknown validation stream"):
        stream_config(config, "handover")


def test_static_episodes_have_no_movers_and_moving_ones_do() -> None:
    counts: dict[str, list[int]] = {}
    for stream in ("static", "moving"):
        env = make_env(stream_config(run_config(), stream), difficulty=1.0)
        counts[stream] = []
        for index in range(20):
            reset_episode(env, Purpose.VALIDATION, 3, index)
            counts[stream].append(len(env.movers))
    assert max(counts["static"]) == 0
    assert max(counts["moving"]) > 0


def test_the_score_is_the_mean_success_over_the_streams() -> None:
    config = run_config()
    result = validate_streams(goal_seeker, ("static", "moving"), 12, 4, config)
    assert list(result.results) == ["static", "moving"]
    for stream, got in result.results.items():
        alone = evaluate(goal_seeker, 12, 4, Purpose.VALIDATION, config=stream_config(config, stream))
        assert (got.successes, got.collisions, got.timeouts) == (alone.successes, alone.collisions, alone.timeouts)
    rates = [r.success_rate for r in result.results.values()]
    assert result.score == pytest.approx(sum(rates) / 2)
    assert result.collisions == sum(r.collisions for r in result.results.values())
    record = result.record()
    assert record["validation_static_success"] == rates[0] and record["validation_moving_success"] == rates[1]
    assert result.describe().startswith(f"{result.score:.3f} (static ")
    # The training stream alone keeps the log as it was: no per-stream fields.
    assert validate_streams(goal_seeker, ("training",), 2, 4, EnvConfig()).record() == {}


def small_run(output_dir: Path, streams: str, movers: int) -> TrainOptions:
    return TrainOptions(
        seed=6,
        total_env_steps=120,
        num_envs=2,
        learning_starts=60,
        buffer_size=1_000,
        batch_size=16,
        validate_every=10_000,
        validation_episodes=3,
        checkpoint_every=10_000,
        log_every=60,
        curriculum_env_steps=100,
        moving_obstacles_max=movers,
        validation_streams=streams,
        output_dir=str(output_dir),
        torch_threads=1,
        progress=False,
        plot=False,
    )


def test_a_run_validates_on_its_streams_and_selection_ranks_by_their_mean(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(ValueError, match="needs moving_obstacles_max"):
        small_run(tmp_path / "x", "training,moving", 0)
    summary = train(small_run(tmp_path / "run", "training,static,moving", 2))
    records = [json.loads(line) for line in (tmp_path / "run" / "log.jsonl").read_text().splitlines()]
    validation = [r for r in records if "validation_success" in r][-1]
    rates = [validation[f"validation_{s}_success"] for s in ("training", "static", "moving")]
    assert validation["validation_success"] == pytest.approx(sum(rates) / 3)
    assert summary["best_validation_success"] == pytest.approx(validation["validation_success"])
    best, final = tmp_path / "run" / "best_actor.pt", tmp_path / "run" / "final_actor.pt"
    results = [validate_actor_on_streams(p, ("static", "moving"), 3, 2) for p in (best, final)]
    capsys.readouterr()
    assert select_main([str(best), str(final), "--episodes", "3", "--seed", "2", "--threads", "1", "--streams", "static,moving"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    expected = best if results[0].score >= results[1].score else final
    assert lines[-1] == f"selected: {expected}"
    assert f"success_rate {results[0].score:.4f} [static {results[0].results['static'].success_rate:.4f}, moving " in lines[0]
    with pytest.raises(SystemExit):
        select_main([str(best), "--streams", "static,handover"])
