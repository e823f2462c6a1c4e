"""A hand's files packed for cluster workers: the URDF, its hand config and every mesh it references."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from pathlib import Path

from ..errors import URDFParseError
from ..paths import PackedFiles
from ._config import config_path_for
from ._model import resolve_hand_path
from ._urdf import resolve_mesh_path


def pack_hands(specs: Iterable[str | Path]) -> PackedFiles:
    """The files of the hands ``specs`` (bundled names or URDF paths), keyed by their absolute paths here.

    Each spec as written is an alias of its URDF, so a worker that unpacks the pack loads the same hand from
    the same spec (:func:`~machagrasp.hand.resolve_hand_path` looks packed files up first). The meshes keep
    their place relative to the URDF, so relative, ``package://`` and absolute references all resolve there.
    """
    paths: dict[str, Path] = {}
    aliases: dict[str, str] = {}
    for spec in specs:
        urdf = Path(os.path.abspath(resolve_hand_path(spec)))
        paths[str(urdf)] = urdf
        aliases[str(spec)] = str(urdf)
        config = config_path_for(urdf)
        if config.is_file():
            paths[str(config)] = config
        for mesh in _mesh_files(urdf):
            paths[str(mesh)] = mesh
    return PackedFiles.of(paths, aliases)


def _mesh_files(urdf: Path) -> list[Path]:
    """The mesh files the URDF references that exist here (as absolute, unresolved paths)."""
    try:
        root = ET.fromstring(urdf.read_bytes())
    except ET.ParseError as e:
        raise URDFParseError(f"not well-formed XML ({e})", source=urdf) from None
    found = []
    for el in root.iter("mesh"):
        filename = el.get("filename")
        if not filename:
            continue
        for cand in resolve_mesh_path(filename, urdf.parent):
            if cand.is_file():
                found.append(Path(os.path.abspath(cand)))
                break
    return found
