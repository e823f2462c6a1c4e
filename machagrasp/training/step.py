"""The training step as one module (so that DDP syncs its gradients), its optimizer and the learning-rate
schedule."""

from __future__ import annotations

import math

import torch
from torch import Tensor, nn

from ..hand import HandBatch
from ..model import MachaGraspNet, articulation_errors, eigengrasp_loss, winner_takes_all


class TrainStep(nn.Module):
    """L = L_eig + L_KAL (``loss="kal"``) or L_eig + L_MSE (``loss="mse"``) of one batch; for a network with
    several hypotheses the articulation loss is winner-takes-all over them (``relax`` of it spread over all)."""

    def __init__(self, net: MachaGraspNet, loss: str, relax: float = 0.05) -> None:
        super().__init__()
        self.net = net
        self.loss = loss
        self.relax = relax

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
    ) -> tuple[Tensor, dict[str, Tensor]]:
        """``hands``: the H distinct hands of the batch; ``hand_idx`` (B,) into them; the rest per sample
        (``points`` (B, P, 3): the objects' surface points, for a model that sees them in the wrist frame).
        The logged ``mae`` is the best hypothesis's mean absolute joint error."""
        morph = self.net.encode_hand(
            hands.tokens, hands.pad_mask, hands.spd, hands.anc, hands.dof_index, hands.dof
        )
        l_eig = eigengrasp_loss(morph.E, E_star, morph.dof_mask)
        per = type(morph)(m=morph.m[hand_idx], E=morph.E[hand_idx], dof_mask=morph.dof_mask[hand_idx])
        a = self.net.predict_hypotheses(per, f_obj, t, R, points)  # (B, H, K)
        q_pred = (a[..., None] * per.E[:, None]).sum(dim=2)  # (B, H, D)
        kal = articulation_errors(q_pred, q, w, per.dof_mask)  # (B, H)
        mse = articulation_errors(q_pred, q, torch.ones_like(w), per.dof_mask)
        relax = self.relax if q_pred.shape[1] > 1 else 0.0
        l_kal, l_mse = winner_takes_all(kal, relax), winner_takes_all(mse, relax)
        l_art = l_kal if self.loss == "kal" else l_mse
        with torch.no_grad():
            valid = per.dof_mask[:, None].to(q_pred.dtype)
            per_hyp = ((q_pred - q[:, None]).abs() * valid).sum(-1) / valid.sum(-1)  # (B, H)
            best = per_hyp.gather(1, (kal if self.loss == "kal" else mse).argmin(dim=1, keepdim=True))
            err = (best[:, 0] * per.dof_mask.sum(-1)).sum() / per.dof_mask.sum()
        return l_eig + l_art, {
            "eig": l_eig.detach(),
            "kal": l_kal.detach(),
            "mse": l_mse.detach(),
            "mae": err,
        }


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
