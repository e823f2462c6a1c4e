"""The contact features the success score reads: where a decoded hand touches the object.

For C candidates of one hand on one object, each a fixed-length vector (:data:`FEATURE_NAMES`), twice: at
the articulation itself and at the hold test's squeeze target (each flex joint a tenth of its range further
closed, where the position drives aim and so where the fingers press). Each time, per finger (the hand's
first :data:`MAX_FINGERS`, in its fingertip order; absent fingers are zeros) whether it touches, how deep its
deepest contact lies and how many of its links touch; then the whole grasp's fingers and links touching, the
Ferrari–Canny ε of its fingers' deepest contacts (four-edge cones: the cheap form, for ranking hundreds of
candidates), its deepest penetration, how one-sided its contact normals are and where its contacts lie
relative to the object's size. Then which fingers exist, and where the wrist and the fingertips lie relative
to the object.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..quality import ferrari_canny_batch

MAX_FINGERS = 5
PER_FINGER = ("touching", "depth_mm", "links_touching")
PER_STATE = (
    "fingers_touching_share",
    "links_touching",
    "epsilon",
    "penetration_mm",
    "normal_imbalance",
    "contact_centre_over_radius",
)
STATES = ("at_q", "at_squeeze")
GEOMETRY = ("wrist_distance_over_radius", "tip_centre_over_radius", "tip_spread_over_radius", "radius_dm")
FEATURE_NAMES: tuple[str, ...] = (
    tuple(f"finger{f}_present" for f in range(MAX_FINGERS))
    + tuple(
        f"{state}_{name}"
        for state in STATES
        for name in (*(f"finger{f}_{n}" for f in range(MAX_FINGERS) for n in PER_FINGER), *PER_STATE)
    )
    + GEOMETRY
)
N_FEATURES = len(FEATURE_NAMES)
REACH = 0.003
"""m: a link within this of the surface touches it (the decode's bands lie inside it)."""
SQUEEZE = 0.1
"""Fraction of each flex joint's range the squeeze target lies past q (the strict hold test's)."""


def _state_features(c: Any, n_fingers: int, rho: float) -> np.ndarray:
    """(C, len(PER_FINGER) * MAX_FINGERS + len(PER_STATE)) features of one state's contacts."""
    touch = c.touching  # (C, L)
    C = len(touch)
    out = np.zeros((C, MAX_FINGERS * len(PER_FINGER) + len(PER_STATE)))
    depth = np.where(touch, c.depth, -REACH)
    for f in range(min(n_fingers, MAX_FINGERS)):
        links = c.link_finger == f
        if links.any():
            base = f * len(PER_FINGER)
            out[:, base] = touch[:, links].any(axis=1)
            out[:, base + 1] = 1000.0 * depth[:, links].max(axis=1)
            out[:, base + 2] = touch[:, links].sum(axis=1)
    g = MAX_FINGERS * len(PER_FINGER)
    out[:, g] = np.array([len(np.unique(c.link_finger[t])) for t in touch]) / max(n_fingers, 1)
    out[:, g + 1] = touch.sum(axis=1)
    # ε of each grasp's fingers' deepest contacts, finger by finger in the hand's order
    finger_ids = np.unique(c.link_finger)
    deepest = np.where(touch, depth, -np.inf)
    pick = np.zeros((C, len(finger_ids)), dtype=np.int64)  # each finger's deepest touching link
    for i, f in enumerate(finger_ids):
        links = np.flatnonzero(c.link_finger == f)
        pick[:, i] = links[deepest[:, links].argmax(axis=1)]
    rows = np.arange(C)[:, None]
    several = touch.sum(axis=1) >= 2
    out[:, g + 2] = ferrari_canny_batch(
        c.point[rows, pick],
        -c.normal[rows, pick],
        touch[rows, pick] & several[:, None],
        friction=1.0,
        torsion=0.02,
        radius=rho,
        n_edges=4,
    )
    count = np.maximum(touch.sum(axis=1), 1)
    inward = np.where(touch[..., None], -c.normal, 0.0).sum(axis=1)
    centre = np.where(touch[..., None], c.point, 0.0).sum(axis=1) / count[:, None]
    out[:, g + 4] = np.where(several, np.linalg.norm(inward, axis=1) / count, 0.0)
    out[:, g + 5] = np.where(several, np.linalg.norm(centre, axis=1) / rho, 0.0)
    out[:, g + 3] = 1000.0 * np.where(touch, np.maximum(c.depth, 0.0), 0.0).max(axis=1, initial=0.0)
    return out


def contact_features(
    refiner: Any, T_object_wrist: np.ndarray, q: np.ndarray, points: np.ndarray, normals: np.ndarray
) -> np.ndarray:
    """(C, N_FEATURES) float32 features of grasps (T (C, 4, 4), q (C, D)) of ``refiner``'s hand (a
    :class:`~machagrasp.refine.ContactRefiner`) on the object given by surface ``points`` and outward
    ``normals`` (N, 3, object frame)."""
    import torch

    hand = refiner.hand
    T = np.asarray(T_object_wrist, dtype=np.float64).reshape(-1, 4, 4)
    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    rho = max(float(np.linalg.norm(points, axis=1).max()), 1e-6)
    n_fingers = len(hand.fingertips)
    squeezed = np.clip(
        q + SQUEEZE * (hand.upper - hand.lower) * hand.closing_direction, hand.lower, hand.upper
    )
    present = np.zeros((len(q), MAX_FINGERS))
    present[:, : min(n_fingers, MAX_FINGERS)] = 1.0
    states = [
        _state_features(refiner.contacts(x, T, points, normals, REACH), n_fingers, rho) for x in (q, squeezed)
    ]
    tips = hand.kinematics(torch.float64).tip_positions(q).numpy()  # (C, n_tips, 3) wrist frame
    tips_obj = np.einsum("cij,ctj->cti", T[:, :3, :3], tips) + T[:, None, :3, 3]
    geometry = np.stack(
        [
            np.linalg.norm(T[:, :3, 3], axis=1) / rho,
            np.linalg.norm(tips_obj.mean(axis=1), axis=1) / rho,
            np.linalg.norm(tips_obj - tips_obj.mean(axis=1, keepdims=True), axis=2).mean(axis=1) / rho,
            np.full(len(q), 10.0 * rho),
        ],
        axis=1,
    )
    return np.concatenate([present, *states, geometry], axis=1).astype(np.float32)
