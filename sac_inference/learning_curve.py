"""Learning-curve figure of a training run, drawn from its ``log.jsonl``.

Two panels against environment steps: success rate (training: the last 100 finished
episodes; validation: each validation run) and episode return (same two sources).
"""

from __future__ import annotations

import json
from pathlib import Path


def read_curves(log_path: str | Path) -> dict[str, list[tuple[int, float]]]:
    """(env step, value) series ``train_success``, ``train_return``, ``validation_success``, ``validation_return`` of a log."""
    curves: dict[str, list[tuple[int, float]]] = {"train_success": [], "train_return": [], "validation_success": [], "validation_return": []}
    for line in Path(log_path).read_text().splitlines():
        if not line.strip():
            continue
        record = json.loads(line)
        if "env_steps" not in record:
            continue
        step = int(record["env_steps"])
        if "validation_success" in record:
            curves["validation_success"].append((step, float(record["validation_success"])))
            if "validation_return" in record:
                curves["validation_return"].append((step, float(record["validation_return"])))
        elif "train_success_100" in record and record.get("episodes", 0) > 0:
            curves["train_success"].append((step, float(record["train_success_100"])))
            if "train_return_100" in record:
                curves["train_return"].append((step, float(record["train_return_100"])))
    return curves


def plot_learning_curve(log_path: str | Path, output: str | Path, title: str | None = None) -> Path:
    """Write the learning-curve PNG of ``log_path`` to ``output``; returns ``output``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curves = read_curves(log_path)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for axis, kind, label in ((top, "success", "success rate"), (bottom, "return", "episode return")):
        for source, style in (("train", "-"), ("validation", "o-")):
            series = curves[f"{source}_{kind}"]
            if series:
                xs, ys = zip(*series)
                axis.plot(xs, ys, style, label=f"{source} ({'last 100 episodes' if source == 'train' else 'validation episodes'})", markersize=3)
        axis.set_ylabel(label)
        axis.grid(True, alpha=0.3)
        axis.legend(loc="best", fontsize=8)
    top.set_ylim(-0.02, 1.02)
    bottom.set_xlabel("environment steps")
    fig.suptitle(title or f"SACPlanner training: {Path(log_path).parent.name}")
    fig.tight_layout()
    output = Path(output)
    fig.savefig(output, dpi=100)
    plt.close(fig)
    return output
