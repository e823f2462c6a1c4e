"""The object a hand grasps: a triangle mesh in metres, centred on its surface centroid."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any

import numpy as np
import trimesh

from ..errors import ObjectError
from ._convex import (
    ConvexDecompositionConfig,
    cached_convex_parts,
    convex_hull_mesh,
    convex_parts,
    limit_hull_vertices,
)
from ._sampling import sample_surface


def surface_centroid(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted centroid of a triangle surface: the mean of a uniform surface point cloud.

    Args:
        vertices: (V, 3) float.
        faces: (F, 3) int indices into ``vertices``.

    Returns:
        (3,) float64. For a surface of zero total area, the mean of the referenced vertices.
    """
    tri = np.asarray(vertices, dtype=np.float64)[np.asarray(faces, dtype=np.int64)]  # (F, 3, 3)
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)  # (F,)
    total = float(area.sum())
    centres = tri.mean(axis=1)  # (F, 3)
    if not np.isfinite(total) or total <= 0.0:
        return np.asarray(centres.mean(axis=0), dtype=np.float64)
    return np.asarray((area[:, None] * centres).sum(axis=0) / total, dtype=np.float64)


@dataclasses.dataclass(frozen=True, eq=False)
class ObjectModel:
    """A graspable object: its mesh in the **object frame** and where it came from.

    The object frame has its origin at the area-weighted surface centroid (the centroid of a uniform surface
    point cloud, which is the frame the grasp model uses) and keeps the source's axes. Build one with
    :func:`machagrasp.objects.load_object`, :func:`machagrasp.objects.procedural.generate` or
    :func:`machagrasp.objects.object_from_id`; :meth:`from_mesh` does the centring.

    Treat ``mesh`` as read-only: samples and convex parts are cached per instance. Objects built with a convex
    decomposition (procedural ones: ``from_mesh(..., convex_parts=...)``) return it from :meth:`convex_parts`
    instead of running CoACD.
    """

    object_id: str
    """Stable id from which the object can be rebuilt (``procedural:<family>:<seed>`` or
    ``mesh:<path>[@<scale>]``; ``upload:<sha1>`` for in-memory data, which cannot be rebuilt)."""
    name: str
    """Human-readable name (file stem, demo name or ``<family>_<seed>``)."""
    mesh: trimesh.Trimesh
    """Triangle mesh in metres, object frame: (V, 3) float64 vertices, (F, 3) int64 faces, outward winding
    where it can be determined (always for watertight meshes)."""
    scale: float
    """Factor that was applied to the source coordinates (1.0 for procedural objects)."""
    family: str | None
    """Procedural family (``"mug"``, ``"box"``, ...) or ``None`` for meshes loaded from files."""
    offset: np.ndarray
    """(3,) float64 translation applied after scaling: ``mesh.vertices = source_vertices * scale + offset``,
    so ``source_vertices = (mesh.vertices - offset) / scale``."""
    _cache: dict[Any, Any] = dataclasses.field(default_factory=dict, repr=False, compare=False)
    _prebuilt_parts: tuple[trimesh.Trimesh, ...] | None = dataclasses.field(
        default=None, repr=False, compare=False
    )
    """Convex pieces known from construction (object frame), or ``None``: see :meth:`convex_parts`."""

    def __post_init__(self) -> None:
        offset = np.asarray(self.offset, dtype=np.float64)
        if offset.shape != (3,):
            raise ObjectError(f"offset must have shape (3,), got {offset.shape}", source=self.object_id)
        object.__setattr__(self, "offset", offset)
        if not (np.isfinite(self.scale) and self.scale > 0):
            raise ObjectError(f"scale must be a positive number, got {self.scale}", source=self.object_id)
        if len(self.mesh.faces) == 0:
            raise ObjectError("mesh has no faces", source=self.object_id)
        if self._prebuilt_parts is not None:
            parts = tuple(self._prebuilt_parts)
            if not parts or any(len(p.faces) < 4 or len(p.vertices) < 4 for p in parts):
                raise ObjectError("convex parts must be a non-empty list of 3D hulls", source=self.object_id)
            object.__setattr__(self, "_prebuilt_parts", parts)

    @classmethod
    def from_mesh(
        cls,
        mesh: trimesh.Trimesh,
        *,
        object_id: str,
        name: str,
        scale: float = 1.0,
        family: str | None = None,
        offset: np.ndarray | None = None,
        convex_parts: Sequence[trimesh.Trimesh] | None = None,
    ) -> ObjectModel:
        """Centre ``mesh`` (already in metres) on its surface centroid and wrap it.

        Args:
            mesh: the scaled source mesh; it is not modified (a translated copy is stored).
            offset: (3,) translation applied *before* this call (default zeros); the centring translation is
                added to it so that :attr:`offset` maps all the way back to the source.
            convex_parts: the object's convex decomposition, if known (procedural objects build it with the
                mesh): convex meshes, watertight with outward winding, in the frame of ``mesh``, whose union
                approximates its volume. They are translated with the mesh and returned by
                :meth:`convex_parts`, which then never runs CoACD. ``None`` (the default): decompose on demand.
        """
        vertices = np.asarray(mesh.vertices, dtype=np.float64)
        faces = np.asarray(mesh.faces, dtype=np.int64)
        shift = -surface_centroid(vertices, faces)
        centred = trimesh.Trimesh(vertices=vertices + shift, faces=faces.copy(), process=False)
        prior = np.zeros(3) if offset is None else np.asarray(offset, dtype=np.float64)
        parts = None
        if convex_parts is not None:
            parts = tuple(
                trimesh.Trimesh(
                    vertices=np.asarray(p.vertices, dtype=np.float64) + shift,
                    faces=np.asarray(p.faces, dtype=np.int64).copy(),
                    process=False,
                )
                for p in convex_parts
            )
        return cls(
            object_id=object_id,
            name=name,
            mesh=centred,
            scale=float(scale),
            family=family,
            offset=prior + shift,
            _prebuilt_parts=parts,
        )

    @property
    def extent(self) -> np.ndarray:
        """(3,) float64 side lengths of the axis-aligned bounding box, in metres."""
        return np.asarray(self.mesh.extents, dtype=np.float64)

    @property
    def is_watertight(self) -> bool:
        """Whether every edge is shared by exactly two consistently wound faces (a closed volume)."""
        return bool(self.mesh.is_volume)

    def is_convex(self, tol: float = 0.02) -> bool:
        """Whether the mesh is (nearly) its own convex hull.

        Watertight meshes: ``volume >= (1 - tol) * hull volume``. Open meshes (scans with holes): the hull's
        surface lies within ``tol * max(extent)`` of the mesh surface (checked at 256 hull surface points).
        """
        key = ("is_convex", float(tol))
        if key not in self._cache:
            self._cache[key] = self._compute_is_convex(tol)
        return bool(self._cache[key])

    def _compute_is_convex(self, tol: float) -> bool:
        try:
            hull = self.mesh.convex_hull
        except Exception:  # flat or degenerate point sets have no 3D hull
            return False
        if self.mesh.is_volume and hull.volume > 0:
            return bool(self.mesh.volume >= (1.0 - tol) * hull.volume)
        points, _ = sample_surface(hull, 256, seed=0)
        _, distance, _ = trimesh.proximity.closest_point(self.mesh, points.astype(np.float64))
        return bool(np.max(distance) <= tol * float(np.max(self.extent)))

    def sample_surface(self, n: int = 2048, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Area-weighted (stratified) surface samples in the object frame.

        Returns:
            points: (n, 3) float32, metres.
            normals: (n, 3) float32 unit outward face normals at the points.
            The same ``(n, seed)`` always gives the same arrays.
        """
        key = ("sample", int(n), int(seed))
        if key not in self._cache:
            points, normals = sample_surface(self.mesh, n, seed)
            points.setflags(write=False)
            normals.setflags(write=False)
            self._cache[key] = (points, normals)
        points, normals = self._cache[key]
        return points.copy(), normals.copy()

    def convex_parts(
        self, max_parts: int = 16, config: ConvexDecompositionConfig | None = None
    ) -> list[trimesh.Trimesh]:
        """Convex collision geometry in the object frame.

        Objects built with a decomposition (every procedural object) return it: at most ``max_parts`` pieces
        (when it has more, consecutive pieces are merged into their hull). Otherwise: the convex hull (one
        part) when :meth:`is_convex`, else a CoACD decomposition into at most ``max_parts`` hulls, cached on
        disk under ``cache_dir()/convex/``, falling back to the hull, with a warning, when CoACD fails or
        exceeds ``config.timeout_s``. Every part has at most ``config.max_hull_vertices`` vertices (larger
        hulls are replaced by the hull of a greedy subset of their vertices, see
        :func:`~machagrasp.objects._convex.convex_hull_mesh`).

        Returns:
            list of P convex meshes (watertight, outward winding), object frame.
        """
        cfg = config or ConvexDecompositionConfig()
        key = ("convex", int(max_parts), cfg)
        if key not in self._cache and self._prebuilt_parts is not None:
            self._cache[key] = self._fit_prebuilt(max_parts, cfg.max_hull_vertices)
        if key not in self._cache:
            # a decomposition on disk means the mesh was found non-convex before: skip the convexity test
            cached = cached_convex_parts(self.mesh, max_parts, cfg) if max_parts > 1 else None
            if cached is None:
                cached = convex_parts(
                    self.mesh,
                    max_parts=max_parts,
                    config=cfg,
                    convex=self.is_convex(cfg.convex_tol),
                    source=self.object_id,
                )
            self._cache[key] = limit_hull_vertices(cached, cfg.max_hull_vertices)
        return [part.copy() for part in self._cache[key]]

    def _fit_prebuilt(self, max_parts: int, max_vertices: int) -> list[trimesh.Trimesh]:
        """The construction-time pieces, merged into ``max_parts`` groups and reduced to ``max_vertices``."""
        if max_parts < 1:
            raise ObjectError(f"max_parts must be >= 1, got {max_parts}", source=self.object_id)
        assert self._prebuilt_parts is not None
        parts = list(self._prebuilt_parts)
        if len(parts) > max_parts:  # consecutive pieces are neighbours (ring segments, slabs)
            groups = np.array_split(np.arange(len(parts)), max_parts)
            parts = [
                convex_hull_mesh(np.concatenate([parts[i].vertices for i in group]), source=self.object_id)
                for group in groups
            ]
        return limit_hull_vertices(parts, max_vertices)
