"""Training losses: eigengrasp regression, the Kinematic-Aware Articulation Loss (KAL), plain MSE.

All take ``dof_mask (B, D)`` (True at valid DoF ``j < dof``) and ignore padded entries completely: their
values, even NaN or inf, change neither the loss nor the gradients.
"""

from __future__ import annotations

import torch
from torch import Tensor

from ..errors import ConfigError
from ._checks import check_tensor


def _masked(x: Tensor, mask: Tensor) -> Tensor:
    return torch.where(mask, x, torch.zeros((), dtype=x.dtype, device=x.device))


def eigengrasp_loss(E_pred: Tensor, E_true: Tensor, dof_mask: Tensor) -> Tensor:
    """``(1/K_b) Σ_{k<K_b} ||e_k − e*_k||²`` over valid DoF, averaged over the batch; ``K_b = min(K, dof_b)``.

    Args:
        E_pred: ``(B, K, D)`` predicted eigengrasps.
        E_true: ``(B, K, D)`` PCA eigengrasps; rows ``k >= dof`` (a hand with fewer DoF than K) and columns
            ``j >= dof`` are ignored.
        dof_mask: ``(B, D)`` bool, True at valid DoF.

    Returns a scalar. For hands with ``dof >= K`` this is the paper's ``(1/K) Σ_k ||e_k − e*_k||²``.
    """
    check_tensor("E_pred", E_pred, (None, None, None), spec="(B, K, D)", kind="float")
    B, K, D = E_pred.shape
    check_tensor("E_true", E_true, (B, K, D), spec="(B, K, D)", kind="float")
    check_tensor("dof_mask", dof_mask, (B, D), spec="(B, D)", kind="bool")
    dof = dof_mask.sum(dim=-1)  # (B,)
    if bool((dof < 1).any()):
        raise ConfigError("eigengrasp_loss: every sample needs dof >= 1")
    k_mask = torch.arange(K, device=dof.device)[None, :] < dof[:, None]  # (B, K)
    valid = k_mask[:, :, None] & dof_mask[:, None, :]  # (B, K, D)
    sq = _masked(E_pred - E_true, valid) ** 2  # (B, K, D)
    per_sample = sq.sum(dim=(1, 2)) / dof.clamp(max=K).to(sq.dtype)  # (B,)
    return per_sample.mean()


def kal_loss(q_pred: Tensor, q_true: Tensor, weights: Tensor, dof_mask: Tensor) -> Tensor:
    """KAL: per sample ``(1/d) Σ_{j<d} w_j (q_j − q*_j)²`` (d = the hand's dof), averaged over the batch.

    Args:
        q_pred: ``(B, D)`` predicted articulation.
        q_true: ``(B, D)`` ground-truth articulation.
        weights: ``(B, D)`` Jacobian-derived joint weights at ``q_true`` (mean ≈ 1 over valid DoF).
        dof_mask: ``(B, D)`` bool, True at valid DoF.
    """
    check_tensor("q_pred", q_pred, (None, None), spec="(B, D)", kind="float")
    shape = tuple(q_pred.shape)
    check_tensor("q_true", q_true, shape, spec="(B, D)", kind="float")
    check_tensor("weights", weights, shape, spec="(B, D)", kind="float")
    check_tensor("dof_mask", dof_mask, shape, spec="(B, D)", kind="bool")
    dof = dof_mask.sum(dim=-1)  # (B,)
    if bool((dof < 1).any()):
        raise ConfigError("kal_loss: every sample needs dof >= 1")
    sq = _masked(q_pred - q_true, dof_mask) ** 2  # (B, D)
    per_sample = (_masked(weights, dof_mask) * sq).sum(dim=-1) / dof.to(sq.dtype)  # (B,)
    return per_sample.mean()


def mse_loss(q_pred: Tensor, q_true: Tensor, dof_mask: Tensor) -> Tensor:
    """Per-sample mean squared joint error over valid DoF, averaged over the batch (KAL with w = 1)."""
    check_tensor("q_pred", q_pred, (None, None), spec="(B, D)", kind="float")
    return kal_loss(q_pred, q_true, torch.ones_like(q_pred), dof_mask)


def articulation_errors(q_pred: Tensor, q_true: Tensor, weights: Tensor, dof_mask: Tensor) -> Tensor:
    """Per sample and hypothesis, KAL's ``(1/d) Σ_{j<d} w_j (q_j − q*_j)²`` (``weights`` of ones: MSE).

    Args:
        q_pred: ``(B, H, D)`` H hypotheses per sample.
        q_true: ``(B, D)``; weights: ``(B, D)``; dof_mask: ``(B, D)`` bool, True at valid DoF.

    Returns ``(B, H)``.
    """
    check_tensor("q_pred", q_pred, (None, None, None), spec="(B, H, D)", kind="float")
    B, _, D = q_pred.shape
    for name, x in (("q_true", q_true), ("weights", weights)):
        check_tensor(name, x, (B, D), spec="(B, D)", kind="float")
    check_tensor("dof_mask", dof_mask, (B, D), spec="(B, D)", kind="bool")
    dof = dof_mask.sum(dim=-1)  # (B,)
    if bool((dof < 1).any()):
        raise ConfigError("articulation_errors: every sample needs dof >= 1")
    mask = dof_mask[:, None, :]
    sq = _masked(q_pred - q_true[:, None], mask) ** 2  # (B, H, D)
    return (_masked(weights[:, None], mask) * sq).sum(dim=-1) / dof[:, None].to(sq.dtype)


def winner_takes_all(errors: Tensor, relax: float = 0.0) -> Tensor:
    """The multiple-hypothesis loss of per-hypothesis errors ``(B, H)``: each sample's best hypothesis,
    ``(1 - relax) min_h + relax mean_h``, averaged over the batch. ``relax > 0`` keeps every hypothesis
    learning (none is left behind, never the winner); 0 is pure winner-takes-all."""
    check_tensor("errors", errors, (None, None), spec="(B, H)", kind="float")
    if not 0.0 <= relax <= 1.0:
        raise ConfigError(f"relax must be in [0, 1], got {relax}")
    best = errors.min(dim=1).values
    return ((1.0 - relax) * best + relax * errors.mean(dim=1)).mean()


BOX, CYLINDER, SPHERE = 0, 1, 2
"""Primitive codes of :func:`primitive_depth` (the hand's token codes)."""


def primitive_depth(points: Tensor, code: Tensor, size: Tensor) -> Tensor:
    """Signed depth of points inside collision primitives (> 0 inside; outside, the negative distance to the
    nearest face for boxes and cylinders, exactly the distance for spheres).

    Args:
        points: ``(..., L, N, 3)`` points in each primitive's own frame (centre at the origin; a cylinder's
            axis is z).
        code: ``(L,)`` long: 0 box, 1 cylinder, 2 sphere.
        size: ``(L, 3)``: box (length, width, height), cylinder (length, radius, -), sphere (radius, -, -).

    Returns ``(..., L, N)``.
    """
    check_tensor("size", size, (None, 3), spec="(L, 3)", kind="float")
    a = points.abs()
    box = torch.minimum(
        torch.minimum(size[:, 0, None] / 2 - a[..., 0], size[:, 1, None] / 2 - a[..., 1]),
        size[:, 2, None] / 2 - a[..., 2],
    )
    radial = torch.sqrt(points[..., 0] ** 2 + points[..., 1] ** 2 + 1e-12)
    cyl = torch.minimum(size[:, 1, None] - radial, size[:, 0, None] / 2 - a[..., 2])
    sph = size[:, 0, None] - torch.sqrt((points**2).sum(-1) + 1e-12)
    c = code[:, None]
    return torch.where(c == BOX, box, torch.where(c == CYLINDER, cyl, sph))


def penetration_and_contact(
    T_wrist_prim: Tensor, code: Tensor, size: Tensor, points: Tensor, contact: Tensor | None = None
) -> tuple[Tensor, Tensor]:
    """Per sample, the hand's penetration into the object and its distance from contacts it should make.

    Args:
        T_wrist_prim: ``(B, L, 4, 4)`` each link primitive's pose in the wrist frame (differentiable in q).
        code, size: the primitives (:func:`primitive_depth`).
        points: ``(B, N, 3)`` object surface points in the wrist frame.
        contact: ``(B, L)`` bool, the links that should touch (e.g. those touching at the label), or None.

    Returns ``(penetration (B,), contact (B,))``: the sum over links of each link's deepest point inside it
    (m, 0 for a link that cuts into nothing), and the sum over ``contact`` links of their distance from the
    surface (m, 0 for a link touching or inside it; zeros without ``contact``).
    """
    check_tensor("T_wrist_prim", T_wrist_prim, (None, None, 4, 4), spec="(B, L, 4, 4)", kind="float")
    R, t = T_wrist_prim[..., :3, :3], T_wrist_prim[..., :3, 3]
    local = torch.einsum("blji,blnj->blni", R, points[:, None] - t[:, :, None])  # R^T (p - t): (B, L, N, 3)
    deepest = primitive_depth(local, code, size).max(dim=-1).values  # (B, L)
    pen = torch.relu(deepest).sum(dim=-1)
    if contact is None:
        return pen, torch.zeros_like(pen)
    return pen, (torch.relu(-deepest) * contact).sum(dim=-1)
