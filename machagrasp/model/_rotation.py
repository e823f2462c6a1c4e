"""The continuous 6D rotation representation (Zhou et al., CVPR 2019).

``rot6d(R)`` keeps the first two columns of ``R``; ``rot6d_to_matrix`` maps any 6-vector back to a
rotation by Gram–Schmidt. The pair is a round trip on rotations: ``rot6d_to_matrix(rot6d(R)) == R``.
Layout of the 6-vector: ``[R[:, 0], R[:, 1]]`` = ``(r00, r10, r20, r01, r11, r21)``.
"""

from __future__ import annotations

import torch
from torch import Tensor

from ..errors import ConfigError


def rot6d(R: Tensor) -> Tensor:
    """Rotation matrices ``(..., 3, 3)`` → 6D form ``(..., 6)`` = first column then second column."""
    if R.dim() < 2 or R.shape[-2:] != (3, 3):
        raise ConfigError(f"R must have shape (..., 3, 3), got {tuple(R.shape)}")
    return torch.cat([R[..., :, 0], R[..., :, 1]], dim=-1)  # (..., 6)


def rot6d_to_matrix(x: Tensor, eps: float = 1e-8) -> Tensor:
    """6D form ``(..., 6)`` → rotation matrices ``(..., 3, 3)`` by Gram–Schmidt.

    The first 3-vector gives the first column (normalised); the second, made orthogonal to the first and
    normalised, gives the second column; the third column is their cross product, so ``det = +1``.
    ``eps`` guards the normalisation of (near-)zero or collinear inputs.
    """
    if x.shape[-1:] != (6,):
        raise ConfigError(f"rot6d input must have shape (..., 6), got {tuple(x.shape)}")
    a1, a2 = x[..., 0:3], x[..., 3:6]
    b1 = a1 / a1.norm(dim=-1, keepdim=True).clamp_min(eps)
    for _ in range(2):  # Gram–Schmidt twice: one pass loses orthogonality for near-collinear inputs
        a2 = a2 - (b1 * a2).sum(-1, keepdim=True) * b1
        a2 = a2 / a2.norm(dim=-1, keepdim=True).clamp_min(eps)
    b2 = a2
    b3 = torch.linalg.cross(b1, b2, dim=-1)
    return torch.stack([b1, b2, b3], dim=-1)  # (..., 3, 3), columns b1 b2 b3
