"""Approximating a link's collision geometry by one primitive (the paper's box / cylinder / sphere code).

A link whose collision is a single primitive keeps it exactly. Anything else (meshes, several elements) is
fitted: we compute an enclosing box (oriented along the link axes or the principal axes, whichever is
smaller), cylinders along each box axis and a sphere around the box centre, and keep the one with the
smallest volume. Fits are cached per point set (hands reuse one mesh for many links).
"""

from __future__ import annotations

import functools

import numpy as np

from ..geometry import make_transform
from ._types import BOX, CYLINDER, DUMMY, SPHERE, Geometry, Primitive, frozen_array


def _dummy() -> Primitive:
    return Primitive(DUMMY, frozen_array(np.eye(4)), frozen_array(np.zeros(3)))


def _exact(g: Geometry) -> Primitive:
    if g.kind == "box":
        return Primitive(BOX, g.T_link_geom, frozen_array(g.size))
    if g.kind == "cylinder":
        r, length = g.size
        return Primitive(CYLINDER, g.T_link_geom, frozen_array([length, r, 0.0]))
    (r,) = g.size
    return Primitive(SPHERE, g.T_link_geom, frozen_array([r, 0.0, 0.0]))


def _hull_points(points: np.ndarray) -> np.ndarray:
    """Vertices of the convex hull (fewer points, same enclosing shapes)."""
    if len(points) < 5:
        return points
    try:
        from scipy.spatial import ConvexHull

        return points[ConvexHull(points).vertices]
    except Exception:  # flat or degenerate point sets
        return points


def _candidates(points: np.ndarray) -> list[Primitive]:
    """Enclosing box, three cylinders and a sphere. The box's axes are the better (smaller) of the link's
    own axes and the principal axes; cylinders run along the box axes, centred on the box's axis."""
    centred = points - points.mean(axis=0)
    _, _, vt = np.linalg.svd(centred, full_matrices=False)
    pca = vt.T if vt.shape == (3, 3) else np.eye(3)
    if np.linalg.det(pca) < 0:
        pca[:, 2] *= -1
    best = None
    for R in (np.eye(3), pca):
        local = points @ R
        lo, hi = local.min(axis=0), local.max(axis=0)
        vol = float(np.prod(np.maximum(hi - lo, 1e-6)))
        if best is None or vol < best[0]:
            best = (vol, R, lo, hi)
    assert best is not None
    _, R, lo, hi = best
    centre_local = (lo + hi) / 2
    out = [
        Primitive(
            BOX, frozen_array(make_transform(R, R @ centre_local)), frozen_array(np.maximum(hi - lo, 1e-6))
        )
    ]
    local = points @ R - centre_local
    for k in range(3):
        a, b = (k + 1) % 3, (k + 2) % 3
        radius = float(np.sqrt((local[:, a] ** 2 + local[:, b] ** 2).max()))
        Rc = np.stack([R[:, a], R[:, b], R[:, k]], axis=1)  # cylinder axis = local z
        out.append(
            Primitive(
                CYLINDER,
                frozen_array(make_transform(Rc, R @ centre_local)),
                frozen_array([max(hi[k] - lo[k], 1e-6), max(radius, 1e-6), 0.0]),
            )
        )
    radius = float(np.sqrt((local**2).sum(axis=1).max()))
    out.append(
        Primitive(
            SPHERE, frozen_array(make_transform(t=R @ centre_local)), frozen_array([max(radius, 1e-6), 0, 0])
        )
    )
    return out


def fit_points(points: np.ndarray) -> Primitive:
    """Smallest-volume enclosing primitive of (P, 3) points given in the link frame."""
    pts = np.ascontiguousarray(points, dtype=np.float64)
    return _fit_cached(pts.tobytes(), pts.shape[0])


@functools.lru_cache(maxsize=512)
def _fit_cached(data: bytes, n: int) -> Primitive:
    pts = _hull_points(np.frombuffer(data, dtype=np.float64).reshape(n, 3))
    return min(_candidates(pts), key=lambda p: p.volume)


def fit_primitive(collisions: tuple[Geometry, ...]) -> Primitive:
    """The primitive standing for a link: exact for one primitive, fitted otherwise, dummy when empty."""
    if not collisions:
        return _dummy()
    if len(collisions) == 1 and collisions[0].kind != "mesh":
        return _exact(collisions[0])
    return fit_points(np.concatenate([g.sample_points() for g in collisions]))
