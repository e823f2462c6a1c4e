"""PointNet++ object encoder (single-scale grouping): three set-abstraction layers → ``f_obj``.

    points (B, N, 3) ─SA1─► (B, 128, 128) ─SA2─► (B, 32, 256) ─SA3 (group all)─► max-pool ─► f_obj (B, 1024)

Each set abstraction picks centres by farthest-point sampling, groups up to ``n_neighbours`` points per
ball of ``radius`` around each centre, expresses them in coordinates relative to the centre (optionally
divided by the radius), concatenates their features, runs a shared per-point MLP and max-pools over the
ball. Radii are in metres (the paper's 0.02 / 0.04 m on objects of 3–20 cm).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import torch
from torch import Tensor, nn

from ..errors import ConfigError
from ._checks import check_tensor
from ._sampling import ball_query, farthest_point_sample

NormKind = Literal["batch", "layer", "none"]


@dataclass(frozen=True)
class SetAbstractionConfig:
    """One sampled set-abstraction layer."""

    n_centres: int
    """``S``: centres picked by farthest-point sampling."""
    radius: float
    """Ball radius in metres."""
    n_neighbours: int
    """``k``: points grouped per ball (padded by repetition when fewer are inside)."""
    mlp: tuple[int, ...]
    """Output widths of the shared per-point MLP; the last one is the layer's feature size."""

    def __post_init__(self) -> None:
        if self.n_centres < 1 or self.n_neighbours < 1 or not self.radius > 0:
            raise ConfigError(
                f"SetAbstractionConfig needs n_centres, n_neighbours >= 1 and radius > 0: {self}"
            )
        if not self.mlp or min(self.mlp) < 1:
            raise ConfigError(f"SetAbstractionConfig.mlp must be non-empty positive widths, got {self.mlp}")


@dataclass(frozen=True)
class PointNet2Config:
    """Sizes of the PointNet++ encoder. Defaults are the paper's (Sec. III-D)."""

    sa1: SetAbstractionConfig = field(
        default_factory=lambda: SetAbstractionConfig(
            n_centres=128, radius=0.02, n_neighbours=32, mlp=(64, 64, 128)
        )
    )
    """SA1: 128 centres, r = 0.02 m, MLP 64-64-128 (32 neighbours: our choice, not in the paper)."""
    sa2: SetAbstractionConfig = field(
        default_factory=lambda: SetAbstractionConfig(
            n_centres=32, radius=0.04, n_neighbours=64, mlp=(128, 128, 256)
        )
    )
    """SA2: 32 centres, r = 0.04 m, MLP 128-128-256 (64 neighbours: our choice)."""
    sa3_mlp: tuple[int, ...] = (256, 512, 1024)
    """SA3 groups all SA2 centres; MLP 256-512-1024, max-pooled to ``f_obj`` of size ``sa3_mlp[-1]``."""
    norm: NormKind = "batch"
    """Normalisation after each MLP linear: ``batch`` (PointNet++'s BatchNorm), ``layer`` or ``none``."""
    normalize_xyz: bool = True
    """Divide the centre-relative coordinates of a ball by its radius, so they are O(1)."""

    def __post_init__(self) -> None:
        if self.sa2.n_centres > self.sa1.n_centres:
            raise ConfigError(
                f"PointNet2Config: sa2.n_centres={self.sa2.n_centres} exceeds "
                f"sa1.n_centres={self.sa1.n_centres}"
            )
        if not self.sa3_mlp or min(self.sa3_mlp) < 1:
            raise ConfigError(
                f"PointNet2Config.sa3_mlp must be non-empty positive widths, got {self.sa3_mlp}"
            )
        if self.norm not in ("batch", "layer", "none"):
            raise ConfigError(f"PointNet2Config.norm must be batch, layer or none, got {self.norm!r}")

    @property
    def out_dim(self) -> int:
        """Size ``F`` of ``f_obj``."""
        return self.sa3_mlp[-1]

    @classmethod
    def paper(cls) -> PointNet2Config:
        """The paper's encoder: f_obj ∈ R^1024."""
        return cls()

    @classmethod
    def cpu(cls) -> PointNet2Config:
        """Every MLP width halved and half the neighbours per ball; f_obj ∈ R^512. Centres and radii kept."""
        return cls(
            sa1=SetAbstractionConfig(n_centres=128, radius=0.02, n_neighbours=16, mlp=(32, 32, 64)),
            sa2=SetAbstractionConfig(n_centres=32, radius=0.04, n_neighbours=32, mlp=(64, 64, 128)),
            sa3_mlp=(128, 256, 512),
        )


class _ChannelNorm(nn.Module):
    """BatchNorm / LayerNorm / identity over the last (channel) dim of a ``(..., C)`` tensor."""

    def __init__(self, channels: int, kind: NormKind) -> None:
        super().__init__()
        self.kind = kind
        self.norm: nn.Module
        if kind == "batch":
            self.norm = nn.BatchNorm1d(channels)
        elif kind == "layer":
            self.norm = nn.LayerNorm(channels)
        else:
            self.norm = nn.Identity()

    def forward(self, x: Tensor) -> Tensor:
        if self.kind == "batch":
            return self.norm(x.reshape(-1, x.shape[-1])).reshape(x.shape)  # BN over all leading dims
        return self.norm(x)


class PointMLP(nn.Module):
    """Shared per-point MLP: ``(..., C_in) → (..., widths[-1])``, each layer Linear → norm → ReLU."""

    def __init__(self, in_channels: int, widths: Sequence[int], norm: NormKind) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        for w in widths:
            layers += [nn.Linear(in_channels, w, bias=norm == "none"), _ChannelNorm(w, norm), nn.ReLU()]
            in_channels = w
        self.net = nn.Sequential(*layers)

    def forward(self, x: Tensor) -> Tensor:
        return self.net(x)


class SetAbstraction(nn.Module):
    """One PointNet++ set abstraction; ``cfg=None`` groups all points around the origin (the last layer)."""

    def __init__(
        self,
        cfg: SetAbstractionConfig | None,
        in_features: int,
        mlp: Sequence[int],
        norm: NormKind,
        normalize_xyz: bool,
    ) -> None:
        super().__init__()
        self.cfg = cfg
        self.normalize_xyz = normalize_xyz
        self.mlp = PointMLP(3 + in_features, mlp, norm)

    def forward(self, xyz: Tensor, feats: Tensor | None) -> tuple[Tensor, Tensor]:
        """``xyz (B, N, 3)``, ``feats (B, N, C) | None`` → centres ``(B, S, 3)``, features ``(B, S, C')``."""
        if self.cfg is None:  # group all: one ball holding every point, coordinates relative to the origin
            grouped = xyz[:, None]  # (B, 1, N, 3)
            if feats is not None:
                grouped = torch.cat([grouped, feats[:, None]], dim=-1)  # (B, 1, N, 3 + C)
            return xyz.new_zeros(xyz.shape[0], 1, 3), self.mlp(grouped).amax(dim=2)  # (B, 1, C')
        B = xyz.shape[0]
        centre_idx = farthest_point_sample(xyz, self.cfg.n_centres)  # (B, S)
        batch = torch.arange(B, device=xyz.device)[:, None]  # (B, 1)
        centres = xyz[batch, centre_idx]  # (B, S, 3)
        nbr = ball_query(xyz, centres, self.cfg.radius, self.cfg.n_neighbours)  # (B, S, k)
        rel = xyz[batch[:, :, None], nbr] - centres[:, :, None, :]  # (B, S, k, 3)
        if self.normalize_xyz:
            rel = rel / self.cfg.radius
        grouped = rel if feats is None else torch.cat([rel, feats[batch[:, :, None], nbr]], dim=-1)
        return centres, self.mlp(grouped).amax(dim=2)  # (B, S, 3), (B, S, C')


class PointNet2Encoder(nn.Module):
    """Object point cloud ``(B, N, 3)`` (centroid at the origin, metres) → ``f_obj (B, F)``.

    ``N`` must be at least ``cfg.sa1.n_centres``. Sampling is deterministic (FPS starts at point 0), so
    shuffle the points upstream if you want the centres to vary between epochs.
    """

    def __init__(self, cfg: PointNet2Config) -> None:
        super().__init__()
        self.cfg = cfg
        c1, c2 = cfg.sa1.mlp[-1], cfg.sa2.mlp[-1]
        self.sa1 = SetAbstraction(cfg.sa1, 0, cfg.sa1.mlp, cfg.norm, cfg.normalize_xyz)
        self.sa2 = SetAbstraction(cfg.sa2, c1, cfg.sa2.mlp, cfg.norm, cfg.normalize_xyz)
        self.sa3 = SetAbstraction(None, c2, cfg.sa3_mlp, cfg.norm, cfg.normalize_xyz)

    @property
    def out_dim(self) -> int:
        return self.cfg.out_dim

    def forward(self, points: Tensor) -> Tensor:
        """``points (B, N, 3)`` → ``f_obj (B, F)``."""
        check_tensor("points", points, (None, None, 3), spec="(B, N, 3)", kind="float")
        if points.shape[1] < self.cfg.sa1.n_centres:
            raise ConfigError(
                f"the point cloud has {points.shape[1]} points, fewer than the {self.cfg.sa1.n_centres} "
                "centres of the first set abstraction",
                fix="sample more points from the object",
            )
        xyz1, f1 = self.sa1(points, None)  # (B, S1, 3), (B, S1, C1)
        xyz2, f2 = self.sa2(xyz1, f1)  # (B, S2, 3), (B, S2, C2)
        _, f3 = self.sa3(xyz2, f2)  # (B, 1, F)
        return f3[:, 0]  # (B, F)
