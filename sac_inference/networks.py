"""Neural networks of SACPlanner: polar-image encoder, squashed-Gaussian actor, twin critic,
and the deterministic actor that is exported for inference."""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

LOG_STD_MIN = -5.0
LOG_STD_MAX = 2.0
ENCODER_CHANNELS = (8, 16, 32)
"""Output channels of the encoder's convolutions in models trained by this version."""
LEGACY_ENCODER_CHANNELS = (16, 32, 32)
"""Encoder channels of models whose training options do not record them."""


class PolarEncoder(nn.Module):
    """Strided convolutions over the polar image, then linear + LayerNorm + tanh.

    The angle axis (rows) wraps around, so each convolution pads it circularly; the range
    axis (columns) is zero-padded.
    """

    def __init__(self, image_shape: tuple[int, int, int], channels: tuple[int, ...] = ENCODER_CHANNELS, feature_dim: int = 64) -> None:
        """Args:
        image_shape: (channels, angle bins, range bins) of the input image.
        channels: output channels of each stride-2 3x3 convolution.
        feature_dim: size of the output feature vector.
        """
        super().__init__()
        layers = []
        in_channels = image_shape[0]
        for out_channels in channels:
            layers.append(nn.Conv2d(in_channels, out_channels, kernel_size=3, stride=2, padding=(0, 1)))
            in_channels = out_channels
        self.convs = nn.ModuleList(layers)
        with torch.no_grad():
            flat = self._conv_features(torch.zeros(1, *image_shape)).shape[1]
        self.linear = nn.Linear(flat, feature_dim)
        self.norm = nn.LayerNorm(feature_dim)
        self.feature_dim = feature_dim

    def _conv_features(self, image: torch.Tensor) -> torch.Tensor:
        x = image
        for conv in self.convs:
            x = F.pad(x, (0, 0, 1, 1), mode="circular")
            x = torch.relu(conv(x))
        return x.flatten(1)

    def forward(self, image: torch.Tensor) -> torch.Tensor:
        """(B, C, A, R) image -> (B, feature_dim) features in [-1, 1]."""
        return torch.tanh(self.norm(self.linear(self._conv_features(image))))


def encoder_channels_of(options: dict) -> tuple[int, ...]:
    """Encoder channels recorded in a model's training options (older models: LEGACY_ENCODER_CHANNELS)."""
    return tuple(int(c) for c in options.get("encoder_channels", LEGACY_ENCODER_CHANNELS))


def mlp(in_dim: int, hidden: int, out_dim: int) -> nn.Sequential:
    """Two hidden ReLU layers of ``hidden`` units."""
    return nn.Sequential(nn.Linear(in_dim, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, out_dim))


class ActorHead(nn.Module):
    """Squashed Gaussian policy over normalised actions in [-1, 1]^action_dim, fed with encoder features."""

    def __init__(self, feature_dim: int, vector_dim: int, action_dim: int, hidden: int = 256) -> None:
        """Args:
        feature_dim: size of the encoder features.
        vector_dim: size of the observation vector.
        action_dim: number of action components.
        hidden: width of the hidden layers.
        """
        super().__init__()
        self.net = mlp(feature_dim + vector_dim, hidden, 2 * action_dim)

    def distribution(self, features: torch.Tensor, vector: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Mean and log standard deviation (before the tanh squash)."""
        mean, log_std = self.net(torch.cat([features, vector], dim=1)).chunk(2, dim=1)
        log_std = LOG_STD_MIN + 0.5 * (LOG_STD_MAX - LOG_STD_MIN) * (torch.tanh(log_std) + 1.0)
        return mean, log_std

    def sample(self, features: torch.Tensor, vector: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(sampled action, its log-probability (B, 1), deterministic action), all squashed to [-1, 1]."""
        mean, log_std = self.distribution(features, vector)
        std = log_std.exp()
        noise = torch.randn_like(mean)
        pre_tanh = mean + std * noise
        action = torch.tanh(pre_tanh)
        log_prob = (-0.5 * noise.pow(2) - log_std - 0.5 * torch.log(torch.tensor(2.0 * torch.pi))).sum(1, keepdim=True)
        log_prob = log_prob - torch.log(1.0 - action.pow(2) + 1e-6).sum(1, keepdim=True)
        return action, log_prob, torch.tanh(mean)


class TwinCritic(nn.Module):
    """Encoder plus two Q heads; in DrQ the encoder is trained by the critic loss only."""

    def __init__(
        self,
        image_shape: tuple[int, int, int],
        vector_dim: int,
        action_dim: int,
        hidden: int = 256,
        feature_dim: int = 64,
        encoder_channels: tuple[int, ...] = ENCODER_CHANNELS,
    ) -> None:
        """Args:
        image_shape: (channels, angle bins, range bins) of the image.
        vector_dim: size of the observation vector.
        action_dim: number of action components.
        hidden: width of the hidden layers.
        feature_dim: size of the encoder features.
        encoder_channels: output channels of the encoder's convolutions.
        """
        super().__init__()
        self.encoder = PolarEncoder(image_shape, channels=tuple(encoder_channels), feature_dim=feature_dim)
        self.q1 = mlp(feature_dim + vector_dim + action_dim, hidden, 1)
        self.q2 = mlp(feature_dim + vector_dim + action_dim, hidden, 1)

    def q_values(self, features: torch.Tensor, vector: torch.Tensor, action: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Both Q estimates (B, 1) for encoder features, observation vector and action."""
        x = torch.cat([features, vector, action], dim=1)
        return self.q1(x), self.q2(x)


class DeterministicActor(nn.Module):
    """Exported policy: encoder + actor mean, squashed and rescaled to (v m/s, w rad/s).

    ``command = tanh(mean) * action_scale + action_bias``; scale and bias are buffers so the
    rescaling travels inside the saved module.
    """

    def __init__(self, encoder: PolarEncoder, head: ActorHead, action_scale: torch.Tensor, action_bias: torch.Tensor) -> None:
        """Args:
        encoder: trained polar encoder.
        head: trained actor head.
        action_scale: per-component scale from [-1, 1] to (v, w).
        action_bias: per-component offset from [-1, 1] to (v, w).
        """
        super().__init__()
        self.encoder = encoder
        self.head = head
        self.register_buffer("action_scale", action_scale.detach().clone().float())
        self.register_buffer("action_bias", action_bias.detach().clone().float())

    def forward(self, image: torch.Tensor, vector: torch.Tensor) -> torch.Tensor:
        """(B, C, A, R) image and (B, V) vector -> (B, 2) commands (v, w)."""
        mean, _ = self.head.distribution(self.encoder(image), vector)
        return torch.tanh(mean) * self.action_scale + self.action_bias
