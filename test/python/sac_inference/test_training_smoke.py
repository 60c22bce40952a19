"""A few hundred steps of real training, checkpoint resume, and the augmentation."""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from sac_inference.env import EnvConfig
from sac_inference.export import actor_from_checkpoint, env_config_of, export
from sac_inference.networks import LEGACY_ENCODER_CHANNELS, encoder_channels_of
from sac_inference.policy import load_policy, sha256_of
from sac_inference.select_actor import main as select_main
from sac_inference.select_actor import validate_actor
from sac_inference.train import (
    SacAgent,
    TrainOptions,
    options_from_dict,
    parse_channels,
    parse_options,
    random_shift,
    save_actor,
    target_entropy_at,
    train,
    training_env_config,
)


def smoke_options(output_dir: Path, total: int) -> TrainOptions:
    return TrainOptions(
        seed=5,
        total_env_steps=total,
        num_envs=2,
        learning_starts=100,
        updates_per_env_step=0.5,
        buffer_size=2_000,
        batch_size=32,
        validate_every=10_000,
        validation_episodes=3,
        checkpoint_every=100,
        log_every=100,
        curriculum_env_steps=200,
        output_dir=str(output_dir),
        torch_threads=1,
        progress=False,
    )


def test_training_runs_checkpoints_and_resumes(tmp_path: Path) -> None:
    summary = train(smoke_options(tmp_path, 200))
    assert summary["env_steps"] == 200
    # 2 envs, 0.5 updates per env step: one update per round from env step 100 to 200 -> 51 updates
    assert summary["updates"] == 51
    for name in ("checkpoint.pt", "replay.npz", "best_actor.pt", "final_actor.pt", "summary.json", "log.jsonl"):
        assert (tmp_path / name).is_file(), name
    records = [json.loads(line) for line in (tmp_path / "log.jsonl").read_text().splitlines()]
    losses = [r["critic_loss"] for r in records if "critic_loss" in r]
    assert losses and all(math.isfinite(x) for x in losses)
    assert any("validation_success" in r for r in records)

    resumed = train(smoke_options(tmp_path, 260), resume=True)
    assert resumed["env_steps"] == 260
    assert resumed["updates"] == 51 + 30
    actor = actor_from_checkpoint(tmp_path / "final_actor.pt")
    with torch.no_grad():
        command = actor(torch.zeros(1, 2, 48, 30), torch.zeros(1, 5))
    assert command.shape == (1, 2) and torch.all(torch.isfinite(command))


def test_parse_options_maps_flags_to_fields() -> None:
    options, resume = parse_options(["--total-env-steps", "1234", "--augment-pad", "0", "--progress", "false", "--resume"])
    assert options.total_env_steps == 1234 and options.augment_pad == 0 and options.progress is False
    assert resume


def test_target_entropy_anneals_linearly_in_its_window() -> None:
    options = TrainOptions(target_entropy=None, final_target_entropy=-4.0, entropy_anneal_start=1000, entropy_anneal_env_steps=500)
    assert [target_entropy_at(options, step) for step in (0, 1000, 1250, 1500, 9999)] == [-2.0, -2.0, -3.0, -4.0, -4.0]
    fixed = TrainOptions(target_entropy=-1.5, final_target_entropy=None)
    assert target_entropy_at(fixed, 10**9) == -1.5
    parsed, _ = parse_options(["--final-target-entropy", "none", "--target-entropy", "-3"])
    assert parsed.final_target_entropy is None and parsed.target_entropy == -3.0
    with pytest.raises(SystemExit):
        parse_options(["--final-target-entropy", "low"])


def test_encoder_channels_flag_builds_that_encoder() -> None:
    options, _ = parse_options(["--encoder-channels", "4,8"])
    assert options.encoder_channels == (4, 8)
    convs = SacAgent(options, (2, 48, 30)).critic.encoder.convs
    assert [conv.out_channels for conv in convs] == [4, 8]
    for bad in ("", "8,x", "8,0", "-1"):
        with pytest.raises(argparse.ArgumentTypeError, match="comma-separated positive integers"):
            parse_channels(bad)


def test_models_without_recorded_channels_use_the_legacy_encoder() -> None:
    assert encoder_channels_of({"feature_dim": 64}) == LEGACY_ENCODER_CHANNELS
    assert encoder_channels_of({"encoder_channels": [8, 16, 32]}) == (8, 16, 32)


def test_moving_obstacles_option_reaches_the_training_environment() -> None:
    assert training_env_config(TrainOptions()).scenario.moving_obstacles_max == 0
    config = training_env_config(TrainOptions(moving_obstacles_max=2), EnvConfig(control_period=0.1))
    assert config.scenario.moving_obstacles_max == 2
    assert config.control_period == 0.1


def test_people_and_goal_rule_options_reach_the_environment_and_round_trip_through_a_saved_actor(tmp_path: Path) -> None:
    default = training_env_config(TrainOptions())
    assert default.handover_oblivious_fraction == 0.0 and default.scenario.moving_oblivious_fraction == 0.0
    assert default.handover_goal_rules == ("first_free", "after_blocked") == EnvConfig().handover_goal_rules
    options, _ = parse_options(
        ["--scenarios", "mixed", "--handover-oblivious-fraction", "0.4", "--moving-oblivious-fraction", "0.6", "--handover-goal-rules", "visible,first_free"]
    )
    config = training_env_config(options)
    assert config.handover_oblivious_fraction == 0.4 and config.scenario.moving_oblivious_fraction == 0.6
    assert config.handover_goal_rules == ("visible", "first_free")
    actor_file = tmp_path / "actor.pt"
    save_actor(SacAgent(options, config.polar.image_shape), config, actor_file, {})
    assert env_config_of(actor_file) == config
    # Runs saved before these options existed get the defaults.
    saved = dataclasses.asdict(options)
    for name in ("handover_oblivious_fraction", "moving_oblivious_fraction", "handover_goal_rules"):
        del saved[name]
    assert training_env_config(options_from_dict(saved)).handover_goal_rules == ("first_free", "after_blocked")
    for bad, match in (
        ({"handover_oblivious_fraction": 1.2}, "handover_oblivious_fraction must be in"),
        ({"moving_oblivious_fraction": -0.5}, "moving_oblivious_fraction must be in"),
        ({"handover_goal_rules": "first_free,nearest"}, "handover_goal_rules must be"),
        ({"handover_goal_rules": ""}, "handover_goal_rules must be"),
    ):
        with pytest.raises(ValueError, match=match):
            TrainOptions(**bad)


def test_training_with_moving_obstacles_runs(tmp_path: Path) -> None:
    options = smoke_options(tmp_path, 120)
    options.moving_obstacles_max = 2
    summary = train(options)
    assert summary["env_steps"] == 120 and summary["updates"] == 11


def test_random_shift_is_circular_in_angle_and_replicates_range() -> None:
    images = torch.arange(2 * 6 * 5, dtype=torch.float32).reshape(1, 2, 6, 5).repeat(64, 1, 1, 1)
    generator = torch.Generator().manual_seed(0)
    shifted = random_shift(images, 1, generator)
    assert shifted.shape == images.shape
    seen = set()
    for sample in shifted:
        # each sample equals the image rolled by dy in angle and shifted by dx (edge-replicated) in range
        matched = False
        for dy in (-1, 0, 1):
            rolled = torch.roll(images[0], shifts=dy, dims=1)
            for dx in (-1, 0, 1):
                idx = np.clip(np.arange(5) - dx, 0, 4)
                if torch.equal(sample, rolled[:, :, idx]):
                    matched = True
                    seen.add((dy, dx))
        assert matched
    assert len(seen) == 9
    assert torch.equal(random_shift(images, 0, generator), images)


@pytest.mark.parametrize("pad", [1, 2])
def test_random_shift_applies_the_generators_draws_per_sample(pad: int) -> None:
    # Sample i moves by the i-th of two randint draws (angle, then range), so a seeded run stays reproducible.
    images = torch.rand(40, 3, 8, 6, generator=torch.Generator().manual_seed(1))
    shifted = random_shift(images, pad, torch.Generator().manual_seed(9))
    replay = torch.Generator().manual_seed(9)
    dy = torch.randint(0, 2 * pad + 1, (40,), generator=replay)
    dx = torch.randint(0, 2 * pad + 1, (40,), generator=replay)
    for i in range(40):
        rolled = torch.roll(images[i], shifts=pad - int(dy[i]), dims=1)
        columns = np.clip(np.arange(6) + int(dx[i]) - pad, 0, 5)
        assert torch.equal(shifted[i], rolled[:, :, columns])


def test_n_step_returns_hand_computed() -> None:
    from sac_inference.train import NStepAccumulator, ReplayBuffer

    buffer = ReplayBuffer(10, (2, 4, 3), 5, 2)
    acc = NStepAccumulator(3, 0.5)

    def obs(k: int) -> dict:
        return {"image": np.zeros((2, 4, 3), np.float32), "vector": np.full(5, k, np.float32)}

    rewards = [1.0, 2.0, 4.0, 8.0, 16.0]
    for k, r in enumerate(rewards):
        acc.add(buffer, obs(k), np.zeros(2, np.float32), r, obs(k + 1), terminated=(k == 4), truncated=False)
    # step 0: 1 + 0.5 * 2 + 0.25 * 4 = 3, bootstrap from obs 3 with 0.125
    # step 1: 2 + 0.5 * 4 + 0.25 * 8 = 6, from obs 4
    # steps 2, 3, 4 end the episode: 4 + 4 + 4 = 12, 8 + 8 = 16, 16; terminal, from obs 5
    assert buffer.size == 5
    np.testing.assert_allclose(buffer.rewards[:5, 0], [3.0, 6.0, 12.0, 16.0, 16.0])
    np.testing.assert_allclose(buffer.discounts[:5, 0], [0.125, 0.125, 0.125, 0.25, 0.5])
    np.testing.assert_array_equal(buffer.terminals[:5, 0], [0, 0, 1, 1, 1])
    np.testing.assert_array_equal(buffer.next_vectors[:5, 0], [3, 4, 5, 5, 5])
    np.testing.assert_array_equal(buffer.vectors[:5, 0], [0, 1, 2, 3, 4])


def test_truncation_bootstraps_from_the_last_observation() -> None:
    from sac_inference.train import NStepAccumulator, ReplayBuffer

    buffer = ReplayBuffer(10, (2, 4, 3), 5, 2)
    acc = NStepAccumulator(3, 0.5)
    blank = {"image": np.zeros((2, 4, 3), np.float32), "vector": np.zeros(5, np.float32)}
    acc.add(buffer, blank, np.zeros(2, np.float32), 1.0, blank, terminated=False, truncated=False)
    acc.add(buffer, blank, np.zeros(2, np.float32), 2.0, blank, terminated=False, truncated=True)
    np.testing.assert_allclose(buffer.rewards[:2, 0], [2.0, 2.0])
    np.testing.assert_allclose(buffer.discounts[:2, 0], [0.25, 0.5])
    np.testing.assert_array_equal(buffer.terminals[:2, 0], [0, 0])


def test_export_writes_a_verified_model_with_its_card_and_every_evaluation(tmp_path: Path) -> None:
    train(smoke_options(tmp_path / "run", 120))
    output = tmp_path / "model.pt"
    card = export(tmp_path / "run" / "best_actor.pt", output, episodes=2, seed=3, training_dir=tmp_path / "run", commit="abc123", extra_seeds=(4, 5))
    policy = load_policy(output)
    assert policy.card == json.loads(json.dumps(card))
    assert card["sha256"] == sha256_of(output)
    assert card["training"]["source_commit"] == "abc123"
    assert card["training"]["env_steps"] == 120
    assert tuple(card["training_options"]["encoder_channels"]) == (8, 16, 32)
    assert [e["seed"] for e in (card["evaluation"], *card["extra_evaluations"])] == [3, 4, 5]
    for evaluation in (card["evaluation"], *card["extra_evaluations"]):
        assert evaluation["successes"] + evaluation["collisions"] + evaluation["timeouts"] == 2
    markdown = output.with_suffix(".md").read_text()
    assert card["sha256"] in markdown
    assert "evaluation with seed 5" in markdown


def test_select_actor_picks_the_best_validation_candidate(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    train(smoke_options(tmp_path / "run", 120))
    capsys.readouterr()
    best, final = tmp_path / "run" / "best_actor.pt", tmp_path / "run" / "final_actor.pt"
    results = [validate_actor(path, 4, seed=2) for path in (best, final)]
    target = tmp_path / "selected.pt"
    assert select_main([str(best), str(final), "--episodes", "4", "--seed", "2", "--threads", "1", "--copy-to", str(target)]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    expected = best if results[0].success_rate >= results[1].success_rate else final
    assert lines[-1] == f"selected: {expected}"
    assert f"success_rate {results[0].success_rate:.4f}" in lines[0]
    assert target.read_bytes() == expected.read_bytes()
    assert select_main([str(tmp_path / "missing.pt")]) == 2
    assert "candidate file not found" in capsys.readouterr().err


def test_polar_v2_training_plots_its_curve_and_exports_a_v2_model(tmp_path: Path) -> None:
    options = smoke_options(tmp_path / "run", 200)
    options.observation_version = "polar-v2"
    options.history_frames = 3
    options.moving_obstacles_max = 2
    options.moving_speed_min, options.moving_speed_max = 0.5, 1.6
    options.validate_every = 100
    summary = train(options)
    assert summary["env_steps"] == 200
    records = [json.loads(line) for line in (tmp_path / "run" / "log.jsonl").read_text().splitlines()]
    assert any("train_return_100" in r for r in records)
    assert sum("validation_return" in r for r in records) == 2
    curve = tmp_path / "run" / "learning_curve.png"
    assert curve.is_file() and curve.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    config = training_env_config(options)
    assert config.polar.version == "polar-v2" and config.polar.image_shape == (4, 48, 30)
    assert (config.scenario.moving_speed_min, config.scenario.moving_speed_max) == (0.5, 1.6)
    actor = actor_from_checkpoint(tmp_path / "run" / "best_actor.pt")
    output = tmp_path / "model_v2.pt"
    card = export(tmp_path / "run" / "best_actor.pt", output, episodes=2, seed=3, training_dir=tmp_path / "run", commit="abc123")
    assert card["observation_version"] == "polar-v2" and card["polar_spec"]["history_frames"] == 3
    policy = load_policy(output)
    images = (torch.rand(20, 4, 48, 30, generator=torch.Generator().manual_seed(0)) < 0.3).float()
    vectors = torch.zeros(20, 5)
    with torch.no_grad():
        eager = actor(images, vectors).numpy()
    assert np.max(np.abs(policy.commands(images.numpy(), vectors.numpy()) - eager)) <= 1e-6


def test_bad_observation_and_scenario_options_are_refused() -> None:
    with pytest.raises(ValueError, match="observation_version must be one of"):
        TrainOptions(observation_version="polar-v3")
    with pytest.raises(ValueError, match="needs history_frames >= 2"):
        TrainOptions(observation_version="polar-v2", history_frames=1)
    with pytest.raises(ValueError, match="scenarios must be one of"):
        TrainOptions(scenarios="barn")
    with pytest.raises(ValueError, match="handover_fraction"):
        TrainOptions(handover_fraction=1.5)


def test_a_polar_v2_run_started_from_a_polar_v1_model_first_acts_as_that_model(random_model: Path) -> None:
    options = TrainOptions(observation_version="polar-v2", history_frames=3, init_from=str(random_model))
    config = training_env_config(options)
    agent = SacAgent(options, config.polar.image_shape)
    agent.initialise_from_export(options.init_from)
    v1 = load_policy(random_model)
    rng = np.random.default_rng(0)
    images = rng.random((6, *config.polar.image_shape)).astype(np.float32)
    vectors = rng.uniform(-1, 1, (6, 5)).astype(np.float32)
    expected = config.limits.action_from_command(v1.commands(images[:, :2], vectors))
    np.testing.assert_allclose(agent.act(images, vectors, deterministic=True), expected, atol=1e-5)
    # The target encoder starts equal, and the history channels start at zero.
    first = agent.critic.encoder.convs[0].weight
    assert torch.equal(first, agent.critic_target.encoder.convs[0].weight)
    assert torch.count_nonzero(first[:, 2:]) == 0 and torch.count_nonzero(first[:, :2]) > 0


def test_init_from_a_model_with_other_sizes_names_the_mismatch(random_model: Path, tmp_path: Path) -> None:
    options = TrainOptions(hidden=64, init_from=str(random_model))
    agent = SacAgent(options, EnvConfig().polar.image_shape)
    with pytest.raises(ValueError, match=r"head\.net\.0\.weight"):
        agent.initialise_from_export(options.init_from)
    broken = tmp_path / "broken.pt"
    broken.write_bytes(b"not a model")
    with pytest.raises(ValueError, match="cannot load the exported model"):
        agent.initialise_from_export(broken)


def test_critic_warmup_trains_only_the_q_heads(random_model: Path) -> None:
    options = TrainOptions(init_from=str(random_model), critic_warmup_updates=3, actor_update_every=1, target_update_every=1, batch_size=8)
    agent = SacAgent(options, EnvConfig().polar.image_shape)
    agent.initialise_from_export(options.init_from)
    rng = np.random.default_rng(1)
    shape = EnvConfig().polar.image_shape
    batch = {
        "image": torch.rand(8, *shape),
        "next_image": torch.rand(8, *shape),
        "vector": torch.rand(8, 5),
        "next_vector": torch.rand(8, 5),
        "action": torch.rand(8, 2) * 2 - 1,
        "reward": torch.from_numpy(rng.normal(size=(8, 1)).astype(np.float32)),
        "terminal": torch.zeros(8, 1),
        "discount": torch.full((8, 1), 0.97),
    }
    generator = torch.Generator().manual_seed(0)
    frozen = {name: p.detach().clone() for name, p in [*agent.critic.encoder.named_parameters(), *(("actor." + n, p) for n, p in agent.actor.named_parameters())]}
    q_before = agent.critic.q1[0].weight.detach().clone()
    alpha = agent.alpha
    for _ in range(3):
        agent.update(batch, generator)
    current = dict([*agent.critic.encoder.named_parameters(), *(("actor." + n, p) for n, p in agent.actor.named_parameters())])
    for name, before in frozen.items():
        assert torch.equal(before, current[name]), name
    assert not torch.equal(q_before, agent.critic.q1[0].weight)
    assert agent.alpha == alpha
    agent.update(batch, generator)  # the warm-up is over: the encoder and the actor learn
    assert not torch.equal(frozen["convs.0.weight"], agent.critic.encoder.convs[0].weight)
    assert not torch.equal(frozen["actor.net.0.weight"], agent.actor.net[0].weight)
    with pytest.raises(ValueError, match="critic_warmup_updates"):
        TrainOptions(critic_warmup_updates=-1)


def random_batch(shape: tuple[int, int, int], size: int, seed: int) -> dict[str, torch.Tensor]:
    """A replay batch of random observations, actions and rewards."""
    rng = np.random.default_rng(seed)
    return {
        "image": torch.from_numpy((rng.random((size, *shape)) < 0.3).astype(np.float32)),
        "next_image": torch.from_numpy((rng.random((size, *shape)) < 0.3).astype(np.float32)),
        "vector": torch.from_numpy(rng.uniform(-1, 1, (size, 5)).astype(np.float32)),
        "next_vector": torch.from_numpy(rng.uniform(-1, 1, (size, 5)).astype(np.float32)),
        "action": torch.from_numpy(rng.uniform(-1, 1, (size, 2)).astype(np.float32)),
        "reward": torch.from_numpy(rng.normal(3.0, 2.0, (size, 1)).astype(np.float32)),
        "terminal": torch.zeros(size, 1),
        "discount": torch.full((size, 1), 0.97),
    }


def test_the_anchor_keeps_the_actor_near_the_started_policy(random_model: Path) -> None:
    shape = EnvConfig().polar.image_shape
    batch = random_batch(shape, 16, 4)
    drift = {}
    for weight in (0.0, 5.0):
        options = TrainOptions(init_from=str(random_model), anchor_weight=weight, actor_update_every=1, batch_size=16, actor_lr=3e-3, critic_lr=3e-3)
        torch.manual_seed(0)
        agent = SacAgent(options, shape)
        agent.initialise_from_export(options.init_from)
        assert (agent.anchor is not None) == (weight > 0)
        started = agent.act(batch["image"].numpy(), batch["vector"].numpy(), deterministic=True)
        generator = torch.Generator().manual_seed(0)
        gaps = [agent.update(batch, generator).get("anchor_gap") for _ in range(40)]
        now = agent.act(batch["image"].numpy(), batch["vector"].numpy(), deterministic=True)
        drift[weight] = float(np.mean((now - started) ** 2))
        if weight > 0:
            assert gaps[0] is not None and gaps[0] < 1e-3  # the actor starts as the anchor
            # The anchor itself never learns.
            reference = load_policy(random_model)
            expected = EnvConfig().limits.action_from_command(reference.commands(batch["image"].numpy(), batch["vector"].numpy()))
            with torch.no_grad():
                anchored = agent.anchor[1].sample(agent.anchor[0](batch["image"]), batch["vector"])[2].numpy()
            np.testing.assert_allclose(anchored, expected, atol=1e-5)
        else:
            assert all(gap is None for gap in gaps)
    assert drift[0.0] > 1e-3
    assert drift[5.0] < 0.25 * drift[0.0], drift


def test_anchor_options_are_checked() -> None:
    with pytest.raises(ValueError, match="needs init_from"):
        TrainOptions(anchor_weight=0.4)
    with pytest.raises(ValueError, match="anchor_weight must be a finite number >= 0"):
        TrainOptions(anchor_weight=-1.0, init_from="model.pt")
    with pytest.raises(ValueError, match="anchor_weight must be a finite number >= 0"):
        TrainOptions(anchor_weight=float("nan"), init_from="model.pt")


def test_a_resumed_anchored_run_keeps_its_anchor(random_model: Path, tmp_path: Path) -> None:
    options = dataclasses.replace(smoke_options(tmp_path, 210), init_from=str(random_model), anchor_weight=0.4)
    train(options)
    log = [json.loads(line) for line in (tmp_path / "log.jsonl").read_text().splitlines()]
    assert any("anchor_gap" in record for record in log), log[-1]
    resumed = train(dataclasses.replace(options, total_env_steps=320), resume=True)
    assert resumed["env_steps"] == 320
    log = [json.loads(line) for line in (tmp_path / "log.jsonl").read_text().splitlines()]
    assert "anchor_gap" in next(r for r in log if r.get("env_steps") == 300)


def test_a_run_can_start_from_an_actor_saved_by_another_run(tmp_path: Path) -> None:
    train(smoke_options(tmp_path / "first", 150))
    saved = tmp_path / "first" / "final_actor.pt"
    options = dataclasses.replace(smoke_options(tmp_path / "second", 0), init_from=str(saved))
    agent = SacAgent(options, EnvConfig().polar.image_shape)
    agent.initialise_from_export(saved)
    first = torch.load(saved, weights_only=False)
    for name, value in first["actor"].items():
        assert torch.equal(agent.actor.state_dict()[name], value), name
    for name, value in first["encoder"].items():
        assert torch.equal(agent.critic.encoder.state_dict()[name], value), name
