"""Reading hand meshes (collision and visual) into plain arrays, cached per file in the process."""

from __future__ import annotations

import functools
import warnings
from pathlib import Path

import numpy as np

from ..errors import MissingMeshError


@functools.lru_cache(maxsize=256)
def _load_cached(path: str, mtime_ns: int) -> tuple[np.ndarray, np.ndarray]:
    import trimesh

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        loaded = trimesh.load(path, force="mesh", process=False, skip_materials=True)
    if not isinstance(loaded, trimesh.Trimesh):
        raise ValueError(f"no triangle mesh in {path}")
    v = np.asarray(loaded.vertices, dtype=np.float64)
    f = np.asarray(loaded.faces, dtype=np.int64)
    v.setflags(write=False)
    f.setflags(write=False)
    return v, f


def load_mesh_arrays(path: Path, source: str = "", element: str = "") -> tuple[np.ndarray, np.ndarray]:
    """(V, 3) float64 vertices and (F, 3) int64 faces of a mesh file, unscaled.

    Raises :class:`MissingMeshError` when the file is missing, unreadable or holds no triangles.
    """
    try:
        stat = path.stat()
    except OSError:
        raise MissingMeshError(
            f"mesh file {path} not found",
            source=source or None,
            element=element or None,
            fix="put the mesh there or correct the filename",
        ) from None
    try:
        v, f = _load_cached(str(path), stat.st_mtime_ns)
    except Exception as e:  # trimesh raises many kinds of errors on corrupt files
        raise MissingMeshError(
            f"cannot read mesh {path.name} ({type(e).__name__}: {e})",
            source=source or None,
            element=element or None,
            fix="convert it to a valid .stl/.obj/.ply (trimesh must be able to load it)",
        ) from None
    if len(f) == 0 or len(v) == 0 or not np.all(np.isfinite(v)):
        raise MissingMeshError(
            f"mesh {path.name} is empty or has non-finite vertices",
            source=source or None,
            element=element or None,
            fix="export the mesh again",
        )
    return v, f
