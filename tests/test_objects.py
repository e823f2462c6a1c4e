"""machagrasp.objects: loading and repair, typed errors, sampling, procedural families, ids, convex cache."""

from __future__ import annotations

import contextlib
import dataclasses
import time
import warnings
from pathlib import Path

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from machagrasp.errors import MachaGraspError, ObjectError, ObjectLoadError, ObjectScaleError
from machagrasp.objects import (
    MESH_EXTENSIONS,
    MeshId,
    ObjectModel,
    ProceduralId,
    convex_cache_path,
    list_demo_objects,
    load_object,
    load_object_bytes,
    mesh_id,
    object_from_id,
    parse_object_id,
    procedural,
    surface_centroid,
)
from machagrasp.objects import _convex as convex_module
from machagrasp.objects import _model as model_module
from machagrasp.objects._make_demo_objects import DEMO_OBJECTS
from machagrasp.objects._make_demo_objects import main as make_demo_objects
from machagrasp.paths import shared_assets


def assert_same_surface(a: trimesh.Trimesh, b: trimesh.Trimesh, *, tol: float, what: str) -> None:
    """Two meshes describe the same surface: every sampled point of each lies within ``tol`` metres of the
    other, and their volumes and areas agree (a vertex list may differ, e.g. a collinear vertex dropped)."""
    assert np.isclose(a.volume, b.volume, rtol=1e-4), (what, a.volume, b.volume)
    assert np.isclose(a.area, b.area, rtol=1e-4), (what, a.area, b.area)
    for x, y in ((a, b), (b, a)):
        points = np.concatenate([x.vertices, trimesh.sample.sample_surface(x, 4000, seed=0)[0]])
        _, distance, _ = trimesh.proximity.closest_point(y, points)
        assert distance.max() < tol, (what, float(distance.max()))


def _contactdb() -> Path | None:
    root = shared_assets()
    folder = None if root is None else root / "objects" / "contactdb"
    return folder if folder is not None and folder.is_dir() else None


CONTACTDB = _contactdb()
CONTACTDB_FILES = sorted(CONTACTDB.glob("*.stl")) if CONTACTDB else []


def _needs_contactdb() -> Path:
    if CONTACTDB is None:
        pytest.skip("../shared/assets/objects/contactdb is absent")
    return CONTACTDB


def _obj_text(mesh: trimesh.Trimesh) -> str:
    lines = [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in mesh.vertices]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in mesh.faces]
    return "\n".join(lines) + "\n"


def _write_box(path: Path, extents: tuple[float, float, float]) -> Path:
    trimesh.creation.box(extents=extents).export(path)
    return path


# --- loading real meshes ---------------------------------------------------------------------------------
@pytest.mark.parametrize("path", CONTACTDB_FILES or [None], ids=lambda p: p.stem if p else "absent")
def test_loads_every_contactdb_mesh(path: Path | None) -> None:
    _needs_contactdb()
    assert path is not None
    obj = load_object(path)
    assert isinstance(obj, ObjectModel)
    assert obj.object_id == mesh_id(path) and obj.name == path.stem and obj.family is None
    assert len(obj.mesh.faces) > 0 and np.isfinite(obj.mesh.vertices).all()
    assert 0.005 <= obj.extent.max() <= 1.0
    # the object frame is centred on the area-weighted surface centroid
    assert np.abs(surface_centroid(obj.mesh.vertices, obj.mesh.faces)).max() < 1e-9
    # the offset maps back to the source coordinates
    raw = trimesh.load(path, force="mesh")
    assert np.allclose((obj.mesh.bounds - obj.offset) / obj.scale, raw.bounds, atol=1e-9)
    # repairs never open a closed mesh
    if raw.is_volume:
        assert obj.mesh.is_volume


def test_non_watertight_scans_are_accepted() -> None:
    folder = _needs_contactdb()
    open_meshes = [p for p in sorted(folder.glob("*.stl")) if not trimesh.load(p, force="mesh").is_watertight]
    assert open_meshes, "expected some open scans in contactdb"
    for path in open_meshes:
        obj = load_object(path)
        points, normals = obj.sample_surface(256)
        assert np.isfinite(points).all() and np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-5)


def test_contactdb_sphere_normals_point_outward() -> None:
    folder = _needs_contactdb()
    obj = load_object(folder / "sphere_small.stl")
    points, normals = obj.sample_surface(2048, seed=3)
    centre = obj.mesh.bounds.mean(axis=0)
    assert (np.einsum("nd,nd->n", points - centre, normals) > 0).all()


def test_millimetre_mesh_names_scale_option(tmp_path: Path) -> None:
    path = _write_box(tmp_path / "box_mm.stl", (50.0, 30.0, 20.0))
    with pytest.raises(ObjectScaleError, match=r"--scale 0\.001") as info:
        load_object(path)
    assert "box_mm.stl" in str(info.value) and "millimetres" in str(info.value)
    obj = load_object(path, scale=0.001)
    assert np.allclose(np.sort(obj.extent), [0.02, 0.03, 0.05])
    assert obj.scale == 0.001 and obj.object_id == f"mesh:{path.as_posix()}@0.001"
    assert np.allclose((obj.mesh.bounds - obj.offset) / obj.scale, [[-25, -15, -10], [25, 15, 10]])


def test_tiny_mesh_names_scale_option(tmp_path: Path) -> None:
    path = _write_box(tmp_path / "tiny.obj", (0.002, 0.001, 0.001))
    with pytest.raises(ObjectScaleError, match=r"--scale"):
        load_object(path)


@pytest.mark.parametrize("scale", [0.0, -1.0, float("nan"), float("inf")])
def test_bad_scale_is_refused(tmp_path: Path, scale: float) -> None:
    path = _write_box(tmp_path / "box.stl", (0.05, 0.05, 0.05))
    with pytest.raises(ObjectScaleError, match="scale"):
        load_object(path, scale=scale)


def test_flat_mesh_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "sheet.obj"
    path.write_text("v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0.1 0.1 0\nf 1 2 3\nf 2 4 3\n")
    with pytest.raises(ObjectScaleError, match="flat"):
        load_object(path)


# --- corrupt input -----------------------------------------------------------------------------------------
def test_random_bytes_stl(tmp_path: Path) -> None:
    path = tmp_path / "noise.stl"
    path.write_bytes(np.random.default_rng(0).integers(0, 256, 1001, dtype=np.uint8).tobytes())
    with pytest.raises(ObjectLoadError, match=r"noise\.stl"):
        load_object(path)


def test_truncated_obj(tmp_path: Path) -> None:
    text = _obj_text(trimesh.creation.box(extents=(0.05, 0.05, 0.05)))
    path = tmp_path / "cut.obj"
    path.write_text(text[: text.index("f ") - 5])  # cut inside the vertex block: no faces survive
    with pytest.raises(ObjectLoadError, match=r"cut\.obj.*empty"):
        load_object(path)


def test_empty_file(tmp_path: Path) -> None:
    path = tmp_path / "empty.stl"
    path.write_bytes(b"")
    with pytest.raises(ObjectLoadError, match="empty"):
        load_object(path)


def test_missing_file_unknown_type_and_size_limit(tmp_path: Path) -> None:
    with pytest.raises(ObjectLoadError, match="not found"):
        load_object(tmp_path / "nope.obj")
    with pytest.raises(ObjectLoadError, match="no demo object"):
        load_object("no_such_demo_name")
    weird = tmp_path / "mesh.xyz"
    weird.write_text("1 2 3\n")
    with pytest.raises(ObjectLoadError, match="unknown mesh file type"):
        load_object(weird)
    with pytest.raises(ObjectLoadError, match="directory"):
        load_object(tmp_path)
    path = _write_box(tmp_path / "box.stl", (0.05, 0.05, 0.05))
    with pytest.raises(ObjectLoadError, match="limit"):
        load_object(path, max_bytes=100)


def test_nan_vertices(tmp_path: Path) -> None:
    path = tmp_path / "nan.obj"
    path.write_text("v 0 0 0\nv 0.1 0 0\nv 0 nan 0\nv 0 0 0.1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n")
    with pytest.raises(ObjectLoadError, match="NaN or infinite"):
        load_object(path)


def test_all_degenerate_faces(tmp_path: Path) -> None:
    path = tmp_path / "line.obj"
    path.write_text("v 0 0 0\nv 0.05 0 0\nv 0.1 0 0\nv 0.1 0.1 0.1\nf 1 2 3\nf 1 1 4\n")
    with pytest.raises(ObjectLoadError, match="degenerate"):
        load_object(path)


def test_degenerate_duplicate_and_unreferenced_are_repaired(tmp_path: Path) -> None:
    box = trimesh.creation.box(extents=(0.05, 0.04, 0.03))
    text = _obj_text(box)
    text += "v 1 1 1\n"  # unreferenced vertex (would also break the size check if kept)
    text += "f 1 1 2\n"  # collapsed face
    a, b, c = box.faces[0] + 1
    text += f"f {a} {b} {c}\n"  # duplicate face
    path = tmp_path / "dirty.obj"
    path.write_text(text)
    obj = load_object(path)
    assert len(obj.mesh.faces) == 12 and len(obj.mesh.vertices) == 8
    assert obj.mesh.is_volume


def test_inverted_mesh_is_turned_outward(tmp_path: Path) -> None:
    box = trimesh.creation.box(extents=(0.05, 0.04, 0.03))
    path = tmp_path / "inside_out.obj"
    path.write_text(_obj_text(trimesh.Trimesh(box.vertices, box.faces[:, ::-1], process=False)))
    obj = load_object(path)
    assert obj.mesh.volume > 0
    points, normals = obj.sample_surface(512)
    assert (np.einsum("nd,nd->n", points, normals) > 0).all()


@pytest.mark.parametrize("ext", [e for e in MESH_EXTENSIONS if e != ".gltf"])
def test_load_bytes_every_format(ext: str) -> None:
    source = procedural.generate("mug", 3).mesh
    data = source.export(file_type=ext[1:])
    obj = load_object_bytes(data.encode() if isinstance(data, str) else data, ext)
    assert obj.object_id.startswith("upload:")
    assert obj.mesh.is_volume
    assert np.isclose(obj.mesh.volume, source.volume, rtol=1e-4)


def test_gltf_scene_is_concatenated() -> None:
    scene = trimesh.Scene()
    scene.add_geometry(
        trimesh.creation.box(extents=(0.04, 0.04, 0.04)),
        node_name="a",
        transform=trimesh.transformations.translation_matrix((-0.05, 0, 0)),
    )
    scene.add_geometry(
        trimesh.creation.icosphere(radius=0.02),
        node_name="b",
        transform=trimesh.transformations.translation_matrix((0.05, 0, 0)),
    )
    glb = load_object_bytes(scene.export(file_type="glb"), "glb")
    assert len(glb.mesh.faces) == 12 + 1280
    assert np.isclose(glb.extent[0], 0.14, atol=1e-6)
    files = trimesh.exchange.gltf.export_gltf(scene, embed_buffers=True)
    gltf = load_object_bytes(files["model.gltf"], ".gltf", name="scene.gltf")
    assert np.allclose(gltf.mesh.bounds, glb.mesh.bounds)


def test_load_bytes_errors() -> None:
    with pytest.raises(ObjectLoadError, match="empty"):
        load_object_bytes(b"", "stl")
    with pytest.raises(ObjectLoadError, match="unknown mesh file type"):
        load_object_bytes(b"solid x\nendsolid x\n", "step")
    with pytest.raises(ObjectLoadError, match="limit"):
        load_object_bytes(b"x" * 1000, "obj", max_bytes=10)


_OBJ_SEED = _obj_text(trimesh.creation.icosphere(subdivisions=1, radius=0.05))


@st.composite
def _mutated_obj(draw: st.DrawFn) -> bytes:
    text = _OBJ_SEED
    for _ in range(draw(st.integers(1, 6))):
        i = draw(st.integers(0, len(text)))
        action = draw(st.sampled_from(["insert", "delete", "replace", "truncate"]))
        junk = draw(
            st.sampled_from(["nan", "-", "1e308", "0", "99999", "\n", "f ", "v ", " ", "/", "#", "inf", "x"])
        )
        if action == "insert":
            text = text[:i] + junk + text[i:]
        elif action == "delete":
            text = text[:i] + text[i + draw(st.integers(1, 40)) :]
        elif action == "replace":
            text = text[:i] + junk + text[i + len(junk) :]
        else:
            text = text[:i]
    return text.encode()


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.binary(max_size=2048), ext=st.sampled_from(MESH_EXTENSIONS))
def test_fuzz_random_bytes_only_typed_errors(data: bytes, ext: str) -> None:
    with contextlib.suppress(MachaGraspError):
        load_object_bytes(data, ext)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=_mutated_obj(), ext=st.sampled_from([".obj", ".off", ".ply", ".stl"]))
def test_fuzz_mutated_obj_only_typed_errors(data: bytes, ext: str) -> None:
    try:
        obj = load_object_bytes(data, ext)
    except MachaGraspError:
        return
    assert np.isfinite(obj.mesh.vertices).all() and len(obj.mesh.faces) > 0


# --- sampling ------------------------------------------------------------------------------------------------
def test_sampling_is_deterministic_and_well_formed() -> None:
    obj = procedural.generate("bottle", 5)
    points, normals = obj.sample_surface(2048, seed=7)
    assert points.shape == (2048, 3) and normals.shape == (2048, 3)
    assert points.dtype == np.float32 and normals.dtype == np.float32
    again = procedural.generate("bottle", 5).sample_surface(2048, seed=7)
    assert np.array_equal(points, again[0]) and np.array_equal(normals, again[1])
    other, _ = obj.sample_surface(2048, seed=8)
    assert not np.array_equal(points, other)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-6)
    # every point lies on the surface
    _, distance, _ = trimesh.proximity.closest_point(obj.mesh, points.astype(np.float64))
    assert distance.max() < 1e-6
    # a point cloud of the surface has its centroid at the origin (the object frame's definition)
    dense, _ = obj.sample_surface(20000, seed=1)
    assert np.abs(dense.mean(axis=0)).max() < 1e-3


def test_sampling_is_area_weighted() -> None:
    """Share of points on each pair of box faces equals that pair's share of the area."""
    obj = procedural.generate("box", 2)
    points, normals = obj.sample_surface(6000, seed=0)
    axis = np.argmax(np.abs(normals), axis=1)
    counts = np.bincount(axis, minlength=3) / len(points)
    a, b, c = obj.extent
    areas = np.array([b * c, a * c, a * b])
    assert np.allclose(counts, areas / areas.sum(), atol=2e-3)  # stratified: far tighter than random


@pytest.mark.parametrize("family", ["sphere", "box", "ellipsoid", "superquadric", "convex_hull", "capsule"])
def test_normals_point_outward_on_convex_shapes(family: str) -> None:
    obj = procedural.generate(family, 11)
    points, normals = obj.sample_surface(2048, seed=0)
    assert (np.einsum("nd,nd->n", points, normals) > 0).all()  # origin is inside a convex shape


def test_sample_count_must_be_positive() -> None:
    with pytest.raises(ObjectError):
        procedural.generate("box", 0).sample_surface(0)


# --- procedural families -------------------------------------------------------------------------------------
@pytest.mark.parametrize("family", procedural.FAMILIES)
def test_family_is_reproducible_sized_and_watertight(family: str) -> None:
    first, again = procedural.generate(family, 42), procedural.generate(family, 42)
    assert np.array_equal(first.mesh.vertices, again.mesh.vertices)
    assert np.array_equal(first.mesh.faces, again.mesh.faces)
    assert first.object_id == f"procedural:{family}:42" and first.family == family
    other = procedural.generate(family, 43)
    assert other.mesh.vertices.shape != first.mesh.vertices.shape or not np.allclose(
        other.mesh.vertices, first.mesh.vertices
    )
    for seed in range(12):
        obj = procedural.generate(family, seed)
        extent = obj.extent
        assert 0.03 <= extent.max() <= procedural.MAX_EXTENT_M, (seed, extent)
        assert extent.min() >= procedural.MIN_EXTENT_M - 1e-9, (seed, extent)
        assert obj.mesh.is_volume and obj.mesh.body_count == 1
        assert obj.mesh.volume > 0
        assert len(obj.mesh.faces) <= 3000
        assert np.abs(surface_centroid(obj.mesh.vertices, obj.mesh.faces)).max() < 1e-12


@pytest.mark.parametrize("family", procedural.COMPOSITE_FAMILIES)
def test_composite_shapes_are_single_non_convex_volumes(family: str) -> None:
    for seed in range(5):
        obj = procedural.generate(family, seed)
        assert obj.mesh.is_watertight and obj.mesh.is_winding_consistent and obj.mesh.body_count == 1
        assert not obj.is_convex()


def test_generate_set_round_robin_and_rebuildable() -> None:
    objects = procedural.generate_set(len(procedural.FAMILIES) + 3, seed=5)
    families = [o.family for o in objects]
    assert families[: len(procedural.FAMILIES)] == list(procedural.FAMILIES)
    assert len({o.object_id for o in objects}) == len(objects)
    assert [o.object_id for o in procedural.generate_set(4, seed=5)] == [o.object_id for o in objects[:4]]
    assert [o.object_id for o in procedural.generate_set(4, seed=6)] != [o.object_id for o in objects[:4]]
    for obj in objects[:6]:
        rebuilt = object_from_id(obj.object_id)
        assert rebuilt.object_id == obj.object_id
        assert np.array_equal(rebuilt.mesh.vertices, obj.mesh.vertices)
    chosen = procedural.generate_set(4, seed=1, families=["mug", "box"])
    assert [o.family for o in chosen] == ["mug", "box", "mug", "box"]


def test_procedural_errors() -> None:
    with pytest.raises(ObjectError, match="unknown procedural family"):
        procedural.generate("teapot", 0)
    with pytest.raises(ObjectError, match="non-negative"):
        procedural.generate("box", -1)
    with pytest.raises(ObjectError, match="unknown procedural families"):
        procedural.generate_set(3, 0, families=["box", "blob"])


# --- ids -----------------------------------------------------------------------------------------------------
def test_id_parsing_round_trips() -> None:
    assert parse_object_id("procedural:mug:12") == ProceduralId("mug", 12)
    assert parse_object_id("mesh:a/b.stl") == MeshId("a/b.stl", 1.0)
    assert parse_object_id(mesh_id("a/b.stl", 0.001)) == MeshId("a/b.stl", 0.001)
    assert parse_object_id(mesh_id("me@home.obj")) == MeshId("me@home.obj", 1.0)
    assert parse_object_id(mesh_id("x@2.obj", 0.1)) == MeshId("x@2.obj", 0.1)
    for bad in ["procedural:mug", "procedural:mug:x", "mesh:", "foo:bar"]:
        with pytest.raises(ObjectError):
            parse_object_id(bad)


def test_object_from_mesh_id_with_root(tmp_path: Path) -> None:
    _write_box(tmp_path / "part_mm.stl", (40.0, 30.0, 20.0))
    obj = object_from_id("mesh:part_mm.stl@0.001", root=tmp_path)
    assert obj.object_id == "mesh:part_mm.stl@0.001" and obj.scale == 0.001
    assert np.allclose(np.sort(obj.extent), [0.02, 0.03, 0.04])
    loaded = load_object(tmp_path / "part_mm.stl", scale=0.001)
    again = object_from_id(loaded.object_id)
    assert again.object_id == loaded.object_id
    assert np.array_equal(again.mesh.vertices, loaded.mesh.vertices)
    with pytest.raises(ObjectError, match="cannot be rebuilt"):
        object_from_id(
            load_object_bytes((tmp_path / "part_mm.stl").read_bytes(), "stl", scale=0.001).object_id
        )


# --- demo objects ----------------------------------------------------------------------------------------------
def test_demo_objects_are_bundled_small_and_reproducible(tmp_path: Path) -> None:
    demos = list_demo_objects()
    assert set(DEMO_OBJECTS) <= set(demos)
    assert sum(p.stat().st_size for p in demos.values()) < 1_000_000
    for path in make_demo_objects(tmp_path):
        # Geometry, not bytes: another triangulation of the same surface is the same object.
        fresh, bundled = (trimesh.load(p, process=False, force="mesh") for p in (path, demos[path.stem]))
        assert_same_surface(fresh, bundled, tol=5e-6, what=f"{path.name} (re-run _make_demo_objects)")
    mug = load_object("mug")
    assert mug.object_id == "mesh:mug" and mug.name == "mug" and mug.mesh.is_volume
    assert np.array_equal(
        object_from_id("mesh:mug", root=tmp_path / "elsewhere").mesh.vertices, mug.mesh.vertices
    )


# --- convex decomposition ----------------------------------------------------------------------------------
def test_convex_shape_is_its_hull(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MACHAGRASP_CACHE", str(tmp_path))
    obj = procedural.generate("cylinder", 4)
    assert obj.is_convex()
    parts = obj.convex_parts()
    assert len(parts) == 1 and np.isclose(parts[0].volume, obj.mesh.volume, rtol=1e-6)
    assert not (tmp_path / "convex").exists()


def _as_mesh_object(obj: ObjectModel) -> ObjectModel:
    """The same mesh without the procedural decomposition, as if loaded from a file (CoACD decomposes it)."""
    return ObjectModel.from_mesh(obj.mesh, object_id=f"mesh:{obj.name}.obj", name=obj.name)


@pytest.mark.slow
def test_convex_decomposition_is_cached(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MACHAGRASP_CACHE", str(tmp_path))
    obj = _as_mesh_object(procedural.generate("mug", 0))
    start = time.perf_counter()
    parts = obj.convex_parts(max_parts=16)
    first = time.perf_counter() - start
    assert 2 <= len(parts) <= 16
    for part in parts:
        assert part.is_volume and part.volume > 0
        assert part.volume >= 0.999 * part.convex_hull.volume
    lo = np.min([p.bounds[0] for p in parts], axis=0)
    hi = np.max([p.bounds[1] for p in parts], axis=0)
    assert np.allclose(lo, obj.mesh.bounds[0], atol=5e-3) and np.allclose(hi, obj.mesh.bounds[1], atol=5e-3)
    path = convex_cache_path(obj.mesh, 16, convex_module.ConvexDecompositionConfig())
    assert path.is_file() and path.parent == tmp_path / "convex"

    fresh = _as_mesh_object(procedural.generate("mug", 0))  # a new instance: no in-memory cache
    start = time.perf_counter()
    again = fresh.convex_parts(max_parts=16)
    second = time.perf_counter() - start
    assert second < first / 5, (first, second)
    assert len(again) == len(parts)
    for a, b in zip(again, parts):
        assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.faces, b.faces)


def test_convex_decomposition_falls_back_to_hull(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MACHAGRASP_CACHE", str(tmp_path))

    def broken(*args: object, **kwargs: object) -> None:
        raise RuntimeError("simulated CoACD failure")

    monkeypatch.setattr(convex_module, "_run_coacd", broken)
    obj = _as_mesh_object(procedural.generate("lshape", 1))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        parts = obj.convex_parts()
    assert any("convex hull" in str(w.message) for w in caught)
    assert len(parts) == 1 and np.isclose(parts[0].volume, obj.mesh.convex_hull.volume)
    assert not any((tmp_path / "convex").glob("*.npz"))


# --- procedural convex pieces --------------------------------------------------------------------------------
NON_CONVEX_FAMILIES = ("torus", "mug", "bottle", "lshape", "tshape")
CONVEX_FAMILIES = tuple(f for f in procedural.FAMILIES if f not in NON_CONVEX_FAMILIES)


def _inside_any(parts: list[trimesh.Trimesh], points: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """(N,) bool: the point lies inside (or on) at least one convex part (all its face planes)."""
    inside = np.zeros(len(points), dtype=bool)
    for part in parts:
        normals = part.face_normals  # (F, 3) outward
        offsets = np.einsum("fd,fd->f", normals, part.vertices[part.faces[:, 0]])  # (F,)
        inside |= (points @ normals.T - offsets <= tol).all(axis=1)
    return inside


def _sample_in_mesh(mesh: trimesh.Trimesh, n: int, rng: np.random.Generator) -> np.ndarray:
    """(n, 3) points uniform in a watertight mesh (rejection sampling in its bounding box)."""
    found: list[np.ndarray] = []
    while sum(map(len, found)) < n:
        candidates = rng.uniform(*mesh.bounds, size=(2 * n, 3))
        found.append(candidates[mesh.contains(candidates)])
    return np.concatenate(found)[:n]


def _sample_in_parts(parts: list[trimesh.Trimesh], n: int, rng: np.random.Generator) -> np.ndarray:
    """(n, 3) points inside the parts, each part getting a share proportional to its volume."""
    volumes = np.array([part.volume for part in parts])
    samples = []
    for part, count in zip(parts, rng.multinomial(n, volumes / volumes.sum())):
        found: list[np.ndarray] = []
        while sum(map(len, found)) < count:
            candidates = rng.uniform(*part.bounds, size=(4 * count + 8, 3))
            found.append(candidates[_inside_any([part], candidates)])
        samples.append(np.concatenate(found)[:count] if found else np.zeros((0, 3)))
    return np.concatenate(samples)


def _assert_convex_pieces(parts: list[trimesh.Trimesh], max_vertices: int = 64) -> None:
    for part in parts:
        assert part.is_volume and part.volume > 0
        assert len(part.vertices) <= max_vertices
        assert part.volume == pytest.approx(part.convex_hull.volume, rel=1e-6)  # convex


@pytest.mark.parametrize("seed", [0, 1, 7])
@pytest.mark.parametrize("family", NON_CONVEX_FAMILIES)
def test_procedural_pieces_are_convex_and_cover_the_mesh(family: str, seed: int) -> None:
    obj = procedural.generate(family, seed)
    parts = obj.convex_parts()
    assert 2 <= len(parts) <= 16
    _assert_convex_pieces(parts)
    rng = np.random.default_rng(seed)
    # the union covers the solid ...
    inside_mesh = _sample_in_mesh(obj.mesh, 2000, rng)
    covered = _inside_any(parts, inside_mesh).mean()
    assert covered >= 0.97, covered
    # ... and stays close to it: points in the union are in the mesh or within 2 mm of its surface
    in_union = _sample_in_parts(parts, 2000, rng)
    outside = in_union[~obj.mesh.contains(in_union)]
    near = 0
    if len(outside):
        _, distance, _ = trimesh.proximity.closest_point(obj.mesh, outside)
        near = int((distance <= 0.002).sum())
    close = (len(in_union) - len(outside) + near) / len(in_union)
    assert close >= 0.97, close


@pytest.mark.parametrize("family", CONVEX_FAMILIES)
def test_convex_families_are_one_small_hull(family: str) -> None:
    for seed in range(3):
        obj = procedural.generate(family, seed)
        (part,) = obj.convex_parts()
        _assert_convex_pieces([part])
        # an inscribed hull of (a subset of) the mesh's vertices: never larger, not much smaller
        assert obj.mesh.volume * 0.85 <= part.volume <= obj.mesh.volume * (1 + 1e-6)
        assert obj.mesh.contains(part.vertices * (1 - 1e-6)).all()


def test_procedural_convex_parts_are_fast_and_never_run_coacd(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("MACHAGRASP_CACHE", str(tmp_path))

    def no_coacd(*args: object, **kwargs: object) -> None:
        raise AssertionError("CoACD must not run for procedural objects")

    monkeypatch.setattr(convex_module, "_run_coacd", no_coacd)
    monkeypatch.setattr(model_module, "convex_parts", no_coacd)
    monkeypatch.setattr(model_module, "cached_convex_parts", no_coacd)
    for family in procedural.FAMILIES:
        for seed in (3, 4):
            obj = procedural.generate(family, seed)
            start = time.perf_counter()
            parts = obj.convex_parts()
            elapsed = time.perf_counter() - start
            assert elapsed < 0.05, (family, elapsed)
            assert 1 <= len(parts) <= 16
            assert (len(parts) == 1) == (family in CONVEX_FAMILIES)
    assert not (tmp_path / "convex").exists()


def test_procedural_pieces_are_deterministic_and_rebuilt_from_ids() -> None:
    for family in (*NON_CONVEX_FAMILIES, "sphere"):
        obj = procedural.generate(family, 5)
        for other in (procedural.generate(family, 5), object_from_id(obj.object_id)):
            parts, again = obj.convex_parts(), other.convex_parts()
            assert len(parts) == len(again)
            for a, b in zip(parts, again):
                assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.faces, b.faces)
    # the returned parts are copies: editing them does not change the object's
    mug = procedural.generate("mug", 5)
    mug.convex_parts()[0].vertices += 1.0
    assert np.abs(mug.convex_parts()[0].vertices).max() < 0.2


def test_procedural_pieces_follow_max_parts_and_vertex_limit() -> None:
    obj = procedural.generate("mug", 2)
    full = obj.convex_parts()
    assert len(full) == 16
    points = np.concatenate([p.vertices for p in full])
    unlimited = convex_module.ConvexDecompositionConfig(max_hull_vertices=10**6)
    inside = _sample_in_mesh(obj.mesh, 1000, np.random.default_rng(0))
    for max_parts in (1, 4, 15):
        merged = obj.convex_parts(max_parts=max_parts)
        assert len(merged) == max_parts
        _assert_convex_pieces(merged)
        assert _inside_any(merged, inside).mean() >= 0.9
        # merging pieces into their hulls only grows the union (before the vertex limit)
        grown = obj.convex_parts(max_parts=max_parts, config=unlimited)
        assert _inside_any(grown, points, tol=1e-7).all()
    config = convex_module.ConvexDecompositionConfig(max_hull_vertices=16)
    small = obj.convex_parts(config=config)
    assert len(small) == 16
    _assert_convex_pieces(small, max_vertices=16)
    with pytest.raises(ObjectError, match="max_parts"):
        obj.convex_parts(max_parts=0)


def test_from_mesh_carries_convex_parts_in_the_object_frame() -> None:
    box = trimesh.creation.box(extents=(0.04, 0.03, 0.02))
    box.apply_translation((0.5, -0.2, 0.1))
    halves = [
        trimesh.creation.box(bounds=[(0.48, -0.215, 0.09), (0.5, -0.185, 0.11)]),
        trimesh.creation.box(bounds=[(0.5, -0.215, 0.09), (0.52, -0.185, 0.11)]),
    ]
    obj = ObjectModel.from_mesh(box, object_id="mesh:box.obj", name="box", convex_parts=halves)
    parts = obj.convex_parts()
    assert len(parts) == 2
    assert np.allclose(np.min([p.bounds[0] for p in parts], axis=0), obj.mesh.bounds[0])
    assert np.allclose(np.max([p.bounds[1] for p in parts], axis=0), obj.mesh.bounds[1])
    assert np.allclose(parts[0].bounds, halves[0].bounds + obj.offset)  # moved with the mesh
    assert np.allclose(halves[0].bounds, [(0.48, -0.215, 0.09), (0.5, -0.185, 0.11)])  # inputs untouched
    with pytest.raises(dataclasses.FrozenInstanceError):
        obj.name = "other"  # type: ignore[misc]
    flat = trimesh.Trimesh(vertices=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces=[[0, 1, 2]], process=False)
    with pytest.raises(ObjectError, match="convex parts"):
        ObjectModel.from_mesh(box, object_id="mesh:box.obj", name="box", convex_parts=[flat])
    with pytest.raises(ObjectError, match="convex parts"):
        ObjectModel.from_mesh(box, object_id="mesh:box.obj", name="box", convex_parts=[])


def test_hull_of_a_mesh_file_is_reduced_to_the_vertex_limit(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("MACHAGRASP_CACHE", str(tmp_path))
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.04)
    obj = ObjectModel.from_mesh(sphere, object_id="mesh:sphere.obj", name="sphere")
    (hull,) = obj.convex_parts()
    _assert_convex_pieces([hull])
    assert 0.85 * obj.mesh.volume <= hull.volume <= obj.mesh.volume
    (tiny,) = obj.convex_parts(config=convex_module.ConvexDecompositionConfig(max_hull_vertices=12))
    _assert_convex_pieces([tiny], max_vertices=12)
    # the reduced hull is spanned by the mesh's own vertices
    distance = np.linalg.norm(tiny.vertices[:, None] - obj.mesh.vertices[None], axis=2).min(axis=1)
    assert distance.max() < 1e-12
    with pytest.raises(ObjectError, match="flat"):
        convex_module.convex_hull_mesh(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.0]]))


def test_surface_comparison_tells_a_moved_surface_from_a_retriangulated_one() -> None:
    mug = load_object("mug").mesh
    retriangulated = mug.copy()
    retriangulated.vertices = np.concatenate([mug.vertices, mug.vertices[mug.faces[:1]].mean(axis=1)])
    assert_same_surface(mug, retriangulated, tol=5e-6, what="same faces plus an unused vertex")
    subdivided = mug.subdivide()  # more vertices and faces, the same surface
    assert_same_surface(mug, subdivided, tol=5e-6, what="subdivided")
    grown = mug.copy()
    grown.apply_scale(1.001)  # up to ~50 µm away
    with pytest.raises(AssertionError):
        assert_same_surface(mug, grown, tol=5e-6, what="scaled")


# --- the one resolver: names, paths and ids ----------------------------------------------------------------
def test_load_object_builds_procedural_ids() -> None:
    loaded, generated = load_object("procedural:box:3"), procedural.generate("box", 3)
    assert loaded.object_id == generated.object_id == "procedural:box:3"
    assert loaded.family == "box" and loaded.name == generated.name
    assert np.array_equal(loaded.mesh.vertices, generated.mesh.vertices)
    assert np.array_equal(loaded.mesh.faces, generated.mesh.faces)
    assert len(loaded.convex_parts()) == len(generated.convex_parts())  # the procedural pieces, no CoACD


def test_resolver_takes_every_spelling(tmp_path: Path) -> None:
    from machagrasp.objects import resolve_object

    box = _write_box(tmp_path / "part_mm.stl", (40.0, 30.0, 20.0))
    by_path = resolve_object(str(box), scale=0.001)
    by_id = resolve_object("mesh:part_mm.stl@0.001", root=tmp_path)
    assert by_path.object_id == mesh_id(str(box), 0.001) and by_id.object_id == "mesh:part_mm.stl@0.001"
    assert np.array_equal(by_path.mesh.vertices, by_id.mesh.vertices)
    assert np.array_equal(resolve_object(box, scale=0.001).mesh.vertices, by_path.mesh.vertices)  # a Path
    demo = resolve_object("mug")
    assert demo.object_id == "mesh:mug"
    assert np.array_equal(resolve_object("mesh:mug").mesh.vertices, demo.mesh.vertices)
    # The data sets' rebuilding is the same resolver restricted to ids.
    assert np.array_equal(
        object_from_id("procedural:mug:7").mesh.vertices, resolve_object("procedural:mug:7").mesh.vertices
    )
    with pytest.raises(ObjectError, match="unknown object id"):
        object_from_id("mug")


def test_resolver_expands_the_shared_data_token(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from machagrasp.objects import SHARED_TOKEN, resolve_object

    (tmp_path / "objects").mkdir()
    _write_box(tmp_path / "objects" / "part.stl", (0.04, 0.03, 0.02))
    monkeypatch.setenv("MACHAGRASP_SHARED_ASSETS", str(tmp_path))
    object_id = f"mesh:{SHARED_TOKEN}/objects/part.stl"
    obj = resolve_object(object_id)
    assert obj.object_id == object_id and np.allclose(np.sort(obj.extent), [0.02, 0.03, 0.04])
    monkeypatch.setenv("MACHAGRASP_SHARED_ASSETS", str(tmp_path / "absent"))
    with pytest.raises(ObjectLoadError, match="shared test data") as err:
        resolve_object(object_id)
    assert err.value.fix is not None and "MACHAGRASP_SHARED_ASSETS" in err.value.fix


@pytest.mark.parametrize(
    ("spec", "scale", "message", "hint"),
    [
        ("procedural:box:x", 1.0, "malformed object id", "procedural:<family>:<seed>"),
        ("procedural:box", 1.0, "malformed object id", "procedural:<family>:<seed>"),
        ("procedural:teapot:1", 1.0, "unknown procedural family", "box"),
        ("procedurl:box:3", 1.0, "unknown object id or missing file", "demo name"),
        ("mesh:", 1.0, "empty path", "mesh:<path>"),
        ("procedural:box:3", 0.001, "carries its own scale", "drop the scale"),
        ("upload:" + "0" * 40, 1.0, "cannot be rebuilt", "save the upload"),
    ],
)
def test_bad_object_spec_is_a_typed_error_with_a_fix(
    spec: str, scale: float, message: str, hint: str
) -> None:
    with pytest.raises(ObjectError, match=message) as err:
        load_object(spec, scale=scale)
    assert err.value.fix is not None and hint in err.value.fix


def test_cli_predict_takes_a_procedural_id(capsys: pytest.CaptureFixture[str]) -> None:
    import json

    from machagrasp.cli import main

    assert main(["predict", "--hand", "allegro", "--object", "procedural:box:3", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["object"] == "procedural:box:3" and out["hand"] == "allegro"
    assert len(out["q"]) == len(out["joint_names"]) == 16 and np.all(np.isfinite(out["q"]))
    assert main(["predict", "--hand", "allegro", "--object", "procedural:teapot:1", "--json"]) == 2
    assert "unknown procedural family" in capsys.readouterr().err
