"""Independent checks of the automatic hand analysis, and the warnings where it is unsure.

The closing rule reads the gradient of the fingertips' distance to the grasp centre at the mid-range pose,
which fails where the mid-range pose is already curled past the grasp centre. The check asks the same
question two other ways:

* **curl**: closing turns a finger towards the approach line (the line from the palm centre through the grasp
  centre). A joint with axis ``a`` on a finger whose knuckle (its first flexion joint) lies ``u`` off that
  line closes along ``+q`` when a positive turn about ``a`` takes the approach direction ``n`` towards
  ``-u``: ``a . (n x -u) > 0``; a prismatic joint closes along ``+q`` when ``a . -u > 0`` (``u`` measured at
  its fingertip). The answer is the mean of those signed cosines over the joints a DoF drives (mimic
  followers included, signed by their multipliers) and over the mid-range and :data:`CHECK_POSES` random
  poses, in the palm frame. It does not depend on how far a finger is curled, so an over-curled mid-range
  does not mislead it; it is unclear only for a finger on the approach line or a joint across it.
* **pose range** (where the curl is unclear): with the other joints at random poses, which end of the DoF's
  range brings the fingertips of its fingers nearer the grasp centre, nearer the palm centre and nearer the
  other fingertips? Each is the mean over the poses of +1 (the upper end), -1 (the lower end) or 0.

The approach axis is checked against the cloud of fingertip positions over random poses: the axis should
point from the palm towards that cloud.

Every doubt becomes a :class:`HandWarning` that names the ``.hand.toml`` key settling it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ._kinematics import HandKinematics

CHECK_POSES = 16
"""Random poses the curl is averaged over (with the mid-range one), and the poses (of the other joints) at
which the pose-range check compares the two ends of a DoF's range."""
CHECK_MARGIN = 0.1
"""The two ends compared: this share of the range inside each limit."""
CURL_CLEAR = 0.3
"""|curl| from which the curl check answers; below it the pose-range components decide."""
RANGE_CLEAR = 0.5
"""|pose-range component| (or mean of them) from which it answers when the curl does not."""
ON_LINE_M = 0.004
"""m: a knuckle this close to the approach line has no inward direction; its fingertip is used instead."""
APPROACH_MAX_DEG = 45.0
"""The approach axis may differ by at most this from the palm -> fingertip-cloud direction."""


@dataclass(frozen=True)
class HandWarning:
    """Something the automatic analysis is unsure of, and the ``.hand.toml`` line that settles it."""

    subject: str
    """What it is about: a DoF name, ``approach_axis`` or ``palm_link``."""
    message: str
    """What is unsure, in words."""
    key: str
    """The ``.hand.toml`` key that settles it (``closing.<dof>``, ``approach_axis``, ``palm_link``)."""
    suggestion: str
    """A TOML line for that key (under ``[closing]`` for a closing key)."""

    @property
    def fix(self) -> str:
        """What to write, and where in the file."""
        if self.key.startswith("closing."):
            return f"[closing] {self.suggestion} (the analysis' choice; the other sign if that end opens the finger)"
        return self.suggestion

    def __str__(self) -> str:
        return f"{self.subject}: {self.message} -> set {self.fix} in the hand's .hand.toml"


@dataclass(frozen=True)
class Drive:
    """One joint a DoF moves on one finger, over the check's poses, in the palm frame."""

    axis: np.ndarray
    """(P, 3) the joint's unit axis at each pose."""
    anchor: np.ndarray
    """(P, 3) the point whose offset from the approach line says which way is in: the finger's knuckle for a
    revolute joint, its fingertip for a prismatic one (or where the knuckle lies on the line)."""
    prismatic: bool
    multiplier: float
    """d(joint)/d(DoF): 1 for the DoF's own joint, the mimic multiplier for a follower."""


@dataclass(frozen=True)
class ClosingCheck:
    """The independent closing check of every DoF."""

    components: np.ndarray
    """(D, 4) in [-1, 1], + for the upper end: the curl, then the pose-range components towards the grasp
    centre, towards the palm centre and towards the other fingertips. The pose-range ones are computed only
    for a DoF whose curl is unclear (NaN elsewhere, and for the last with one fingertip); all 0 for a DoF
    not checked (spread and wrist DoF)."""
    score: np.ndarray
    """(D,) the check's answer: the curl where it is clear (|curl| >= :data:`CURL_CLEAR`), else the pose-range
    answer (:func:`_range_score`), else 0."""


def closing_check(
    kin: HandKinematics,
    limits: tuple[np.ndarray, np.ndarray],
    approach: tuple[np.ndarray, np.ndarray],
    palm_approach: tuple[np.ndarray, np.ndarray],
    finger_dofs: Sequence[tuple[int, ...]],
    drives: Sequence[Sequence[Drive]],
) -> ClosingCheck:
    """The :class:`ClosingCheck` of a hand with ``limits`` (lower, upper), each (D,); ``approach`` = (palm
    centre, grasp centre) (3,) in the wrist frame; ``palm_approach`` = (palm centre, unit approach axis) (3,)
    in the palm frame; ``finger_dofs``: the DoF on each finger; ``drives``: for each DoF, the joints it
    moves (empty for a DoF not to check: its components and score are 0)."""
    curl = np.array([_curl(d, *palm_approach) for d in drives])
    unclear = [d for d in range(len(drives)) if abs(curl[d]) < CURL_CLEAR and drives[d]]
    ranged = np.full((len(drives), 3), np.nan)
    if unclear:
        ranged[unclear] = _pose_range(kin, limits, approach, finger_dofs, unclear)
    ranged_score = np.array([_range_score(r) for r in ranged])
    score = np.where(np.abs(curl) >= CURL_CLEAR, curl, ranged_score)
    components = np.concatenate([curl[:, None], ranged], axis=1)
    components[[d for d in range(len(drives)) if not drives[d]]] = 0.0
    return ClosingCheck(components, score)


def _range_score(components: np.ndarray) -> float:
    """The pose-range answer from its (3,) components: the palm component where it is clear (the closed end
    of a finger is nearer the palm; it misleads only where a range bends a finger back past the palm, and
    there the curl is clear), else the mean of the three where that is clear, else 0."""
    if not np.isfinite(components).any():
        return 0.0
    if abs(components[1]) >= RANGE_CLEAR:
        return float(components[1])
    mean = float(np.nanmean(components))
    return mean if abs(mean) >= RANGE_CLEAR else 0.0


def _curl(drives: Sequence[Drive], palm_centre: np.ndarray, n: np.ndarray) -> float:
    """The curl of one DoF: the mean over its drives and their poses of the signed cosine (module
    docstring); poses whose anchor lies on the approach line do not count."""
    out = []
    for dr in drives:
        rel = dr.anchor - palm_centre
        u = rel - (rel @ n)[:, None] * n
        norm = np.linalg.norm(u, axis=1)
        ok = norm >= 1e-9
        if not ok.any():
            continue
        inward = -u[ok] / norm[ok, None]
        along = inward if dr.prismatic else np.cross(n, inward)
        out.append(float(np.sign(dr.multiplier)) * np.einsum("pi,pi->p", dr.axis[ok], along))
    return float(np.mean(np.concatenate(out))) if out else 0.0


def _pose_range(
    kin: HandKinematics,
    limits: tuple[np.ndarray, np.ndarray],
    approach: tuple[np.ndarray, np.ndarray],
    finger_dofs: Sequence[tuple[int, ...]],
    dofs: Sequence[int],
) -> np.ndarray:
    """(len(dofs), 3) the pose-range components of ``dofs`` (module docstring)."""
    (lower, upper), (palm_centre, grasp_centre) = limits, approach
    D, T, K = len(lower), len(finger_dofs), len(dofs)
    poses = np.random.default_rng(0).uniform(lower, upper, size=(CHECK_POSES, D))
    ends = np.repeat(poses[None, None], 2, axis=0).repeat(K, axis=1)  # (2, K, n, D)
    span = upper - lower
    idx, sel = np.arange(K), np.asarray(dofs)
    ends[0, idx, :, sel] = (lower + CHECK_MARGIN * span)[sel, None]
    ends[1, idx, :, sel] = (upper - CHECK_MARGIN * span)[sel, None]
    tips = kin.tip_positions(ends.reshape(-1, D)).numpy().reshape(2, K, CHECK_POSES, T, 3)
    on = np.zeros((K, T))
    for f, fdofs in enumerate(finger_dofs):
        for k, d in enumerate(dofs):
            on[k, f] = float(d in fdofs)
    return np.stack(
        [
            _towards(np.linalg.norm(tips - grasp_centre, axis=-1), on),
            _towards(np.linalg.norm(tips - palm_centre, axis=-1), on),
            _towards(_pair_distance(tips), on) if T > 1 else np.full(K, np.nan),
        ],
        axis=1,
    )


def _pair_distance(tips: np.ndarray) -> np.ndarray:
    """(..., T, 3) -> (..., T): each fingertip's summed distance to the other fingertips."""
    return np.linalg.norm(tips[..., :, None, :] - tips[..., None, :, :], axis=-1).sum(axis=-1)


def _towards(dist: np.ndarray, on: np.ndarray) -> np.ndarray:
    """(2, D, n, T) distances at the lower and upper ends, (D, T) which tips each DoF moves -> (D,) the mean
    over poses of sign(lower-end sum - upper-end sum) over those tips."""
    total = np.einsum("ednt,dt->edn", dist, on)
    return np.sign(total[0] - total[1]).mean(axis=1) * (on.sum(axis=1) > 0)


@dataclass(frozen=True)
class ApproachCheck:
    """The approach axis against the fingertip cloud over random poses."""

    cloud_axis: np.ndarray
    """(3,) unit vector palm centre -> centroid of the fingertip cloud (wrist frame)."""
    angle_deg: float
    """Angle between the approach axis and ``cloud_axis``."""


def approach_check(cloud: np.ndarray, palm_centre: np.ndarray, axis: np.ndarray) -> ApproachCheck:
    """The :class:`ApproachCheck` of the approach ``axis`` (3,) from ``palm_centre`` (3,) against ``cloud``
    (N, 3), fingertip positions over random poses (wrist frame)."""
    v = cloud.mean(axis=0) - palm_centre
    cloud_axis = v / max(float(np.linalg.norm(v)), 1e-9)
    angle = float(np.degrees(np.arccos(np.clip(cloud_axis @ axis, -1.0, 1.0))))
    return ApproachCheck(cloud_axis, angle)
