"""The data a run trains on: the train / val splits, the per-hand table (tokens, ground-truth eigengrasps),
KAL weights at the ground truth, and the batches of one step."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from torch import Tensor

from ..data import AugmentConfig, GraspSet, augment_pose, eigengrasps, load_grasps
from ..errors import DataError
from ..hand import HandBatch, HandModel, hand_batch, load_hand
from .config import TrainConfig

StepInputs = tuple[
    HandBatch, Tensor, Tensor, Tensor, Tensor, Tensor, Tensor, Tensor, Tensor | None, Tensor, Tensor | None
]
"""The arguments of :meth:`~machagrasp.training.step.TrainStep.forward`."""


def load_splits(cfg: TrainConfig) -> tuple[GraspSet, GraspSet, GraspSet]:
    """(every grasp of the run's hands, the training split, the validation split)."""
    grasps = load_grasps(list(cfg.data), robust_only=cfg.robust_only)
    if cfg.hands:
        grasps = grasps.only_hands(cfg.hands)
    train = grasps.split("train", cfg.split_seed)
    val = grasps.split("val", cfg.split_seed)
    if len(train) == 0 or len(val) == 0:
        raise DataError(f"{len(train)} training and {len(val)} validation grasps", fix="synthesise more")
    return grasps, train, val


@dataclass(eq=False)
class HandTable:
    """Per-hand tensors, indexed by the data set's hand index."""

    models: list[HandModel]
    batch: HandBatch
    """(H, ...) tokens and graph, padded."""
    E_star: Tensor
    """(H, K, D_max) ground-truth eigengrasps (whitened, uncentred PCA of the training articulations)."""
    explained: list[list[float]]


def build_hand_table(grasps: GraspSet, train: GraspSet, k: int, d_max: int) -> HandTable:
    """Load the data set's hands (checking that their URDFs did not change) and their ``k`` eigengrasps."""
    models = [load_hand(h["source"]) for h in grasps.hands]
    for m, h in zip(models, grasps.hands):
        if m.urdf_hash != h["urdf_hash"]:
            raise DataError(
                f"hand {h['name']} changed since the data was synthesised",
                source=h["source"],
                fix="retrain on data synthesised with this URDF",
            )
    E_star = torch.zeros(len(models), k, d_max)
    explained = []
    for i, m in enumerate(models):
        q = train.q[train.hand_index == i, : m.dof]
        if len(q) < 2:
            raise DataError(f"no training grasps for {m.name}", fix="check --hands and the data sets")
        E, ex = eigengrasps(q, k)
        E_star[i, :, : m.dof] = torch.from_numpy(E).float()
        explained.append([round(float(x), 4) for x in ex])
    return HandTable(models, hand_batch(models, d_max), E_star, explained)


def kal_weight_table(grasps: GraspSet, hands: HandTable, d_max: int) -> Tensor:
    """(G, D_max) KAL weights at each grasp's ground-truth q (zero beyond the DoF)."""
    w = torch.zeros(len(grasps), d_max)
    for i, hand in enumerate(hands.models):
        sel = np.nonzero(grasps.hand_index == i)[0]
        kin = hand.kinematics(torch.float64)
        for start in range(0, len(sel), 2048):
            idx = sel[start : start + 2048]
            w[idx, : hand.dof] = kin.kal_weights(torch.from_numpy(grasps.q[idx, : hand.dof])).float()
    return w


def split_tensors(s: GraspSet, hands: HandTable, d_max: int) -> dict[str, Tensor]:
    """A split as tensors: ``hand``, ``obj`` (indices), ``t``, ``R`` (wrist pose), ``q`` and KAL ``w``."""
    return {
        "hand": torch.from_numpy(s.hand_index),
        "obj": torch.from_numpy(s.object_index),
        "t": torch.from_numpy(s.T_object_wrist[:, :3, 3]).float(),
        "R": torch.from_numpy(s.T_object_wrist[:, :3, :3]).float(),
        "q": torch.from_numpy(s.q[:, :d_max]).float(),
        "w": kal_weight_table(s, hands, d_max),
    }


@dataclass(eq=False)
class BatchMaker:
    """Turns sample indices of a split into the inputs of one training step."""

    hands: HandTable
    feats: Tensor
    """(n_obj, A, F) cached object features, one per bank rotation."""
    bank: Tensor
    """(A, 3, 3) the augmentation rotations; entry 0 is the identity."""
    aug: AugmentConfig
    gen: torch.Generator
    """Draws the rotations and the pose / articulation noise (its state is part of the resume state)."""
    points: Tensor | None = None
    """(n_obj, P, 3) the objects' surface points for a model that sees them in the wrist frame, else None."""
    geometry_points: Tensor | None = None
    """(n_obj, Pg, 3) the surface points the penetration and contact terms test, else None."""

    def __call__(self, data: dict[str, Tensor], idx: Tensor, augment: bool) -> StepInputs:
        """The batch ``idx`` of ``data``: augmented (a random bank rotation and noise) or clean."""
        d_max = self.hands.E_star.shape[2]
        uniq, inv = torch.unique(data["hand"][idx], return_inverse=True)
        hb = self.hands.batch.index(uniq)
        if augment:
            a = torch.randint(0, len(self.bank), (len(idx),), generator=self.gen)
            t, R, q = augment_pose(
                self.bank[a], data["t"][idx], data["R"][idx], data["q"][idx], self.aug, self.gen
            )
            q = q * (torch.arange(d_max)[None] < hb.dof[inv][:, None])
        else:
            a = torch.zeros(len(idx), dtype=torch.long)
            t, R, q = data["t"][idx], data["R"][idx], data["q"][idx]
        f = self.feats[data["obj"][idx], a]
        pts = geo = None
        if self.points is not None:  # turned with the object, as the wrist pose was
            pts = torch.einsum("bij,bnj->bni", self.bank[a], self.points[data["obj"][idx]])
        if self.geometry_points is not None:
            geo = torch.einsum("bij,bnj->bni", self.bank[a], self.geometry_points[data["obj"][idx]])
        return hb, inv, self.hands.E_star[uniq], f, t, R, q, data["w"][idx], pts, uniq, geo


@dataclass(eq=False)
class HandGeometry:
    """A hand's collision primitives for the penetration and contact terms."""

    kinematics: Any
    """The hand's :class:`~machagrasp.hand.HandKinematics` (float32)."""
    link_index: Tensor
    """(L,) the links with a box, cylinder or sphere primitive, into ``kinematics.link_poses``."""
    T_link_prim: Tensor
    """(L, 4, 4) each primitive's pose in its link's frame."""
    code: Tensor
    """(L,) primitive codes."""
    size: Tensor
    """(L, 3) primitive sizes (zero-padded)."""


def hand_geometry(models: list[HandModel]) -> list[HandGeometry]:
    """Each hand's :class:`HandGeometry`, in the hand table's order."""
    from ..hand import BOX, CYLINDER, SPHERE

    out = []
    for hand in models:
        rows = [
            (i, lk.primitive)
            for i, lk in enumerate(hand.links)
            if lk.primitive.code in (BOX, CYLINDER, SPHERE)
        ]
        size = torch.zeros(len(rows), 3)
        for k, (_, prim) in enumerate(rows):
            v = torch.as_tensor(np.asarray(prim.size, dtype=np.float32))
            size[k, : len(v)] = v
        out.append(
            HandGeometry(
                hand.kinematics(torch.float32),
                torch.tensor([i for i, _ in rows], dtype=torch.long),
                torch.from_numpy(np.stack([np.asarray(p.T_link_prim) for _, p in rows]).astype(np.float32)),
                torch.tensor([p.code for _, p in rows], dtype=torch.long),
                size,
            )
        )
    return out
