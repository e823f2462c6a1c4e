"""Objects' mesh files packed for cluster workers, whose disks hold neither the driver's paths nor,
necessarily, the shared test data."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from ..paths import PackedFiles
from ._ids import MeshId, parse_object_id, resolve_mesh_path


def pack_objects(object_ids: Iterable[str], *, root: Path | None = None) -> PackedFiles:
    """The mesh files of the ``mesh:`` ids among ``object_ids``, each keyed by the path as its id writes it
    (``$SHARED/...``, absolute or relative to ``root``), so a worker rebuilds the same object from the same id.
    Procedural ids need no file; a name with no file here (a bundled demo object) is left to the worker."""
    paths: dict[str, Path] = {}
    for oid in object_ids:
        parsed = parse_object_id(oid)
        if not isinstance(parsed, MeshId) or parsed.path in paths:
            continue
        path = resolve_mesh_path(parsed.path, root)
        if path.is_file():
            paths[parsed.path] = path
    return PackedFiles.of(paths)
