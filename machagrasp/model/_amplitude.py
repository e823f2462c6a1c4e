"""Amplitude predictor: K conditioned eigengrasp tokens → K amplitudes ``a``; ``q = Σ_k a_k e_k``.

    τ_k = [e_k (D_max) | m (dm) | f_obj (F) | t (3) | rot6d(R) (6)]            (B, K, d_τ)
      ─LayerNorm─► Linear d_τ→d  (+ learned index embedding of k) ─► pre-LN TransformerEncoder
      ─► head_k: MLP d→h→1 on token k only ─► a (B, K), zero for k >= dof

The wrist pose ``(t, R)`` is ``T_object_wrist``: the wrist (hand root link) in the object frame, whose
origin is the point-cloud centroid.

Speed: the K tokens share everything but ``e_k``, so ``LayerNorm → Linear`` is computed from the shared
part once per sample (:class:`ConditionedTokenProjection`, tested against the plain concatenation).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Literal

import torch
from torch import Tensor, nn

from ..errors import ConfigError
from ._checks import broadcast_batch, check_tensor
from ._heads import PerTokenMLP
from ._local import LocalPointEncoder, nearest_points, wrist_frame_points
from ._rotation import rot6d


@dataclass(frozen=True)
class AmplitudeConfig:
    """Sizes of the amplitude predictor. The authors give 8 layers; the widths are our assumptions."""

    d_model: int = 128
    """Token width after the input projection (the paper reuses the symbol d_h of the morphology encoder)."""
    n_layers: int = 8
    """Transformer encoder layers (paper: 8)."""
    n_heads: int = 16
    """Attention heads (assumed the same as the EmbodimentTransformer)."""
    d_ff: int = 1024
    """Feed-forward width (assumed the same as the EmbodimentTransformer)."""
    head_hidden: int = 64
    """Hidden width of each per-eigengrasp amplitude head MLP d→h→1 ("one small head per eigengrasp")."""
    dropout: float = 0.0
    """Dropout inside the transformer layers."""
    translation_scale: float = 0.1
    """The wrist translation enters the tokens as ``t / translation_scale`` (units of 10 cm), so that it is
    not drowned by the object feature in the token's LayerNorm (objects are 3-20 cm, t is ~0.1 m)."""
    activation: Literal["relu", "gelu"] = "relu"
    """Activation of the feed-forward blocks and heads. ReLU: exact GELU (erf) costs an order of magnitude
    more per element on a CPU, which matters against the per-grasp latency budget."""
    local_points: int = 0
    """Object points seen in the wrist frame (:mod:`machagrasp.model._local`); 0 = none (the paper's model)."""
    local_dim: int = 64
    """Width of the wrist-frame point feature appended to every token."""
    local_select: Literal["first", "nearest"] = "first"
    """Which ``local_points`` of the object's cloud: the ``first`` ones (a uniform sample of the whole surface)
    or the ``nearest`` to the wrist (the patch of surface the hand faces, in detail)."""

    n_hypotheses: int = 1
    """Articulations proposed per wrist pose: each amplitude head gives this many amplitudes, one per
    hypothesis (trained winner-takes-all, so that together they cover the labels' modes)."""

    NEW_FIELDS: ClassVar[tuple[str, ...]] = ("local_points", "local_dim", "local_select", "n_hypotheses")
    """Fields added after the first checkpoints; a checkpoint without them loads with the defaults, which
    leave the model as it was."""

    def __post_init__(self) -> None:
        if self.activation not in ("relu", "gelu"):
            raise ConfigError(f"AmplitudeConfig.activation must be relu or gelu, got {self.activation!r}")
        if min(self.d_model, self.n_layers, self.n_heads, self.d_ff, self.head_hidden, self.n_hypotheses) < 1:
            raise ConfigError(f"AmplitudeConfig sizes must be >= 1, got {self}")
        if self.d_model % self.n_heads:
            raise ConfigError(f"d_model={self.d_model} is not divisible by n_heads={self.n_heads}")
        if not 0.0 <= self.dropout < 1.0:
            raise ConfigError(f"dropout must be in [0, 1), got {self.dropout}")
        if self.local_select not in ("first", "nearest"):
            raise ConfigError(
                f"AmplitudeConfig.local_select must be first or nearest, got {self.local_select!r}"
            )

    @classmethod
    def paper(cls) -> AmplitudeConfig:
        return cls()

    @classmethod
    def cpu(cls) -> AmplitudeConfig:
        """d 64 (÷2), 3 layers (of 8), 4 heads (of 16), ff 256 (÷4), heads 32 hidden (÷2)."""
        return cls(d_model=64, n_layers=3, n_heads=4, d_ff=256, head_hidden=32)


class ConditionedTokenProjection(nn.Module):
    """``Linear(LayerNorm([e_k | c]))`` for K tokens that share ``c``, without building the K copies of ``c``.

    ``e (B_e, K, n_e)``, ``c (B_c, n_c)`` with ``B_e``, ``B_c`` equal or 1 → ``(B, K, d_out)``. The parameters
    are an ordinary ``nn.LayerNorm(n_e + n_c)`` and ``nn.Linear(n_e + n_c, d_out)``; :meth:`reference`
    computes the same thing the plain way. The LayerNorm statistics of ``[e_k | c]`` are merged from the
    two parts (Chan et al.'s pairwise formula) and both parts are centred on ``mean(c)`` before the matmul,
    so a large common offset does not cancel catastrophically.
    """

    def __init__(self, n_e: int, n_c: int, d_out: int) -> None:
        super().__init__()
        self.n_e, self.n_c = n_e, n_c
        self.norm = nn.LayerNorm(n_e + n_c)
        self.proj = nn.Linear(n_e + n_c, d_out)

    def forward(self, e: Tensor, c: Tensor) -> Tensor:
        n_e, n_c = self.n_e, self.n_c
        n = n_e + n_c
        mu_c = c.mean(dim=-1)  # (Bc,)
        c0 = c - mu_c[:, None]  # (Bc, n_c)
        e0 = e - mu_c[:, None, None]  # (B, K, n_e), centred on mean(c)
        d_e = e0.mean(dim=-1)  # (B, K): mean(e_k) - mean(c)
        m2 = ((e0 - d_e[..., None]) ** 2).sum(-1) + (c0**2).sum(-1)[:, None] + d_e**2 * (n_e * n_c / n)
        rstd = torch.rsqrt(m2 / n + self.norm.eps)  # (B, K)
        shift = d_e * (n_e / n)  # (B, K): mean(τ_k) - mean(c)
        W, gain = self.proj.weight, self.norm.weight  # (d_out, n), (n,)
        pe = (e0 * gain[:n_e]) @ W[:, :n_e].T  # (B, K, d_out)
        pc = (c0 * gain[n_e:]) @ W[:, n_e:].T  # (Bc, d_out)
        y = pe + pc[:, None, :] - shift[..., None] * (W @ gain)  # W·(γ ⊙ (τ_k − mean τ_k))
        return y * rstd[..., None] + (W @ self.norm.bias + self.proj.bias)  # (B, K, d_out)

    def reference(self, e: Tensor, c: Tensor) -> Tensor:
        """The plain computation: concatenate, LayerNorm, Linear."""
        B = max(e.shape[0], c.shape[0])
        K = e.shape[1]
        tau = torch.cat([e.expand(B, K, self.n_e), c[:, None, :].expand(B, K, self.n_c)], dim=-1)
        return self.proj(self.norm(tau))


class AmplitudePredictor(nn.Module):
    """``(E, m, f_obj, t, R)`` → amplitudes ``a (B, K)``.

    Args of the constructor: ``n_eigengrasps`` K, ``d_max`` D_max, ``morph_dim`` dm, ``obj_dim`` F.
    """

    def __init__(self, cfg: AmplitudeConfig, *, n_eigengrasps: int, d_max: int, morph_dim: int, obj_dim: int):
        super().__init__()
        self.cfg = cfg
        self.n_eigengrasps, self.d_max = n_eigengrasps, d_max
        self.morph_dim, self.obj_dim = morph_dim, obj_dim
        local_dim = cfg.local_dim if cfg.local_points > 0 else 0
        self.local = LocalPointEncoder(cfg.local_dim) if cfg.local_points > 0 else None
        self.input = ConditionedTokenProjection(d_max, morph_dim + obj_dim + 3 + 6 + local_dim, cfg.d_model)
        # The K tokens differ only by e_k, which can be all-zero for small hands; a learned embedding of the
        # index k makes them distinguishable to the (permutation-equivariant) encoder. The paper instead
        # distinguishes them only by giving each eigengrasp its own amplitude head (kept below too).
        self.index_embedding = nn.Parameter(torch.randn(n_eigengrasps, cfg.d_model) * 0.02)
        layer = nn.TransformerEncoderLayer(
            cfg.d_model,
            cfg.n_heads,
            cfg.d_ff,
            cfg.dropout,
            cfg.activation,
            batch_first=True,
            norm_first=True,
        )
        self.encoder = nn.TransformerEncoder(
            layer, cfg.n_layers, norm=nn.LayerNorm(cfg.d_model), enable_nested_tensor=False
        )
        self.heads = PerTokenMLP(
            cfg.d_model, cfg.head_hidden, n_eigengrasps, cfg.activation, cfg.n_hypotheses
        )
        # Standardisation of the object feature (training-set statistics; saved in the state dict).
        self.obj_mean: Tensor
        self.obj_std: Tensor
        self.register_buffer("obj_mean", torch.zeros(obj_dim))
        self.register_buffer("obj_std", torch.ones(obj_dim))

    @torch.no_grad()
    def set_object_normalization(self, mean: Tensor, std: Tensor) -> None:
        """Standardise f_obj as ``(f_obj - mean) / std``; ``mean``, ``std`` ``(obj_dim,)``, std > 0."""
        check_tensor("mean", mean, (self.obj_dim,), spec=f"({self.obj_dim},)", kind="float")
        check_tensor("std", std, (self.obj_dim,), spec=f"({self.obj_dim},)", kind="float")
        if not bool((std > 0).all()):
            raise ConfigError("object feature std must be > 0 everywhere", fix="clamp it from below")
        self.obj_mean.copy_(mean)
        self.obj_std.copy_(std)

    def forward(
        self,
        E: Tensor,
        m: Tensor,
        dof_mask: Tensor,
        f_obj: Tensor,
        t: Tensor,
        R: Tensor,
        points: Tensor | None = None,
    ) -> Tensor:
        """The first hypothesis's amplitudes ``a (B, K)`` (the only one for ``n_hypotheses = 1``); see
        :meth:`hypotheses`."""
        return self.hypotheses(E, m, dof_mask, f_obj, t, R, points)[:, 0]

    def hypotheses(
        self,
        E: Tensor,
        m: Tensor,
        dof_mask: Tensor,
        f_obj: Tensor,
        t: Tensor,
        R: Tensor,
        points: Tensor | None = None,
    ) -> Tensor:
        """Predict every hypothesis's amplitudes.

        Args:
            E: ``(B, K, D_max)`` eigengrasps (zero beyond dof).
            m: ``(B, dm)`` morphology embedding.
            dof_mask: ``(B, D_max)`` bool, True at DoF positions ``j < dof``.
            f_obj: ``(B, F)`` object feature.
            t: ``(B, 3)`` wrist position in the object frame (metres).
            R: ``(B, 3, 3)`` wrist rotation in the object frame.
            points: ``(B, P, 3)`` object surface points (object frame, P >= ``cfg.local_points``); needed
                when ``cfg.local_points > 0``, which uses ``local_points`` of them (``cfg.local_select``).

        Each input may instead have batch size 1 and is then shared by the whole batch (a cached hand or
        object with many wrist poses). Returns ``a (B, H, K)`` (H = ``cfg.n_hypotheses``), exactly zero for
        ``k >= dof``.
        """
        K, D = self.n_eigengrasps, self.d_max
        check_tensor("E", E, (None, K, D), spec=f"(B, {K}, {D})", kind="float")
        check_tensor("m", m, (None, self.morph_dim), spec=f"(B, {self.morph_dim})", kind="float")
        check_tensor("dof_mask", dof_mask, (None, D), spec=f"(B, {D})", kind="bool")
        check_tensor("f_obj", f_obj, (None, self.obj_dim), spec=f"(B, {self.obj_dim})", kind="float")
        check_tensor("t", t, (None, 3), spec="(B, 3)", kind="float")
        check_tensor("R", R, (None, 3, 3), spec="(B, 3, 3)", kind="float")
        sizes = {"E": E.shape[0], "m": m.shape[0], "dof_mask": dof_mask.shape[0], "f_obj": f_obj.shape[0]}
        B = broadcast_batch({**sizes, "t": t.shape[0], "R": R.shape[0]})
        f = (f_obj - self.obj_mean) / self.obj_std
        shared = [m, f, t / self.cfg.translation_scale, rot6d(R)]
        if self.local is not None:
            if points is None or points.shape[-2] < self.cfg.local_points:
                raise ConfigError(
                    f"this model sees {self.cfg.local_points} object points in the wrist frame",
                    fix="pass the object's surface points (B, P, 3) to predict_amplitudes",
                )
            n, tB, RB = self.cfg.local_points, t.expand(B, 3), R.expand(B, 3, 3)
            if self.cfg.local_select == "nearest":
                near = nearest_points(wrist_frame_points(points, tB, RB), n)
            else:
                near = wrist_frame_points(points[..., :n, :], tB, RB)
            shared.append(self.local(near))  # (B, local_dim)
        c = torch.cat([p.expand(B, p.shape[-1]) for p in shared], dim=-1)  # (B, dm + F + 9), same for all k
        x = self.input(E, c) + self.index_embedding  # (B, K, d) = Linear(LayerNorm(τ_k)) + index embedding
        k_mask = torch.arange(K, device=dof_mask.device)[None, :] < dof_mask.sum(-1, keepdim=True)  # (B*, K)
        k_mask = k_mask.expand(B, K)
        # Eigengrasps k >= dof are padding keys; keep all keys for a (degenerate) dof = 0 row to avoid NaN.
        key_pad = ~k_mask & k_mask.any(dim=-1, keepdim=True)
        z = self.encoder(x, src_key_padding_mask=key_pad if bool(key_pad.any()) else None)  # (B, K, d)
        a = self.heads(z)  # (B, K) or (B, K, H)
        a = a[:, None] if a.dim() == 2 else a.transpose(1, 2)  # (B, H, K)
        return a.masked_fill(~k_mask[:, None], 0.0)


def decode(a: Tensor, E: Tensor) -> Tensor:
    """Articulation ``q = Σ_k a_k e_k`` (no mean pose): ``a (B, K)``, ``E (B, K, D_max)`` → ``q (B, D_max)``.

    ``E`` may have batch size 1 (one cached hand). ``q`` is zero beyond the hand's dof because ``E`` is.
    """
    check_tensor("a", a, (None, None), spec="(B, K)", kind="float")
    check_tensor("E", E, (None, a.shape[1], None), spec="(B, K, D_max)", kind="float")
    broadcast_batch({"a": a.shape[0], "E": E.shape[0]})
    return (a[:, :, None] * E).sum(dim=1)  # (B, D_max)


def clamp_to_limits(q: Tensor, lower: Tensor, upper: Tensor, dof_mask: Tensor) -> Tensor:
    """Clamp ``q (B, D_max)`` into ``[lower, upper]`` (each ``(B, D_max)``, radians or metres) on valid DoF;
    positions where ``dof_mask (B, D_max)`` is False are set to 0. Gradient is zero where a limit is active.
    """
    check_tensor("q", q, (None, None), spec="(B, D_max)", kind="float")
    for name, x in (("lower", lower), ("upper", upper)):
        check_tensor(name, x, tuple(q.shape), spec="(B, D_max)", kind="float")
    check_tensor("dof_mask", dof_mask, tuple(q.shape), spec="(B, D_max)", kind="bool")
    return torch.where(dof_mask, torch.minimum(torch.maximum(q, lower), upper), 0.0)
