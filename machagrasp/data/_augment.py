"""The paper's augmentation (Sec. III-F): object and wrist rotated together by a random Euler rotation in
+-20 deg per axis, Gaussian noise on points (0.002), wrist translation (0.001), wrist rotation (0.01 rad)
and articulations (0.002).

For CPU training the rotation is drawn from a fixed bank of ``A`` rotations, so that features of the frozen
object encoder can be computed once per (object, rotation) and reused every epoch (``Augmentation.bank``).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch


@dataclass(frozen=True)
class AugmentConfig:
    max_rotation_deg: float = 20.0
    point_noise: float = 0.002
    wrist_translation_noise: float = 0.001
    wrist_rotation_noise: float = 0.01
    """rad (axis-angle magnitude per axis)."""
    articulation_noise: float = 0.002


def euler_xyz(angles: torch.Tensor) -> torch.Tensor:
    """(..., 3) angles (rad) -> (..., 3, 3) rotations Rz(c) Ry(b) Rx(a)."""
    a, b, c = angles.unbind(-1)
    ca, sa, cb, sb, cc, sc = a.cos(), a.sin(), b.cos(), b.sin(), c.cos(), c.sin()
    one, zero = torch.ones_like(a), torch.zeros_like(a)
    Rx = torch.stack([one, zero, zero, zero, ca, -sa, zero, sa, ca], -1).reshape(*a.shape, 3, 3)
    Ry = torch.stack([cb, zero, sb, zero, one, zero, -sb, zero, cb], -1).reshape(*a.shape, 3, 3)
    Rz = torch.stack([cc, -sc, zero, sc, cc, zero, zero, zero, one], -1).reshape(*a.shape, 3, 3)
    return Rz @ Ry @ Rx


def axis_angle(v: torch.Tensor) -> torch.Tensor:
    """(..., 3) rotation vectors -> (..., 3, 3) (Rodrigues)."""
    theta = v.norm(dim=-1, keepdim=True).clamp_min(1e-12)
    k = v / theta
    K = torch.zeros(*v.shape[:-1], 3, 3, dtype=v.dtype)
    K[..., 0, 1], K[..., 0, 2], K[..., 1, 0] = -k[..., 2], k[..., 1], k[..., 2]
    K[..., 1, 2], K[..., 2, 0], K[..., 2, 1] = -k[..., 0], -k[..., 1], k[..., 0]
    th = theta[..., None]
    eye = torch.eye(3, dtype=v.dtype).expand_as(K)
    return eye + th.sin() * K + (1 - th.cos()) * (K @ K)


def rotation_bank(n: int, max_deg: float = 20.0, seed: int = 0) -> torch.Tensor:
    """(n, 3, 3) fixed augmentation rotations; the first is the identity."""
    g = torch.Generator().manual_seed(seed)
    ang = (torch.rand(n, 3, generator=g, dtype=torch.float64) * 2 - 1) * torch.deg2rad(torch.tensor(max_deg))
    ang[0] = 0.0
    return euler_xyz(ang).float()


def augment_pose(
    R_aug: torch.Tensor,
    t: torch.Tensor,
    R: torch.Tensor,
    q: torch.Tensor,
    cfg: AugmentConfig,
    generator: torch.Generator | None = None,
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Rotate the wrist pose with the object (``R_aug`` (B, 3, 3), applied about the object origin) and add
    the pose and articulation noise. ``t`` (B, 3), ``R`` (B, 3, 3), ``q`` (B, D) -> augmented copies."""
    B = t.shape[0]
    t2 = (
        torch.einsum("bij,bj->bi", R_aug, t)
        + torch.randn(B, 3, generator=generator) * cfg.wrist_translation_noise
    )
    dR = axis_angle(torch.randn(B, 3, generator=generator) * cfg.wrist_rotation_noise)
    R2 = dR @ R_aug @ R
    q2 = q + torch.randn(q.shape, generator=generator) * cfg.articulation_noise
    return t2, R2, q2


def augment_points(
    R_aug: torch.Tensor, points: torch.Tensor, cfg: AugmentConfig, generator: torch.Generator | None = None
) -> torch.Tensor:
    """(B, 3, 3) rotations, (B, N, 3) points -> rotated points plus Gaussian noise."""
    out = torch.einsum("bij,bnj->bni", R_aug, points)
    return out + torch.randn(out.shape, generator=generator) * cfg.point_noise
