"""The paper's per-joint tokens and the kinematic-graph matrices of the EmbodimentTransformer.

One token per non-root joint (every joint below the wrist link, fixed joints included), in URDF order::

    [ lower, upper | roll, pitch, yaw, x, y, z (origin) | ax, ay, az | parent primitive (10) | child primitive (10) ]
    primitive = [ code, roll, pitch, yaw, x, y, z, s0, s1, s2 ]   code 0 box, 1 cylinder, 2 sphere, 3 dummy

Fixed joints have limits (0, 0) and axis (0, 0, 0); continuous joints (-pi, pi).

Each token also has a **sign** ``s`` (:func:`joint_signs`), the writing that makes the joint canonical: a URDF
may write a joint with axis ``a`` and limits ``[lo, hi]`` or, for the same motion, with ``-a`` and
``[-hi, -lo]``; the joint written with ``s * a`` and ``s * [lo, hi]`` is the same whichever the URDF chose.
A flex joint's sign makes it close towards its upper limit, a mimic follower's follows its leader's and the
coupling's sign, and any other joint's points its axis (in the wrist frame at q = 0) along the first of three
hand references it is not nearly perpendicular to: the approach axis, then two directions across it. A model
built with ``canonical_signs`` (:class:`machagrasp.model.MorphologyConfig`) reads the canonical tokens and
multiplies each DoF of its eigengrasps by the sign, so that its articulation does not depend on the writing.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import torch

from ..errors import ConfigError
from ..geometry import matrix_to_rpy
from ._types import Primitive

TOKEN_DIM = 31
D_MAX = 24
"""Default padding of the DoF axis (the paper's D_max; the real shadowhand has 24)."""


def primitive_code(p: Primitive) -> np.ndarray:
    """(10,) ``[code, r, p, y, x, y, z, s0, s1, s2]``; the dummy is ``[3, 0, ..., 0]``."""
    if p.code == 3:
        return np.array([3.0] + [0.0] * 9)
    return np.concatenate(
        [[float(p.code)], matrix_to_rpy(p.T_link_prim[:3, :3]), p.T_link_prim[:3, 3], p.size]
    )


@dataclass(frozen=True, eq=False)
class HandTokens:
    """Tokens and graph of one hand (numpy). M = number of token joints, D = DoF."""

    joint_names: tuple[str, ...]
    """(M,) the joint of each token, URDF order."""
    tokens: np.ndarray
    """(M, 31) float32."""
    spd: np.ndarray
    """(M, M) int64 undirected shortest-path hops between joints in the kinematic tree (0 on the diagonal)."""
    anc: np.ndarray
    """(M, M) int64: ``h >= 1`` if joint j is an ancestor of joint i (h hops up), 0 on the diagonal, -1
    otherwise. The descendant matrix is ``anc.T``."""
    dof_index: np.ndarray
    """(M,) int64 index of the token's joint in q, -1 for fixed joints and mimic followers. rho = dof_index >= 0."""
    dof: int
    signs: np.ndarray
    """(M,) float32 +1 / -1: the writing that makes each joint canonical (see the module; +1 if fixed)."""

    @property
    def movable_mask(self) -> np.ndarray:
        """(M,) bool, the paper's rho."""
        return self.dof_index >= 0


def hand_tokens(hand) -> HandTokens:  # hand: HandModel
    links = {lk.name: lk for lk in hand.links}
    joints = hand.joints
    dof_idx = {n: i for i, n in enumerate(hand.dof_names)}
    rows = []
    for j in joints:
        rows.append(
            np.concatenate(
                [
                    [j.lower, j.upper],
                    j.origin_rpy,
                    j.origin_xyz,
                    j.axis,
                    primitive_code(links[j.parent].primitive),
                    primitive_code(links[j.child].primitive),
                ]
            )
        )
    tokens = np.array(rows, dtype=np.float32).reshape(len(joints), TOKEN_DIM)
    # Each joint <-> its child link; graph distances are link-tree distances between child links.
    parent_of = {j.child: j.parent for j in joints}

    def chain_up(link: str) -> list[str]:
        out = [link]
        while out[-1] in parent_of:
            out.append(parent_of[out[-1]])
        return out

    ups = [chain_up(j.child) for j in joints]
    M = len(joints)
    spd = np.zeros((M, M), dtype=np.int64)
    anc = np.full((M, M), -1, dtype=np.int64)
    for i in range(M):
        pos_i = {lk: k for k, lk in enumerate(ups[i])}
        for k in range(M):
            # lowest common ancestor: first link on k's chain that is on i's chain
            for hk, lk in enumerate(ups[k]):
                if lk in pos_i:
                    hi = pos_i[lk]
                    spd[i, k] = hi + hk
                    if hk == 0:  # joint k's child link is on i's chain: k is i's ancestor (or i itself)
                        anc[i, k] = hi
                    break
    dof_index = np.array([dof_idx.get(j.name, -1) for j in joints], dtype=np.int64)
    return HandTokens(tuple(j.name for j in joints), tokens, spd, anc, dof_index, hand.dof, joint_signs(hand))


PERPENDICULAR = 0.3
"""|cos| below which a joint axis counts as perpendicular to a reference (one of three orthonormal references
always exceeds 1/sqrt(3))."""


def joint_signs(hand) -> np.ndarray:  # hand: HandModel
    """(M,) float32 the canonical writing's sign of each token joint (see the module)."""
    joints = hand.joints
    by_child = {j.child: j for j in joints}
    poses: dict[str, np.ndarray] = {}

    def pose(link: str) -> np.ndarray:  # the link's frame in the URDF root's frame at q = 0
        if link not in poses:
            j = by_child.get(link)
            poses[link] = np.eye(4) if j is None else pose(j.parent) @ j.T_parent_joint
        return poses[link]

    R_wrist = np.linalg.inv(hand.T_base_wrist)[:3, :3]
    r1 = np.asarray(hand.approach_axis, dtype=np.float64)
    e = np.eye(3)[int(np.argmin(np.abs(r1)))]
    r2 = e - (e @ r1) * r1
    r2 /= np.linalg.norm(r2)
    references = (r1, r2, np.cross(r1, r2))
    dof_sign = {n: 1.0 for n in hand.dof_names}
    for d, n in enumerate(hand.dof_names):
        if hand.closing_direction[d] != 0:
            dof_sign[n] = float(np.sign(hand.closing_direction[d]))
    movable_row = {n: i for i, n in enumerate(hand.movable_names)}
    out = np.ones(len(joints), dtype=np.float32)
    for k, j in enumerate(joints):
        if not j.movable:
            continue
        if j.mimic is not None:  # follows a DoF: its sign times the coupling's
            row = hand.mimic_A[movable_row[j.name]]
            d = int(np.argmax(np.abs(row)))
            out[k] = dof_sign[hand.dof_names[d]] * (1.0 if row[d] >= 0 else -1.0)
            continue
        d = hand.dof_names.index(j.name)
        if hand.closing_direction[d] == 0:
            axis = R_wrist @ pose(j.child)[:3, :3] @ np.asarray(j.axis, dtype=np.float64)
            cos = next((c for c in (axis @ r for r in references) if abs(c) > PERPENDICULAR), 1.0)
            dof_sign[j.name] = 1.0 if cos >= 0 else -1.0
        out[k] = dof_sign[j.name]
    return out


@dataclass(frozen=True, eq=False)
class HandBatch:
    """A padded batch of B hands (torch). M = max tokens, D = ``d_max``."""

    tokens: torch.Tensor
    """(B, M, 31) float, zero at padding."""
    pad_mask: torch.Tensor
    """(B, M) bool, True at padding (PyTorch key_padding_mask convention)."""
    spd: torch.Tensor
    """(B, M, M) long, -1 where either token is padding."""
    anc: torch.Tensor
    """(B, M, M) long, -1 at padding."""
    dof_index: torch.Tensor
    """(B, M) long, -1 at padding."""
    dof: torch.Tensor
    """(B,) long."""
    dof_mask: torch.Tensor
    """(B, D) bool, True for k < dof."""
    lower: torch.Tensor
    """(B, D) joint limits, 0 at padding."""
    upper: torch.Tensor
    signs: torch.Tensor
    """(B, M) float, each token's canonical writing sign (1 at padding)."""

    def index(self, idx: torch.Tensor) -> HandBatch:
        """Gather rows (e.g. expand per-hand tensors to per-sample): ``idx`` (N,) long."""
        return HandBatch(*(getattr(self, f)[idx] for f in self.__dataclass_fields__))


def collate_hands(
    items: Sequence[tuple[HandTokens, np.ndarray, np.ndarray]], d_max: int = D_MAX
) -> HandBatch:
    """Pad ``(tokens, lower, upper)`` of several hands into one :class:`HandBatch`."""
    B = len(items)
    M = max(t.tokens.shape[0] for t, _, _ in items)
    tokens = torch.zeros(B, M, TOKEN_DIM)
    pad = torch.ones(B, M, dtype=torch.bool)
    spd = torch.full((B, M, M), -1, dtype=torch.long)
    anc = torch.full((B, M, M), -1, dtype=torch.long)
    dof_index = torch.full((B, M), -1, dtype=torch.long)
    dof = torch.zeros(B, dtype=torch.long)
    lower = torch.zeros(B, d_max)
    upper = torch.zeros(B, d_max)
    signs = torch.ones(B, M)
    for b, (t, lo, hi) in enumerate(items):
        m = t.tokens.shape[0]
        if t.dof > d_max:
            raise ConfigError(
                f"a hand with {t.dof} DoF does not fit d_max={d_max}", fix="train a model with a larger d_max"
            )
        tokens[b, :m] = torch.from_numpy(t.tokens)
        pad[b, :m] = False
        spd[b, :m, :m] = torch.from_numpy(t.spd)
        anc[b, :m, :m] = torch.from_numpy(t.anc)
        dof_index[b, :m] = torch.from_numpy(t.dof_index)
        signs[b, :m] = torch.from_numpy(t.signs)
        dof[b] = t.dof
        lower[b, : t.dof] = torch.from_numpy(np.asarray(lo, dtype=np.float32))
        upper[b, : t.dof] = torch.from_numpy(np.asarray(hi, dtype=np.float32))
    dof_mask = torch.arange(d_max)[None] < dof[:, None]
    return HandBatch(tokens, pad, spd, anc, dof_index, dof, dof_mask, lower, upper, signs)


def hand_batch(hands: Sequence, d_max: int = D_MAX) -> HandBatch:  # hands: Sequence[HandModel]
    return collate_hands([(h.tokens(), h.lower, h.upper) for h in hands], d_max)
