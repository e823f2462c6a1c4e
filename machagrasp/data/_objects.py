"""Which objects a synthesis uses, and how their ids are turned back into objects."""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

from ..errors import DataError
from ..objects import MESH_EXTENSIONS, SHARED_TOKEN, ObjectModel, mesh_id, procedural, resolve_object
from ..paths import shared_assets


def parse_procedural(spec: str) -> tuple[int, int]:
    """``procedural:N[,SEED]`` -> (N, SEED)."""
    body = spec.split(":", 1)[1]
    n_text, _, seed_text = body.partition(",")
    try:
        return int(n_text), int(seed_text or 0)
    except ValueError:
        raise DataError(f"bad object spec {spec!r}", fix="write procedural:N or procedural:N,SEED") from None


def object_ids_for(spec: str, families: tuple[str, ...] | list[str] | None, scale: float = 1.0) -> list[str]:
    """The object ids of a synthesis: ``procedural:N[,SEED]`` (procedural families, seeded) or a folder."""
    if spec.startswith("procedural:"):
        n, seed = parse_procedural(spec)
        fams = list(families) if families else list(procedural.FAMILIES)
        unknown = set(fams) - set(procedural.FAMILIES)
        if unknown:
            raise DataError(
                f"unknown families {sorted(unknown)}", fix=f"use {', '.join(procedural.FAMILIES)}"
            )
        ss = np.random.SeedSequence(seed)
        seeds = ss.generate_state(n, dtype=np.uint32)
        return [f"procedural:{fams[i % len(fams)]}:{int(seeds[i])}" for i in range(n)]
    folder = Path(spec)
    if not folder.is_dir():
        raise DataError(
            f"{spec!r} is neither procedural:N[,SEED] nor a folder of meshes",
            fix="give e.g. procedural:1000,0 or ../shared/assets/objects/contactdb",
        )
    files = sorted(p for p in folder.iterdir() if p.suffix.lower() in MESH_EXTENSIONS)
    if not files:
        raise DataError(
            "no mesh files in the folder", source=folder, fix=f"use {', '.join(MESH_EXTENSIONS)} files"
        )
    return [mesh_object_id(p, scale) for p in files]


def mesh_object_id(path: Path, scale: float = 1.0) -> str:
    """``mesh:$SHARED/objects/...`` for shared test data (portable), else the absolute path."""
    path = path.resolve()
    shared = shared_assets()
    text = str(path)
    if shared is not None and path.is_relative_to(shared.resolve()):
        text = f"{SHARED_TOKEN}/{path.relative_to(shared.resolve())}"
    return mesh_id(text, scale)


@functools.lru_cache(maxsize=64)
def cached_object(object_id: str) -> ObjectModel:
    """The object of a stored id (:func:`machagrasp.objects.resolve_object`, which expands ``$SHARED``),
    cached: synthesis, replay and evaluation rebuild the same objects many times."""
    return resolve_object(object_id)
