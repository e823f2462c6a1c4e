"""Decode-time contact refinement: move each finger of a predicted articulation onto the object's surface.

The strict hold test forgives a slightly under-closed articulation (it squeezes 10 % of each joint's range
past q) but fails any with more than 5 mm of penetration, and a finger that stops short of the object by
more than the squeeze does not grip. A network's conditional-mean prediction errs both ways, so this step,
which costs one batched FK and point-in-primitive test per iteration and no physics, moves each finger's
flex joints together along their closing direction: open while a link holds an object point more than
``tolerance`` deep, close (``close=True``) while no link touches the cloud, with the step halved whenever
a finger turns back (a bisection onto the surface). Spread and wrist joints never move; a finger that
misses the object closes at most ``max_close`` of its range past the prediction.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from .hand import HandModel
from .hand._types import BOX, CYLINDER, SPHERE


@dataclass(frozen=True)
class RefineConfig:
    step: float = 0.04
    """Initial fraction of each flex joint's range moved per iteration (halved at every turn)."""
    max_iters: int = 16
    tolerance: float = 0.002
    """m: points this far inside a link primitive are allowed (the hold test allows 5 mm)."""
    min_depth: float = 0.0
    """m: a finger closes until some object point lies at least this deep in one of its links."""
    close: bool = True
    """Also close fingers that do not touch the object (else only open penetrating ones)."""
    max_close: float = 0.4
    """Fraction of the range a finger may close past the prediction."""


class ContactRefiner:
    """Per-hand precomputation (link primitives, finger membership) for :meth:`refine`."""

    def __init__(self, hand: HandModel, config: RefineConfig | None = None) -> None:
        self.hand = hand
        self.cfg = config or RefineConfig()
        self.kin = hand.kinematics(torch.float32)
        names = hand.link_names
        finger_of_link = {}
        parent = {j.child: j for j in hand.joints}
        for f, tip in enumerate(hand.fingertips):
            node = tip
            while node != hand.palm_link and node in parent:
                finger_of_link[node] = f
                node = parent[node].parent
        rows = []
        for i, lk in enumerate(hand.links):
            p = lk.primitive
            if p.code in (BOX, CYLINDER, SPHERE) and lk.name in finger_of_link:
                rows.append((i, finger_of_link[lk.name], p))
        self.link_index = torch.tensor([r[0] for r in rows], dtype=torch.long)
        self.link_finger = torch.tensor([r[1] for r in rows], dtype=torch.long)
        self.T_link_prim = torch.tensor(
            np.stack([r[2].T_link_prim for r in rows]) if rows else np.zeros((0, 4, 4)), dtype=torch.float32
        )
        self.code = torch.tensor([r[2].code for r in rows], dtype=torch.long)
        self.size = torch.tensor(
            np.stack([r[2].size for r in rows]) if rows else np.zeros((0, 3)), dtype=torch.float32
        )
        # (n_fingers, D): the flex DoF each finger opens
        n_f = len(hand.fingertips)
        self.finger_dofs = torch.zeros(n_f, hand.dof)
        for f, dofs in enumerate(hand.finger_dofs):
            for d in dofs:
                if hand.closing_direction[d] != 0:
                    self.finger_dofs[f, d] = 1.0
        self._span = torch.tensor((hand.upper - hand.lower) * hand.closing_direction, dtype=torch.float32)
        self._lower = torch.tensor(hand.lower, dtype=torch.float32)
        self._upper = torch.tensor(hand.upper, dtype=torch.float32)
        assert len(names) == len(hand.links)

    def depth(self, q: torch.Tensor, points_wrist: torch.Tensor) -> torch.Tensor:
        """(B, D) q, (B, N, 3) object points in the wrist frame -> (B, n_fingers) deepest penetration (m)."""
        B = q.shape[0]
        n_f = self.finger_dofs.shape[0]
        if len(self.link_index) == 0:
            return torch.zeros(B, n_f)
        poses = self.kin.link_poses(q)[:, self.link_index]  # (B, L, 4, 4)
        T = poses @ self.T_link_prim  # (B, L, 4, 4) primitive frames in the wrist frame
        R, t = T[..., :3, :3], T[..., :3, 3]
        local = torch.einsum("blji,blnj->blni", R, points_wrist[:, None] - t[:, :, None])  # (B, L, N, 3)
        half = self.size / 2
        d = torch.full(local.shape[:3], -1.0)
        box = self.code == BOX
        if box.any():
            inside = half[box][None, :, None, :] - local[:, box].abs()  # (B, Lb, N, 3) > 0 inside per axis
            d[:, box] = inside.min(dim=-1).values
        cyl = self.code == CYLINDER
        if cyl.any():
            length, radius = self.size[cyl, 0], self.size[cyl, 1]
            lc = local[:, cyl]
            radial = radius[None, :, None] - lc[..., :2].norm(dim=-1)
            axial = length[None, :, None] / 2 - lc[..., 2].abs()
            d[:, cyl] = torch.minimum(radial, axial)
        sph = self.code == SPHERE
        if sph.any():
            d[:, sph] = self.size[sph, 0][None, :, None] - local[:, sph].norm(dim=-1)
        per_link = d.max(dim=-1).values.clamp_min(0.0)  # (B, L) deepest point inside each link
        out = torch.zeros(B, n_f)
        return out.scatter_reduce(1, self.link_finger[None].expand(B, -1), per_link, reduce="amax")

    @torch.no_grad()
    def refine(self, q: np.ndarray, T_object_wrist: np.ndarray, points: np.ndarray) -> np.ndarray:
        """(B, D) q, (B, 4, 4) wrist poses, (N, 3) object points (object frame) -> refined (B, D) q."""
        cfg = self.cfg
        qt = torch.as_tensor(np.atleast_2d(q), dtype=torch.float32).clone()
        q0 = qt.clone()
        T = torch.as_tensor(np.asarray(T_object_wrist, dtype=np.float32).reshape(-1, 4, 4))
        P = torch.as_tensor(np.asarray(points, dtype=np.float32))
        pw = torch.einsum("bji,bnj->bni", T[:, :3, :3], P[None] - T[:, None, :3, 3])  # (B, N, 3)
        B, n_f = qt.shape[0], self.finger_dofs.shape[0]
        step = torch.full((B, n_f), cfg.step)
        last = torch.zeros(B, n_f)  # last move per finger: +1 closed, -1 opened, 0 none
        budget = cfg.max_close * torch.ones(B, n_f)  # closing allowed past the prediction
        for _ in range(cfg.max_iters):
            depth = self.depth(qt, pw)  # (B, n_f)
            move = torch.zeros(B, n_f)
            move[depth > cfg.tolerance] = -1.0
            if cfg.close:
                closing = (depth <= cfg.min_depth) & (budget > 1e-6)
                move[closing] = 1.0
            if not move.any():
                break
            turned = (move != 0) & (last != 0) & (move != last)
            step = torch.where(turned, step / 2, step)
            amount = move * step
            budget = budget - amount.clamp_min(0.0)
            qt = qt + (amount @ self.finger_dofs) * self._span
            qt = torch.maximum(torch.minimum(qt, self._upper), self._lower)
            last = torch.where(move != 0, move, last)
        # never close past the prediction by more than max_close (also for fingers that turned)
        limit = q0 + cfg.max_close * self._span.abs() * torch.sign(self._span)
        over = (qt - limit) * torch.sign(self._span) > 0
        qt = torch.where(over, limit, qt)
        return qt.double().numpy()
