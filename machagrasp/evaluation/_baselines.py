"""The baselines that need training grasps: the PCA mean and nearest-neighbour retrieval."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import DataError


def object_descriptor(points: np.ndarray) -> np.ndarray:
    """(P, 3) object-frame points -> (6,): standard deviations along the principal axes (descending) and the
    extents along them (m). Invariant to rotations of the object, cheap, and enough to tell a pen from a mug."""
    p = np.asarray(points, dtype=np.float64)
    p = p - p.mean(axis=0)
    evals, evecs = np.linalg.eigh(p.T @ p / max(len(p), 1))
    order = np.argsort(evals)[::-1]
    proj = p @ evecs[:, order]
    return np.concatenate([np.sqrt(np.maximum(evals[order], 0.0)), np.ptp(proj, axis=0)])


def pose_features(T_object_wrist: np.ndarray) -> np.ndarray:
    """(N, 4, 4) -> (N, 9): wrist translation (m) and rot6d (the first two columns of R)."""
    T = np.asarray(T_object_wrist, dtype=np.float64).reshape(-1, 4, 4)
    return np.concatenate([T[:, :3, 3], T[:, :3, 0], T[:, :3, 1]], axis=1)


_BLOCKS = (slice(0, 3), slice(3, 9), slice(9, 15))
"""Feature blocks: translation (3), rot6d (6), object descriptor (6)."""


@dataclass(frozen=True, eq=False)
class HandBaselines:
    """One hand's training articulations, for the PCA-mean and nearest-neighbour baselines.

    Nearest-neighbour features are [translation (3), rot6d (6), object descriptor (6)], each dimension
    standardised over the training grasps, each block scaled by 1/sqrt(its size) so that position,
    orientation and object weigh the same.
    """

    mean_q: np.ndarray
    """(D,) mean training articulation."""
    q: np.ndarray
    """(N, D) training articulations."""
    features: np.ndarray
    """(N, 15) weighted, standardised features."""
    offset: np.ndarray
    """(15,) feature means."""
    scale: np.ndarray
    """(15,) per-dimension divisor (std / block weight)."""
    n_objects: int

    @classmethod
    def from_grasps(cls, grasps: Any, hand_index: int, dof: int) -> HandBaselines:
        """From a GraspSet's grasps of hand ``hand_index`` (stable grasps only)."""
        sel = np.nonzero(grasps.hand_index == hand_index)[0]
        if len(sel) == 0:
            raise DataError("no training grasps for this hand")
        q = grasps.q[sel, :dof].astype(np.float64)
        desc = np.stack([object_descriptor(p) for p in grasps.points])
        raw = np.concatenate([pose_features(grasps.T_object_wrist[sel]), desc[grasps.object_index[sel]]], 1)
        offset = raw.mean(axis=0)
        std = np.maximum(raw.std(axis=0), 1e-6)
        weight = np.zeros(raw.shape[1])
        for b in _BLOCKS:
            weight[b] = 1.0 / math.sqrt(b.stop - b.start)
        scale = std / weight
        return cls(
            q.mean(axis=0),
            q,
            (raw - offset) / scale,
            offset,
            scale,
            len(np.unique(grasps.object_index[sel])),
        )

    def nearest(self, T_object_wrist: np.ndarray, descriptor: np.ndarray) -> np.ndarray:
        """(B, 4, 4) wrist poses on an object with ``descriptor`` (6,) -> (B, D) nearest training q."""
        poses = pose_features(T_object_wrist)
        raw = np.concatenate([poses, np.broadcast_to(descriptor, (len(poses), 6))], axis=1)
        f = (raw - self.offset) / self.scale
        # squared distances in chunks: (B, N) = |f|^2 - 2 f.F + |F|^2
        ff = np.einsum("nd,nd->n", self.features, self.features)
        out = np.empty(len(f), dtype=np.int64)
        for s in range(0, len(f), 256):
            c = f[s : s + 256]
            d2 = ff[None, :] - 2.0 * c @ self.features.T
            out[s : s + 256] = np.argmin(d2, axis=1)
        return self.q[out].copy()
