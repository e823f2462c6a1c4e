"""Convex collision geometry: the hull, or a CoACD decomposition cached on disk."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import trimesh
from scipy.spatial import ConvexHull, QhullError

from .._io import atomic_write
from ..errors import ObjectError
from ..paths import cache_dir

_LOG = logging.getLogger(__name__)
_CACHE_VERSION = "1"
_WORKER = Path(__file__).with_name("_coacd_worker.py")


@dataclasses.dataclass(frozen=True)
class ConvexDecompositionConfig:
    """CoACD settings, chosen so that one object takes seconds, not minutes, on a shared laptop core.

    CoACD's run time depends less on its search budget than on how many parts the search produces before
    merging (a poor search can yield 100+ parts and take minutes), so the search budget is kept moderate and
    the wall time is bounded by running CoACD in a child process with ``timeout_s``.
    """

    threshold: float = 0.08
    """Concavity threshold (CoACD's default 0.05 is finer and slower; 0.1 is coarse)."""
    preprocess_resolution: int = 30
    """Voxel resolution of CoACD's manifold pre-processing (only used for non-manifold input)."""
    resolution: int = 500
    """Surface samples per cut evaluation (CoACD default 2000)."""
    mcts_iterations: int = 30
    """Monte-Carlo tree search iterations per cut (CoACD default 150)."""
    mcts_nodes: int = 10
    """Child nodes per search node (CoACD default 20)."""
    mcts_max_depth: int = 2
    """Search depth (CoACD default 3)."""
    max_hull_vertices: int = 64
    """Most vertices of one convex part (MuJoCo builds one convex mesh per part): CoACD's limit, and every part
    :meth:`ObjectModel.convex_parts` returns is reduced to it (see :func:`convex_hull_mesh`)."""
    seed: int = 0
    """CoACD's random seed: the decomposition is reproducible."""
    timeout_s: float = 120.0
    """Wall-clock limit of one CoACD run; past it the convex hull is used (with a warning, not cached)."""
    convex_tol: float = 0.02
    """Tolerance of :meth:`ObjectModel.is_convex`: a mesh this close to its hull is used as one hull."""

    def coacd_params(self, max_parts: int) -> dict[str, object]:
        """Keyword arguments of ``coacd.run_coacd`` (everything that changes the result)."""
        return {
            "threshold": float(self.threshold),
            "max_convex_hull": int(max_parts),
            "preprocess_mode": "auto",
            "preprocess_resolution": int(self.preprocess_resolution),
            "resolution": int(self.resolution),
            "mcts_nodes": int(self.mcts_nodes),
            "mcts_iterations": int(self.mcts_iterations),
            "mcts_max_depth": int(self.mcts_max_depth),
            "max_ch_vertex": int(self.max_hull_vertices),
            "seed": int(self.seed),
        }


def convex_cache_path(mesh: trimesh.Trimesh, max_parts: int, config: ConvexDecompositionConfig) -> Path:
    """Cache file ``cache_dir()/convex/<sha1>.npz``, keyed by the mesh's bytes and CoACD's parameters."""
    digest = hashlib.sha1()
    digest.update(np.ascontiguousarray(mesh.vertices, dtype="<f8").tobytes())
    digest.update(np.ascontiguousarray(mesh.faces, dtype="<i8").tobytes())
    params = json.dumps(config.coacd_params(max_parts), sort_keys=True)
    digest.update(f"{_CACHE_VERSION}|{params}".encode())
    return cache_dir() / "convex" / f"{digest.hexdigest()}.npz"


def convex_hull_mesh(
    points: np.ndarray, max_vertices: int | None = None, *, source: str | None = None
) -> trimesh.Trimesh:
    """Convex hull of ``points`` as a watertight triangle mesh with outward winding.

    With ``max_vertices``, a hull with more vertices is replaced by the hull of a subset of them, chosen
    greedily (the points farthest outside the current hull, several per round): an inscribed polytope, as
    MuJoCo's own ``maxhullvert`` would build. It takes a few milliseconds for a few hundred points.

    Args:
        points: (N, 3) float, N >= 4, not all in one plane.
        max_vertices: most vertices of the result (>= 4), or ``None`` for no limit.

    Returns:
        Trimesh with (V, 3) float64 vertices (V <= max_vertices) and (F, 3) int64 faces.
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    try:
        hull = ConvexHull(pts)
        if max_vertices is not None and len(hull.vertices) > max_vertices:
            extreme = pts[np.sort(hull.vertices)]  # (V, 3)
            pts = extreme[_greedy_hull_subset(extreme, max(4, int(max_vertices)))]
            hull = ConvexHull(pts)
        return _qhull_mesh(pts, hull)
    except (QhullError, ValueError, IndexError) as exc:
        raise ObjectError(
            f"points have no 3D convex hull ({type(exc).__name__}); are they flat?",
            source=source,
            fix="use a mesh that encloses a volume",
        ) from exc


def limit_hull_vertices(parts: list[trimesh.Trimesh], max_vertices: int) -> list[trimesh.Trimesh]:
    """``parts`` with every part of more than ``max_vertices`` vertices replaced by a reduced hull."""
    return [
        p if len(p.vertices) <= max_vertices else convex_hull_mesh(p.vertices, max_vertices) for p in parts
    ]


def _qhull_mesh(points: np.ndarray, hull: ConvexHull) -> trimesh.Trimesh:
    """The ``hull`` of (N, 3) ``points`` as a mesh: qhull's triangles, each wound so its normal points out."""
    used = np.sort(hull.vertices)
    remap = np.full(len(points), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    faces = np.asarray(hull.simplices, dtype=np.int64)  # (F, 3) indices into points
    tri = points[faces]  # (F, 3, 3)
    # the sign of det[b - a, c - a, n] = (b - a) x (c - a) . n: negative when the triangle faces inward
    flip = (
        np.linalg.det(np.stack([tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0], hull.equations[:, :3]], 1)) < 0
    )
    faces[flip] = faces[flip][:, ::-1]
    return trimesh.Trimesh(vertices=points[used].copy(), faces=remap[faces], process=False)


def _greedy_hull_subset(points: np.ndarray, k: int) -> np.ndarray:
    """Indices of at most ``k`` of the (N, 3) hull vertices ``points`` whose hull approximates theirs.

    Starts from 8 farthest-point samples; each round adds, for up to half the remaining budget of hull faces,
    the point farthest outside that face (the points farthest outside first).
    """
    centre = points.mean(axis=0)
    chosen = [int(np.argmax(np.linalg.norm(points - centre, axis=1)))]
    nearest = np.linalg.norm(points - points[chosen[0]], axis=1)  # (N,) distance to the chosen set
    while len(chosen) < min(8, k):
        chosen.append(int(np.argmax(nearest)))
        nearest = np.minimum(nearest, np.linalg.norm(points - points[chosen[-1]], axis=1))
    tol = 1e-9 * float(np.ptp(points, axis=0).max())
    while len(chosen) < k:
        eq = ConvexHull(points[chosen]).equations  # (F, 4): n . x + d <= 0 inside
        dist = points @ eq[:, :3].T + eq[:, 3]  # (N, F)
        far = dist.max(axis=1)  # (N,) distance outside the current hull (<= 0: inside)
        far[chosen] = -np.inf
        outside = np.flatnonzero(far > tol)
        if len(outside) == 0:
            break
        by_distance = outside[np.argsort(-far[outside], kind="stable")]
        owner = dist[by_distance].argmax(axis=1)  # (M,) the face each point lies farthest outside
        _, first = np.unique(owner, return_index=True)
        candidates = by_distance[np.sort(first)]  # one point per face, farthest first
        chosen.extend(int(i) for i in candidates[: max(1, (k - len(chosen)) // 2)])
    return np.asarray(chosen, dtype=np.int64)


def cached_convex_parts(
    mesh: trimesh.Trimesh, max_parts: int, config: ConvexDecompositionConfig
) -> list[trimesh.Trimesh] | None:
    """The cached decomposition of ``mesh``, or ``None`` when there is none (or it is unreadable)."""
    return _read_parts(convex_cache_path(mesh, max_parts, config))


def convex_parts(
    mesh: trimesh.Trimesh,
    *,
    max_parts: int = 16,
    config: ConvexDecompositionConfig | None = None,
    convex: bool | None = None,
    source: str | None = None,
) -> list[trimesh.Trimesh]:
    """Convex parts of ``mesh`` (same frame), at most ``max_parts``.

    Args:
        mesh: triangle mesh, (V, 3) vertices and (F, 3) faces.
        convex: whether the mesh is (nearly) convex, if already known; a convex mesh gives ``[hull]``.
            ``None`` tests it with the volume ratio (watertight meshes only; open ones are decomposed).
        source: name used in warnings and errors.

    Returns:
        List of watertight convex meshes with outward winding, each with at most ``config.max_hull_vertices``
        vertices. Decompositions are read from / written to the disk cache; a failed or timed-out CoACD run
        gives ``[hull]`` with a warning and is not cached.
    """
    if max_parts < 1:
        raise ObjectError(f"max_parts must be >= 1, got {max_parts}", source=source)
    cfg = config or ConvexDecompositionConfig()
    if convex is None:
        convex = bool(mesh.is_volume and mesh.volume >= (1.0 - cfg.convex_tol) * mesh.convex_hull.volume)
    if convex or max_parts == 1:
        return [_hull(mesh, cfg.max_hull_vertices, source)]

    path = convex_cache_path(mesh, max_parts, cfg)
    cached = _read_parts(path)
    if cached is not None:
        return limit_hull_vertices(cached, cfg.max_hull_vertices)
    start = time.perf_counter()
    try:
        parts = _run_coacd(mesh, cfg.coacd_params(max_parts), cfg.timeout_s)
    except Exception as exc:  # CoACD missing, crashing, timing out or failing on odd input
        warnings.warn(
            f"{source or 'mesh'}: convex decomposition failed ({type(exc).__name__}: {exc}); "
            "using the convex hull as collision geometry",
            stacklevel=2,
        )
        return [_hull(mesh, cfg.max_hull_vertices, source)]
    _LOG.info("CoACD: %d parts in %.1f s (%s)", len(parts), time.perf_counter() - start, source)
    _write_parts(path, parts)
    return limit_hull_vertices(parts, cfg.max_hull_vertices)


def _hull(mesh: trimesh.Trimesh, max_vertices: int, source: str | None) -> trimesh.Trimesh:
    return convex_hull_mesh(np.asarray(mesh.vertices), max_vertices, source=source)


def _run_coacd(mesh: trimesh.Trimesh, params: dict[str, object], timeout_s: float) -> list[trimesh.Trimesh]:
    """CoACD in a child process (``_coacd_worker.py``), killed after ``timeout_s`` seconds."""
    with tempfile.TemporaryDirectory(prefix="machagrasp_coacd_") as tmp:
        in_path, out_path = Path(tmp) / "in.npz", Path(tmp) / "out.npz"
        np.savez(
            in_path,
            vertices=np.asarray(mesh.vertices, dtype=np.float64),
            faces=np.asarray(mesh.faces, dtype=np.int32),
        )
        try:
            done = subprocess.run(
                [sys.executable, str(_WORKER), str(in_path), str(out_path), json.dumps(params)],
                capture_output=True,
                text=True,
                timeout=timeout_s,
                check=False,
            )
        except subprocess.TimeoutExpired:
            raise TimeoutError(f"CoACD took longer than {timeout_s:g} s") from None
        if done.returncode != 0:
            tail = (done.stderr or "").strip().splitlines()[-1:] or [f"exit status {done.returncode}"]
            raise RuntimeError(f"CoACD worker failed: {tail[0][:200]}")
        raw = _read_parts(out_path, warn=False)
    if raw is None:
        raise RuntimeError("CoACD worker wrote no result")
    parts = []
    for part in raw:
        if len(part.faces) < 4:
            continue
        if part.volume < 0:  # make the winding outward
            part.invert()
        if part.volume > 0:
            parts.append(part)
    if not parts:
        raise RuntimeError("CoACD returned no part with positive volume")
    return parts


def _read_parts(path: Path, warn: bool = True) -> list[trimesh.Trimesh] | None:
    """Parts stored by :func:`_write_parts` (or the worker); ``None`` if absent or unreadable."""
    if not path.is_file():
        return None
    try:
        with np.load(path) as data:
            vertices, faces = data["vertices"], data["faces"]
            vertex_counts, face_counts = data["vertex_counts"], data["face_counts"]
        parts = []
        v_ends, f_ends = np.cumsum(vertex_counts), np.cumsum(face_counts)
        for v1, nv, f1, nf in zip(v_ends, vertex_counts, f_ends, face_counts):
            parts.append(
                trimesh.Trimesh(vertices=vertices[v1 - nv : v1], faces=faces[f1 - nf : f1], process=False)
            )
        if not parts:
            raise ValueError("no parts")
        return parts
    except Exception as exc:  # a truncated or foreign file: recompute
        if warn:
            warnings.warn(f"ignoring unreadable convex-decomposition cache {path} ({exc})", stacklevel=3)
        return None


def _write_parts(path: Path, parts: list[trimesh.Trimesh]) -> None:
    """Write atomically (temporary file + rename) so that concurrent workers never read half a file."""
    # same layout as the worker's output: parts concatenated, faces index within their own part
    vertices = np.concatenate([p.vertices for p in parts]).astype(np.float64)  # (sum V_i, 3)
    faces = np.concatenate([p.faces for p in parts]).astype(np.int64)  # (sum F_i, 3)
    vertex_counts = np.array([len(p.vertices) for p in parts], dtype=np.int64)  # (P,)
    face_counts = np.array([len(p.faces) for p in parts], dtype=np.int64)  # (P,)
    try:
        atomic_write(
            path,
            lambda handle: np.savez(
                handle, vertices=vertices, faces=faces, vertex_counts=vertex_counts, face_counts=face_counts
            ),
        )
    except OSError as exc:
        warnings.warn(f"could not write convex-decomposition cache {path} ({exc})", stacklevel=3)
