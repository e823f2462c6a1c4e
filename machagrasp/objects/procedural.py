"""Seeded procedural objects for training and evaluation.

Every family draws its dimensions from a ``numpy`` generator seeded with ``(crc32(family), seed)``, so the same
family and seed give the same mesh bit for bit, on every run and in every process. Sizes are chosen for a
robot hand: the largest side lies in 3-20 cm (mostly 4-14 cm) and the smallest side is at least 1.5 cm.
Every mesh is a single watertight volume with outward winding and at most ~2000 faces (they are simulated in
MuJoCo); composite shapes (mug, bottle, L, T) are built by revolving a profile or by manifold3d boolean union.

Objects stand in a canonical pose: +z up, the base at the lowest z, centred on the surface centroid.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable, Sequence

import numpy as np
import trimesh

from ..errors import ObjectError
from ._ids import procedural_id
from ._model import ObjectModel

__all__ = ["COMPOSITE_FAMILIES", "FAMILIES", "MAX_EXTENT_M", "MIN_EXTENT_M", "generate", "generate_set"]

MIN_EXTENT_M = 0.015
"""Smallest bounding-box side of every procedural object (1.5 cm)."""
MAX_EXTENT_M = 0.20
"""Largest bounding-box side of every procedural object (20 cm)."""

_Builder = Callable[[np.random.Generator], trimesh.Trimesh]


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


# --- primitive families -------------------------------------------------------------------------------------
def _box(rng: np.random.Generator) -> trimesh.Trimesh:
    return trimesh.creation.box(extents=_dims(rng, 0.02, (0.04, 0.14)))


def _cylinder(rng: np.random.Generator) -> trimesh.Trimesh:
    radius = rng.uniform(0.01, 0.045)
    return trimesh.creation.cylinder(radius=radius, height=rng.uniform(0.03, 0.18), sections=32)


def _sphere(rng: np.random.Generator) -> trimesh.Trimesh:
    return trimesh.creation.icosphere(subdivisions=3, radius=rng.uniform(0.02, 0.06))


def _capsule(rng: np.random.Generator) -> trimesh.Trimesh:
    radius = rng.uniform(0.01, 0.03)
    straight = rng.uniform(0.01, 0.18 - 2 * radius)  # cylinder part; total length = straight + 2 radius
    return trimesh.creation.capsule(height=straight, radius=radius, count=[24, 12])


def _ellipsoid(rng: np.random.Generator) -> trimesh.Trimesh:
    radii = _dims(rng, 0.01, (0.025, 0.07))
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    return _mesh(np.asarray(sphere.vertices) * radii, sphere.faces)


def _superquadric(rng: np.random.Generator) -> trimesh.Trimesh:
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
    return trimesh.convex.convex_hull(d * (f ** (-e1 / 2))[:, None])


def _convex_hull(rng: np.random.Generator) -> trimesh.Trimesh:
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
    return _mesh(vertices, hull.faces)


def _torus(rng: np.random.Generator) -> trimesh.Trimesh:
    major = rng.uniform(0.025, 0.055)
    minor = rng.uniform(0.0075, min(0.016, 0.6 * major))
    return trimesh.creation.torus(
        major_radius=major, minor_radius=minor, major_sections=32, minor_sections=12
    )


# --- composite families -------------------------------------------------------------------------------------
def _mug(rng: np.random.Generator) -> trimesh.Trimesh:
    """Revolved cup (wall 4-6 mm, floor 5-8 mm) united with a D-shaped handle cut from a torus."""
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
    ring.apply_transform(
        trimesh.transformations.translation_matrix((radius, 0.0, height / 2))
        @ trimesh.transformations.rotation_matrix(np.pi / 2, (1.0, 0.0, 0.0))
    )
    reach = grip_radius + grip_tube + 0.01
    keep = _box_at(
        (radius - wall / 2, -reach, -reach + height / 2), (radius + reach, reach, reach + height / 2)
    )
    handle = trimesh.boolean.intersection([ring, keep], engine="manifold")
    return _union([cup, handle])


def _bottle(rng: np.random.Generator) -> trimesh.Trimesh:
    """Revolved body, conical shoulder, neck and a slightly wider lip, with a rounded base edge."""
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
    return _revolve(profile, sections=32)


def _lshape(rng: np.random.Generator) -> trimesh.Trimesh:
    """Two bars joined at one end (like an angle bracket), in the xy-plane, extruded along z."""
    long_arm, short_arm = rng.uniform(0.06, 0.16), rng.uniform(0.04, 0.10)
    width, depth = rng.uniform(0.015, 0.03), rng.uniform(0.015, 0.04)
    return _union(
        [_box_at((0, 0, 0), (long_arm, width, depth)), _box_at((0, 0, 0), (width, short_arm, depth))]
    )


def _tshape(rng: np.random.Generator) -> trimesh.Trimesh:
    """A cross bar on a stem, in the xy-plane, extruded along z."""
    bar, stem = rng.uniform(0.06, 0.16), rng.uniform(0.04, 0.12)
    bar_w, stem_w, depth = rng.uniform(0.015, 0.03), rng.uniform(0.015, 0.03), rng.uniform(0.015, 0.04)
    top = _box_at((-bar / 2, stem, 0), (bar / 2, stem + bar_w, depth))
    upright = _box_at((-stem_w / 2, 0, 0), (stem_w / 2, stem + bar_w / 2, depth))
    return _union([top, upright])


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
        ObjectModel with ``family`` set, ``scale`` 1 and a watertight mesh in metres.
    """
    builder = _BUILDERS.get(family)
    if builder is None:
        raise ObjectError(f"unknown procedural family {family!r}", fix=f"use one of {', '.join(FAMILIES)}")
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ObjectError(f"seed must be a non-negative integer, got {seed!r}", source=family)
    rng = np.random.default_rng([zlib.crc32(family.encode()), int(seed)])
    mesh = builder(rng)
    object_id = procedural_id(family, int(seed))
    if not mesh.is_volume:  # a bug in a builder, not bad input
        raise ObjectError("procedural mesh is not a watertight volume", source=object_id)
    return ObjectModel.from_mesh(
        mesh, object_id=object_id, name=f"{family}_{int(seed)}", scale=1.0, family=family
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
