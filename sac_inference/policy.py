"""CPU-only loading of an exported SACPlanner actor and its model card.

A model is two files side by side: ``<name>.pt`` (TorchScript, a DeterministicActor that maps
an observation to (v m/s, w rad/s)) and ``<name>.json`` (the model card). Loading checks,
in order: both files exist, the card is valid JSON with the required keys, the SHA-256 of
the model file matches the card, the card's observation version is one this code builds
(``polar-v1`` or ``polar-v2``) and agrees with the card's polar spec, and the TorchScript
archive loads and carries the same observation version.
Each failure raises :class:`ModelLoadError` naming the file and the problem.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import torch

from sac_inference.observation import (
    OBSERVATION_VERSIONS,
    VECTOR_SIZE,
    Observation,
    PolarSpec,
)

DEFAULT_MODEL_NAME = "sacplanner_polar_v2"
"""Stem of the default model's files in ``sac_inference/models/`` (``sacplanner_polar_v1`` is shipped beside it)."""

CARD_KEYS = ("model_id", "sha256", "observation_version", "polar_spec")
"""Keys every model card must have."""

VERSION_EXTRA_FILE = "observation_version"
"""Name of the entry inside the TorchScript archive that holds the observation version."""


class ModelLoadError(RuntimeError):
    """The model or its card cannot be used; the message says which file and why."""


def default_model_path() -> Path:
    """Path of the model shipped with the package."""
    return Path(__file__).resolve().parent / "models" / f"{DEFAULT_MODEL_NAME}.pt"


def card_path_for(model_path: Path) -> Path:
    """The model card that belongs to ``model_path`` (same stem, ``.json``)."""
    return Path(model_path).with_suffix(".json")


def sha256_of(path: Path) -> str:
    """Hex SHA-256 of a file's bytes."""
    digest = hashlib.sha256()
    with Path(path).open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


@dataclass
class LoadedPolicy:
    """A loaded, verified actor.

    Attributes:
        module: the TorchScript actor, on the CPU, in eval mode.
        card: the model card as a dictionary.
        model_id: identifier of the model (from the card).
        spec: polar observation geometry the model was trained with.
    """

    module: torch.jit.ScriptModule
    card: dict
    model_id: str
    spec: PolarSpec

    @property
    def observation_version(self) -> str:
        """The observation version the model was trained on (``polar-v1`` or ``polar-v2``)."""
        return self.spec.version

    @torch.no_grad()
    def commands(self, images: np.ndarray, vectors: np.ndarray) -> np.ndarray:
        """(B, 2) float32 commands (v, w) for a batch of observation images and vectors.

        Raises:
            ValueError: when the images are not of this model's observation version (shape
                (B, *spec.image_shape)) or the vectors not (B, 5).
        """
        images = np.asarray(images)
        vectors = np.asarray(vectors)
        if images.ndim != 4 or images.shape[1:] != self.spec.image_shape:
            raise ValueError(
                f"model {self.model_id} takes {self.observation_version} images of shape (B, {', '.join(map(str, self.spec.image_shape))}), "
                f"got shape {images.shape}"
            )
        if vectors.ndim != 2 or vectors.shape != (images.shape[0], VECTOR_SIZE):
            raise ValueError(f"model {self.model_id} takes vectors of shape ({images.shape[0]}, {VECTOR_SIZE}), got shape {vectors.shape}")
        image_tensor = torch.as_tensor(np.asarray(images, dtype=np.float32))
        vector_tensor = torch.as_tensor(np.asarray(vectors, dtype=np.float32))
        return self.module(image_tensor, vector_tensor).numpy()

    def command(self, observation: Observation) -> tuple[float, float]:
        """(v m/s, w rad/s) for one observation."""
        out = self.commands(observation.image[None], observation.vector[None])[0]
        return float(out[0]), float(out[1])


def _read_card(card_path: Path) -> dict:
    if not card_path.is_file():
        raise ModelLoadError(f"model card not found: {card_path}")
    try:
        card = json.loads(card_path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ModelLoadError(f"model card {card_path} is not valid JSON: {error}") from error
    if not isinstance(card, dict):
        raise ModelLoadError(f"model card {card_path} must hold a JSON object")
    missing = [key for key in CARD_KEYS if key not in card]
    if missing:
        raise ModelLoadError(f"model card {card_path} lacks the keys {missing}")
    return card


def _spec_from_card(card: dict, card_path: Path) -> PolarSpec:
    raw = card["polar_spec"]
    known = {f.name for f in fields(PolarSpec)}
    if not isinstance(raw, dict) or set(raw) - known:
        raise ModelLoadError(f"model card {card_path} has an unreadable polar_spec: {raw!r}")
    try:
        return PolarSpec(**raw)
    except (TypeError, ValueError) as error:
        raise ModelLoadError(f"model card {card_path} has an invalid polar_spec: {error}") from error


def load_policy(model_path: str | Path | None = None, card_path: str | Path | None = None) -> LoadedPolicy:
    """Load and verify a model (default: the shipped one) on the CPU.

    Args:
        model_path: the TorchScript ``.pt`` file.
        card_path: its model card (default: the ``.json`` beside the model).

    Raises:
        ModelLoadError: file missing, card invalid, checksum mismatch, unknown observation
            version, or a file that is not a loadable TorchScript archive.
    """
    model_path = Path(model_path) if model_path is not None else default_model_path()
    card_path = Path(card_path) if card_path is not None else card_path_for(model_path)
    if not model_path.is_file():
        raise ModelLoadError(f"model file not found: {model_path}")
    card = _read_card(card_path)
    actual = sha256_of(model_path)
    if actual != card["sha256"]:
        raise ModelLoadError(f"checksum mismatch for {model_path}: file has SHA-256 {actual}, card {card_path} expects {card['sha256']}")
    version = card["observation_version"]
    if version not in OBSERVATION_VERSIONS:
        raise ModelLoadError(f"model {model_path} uses observation version {version!r}; this code builds {', '.join(map(repr, OBSERVATION_VERSIONS))}")
    spec = _spec_from_card(card, card_path)
    if spec.version != version:
        raise ModelLoadError(
            f"model card {card_path} says observation version {version!r} but its polar_spec (history_frames {spec.history_frames}) is {spec.version!r}"
        )
    extra = {VERSION_EXTRA_FILE: ""}
    try:
        module = torch.jit.load(str(model_path), map_location="cpu", _extra_files=extra)
    except Exception as error:  # torch raises several types for damaged archives
        raise ModelLoadError(f"model file {model_path} is not a loadable TorchScript archive: {error}") from error
    embedded = extra[VERSION_EXTRA_FILE]
    embedded = embedded.decode() if isinstance(embedded, bytes) else embedded
    if embedded != version:
        raise ModelLoadError(f"model {model_path} carries observation version {embedded!r} but its card says {version!r}")
    module.eval()
    policy = LoadedPolicy(module=module, card=card, model_id=str(card["model_id"]), spec=spec)
    probe = policy.commands(np.zeros((1, *spec.image_shape), np.float32), np.zeros((1, VECTOR_SIZE), np.float32))
    if probe.shape != (1, 2) or not all(math.isfinite(v) for v in probe[0]):
        raise ModelLoadError(f"model {model_path} does not map an observation to 2 finite values (got {probe!r})")
    return policy
