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
    max_iters: int = 32
    tolerance: float = 0.002
    """m: points this far inside a link primitive are allowed (the hold test allows 5 mm)."""
    min_depth: float = 0.0
    """m: a finger closes until an object point lies deeper than this in one of its links."""
    close: bool = True
    """Also close fingers that do not touch the object (else only open penetrating ones)."""
    max_close: float = 0.4
    """Fraction of the range a finger may close past the prediction."""


CHUNK = 32
"""Grasps refined together."""


class PointClusters:
    """B point clouds of N points grouped into clusters by the voxels of item 0. Made for the same cloud
    in B rigidly moved frames (then the clusters are tight in every item); correct for any batch."""

    def __init__(self, points: torch.Tensor, voxel: float = 0.015) -> None:
        cell = torch.floor(points[0] / voxel).long()
        cell = cell - cell.min(dim=0).values
        span = int(cell.max()) + 1
        key = (cell[:, 0] * span + cell[:, 1]) * span + cell[:, 2]  # 1-D unique is far cheaper than dim=0
        _, cluster = torch.unique(key, return_inverse=True)  # (N,) cluster per point
        C = int(cluster.max()) + 1
        self.order = torch.argsort(cluster, stable=True)
        """(N,) point indices sorted by cluster."""
        self.count = torch.bincount(cluster, minlength=C)
        self.start = torch.cumsum(self.count, 0) - self.count
        """(C,) where each cluster's points begin in ``order``."""
        sums = torch.zeros(points.shape[0], C, 3).index_add_(1, cluster, points)
        self.centres = sums / self.count[None, :, None]  # (B, C, 3)
        offsets = (points - self.centres[:, cluster]).norm(dim=-1)  # (B, N)
        self.radius = torch.zeros(points.shape[0], C).scatter_reduce(
            1, cluster[None].expand_as(offsets), offsets, reduce="amax"
        )
        """(B, C) bounding radius of each cluster (the same in every item for rigid copies; correct, if
        loose, for any other batch)."""


class ContactRefiner:
    """Per-hand precomputation (link primitives, finger membership) for :meth:`refine`."""

    def __init__(self, hand: HandModel, config: RefineConfig | None = None) -> None:
        self.hand = hand
        self.cfg = config or RefineConfig()
        self.kin = hand.kinematics(torch.float32)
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
        self.radius = torch.tensor(
            [_bounding_radius(r[2].code, r[2].size) for r in rows], dtype=torch.float32
        )
        """(L,) m: radius of each primitive's bounding sphere about its centre (points outside cannot be in)."""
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

    def depth(
        self,
        q: torch.Tensor,
        points_wrist: torch.Tensor,
        clusters: PointClusters | None = None,
        fingers: torch.Tensor | None = None,
    ) -> torch.Tensor:
        """(B, D) q, (B, N, 3) object points in the wrist frame -> (B, n_fingers) deepest penetration (m).

        Points are grouped into voxel clusters (pass ``clusters`` to reuse them across calls); a
        bounding-sphere test between link primitives and clusters picks the few (link, point) pairs that
        can overlap, and only those get the exact point-in-primitive test. ``fingers`` (B, n_fingers) bool
        restricts the work to those fingers (the others read 0)."""
        B = q.shape[0]
        n_f, L = self.finger_dofs.shape[0], len(self.link_index)
        if L == 0:
            return torch.zeros(B, n_f)
        cl = clusters or PointClusters(points_wrist)
        poses = self.kin.link_poses(q)[:, self.link_index]  # (B, L, 4, 4)
        T = poses @ self.T_link_prim  # (B, L, 4, 4) primitive frames in the wrist frame
        R, t = T[..., :3, :3], T[..., :3, 3]
        # matmul-based distances carry ~1e-5 m of rounding: pad by 1 mm, the exact test decides
        reach = self.radius[None, :, None] + cl.radius[:, None, :] + 1e-3
        near = torch.cdist(t, cl.centres) < reach  # (B, L, C)
        if fingers is not None:
            near &= fingers[:, self.link_finger][:, :, None]
        b, lk, c = near.nonzero(as_tuple=True)  # (link, cluster) pairs
        per_link = torch.zeros(B * L)
        if len(b):
            count = cl.count[c]
            pair = torch.repeat_interleave(torch.arange(len(c)), count)
            first = torch.cumsum(count, 0) - count
            n = cl.order[(cl.start[c] - first).repeat_interleave(count) + torch.arange(int(count.sum()))]
            flat = (b * L + lk)[pair]  # flat (item, link) index; index_select beats advanced indexing
            offset = points_wrist.reshape(-1, 3).index_select(0, b[pair] * points_wrist.shape[1] + n)
            offset = offset - t.reshape(-1, 3).index_select(0, flat)
            lk = lk[pair]
            keep = (offset.square().sum(-1) < self.radius.index_select(0, lk).square()).nonzero().squeeze(1)
            flat, offset, lk = flat[keep], offset[keep], lk[keep]  # points inside the bounding spheres
            local = torch.bmm(offset[:, None, :], R.reshape(-1, 3, 3).index_select(0, flat))[
                :, 0
            ]  # R^T (p - t)
            d = self._inside_depth(lk, local)
            per_link = per_link.scatter_reduce(0, flat, d.clamp_min(0.0), reduce="amax")
        out = torch.zeros(B, n_f)
        return out.scatter_reduce(1, self.link_finger[None].expand(B, -1), per_link.view(B, L), reduce="amax")

    def _inside_depth(self, link: torch.Tensor, local: torch.Tensor) -> torch.Tensor:
        """(K,) primitive indices, (K, 3) points in those primitives' frames -> (K,) signed depth inside
        (> 0: inside, the distance to the nearest face for boxes and cylinders)."""
        code, size = self.code.index_select(0, link), self.size.index_select(0, link)
        box = (size / 2 - local.abs()).min(dim=-1).values
        cyl = torch.minimum(size[:, 1] - local[:, :2].norm(dim=-1), size[:, 0] / 2 - local[:, 2].abs())
        sph = size[:, 0] - local.norm(dim=-1)
        none = torch.full_like(box, -1.0)
        return torch.where(
            code == BOX, box, torch.where(code == CYLINDER, cyl, torch.where(code == SPHERE, sph, none))
        )

    @torch.no_grad()
    def refine(self, q: np.ndarray, T_object_wrist: np.ndarray, points: np.ndarray) -> np.ndarray:
        """(B, D) q, (B, 4, 4) wrist poses, (N, 3) object points (object frame) -> refined (B, D) q."""
        q = np.atleast_2d(q)
        T = np.asarray(T_object_wrist).reshape(-1, 4, 4)
        if len(q) <= CHUNK:
            return self._refine(q, T, points)
        # chunks keep the (link, point) working set in cache: 2x faster per grasp than one big batch here
        return np.concatenate(
            [self._refine(q[i : i + CHUNK], T[i : i + CHUNK], points) for i in range(0, len(q), CHUNK)]
        )

    def _refine(self, q: np.ndarray, T_object_wrist: np.ndarray, points: np.ndarray) -> np.ndarray:
        cfg = self.cfg
        qt = torch.as_tensor(np.atleast_2d(q), dtype=torch.float32).clone()
        q0 = qt.clone()
        T = torch.as_tensor(np.asarray(T_object_wrist, dtype=np.float32).reshape(-1, 4, 4))
        P = torch.as_tensor(np.asarray(points, dtype=np.float32))
        pw = torch.einsum("bji,bnj->bni", T[:, :3, :3], P[None] - T[:, None, :3, 3])  # (B, N, 3)
        B, n_f = qt.shape[0], self.finger_dofs.shape[0]
        clusters = PointClusters(pw)
        step = torch.full((B, n_f), cfg.step)
        last = torch.zeros(B, n_f)  # last move per finger: +1 closed, -1 opened, 0 none
        budget = cfg.max_close * torch.ones(B, n_f)  # closing allowed past the prediction
        depth = self.depth(qt, pw, clusters)  # (B, n_f)
        amount = torch.zeros(B, n_f)
        for it in range(cfg.max_iters):
            if it:  # only fingers whose joints just moved can change depth
                changed = ((amount @ self.finger_dofs) != 0).float() @ self.finger_dofs.T > 0  # (B, n_f)
                depth = torch.where(changed, self.depth(qt, pw, clusters, changed), depth)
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
        return np.clip(qt.double().numpy(), self.hand.lower, self.hand.upper)  # float32 rounding


def _bounding_radius(code: int, size: np.ndarray) -> float:
    """Radius of the sphere about a primitive's centre that contains it (box: full extents; cylinder:
    length, radius; sphere: radius)."""
    if code == BOX:
        return float(np.linalg.norm(np.asarray(size) / 2))
    if code == CYLINDER:
        return float(np.hypot(size[0] / 2, size[1]))
    return float(size[0])
