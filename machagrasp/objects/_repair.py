"""Checking and repairing a parsed mesh: finite vertices, no degenerate faces, outward winding, metre scale."""

from __future__ import annotations

import logging
import math

import numpy as np
import trimesh

from ..errors import ObjectLoadError, ObjectScaleError

_LOG = logging.getLogger(__name__)

MAX_EXTENT_M = 1.0
"""Largest accepted bounding-box side after scaling: larger meshes are almost surely in millimetres."""
MIN_EXTENT_M = 0.005
"""Smallest accepted *largest* bounding-box side after scaling (5 mm)."""
MIN_THICKNESS_M = 1e-4
"""Smallest accepted *smallest* bounding-box side (0.1 mm): a flat sheet has no volume to grasp or simulate."""


def repair_mesh(vertices: np.ndarray, faces: np.ndarray, source: str) -> trimesh.Trimesh:
    """Validate raw arrays and return a cleaned mesh (a new object; the inputs are not modified).

    Args:
        vertices: (V, 3) float, source units.
        faces: (F, 3) int indices into ``vertices``.
        source: file name (or upload name) for error messages.

    Raises:
        ObjectLoadError: no faces, NaN/inf vertices, indices out of range, or nothing left after removing
            degenerate and duplicate faces.

    The repair merges duplicate vertices, drops collapsed and duplicate faces, zero-area faces (unless the mesh
    is watertight, where such slivers keep it closed) and unreferenced vertices, makes the winding consistent and the normals point outward (watertight bodies by their signed volume, open
    scans by the sign of their divergence-theorem volume about the centroid).
    """
    vertices = np.asarray(vertices, dtype=np.float64).reshape(-1, 3)
    faces = np.asarray(faces).reshape(-1, 3)
    if len(faces) == 0:
        what = (
            f"{len(vertices)} vertices but no triangles" if len(vertices) else "no vertices and no triangles"
        )
        raise ObjectLoadError(
            f"the mesh is empty ({what})",
            source=source,
            fix="export a triangle mesh (a point cloud or a bare curve cannot be grasped)",
        )
    bad = ~np.isfinite(vertices).all(axis=1)
    if bad.any():
        raise ObjectLoadError(
            f"{int(bad.sum())} of {len(vertices)} vertices are NaN or infinite",
            source=source,
            fix="re-export the mesh from its modelling tool",
        )
    if not np.issubdtype(faces.dtype, np.integer) or faces.min() < 0 or faces.max() >= len(vertices):
        raise ObjectLoadError(
            f"face indices out of range (the mesh has {len(vertices)} vertices)",
            source=source,
            fix="the file is corrupt: re-export it",
        )

    mesh = trimesh.Trimesh(vertices=vertices, faces=faces.astype(np.int64), process=False)
    n_faces = len(mesh.faces)
    with np.errstate(all="ignore"):
        mesh.merge_vertices()
        f = mesh.faces
        collapsed = (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])
        mesh.update_faces(~collapsed)
        mesh.update_faces(mesh.unique_faces())
        # Zero-area slivers with three distinct vertices close the surface of many exported meshes: removing
        # them would open a watertight mesh, and with no area they are never sampled. Drop them otherwise.
        if len(mesh.faces) and not mesh.is_watertight:
            mesh.update_faces(mesh.nondegenerate_faces())
        mesh.remove_unreferenced_vertices()
    if len(mesh.faces) == 0 or not float(mesh.area) > 0:
        raise ObjectLoadError(
            f"all {n_faces} faces are degenerate (zero area)",
            source=source,
            fix="re-export the mesh; its triangles have no area",
        )
    if len(mesh.faces) < n_faces:
        _LOG.info("%s: removed %d degenerate or duplicate faces", source, n_faces - len(mesh.faces))
    _orient_outward(mesh)
    return mesh


def _orient_outward(mesh: trimesh.Trimesh) -> None:
    """Consistent winding, then outward normals (in place)."""
    trimesh.repair.fix_winding(mesh)
    if mesh.is_watertight:
        trimesh.repair.fix_inversion(mesh, multibody=True)
        return
    # An open scan (holes): the divergence-theorem volume about the centroid is still positive for outward
    # normals when the holes are small, and the sign is all that is used.
    tri = mesh.triangles  # (F, 3, 3)
    centre = tri.reshape(-1, 3).mean(axis=0)
    signed = np.einsum("fd,fd->f", tri.mean(axis=1) - centre, mesh.triangles_cross).sum()
    if signed < 0:
        mesh.invert()


def check_extent(mesh: trimesh.Trimesh, scale: float, source: str) -> None:
    """Raise :class:`ObjectScaleError` unless the scaled mesh is between 5 mm and 1 m across.

    Args:
        mesh: the mesh *after* scaling, metres.
        scale: the scale that was applied (for the message).
    """
    with np.errstate(all="ignore"):
        extent = np.asarray(mesh.bounds[1] - mesh.bounds[0], dtype=np.float64)  # (3,)
    largest = float(np.max(extent))
    if not math.isfinite(largest) or largest > MAX_EXTENT_M:
        raise _too_large(largest, scale, source)
    if largest < MIN_EXTENT_M:
        suggestion = (
            _round_scale(scale * 10.0 ** math.ceil(math.log10(0.05 / largest))) if largest > 0 else None
        )
        fix = (
            f"pass --scale {suggestion:g} (load_object(..., scale={suggestion:g})) if the units are wrong"
            if suggestion
            else "use a real object mesh"
        )
        raise ObjectScaleError(
            f"mesh is {largest * 1000:.3g} mm across at scale {scale:g}: under the 5 mm minimum "
            f"for a graspable object; pass --scale to fix its units",
            source=source,
            fix=fix,
        )
    if float(np.min(extent)) < MIN_THICKNESS_M:
        raise ObjectScaleError(
            f"mesh is flat ({float(np.min(extent)) * 1000:.3g} mm thick): a graspable object needs a volume",
            source=source,
            fix="give the part a thickness in its modelling tool",
        )


def _too_large(largest: float, scale: float, source: str) -> ObjectScaleError:
    if not math.isfinite(largest):
        return ObjectScaleError(
            "mesh coordinates are too large to measure (overflow)",
            source=source,
            fix="re-export the mesh in metres or pass --scale",
        )
    units = ((1e-3, "millimetres"), (1e-2, "centimetres"), (0.0254, "inches"))
    fallback = (10.0 ** -math.ceil(math.log10(largest / 0.1)), "unknown units")
    factor, unit = next((u for u in units if MIN_EXTENT_M <= largest * u[0] <= MAX_EXTENT_M), fallback)
    new_scale = _round_scale(scale * factor)
    size = f"{largest * 100:.1f} cm" if largest < 10 else f"{largest:.4g} m"
    return ObjectScaleError(
        f"mesh is {size} across at scale {scale:g}, over the 1 m limit: probably {unit}; "
        f"pass --scale {new_scale:g}",
        source=source,
        fix=f"load_object(..., scale={new_scale:g}) or --scale {new_scale:g}",
    )


def _round_scale(value: float) -> float:
    return float(f"{value:.6g}")
