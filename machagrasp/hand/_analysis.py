"""The automatic analysis of a hand: the approach geometry, each DoF's role and closing direction, and the
checks and warnings where the analysis is unsure.

Closing directions come from kinematics: the sign of d(distance fingertip -> grasp centre)/dq at the mid-range
pose (the mid-range rule), checked independently by :func:`~machagrasp.hand._checks.closing_check` (which way
each joint turns a finger relative to the approach line, and which end of the range brings the fingertips
together over random poses). Where the two disagree the check's answer is taken and a warning names the
``.hand.toml`` key that settles it. Spread joints are told apart by axis geometry (not parallel to a
finger's distal flexion axis).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
import torch

from ._checks import (
    APPROACH_MAX_DEG,
    CHECK_POSES,
    ON_LINE_M,
    ApproachCheck,
    ClosingCheck,
    Drive,
    HandWarning,
    approach_check,
    closing_check,
)
from ._kinematics import HandKinematics
from ._types import BOX, CYLINDER, SPHERE, Joint, Link, Primitive

Role = Literal["flex", "spread", "wrist"]
PARALLEL_COS = math.cos(math.radians(30.0))  # axes within 30 degrees count as parallel


@dataclass(frozen=True)
class Approach:
    """Where the hand approaches an object from, at the mid-range pose (wrist frame)."""

    palm_centre: np.ndarray
    """(3,) centre of the palm primitive."""
    palm_surface: np.ndarray
    """(3,) where the approach axis leaves the palm primitive."""
    grasp_centre: np.ndarray
    """(3,) centre of the fingertips' bounding box."""
    axis: np.ndarray
    """(3,) unit vector palm centre -> grasp centre (or the config's ``approach_axis``)."""
    standoff: float
    """Distance palm surface -> grasp centre (m)."""


@dataclass(frozen=True)
class Analysis:
    """The automatic closing rule, its check and the approach geometry of a hand."""

    closing: np.ndarray
    """(D,) +1 closes towards the upper limit, -1 towards the lower, 0 for spread and wrist DoF."""
    roles: tuple[Role, ...]
    """(D,) the role of each DoF."""
    stability: np.ndarray
    """(D,) share of random poses at which the closing gradient's sign agrees with the mid-range one."""
    check: ClosingCheck
    approach: Approach
    approach_check: ApproachCheck
    warnings: tuple[HandWarning, ...]
    """Where the analysis is unsure, before the config settles anything."""


@dataclass(frozen=True)
class HandFrame:
    """What the analysis needs to know about the hand being loaded."""

    kin: HandKinematics
    """float64 kinematics."""
    links: Sequence[Link]
    joints: Sequence[Joint]
    palm: str
    """The palm link."""
    dof_names: Sequence[str]
    lower: np.ndarray
    """(D,)"""
    upper: np.ndarray
    """(D,)"""
    finger_dofs: Sequence[tuple[int, ...]]
    """The DoF on each finger, palm -> tip."""
    finger_paths: Sequence[list[Joint]]
    """For each finger, its movable joints palm -> tip."""
    movable_names: Sequence[str]
    """(n_movable,) every movable joint, the rows of ``A``."""
    A: np.ndarray
    """(n_movable, D) ``q_movable = A q + b``."""
    sample_poses: np.ndarray
    """(P, n_links, 4, 4) every link's pose (wrist frame, order ``links``) at :func:`sample_configurations`."""
    tips: Sequence[str]
    """(n_tips,) the fingertip links."""
    tip_points: np.ndarray
    """(n_tips, 3) each fingertip's point in its link frame."""


def sample_configurations(lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """(1 + CHECK_POSES, D) the mid-range pose, then :data:`CHECK_POSES` random ones (seeded): the poses the
    checks look at."""
    rng = np.random.default_rng(2)
    return np.concatenate(
        [((lower + upper) / 2)[None], rng.uniform(lower, upper, size=(CHECK_POSES, len(lower)))]
    )


def analyse(hand: HandFrame, approach_axis: np.ndarray | None = None) -> Analysis:
    """Closing directions, roles, their checks and the approach geometry, from kinematics at the mid-range
    pose and over random poses; ``approach_axis`` (3,) replaces the automatic axis (config)."""
    kin, lower, upper = hand.kin, hand.lower, hand.upper
    mid = (lower + upper) / 2
    names = [lk.name for lk in hand.links]
    sample = _PoseSample.of(hand, names)
    poses = sample.link_poses[0]
    approach = approach_geometry(hand.links, names, poses, sample.tips[0], hand.palm, approach_axis)
    rng = np.random.default_rng(0)
    qs = np.concatenate([mid[None], rng.uniform(lower, upper, size=(16, len(lower)))])
    gradients = closing_gradient(kin, approach.grasp_centre, qs)
    g_mid = gradients[0]
    stability = (np.sign(gradients[1:]) == np.sign(g_mid)[None]).mean(axis=0)
    by_name = {j.name: j for j in hand.joints}

    def axis_of(jname: str) -> np.ndarray:
        """(3,) the axis of joint ``jname`` in the wrist frame at mid-range."""
        j = by_name[jname]
        T = poses[names.index(j.parent)] @ j.T_parent_joint
        return T[:3, :3] @ j.axis

    candidates = axis_roles(axis_of, hand)
    drives = _drives(hand, sample, approach)
    check = closing_check(
        kin,
        (lower, upper),
        (approach.palm_centre, approach.grasp_centre),
        sample.in_palm(approach),
        hand.finger_dofs,
        [dr if role == "flex" else [] for dr, role in zip(drives, candidates)],
    )
    closing, roles, warnings = closing_rule(g_mid, check, candidates, hand)
    a_check = approach_check(sample.tips[1:].reshape(-1, 3), approach.palm_centre, approach.axis)
    if a_check.angle_deg > APPROACH_MAX_DEG and approach_axis is None:
        warnings.append(_approach_warning(approach, a_check))
    return Analysis(closing, tuple(roles), stability, check, approach, a_check, tuple(warnings))


@dataclass(frozen=True)
class _PoseSample:
    """The hand at the mid-range pose and :data:`CHECK_POSES` random poses, seen from the palm."""

    link_poses: np.ndarray
    """(P, n_links, 4, 4) in the wrist frame; pose 0 is the mid-range one."""
    tips: np.ndarray
    """(P, n_tips, 3) fingertips in the wrist frame."""
    palm_inv: np.ndarray
    """(P, 4, 4) the inverse of the palm link's pose at each pose."""
    names: Sequence[str]

    @staticmethod
    def of(hand: HandFrame, names: Sequence[str]) -> _PoseSample:
        poses = hand.sample_poses
        T_tips = poses[:, [names.index(t) for t in hand.tips]]  # (P, T, 4, 4)
        tips = np.einsum("ptij,tj->pti", T_tips[..., :3, :3], hand.tip_points) + T_tips[..., :3, 3]
        return _PoseSample(poses, tips, np.linalg.inv(poses[:, names.index(hand.palm)]), names)

    def in_palm(self, approach: Approach) -> tuple[np.ndarray, np.ndarray]:
        """The approach's (palm centre, axis) in the palm frame (at the mid-range pose)."""
        inv = self.palm_inv[0]
        return inv[:3, :3] @ approach.palm_centre + inv[:3, 3], inv[:3, :3] @ approach.axis

    def joint(self, j: Joint) -> tuple[np.ndarray, np.ndarray]:
        """Joint ``j``'s (P, 3) axis and (P, 3) origin in the palm frame at every pose."""
        T = self.palm_inv @ self.link_poses[:, self.names.index(j.parent)] @ j.T_parent_joint
        return T[:, :3, :3] @ j.axis, T[:, :3, 3]

    def tip(self, f: int) -> np.ndarray:
        """(P, 3) fingertip ``f`` in the palm frame at every pose."""
        return np.einsum("pij,pj->pi", self.palm_inv[:, :3, :3], self.tips[:, f]) + self.palm_inv[:, :3, 3]


def _drives(hand: HandFrame, sample: _PoseSample, approach: Approach) -> list[list[Drive]]:
    """For each DoF, the joints it moves on each finger (:class:`Drive`)."""
    row = {n: r for r, n in enumerate(hand.movable_names)}
    centre, axis = sample.in_palm(approach)
    out: list[list[Drive]] = [[] for _ in hand.dof_names]
    for f, path in enumerate(hand.finger_paths):
        if not path:
            continue
        frames = {j.name: sample.joint(j) for j in path}
        anchor = _knuckle(path, frames, sample.tip(f), centre, axis)
        for j in path:
            prismatic = j.type == "prismatic"
            for d in np.nonzero(hand.A[row[j.name]])[0]:
                at = sample.tip(f) if prismatic else anchor
                out[int(d)].append(Drive(frames[j.name][0], at, prismatic, float(hand.A[row[j.name], d])))
    return out


def _knuckle(
    path: Sequence[Joint],
    frames: dict[str, tuple[np.ndarray, np.ndarray]],
    tip: np.ndarray,
    centre: np.ndarray,
    axis: np.ndarray,
) -> np.ndarray:
    """(P, 3) the origin of a finger's first flexion joint (axis parallel, at mid-range, to its most distal
    joint's), or its fingertip ``tip`` (P, 3) where that origin lies on the approach line (``centre``,
    ``axis``: palm frame) at mid-range."""
    distal = frames[path[-1].name][0][0]
    knuckle = next(
        (frames[j.name][1] for j in path if abs(float(frames[j.name][0][0] @ distal)) >= PARALLEL_COS), tip
    )
    rel = knuckle[0] - centre
    off = rel - (rel @ axis) * axis
    return knuckle if np.linalg.norm(off) >= ON_LINE_M else tip


def _approach_warning(approach: Approach, a_check: ApproachCheck) -> HandWarning:
    """The warning that the approach axis and the fingertip cloud disagree."""
    return HandWarning(
        "approach_axis",
        f"the approach axis {np.round(approach.axis, 3).tolist()} is {a_check.angle_deg:.0f} deg off the "
        f"direction palm -> fingertip cloud {np.round(a_check.cloud_axis, 3).tolist()}",
        "approach_axis",
        f"approach_axis = {_toml_vector(a_check.cloud_axis)}",
    )


def _toml_vector(v: np.ndarray) -> str:
    return "[" + ", ".join(f"{float(x):.3f}" for x in v) + "]"


def approach_geometry(
    links: Sequence[Link],
    names: Sequence[str],
    poses: np.ndarray,
    tips: np.ndarray,
    palm: str,
    axis: np.ndarray | None = None,
) -> Approach:
    """The approach from the palm primitive's centre towards the fingertips' centre (or along ``axis`` (3,),
    wrist frame, when given); ``poses`` (n_links, 4, 4) are the links' poses (order ``names``) and ``tips``
    (n_tips, 3) the fingertips at the mid-range pose."""
    T_palm = poses[names.index(palm)]
    palm_prim = next(lk for lk in links if lk.name == palm).primitive
    palm_centre = (T_palm @ palm_prim.T_link_prim)[:3, 3]
    grasp_centre = (tips.min(axis=0) + tips.max(axis=0)) / 2
    v = grasp_centre - palm_centre if axis is None else np.asarray(axis, dtype=np.float64)
    approach = v / max(float(np.linalg.norm(v)), 1e-9)
    exit_dist = ray_exit(palm_prim, T_palm, palm_centre, approach)
    palm_surface = palm_centre + approach * exit_dist
    standoff = float(np.linalg.norm(grasp_centre - palm_surface))
    return Approach(palm_centre, palm_surface, grasp_centre, approach, standoff)


def closing_gradient(kin: HandKinematics, grasp_centre: np.ndarray, q: np.ndarray) -> np.ndarray:
    """(B, D) poses -> (B, D) d(sum over tips of distance tip -> grasp centre)/dq."""
    qt = torch.as_tensor(q)
    p = kin.tip_positions(qt).numpy()  # (B, T, 3)
    J = kin.tip_jacobians(qt).numpy()  # (B, T, 6, D)
    u = p - grasp_centre
    u = u / np.maximum(np.linalg.norm(u, axis=-1, keepdims=True), 1e-9)
    return np.einsum("bti,btid->bd", u, J[:, :, :3, :])


def axis_roles(axis_of: Callable[[str], np.ndarray], hand: HandFrame) -> list[Role]:
    """(D,) each DoF's role by axis geometry: ``wrist`` on no finger; ``spread`` where its axis (a mimic
    leader: its own joint's axis) is parallel to the most distal movable joint of none of its fingers;
    ``flex`` otherwise (a candidate: it may still be held if no closing direction is found)."""
    dof_fingers: dict[int, list[int]] = {d: [] for d in range(len(hand.dof_names))}
    for f, dofs in enumerate(hand.finger_dofs):
        for d in dofs:
            dof_fingers[d].append(f)
    distal_axis = [axis_of(path[-1].name) if path else None for path in hand.finger_paths]
    roles: list[Role] = []
    for d, name in enumerate(hand.dof_names):
        ax = axis_of(name)
        parallel = any(
            distal_axis[f] is not None and abs(float(ax @ distal_axis[f])) >= PARALLEL_COS
            for f in dof_fingers[d]
        )
        roles.append("wrist" if not dof_fingers[d] else ("flex" if parallel else "spread"))
    return roles


def closing_rule(
    g_mid: np.ndarray, check: ClosingCheck, candidates: Sequence[Role], hand: HandFrame
) -> tuple[np.ndarray, list[Role], list[HandWarning]]:
    """(D,) closing directions, (D,) roles and the warnings, from the mid-range closing gradient ``g_mid``
    (D,), the independent ``check`` and the roles by axis geometry (:func:`axis_roles`).

    A ``flex`` candidate closes against the gradient, unless the check says otherwise
    (:func:`_closing_sign`); with neither a gradient nor a check's answer it is held as ``spread``.
    """
    closing = np.zeros(len(hand.dof_names))
    roles = list(candidates)
    warnings: list[HandWarning] = []
    for d, name in enumerate(hand.dof_names):
        if roles[d] != "flex":
            continue
        sign, warning = _closing_sign(name, g_mid[d], check.score[d])
        roles[d] = "flex" if sign != 0 else "spread"
        closing[d] = sign
        if warning is not None:
            warnings.append(warning)
    warnings += _fingers_without_closing(hand, closing)
    return closing, roles, warnings


def _closing_sign(name: str, gradient: float, score: float) -> tuple[int, HandWarning | None]:
    """The closing sign of a flexion-axis DoF from its mid-range ``gradient`` and its check ``score`` (0: the
    check has no answer), and a warning where they disagree or one has no answer."""
    rule = -int(np.sign(gradient)) if abs(gradient) >= 1e-9 else 0
    said = int(np.sign(score))
    if said == rule != 0:
        return rule, None
    detail = f"mid-range rule {_limit(rule)}, check {_limit(said)} (score {score:+.2f})"
    if said != 0:
        return said, _closing_warning(name, f"closing direction taken from the check: {detail}", said)
    if rule != 0:
        return rule, _closing_warning(name, f"closing direction unsure: {detail}", rule)
    return 0, _closing_warning(name, f"no clear closing direction ({detail}); held as spread", 0)


def _limit(sign: int) -> str:
    return {1: "upper limit", -1: "lower limit", 0: "no answer"}[sign]


def _closing_warning(name: str, message: str, sign: int) -> HandWarning:
    """A closing warning for DoF ``name`` whose fix writes ``sign`` (the analysis' choice) or its opposite."""
    hint = f"{name} = {sign:+d}" if sign != 0 else f"{name} = +1 or -1"
    return HandWarning(name, message, f"closing.{name}", hint)


def _fingers_without_closing(hand: HandFrame, closing: np.ndarray) -> list[HandWarning]:
    """A warning for each finger that has DoF but none that closes it."""
    out = []
    for f, dofs in enumerate(hand.finger_dofs):
        if dofs and not np.any(closing[list(dofs)] != 0):
            name = hand.dof_names[dofs[-1]]
            tip = hand.finger_paths[f][-1].child if hand.finger_paths[f] else f"finger {f}"
            out.append(
                HandWarning(
                    name,
                    f"the finger ending at {tip} has no DoF that closes it",
                    f"closing.{name}",
                    f"{name} = +1 or -1",
                )
            )
    return out


def ray_exit(prim: Primitive, T_wrist_link: np.ndarray, origin: np.ndarray, direction: np.ndarray) -> float:
    """Distance along ``direction`` from ``origin`` (inside the primitive) to where the ray leaves it."""
    T = T_wrist_link @ prim.T_link_prim
    R, t = T[:3, :3], T[:3, 3]
    o, d = R.T @ (origin - t), R.T @ direction
    if prim.code == BOX:
        half = prim.size / 2
        ok = np.abs(d) > 1e-12
        ts = np.full(3, np.inf)
        ts[ok] = (np.sign(d[ok]) * half[ok] - o[ok]) / d[ok]
        return float(max(0.0, ts.min()))
    if prim.code == CYLINDER:
        length, r = prim.size[0], prim.size[1]
        t_cap = ((np.sign(d[2]) * length / 2 - o[2]) / d[2]) if abs(d[2]) > 1e-12 else np.inf
        a = d[0] ** 2 + d[1] ** 2
        t_side = np.inf
        if a > 1e-12:
            bq = 2 * (o[0] * d[0] + o[1] * d[1])
            cq = o[0] ** 2 + o[1] ** 2 - r * r
            t_side = (-bq + math.sqrt(max(bq * bq - 4 * a * cq, 0.0))) / (2 * a)
        return float(max(0.0, min(t_cap, t_side)))
    if prim.code == SPHERE:
        r = prim.size[0]
        bq = float(o @ d)
        return float(max(0.0, -bq + math.sqrt(max(bq * bq - (o @ o - r * r), 0.0))))
    return 0.0
