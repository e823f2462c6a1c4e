"""The project's own demo objects in ``static_assets/objects/`` (made by ``_make_demo_objects.py``)."""

from __future__ import annotations

from pathlib import Path

from ..paths import static_assets

MESH_EXTENSIONS: tuple[str, ...] = (".obj", ".stl", ".ply", ".off", ".glb", ".gltf")
"""File types :func:`machagrasp.objects.load_object` reads (lower case, with the dot)."""


def demo_objects_dir() -> Path:
    """``static_assets()/objects``."""
    return static_assets() / "objects"


def list_demo_objects() -> dict[str, Path]:
    """Bundled demo objects by name (file stem), sorted by name; empty when the folder is absent."""
    folder = demo_objects_dir()
    if not folder.is_dir():
        return {}
    found = {
        p.stem: p for p in sorted(folder.iterdir()) if p.is_file() and p.suffix.lower() in MESH_EXTENSIONS
    }
    return dict(sorted(found.items()))


def is_bare_name(text: str) -> bool:
    """Whether ``text`` looks like a demo name (``"mug"``) rather than a path (no separator, no suffix)."""
    return bool(text) and "/" not in text and "\\" not in text and Path(text).suffix == ""
