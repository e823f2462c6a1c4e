"""The contact features the success score reads: where a decoded hand touches the object.

For C candidates of one hand on one object, each a fixed-length vector (:data:`FEATURE_NAMES`): per finger
(the hand's first :data:`MAX_FINGERS`, in its fingertip order; absent fingers are zeros) whether it exists,
whether it touches, how deep its deepest contact lies and how many of its links touch; then the whole grasp's
fingers and links touching, the Ferrari–Canny ε of its fingers' deepest contacts (four-edge cones: the cheap
form, for ranking hundreds of candidates), its deepest penetration, how one-sided its contact normals are,
and where its contacts and wrist lie relative to the object's size.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..quality import ferrari_canny

MAX_FINGERS = 5
PER_FINGER = ("present", "touching", "depth_mm", "links_touching")
GLOBAL = (
    "fingers_touching_share",
    "links_touching",
    "epsilon",
    "penetration_mm",
    "normal_imbalance",
    "contact_centre_over_radius",
    "wrist_distance_over_radius",
    "radius_dm",
)
FEATURE_NAMES: tuple[str, ...] = (
    tuple(f"finger{f}_{n}" for f in range(MAX_FINGERS) for n in PER_FINGER) + GLOBAL
)
N_FEATURES = len(FEATURE_NAMES)
REACH = 0.003
"""m: a link within this of the surface touches it (the decode's bands lie inside it)."""


def contact_features(
    refiner: Any, T_object_wrist: np.ndarray, q: np.ndarray, points: np.ndarray, normals: np.ndarray
) -> np.ndarray:
    """(C, N_FEATURES) float32 features of grasps (T (C, 4, 4), q (C, D)) of ``refiner``'s hand (a
    :class:`~machagrasp.refine.ContactRefiner`) on the object given by surface ``points`` and outward
    ``normals`` (N, 3, object frame)."""
    T = np.asarray(T_object_wrist, dtype=np.float64).reshape(-1, 4, 4)
    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    c = refiner.contacts(q, T, points, normals, REACH)
    C = len(q)
    rho = max(float(np.linalg.norm(points, axis=1).max()), 1e-6)
    out = np.zeros((C, N_FEATURES))
    n_fingers = len(refiner.hand.fingertips)
    touch = c.touching  # (C, L)
    depth = np.where(touch, c.depth, -REACH)
    for f in range(min(n_fingers, MAX_FINGERS)):
        links = c.link_finger == f
        base = f * len(PER_FINGER)
        out[:, base] = 1.0
        if links.any():
            out[:, base + 1] = touch[:, links].any(axis=1)
            out[:, base + 2] = 1000.0 * depth[:, links].max(axis=1)
            out[:, base + 3] = touch[:, links].sum(axis=1)
    g = MAX_FINGERS * len(PER_FINGER)
    fingers_touching = np.array([len(np.unique(c.link_finger[t])) for t in touch])
    out[:, g] = fingers_touching / max(n_fingers, 1)
    out[:, g + 1] = touch.sum(axis=1)
    finger_of = c.link_finger
    for b in range(C):
        t = touch[b]
        if t.sum() < 2:
            continue
        p, n = c.point[b][t], -c.normal[b][t]
        # each touching finger's deepest contact
        fingers = finger_of[t]
        keep = [
            int(np.flatnonzero(fingers == f)[np.argmax(depth[b][t][fingers == f])])
            for f in np.unique(fingers)
        ]
        out[b, g + 2] = ferrari_canny(p[keep], n[keep], friction=1.0, torsion=0.02, radius=rho, n_edges=4)
        out[b, g + 4] = float(np.linalg.norm(n.sum(axis=0))) / len(n)
        out[b, g + 5] = float(np.linalg.norm(p.mean(axis=0))) / rho
    out[:, g + 3] = 1000.0 * np.where(touch, np.maximum(c.depth, 0.0), 0.0).max(axis=1, initial=0.0)
    out[:, g + 6] = np.linalg.norm(T[:, :3, 3], axis=1) / rho
    out[:, g + 7] = 10.0 * rho
    return out.astype(np.float32)
