"""The learning-curve figure reads training and validation series from a run's log."""

from __future__ import annotations

import json
from pathlib import Path

from sac_inference.learning_curve import plot_learning_curve, read_curves


def test_curves_come_from_training_and_validation_records(tmp_path: Path) -> None:
    log = tmp_path / "log.jsonl"
    records = [
        {"env_steps": 0, "episodes": 0, "train_success_100": 0.0},  # nothing finished yet: left out
        {"env_steps": 2000, "episodes": 20, "train_success_100": 0.1, "train_return_100": -12.0},
        {"env_steps": 4000, "validation_success": 0.25, "validation_return": -5.0, "collisions": 3},
        {"env_steps": 4000, "episodes": 41, "train_success_100": 0.3, "train_return_100": -8.5},
        {"summary": {"env_steps": 4000}},
    ]
    log.write_text("\n".join(json.dumps(r) for r in records) + "\n")
    curves = read_curves(log)
    assert curves["train_success"] == [(2000, 0.1), (4000, 0.3)]
    assert curves["train_return"] == [(2000, -12.0), (4000, -8.5)]
    assert curves["validation_success"] == [(4000, 0.25)]
    assert curves["validation_return"] == [(4000, -5.0)]
    out = plot_learning_curve(log, tmp_path / "curve.png")
    assert out.read_bytes()[:4] == b"\x89PNG"
