"""Shape checks at the model's public boundaries.

Every public ``forward``-like method checks its inputs once with :func:`check_tensor`, so a caller who
passes ``(N, 3)`` where ``(B, N, 3)`` is expected gets a :class:`~machagrasp.errors.ConfigError` that
names the argument and the expected shape instead of a broadcasting error deep inside a matmul.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import torch
from torch import Tensor

from ..errors import ConfigError

DtypeKind = Literal["float", "long", "bool"]


def check_tensor(
    name: str,
    x: object,
    shape: Sequence[int | None],
    *,
    spec: str,
    kind: DtypeKind | None = None,
) -> Tensor:
    """Raise :class:`ConfigError` unless ``x`` is a tensor of ``shape`` (``None`` = any size) and ``kind``.

    ``spec`` is the human-readable shape shown in the message, e.g. ``"(B, N, 3)"``.
    Returns ``x`` (typed as a tensor) so the call can be used inline.
    """
    if not isinstance(x, Tensor):
        raise ConfigError(f"{name} must be a torch.Tensor of shape {spec}, got {type(x).__name__}")
    ok = x.dim() == len(shape) and all(s is None or s == n for s, n in zip(shape, x.shape))
    if not ok:
        raise ConfigError(
            f"{name} must have shape {spec}, got {tuple(x.shape)}",
            fix="check the batch dimension and the order of the arguments",
        )
    if kind == "float" and not x.is_floating_point():
        raise ConfigError(f"{name} must be a floating-point tensor, got {x.dtype}", fix="call .float()")
    if kind == "long" and x.dtype not in (torch.int64, torch.int32):
        raise ConfigError(f"{name} must be an integer (long) tensor, got {x.dtype}", fix="call .long()")
    if kind == "bool" and x.dtype != torch.bool:
        raise ConfigError(f"{name} must be a bool tensor, got {x.dtype}", fix="call .bool()")
    return x


def broadcast_batch(sizes: dict[str, int]) -> int:
    """The common batch size of several inputs, each of which may also have batch size 1.

    Raises :class:`ConfigError` when two inputs have different batch sizes, neither of them 1.
    """
    big = {n: b for n, b in sizes.items() if b != 1}
    values = set(big.values())
    if len(values) > 1:
        listing = ", ".join(f"{n}={b}" for n, b in sizes.items())
        raise ConfigError(
            f"inputs disagree on the batch size ({listing})",
            fix="give every input the same batch size B, or batch size 1 to share it across the batch",
        )
    return values.pop() if values else 1


def dof_mask_from_dof(dof: Tensor, d_max: int) -> Tensor:
    """``(B,) long`` DoF counts → ``(B, d_max) bool`` mask, True at positions ``j < dof[b]``."""
    return torch.arange(d_max, device=dof.device)[None, :] < dof[:, None]
