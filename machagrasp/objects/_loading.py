"""Parsing object meshes from files or in-memory bytes (browser uploads) into :class:`ObjectModel`.

Which file a name or id means is decided in :mod:`machagrasp.objects._resolve`; this module only reads,
checks and repairs the bytes."""

from __future__ import annotations

import hashlib
import io
import math
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np
import trimesh

from ..errors import MachaGraspError, ObjectLoadError, ObjectScaleError
from ._demo import MESH_EXTENSIONS
from ._ids import UPLOAD_PREFIX
from ._model import ObjectModel
from ._repair import check_extent, repair_mesh

_FIX_FORMAT = f"export the mesh as one of {', '.join(MESH_EXTENSIONS)}"


def load_object_bytes(
    data: bytes,
    file_type: str,
    *,
    scale: float = 1.0,
    name: str | None = None,
    max_bytes: int | None = None,
) -> ObjectModel:
    """Parse an object mesh from memory (a browser upload), with the same checks as :func:`machagrasp.objects.load_object`.

    Args:
        data: the file's bytes.
        file_type: ``"stl"``, ``".obj"``, ... (see ``MESH_EXTENSIONS``); a ``.gltf`` must embed its buffers.
        name: display name, also used in error messages (default ``"upload.<type>"``).

    Returns:
        ObjectModel with id ``upload:<sha1 of data>`` (it cannot be rebuilt from the id; save the bytes to a file
        and use :func:`machagrasp.objects.load_object` for a rebuildable ``mesh:`` id).

    Raises:
        ObjectLoadError, ObjectScaleError: as :func:`machagrasp.objects.load_object`; no other exception escapes.
    """
    ext = _normalise_type(file_type, source=name or "upload")
    source = name or f"upload{ext}"
    if not isinstance(data, bytes | bytearray | memoryview):
        raise ObjectLoadError(f"expected bytes, got {type(data).__name__}", source=source)
    data = bytes(data)
    _check_size(len(data), max_bytes, source)
    object_id = f"{UPLOAD_PREFIX}{hashlib.sha1(data).hexdigest()}"
    return _build(data, ext, scale=scale, source=source, name=name or Path(source).stem, object_id=object_id)


def load_mesh_file(
    path: Path, *, scale: float, name: str | None, max_bytes: int | None, object_id: str
) -> ObjectModel:
    """Read, repair and centre the mesh file at ``path``, giving it ``object_id`` (the resolver,
    :func:`machagrasp.objects.resolve_object`, decides which file and which id).

    Raises:
        ObjectLoadError, ObjectScaleError: as :func:`machagrasp.objects.load_object`.
    """
    source = str(path)
    if not path.is_file():
        what = "is a directory, not a mesh file" if path.is_dir() else "file not found"
        raise ObjectLoadError(
            what, source=source, fix="check the path (relative paths start at the current folder)"
        )
    ext = _normalise_type(path.suffix, source=source)
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise ObjectLoadError(
            f"cannot read file ({exc.strerror})", source=source, fix="check permissions"
        ) from None
    _check_size(size, max_bytes, source)
    if ext == ".gltf":  # may reference external .bin buffers and textures next to it
        _check_scale(scale, source)
        geometry = _parse(lambda: trimesh.load_scene(str(path), process=False), ext, source)
        return _finish(geometry, scale=scale, source=source, name=name or path.stem, object_id=object_id)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise ObjectLoadError(
            f"cannot read file ({exc.strerror})", source=source, fix="check permissions"
        ) from None
    return _build(data, ext, scale=scale, source=source, name=name or path.stem, object_id=object_id)


def _build(data: bytes, ext: str, *, scale: float, source: str, name: str, object_id: str) -> ObjectModel:
    _check_scale(scale, source)
    if len(data) == 0:
        raise ObjectLoadError("the file is empty (0 bytes)", source=source, fix="export the mesh again")
    geometry = _parse(
        lambda: trimesh.load_scene(io.BytesIO(data), file_type=ext[1:], process=False), ext, source
    )
    return _finish(geometry, scale=scale, source=source, name=name, object_id=object_id)


def _parse(loader: Callable[[], object], ext: str, source: str) -> trimesh.Trimesh:
    """Run a trimesh loader, turning every failure into :class:`ObjectLoadError`; concatenate scenes."""
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            loaded = loader()
            mesh = loaded.to_mesh() if isinstance(loaded, trimesh.Scene) else loaded
    except MachaGraspError:
        raise
    except Exception as exc:  # trimesh and numpy raise many kinds of errors on corrupt input
        detail = f"{type(exc).__name__}: {exc}"[:200]
        raise ObjectLoadError(
            f"cannot parse as {ext} ({detail})",
            source=source,
            fix=f"the file is corrupt or not really {ext}; {_FIX_FORMAT}",
        ) from None
    if not isinstance(mesh, trimesh.Trimesh):
        raise ObjectLoadError(
            f"the file holds no triangle mesh ({type(mesh).__name__})", source=source, fix=_FIX_FORMAT
        )
    return mesh


def _finish(mesh: trimesh.Trimesh, *, scale: float, source: str, name: str, object_id: str) -> ObjectModel:
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            vertices, faces = np.asarray(mesh.vertices), np.asarray(mesh.faces)
            repaired = repair_mesh(vertices, faces, source)
            scaled = trimesh.Trimesh(
                vertices=np.asarray(repaired.vertices) * scale,
                faces=np.asarray(repaired.faces),
                process=False,
            )
            check_extent(scaled, scale, source)
            return ObjectModel.from_mesh(scaled, object_id=object_id, name=name, scale=scale, family=None)
    except MachaGraspError:
        raise
    except Exception as exc:  # a repair step choking on pathological geometry
        raise ObjectLoadError(
            f"cannot repair the mesh ({type(exc).__name__}: {exc})"[:300],
            source=source,
            fix="re-export the mesh; it is probably corrupt",
        ) from None


def _normalise_type(file_type: str, source: str) -> str:
    ext = file_type.lower().strip()
    ext = ext if ext.startswith(".") else f".{ext}"
    if ext not in MESH_EXTENSIONS:
        raise ObjectLoadError(f"unknown mesh file type {file_type!r}", source=source, fix=_FIX_FORMAT)
    return ext


def _check_size(size: int, max_bytes: int | None, source: str) -> None:
    if max_bytes is not None and size > max_bytes:
        raise ObjectLoadError(
            f"file is {size / 1e6:.1f} MB, over the {max_bytes / 1e6:.1f} MB limit",
            source=source,
            fix="simplify the mesh (e.g. decimate it) before loading",
        )


def _check_scale(scale: float, source: str) -> None:
    try:
        ok = math.isfinite(float(scale)) and float(scale) > 0
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ObjectScaleError(
            f"scale must be a positive finite number, got {scale!r}",
            source=source,
            fix="pass --scale 1 for metres, --scale 0.001 for millimetres",
        )
