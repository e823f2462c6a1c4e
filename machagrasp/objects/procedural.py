"""Seeded procedural objects for training and evaluation.

Every family draws its dimensions from a ``numpy`` generator seeded with ``(crc32(family), seed)``, so the same
family and seed give the same mesh bit for bit, on every run and in every process. Sizes are chosen for a
robot hand: the largest side lies in 3-20 cm (mostly 4-14 cm) and the smallest side is at least 1.5 cm.
Every mesh is a single watertight volume with outward winding and at most ~2000 faces (they are simulated in
MuJoCo); composite shapes (mug, bottle, L, T) are built by revolving a profile or by manifold3d boolean union.

Every object also carries its **convex decomposition**, built with the mesh from the same dimensions, so that
:meth:`ObjectModel.convex_parts` never runs CoACD for it. Convex families are one hull (of at most 64 of the
mesh's vertices, chosen greedily: slightly inside the mesh). A torus is 16 ring segments; a mug is 10 wall
segments, a floor disc and 5 handle segments; a bottle is its revolved profile cut into slabs where the radius
stops being concave in z (a slab whose rings have more than 64 vertices is cut into angular wedges); L and T
shapes are their two boxes. A segment, slab or wedge is the hull of the mesh's rings over its angle range
(where a boundary falls between two of the mesh's sections, the mesh's own cross-section there), so the pieces
cover the mesh and exceed it only where a hull bridges a concave surface (under 2 mm: the chord of a mug's
inner wall or of a ring's hole). Pieces have at most 64 vertices; an object has at most 16 pieces.

Objects stand in a canonical pose: +z up, the base at the lowest z, centred on the surface centroid.
"""

from __future__ import annotations

import itertools
import zlib
from collections.abc import Callable, Sequence

import numpy as np
import trimesh

from ..errors import ObjectError
from ._convex import ConvexDecompositionConfig, convex_hull_mesh
from ._ids import procedural_id
from ._model import ObjectModel

__all__ = ["COMPOSITE_FAMILIES", "FAMILIES", "MAX_EXTENT_M", "MIN_EXTENT_M", "generate", "generate_set"]

MIN_EXTENT_M = 0.015
"""Smallest bounding-box side of every procedural object (1.5 cm)."""
MAX_EXTENT_M = 0.20
"""Largest bounding-box side of every procedural object (20 cm)."""

_MAX_PIECE_VERTICES: int = ConvexDecompositionConfig.max_hull_vertices
"""Most vertices of one convex piece (64, the default ``max_hull_vertices``)."""
_MAX_PIECES = 16
"""Most convex pieces of one object (the default ``max_parts`` of :meth:`ObjectModel.convex_parts`)."""

_Built = tuple[trimesh.Trimesh, list[trimesh.Trimesh] | None]
"""A builder's result: the watertight mesh and its convex pieces (``None``: the mesh is convex)."""
_Builder = Callable[[np.random.Generator], _Built]


# --- helpers ----------------------------------------------------------------------------------------------
def _dims(rng: np.random.Generator, smallest: float, largest: tuple[float, float]) -> np.ndarray:
    """(3,) side lengths: one in ``largest`` (a range), two between ``smallest`` and that one, shuffled."""
    big = rng.uniform(*largest)
    sides = np.array([big, *rng.uniform(smallest, big, 2)])
    return np.asarray(rng.permutation(sides), dtype=np.float64)


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    """(3, 3) rotation from a uniformly random unit quaternion (w, x, y, z)."""
    w, x, y, z = (q := rng.normal(size=4)) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _mesh(vertices: np.ndarray, faces: np.ndarray) -> trimesh.Trimesh:
    return trimesh.Trimesh(
        vertices=np.asarray(vertices, dtype=np.float64),
        faces=np.asarray(faces, dtype=np.int64),
        process=False,
    )


def _box_at(lo: Sequence[float], hi: Sequence[float]) -> trimesh.Trimesh:
    lo_arr, hi_arr = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
    return trimesh.creation.box(
        extents=hi_arr - lo_arr, transform=trimesh.transformations.translation_matrix((lo_arr + hi_arr) / 2)
    )


def _union(parts: Sequence[trimesh.Trimesh]) -> trimesh.Trimesh:
    return trimesh.boolean.union(list(parts), engine="manifold")


def _revolve(profile: Sequence[tuple[float, float]], sections: int) -> trimesh.Trimesh:
    """Solid of revolution about +z of a closed (r, z) profile that starts and ends on the axis."""
    return trimesh.creation.revolve(np.asarray(profile, dtype=np.float64), sections=sections)


# --- convex pieces ------------------------------------------------------------------------------------------
def _piece(points: np.ndarray) -> trimesh.Trimesh:
    """Hull of (N, 3) points; the builders choose the points so that it has at most 64 vertices."""
    hull = convex_hull_mesh(points)
    if len(hull.vertices) > _MAX_PIECE_VERTICES:  # a bug in a builder
        raise ObjectError(f"convex piece has {len(hull.vertices)} > {_MAX_PIECE_VERTICES} vertices")
    return hull


def _revolved_ring(profile: np.ndarray, sections: int, theta: float) -> np.ndarray:
    """(P, 3) cross-section of ``_revolve(profile, sections)`` (polygonal) in the half-plane at angle ``theta``.

    Between two of the revolution's section angles the surface is made of planar trapezoids, so its section
    at an angle in between is the profile scaled radially by ``cos(step / 2) / cos(theta - mid)``.
    """
    step = 2 * np.pi / sections
    mid = (np.floor(theta / step) + 0.5) * step
    scale = np.cos(step / 2) / np.cos(theta - mid)
    r, z = profile[:, 0] * scale, profile[:, 1]
    return np.column_stack([r * np.cos(theta), r * np.sin(theta), z])


def _sector_angles(sections: int, start: float, stop: float) -> np.ndarray:
    """``start``, the revolution's section angles strictly between, and ``stop`` (radians, increasing)."""
    step = 2 * np.pi / sections
    eps = 1e-9
    inner = np.arange(np.floor(start / step + eps) + 1, np.ceil(stop / step - eps)) * step
    return np.concatenate([[start], inner, [stop]])


def _sector_points(profile: np.ndarray, sections: int, start: float, stop: float) -> np.ndarray:
    """(A * P, 3) vertices of the part of ``_revolve(profile, sections)`` with azimuth in [start, stop].

    ``profile`` is a convex (P, 2) polygon of (r, z) points with r > 0 (the axis is handled by the caller);
    ``stop - start`` is at most pi, so that the part is convex and this is the hull of its vertices.
    """
    rings = [_revolved_ring(profile, sections, t) for t in _sector_angles(sections, start, stop)]
    return np.concatenate(rings)


def _revolved_pieces(
    profile: Sequence[tuple[float, float]], sections: int, max_pieces: int = _MAX_PIECES
) -> list[trimesh.Trimesh]:
    """Convex pieces of ``_revolve(profile, sections)``: slabs along z, cut into wedges where needed.

    The profile goes from the axis, up the outside (z non-decreasing), back to the axis. A slab between two
    profile points is convex when the radius r(z) is concave on it, so slabs must end where the slope dr/dz
    grows (a shoulder meeting a neck) and at horizontal steps (a lip). A slab of L profile points has
    ``sections * L`` vertices; over 64, it is cut into k equal wedges, each the hull of its rings and of the
    axis segment ((sections / k + 1) * L + 2 vertices). The slab boundaries minimise the number of pieces
    (dynamic programming over the profile points).
    """
    pts = np.asarray(profile, dtype=np.float64)
    outer = pts[pts[:, 0] > 1e-12]  # (M, 2) the profile without its points on the axis
    if len(outer) < 2 or np.any(np.diff(outer[:, 1]) < 0):
        raise ObjectError("revolved profile must rise monotonically along z")
    m = len(outer)

    def wedges(first: int, last: int) -> int | None:
        """Fewest wedges of the slab outer[first..last] with <= 64 vertices each; None if not convex."""
        run = outer[first : last + 1]
        dz = np.diff(run[:, 1])
        if np.any(dz <= 1e-12):
            return None
        slope = np.diff(run[:, 0]) / dz
        if np.any(np.diff(slope) > 1e-9):  # dr/dz grows: r(z) is not concave
            return None
        levels = len(run)
        if sections * levels <= _MAX_PIECE_VERTICES:
            return 1
        for k in (2, 3, 4, 5, 6, 8, 10, 12, 16):
            if sections % k == 0 and (sections // k + 1) * levels + 2 <= _MAX_PIECE_VERTICES:
                return k
        return None

    def next_start(last: int) -> int:
        """A slab ending at a horizontal step is followed by one starting after the step."""
        if last + 1 < m and abs(outer[last + 1, 1] - outer[last, 1]) <= 1e-12:
            return last + 1
        return last

    # best[i]: (pieces, slabs) covering the profile from outer[i] up; filled from the top down
    best: dict[int, tuple[int, list[tuple[int, int, int]]]] = {m - 1: (0, [])}
    for first in range(m - 2, -1, -1):
        options = []
        for last in range(first + 1, m):
            k = wedges(first, last)
            rest = best.get(next_start(last))
            if k is not None and rest is not None:
                options.append((k + rest[0], [(first, last, k), *rest[1]]))
        if options:
            best[first] = min(options, key=lambda option: option[0])
    if 0 not in best or best[0][0] > max_pieces:
        raise ObjectError("revolved profile cannot be cut into few enough convex pieces")

    pieces = []
    for first, last, k in best[0][1]:
        run = outer[first : last + 1]
        if k == 1:
            ring_angles = np.arange(sections) * (2 * np.pi / sections)
            pieces.append(_piece(np.concatenate([_revolved_ring(run, sections, t) for t in ring_angles])))
            continue
        axis = np.array([[0.0, 0.0, run[0, 1]], [0.0, 0.0, run[-1, 1]]])
        for w in range(k):
            start, stop = 2 * np.pi * w / k, 2 * np.pi * (w + 1) / k
            pieces.append(_piece(np.concatenate([_sector_points(run, sections, start, stop), axis])))
    return pieces


def _transformed(points: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    return np.asarray(trimesh.transformations.transform_points(points, matrix), dtype=np.float64)


def _torus_profile(major: float, minor: float, minor_sections: int) -> np.ndarray:
    """(minor_sections, 2) tube cross-section of ``trimesh.creation.torus`` as (r, z) points."""
    phi = np.linspace(0, 2 * np.pi, minor_sections + 1)[:-1]
    return np.column_stack([major + minor * np.cos(phi), minor * np.sin(phi)])


# --- primitive families -------------------------------------------------------------------------------------
def _box(rng: np.random.Generator) -> _Built:
    return trimesh.creation.box(extents=_dims(rng, 0.02, (0.04, 0.14))), None


def _cylinder(rng: np.random.Generator) -> _Built:
    radius = rng.uniform(0.01, 0.045)
    return trimesh.creation.cylinder(radius=radius, height=rng.uniform(0.03, 0.18), sections=32), None


def _sphere(rng: np.random.Generator) -> _Built:
    return trimesh.creation.icosphere(subdivisions=3, radius=rng.uniform(0.02, 0.06)), None


def _capsule(rng: np.random.Generator) -> _Built:
    radius = rng.uniform(0.01, 0.03)
    straight = rng.uniform(0.01, 0.18 - 2 * radius)  # cylinder part; total length = straight + 2 radius
    return trimesh.creation.capsule(height=straight, radius=radius, count=[24, 12]), None


def _ellipsoid(rng: np.random.Generator) -> _Built:
    radii = _dims(rng, 0.01, (0.025, 0.07))
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    return _mesh(np.asarray(sphere.vertices) * radii, sphere.faces), None


def _superquadric(rng: np.random.Generator) -> _Built:
    """Star-shaped superquadric: each unit-sphere vertex d is moved to the surface along d.

    The inside-outside function F(p) = (|x/a|^(2/e2) + |y/b|^(2/e2))^(e2/e1) + |z/c|^(2/e1) is homogeneous of
    degree 2/e1 along rays, so F(r d) = 1 gives r = F(d)^(-e1/2). Exponents up to 2 keep it convex.
    """
    a, b, c = _dims(rng, 0.01, (0.025, 0.07))
    e1, e2 = rng.uniform(0.3, 1.6, 2)
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    d = np.asarray(sphere.vertices)  # (V, 3) unit directions
    x, y, z = np.abs(d[:, 0]) / a, np.abs(d[:, 1]) / b, np.abs(d[:, 2]) / c
    f = (x ** (2 / e2) + y ** (2 / e2)) ** (e2 / e1) + z ** (2 / e1)  # (V,) > 0
    # The true surface is convex, so its polyhedral approximation is the hull of the surface points (a
    # triangulation of the icosphere's topology would cut reflex edges across the sharp ridges).
    return trimesh.convex.convex_hull(d * (f ** (-e1 / 2))[:, None]), None


def _convex_hull(rng: np.random.Generator) -> _Built:
    """Hull of 10-30 random points on a randomly rotated ellipsoid, stretched to random side lengths."""
    n = int(rng.integers(10, 31))
    directions = rng.normal(size=(n, 3))
    points = directions / np.linalg.norm(directions, axis=1, keepdims=True) * rng.uniform(0.6, 1.0, (n, 1))
    points = points @ _random_rotation(rng).T
    hull = trimesh.convex.convex_hull(points)
    vertices = np.asarray(hull.vertices)
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    # scaling each axis keeps the hull convex
    vertices = (vertices - (lo + hi) / 2) / (hi - lo) * _dims(rng, 0.02, (0.04, 0.13))
    return _mesh(vertices, hull.faces), None


def _torus(rng: np.random.Generator) -> _Built:
    """Ring about +z; its pieces are 16 segments of 22.5 degrees (3 of the mesh's 12-point rings each)."""
    major = rng.uniform(0.025, 0.055)
    minor = rng.uniform(0.0075, min(0.016, 0.6 * major))
    mesh = trimesh.creation.torus(
        major_radius=major, minor_radius=minor, major_sections=32, minor_sections=12
    )
    profile = _torus_profile(major, minor, 12)
    bounds = np.linspace(0, 2 * np.pi, 17)
    pieces = [_piece(_sector_points(profile, 32, a, b)) for a, b in itertools.pairwise(bounds)]
    return mesh, pieces


# --- composite families -------------------------------------------------------------------------------------
def _mug(rng: np.random.Generator) -> _Built:
    """Revolved cup (wall 4-6 mm, floor 5-8 mm) united with a D-shaped handle cut from a torus.

    Pieces: the wall (full height) in 10 wedges of 36 degrees, the floor as a 32-sided prism of radius
    ``radius - wall / 2`` (between the 40-gons of the inner and outer wall), and the handle's half ring in 5
    segments of 36 degrees, the two end segments stretched into the wall as far as the handle's cut.
    """
    radius, height = rng.uniform(0.03, 0.045), rng.uniform(0.07, 0.12)
    wall, floor = rng.uniform(0.004, 0.006), rng.uniform(0.005, 0.008)
    cup = _revolve(
        [
            (0.0, 0.0),
            (radius, 0.0),
            (radius, height),
            (radius - wall, height),
            (radius - wall, floor),
            (0.0, floor),
        ],
        sections=40,
    )
    grip_radius, grip_tube = rng.uniform(0.28, 0.36) * height, rng.uniform(0.006, 0.008)
    ring = trimesh.creation.torus(
        major_radius=grip_radius, minor_radius=grip_tube, major_sections=24, minor_sections=10
    )
    # ring in the xz-plane, centred on the outer wall at mid-height
    upright = trimesh.transformations.rotation_matrix(np.pi / 2, (1.0, 0.0, 0.0))
    ring_pose = trimesh.transformations.translation_matrix((radius, 0.0, height / 2)) @ upright
    ring.apply_transform(ring_pose)
    reach = grip_radius + grip_tube + 0.01
    keep = _box_at(
        (radius - wall / 2, -reach, -reach + height / 2), (radius + reach, reach, reach + height / 2)
    )
    handle = trimesh.boolean.intersection([ring, keep], engine="manifold")
    mesh = _union([cup, handle])

    wall_profile = np.array([(radius - wall, 0.0), (radius, 0.0), (radius, height), (radius - wall, height)])
    bounds = np.linspace(0, 2 * np.pi, 11)
    pieces = [_piece(_sector_points(wall_profile, 40, a, b)) for a, b in itertools.pairwise(bounds)]
    floor_profile = np.array([(radius - wall / 2, 0.0), (radius - wall / 2, floor)])
    floor_angles = np.arange(32) * (2 * np.pi / 32)
    pieces.append(_piece(np.concatenate([_revolved_ring(floor_profile, 32, t) for t in floor_angles])))
    # the handle keeps the ring where its local x >= -wall / 2 (the ring's local x is the mug's x - radius)
    tube = _torus_profile(grip_radius, grip_tube, 10)
    bounds = np.linspace(-np.pi / 2, np.pi / 2, 6)
    for i, (a, b) in enumerate(itertools.pairwise(bounds)):
        local = _sector_points(tube, 24, a, b)
        if i in (0, len(bounds) - 2):  # the end ring at +-90 degrees, pushed into the wall
            end = _revolved_ring(tube, 24, a if i == 0 else b)
            local = np.concatenate([local, end - (wall / 2, 0.0, 0.0)])
        pieces.append(_piece(_transformed(local, ring_pose)))
    return mesh, pieces


def _bottle(rng: np.random.Generator) -> _Built:
    """Revolved body, conical shoulder, neck and a slightly wider lip, with a rounded base edge.

    Pieces (:func:`_revolved_pieces`): base and body in 4 wedges, the shoulder, the neck and the lip.
    """
    body_r, body_h = rng.uniform(0.022, 0.04), rng.uniform(0.07, 0.12)
    shoulder_h, neck_r = rng.uniform(0.015, 0.035), rng.uniform(0.009, 0.014)
    neck_h = rng.uniform(0.015, 0.03)
    lip_h, lip_r = 0.006, neck_r + 0.0015
    round_r = 0.2 * body_r
    z_neck = body_h + shoulder_h
    profile = [(0.0, 0.0), (body_r - round_r, 0.0)]
    for t in np.linspace(0, np.pi / 2, 5)[1:-1]:  # quarter circle at the base edge
        profile.append((body_r - round_r + round_r * np.sin(t), round_r - round_r * np.cos(t)))
    profile += [
        (body_r, round_r),
        (body_r, body_h),
        (neck_r, z_neck),
        (neck_r, z_neck + neck_h),
        (lip_r, z_neck + neck_h),
        (lip_r, z_neck + neck_h + lip_h),
        (0.0, z_neck + neck_h + lip_h),
    ]
    return _revolve(profile, sections=32), _revolved_pieces(profile, 32)


def _lshape(rng: np.random.Generator) -> _Built:
    """Two bars joined at one end (like an angle bracket), in the xy-plane, extruded along z; pieces: the bars."""
    long_arm, short_arm = rng.uniform(0.06, 0.16), rng.uniform(0.04, 0.10)
    width, depth = rng.uniform(0.015, 0.03), rng.uniform(0.015, 0.04)
    bars = [_box_at((0, 0, 0), (long_arm, width, depth)), _box_at((0, 0, 0), (width, short_arm, depth))]
    return _union(bars), [_piece(np.asarray(bar.vertices)) for bar in bars]


def _tshape(rng: np.random.Generator) -> _Built:
    """A cross bar on a stem, in the xy-plane, extruded along z; pieces: the bar and the stem."""
    bar, stem = rng.uniform(0.06, 0.16), rng.uniform(0.04, 0.12)
    bar_w, stem_w, depth = rng.uniform(0.015, 0.03), rng.uniform(0.015, 0.03), rng.uniform(0.015, 0.04)
    top = _box_at((-bar / 2, stem, 0), (bar / 2, stem + bar_w, depth))
    upright = _box_at((-stem_w / 2, 0, 0), (stem_w / 2, stem + bar_w / 2, depth))
    return _union([top, upright]), [_piece(np.asarray(top.vertices)), _piece(np.asarray(upright.vertices))]


_BUILDERS: dict[str, _Builder] = {
    "box": _box,
    "cylinder": _cylinder,
    "sphere": _sphere,
    "capsule": _capsule,
    "ellipsoid": _ellipsoid,
    "superquadric": _superquadric,
    "convex_hull": _convex_hull,
    "torus": _torus,
    "mug": _mug,
    "bottle": _bottle,
    "lshape": _lshape,
    "tshape": _tshape,
}

FAMILIES: tuple[str, ...] = tuple(_BUILDERS)
"""Every procedural family, in a fixed order."""
COMPOSITE_FAMILIES: tuple[str, ...] = ("mug", "bottle", "lshape", "tshape")
"""Families built from several parts (still one watertight mesh each)."""


def generate(family: str, seed: int) -> ObjectModel:
    """One procedural object, id ``procedural:<family>:<seed>``; deterministic in ``(family, seed)``.

    Args:
        family: one of :data:`FAMILIES`.
        seed: non-negative integer.

    Returns:
        ObjectModel with ``family`` set, ``scale`` 1, a watertight mesh in metres and its convex pieces (see
        the module docstring), which :meth:`ObjectModel.convex_parts` returns without running CoACD.
    """
    builder = _BUILDERS.get(family)
    if builder is None:
        raise ObjectError(f"unknown procedural family {family!r}", fix=f"use one of {', '.join(FAMILIES)}")
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ObjectError(f"seed must be a non-negative integer, got {seed!r}", source=family)
    rng = np.random.default_rng([zlib.crc32(family.encode()), int(seed)])
    mesh, pieces = builder(rng)
    object_id = procedural_id(family, int(seed))
    if not mesh.is_volume:  # a bug in a builder, not bad input
        raise ObjectError("procedural mesh is not a watertight volume", source=object_id)
    if pieces is None:  # a convex family: one hull
        pieces = [convex_hull_mesh(np.asarray(mesh.vertices), _MAX_PIECE_VERTICES, source=object_id)]
    return ObjectModel.from_mesh(
        mesh,
        object_id=object_id,
        name=f"{family}_{int(seed)}",
        scale=1.0,
        family=family,
        convex_parts=pieces,
    )


def generate_set(n: int, seed: int, families: Sequence[str] | None = None) -> list[ObjectModel]:
    """``n`` objects cycling through ``families`` (default :data:`FAMILIES`) round-robin.

    Object ``i`` gets the family ``families[i % len(families)]`` and its own seed, drawn from
    ``SeedSequence([seed, i])`` (so ``generate_set(n, s)`` is a prefix of ``generate_set(n + 1, s)``); its id
    records that seed, so each object can be rebuilt alone with :func:`machagrasp.objects.object_from_id`.
    """
    chosen = tuple(FAMILIES if families is None else families)
    if not chosen:
        raise ObjectError("families is empty", fix=f"use some of {', '.join(FAMILIES)}")
    unknown = [f for f in chosen if f not in _BUILDERS]
    if unknown:
        raise ObjectError(f"unknown procedural families {unknown}", fix=f"use some of {', '.join(FAMILIES)}")
    if n < 0 or seed < 0:
        raise ObjectError(f"n and seed must be non-negative, got n={n}, seed={seed}")
    seeds = [int(np.random.SeedSequence([int(seed), i]).generate_state(1)[0]) for i in range(n)]
    return [generate(chosen[i % len(chosen)], seeds[i]) for i in range(n)]
