"""Export a trained actor to TorchScript, evaluate it, and write its model card.

Usage::

    python -m sac_inference.export --actor results/sac/best_actor.pt \\
        --training-dir results/sac --output sac_inference/models/sacplanner_polar_v1.pt \\
        --episodes 500 --seed 0

The exported module is a traced DeterministicActor: tanh of the policy mean, rescaled to
(v m/s, w rad/s) by buffers inside the module. The card (``.json`` and a ``.md`` rendering)
records the training options, the source commit, the evaluation result, the observation
version and spec, and the SHA-256 of the ``.pt`` file.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import subprocess
import time
import zipfile
from pathlib import Path

import torch

from sac_inference.env import EnvConfig
from sac_inference.evaluation import Purpose, evaluate
from sac_inference.networks import ActorHead, DeterministicActor, PolarEncoder, encoder_channels_of
from sac_inference.observation import VECTOR_SIZE, PolarSpec
from sac_inference.policy import (
    VERSION_EXTRA_FILE,
    card_path_for,
    load_policy,
    sha256_of,
)


def env_config_of(actor_file: str | Path) -> EnvConfig:
    """The environment configuration (observation version included) a training file's actor was trained in."""
    from sac_inference.train import options_from_dict, training_env_config

    saved = torch.load(actor_file, map_location="cpu", weights_only=False)
    return training_env_config(options_from_dict(saved["options"]))


def actor_from_checkpoint(actor_file: str | Path, env_config: EnvConfig | None = None) -> DeterministicActor:
    """Rebuild the eager DeterministicActor from a ``best_actor.pt`` / ``final_actor.pt`` training file.

    ``env_config`` gives the observation spec and robot limits; default: the run's own (env_config_of).
    """
    env_config = env_config or env_config_of(actor_file)
    saved = torch.load(actor_file, map_location="cpu", weights_only=False)
    options = saved["options"]
    encoder = PolarEncoder(env_config.polar.image_shape, channels=encoder_channels_of(options), feature_dim=options["feature_dim"])
    encoder.load_state_dict(saved["encoder"])
    head = ActorHead(options["feature_dim"], VECTOR_SIZE, 2, options["hidden"])
    head.load_state_dict(saved["actor"])
    limits = env_config.limits
    return DeterministicActor(encoder, head, torch.from_numpy(limits.action_scale()), torch.from_numpy(limits.action_bias())).eval()


def save_torchscript(actor: DeterministicActor, path: str | Path, spec: PolarSpec | None = None) -> None:
    """Trace ``actor`` to TorchScript and save it with the observation version of ``spec`` (default PolarSpec()) embedded.

    The network has no data-dependent control flow, so the trace holds for any batch size.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    spec = spec or PolarSpec()
    example = (torch.zeros(2, *spec.image_shape), torch.zeros(2, VECTOR_SIZE))
    with torch.no_grad():
        traced = torch.jit.trace(actor.eval(), example)
    torch.jit.save(traced, str(path), _extra_files={VERSION_EXTRA_FILE: spec.version})
    strip_debug_records(path)


def strip_debug_records(path: Path) -> None:
    """Drop the archive's ``*.debug_pkl`` records, which hold the exporting machine's source paths.

    They only map operations back to source lines for error messages; loading does not need them.
    """
    with zipfile.ZipFile(path) as source:
        records = [(info, source.read(info)) for info in source.infolist() if not info.filename.endswith(".debug_pkl")]
    stripped = path.with_name(path.name + ".tmp")
    with zipfile.ZipFile(stripped, "w", compression=zipfile.ZIP_STORED) as target:
        for info, data in records:
            target.writestr(info, data)
    stripped.replace(path)


def source_commit() -> str:
    """Git commit of the source tree (with ``-dirty`` if it has uncommitted changes), or ``unknown``."""
    here = Path(__file__).resolve().parent
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "."], cwd=here, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return commit + ("-dirty" if dirty else "")


def card_markdown(card: dict) -> str:
    """Human-readable rendering of a model card."""
    ev = card.get("evaluation", {})
    tr = card.get("training", {})
    lines = [
        f"# Model card: {card['model_id']}",
        "",
        "SACPlanner actor (Soft Actor-Critic with DrQ/RAD augmentation) on the polar costmap observation.",
        "",
        f"- file: `{card['file']}`",
        f"- SHA-256: `{card['sha256']}`",
        f"- observation version: `{card['observation_version']}` (see docs/observation.md)",
        "- output: (v m/s, w rad/s), the deterministic policy mean rescaled inside the module",
        f"- source commit of the training code: `{tr.get('source_commit', 'unknown')}`",
        (
            f"- training: {tr.get('env_steps', '?')} env steps, {tr.get('episodes', '?')} episodes, {tr.get('updates', '?')} updates, "
            f"{tr.get('wall_s', 0) / 60:.1f} min wall time, {tr.get('updates_per_s', 0):.1f} updates/s, selected at env step "
            f"{tr.get('selected_env_steps', '?')} "
            + (
                f"with validation success {tr['validation_success']}"
                if tr.get("validation_success") is not None
                else "(the final actor; its file records no validation)"
            )
        ),
        *([started_from_line(tr["started_from"], tr.get("wall_s"))] if tr.get("started_from") else []),
        (
            f"- evaluation: success rate **{ev.get('success_rate', '?')}** on {ev.get('episodes', '?')} held-out episodes "
            f"(seed {ev.get('seed', '?')}; {ev.get('collisions', '?')} collisions, {ev.get('timeouts', '?')} timeouts)"
        ),
        f"- evaluation command: `{ev.get('command', '')}`",
        *([f"- selection: {card['selection']}"] if card.get("selection") else []),
        *(
            f"- evaluation with seed {extra['seed']}: success rate **{extra['success_rate']}** on {extra['episodes']} episodes "
            f"({extra['collisions']} collisions, {extra['timeouts']} timeouts)"
            for extra in card.get("extra_evaluations", [])
        ),
        "",
        "## Robot limits",
        "",
        "```json",
        json.dumps(card.get("robot_limits", {}), indent=2),
        "```",
        "",
        "## Polar observation spec",
        "",
        "```json",
        json.dumps(card["polar_spec"], indent=2),
        "```",
        "",
        "## Training options",
        "",
        "```json",
        json.dumps(card.get("training_options", {}), indent=2),
        "```",
        "",
    ]
    return "\n".join(lines)


def started_from_line(started: dict, wall_s: float | None) -> str:
    """The card's line on the model a fine-tuning run started from, and the wall time of all the runs together."""
    line = f"- started from: `{started['file']}` ({started.get('model_id', 'no card')})"
    if started.get("wall_s") is not None:
        line += f", itself trained in {started['wall_s'] / 60:.1f} min"
        has_lineage = "lineage_wall_s" in started
        before = started["lineage_wall_s"] if has_lineage else started["wall_s"]
        if has_lineage:
            line += f" ({before / 60:.1f} min with the runs it started from)"
        if wall_s is not None:
            line += f"; {'all runs' if has_lineage else 'both runs'} together {(before + wall_s) / 60:.1f} min"
    return line


def started_from(init_from: str | None) -> dict | None:
    """What a run with ``init_from`` started from: the model's file name, and its card's id, training wall time and
    ``lineage_wall_s`` (that time plus the runs the model itself started from, when its card names one) when the card
    is found (``init_from`` is tried as given, then against the repository root)."""
    if not init_from:
        return None
    path = Path(init_from)
    if not path.is_absolute() and not path.exists():
        path = Path(__file__).resolve().parents[1] / path
    started: dict = {"file": path.name}
    card_file = card_path_for(path)
    if card_file.is_file():
        card = json.loads(card_file.read_text())
        training = card.get("training", {})
        started["model_id"] = card.get("model_id")
        started["wall_s"] = training.get("wall_s")
        parent = training.get("started_from") or {}
        if started["wall_s"] is not None and parent.get("wall_s") is not None:
            started["lineage_wall_s"] = started["wall_s"] + parent.get("lineage_wall_s", parent["wall_s"])
    return started


def write_card(card: dict, model_path: Path) -> None:
    """Write ``card`` as ``<stem>.json`` and ``<stem>.md`` beside the model."""
    card_path_for(model_path).write_text(json.dumps(card, indent=2) + "\n")
    model_path.with_suffix(".md").write_text(card_markdown(card))


def export(
    actor_file: Path,
    output: Path,
    episodes: int,
    seed: int,
    training_dir: Path | None,
    commit: str | None,
    extra_seeds: tuple[int, ...] = (),
    evaluation_config: EnvConfig | None = None,
) -> dict:
    """Export, write the card, evaluate the exported file through the loader (on ``seed``, then on each of
    ``extra_seeds``), and update the card.

    The evaluation runs in ``evaluation_config`` (default: the synthetic static environment with
    the model's observation spec)."""
    env_config = env_config_of(actor_file)
    actor = actor_from_checkpoint(actor_file, env_config)
    save_torchscript(actor, output, env_config.polar)
    evaluation_config = evaluation_config or dataclasses.replace(EnvConfig(), polar=env_config.polar)
    saved = torch.load(actor_file, map_location="cpu", weights_only=False)
    summary = {}
    if training_dir is not None and (training_dir / "summary.json").is_file():
        summary = json.loads((training_dir / "summary.json").read_text())
    sha = sha256_of(output)
    card = {
        "model_id": f"{output.stem}-{sha[:12]}",
        "file": output.name,
        "sha256": sha,
        "observation_version": env_config.polar.version,
        "polar_spec": env_config.polar.to_dict(),
        "robot_limits": dataclasses.asdict(env_config.limits),
        "environment": {
            "control_period": env_config.control_period,
            "max_steps": env_config.max_steps,
            "goal_tolerance": env_config.goal_tolerance,
            "robot_radius": env_config.scenario.robot_radius,
            "reward": dataclasses.asdict(env_config.reward),
        },
        "training_options": saved["options"],
        "training": {
            "source_commit": commit or source_commit(),
            "selected_env_steps": saved.get("env_steps"),
            "validation_success": saved.get("validation_success"),
            "torch_version": torch.__version__,
            **({"started_from": start} if (start := started_from(saved["options"].get("init_from"))) else {}),
            **{k: summary[k] for k in ("env_steps", "episodes", "updates", "wall_s", "updates_per_s") if k in summary},
        },
    }
    write_card(card, output)
    policy = load_policy(output)
    evaluations = []
    for eval_seed in (seed, *extra_seeds):
        started = time.monotonic()
        result = evaluate(
            lambda im, ve: env_config.limits.action_from_command(policy.commands(im, ve)), episodes, eval_seed, Purpose.EVALUATION, config=evaluation_config
        )
        evaluations.append(
            {
                "episodes": result.episodes,
                "seed": eval_seed,
                "success_rate": result.success_rate,
                "successes": result.successes,
                "collisions": result.collisions,
                "timeouts": result.timeouts,
                "mean_steps_of_successes": result.mean_steps,
                "wall_s": time.monotonic() - started,
                "scenarios": evaluation_config.scenarios,
                "moving_obstacles": evaluation_config.scenario.moving_obstacles_max,
                "command": f"scripts/evaluate_sac --model sac_inference/models/{output.name} --episodes {episodes} --seed {eval_seed}"
                + (f" --moving-obstacles {evaluation_config.scenario.moving_obstacles_max}" if evaluation_config.scenario.moving_obstacles_max else ""),
            }
        )
    card["evaluation"] = evaluations[0]
    if extra_seeds:
        card["extra_evaluations"] = evaluations[1:]
    write_card(card, output)
    return card


def main(argv: list[str] | None = None) -> None:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(description="Export a trained SACPlanner actor to TorchScript with its model card.")
    parser.add_argument("--actor", type=Path, required=True, help="best_actor.pt or final_actor.pt from training")
    parser.add_argument("--output", type=Path, required=True, help="the .pt file to write (card goes beside it)")
    parser.add_argument("--training-dir", type=Path, default=None, help="training output folder (for summary.json)")
    parser.add_argument("--episodes", type=int, default=500, help="evaluation episodes (default 500)")
    parser.add_argument("--seed", type=int, default=0, help="evaluation seed (default 0)")
    parser.add_argument("--commit", default=None, help="source commit of the training code (default: git HEAD)")
    parser.add_argument("--extra-seeds", type=int, nargs="*", default=[], help="further evaluation seeds, recorded in the card")
    args = parser.parse_args(argv)
    card = export(args.actor, args.output, args.episodes, args.seed, args.training_dir, args.commit, tuple(args.extra_seeds))
    for evaluation in card.get("extra_evaluations", []):
        print(json.dumps(evaluation))
    print(json.dumps(card["evaluation"]))
    print(f"success_rate: {card['evaluation']['success_rate']}")


if __name__ == "__main__":
    main()
