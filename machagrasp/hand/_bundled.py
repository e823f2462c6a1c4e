"""The hands shipped in ``static_assets/hands/`` (authored by this project)."""

from __future__ import annotations

from pathlib import Path

from .._paths import shared_assets, static_assets


def bundled_hands() -> dict[str, Path]:
    """Bundled hand name -> URDF path (``static_assets/hands/<name>/<name>.urdf``)."""
    root = static_assets() / "hands"
    if not root.is_dir():
        return {}
    return {d.name: d / f"{d.name}.urdf" for d in sorted(root.iterdir()) if (d / f"{d.name}.urdf").is_file()}


def shared_hands() -> dict[str, Path]:
    """The real third-party hands in ``../shared/assets/hands`` (test and evaluation data), if present."""
    root = shared_assets()
    if root is None or not (root / "hands").is_dir():
        return {}
    return {
        d.name: d / f"{d.name}.urdf"
        for d in sorted((root / "hands").iterdir())
        if (d / f"{d.name}.urdf").is_file()
    }
