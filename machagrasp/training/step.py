"""The training step as one module (so that DDP syncs its gradients), its optimizer and the learning-rate
schedule."""

from __future__ import annotations

import math

import torch
from torch import Tensor, nn

from ..hand import HandBatch
from ..model import (
    MachaGraspNet,
    articulation_errors,
    eigengrasp_loss,
    penetration_and_contact,
    primitive_depth,
    winner_takes_all,
)
from .data import HandGeometry
from .device import autocast


class TrainStep(nn.Module):
    """L = L_eig + L_KAL (``loss="kal"``) or L_eig + L_MSE (``loss="mse"``) of one batch; for a network with
    several hypotheses the articulation loss is winner-takes-all over them (``relax`` of it spread over all)."""

    def __init__(
        self,
        net: MachaGraspNet,
        loss: str,
        relax: float = 0.05,
        geometry: list[HandGeometry] | None = None,
        penetration_weight: float = 0.0,
        contact_weight: float = 0.0,
        geometry_samples: int | None = None,
    ) -> None:
        super().__init__()
        self.net = net
        self.loss = loss
        self.relax = relax
        self.geometry = geometry
        """Per hand of the table: its collision primitives, for the penetration and contact terms."""
        self.penetration_weight, self.contact_weight = penetration_weight, contact_weight
        self.geometry_samples = geometry_samples
        """Samples of a batch the two terms see (the first ones; None: all)."""

    def forward(
        self,
        hands: HandBatch,
        hand_idx: Tensor,
        E_star: Tensor,
        f_obj: Tensor,
        t: Tensor,
        R: Tensor,
        q: Tensor,
        w: Tensor,
        points: Tensor | None = None,
        hand_ids: Tensor | None = None,
        geometry_points: Tensor | None = None,
    ) -> tuple[Tensor, dict[str, Tensor]]:
        """``hands``: the H distinct hands of the batch; ``hand_idx`` (B,) into them; the rest per sample
        (``points`` (B, P, 3): the objects' surface points, for a model that sees them in the wrist frame).
        With the penetration or contact term: ``hand_ids`` (H,) the batch's hands in the hand table and
        ``geometry_points`` (B, Pg, 3) the surface points they test (object frame). The logged ``mae`` is the
        best hypothesis's mean absolute joint error; ``pen`` and ``gap`` are the two terms (m)."""
        with autocast(t.device):  # the network in mixed precision where it is safe; the losses in float32
            morph = self.net.encode_hand(
                hands.tokens, hands.pad_mask, hands.spd, hands.anc, hands.dof_index, hands.dof, hands.signs
            )
            per = morph.select(hand_idx)
            a = self.net.predict_hypotheses(per, f_obj, t, R, points)  # (B, H, K)
        a = a.float()
        per = per.float()
        l_eig = eigengrasp_loss(morph.E.float(), E_star, morph.dof_mask)
        q_pred = (a[..., None] * per.E[:, None]).sum(dim=2)  # (B, H, D)
        kal = articulation_errors(q_pred, q, w, per.dof_mask)  # (B, H)
        mse = articulation_errors(q_pred, q, torch.ones_like(w), per.dof_mask)
        relax = self.relax if q_pred.shape[1] > 1 else 0.0
        l_kal, l_mse = winner_takes_all(kal, relax), winner_takes_all(mse, relax)
        l_art = l_kal if self.loss == "kal" else l_mse
        winner = (kal if self.loss == "kal" else mse).argmin(dim=1)  # (B,)
        pen = gap = torch.zeros((), dtype=q_pred.dtype)
        if self.geometry is not None and geometry_points is not None and hand_ids is not None:
            n = len(q) if self.geometry_samples is None else min(len(q), self.geometry_samples)
            pen, gap = self._geometry_terms(
                q_pred[:n], q[:n], winner[:n], hand_idx[:n], hand_ids, t[:n], R[:n], geometry_points[:n]
            )
        l_geo = self.penetration_weight * pen + self.contact_weight * gap
        with torch.no_grad():
            valid = per.dof_mask[:, None].to(q_pred.dtype)
            per_hyp = ((q_pred - q[:, None]).abs() * valid).sum(-1) / valid.sum(-1)  # (B, H)
            best = per_hyp.gather(1, winner[:, None])
            err = (best[:, 0] * per.dof_mask.sum(-1)).sum() / per.dof_mask.sum()
        return l_eig + l_art + l_geo, {
            "eig": l_eig.detach(),
            "kal": l_kal.detach(),
            "mse": l_mse.detach(),
            "mae": err,
            "pen": pen.detach(),
            "gap": gap.detach(),
        }

    def _geometry_terms(
        self,
        q_pred: Tensor,
        q: Tensor,
        winner: Tensor,
        hand_idx: Tensor,
        hand_ids: Tensor,
        t: Tensor,
        R: Tensor,
        points: Tensor,
    ) -> tuple[Tensor, Tensor]:
        """(mean penetration over samples and hypotheses, mean gap of the winning hypotheses at the label's
        contacts), hand by hand through the differentiable kinematics."""
        assert self.geometry is not None
        if q_pred.device.type != "cpu":  # the hands' kinematics live on the CPU; autograd crosses back
            args = (q_pred, q, winner, hand_idx, hand_ids, t, R, points)
            pen, gap = self._geometry_terms(*(x.cpu() for x in args))
            return pen.to(q_pred.device), gap.to(q_pred.device)
        B, H, _ = q_pred.shape
        pw = torch.einsum("bji,bnj->bni", R, points - t[:, None])  # wrist frame: R^T (p - t)
        pen_sum = q_pred.new_zeros(())
        gap_sum = q_pred.new_zeros(())
        for j, hid in enumerate(hand_ids.tolist()):
            sel = torch.nonzero(hand_idx == j).flatten()
            if len(sel) == 0:
                continue
            g = self.geometry[hid]
            dof = g.kinematics.dof
            with torch.no_grad():  # the links touching at the label
                T_label = _primitive_poses(g, q[sel, :dof])
                depth = penetration_depths(T_label, g.code, g.size, pw[sel])
                contact = depth > -CONTACT_REACH
            T_all = _primitive_poses(g, q_pred[sel, :, :dof].reshape(len(sel) * H, dof))
            T_all = T_all.reshape(len(sel), H, len(g.code), 4, 4)
            pts = pw[sel][:, None].expand(len(sel), H, *pw.shape[1:]).reshape(len(sel) * H, *pw.shape[1:])
            pen, _ = penetration_and_contact(
                T_all.reshape(len(sel) * H, len(g.code), 4, 4), g.code, g.size, pts
            )
            pen_sum = pen_sum + pen.sum()
            T_win = T_all[torch.arange(len(sel)), winner[sel]]
            _, gap = penetration_and_contact(T_win, g.code, g.size, pw[sel], contact)
            gap_sum = gap_sum + gap.sum()
        return pen_sum / (B * H), gap_sum / B


def _primitive_poses(g: HandGeometry, q: Tensor) -> Tensor:
    """(n, D) -> (n, L, 4, 4) the hand's link primitives in the wrist frame."""
    out: Tensor = g.kinematics.link_poses(q)[:, g.link_index] @ g.T_link_prim
    return out


CONTACT_REACH = 0.003
"""m: a link within this of the object's surface at the label touches it (its gap is the contact term)."""


def penetration_depths(T_wrist_prim: Tensor, code: Tensor, size: Tensor, points: Tensor) -> Tensor:
    """(B, L) each link primitive's deepest object point (signed, m) for primitive poses (B, L, 4, 4) and
    wrist-frame points (B, N, 3)."""
    R, t = T_wrist_prim[..., :3, :3], T_wrist_prim[..., :3, 3]
    local = torch.einsum("blji,blnj->blni", R, points[:, None] - t[:, :, None])
    return primitive_depth(local, code, size).max(dim=-1).values


def lr_factor(step: int, warmup: int, total: int) -> float:
    """Linear warm-up, then cosine decay to 1 % of the peak."""
    if step < warmup:
        return (step + 1) / warmup
    p = min(1.0, (step - warmup) / max(1, total - warmup))
    return 0.01 + 0.99 * 0.5 * (1 + math.cos(math.pi * p))


def make_optimizer(
    net: MachaGraspNet, lr: float, weight_decay: float, warmup_steps: int, total_steps: int
) -> tuple[list[nn.Parameter], torch.optim.AdamW, torch.optim.lr_scheduler.LambdaLR]:
    """(the trainable parameters, AdamW over them, its warm-up + cosine schedule stepped once per step)."""
    params = [p for p in net.parameters() if p.requires_grad]
    opt = torch.optim.AdamW(params, lr=lr, weight_decay=weight_decay)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda s: lr_factor(s, warmup_steps, total_steps))
    return params, opt, sched
