"""Area-weighted surface point sampling with normals."""

from __future__ import annotations

import numpy as np
import trimesh

from ..errors import ObjectError


def sample_surface(mesh: trimesh.Trimesh, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Sample ``n`` points evenly (by area) on a triangle mesh, with their face normals.

    Faces are picked by stratified sampling of the cumulative area (the k-th point's uniform number lies in
    ``[k/n, (k+1)/n)``), so every face gets its share of points up to one; inside a face the point is uniform
    (square-root barycentric trick). The order is then shuffled, so any prefix is itself a random subset.

    Args:
        mesh: triangle mesh with (V, 3) vertices and (F, 3) faces, F >= 1 and positive total area.
        n: number of points, >= 1.
        seed: seed of a ``numpy.random.Generator``; the same seed gives identical arrays.

    Returns:
        points: (n, 3) float32.
        normals: (n, 3) float32 unit normals of the faces the points lie on (outward for outward winding).
    """
    if int(n) < 1:
        raise ObjectError(f"number of surface samples must be >= 1, got {n}")
    n = int(n)
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    tri = vertices[faces]  # (F, 3, 3)
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])  # (F, 3), length = 2 * area
    double_area = np.linalg.norm(cross, axis=1)  # (F,)
    total = float(double_area.sum())
    if not np.isfinite(total) or total <= 0.0:
        raise ObjectError("cannot sample a surface of zero area")

    rng = np.random.default_rng(seed)
    cdf = np.cumsum(double_area) / total  # (F,), last = 1
    u = (np.arange(n) + rng.random(n)) / n  # (n,) stratified in [0, 1)
    face = np.minimum(np.searchsorted(cdf, u, side="right"), len(faces) - 1)  # (n,)
    r1 = np.sqrt(rng.random(n))  # (n,)
    r2 = rng.random(n)  # (n,)
    w = np.stack([1.0 - r1, r1 * (1.0 - r2), r1 * r2], axis=1)  # (n, 3) barycentric weights
    points = np.einsum("nk,nkd->nd", w, tri[face])  # (n, 3)
    normals = cross[face] / double_area[face, None]  # (n, 3)
    order = rng.permutation(n)
    return points[order].astype(np.float32), normals[order].astype(np.float32)
