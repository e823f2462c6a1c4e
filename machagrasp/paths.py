"""Where bundled assets and the shared third-party test data live."""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

PACKAGE_ROOT = Path(__file__).resolve().parent
PROJECT_ROOT = PACKAGE_ROOT.parent

__all__ = [
    "PACKAGE_ROOT",
    "PROJECT_ROOT",
    "PackedFiles",
    "cache_dir",
    "install_packed",
    "local_file",
    "packed_path",
    "shared_assets",
    "static_assets",
]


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


# ---------------------------------------------------------------------------------------------------
# Packed files: what a cluster worker receives instead of the driver's paths
# ---------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class PackedFiles:
    """Files a driver sends to cluster workers, whose disks do not hold the driver's paths.

    ``files`` maps a key (the driver's absolute path, or a path as an object id writes it, such as
    ``$SHARED/objects/...``) to the file's bytes; ``aliases`` maps other spellings of a file (a bundled hand's
    name, a relative path as given on the command line) to its key. A worker unpacks them under a folder of
    its own that mirrors the keys' layout, so a URDF's relative mesh references still resolve there."""

    files: dict[str, bytes] = field(default_factory=dict)
    aliases: dict[str, str] = field(default_factory=dict)

    def merged(self, *others: PackedFiles) -> PackedFiles:
        files, aliases = dict(self.files), dict(self.aliases)
        for o in others:
            files.update(o.files)
            aliases.update(o.aliases)
        return PackedFiles(files, aliases)

    @classmethod
    def of(cls, paths: Mapping[str, Path], aliases: Mapping[str, str] | None = None) -> PackedFiles:
        """Read ``paths`` (key -> file on this machine) into a pack."""
        return cls({k: Path(p).read_bytes() for k, p in paths.items()}, dict(aliases or {}))


_PACKED: dict[str, Path] = {}
"""This process's unpacked files by key and alias (empty except on cluster workers)."""


def _relative(key: str) -> Path:
    parts = [p for p in Path(key.replace("$", "_")).parts if p not in ("/", "", ".")]
    return Path(*[("_up" if p == ".." else p) for p in parts])


def install_packed(packed: PackedFiles) -> Path:
    """Unpack ``packed`` into a fresh temporary folder (removed when the process exits) and make
    :func:`packed_path` find its files; returns the folder."""
    root = Path(tempfile.mkdtemp(prefix="machagrasp-packed-"))
    atexit.register(shutil.rmtree, root, True)
    for key, data in packed.files.items():
        dest = root / _relative(key)
        dest.parent.mkdir(parents=True, exist_ok=True)
        dest.write_bytes(data)
        _PACKED[key] = dest
    for alias, key in packed.aliases.items():
        _PACKED[alias] = _PACKED[key]
    return root


def packed_path(key: str | Path) -> Path | None:
    """Where the file the driver packed under ``key`` lies in this process, or ``None`` (not packed)."""
    return _PACKED.get(str(key)) if _PACKED else None


def local_file(path: str | Path) -> Path:
    """``path``, or this process's unpacked copy of it where the driver packed it."""
    return packed_path(path) or Path(path)
