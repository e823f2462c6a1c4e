"""GET-Zero's EmbodimentTransformer: a pre-LN transformer encoder over joint tokens whose attention
logits carry learned, per-head biases from the hand's kinematic graph.

For query joint ``i`` and key joint ``j``, head ``h`` adds

    b_spd[h, bucket(spd[i, j])] + b_anc[h, bucket(anc[i, j])] + b_desc[h, bucket(anc[j, i])]

to its logit, where ``spd`` is the undirected hop distance, ``anc[i, j]`` the number of hops from ``i`` up
to its ancestor ``j`` (and ``anc[j, i]`` the hops down to descendant ``j``). ``bucket`` maps −1
("unrelated" or padding) to bucket 0 and a distance ``h >= 0`` to ``1 + min(h, max_distance)``. Each layer
owns its three bias tables. Padded keys get −inf before the softmax.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from ..errors import ConfigError
from ._checks import check_tensor


@dataclass(frozen=True)
class EmbodimentTransformerConfig:
    """Sizes of the EmbodimentTransformer. Defaults are the authors' (d 128, 8 layers, 16 heads, ff 1024)."""

    d_model: int = 128
    """Token width ``d``."""
    n_layers: int = 8
    """Number of pre-LN encoder layers."""
    n_heads: int = 16
    """Attention heads; ``d_model`` must be divisible by it."""
    d_ff: int = 1024
    """Hidden width of the feed-forward block."""
    dropout: float = 0.0
    """Dropout on attention weights and residual branches (not given by the authors)."""
    max_distance: int = 16
    """Hop distances above this share one bias bucket (hands here have trees of depth < 10)."""

    def __post_init__(self) -> None:
        if min(self.d_model, self.n_layers, self.n_heads, self.d_ff, self.max_distance) < 1:
            raise ConfigError(f"EmbodimentTransformerConfig sizes must be >= 1, got {self}")
        if self.d_model % self.n_heads:
            raise ConfigError(f"d_model={self.d_model} is not divisible by n_heads={self.n_heads}")
        if not 0.0 <= self.dropout < 1.0:
            raise ConfigError(f"dropout must be in [0, 1), got {self.dropout}")

    @classmethod
    def paper(cls) -> EmbodimentTransformerConfig:
        return cls()

    @classmethod
    def cpu(cls) -> EmbodimentTransformerConfig:
        """d 64 (÷2), 3 layers (of 8), 4 heads (of 16, so head width 16 instead of 8), ff 256 (÷4)."""
        return cls(d_model=64, n_layers=3, n_heads=4, d_ff=256)


def distance_bucket(dist: Tensor, max_distance: int) -> Tensor:
    """Map hop distances ``(...)`` long with −1 = unrelated to bias-table rows ``0 .. max_distance + 1``."""
    return torch.where(dist < 0, 0, dist.clamp(max=max_distance) + 1)


class GraphAttentionBias(nn.Module):
    """Per-head attention bias from the three graph matrices: ``(B, M, M)`` ×3 → ``(B, n_heads, M, M)``."""

    def __init__(self, n_heads: int, max_distance: int) -> None:
        super().__init__()
        self.max_distance = max_distance
        n = max_distance + 2  # bucket 0 = unrelated/padding, 1 + h for h = 0 .. max_distance
        self.spd = nn.Embedding(n, n_heads)
        self.anc = nn.Embedding(n, n_heads)
        self.desc = nn.Embedding(n, n_heads)
        for table in (self.spd, self.anc, self.desc):
            nn.init.normal_(table.weight, std=0.02)

    def forward(self, spd: Tensor, anc: Tensor) -> Tensor:
        k = self.max_distance
        bias = (
            self.spd(distance_bucket(spd, k))
            + self.anc(distance_bucket(anc, k))
            + self.desc(distance_bucket(anc.transpose(1, 2), k))  # descendant matrix
        )  # (B, M, M, H)
        return bias.permute(0, 3, 1, 2)  # (B, H, M, M)


class BiasedSelfAttention(nn.Module):
    """Multi-head self-attention with an additive per-head logit bias and a key padding mask."""

    def __init__(self, d_model: int, n_heads: int, dropout: float) -> None:
        super().__init__()
        self.n_heads = n_heads
        self.qkv = nn.Linear(d_model, 3 * d_model)
        self.proj = nn.Linear(d_model, d_model)
        self.attn_drop = nn.Dropout(dropout)

    def forward(self, x: Tensor, bias: Tensor, key_pad: Tensor) -> Tensor:
        """``x (B, M, d)``, ``bias (B, H, M, M)``, ``key_pad (B, M)`` bool (True = ignore) → ``(B, M, d)``.

        Every row of ``key_pad`` must keep at least one key (the caller guarantees it).
        """
        B, M, d = x.shape
        H = self.n_heads
        q, k, v = self.qkv(x).reshape(B, M, 3, H, d // H).permute(2, 0, 3, 1, 4)  # 3 × (B, H, M, hd)
        logits = q @ k.transpose(-2, -1) / math.sqrt(d // H) + bias  # (B, H, M, M)
        logits = logits.masked_fill(key_pad[:, None, None, :], float("-inf"))
        att = self.attn_drop(F.softmax(logits, dim=-1))  # (B, H, M, M)
        y = (att @ v).transpose(1, 2).reshape(B, M, d)  # (B, M, H, hd) → (B, M, d)
        return self.proj(y)


class EmbodimentLayer(nn.Module):
    """Pre-LN encoder layer: ``x + Attn(LN(x))`` then ``x + FFN(LN(x))``, with its own graph bias."""

    def __init__(self, cfg: EmbodimentTransformerConfig) -> None:
        super().__init__()
        self.bias = GraphAttentionBias(cfg.n_heads, cfg.max_distance)
        self.ln1 = nn.LayerNorm(cfg.d_model)
        self.attn = BiasedSelfAttention(cfg.d_model, cfg.n_heads, cfg.dropout)
        self.ln2 = nn.LayerNorm(cfg.d_model)
        self.ff = nn.Sequential(
            nn.Linear(cfg.d_model, cfg.d_ff),
            nn.GELU(),
            nn.Linear(cfg.d_ff, cfg.d_model),
            nn.Dropout(cfg.dropout),
        )
        self.drop = nn.Dropout(cfg.dropout)

    def forward(self, x: Tensor, spd: Tensor, anc: Tensor, key_pad: Tensor) -> Tensor:
        x = x + self.drop(self.attn(self.ln1(x), self.bias(spd, anc), key_pad))
        return x + self.ff(self.ln2(x))  # (B, M, d)


class EmbodimentTransformer(nn.Module):
    """Joint tokens ``(B, M, d)`` + kinematic graph → morphology-aware joint features ``(B, M, d)``.

    Inputs:
        x: ``(B, M, d)`` float embedded joint tokens.
        pad_mask: ``(B, M)`` bool, True where the token is padding (``key_padding_mask`` convention).
        spd: ``(B, M, M)`` long undirected hop distance, 0 on the diagonal, −1 where either token is padding.
        anc: ``(B, M, M)`` long, ``anc[b, i, j] = h >= 1`` if joint ``j`` is ``i``'s ancestor ``h`` hops up,
            0 on the diagonal, −1 otherwise. The descendant matrix ``anc.transpose(1, 2)`` is derived here.

    Returns ``(B, M, d)`` after a final LayerNorm, exactly zero at padded tokens. Padded tokens never
    influence real ones (their keys get −inf). A sample that is all padding attends uniformly instead of
    producing NaN (its output is zero anyway).
    """

    def __init__(self, cfg: EmbodimentTransformerConfig) -> None:
        super().__init__()
        self.cfg = cfg
        self.layers = nn.ModuleList(EmbodimentLayer(cfg) for _ in range(cfg.n_layers))
        self.ln_f = nn.LayerNorm(cfg.d_model)

    def forward(self, x: Tensor, pad_mask: Tensor, spd: Tensor, anc: Tensor) -> Tensor:
        check_tensor("x", x, (None, None, self.cfg.d_model), spec=f"(B, M, {self.cfg.d_model})", kind="float")
        B, M, _ = x.shape
        check_tensor("pad_mask", pad_mask, (B, M), spec="(B, M)", kind="bool")
        check_tensor("spd", spd, (B, M, M), spec="(B, M, M)", kind="long")
        check_tensor("anc", anc, (B, M, M), spec="(B, M, M)", kind="long")
        key_pad = pad_mask & ~pad_mask.all(dim=1, keepdim=True)  # all-padding rows: attend to all, no NaN
        for layer in self.layers:
            x = layer(x, spd, anc, key_pad)
        return self.ln_f(x).masked_fill(pad_mask[:, :, None], 0.0)  # (B, M, d)
