"""Decode-time contact refinement: move each finger of a predicted articulation onto the object's surface.

The strict hold test forgives a slightly under-closed articulation (it squeezes 10 % of each joint's range
past q) but fails any with more than 5 mm of penetration, and a finger that stops short of the object by
more than the squeeze does not grip. A network's conditional-mean prediction errs both ways, so this step,
which costs one batched FK and point-in-primitive test per iteration and no physics, moves each finger's
flex joints together along their closing direction: open while a link holds an object point more than
``tolerance`` deep, close (``close=True``) while no link touches the cloud, with the step halved whenever
a finger turns back (a bisection onto the surface). Spread and wrist joints never move; a finger that
misses the object closes at most ``max_close`` of its range past the prediction.

How it is fast (the q is the plain algorithm's in float64, tested against it in ``tests/test_refine.py``):

* The cloud is the same for every grasp of an object, so it is indexed once, in the object frame
  (:class:`ObjectCloud`: a balanced tree of bounding spheres over leaves of 16 points, cached by the
  cloud's bytes), and the link primitives move into the object frame instead of every point into every
  link frame: FK composes inverse poses from ``T_object_wrist^-1`` down, giving each primitive the one
  ``[R^T | -R^T t]`` that maps object points into it.
* Per iteration only the fingers whose joints moved are tested, in float32: the tree's node spheres
  against each primitive's box, level by level, then the points of the leaves left. Only what a decision
  can read is computed: points shallower than the lower threshold are pruned, and a finger whose leaf
  representatives already lie deeper than the upper threshold is settled without its other points.
* float32 decides only where it must agree with float64: a finger whose float32 depth lies within
  ``ObjectCloud.eps`` of a threshold is tested again in float64.
"""

from __future__ import annotations

import hashlib
import itertools
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from .hand import BOX, CYLINDER, SPHERE, HandModel, Primitive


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
    per_joint: bool = False
    """Decide every flex joint on its own (the curl decode): a joint stops when a link it moves touches, so
    a finger whose proximal link meets the object keeps curling its distal joints, as GraspIt!'s closing
    does. False: a finger's flex joints move together and stop at its first touch."""


CHUNK = 128
"""Grasps refined together (bounds the working set; larger batches are refined chunk by chunk)."""
LEAF = 16
"""Points per leaf of an :class:`ObjectCloud`."""
BRANCH = 4
"""Children per node of an :class:`ObjectCloud` below its top level."""
DEPTH = 2
"""Levels of an :class:`ObjectCloud` below its top (a top node holds LEAF * BRANCH**DEPTH points)."""
SHORTCUT = 512
"""(primitive, top node) pairs up to which the leaves are tested directly (fewer calls for small batches)."""
EXACT_SLACK = 1e-9
"""m: slack of the float64 bounding tests (they only prune; float64 rounding is ~1e-17 m here)."""
_CLOUDS: OrderedDict[tuple[str, tuple[int, ...], bytes], ObjectCloud] = OrderedDict()
_CLOUDS_MAX = 16


# -----------------------------------------------------------------------------------------------------
# the object's cloud, indexed once
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class _Level:
    """The children of every node of one tree level, for the test against a primitive's box."""

    centres: np.ndarray
    """(n, 4, k) each node's k children's centres (homogeneous columns); child ``j`` of node ``i`` is
    ``i * k + j`` on its level."""
    reach2: np.ndarray
    """(n, k) (child radius + slack)^2."""


@dataclass(frozen=True, eq=False)
class _Tree:
    """One precision's copy of an :class:`ObjectCloud`: top nodes, DEPTH levels of BRANCH children each,
    the last of them leaves of LEAF points. Points and centres are stored as homogeneous column vectors,
    so that one matrix product ``[R^T | -R^T t] @ p`` moves a group into a primitive's frame."""

    top: _Level
    """The top nodes, as the G children of one root."""
    levels: tuple[_Level, ...]
    """The DEPTH levels below the top, down to the leaves."""
    shortcut: _Level
    """Each top node's leaves directly (k = BRANCH**DEPTH): one test instead of DEPTH for few pairs."""
    points: np.ndarray
    """(C, 4, LEAF) points (x, y, z, 1 down the columns) leaf by leaf; each leaf's first point is the one
    nearest its centre (its representative)."""
    reps: np.ndarray
    """(C, 4, 1) each leaf's representative point."""
    index: np.ndarray
    """(C, LEAF) int: each leaf point's index in the points the cloud was built from."""
    slack: float
    """m: added to every bounding test in this precision, so that pruning never drops a point inside."""

    @classmethod
    def of(cls, grouped: np.ndarray, index: np.ndarray, sizes: list[int], dtype: type, slack: float) -> _Tree:
        """(N, 3) points grouped into nested runs of ``sizes`` points (top nodes first, leaves last), with
        their (N,) indices in the built-from points -> the tree in ``dtype`` with ``slack``."""
        levels = [
            _children(grouped, parent, size, dtype, slack) for parent, size in itertools.pairwise(sizes)
        ]
        order = _nearest_first(grouped.reshape(-1, LEAF, 3))
        leaves = np.take_along_axis(grouped.reshape(-1, LEAF, 3), order[..., None], axis=1)
        points = np.concatenate([leaves, np.ones((*leaves.shape[:2], 1))], axis=2).transpose(0, 2, 1)
        return cls(
            _children(grouped, len(grouped), sizes[0], dtype, slack),
            tuple(levels),
            _children(grouped, sizes[0], LEAF, dtype, slack),
            np.ascontiguousarray(points, dtype=dtype),
            np.ascontiguousarray(points[:, :, :1], dtype=dtype),
            np.take_along_axis(index.reshape(-1, LEAF), order, axis=1),
            slack,
        )


def _children(grouped: np.ndarray, parent: int, size: int, dtype: type, slack: float) -> _Level:
    """(N, 3) nested runs -> the level of groups of ``size`` points under groups of ``parent`` points."""
    centre, radius = _bounding_spheres(grouped.reshape(-1, size, 3))
    k = parent // size
    columns = np.concatenate([centre, np.ones((len(centre), 1))], axis=1).reshape(-1, k, 4)
    reach2 = np.square(radius.reshape(-1, k) + slack)
    return _Level(np.ascontiguousarray(columns.transpose(0, 2, 1), dtype=dtype), reach2.astype(dtype))


@dataclass(frozen=True, eq=False)
class ObjectCloud:
    """An object's surface points in the object frame, indexed for the refinement (build once per object).

    The points are padded with duplicates to a multiple of a top node's size (a duplicate changes no
    maximum) and grouped by recursive median splits along the widest axis, so every node is compact. The
    refinement tests points in float32 (``fast``) and redoes in float64 (``exact``) any finger whose
    float32 depth lies within ``eps`` of a threshold, so that its decisions are float64's."""

    exact: _Tree
    fast: _Tree
    eps: float
    """m: bound on the float32 depth error, 2e-6 (1 + the cloud's extent E in m). The error of ``R^T p -
    R^T t`` in float32 for a point near a primitive (|p|, |t| <~ E) is at most ~5e-7 E (rounding of R, p,
    t, the products and the cancelling sum, 2^-24 each): a margin of 4x at any extent, 25x at 15 cm."""
    n_points: int

    @classmethod
    def build(cls, points: np.ndarray) -> ObjectCloud:
        """(N, 3) points, N >= 1 -> the indexed cloud."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        sizes = [LEAF * BRANCH**k for k in range(DEPTH, -1, -1)]  # points per node, top to leaves
        padded = p[np.arange(-(-len(p) // sizes[0]) * sizes[0]) % len(p)]
        order = _median_groups(padded, np.arange(len(padded)), sizes[0])
        for parent, size in itertools.pairwise(sizes):  # split each parent's run on its own: nodes nest
            runs = [order[i : i + parent] for i in range(0, len(order), parent)]
            order = np.concatenate([_median_groups(padded, run, size) for run in runs])
        grouped, index = padded[order], order % len(p)
        eps = 2e-6 * (1.0 + float(np.abs(p).max()))
        exact = _Tree.of(grouped, index, sizes, np.float64, EXACT_SLACK)
        return cls(exact, _Tree.of(grouped, index, sizes, np.float32, 10 * eps), eps, len(p))


def _nearest_first(leaves: np.ndarray) -> np.ndarray:
    """(C, K, 3) leaves -> (C, K) each leaf's order with its point nearest its bounding-box centre first
    (swapped with the first)."""
    centre = (leaves.min(axis=1) + leaves.max(axis=1)) / 2
    first = np.square(leaves - centre[:, None]).sum(-1).argmin(axis=1)  # (C,)
    order = np.tile(np.arange(leaves.shape[1]), (len(leaves), 1))
    rows = np.arange(len(leaves))
    order[rows, 0], order[rows, first] = first, 0
    return order


def _median_groups(points: np.ndarray, index: np.ndarray, size: int) -> np.ndarray:
    """(N, 3) points, (n,) indices into them (n a multiple of ``size``) -> the indices reordered so that
    each run of ``size`` is a compact group: split at a multiple of ``size`` near the median of the widest
    axis, depth first, until groups have ``size`` points."""
    out, stack = [], [index]
    while stack:
        idx = stack.pop()
        if len(idx) <= size:
            out.append(idx)
            continue
        p = points[idx]
        axis = int(np.argmax(np.ptp(p, axis=0)))
        o = idx[np.argsort(p[:, axis], kind="stable")]
        cut = (len(idx) // size // 2) * size
        stack += [o[cut:], o[:cut]]  # the lower half is taken first
    return np.concatenate(out)


def _bounding_spheres(groups: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(G, n, 3) point groups -> (G, 3) box centres and (G,) radii of the spheres about them."""
    centre = (groups.min(axis=1) + groups.max(axis=1)) / 2
    radius = np.sqrt(np.square(groups - centre[:, None]).sum(-1)).max(axis=1)
    return centre, radius


def object_cloud(points: np.ndarray | ObjectCloud) -> ObjectCloud:
    """(N >= 1, 3) points -> their :class:`ObjectCloud`, from a small cache keyed by the points' bytes."""
    if isinstance(points, ObjectCloud):
        return points
    p = np.ascontiguousarray(points)
    key = (p.dtype.str, p.shape, hashlib.blake2b(p.tobytes(), digest_size=16).digest())
    if key in _CLOUDS:
        _CLOUDS.move_to_end(key)
        return _CLOUDS[key]
    cloud = _CLOUDS[key] = ObjectCloud.build(p)
    if len(_CLOUDS) > _CLOUDS_MAX:
        _CLOUDS.popitem(last=False)
    return cloud


# -----------------------------------------------------------------------------------------------------
# kinematics of the finger links, rooted at the object frame
# -----------------------------------------------------------------------------------------------------
class _LinkChain:
    """Float64 FK of the frames on the paths wrist -> given links, as inverse poses: per item, the
    (4, 4) map from the root's frame (the object's, for the root ``T_object_wrist^-1``) into each frame.

    A frame's pose in its parent is ``F M(theta)``: F its joint's fixed origin, M the joint's motion,
    ``theta = A q + b`` (mimic followers included); its inverse is ``M(-theta) F^-1``: for a revolute
    joint (axis k) ``c P0 + s P1 + (1 - c) P2`` with ``P0 = F^-1``, ``P1 = -[k]x P0``, ``P2 = k k^T P0``
    (top three rows), for a prismatic one ``P0 + theta P3`` with ``P3 = [0 | -k]``, for a fixed one
    ``P0``; written ``K + c Q + s P1 + theta P3``. Inverse poses compose from the root down,
    ``W_child = L_child^-1 W_parent``, one batched product per level (depth from the wrist); frames are
    numbered level by level, so a level is a slice."""

    def __init__(self, hand: HandModel, links: list[str]) -> None:
        by_child = {j.child: j for j in hand.joints}
        depth_of: dict[str, int] = {}
        for lk in links:
            path, node = [], lk
            while node in by_child and node != hand.wrist_link:
                path.append(node)
                node = by_child[node].parent
            for d, name in enumerate(reversed(path)):
                depth_of[name] = d
        frames = sorted(depth_of, key=lambda n: (depth_of[n], n))
        index = {n: i for i, n in enumerate(frames)}
        self.frame_of = np.array([index[lk] for lk in links], dtype=np.int64)
        """(len(links),) frame of each requested link."""
        joints = [by_child[n] for n in frames]
        parent = np.array([index.get(j.parent, -1) for j in joints], dtype=np.int64)
        depth = np.array([depth_of[n] for n in frames])
        starts = np.searchsorted(depth, np.arange(depth.max() + 2))
        self.levels = [(slice(a, b), parent[a:b]) for a, b in itertools.pairwise(starts)]
        """Per depth: (its frames, their parents); the first level's parent is the root."""
        self._init_motion(hand, joints)

    def _init_motion(self, hand: HandModel, joints: list) -> None:
        """theta = A q + b per frame (0 for fixed joints), and the terms K, Q, P1, P3 of each frame's
        inverse local transform."""
        row = {n: i for i, n in enumerate(hand.movable_names)}
        n = len(joints)
        self.A, self.b = np.zeros((n, hand.dof)), np.zeros(n)
        self.K, self.Q, self.P1, self.P3 = (np.zeros((n, 4, 4)) for _ in range(4))
        """(n_frames, 4, 4) each."""
        self.K[:, 3, 3] = 1.0
        for i, j in enumerate(joints):
            P0 = np.linalg.inv(np.asarray(j.T_parent_joint, dtype=np.float64))[:3]
            if j.movable:
                self.A[i], self.b[i] = hand.mimic_A[row[j.name]], hand.mimic_b[row[j.name]]
            k = np.asarray(j.axis, dtype=np.float64) / max(float(np.linalg.norm(j.axis)), 1e-300)
            if j.movable and j.type != "prismatic":
                skew = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
                P2 = np.outer(k, k) @ P0
                self.K[i, :3], self.Q[i, :3], self.P1[i, :3] = P2, P0 - P2, -skew @ P0
            else:
                self.K[i, :3] = P0
                if j.type == "prismatic":
                    self.P3[i, :3, 3] = -k
        self.any_prismatic = bool(self.P3.any())

    def local_inverse(self, q: np.ndarray) -> np.ndarray:
        """(B, D) q -> (B, n_frames, 4, 4) each frame's parent-to-frame transform ``(F M(theta))^-1``."""
        theta = q @ self.A.T + self.b  # (B, n_frames)
        L = np.cos(theta)[..., None, None] * self.Q
        L += np.sin(theta)[..., None, None] * self.P1
        L += self.K
        if self.any_prismatic:
            L += theta[..., None, None] * self.P3
        return L

    def inverse_poses(self, q: np.ndarray, root: np.ndarray) -> np.ndarray:
        """(B, D) q, (B, 4, 4) the root-to-wrist transform -> (B, n_frames, 4, 4) root-to-frame transforms
        (the requested links are frames ``frame_of``)."""
        W = self.local_inverse(q)
        (first, _), *deeper = self.levels
        W[:, first] = W[:, first] @ root[:, None]
        for lvl, par in deeper:
            W[:, lvl] = W[:, lvl] @ W[:, par]
        return W


# -----------------------------------------------------------------------------------------------------
# link primitives
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class _Prims:
    """The tested links' primitives in one precision, as the terms of :meth:`inside_depth`."""

    half: np.ndarray
    """(L, 3) half extents of a box about the primitive's centre that holds it."""
    radius: np.ndarray
    """(L,) radius of the primitive's bounding sphere about its centre."""
    flat: np.ndarray
    """(L, 3) per axis, the half extent of the primitive's face pair (inf: none)."""
    round_axes: np.ndarray
    """(L, 3) 1 on the axes the round surface's radius is measured over."""
    round: np.ndarray
    """(L,) radius of the round surface (inf: none, a box)."""

    @classmethod
    def of(cls, prims: list[Primitive]) -> _Prims:
        terms = [_primitive_terms(p.code, np.asarray(p.size, dtype=np.float64)) for p in prims]
        col = [np.array([t[i] for t in terms], dtype=np.float64) for i in range(5)]
        return cls(col[0].reshape(-1, 3), col[3], col[1].reshape(-1, 3), col[2].reshape(-1, 3), col[4])

    def cast(self, dtype: type) -> _Prims:
        return _Prims(
            *(a.astype(dtype) for a in (self.half, self.radius, self.flat, self.round_axes, self.round))
        )

    def inside_depth(self, link: np.ndarray, local: np.ndarray) -> np.ndarray:
        """(Q,) primitive indices, (Q, 3, K) points (columns) in those primitives' frames -> (Q, K) signed
        depth inside (> 0: inside; the distance to the nearest face for boxes and cylinders)."""
        a = self.flat[link][:, :, None] - np.abs(local)
        d = np.minimum(np.minimum(a[:, 0], a[:, 1]), a[:, 2])
        if np.isfinite(self.round[link]).any():
            w = local * self.round_axes[link][:, :, None]
            r = np.sqrt(w[:, 0] * w[:, 0] + w[:, 1] * w[:, 1] + w[:, 2] * w[:, 2])
            d = np.minimum(d, self.round[link][:, None] - r)
        return d


def _primitive_terms(code: int, size: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, float]:
    """A primitive's (box: (length, width, height); cylinder: (length, radius); sphere: (radius,)) terms:
    (3,) half extents of a box about its centre holding it, (3,) half extent of each axis's face pair (inf:
    none), (3,) the axes of its round surface, its bounding sphere's radius, the round surface's radius
    (inf: none)."""
    inf = np.inf
    if code == BOX:
        h = size[:3] / 2
        return h, h, np.zeros(3), float(np.linalg.norm(h)), inf
    if code == CYLINDER:
        length, r = size[0], size[1]
        flat = np.array([inf, inf, length / 2])
        return (
            np.array([r, r, length / 2]),
            flat,
            np.array([1.0, 1.0, 0.0]),
            float(np.hypot(length / 2, r)),
            r,
        )
    r = size[0]
    return np.full(3, r), np.full(3, inf), np.ones(3), float(r), r


@dataclass(frozen=True)
class _Query:
    """What a depth query needs exactly: points shallower than ``floor`` may be dropped (every decision
    compares against thresholds >= floor), and a finger whose lower bound exceeds ``decided`` is settled
    (deeper than every threshold) without testing its other points."""

    floor: float = 0.0
    decided: float = np.inf


def _deepest(
    M: np.ndarray,
    link: np.ndarray,
    group: np.ndarray,
    n_groups: int,
    tree: _Tree,
    prims: _Prims,
    query: _Query,
) -> np.ndarray:
    """(Mi, 3, 4) ``[R^T | -R^T t]``: object frame -> primitive frames, (Mi,) their links and (Mi,)
    groups (fingers, flat) -> (n_groups,) the deepest signed depth of a point in a group's primitives
    (-inf where no point is near). Exact for every group whose result is above ``query.floor`` and not
    above ``query.decided``; at least ``query.decided`` (a point's depth) for the others."""
    out = np.full(n_groups, -np.inf, dtype=M.dtype)
    half = (prims.half[link] - (query.floor - 2 * tree.slack))[:, :, None]  # (Mi, 3, 1) the shrunk boxes
    m, node = _near_leaves(M, half, tree)
    if len(m) == 0:
        return out
    rep = prims.inside_depth(link[m], M[m] @ tree.reps[node])[:, 0]  # a lower bound per group
    np.maximum.at(out, group[m], rep)
    todo = out[group[m]] <= query.decided
    m, node = m[todo], node[todo]
    if len(m):
        np.maximum.at(out, group[m], prims.inside_depth(link[m], M[m] @ tree.points[node]).max(axis=1))
    return out


def _near_leaves(M: np.ndarray, half: np.ndarray, tree: _Tree) -> tuple[np.ndarray, np.ndarray]:
    """(Mi, 3, 4) primitive transforms and (Mi, 3, 1) half extents of their boxes -> every pair (m, leaf)
    whose leaf sphere meets box ``m``: down the tree's levels, or straight to the leaves for few pairs."""
    m, node = _near_children(M, half, np.arange(len(M)), np.zeros(len(M), dtype=np.int64), tree.top)
    for level in (tree.shortcut,) if len(m) <= SHORTCUT else tree.levels:
        m, node = _near_children(M, half, m, node, level)
    return m, node


def _near_children(
    M: np.ndarray, half: np.ndarray, m: np.ndarray, node: np.ndarray, level: _Level
) -> tuple[np.ndarray, np.ndarray]:
    """(Mi, 3, 4) primitive transforms and (Mi, 3, 1) half extents of their (shrunk) boxes, (P,) pairs (m,
    node) -> the pairs (m, child) whose child sphere meets the box."""
    gap = M[m] @ level.centres[node]  # (P, 3, k) child centres in the primitive frames
    np.abs(gap, out=gap)
    gap -= half[m]
    np.maximum(gap, 0.0, out=gap)  # the gap to the box, per axis
    gap *= gap
    gap2 = gap[:, 0] + gap[:, 1]
    gap2 += gap[:, 2]
    i, j = np.nonzero(gap2 <= level.reach2[node])
    return m[i], node[i] * level.reach2.shape[1] + j


# -----------------------------------------------------------------------------------------------------
# the refiner
# -----------------------------------------------------------------------------------------------------
class ContactRefiner:
    """Per-hand precomputation (link primitives, finger membership, FK of the finger links) for
    :meth:`refine`."""

    def __init__(self, hand: HandModel, config: RefineConfig | None = None) -> None:
        self.hand = hand
        self.cfg = config or RefineConfig()
        rows = _tested_links(hand)
        self.link_finger = np.array([r[1] for r in rows], dtype=np.int64)
        """(L,) the finger of each tested link."""
        self.code = np.array([r[2].code for r in rows], dtype=np.int64)
        """(L,) primitive code of each tested link."""
        T = np.stack([r[2].T_link_prim for r in rows]) if rows else np.zeros((0, 4, 4))
        self._prim_link = np.ascontiguousarray(np.linalg.inv(T)[:, :3])
        """(L, 3, 4) link-to-primitive transforms (top rows)."""
        self._exact = _Prims.of([r[2] for r in rows])
        self._fast = self._exact.cast(np.float32)
        self._chain = _LinkChain(hand, [hand.links[r[0]].name for r in rows]) if rows else None
        self.finger_dofs = np.zeros((len(hand.fingertips), hand.dof))
        """(n_fingers, D) 1 where a DoF is one of the finger's flex joints."""
        for f, dofs in enumerate(hand.finger_dofs):
            for d in dofs:
                if hand.closing_direction[d] != 0:
                    self.finger_dofs[f, d] = 1.0
        self.link_moved_by = _moved_by(hand, [hand.links[r[0]].name for r in rows])
        """(L, D) 1 where a flex DoF moves a tested link (the joints on its path from the palm)."""
        self._span = (hand.upper - hand.lower) * hand.closing_direction
        self._lower, self._upper = np.asarray(hand.lower, np.float64), np.asarray(hand.upper, np.float64)
        self._thresholds = sorted({th for th in (self.cfg.tolerance, self.cfg.min_depth) if th >= 0})
        """The thresholds a decision compares depth (>= 0) with (a negative one always reads the same)."""

    # ------------------------------------------------------------------------------------------------
    def depth(
        self, q: np.ndarray, T_object_wrist: np.ndarray, points: np.ndarray | ObjectCloud
    ) -> np.ndarray:
        """(B, D) q, (B, 4, 4) wrist poses, (N, 3) object points (object frame) -> (B, n_fingers) the
        deepest penetration (m, float64) of an object point in any link of each finger (0 where none is
        inside)."""
        q = np.atleast_2d(np.asarray(q, dtype=np.float64))
        T = np.asarray(T_object_wrist, dtype=np.float64).reshape(-1, 4, 4)
        everything = np.ones((len(q), len(self.finger_dofs)), dtype=bool)
        if _n_points(points) == 0:
            return np.zeros(everything.shape)
        return np.maximum(self._raw_depth(q, _inverse(T), object_cloud(points), everything, None), 0.0)

    def contacts(
        self,
        q: np.ndarray,
        T_object_wrist: np.ndarray,
        points: np.ndarray,
        normals: np.ndarray,
        reach: float = 0.003,
    ) -> Contacts:
        """Where the links of grasps touch the object: for each grasp and tested link, the object point
        deepest in (or, within ``reach`` m, nearest to) the link's primitive, with its surface normal.

        The points near each primitive come from the cloud's tree (its box grown by ``reach``), and only
        they are measured, in float64 as a test of every point would: the result is that test's, the
        first point in ``points`` order among equally deep ones included.

        Args:
            q: (B, D) articulations; T_object_wrist: (B, 4, 4) wrist poses.
            points, normals: (N, 3) object surface points and outward unit normals (object frame).
        """
        q = np.atleast_2d(np.asarray(q, dtype=np.float64))
        T = np.asarray(T_object_wrist, dtype=np.float64).reshape(-1, 4, 4)
        P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        N = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
        B, L = len(q), len(self.link_finger)
        if self._chain is None or B == 0 or len(P) == 0:
            return Contacts(
                np.full((B, L), -np.inf), np.zeros((B, L, 3)), np.zeros((B, L, 3)), self.link_finger
            )
        W = self._chain.inverse_poses(q, _inverse(T))  # (B, n_frames, 4, 4) object -> frames
        M = (self._prim_link[None] @ W[:, self._chain.frame_of]).reshape(B * L, 3, 4)  # object -> primitives
        link = np.tile(np.arange(L), B)
        tree = object_cloud(P).exact
        half = (self._exact.half[link] + (reach + 2 * tree.slack))[:, :, None]  # depth >= -reach lies inside
        m, node = _near_leaves(M, half, tree)
        idx = tree.index[node]  # (K, LEAF) the near leaves' points, by their index in P
        local = np.einsum("kij,knj->kin", M[m, :, :3], P[idx]) + M[m, :, 3][..., None]
        depth = self._exact.inside_depth(link[m], local)  # (K, LEAF) signed depth inside the primitive
        pair, depth, idx = np.repeat(m, LEAF), depth.ravel(), idx.ravel()
        d = np.full(B * L, -np.inf)
        np.maximum.at(d, pair, depth)
        best = np.full(B * L, len(P))
        np.minimum.at(best, pair, np.where(depth == d[pair], idx, len(P)))  # the first of the deepest
        touching = d >= -reach
        pick = np.where(touching, best, 0)
        point = np.where(touching[:, None], P[pick], 0.0)
        normal = np.where(touching[:, None], N[pick], 0.0)
        return Contacts(
            np.where(touching, d, -np.inf).reshape(B, L),
            point.reshape(B, L, 3),
            normal.reshape(B, L, 3),
            self.link_finger,
        )

    def _decided_depth(
        self, q: np.ndarray, root: np.ndarray, cloud: ObjectCloud, groups: np.ndarray, per_link: bool = False
    ) -> np.ndarray:
        """(B, G) depths for ``groups`` (B, G) bool (0 elsewhere; a group is a finger, or a tested link with
        ``per_link``) that the refinement's decisions (against ``tolerance`` and ``min_depth``) read as
        float64 depths: tested in float32, and again in float64 where that lies within ``cloud.eps`` of a
        threshold. Exact between the thresholds; below the lower one any value below it, above the upper one
        any value above it."""
        query = _Query(min(self._thresholds, default=0.0), max(self._thresholds, default=0.0) + cloud.eps)
        raw = self._raw_depth(q, root, cloud, groups, query, per_link)
        near = np.zeros_like(groups)
        for threshold in self._thresholds:
            near |= np.abs(raw - threshold) <= cloud.eps
        near &= groups
        if near.any():
            raw = np.where(near, self._raw_depth(q, root, cloud, near, None, per_link), raw)
        return np.maximum(raw, 0.0)

    def _raw_depth(
        self,
        q: np.ndarray,
        root: np.ndarray,
        cloud: ObjectCloud,
        groups: np.ndarray,
        query: _Query | None,
        per_link: bool = False,
    ) -> np.ndarray:
        """(B, D) q, (B, 4, 4) object-to-wrist transforms, the cloud, (B, G) bool groups to test (fingers, or
        tested links with ``per_link``) -> (B, G) deepest signed depth of a point in a group's links (-inf
        where no point is near, and for groups not tested): in float32 for ``query`` (see :class:`_Query`),
        exact in float64 for ``None``."""
        n_g = groups.shape[1]
        link_group = np.arange(len(self.link_finger)) if per_link else self.link_finger
        out = np.full(groups.shape, -np.inf)
        rows = np.flatnonzero(groups.any(axis=1))
        if self._chain is None or len(rows) == 0:
            return out
        W = self._chain.inverse_poses(q[rows], root[rows])  # (B', n_frames, 4, 4) object -> frames
        b, lk = np.nonzero(groups[rows][:, link_group])
        M = self._prim_link[lk] @ W[b, self._chain.frame_of[lk]]  # (Mi, 3, 4): p -> R^T (p - t)
        group = b * n_g + link_group[lk]
        if query is None:
            per = _deepest(M, lk, group, len(rows) * n_g, cloud.exact, self._exact, _Query())
        else:
            per = _deepest(M.astype(np.float32), lk, group, len(rows) * n_g, cloud.fast, self._fast, query)
        out[rows] = per.reshape(len(rows), n_g)
        return out

    # ------------------------------------------------------------------------------------------------
    def refine(
        self, q: np.ndarray, T_object_wrist: np.ndarray, points: np.ndarray | ObjectCloud
    ) -> np.ndarray:
        """(B, D) q, (B, 4, 4) wrist poses, (N, 3) object points (object frame) or their
        :class:`ObjectCloud` -> refined (B, D) q (float64). An empty batch, an empty cloud or a hand
        without tested links or flex joints returns q unchanged."""
        q = np.atleast_2d(np.asarray(q, dtype=np.float64))
        T = np.asarray(T_object_wrist, dtype=np.float64).reshape(-1, 4, 4)
        if len(q) == 0 or _n_points(points) == 0 or self._chain is None or not self.finger_dofs.any():
            return q.copy()
        cloud = object_cloud(points)
        run = self._curl if self.cfg.per_joint else self._refine
        return np.concatenate(
            [run(q[i : i + CHUNK], _inverse(T[i : i + CHUNK]), cloud) for i in range(0, len(q), CHUNK)]
        )

    def _refine(self, q0: np.ndarray, root: np.ndarray, cloud: ObjectCloud) -> np.ndarray:
        """(B, D) q, (B, 4, 4) object-to-wrist transforms, the cloud -> refined (B, D) q: each finger's flex
        joints move together, on the finger's deepest link."""
        eye = np.eye(len(self.finger_dofs))
        return self._walk(q0, root, cloud, self.finger_dofs, self.finger_dofs, eye, per_link=False)

    def _curl(self, q0: np.ndarray, root: np.ndarray, cloud: ObjectCloud) -> np.ndarray:
        """:meth:`_refine` with every flex joint decided on its own: a joint's depth is the deepest of the
        links it moves, so a joint stops (or opens) when one of them touches (or cuts in) while the joints
        distal to a touching link, which do not move it, keep closing."""
        moved_by = self.link_moved_by
        joints = np.diag(moved_by.any(axis=0).astype(np.float64))
        return self._walk(q0, root, cloud, joints, moved_by, moved_by, per_link=True)

    def _walk(
        self,
        q0: np.ndarray,
        root: np.ndarray,
        cloud: ObjectCloud,
        unit_dofs: np.ndarray,
        group_dofs: np.ndarray,
        group_units: np.ndarray,
        *,
        per_link: bool,
    ) -> np.ndarray:
        """The bisection onto the surface over decision units (fingers, or joints).

        Args:
            unit_dofs: (U, D) the joints each unit moves (with their closing signs' spans).
            group_dofs: (G, D) the joints whose move changes a depth group's depth (fingers, or links).
            group_units: (G, U) the groups whose depth decides each unit (the deepest of them).
        """
        cfg = self.cfg
        B, U = len(q0), len(unit_dofs)
        q = q0.copy()
        step = np.full((B, U), cfg.step)
        last = np.zeros((B, U))  # last move per unit: +1 closed, -1 opened, 0 none
        budget = np.where(unit_dofs.any(axis=1), cfg.max_close, 0.0) * np.ones((B, 1))  # closing left
        groups = self._decided_depth(q, root, cloud, np.ones((B, len(group_dofs)), dtype=bool), per_link)
        amount = np.zeros((B, U))
        for it in range(cfg.max_iters):
            if it:  # only groups whose joints just moved can change depth
                changed = ((amount @ unit_dofs) != 0).astype(np.float64) @ group_dofs.T > 0  # (B, G)
                groups = np.where(changed, self._decided_depth(q, root, cloud, changed, per_link), groups)
            depth = np.max(np.where(group_units[None] > 0, groups[:, :, None], 0.0), axis=1)  # (B, U)
            move = self._moves(depth, budget)
            if not move.any():
                break
            turned = (move != 0) & (last != 0) & (move != last)
            step = np.where(turned, step / 2, step)
            amount = move * step
            budget = budget - np.maximum(amount, 0.0)
            q = np.maximum(np.minimum(q + (amount @ unit_dofs) * self._span, self._upper), self._lower)
            last = np.where(move != 0, move, last)
        # never close past the prediction by more than max_close (also for units that turned)
        limit = q0 + cfg.max_close * np.abs(self._span) * np.sign(self._span)
        q = np.where((q - limit) * np.sign(self._span) > 0, limit, q)
        return np.clip(q, self.hand.lower, self.hand.upper)

    def _moves(self, depth: np.ndarray, budget: np.ndarray) -> np.ndarray:
        """Depths and closing budgets (per finger, or per joint) -> moves: -1 open (too deep), +1 close (not
        touching, budget left), 0 stay."""
        cfg = self.cfg
        move = np.where(depth > cfg.tolerance, -1.0, 0.0)
        if cfg.close:
            move = np.where((depth <= cfg.min_depth) & (budget > 1e-6), 1.0, move)
        return move


@dataclass(frozen=True)
class Contacts:
    """Per grasp and tested link of :meth:`ContactRefiner.contacts`: the contact, if the link touches."""

    depth: np.ndarray
    """(B, L) m the contact point lies inside the link's primitive (negative: outside, by at most the reach;
    -inf: no contact)."""
    point: np.ndarray
    """(B, L, 3) the contact point (object frame; zeros where the link does not touch)."""
    normal: np.ndarray
    """(B, L, 3) the object's outward surface normal there (zeros where the link does not touch)."""
    link_finger: np.ndarray
    """(L,) the finger of each tested link."""

    @property
    def touching(self) -> np.ndarray:
        """(B, L) bool: the link touches (within the reach)."""
        return np.isfinite(self.depth)


def _n_points(points: np.ndarray | ObjectCloud) -> int:
    """The number of points of an (N, 3) array or an :class:`ObjectCloud`."""
    return points.n_points if isinstance(points, ObjectCloud) else len(np.asarray(points).reshape(-1, 3))


def _inverse(T: np.ndarray) -> np.ndarray:
    """(B, 4, 4) rigid transforms -> their inverses ``[R^T | -R^T t]``."""
    out = np.zeros_like(T)
    Rt = T[:, :3, :3].transpose(0, 2, 1)
    out[:, :3, :3] = Rt
    out[:, :3, 3] = -(Rt @ T[:, :3, 3:])[..., 0]
    out[:, 3, 3] = 1.0
    return out


def _moved_by(hand: HandModel, links: list[str]) -> np.ndarray:
    """(L, D) 1 where a flex DoF moves ``links[l]``: the movable joints on its path from the palm (a mimic
    follower counts as its leader's DoF)."""
    parent = {j.child: j for j in hand.joints}
    row = {name: r for r, name in enumerate(hand.movable_names)}
    palm = set(hand.palm_links) | {hand.palm_link}
    out = np.zeros((len(links), hand.dof))
    for i, link in enumerate(links):
        node = link
        while node not in palm and node in parent:
            j = parent[node]
            if j.name in row:
                out[i] += np.abs(hand.mimic_A[row[j.name]]) > 0
            node = j.parent
    return ((out > 0) & (hand.closing_direction != 0)).astype(np.float64)


def _tested_links(hand: HandModel) -> list[tuple[int, int, Primitive]]:
    """(link index, finger, primitive) of every finger link (on a path palm body -> fingertip) whose
    primitive is a box, cylinder or sphere. The walk stops at any link of the palm's rigid body, so a mount
    fixed to the palm is not finger geometry."""
    finger_of_link = {}
    parent = {j.child: j for j in hand.joints}
    palm = set(hand.palm_links) | {hand.palm_link}
    for f, tip in enumerate(hand.fingertips):
        node = tip
        while node not in palm and node in parent:
            finger_of_link[node] = f
            node = parent[node].parent
    return [
        (i, finger_of_link[lk.name], lk.primitive)
        for i, lk in enumerate(hand.links)
        if lk.primitive.code in (BOX, CYLINDER, SPHERE) and lk.name in finger_of_link
    ]
