"""Rebuilding an object from its id (the data engine stores ids, not meshes)."""

from __future__ import annotations

from pathlib import Path

from ..errors import ObjectError
from ._demo import is_bare_name
from ._ids import MeshId, ProceduralId, UploadId, parse_object_id, resolve_mesh_path
from ._loading import _load_path
from ._model import ObjectModel
from .procedural import generate


def object_from_id(object_id: str, *, root: Path | None = None) -> ObjectModel:
    """Rebuild the object an id names; the result's ``object_id`` equals ``object_id``.

    Args:
        object_id: ``procedural:<family>:<seed>`` or ``mesh:<path>[@<scale>]``.
        root: folder that relative mesh paths are resolved against (default: the current folder). A bare name
            with no such file there is looked up among the demo objects.

    Raises:
        ObjectError: a malformed id or an ``upload:`` id; the errors of :func:`load_object` and
            :func:`procedural.generate` otherwise.
    """
    parsed = parse_object_id(object_id)
    if isinstance(parsed, ProceduralId):
        return generate(parsed.family, parsed.seed)
    if isinstance(parsed, UploadId):
        raise ObjectError(
            f"{object_id!r} names bytes parsed in memory and cannot be rebuilt",
            fix="save the upload to a file and load it with load_object(path)",
        )
    assert isinstance(parsed, MeshId)
    path = resolve_mesh_path(parsed.path, root)
    if not path.exists() and is_bare_name(parsed.path):
        path = Path(parsed.path)  # a demo name
    return _load_path(path, scale=parsed.scale, name=None, max_bytes=None, object_id=object_id)
