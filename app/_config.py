"""The viewer's options (the ``machagrasp-viewer`` command line, through tyro)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class ViewerConfig:
    """Options of ``machagrasp-viewer``; every one has a bundled default."""

    hand: str = "robotiq3f"
    """A URDF path or a bundled hand name (``robotiq3f`` and ``robotiq3f.urdf`` both find the bundled hand)."""
    object: str = "mug"
    """An object mesh path, a demo object name (``mug``, ``box`` ...), or ``procedural:<family>:<seed>``."""
    checkpoint: Path | None = None
    """The main checkpoint; default: the hand's KAL model (its own fine-tuned one where shipped)."""
    compare: Path | None = None
    """The checkpoint drawn as the second hand; default: the matching MSE model."""
    host: str = "127.0.0.1"
    """Interface to bind (``0.0.0.0`` to serve other machines). Beyond loopback, server-side paths are off
    unless ``--allow-paths`` names the folder they must stay in."""
    allow_paths: Path | None = None
    """The folder that typed hand and object paths (and every mesh a URDF names) must lie in, symlinks
    resolved. Needed for paths when ``--host`` is not loopback; on loopback it confines them too."""
    port: int = 8080
    n_points: int = 2048
    """Surface samples drawn as the object's point cloud."""
    max_upload_mb: float = 20.0
    """Uploads (object meshes, zipped hands) larger than this are refused before they are buffered."""
    max_unpacked_mb: float = 200.0
    """A zipped hand may unpack to at most this much."""
    gallery_size: int = 8
    """Proposals in a gallery, by default (the panel's "Proposals" number changes it)."""
    proposal_seed: int = 0
    """Seed of the "next proposal" sampler."""
    adapt_dir: Path | None = None
    """Where "Adapt to this hand" keeps its run folders (default: ``viewer-adapt`` in the MachaGrasp cache,
    ``~/.cache/machagrasp``); the same hand, overrides, base checkpoint and size reuse one folder, so a rerun
    resumes."""
    torch_threads: int = 1
    """torch intra-op threads (0: leave torch's default). The per-move model work is a few small matrices:
    one thread avoids oversubscribing a shared CPU, where more threads contend for the cores."""
