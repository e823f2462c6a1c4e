"""The success score: P(the strict hold test passes) and the margin of a candidate articulation.

    x = [m (dm) | f_obj (F, standardised) | t / 0.1 (3) | rot6d(R) (6) | q (D_max) | contact features (n_c)]
      ─LayerNorm─► MLP (ReLU, dropout) ─► (logit, margin)

``m`` and ``f_obj`` are the grasp network's own hand and object embeddings (cached per hand and object, as for
the amplitude predictor), ``q`` the decoded articulation (zero beyond the hand's DoF), and the contact
features a fixed-length summary of where the decoded hand touches the object (computed outside the network,
:mod:`machagrasp.selection`), standardised by training-set statistics kept in the state dict. The logit is
divided by a temperature fitted on held-out training objects, so that ``sigmoid`` of it is calibrated.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import Tensor, nn

from ..errors import ConfigError
from ._checks import broadcast_batch, check_tensor
from ._rotation import rot6d


@dataclass(frozen=True)
class ScoreConfig:
    n_features: int
    """Length of the contact-feature vector."""
    hidden: tuple[int, ...] = (256, 128)
    dropout: float = 0.1
    use_object: bool = True
    """Read the object embedding f_obj (else only the hand, pose, articulation and contacts)."""
    translation_scale: float = 0.1

    def __post_init__(self) -> None:
        if self.n_features < 0 or not self.hidden or min(self.hidden) < 1 or not 0 <= self.dropout < 1:
            raise ConfigError(f"ScoreConfig sizes must be positive and dropout in [0, 1), got {self}")


class SuccessScore(nn.Module):
    """``(m, f_obj, t, R, q, features)`` → ``(logit, margin)``, each ``(B,)``."""

    def __init__(self, cfg: ScoreConfig, *, morph_dim: int, obj_dim: int, d_max: int) -> None:
        super().__init__()
        self.cfg, self.d_max, self.obj_dim = cfg, d_max, obj_dim
        n_in = morph_dim + (obj_dim if cfg.use_object else 0) + 9 + d_max + cfg.n_features
        layers: list[nn.Module] = [nn.LayerNorm(n_in)]
        width = n_in
        for h in cfg.hidden:
            layers += [nn.Linear(width, h), nn.ReLU(), nn.Dropout(cfg.dropout)]
            width = h
        layers.append(nn.Linear(width, 2))
        self.mlp = nn.Sequential(*layers)
        self.feature_mean: Tensor
        self.feature_std: Tensor
        self.temperature: Tensor
        self.register_buffer("feature_mean", torch.zeros(cfg.n_features))
        self.register_buffer("feature_std", torch.ones(cfg.n_features))
        self.register_buffer("temperature", torch.ones(()))

    @torch.no_grad()
    def set_feature_normalization(self, mean: Tensor, std: Tensor) -> None:
        n = self.cfg.n_features
        check_tensor("mean", mean, (n,), spec=f"({n},)", kind="float")
        check_tensor("std", std, (n,), spec=f"({n},)", kind="float")
        self.feature_mean.copy_(mean)
        self.feature_std.copy_(std.clamp_min(1e-6))

    def forward(
        self, m: Tensor, f_obj: Tensor, t: Tensor, R: Tensor, q: Tensor, features: Tensor
    ) -> tuple[Tensor, Tensor]:
        """``m (B, dm)``, ``f_obj (B, F)`` (standardised as the amplitude predictor standardises it), ``t (B, 3)``,
        ``R (B, 3, 3)``, ``q (B, D_max)``, ``features (B, n_c)``; each may have batch size 1. Returns the
        uncalibrated logit and the predicted margin, ``(B,)`` each."""
        check_tensor("q", q, (None, self.d_max), spec=f"(B, {self.d_max})", kind="float")
        check_tensor(
            "features",
            features,
            (None, self.cfg.n_features),
            spec=f"(B, {self.cfg.n_features})",
            kind="float",
        )
        B = broadcast_batch(
            {
                "m": m.shape[0],
                "f_obj": f_obj.shape[0],
                "t": t.shape[0],
                "R": R.shape[0],
                "q": q.shape[0],
                "features": features.shape[0],
            }
        )
        parts = [m, *([f_obj] if self.cfg.use_object else []), t / self.cfg.translation_scale, rot6d(R), q]
        parts.append((features - self.feature_mean) / self.feature_std)
        x = torch.cat([p.expand(B, p.shape[-1]) for p in parts], dim=-1)
        out = self.mlp(x)
        return out[:, 0], out[:, 1]

    def probability(self, logit: Tensor) -> Tensor:
        """Calibrated P(success) of :meth:`forward`'s logit."""
        return torch.sigmoid(logit / self.temperature)
