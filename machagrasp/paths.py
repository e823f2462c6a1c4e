"""Where bundled assets and the shared third-party test data live."""

from __future__ import annotations

import os
from pathlib import Path

PACKAGE_ROOT = Path(__file__).resolve().parent
PROJECT_ROOT = PACKAGE_ROOT.parent

__all__ = ["PACKAGE_ROOT", "PROJECT_ROOT", "cache_dir", "shared_assets", "static_assets"]


def static_assets() -> Path:
    """The bundled assets folder (``MACHAGRASP_ASSETS`` overrides)."""
    env = os.environ.get("MACHAGRASP_ASSETS")
    return Path(env) if env else PROJECT_ROOT / "static_assets"


def shared_assets() -> Path | None:
    """Third-party test data (``../shared/assets`` beside the project, or ``MACHAGRASP_SHARED_ASSETS``).

    Returns ``None`` when it is absent or empty: tests, benchmarks and evaluation skip what needs it (an
    empty ``MACHAGRASP_SHARED_ASSETS`` folder shows what a fresh clone without it does).
    """
    env = os.environ.get("MACHAGRASP_SHARED_ASSETS")
    path = Path(env) if env else PROJECT_ROOT.parent / "shared" / "assets"
    return path if path.is_dir() and any(path.iterdir()) else None


def cache_dir() -> Path:
    """On-disk cache (convex decompositions, fitted primitives); ``MACHAGRASP_CACHE`` overrides."""
    env = os.environ.get("MACHAGRASP_CACHE")
    path = Path(env) if env else Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "machagrasp"
    path.mkdir(parents=True, exist_ok=True)
    return path
