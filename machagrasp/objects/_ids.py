"""Object ids: short strings from which an object is rebuilt (the data engine stores only these).

- ``procedural:<family>:<seed>``: :func:`machagrasp.objects.procedural.generate` (``seed`` a non-negative int).
- ``mesh:<path>[@<scale>]``: :func:`machagrasp.objects.load_object`; ``path`` as given (POSIX separators,
  relative paths are resolved against a root when rebuilding, a bare name may be a demo object), ``scale``
  written with ``repr`` so that it round-trips exactly, omitted when 1.
- ``upload:<sha1>``: bytes parsed in memory; it names the data but cannot be rebuilt.

A mesh path that starts with ``$SHARED/`` lives in the shared third-party test data
(:func:`machagrasp.paths.shared_assets`), so that data sets stay portable between machines.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path, PurePath

from ..errors import ObjectError, ObjectLoadError
from ..paths import packed_path, shared_assets

PROCEDURAL_PREFIX = "procedural:"
MESH_PREFIX = "mesh:"
UPLOAD_PREFIX = "upload:"
SHARED_TOKEN = "$SHARED"
"""A mesh id's path prefix standing for the shared test data folder."""
ID_FORMS = "'procedural:<family>:<seed>' or 'mesh:<path>[@<scale>]'"


@dataclasses.dataclass(frozen=True)
class ProceduralId:
    """A parsed ``procedural:<family>:<seed>`` id."""

    family: str
    seed: int


@dataclasses.dataclass(frozen=True)
class MeshId:
    """A parsed ``mesh:<path>[@<scale>]`` id."""

    path: str
    scale: float


@dataclasses.dataclass(frozen=True)
class UploadId:
    """A parsed ``upload:<sha1>`` id."""

    digest: str


def procedural_id(family: str, seed: int) -> str:
    """``procedural:<family>:<seed>``."""
    return f"{PROCEDURAL_PREFIX}{family}:{int(seed)}"


def mesh_id(path: str | PurePath, scale: float = 1.0) -> str:
    """``mesh:<path>`` or ``mesh:<path>@<scale>`` (POSIX separators; scale omitted when exactly 1)."""
    text = PurePath(path).as_posix() if isinstance(path, PurePath) else str(path).replace("\\", "/")
    return f"{MESH_PREFIX}{text}" if float(scale) == 1.0 else f"{MESH_PREFIX}{text}@{float(scale)!r}"


def parse_object_id(object_id: str) -> ProceduralId | MeshId | UploadId:
    """Parse an object id; raises :class:`ObjectError` naming the expected forms when it is malformed."""
    forms = f"expected {ID_FORMS}"
    if object_id.startswith(PROCEDURAL_PREFIX):
        family, sep, seed_text = object_id[len(PROCEDURAL_PREFIX) :].rpartition(":")
        if not sep or not family or not seed_text.isdigit():
            raise ObjectError(f"malformed object id {object_id!r}", fix=forms)
        return ProceduralId(family=family, seed=int(seed_text))
    if object_id.startswith(MESH_PREFIX):
        body = object_id[len(MESH_PREFIX) :]
        path, scale = body, 1.0
        head, sep, tail = body.rpartition("@")
        if sep and head:
            try:
                value = float(tail)
            except ValueError:
                value = math.nan  # an '@' that is part of the file name
            if math.isfinite(value) and value > 0:
                path, scale = head, value
        if not path:
            raise ObjectError(f"malformed object id {object_id!r}: empty path", fix=forms)
        return MeshId(path=path, scale=scale)
    if object_id.startswith(UPLOAD_PREFIX):
        return UploadId(digest=object_id[len(UPLOAD_PREFIX) :])
    raise ObjectError(f"unknown object id {object_id!r}", fix=forms)


def is_object_id(text: str) -> bool:
    """Whether ``text`` is written as an object id (one of the prefixes above) rather than a path or name."""
    return text.startswith((PROCEDURAL_PREFIX, MESH_PREFIX, UPLOAD_PREFIX))


def resolve_mesh_path(path: str, root: Path | None) -> Path:
    """A mesh id's path as a file path: ``$SHARED/...`` in the shared test data, other relative paths relative
    to ``root`` (default: as given).

    Raises:
        ObjectLoadError: a ``$SHARED/`` path while the shared test data is absent.
    """
    if (packed := packed_path(path)) is not None:  # a cluster worker's copy of the driver's file
        return packed
    if path.startswith(f"{SHARED_TOKEN}/"):
        shared = shared_assets()
        if shared is None:
            raise ObjectLoadError(
                "the object lives in the shared test data, which is absent",
                source=path,
                fix="set MACHAGRASP_SHARED_ASSETS to the shared assets folder",
            )
        return shared / path[len(SHARED_TOKEN) + 1 :]
    candidate = Path(path)
    if root is not None and not candidate.is_absolute():
        candidate = Path(root) / candidate
    return candidate
