"""Point-cloud autoencoder used to pretrain the object encoder with the Chamfer distance.

    points (B, N, 3) ─PointNet2Encoder─► f_obj (B, F) ─MLP─► reconstruction (B, P, 3)

After pretraining, copy ``autoencoder.encoder``'s weights into ``MachaGraspNet.object_encoder`` (same
``PointNet2Config``) and usually freeze it (``MachaGraspNet.freeze_object_encoder``).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import Tensor, nn

from ..errors import ConfigError
from ._checks import check_tensor
from ._pointnet2 import PointNet2Config, PointNet2Encoder


@dataclass(frozen=True)
class PointDecoderConfig:
    """Fully connected point decoder ``f_obj → hidden... → n_points × 3``. Defaults are the paper's."""

    hidden: tuple[int, ...] = (1024, 2048)
    """Hidden widths (ReLU after each): the paper's 1024 → 1024 → 2048 → 2048×3."""
    n_points: int = 2048
    """``P``: number of reconstructed points."""

    def __post_init__(self) -> None:
        if self.n_points < 1 or (self.hidden and min(self.hidden) < 1):
            raise ConfigError(f"PointDecoderConfig needs positive sizes, got {self}")

    @classmethod
    def paper(cls) -> PointDecoderConfig:
        return cls()

    @classmethod
    def cpu(cls) -> PointDecoderConfig:
        """512 → 1024 → 512×3: one hidden layer, a quarter of the output points (match N on CPU)."""
        return cls(hidden=(1024,), n_points=512)


class PointDecoder(nn.Module):
    """``f_obj (B, F)`` → points ``(B, P, 3)``."""

    def __init__(self, in_dim: int, cfg: PointDecoderConfig) -> None:
        super().__init__()
        self.cfg = cfg
        layers: list[nn.Module] = []
        for w in cfg.hidden:
            layers += [nn.Linear(in_dim, w), nn.ReLU()]
            in_dim = w
        layers.append(nn.Linear(in_dim, cfg.n_points * 3))
        self.net = nn.Sequential(*layers)

    def forward(self, f_obj: Tensor) -> Tensor:
        return self.net(f_obj).reshape(f_obj.shape[0], self.cfg.n_points, 3)  # (B, P, 3)


class PointAutoencoder(nn.Module):
    """PointNet++ encoder + fully connected decoder. ``forward`` returns ``(reconstruction, f_obj)``."""

    def __init__(self, encoder: PointNet2Config, decoder: PointDecoderConfig) -> None:
        super().__init__()
        self.encoder = PointNet2Encoder(encoder)
        self.decoder = PointDecoder(encoder.out_dim, decoder)

    def forward(self, points: Tensor) -> tuple[Tensor, Tensor]:
        """``points (B, N, 3)`` → reconstruction ``(B, P, 3)``, ``f_obj (B, F)``."""
        f_obj = self.encoder(points)  # (B, F)
        return self.decoder(f_obj), f_obj


def chamfer_distance(a: Tensor, b: Tensor) -> Tensor:
    """Symmetric squared Chamfer distance per cloud.

    ``d(a, b) = mean_i min_j |a_i - b_j|² + mean_j min_i |a_i - b_j|²`` (the sum of both directions, as in
    Fan et al. 2017). ``a (B, N, 3)``, ``b (B, M, 3)`` → ``(B,)``. Differentiable in both arguments.
    """
    check_tensor("a", a, (None, None, 3), spec="(B, N, 3)", kind="float")
    check_tensor("b", b, (a.shape[0], None, 3), spec="(B, M, 3)", kind="float")
    d2 = torch.cdist(a, b) ** 2  # (B, N, M)
    return d2.amin(dim=2).mean(dim=1) + d2.amin(dim=1).mean(dim=1)  # (B,)


def _chamfer_distance_naive(a: Tensor, b: Tensor) -> Tensor:
    """Reference for :func:`chamfer_distance`: explicit loops over both clouds."""
    out = []
    for ab, bb in zip(a, b):
        d2 = torch.stack([torch.stack([((p - r) ** 2).sum() for r in bb]) for p in ab])  # (N, M)
        out.append(
            torch.stack([row.min() for row in d2]).mean() + torch.stack([c.min() for c in d2.T]).mean()
        )
    return torch.stack(out)
