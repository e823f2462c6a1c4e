"""Morphology encoder: a hand's joint tokens → morphology embedding ``m`` and K eigengrasps ``E``.

    tokens (B, M, 31) ─normalise─► MLP 31→d→d + LN ─► EmbodimentTransformer ─► H (B, M, d)
      ─select movable joints (dof_index >= 0), scatter to slot dof_index─► H' (B, D_max, d), dof_mask
      ├─ morphology head: MLP d→dm→dm per slot, attention pooling (learned query) ─► m (B, dm)
      └─ K eigengrasp heads: MLP d→h→1 per slot ─► E (B, K, D_max)

``E[b, k, j]`` is zero for ``j >= dof[b]`` (padding DoF) and for ``k >= dof[b]`` (a hand with fewer DoF
than K has fewer eigengrasps, and its amplitudes for those k are masked too).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar, NamedTuple

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from ..errors import ConfigError, NoMovableJointError
from ._checks import check_tensor, dof_mask_from_dof
from ._embodiment_transformer import EmbodimentTransformer, EmbodimentTransformerConfig
from ._heads import MultiHeadMLP


@dataclass(frozen=True)
class MorphologyConfig:
    """Sizes of the morphology encoder. Defaults are the authors'."""

    token_dim: int = 31
    """Per-joint token length (limits 2, origin 6, axis 3, parent primitive 10, child primitive 10)."""
    transformer: EmbodimentTransformerConfig = field(default_factory=EmbodimentTransformerConfig)
    """The EmbodimentTransformer; its ``d_model`` is the token width ``d`` (128)."""
    morph_dim: int = 512
    """``dm``: width of the morphology head MLP d→dm→dm and of ``m``."""
    n_eigengrasps: int = 9
    """``K``: number of eigengrasps (and of amplitudes)."""
    eigengrasp_hidden: int = 256
    """Hidden width ``h`` of each eigengrasp head MLP d→h→1."""
    d_max: int = 24
    """``D_max``: most independent DoF a hand may have; E and q are padded to it."""
    canonical_signs: bool = False
    """Read each joint in its canonical writing (:func:`canonical_tokens`, the signs from
    :func:`machagrasp.hand.joint_signs`) and multiply each
    DoF of the eigengrasps by its sign, so that the articulation does not depend on which way the URDF writes
    a joint's axis and limits (the paper's encoder reads them as written)."""

    NEW_FIELDS: ClassVar[tuple[str, ...]] = ("canonical_signs",)

    def __post_init__(self) -> None:
        if min(self.token_dim, self.morph_dim, self.n_eigengrasps, self.eigengrasp_hidden, self.d_max) < 1:
            raise ConfigError(f"MorphologyConfig sizes must be >= 1, got {self}")

    @property
    def d_model(self) -> int:
        return self.transformer.d_model

    @classmethod
    def paper(cls) -> MorphologyConfig:
        return cls()

    @classmethod
    def cpu(cls) -> MorphologyConfig:
        """Transformer ``cpu()`` (d 64), dm 128 (÷4), eigengrasp heads 64 hidden (÷4); K and D_max kept."""
        return cls(transformer=EmbodimentTransformerConfig.cpu(), morph_dim=128, eigengrasp_hidden=64)


class MorphologyOutput(NamedTuple):
    """What the morphology encoder says about a batch of hands (cache it: it depends on the hand only)."""

    m: Tensor
    """``(B, dm)`` morphology embedding."""
    E: Tensor
    """``(B, K, D_max)`` eigengrasps; zero at DoF positions ``j >= dof`` and rows ``k >= dof``."""
    dof_mask: Tensor
    """``(B, D_max)`` bool, True at DoF positions ``j < dof``."""
    E_read: Tensor | None = None
    """The eigengrasps as the amplitude predictor reads them: in the canonical writing for a model with
    ``canonical_signs`` (``E`` is then ``E_read`` times each DoF's sign), else None (it reads ``E``)."""

    @property
    def E_input(self) -> Tensor:
        """What the amplitude predictor reads: ``E_read``, else ``E``."""
        return self.E if self.E_read is None else self.E_read

    def select(self, idx: Tensor) -> MorphologyOutput:
        """The rows ``idx`` (e.g. one per sample of a batch)."""
        return MorphologyOutput(
            m=self.m[idx],
            E=self.E[idx],
            dof_mask=self.dof_mask[idx],
            E_read=None if self.E_read is None else self.E_read[idx],
        )

    def float(self) -> MorphologyOutput:
        """The same in float32 (after a mixed-precision forward)."""
        return MorphologyOutput(
            m=self.m.float(),
            E=self.E.float(),
            dof_mask=self.dof_mask,
            E_read=None if self.E_read is None else self.E_read.float(),
        )

    @property
    def dof(self) -> Tensor:
        """``(B,)`` long number of DoF per hand."""
        return self.dof_mask.sum(dim=-1)

    @property
    def eigengrasp_mask(self) -> Tensor:
        """``(B, K)`` bool, True for eigengrasps ``k < dof`` (the ones whose amplitude is predicted)."""
        K = self.E.shape[1]
        return dof_mask_from_dof(self.dof, K)


def canonical_tokens(tokens: Tensor, signs: Tensor) -> Tensor:
    """``tokens (B, M, 31)`` (the layout of :mod:`machagrasp.hand`'s tokens: limits 0-1, axis 8-10) written
    with ``signs (B, M)``: axis times the sign, limits ``s * [lo, hi]`` (ordered)."""
    s = signs[..., None].to(tokens.dtype)
    limits = tokens[..., 0:2] * s
    lo, hi = torch.minimum(limits[..., 0], limits[..., 1]), torch.maximum(limits[..., 0], limits[..., 1])
    return torch.cat(
        [lo[..., None], hi[..., None], tokens[..., 2:8], tokens[..., 8:11] * s, tokens[..., 11:]], -1
    )


def dof_signs(signs: Tensor, dof_index: Tensor, d_max: int) -> Tensor:
    """``(B, d_max)`` each DoF's sign, from the tokens' ``signs (B, M)`` at ``dof_index (B, M)``; 1 on padding."""
    B = signs.shape[0]
    slot = torch.where(dof_index >= 0, dof_index, d_max)
    out = signs.new_ones(B, d_max + 1)
    return out.scatter(1, slot.long(), signs)[:, :d_max]


class AttentionPooling(nn.Module):
    """Masked softmax pooling, learned query: ``x (B, T, c)``, ``mask (B, T)`` True = keep → ``(B, c)``."""

    def __init__(self, dim: int) -> None:
        super().__init__()
        self.key = nn.Linear(dim, dim)
        self.query = nn.Parameter(torch.randn(dim) * 0.02)

    def forward(self, x: Tensor, mask: Tensor) -> Tensor:
        score = self.key(x) @ self.query / math.sqrt(x.shape[-1])  # (B, T)
        score = score.masked_fill(~mask, float("-inf"))
        w = F.softmax(score, dim=-1)  # (B, T); every row keeps >= 1 slot (dof >= 1)
        return (w[:, :, None] * x).sum(dim=1)  # (B, c)


class MorphologyEncoder(nn.Module):
    """Hand tokens + kinematic graph → :class:`MorphologyOutput` ``(m, E, dof_mask)``.

    Token features are standardised by the buffers ``token_mean`` / ``token_std`` (31,) before the MLP;
    they default to 0 / 1 — set them from training-set statistics with :meth:`set_token_normalization`
    (they are saved in the state dict).
    """

    def __init__(self, cfg: MorphologyConfig) -> None:
        super().__init__()
        self.cfg = cfg
        d, dm = cfg.d_model, cfg.morph_dim
        self.token_mean: Tensor
        self.token_std: Tensor
        self.register_buffer("token_mean", torch.zeros(cfg.token_dim))
        self.register_buffer("token_std", torch.ones(cfg.token_dim))
        self.embed = nn.Sequential(nn.Linear(cfg.token_dim, d), nn.GELU(), nn.Linear(d, d), nn.LayerNorm(d))
        self.transformer = EmbodimentTransformer(cfg.transformer)
        self.morph_mlp = nn.Sequential(nn.Linear(d, dm), nn.GELU(), nn.Linear(dm, dm))
        self.pool = AttentionPooling(dm)
        self.eigengrasp_heads = MultiHeadMLP(d, cfg.eigengrasp_hidden, cfg.n_eigengrasps)

    @torch.no_grad()
    def set_token_normalization(self, mean: Tensor, std: Tensor) -> None:
        """Standardise tokens as ``(tokens - mean) / std``; ``mean``, ``std`` ``(token_dim,)``, std > 0."""
        check_tensor("mean", mean, (self.cfg.token_dim,), spec=f"({self.cfg.token_dim},)", kind="float")
        check_tensor("std", std, (self.cfg.token_dim,), spec=f"({self.cfg.token_dim},)", kind="float")
        if not bool((std > 0).all()):
            raise ConfigError("token std must be > 0 everywhere", fix="clamp constant features' std to 1")
        self.token_mean.copy_(mean)
        self.token_std.copy_(std)

    def _check_inputs(
        self, tokens: Tensor, pad_mask: Tensor, spd: Tensor, anc: Tensor, dof_index: Tensor, dof: Tensor
    ) -> None:
        c = self.cfg
        check_tensor("tokens", tokens, (None, None, c.token_dim), spec=f"(B, M, {c.token_dim})", kind="float")
        B, M, _ = tokens.shape
        check_tensor("pad_mask", pad_mask, (B, M), spec="(B, M)", kind="bool")
        check_tensor("spd", spd, (B, M, M), spec="(B, M, M)", kind="long")
        check_tensor("anc", anc, (B, M, M), spec="(B, M, M)", kind="long")
        check_tensor("dof_index", dof_index, (B, M), spec="(B, M)", kind="long")
        check_tensor("dof", dof, (B,), spec="(B,)", kind="long")
        if bool((dof < 1).any()):
            raise NoMovableJointError(f"dof must be >= 1 for every hand, got {dof.tolist()}")
        if bool((dof > c.d_max).any()):
            raise ConfigError(
                f"a hand has {int(dof.max())} DoF, more than D_max={c.d_max}",
                fix="lock some joints in the hand config or build the model with a larger d_max",
            )
        movable = dof_index >= 0
        if bool((movable & pad_mask).any()):
            raise ConfigError("a padding token has dof_index >= 0", fix="set dof_index = -1 on padding")
        if bool(((dof_index >= dof[:, None]) & movable).any()):
            raise ConfigError("dof_index must be < dof for every movable token")
        slot = torch.where(movable, dof_index, c.d_max)  # (B, M)
        counts = torch.zeros(B, c.d_max + 1, dtype=torch.long, device=dof.device)
        counts.scatter_add_(1, slot, torch.ones_like(slot))
        if bool((counts[:, : c.d_max] != dof_mask_from_dof(dof, c.d_max).long()).any()):
            raise ConfigError(
                "dof_index must list each DoF 0..dof-1 exactly once per hand",
                fix="give every independent movable joint its index in q and -1 to the others",
            )

    def forward(
        self,
        tokens: Tensor,
        pad_mask: Tensor,
        spd: Tensor,
        anc: Tensor,
        dof_index: Tensor,
        dof: Tensor,
        signs: Tensor | None = None,
    ) -> MorphologyOutput:
        """Encode a padded batch of hands.

        Args:
            tokens: ``(B, M, token_dim)`` per-joint tokens, zero-padded to ``M`` (padded values are ignored).
            pad_mask: ``(B, M)`` bool, True at padding.
            spd: ``(B, M, M)`` long hop distances (−1 at padding); see :class:`EmbodimentTransformer`.
            anc: ``(B, M, M)`` long ancestor hops (−1 unrelated/padding).
            dof_index: ``(B, M)`` long, position of the token's joint in ``q`` for independent movable joints,
                −1 for fixed joints, mimic followers and padding.
            dof: ``(B,)`` long number of independent DoF per hand, ``1 <= dof <= D_max``.
            signs: ``(B, M)`` each token's canonical writing sign (``HandBatch.signs``); needed by a model
                with ``canonical_signs``, ignored by one without.
        """
        dof_index, dof = dof_index.long(), dof.long()  # int32 is accepted; scatter needs int64
        self._check_inputs(tokens, pad_mask, spd, anc, dof_index, dof)
        B, M, _ = tokens.shape
        c = self.cfg
        if c.canonical_signs:
            if signs is None:
                raise ConfigError(
                    "this model reads canonical joint signs and got none",
                    fix="pass HandBatch.signs (machagrasp.hand.hand_batch) as signs",
                )
            check_tensor("signs", signs, (B, M), spec="(B, M)", kind="float")
            tokens = canonical_tokens(tokens, signs)
        x = self.embed((tokens - self.token_mean) / self.token_std)  # (B, M, d)
        h = self.transformer(x, pad_mask, spd, anc)  # (B, M, d), zero at padding
        # Revolute/prismatic-joint selection ρ = dof_index >= 0, scattered to their DoF slot; the others go
        # to an extra dump slot D_max that is dropped.
        slot = torch.where(dof_index >= 0, dof_index, c.d_max)  # (B, M)
        hp = h.new_zeros(B, c.d_max + 1, c.d_model)
        hp = hp.scatter_add(1, slot[:, :, None].expand(B, M, c.d_model), h)[:, : c.d_max]  # (B, D_max, d)
        dof_mask = dof_mask_from_dof(dof, c.d_max)  # (B, D_max)
        m = self.pool(self.morph_mlp(hp), dof_mask)  # (B, dm)
        E = self.eigengrasp_heads(hp)  # (B, K, D_max)
        k_mask = dof_mask_from_dof(dof, c.n_eigengrasps)  # (B, K)
        E = E.masked_fill(~(k_mask[:, :, None] & dof_mask[:, None, :]), 0.0)
        if c.canonical_signs:
            assert signs is not None
            E_written = E * dof_signs(signs.to(E.dtype), dof_index, c.d_max)[:, None, :]
            return MorphologyOutput(m=m, E=E_written, dof_mask=dof_mask, E_read=E)
        return MorphologyOutput(m=m, E=E, dof_mask=dof_mask)
