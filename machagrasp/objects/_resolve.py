"""The one object resolver: a demo name, a mesh path or an object id -> :class:`ObjectModel`.

Every place that turns text into an object goes through :func:`resolve_object`: :func:`load_object` (the
commands' ``--object``), :func:`object_from_id` (the data sets rebuild their objects from stored ids) and the
viewer. What each form means:

- ``procedural:<family>:<seed>``: :func:`machagrasp.objects.procedural.generate`;
- ``mesh:<path>[@<scale>]``: that mesh file (``$SHARED/...`` in the shared test data, other relative paths
  relative to ``root``, a bare name with no such file a demo object), keeping the id as written;
- ``upload:<sha1>``: refused (it names bytes parsed in memory, see :func:`load_object_bytes`);
- anything else: a mesh file path, or a bare demo name such as ``mug`` when no file of that name exists.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

from ..errors import ObjectError, ObjectLoadError
from ._demo import is_bare_name, list_demo_objects
from ._ids import (
    ID_FORMS,
    MeshId,
    ProceduralId,
    UploadId,
    is_object_id,
    mesh_id,
    parse_object_id,
    resolve_mesh_path,
)
from ._loading import load_mesh_file
from ._model import ObjectModel
from .procedural import generate

_SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9_-]+:")
"""``word:`` at the start: a (mistyped) id rather than a path (a Windows drive letter is one character)."""


def _forms() -> str:
    demos = ", ".join(list_demo_objects()) or "none bundled"
    return f"give a mesh file path, a demo name ({demos}), {ID_FORMS}"


def resolve_object(
    spec: str | Path,
    *,
    scale: float = 1.0,
    root: Path | None = None,
    name: str | None = None,
    max_bytes: int | None = None,
) -> ObjectModel:
    """The object that ``spec`` names (see the module docstring for the forms).

    Args:
        spec: a demo name, a mesh path (a :class:`~pathlib.Path` is always a path), or an object id.
        scale: file units -> metres for a mesh path; an id carries its own scale, so it must stay 1 there.
        root: folder that relative paths in ``mesh:`` ids are resolved against (default: the current folder).
        name: display name (default: the file stem, or ``<family>_<seed>``).
        max_bytes: refuse mesh files larger than this; ``None`` for no limit.

    Returns:
        The object; its ``object_id`` is ``spec`` for an id, ``mesh:<path>[@<scale>]`` for a path or name.

    Raises:
        ObjectError: a malformed or unknown id, an ``upload:`` id, ``scale`` given with an id, an unknown
            procedural family; :class:`ObjectLoadError` / :class:`ObjectScaleError` for mesh files as
            :func:`load_object`.
    """
    if isinstance(spec, str) and is_object_id(spec):
        if float(scale) != 1.0:
            raise ObjectError(
                f"{spec!r} is an object id, which carries its own scale",
                fix="drop the scale, or write it into the id (mesh:<path>@<scale>)",
            )
        return _from_id(spec, root=root, name=name, max_bytes=max_bytes)
    text = spec.as_posix() if isinstance(spec, Path) else str(spec)
    path = Path(text)
    if not path.exists() and isinstance(spec, str) and _SCHEME.match(text):
        raise ObjectError(f"unknown object id or missing file {text!r}", fix=_forms())
    return load_mesh_file(
        _demo_or_path(path, text), scale=scale, name=name, max_bytes=max_bytes, object_id=mesh_id(text, scale)
    )


def load_object(
    path: str | Path,
    *,
    scale: float = 1.0,
    name: str | None = None,
    max_bytes: int | None = None,
) -> ObjectModel:
    """Load an object: a mesh file (repaired and centred), a bundled demo object or an object id.

    Args:
        path: a ``.obj/.stl/.ply/.off/.glb/.gltf`` file (a glTF scene is concatenated into one mesh); a bare
            demo name such as ``"mug"`` (see :func:`list_demo_objects`) when no file of that name exists; or
            an id, ``procedural:<family>:<seed>`` or ``mesh:<path>[@<scale>]``. Resolved by
            :func:`resolve_object`.
        scale: factor from file units to metres (``0.001`` for millimetres); ids carry their own.
        name: display name (default: the file stem).
        max_bytes: refuse files larger than this (e.g. for uploads); ``None`` for no limit.

    Returns:
        ObjectModel with id ``mesh:<path>[@<scale>]`` (or the id given), mesh in metres, centred on its
        surface centroid.

    Raises:
        ObjectLoadError: missing file, unknown extension, unreadable or corrupt data, empty mesh, NaN/inf
            vertices, or nothing left after removing degenerate faces.
        ObjectScaleError: bad ``scale``, or the scaled mesh is over 1 m or under 5 mm across (the message
            names the ``--scale`` value to use).
        ObjectError: a malformed or unknown id.
    """
    return resolve_object(path, scale=scale, name=name, max_bytes=max_bytes)


def object_from_id(object_id: str, *, root: Path | None = None) -> ObjectModel:
    """Rebuild the object an id names (:func:`resolve_object` restricted to ids); its ``object_id`` equals
    ``object_id``.

    Args:
        object_id: ``procedural:<family>:<seed>`` or ``mesh:<path>[@<scale>]``.
        root: folder that relative mesh paths are resolved against (default: the current folder). A bare name
            with no such file there is looked up among the demo objects.

    Raises:
        ObjectError: not an id, a malformed id or an ``upload:`` id; the errors of :func:`load_object` and
            :func:`procedural.generate` otherwise.
    """
    parse_object_id(object_id)  # a path or a demo name is not an id
    return resolve_object(object_id, root=root)


def _from_id(object_id: str, *, root: Path | None, name: str | None, max_bytes: int | None) -> ObjectModel:
    parsed = parse_object_id(object_id)
    if isinstance(parsed, ProceduralId):
        obj = generate(parsed.family, parsed.seed)
        return obj if name is None else dataclasses.replace(obj, name=name)
    if isinstance(parsed, UploadId):
        raise ObjectError(
            f"{object_id!r} names bytes parsed in memory and cannot be rebuilt",
            fix="save the upload to a file and load it with load_object(path)",
        )
    assert isinstance(parsed, MeshId)
    path = resolve_mesh_path(parsed.path, root)
    return load_mesh_file(
        _demo_or_path(path, parsed.path),
        scale=parsed.scale,
        name=name,
        max_bytes=max_bytes,
        object_id=object_id,
    )


def _demo_or_path(path: Path, text: str) -> Path:
    """``path``, or the demo object ``text`` names when ``path`` does not exist and ``text`` is a bare name."""
    if path.exists() or not is_bare_name(text):
        return path
    demos = list_demo_objects()
    if text not in demos:
        raise ObjectLoadError(
            "no such file, and no demo object of that name",
            source=text,
            fix=f"give a path to a mesh file or one of the demo names {sorted(demos)}",
        )
    return demos[text]
