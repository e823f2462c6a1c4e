"""Banks of small independent MLP heads, evaluated with one batched matmul each.

``MultiHeadMLP`` applies ``H`` separate MLPs ``in → hidden → 1`` to *every* token (the K eigengrasp heads
read every movable-joint token). ``PerTokenMLP`` applies head ``k`` to token ``k`` only (one amplitude
head per eigengrasp). Both are numerically the same as a Python list of ``nn.Sequential`` heads.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import Tensor, nn


def _uniform_(t: Tensor, fan_in: int) -> None:
    bound = 1.0 / math.sqrt(fan_in)
    nn.init.uniform_(t, -bound, bound)  # nn.Linear's default range


class MultiHeadMLP(nn.Module):
    """``n_heads`` independent MLPs ``in_dim → hidden → 1`` (GELU), each applied to every token.

    ``x (B, T, in_dim)`` → ``(B, n_heads, T)``: output ``[b, h, t]`` is head ``h`` on token ``t``.
    """

    def __init__(self, in_dim: int, hidden: int, n_heads: int) -> None:
        super().__init__()
        self.n_heads, self.hidden = n_heads, hidden
        self.fc1 = nn.Linear(in_dim, n_heads * hidden)  # all heads' first layers side by side
        self.w2 = nn.Parameter(torch.empty(n_heads, hidden))
        self.b2 = nn.Parameter(torch.empty(n_heads))
        _uniform_(self.w2, hidden)
        _uniform_(self.b2, hidden)

    def forward(self, x: Tensor) -> Tensor:
        B, T, _ = x.shape
        h = F.gelu(self.fc1(x)).reshape(B, T, self.n_heads, self.hidden)  # (B, T, H, hidden)
        return torch.einsum("btkh,kh->bkt", h, self.w2) + self.b2[None, :, None]  # (B, H, T)


class PerTokenMLP(nn.Module):
    """``n_tokens`` independent MLPs ``in_dim → hidden → n_out``; head ``k`` reads token ``k`` only.

    ``x (B, n_tokens, in_dim)`` → ``(B, n_tokens)`` for ``n_out = 1``, else ``(B, n_tokens, n_out)``.
    ``activation`` is ``"relu"`` or ``"gelu"``.
    """

    def __init__(
        self, in_dim: int, hidden: int, n_tokens: int, activation: str = "gelu", n_out: int = 1
    ) -> None:
        super().__init__()
        self.act = F.relu if activation == "relu" else F.gelu
        self.n_out = n_out
        self.w1 = nn.Parameter(torch.empty(n_tokens, in_dim, hidden))
        self.b1 = nn.Parameter(torch.empty(n_tokens, hidden))
        out = () if n_out == 1 else (n_out,)  # one output keeps the single-output parameter shapes
        self.w2 = nn.Parameter(torch.empty(n_tokens, hidden, *out))
        self.b2 = nn.Parameter(torch.empty(n_tokens, *out))
        _uniform_(self.w1, in_dim)
        _uniform_(self.b1, in_dim)
        _uniform_(self.w2, hidden)
        _uniform_(self.b2, hidden)

    def forward(self, x: Tensor) -> Tensor:
        h = self.act(torch.einsum("bki,kih->bkh", x, self.w1) + self.b1)  # (B, K, hidden)
        if self.n_out == 1:
            return (h * self.w2).sum(-1) + self.b2  # (B, K)
        return torch.einsum("bkh,kho->bko", h, self.w2) + self.b2  # (B, K, n_out)
