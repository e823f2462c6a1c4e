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
    """Interface to bind (``0.0.0.0`` to serve other machines)."""
    port: int = 8080
    n_points: int = 2048
    """Surface samples drawn as the object's point cloud."""
    max_upload_mb: float = 20.0
    """Uploaded object meshes larger than this are refused."""
    proposal_seed: int = 0
    """Seed of the "next proposal" sampler."""
    torch_threads: int = 1
    """torch intra-op threads (0: leave torch's default). The per-move model work is a few small matrices:
    one thread avoids oversubscribing a shared CPU (2 threads under load ran 100x slower here)."""
