"""The paper's per-joint tokens and the kinematic-graph matrices of the EmbodimentTransformer.

One token per non-root joint (every joint below the wrist link, fixed joints included), in URDF order::

    [ lower, upper | roll, pitch, yaw, x, y, z (origin) | ax, ay, az | parent primitive (10) | child primitive (10) ]
    primitive = [ code, roll, pitch, yaw, x, y, z, s0, s1, s2 ]   code 0 box, 1 cylinder, 2 sphere, 3 dummy

Fixed joints have limits (0, 0) and axis (0, 0, 0); continuous joints (-pi, pi).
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
    return HandTokens(tuple(j.name for j in joints), tokens, spd, anc, dof_index, hand.dof)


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
        dof[b] = t.dof
        lower[b, : t.dof] = torch.from_numpy(np.asarray(lo, dtype=np.float32))
        upper[b, : t.dof] = torch.from_numpy(np.asarray(hi, dtype=np.float32))
    dof_mask = torch.arange(d_max)[None] < dof[:, None]
    return HandBatch(tokens, pad, spd, anc, dof_index, dof, dof_mask, lower, upper)


def hand_batch(hands: Sequence, d_max: int = D_MAX) -> HandBatch:  # hands: Sequence[HandModel]
    return collate_hands([(h.tokens(), h.lower, h.upper) for h in hands], d_max)
