"""The palm: the rigid body the fingers branch from, and the one link of it that stands for the palm.

Links joined by fixed joints move as one body, so the fingers' lowest common ancestor (LCA) may be a small
mount fixed to the palm rather than the palm itself. The palm body is the LCA's rigid body; the palm link is
the link of that body, with geometry, nearest to where the fingers attach (the first movable joint of each
finger), the larger one on a tie, so that a mount, a mounting post or a cover plate never stands for the palm.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ._tree import LinkTree
from ._types import BOX, CYLINDER, SPHERE, Link, Primitive

TIE_M = 0.003
"""m: two candidate links whose mean distance to the finger roots differs by less than this tie; the
larger one wins."""


@dataclass(frozen=True)
class Palm:
    """The palm link and its rigid body."""

    link: str
    """The link that stands for the palm (its primitive is the palm's)."""
    body: frozenset[str]
    """Every link rigidly joined to ``link`` (fixed joints only), ``link`` included."""


def lowest_common_ancestor(tree: LinkTree, tips: Sequence[str]) -> str:
    """The lowest link above (or at) every tip; for a single tip, where its chain of movable joints starts
    (the parent of the highest movable joint above it), so that a one-finger hand keeps all its joints."""
    chains = [[t, *tree.ancestors(t)] for t in tips]
    if len(chains) == 1:
        movable = [x for x in chains[0] if x in tree.parent_joint and tree.parent_joint[x].movable]
        return tree.parent_joint[movable[-1]].parent if movable else chains[0][-1]
    common = set(chains[0]).intersection(*chains[1:])
    return next((x for x in chains[0] if x in common), chains[0][-1])


def find_palm(
    tree: LinkTree,
    tips: Sequence[str],
    link_by: dict[str, Link],
    link_poses: dict[str, np.ndarray],
) -> Palm:
    """The palm of a hand with fingertips ``tips``; ``link_poses``: link name -> (4, 4) pose (wrist frame) at
    the mid-range pose.

    Without geometry anywhere in the LCA's rigid body, the first link with geometry above the LCA stands for
    the palm.
    """
    lca = lowest_common_ancestor(tree, tips)
    body = tree.rigid_body(lca)
    candidates = [name for name in link_by if name in body and link_by[name].has_geometry]
    if not candidates:
        palm = lca
        while not link_by[palm].has_geometry and palm in tree.parent_joint:
            palm = tree.parent_joint[palm].parent
        return Palm(palm, frozenset(tree.rigid_body(palm)))
    roots = finger_roots(tree, tips, body, link_poses)
    return Palm(_nearest_to_roots(candidates, roots, link_by, link_poses), frozenset(body))


def palm_of(tree: LinkTree, link: str) -> Palm:
    """The palm a config names: ``link`` and its rigid body."""
    return Palm(link, frozenset(tree.rigid_body(link)))


def finger_roots(
    tree: LinkTree, tips: Sequence[str], body: set[str] | frozenset[str], link_poses: dict[str, np.ndarray]
) -> np.ndarray:
    """(n_tips, 3) where each finger leaves the palm body: the origin of the first joint below the body on
    the chain to its tip (the tip's own origin when the tip is in the body), wrist frame."""
    out = []
    for tip in tips:
        path = tree.path_to_body(tip, body)
        if not path:
            out.append(link_poses[tip][:3, 3])
            continue
        first = path[0]
        out.append((link_poses[first.parent] @ first.T_parent_joint)[:3, 3])
    return np.array(out).reshape(-1, 3)


def _nearest_to_roots(
    candidates: Sequence[str], roots: np.ndarray, link_by: dict[str, Link], link_poses: dict[str, np.ndarray]
) -> str:
    """The candidate whose primitive is nearest (mean over ``roots`` (R, 3)) to the finger roots; within
    :data:`TIE_M`, the larger one."""
    dist = {
        c: float(np.mean(primitive_distance(link_by[c].primitive, link_poses[c], roots))) for c in candidates
    }
    best = min(dist.values())
    tied = [c for c in candidates if dist[c] <= best + TIE_M]
    return max(tied, key=lambda c: link_by[c].primitive.volume)


def primitive_distance(prim: Primitive, T_wrist_link: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(P,) distance from each of ``points`` (P, 3, wrist frame) to the primitive (0 inside); inf for a
    dummy."""
    T = T_wrist_link @ prim.T_link_prim
    local = (np.asarray(points) - T[:3, 3]) @ T[:3, :3]
    if prim.code == BOX:
        return np.linalg.norm(np.maximum(np.abs(local) - prim.size / 2, 0.0), axis=1)
    if prim.code == CYLINDER:
        length, radius = prim.size[0], prim.size[1]
        radial = np.maximum(np.hypot(local[:, 0], local[:, 1]) - radius, 0.0)
        axial = np.maximum(np.abs(local[:, 2]) - length / 2, 0.0)
        return np.hypot(radial, axial)
    if prim.code == SPHERE:
        return np.maximum(np.linalg.norm(local, axis=1) - prim.size[0], 0.0)
    return np.full(len(local), math.inf)
