"""Batched hand kinematics on pytorch-kinematics: FK, fingertip Jacobians, KAL weights.

The pytorch-kinematics chain is built directly from our parsed joints (not from URDF text), so origins keep
full float64 precision, and mimic followers — which pytorch-kinematics does not know — are handled by a
linear map from the independent DoF vector ``q`` (D,) to all movable joints ``q_full = A q + b``. Jacobians
with respect to ``q`` are ``J_full @ A``, so a mimic leader accounts for its followers' motion.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pytorch_kinematics as pk
import torch
from pytorch_kinematics import frame as pk_frame
from pytorch_kinematics import transforms as pk_tf

from ..errors import ArrayShapeError
from ._types import Joint

# Row weights lambda_r of the KAL weights: translation rows 1.0, rotation rows 0.05 (paper, Sec. III-E).
KAL_LAMBDA = (1.0, 1.0, 1.0, 0.05, 0.05, 0.05)
KAL_LENGTH_UNIT = 0.01
"""m: the Jacobian's translation rows are expressed in this unit (centimetres) before weighting. The paper's
lambda_trans = 1 >> lambda_rot = 0.05 means fingertip displacement should dominate; in metres a joint moves a
fingertip ~0.03-0.1 m per radian (J^2 ~ 1e-3), so the 0.05-weighted unit rotation rows would swamp it and
every joint would weigh about the same. In centimetres a proximal joint (lever ~10 cm) weighs many times a
distal one (~2.5 cm), which is what the loss is for."""


def _build_chain(joints: Sequence[Joint], root_link: str) -> pk.Chain:
    children: dict[str, list[Joint]] = {}
    for j in joints:
        children.setdefault(j.parent, []).append(j)

    def make(link: str, joint: Joint | None) -> pk_frame.Frame:
        if joint is None:
            pj = pk_frame.Joint(name=f"{link}__root", dtype=torch.float64)
        else:
            offset = pk_tf.Transform3d(
                matrix=torch.tensor(joint.T_parent_joint, dtype=torch.float64), dtype=torch.float64
            )
            jtype = {"revolute": "revolute", "continuous": "revolute", "prismatic": "prismatic"}.get(
                joint.type, "fixed"
            )
            axis = tuple(float(a) for a in joint.axis) if joint.movable else (0.0, 0.0, 1.0)
            pj = pk_frame.Joint(
                name=joint.name,
                offset=offset,
                joint_type=jtype,
                axis=axis,
                dtype=torch.float64,
                limits=(joint.lower, joint.upper) if joint.movable else None,
            )
        fr = pk_frame.Frame(name=link, link=pk_frame.Link(name=link), joint=pj)
        fr.children = [make(c.child, c) for c in children.get(link, [])]
        return fr

    return pk.Chain(make(root_link, None), dtype=torch.float64)


class HandKinematics:
    """FK and Jacobians of one hand in its wrist frame, batched over configurations.

    Args:
        joints: every joint of the hand below the wrist link (file order).
        wrist_link: the root frame of all results.
        link_names: the order of links in :meth:`link_poses`.
        dof_names: the independent DoF, the order of ``q``.
        A, b: (n_movable, D) and (n_movable,): all movable joints' values from ``q``.
        movable_names: (n_movable,) names of all movable joints, rows of ``A``.
        tip_links, tip_points: fingertip links and (n_tips, 3) the tip point in each tip link's frame.
        dtype: torch.float32 or torch.float64.
    """

    def __init__(
        self,
        joints: Sequence[Joint],
        wrist_link: str,
        link_names: Sequence[str],
        dof_names: Sequence[str],
        A: np.ndarray,
        b: np.ndarray,
        movable_names: Sequence[str],
        tip_links: Sequence[str],
        tip_points: np.ndarray,
        dtype: torch.dtype = torch.float32,
    ) -> None:
        self.dtype = dtype
        self.dof = len(dof_names)
        self.link_names = tuple(link_names)
        self.tip_links = tuple(tip_links)
        chain = _build_chain(joints, wrist_link)
        self.chain = chain.to(dtype=dtype)
        pk_names = self.chain.get_joint_parameter_names()
        mov_index = {n: i for i, n in enumerate(movable_names)}
        # (n_pk, D) map from q to pytorch-kinematics' joint order.
        self._A = torch.tensor(
            np.stack([A[mov_index[n]] for n in pk_names]) if pk_names else np.zeros((0, self.dof)),
            dtype=dtype,
        )
        self._b = torch.tensor(np.array([b[mov_index[n]] for n in pk_names]), dtype=dtype)
        self._frame_idx = self.chain.get_frame_indices(*self.link_names)
        # Per pytorch-kinematics joint: the frame whose pose is the joint frame after its motion (its child
        # link), its type and axis; per tip: which joints lie on the path wrist -> tip.
        by_name = {j.name: j for j in joints}
        parent_joint = {j.child: j for j in joints}
        self._joint_frame_idx = (
            self.chain.get_frame_indices(*[by_name[n].child for n in pk_names])
            if pk_names
            else torch.zeros(0, dtype=torch.long)
        )
        self._joint_axis = torch.tensor(
            np.array([by_name[n].axis for n in pk_names]).reshape(-1, 3), dtype=dtype
        )
        self._joint_revolute = torch.tensor(
            [by_name[n].type != "prismatic" for n in pk_names], dtype=torch.bool
        )
        on_path = np.zeros((len(self.tip_links), len(pk_names)))
        for t, tip in enumerate(self.tip_links):
            node = tip
            while node in parent_joint:
                j = parent_joint[node]
                if j.name in pk_names:
                    on_path[t, pk_names.index(j.name)] = 1.0
                node = j.parent
        self._on_path = torch.tensor(on_path, dtype=dtype)
        self._tip_idx = self.chain.get_frame_indices(*self.tip_links) if self.tip_links else None
        self._tip_points = torch.tensor(np.asarray(tip_points), dtype=dtype).reshape(-1, 3)

    # ------------------------------------------------------------------------------------------------
    def full_q(self, q: torch.Tensor) -> torch.Tensor:
        """(B, D) independent DoF -> (B, n_pk) joint values in pytorch-kinematics' order."""
        return q @ self._A.T + self._b

    def _as_batch(self, q: torch.Tensor | np.ndarray) -> torch.Tensor:
        """(D,) or (B, D) -> (B, D) in this kinematics' dtype; any other shape is an :class:`ArrayShapeError`."""
        qt = torch.as_tensor(q, dtype=self.dtype)
        shape = tuple(qt.shape)
        if qt.ndim == 1:
            qt = qt[None]
        if qt.ndim != 2 or qt.shape[-1] != self.dof:
            raise ArrayShapeError(
                f"q has shape {shape}, the hand has {self.dof} DoF",
                fix=f"pass q of shape ({self.dof},) or (B, {self.dof}): one value per independent joint, in the "
                "order of HandModel.dof_names",
            )
        return qt

    def link_poses(self, q: torch.Tensor | np.ndarray) -> torch.Tensor:
        """(B, D) -> (B, n_links, 4, 4): every link's pose in the wrist frame (order: ``link_names``)."""
        qt = self._as_batch(q)
        mats = self.chain.forward_kinematics_tensor(self.full_q(qt))  # (n_frames, B, 4, 4)
        return mats[self._frame_idx].transpose(0, 1)

    def _tips(self, mats: torch.Tensor) -> torch.Tensor:
        """(n_frames, B, 4, 4) -> (B, n_tips, 3) tip points in the wrist frame."""
        assert self._tip_idx is not None
        T = mats[self._tip_idx].transpose(0, 1)
        return torch.einsum("btij,tj->bti", T[..., :3, :3], self._tip_points) + T[..., :3, 3]

    def tip_positions(self, q: torch.Tensor | np.ndarray) -> torch.Tensor:
        """(B, D) -> (B, n_tips, 3): the fingertip points in the wrist frame."""
        qt = self._as_batch(q)
        return self._tips(self.chain.forward_kinematics_tensor(self.full_q(qt)))

    def tip_jacobians(self, q: torch.Tensor | np.ndarray) -> torch.Tensor:
        """(B, D) -> (B, n_tips, 6, D) geometric Jacobians of the tip points (rows vx vy vz wx wy wz) in the
        wrist frame, with respect to the independent DoF (zero columns for joints off a finger).

        One FK pass gives every joint frame; a revolute column is ``[a x (p_tip - o); a]``, a prismatic one
        ``[a; 0]`` (a: the joint axis in the wrist frame, o: the joint origin)."""
        qt = self._as_batch(q)
        mats = self.chain.forward_kinematics_tensor(self.full_q(qt))
        p_tip = self._tips(mats)  # (B, T, 3)
        Tj = mats[self._joint_frame_idx].transpose(0, 1)  # (B, n_pk, 4, 4)
        axis = torch.einsum("bnij,nj->bni", Tj[..., :3, :3], self._joint_axis)  # (B, n_pk, 3)
        origin = Tj[..., :3, 3]
        lever = p_tip[:, :, None, :] - origin[:, None, :, :]  # (B, T, n_pk, 3)
        a = axis[:, None].expand_as(lever)
        rev = self._joint_revolute[None, None, :, None]
        v = torch.where(rev, torch.cross(a, lever, dim=-1), a)
        w = torch.where(rev, a, torch.zeros_like(a))
        J = torch.cat([v, w], dim=-1) * self._on_path[None, :, :, None]  # (B, T, n_pk, 6)
        return J.transpose(-1, -2) @ self._A  # (B, T, 6, D)

    def kal_weights(self, q: torch.Tensor | np.ndarray, floor: float = 1e-3) -> torch.Tensor:
        """(B, D) -> (B, D) KAL weights ``w_j = sum_tips sum_r lambda_r J_rj^2`` (translation rows in cm),
        normalised to mean 1 per configuration. Joints that move no fingertip get ``floor`` times the mean before normalising."""
        J = self.tip_jacobians(q)
        unit = torch.tensor([1 / KAL_LENGTH_UNIT] * 3 + [1.0] * 3, dtype=self.dtype)
        J = J * unit[None, None, :, None]  # translation rows in centimetres (KAL_LENGTH_UNIT)
        lam = torch.tensor(KAL_LAMBDA, dtype=self.dtype)
        w = torch.einsum("btrd,r->bd", J * J, lam)
        w = torch.maximum(w, floor * w.mean(dim=1, keepdim=True).clamp_min(1e-12))
        return w / w.mean(dim=1, keepdim=True)
