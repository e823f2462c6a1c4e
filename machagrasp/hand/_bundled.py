"""The hands shipped in ``static_assets/hands/`` (authored by this project), and the real third-party hands
in ``../shared/assets`` that tests and evaluations use."""

from __future__ import annotations

from pathlib import Path

from ..paths import shared_assets, static_assets


def bundled_hands() -> dict[str, Path]:
    """Bundled hand name -> URDF path (``static_assets/hands/<name>/<name>.urdf``)."""
    root = static_assets() / "hands"
    if not root.is_dir():
        return {}
    return {d.name: d / f"{d.name}.urdf" for d in sorted(root.iterdir()) if (d / f"{d.name}.urdf").is_file()}


def shared_hands() -> dict[str, Path]:
    """The real third-party hands in ``../shared/assets/hands`` (test and evaluation data), if present."""
    return _hands_under("hands")


def more_hands() -> dict[str, Path]:
    """The further real hands in ``../shared/assets/more_hands`` (a Schunk SVH with 11 mimic joints, a Panda
    parallel gripper with a prismatic DoF and GLB visuals), if present."""
    return _hands_under("more_hands")


def _hands_under(folder: str) -> dict[str, Path]:
    """Hand name -> ``<shared assets>/<folder>/<name>/<name>.urdf``."""
    root = shared_assets()
    if root is None or not (root / folder).is_dir():
        return {}
    return {
        d.name: d / f"{d.name}.urdf"
        for d in sorted((root / folder).iterdir())
        if (d / f"{d.name}.urdf").is_file()
    }
