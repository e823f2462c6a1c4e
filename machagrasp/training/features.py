"""The feature cache: the frozen object encoder's features of every object under every bank rotation,
computed once per run folder (``feature_cache.pt``) and written atomically.

A cache that cannot be read (a crash of an older version mid-write, a truncated copy) is rebuilt, with a
warning; one computed for other objects is an error, since the run's statistics came from those.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import Tensor

from .._io import atomic_write
from ..checkpoint import torch_load_safe
from ..data import AugmentConfig, augment_points
from ..errors import CheckpointError, DataError
from ..model import MachaGraspNet
from .distributed import barrier

CACHE_NAME = "feature_cache.pt"
_REBUILD = f"delete {CACHE_NAME}; the next run rebuilds it"


@torch.no_grad()
def object_feature_cache(
    net: MachaGraspNet,
    points: np.ndarray,
    bank: Tensor,
    aug: AugmentConfig,
    n_points: int,
    seed: int,
    batch: int = 32,
    progress: bool = True,
) -> Tensor:
    """(n_obj, A, F) features of the frozen object encoder for every object under every bank rotation (on the
    CPU, computed on the encoder's device)."""
    from tqdm import tqdm

    n, A = len(points), len(bank)
    g = torch.Generator().manual_seed(seed)
    out = torch.zeros(n, A, net.cfg.pointnet.out_dim)
    pts = torch.from_numpy(points[:, :n_points].astype(np.float32))
    net.object_encoder.eval()
    device = next(net.object_encoder.parameters()).device
    jobs = [(o, a) for o in range(n) for a in range(A)]
    for s in tqdm(range(0, len(jobs), batch), desc="object features", disable=not progress, unit="batch"):
        chunk = jobs[s : s + batch]
        o_idx = torch.tensor([o for o, _ in chunk])
        a_idx = torch.tensor([a for _, a in chunk])
        clouds = augment_points(bank[a_idx], pts[o_idx], aug, g)
        # the identity entry is the clean cloud, as seen at validation and inference
        clouds = torch.where((a_idx == 0)[:, None, None], pts[o_idx], clouds)
        out[o_idx, a_idx] = net.encode_object(clouds.to(device)).float().cpu()
    return out


def write_feature_cache(path: Path, features: Tensor, object_ids: list[str]) -> None:
    """Write the cache atomically: a reader (or a crash) never sees half of it."""
    atomic_write(path, lambda f: torch.save({"features": features, "object_ids": object_ids}, f))


def _load(path: Path) -> dict[str, Any]:
    """The cache's contents; :class:`CheckpointError` if the file is unreadable or not a feature cache."""
    cached = torch_load_safe(path, what="the feature cache", fix=_REBUILD)
    if (
        not isinstance(cached, dict)
        or not isinstance(cached.get("features"), Tensor)
        or not isinstance(cached.get("object_ids"), list)
    ):
        raise CheckpointError("not a feature cache (no features and object ids)", source=path, fix=_REBUILD)
    return cached


def read_feature_cache(path: Path, object_ids: list[str]) -> Tensor:
    """The cached (n_obj, A, F) features; :class:`CheckpointError` if the file is unreadable, and
    :class:`DataError` if it holds the features of other objects than ``object_ids``."""
    cached = _load(path)
    if cached["object_ids"] != object_ids:
        raise DataError(
            "the feature cache is for other objects",
            source=path,
            fix=f"delete {CACHE_NAME} (or the run folder) and start again",
        )
    features: Tensor = cached["features"]
    return features


def _readable(path: Path) -> bool:
    """Whether ``path`` holds a feature cache that loads (for whichever objects); warns when it does not."""
    try:
        _load(path)
    except CheckpointError as e:
        warnings.warn(f"rebuilding the feature cache: {e}", stacklevel=3)
        return False
    return True


def ensure_feature_cache(
    path: Path,
    net: MachaGraspNet,
    points: np.ndarray,
    object_ids: list[str],
    bank: Tensor,
    aug: AugmentConfig,
    n_points: int,
    seed: int,
    rank: int,
    world: int,
    progress: bool = True,
) -> Tensor:
    """The run's feature cache: rank 0 computes it when it is absent or unreadable, every rank reads it."""
    if rank == 0 and not (path.exists() and _readable(path)):
        feats = object_feature_cache(net, points, bank, aug, n_points, seed, progress=progress)
        write_feature_cache(path, feats, object_ids)
    barrier(world)
    return read_feature_cache(path, object_ids)
