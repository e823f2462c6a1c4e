"""Ground-truth eigengrasps E* of a hand: whitened PCA bases of its training articulations.

The decoder is ``q = sum_k a_k e_k`` with **no mean pose** (as the authors' configuration), so the bases
come from the *uncentred* second moment ``C = Q^T Q / N`` (D, D): its top eigenvector points along the
mean grasp, the others along the main variations about it. Each basis is scaled by the square root of its
eigenvalue (whitening), so the amplitudes ``a_k = v_k . q / sqrt(lambda_k)`` have unit second moment and
all K heads regress numbers of the same size. Signs are fixed so that the network can learn them from the
morphology: e_0 points along the mean grasp; for k > 0 the entry of largest magnitude is positive.
Components k >= D (hands with fewer than K DoF) are zero.
"""

from __future__ import annotations

import numpy as np

from ..errors import DataError


def eigengrasps(q: np.ndarray, k: int = 9) -> tuple[np.ndarray, np.ndarray]:
    """(N, D) articulations -> (E* (k, D), explained (k,) share of the second moment per component)."""
    q = np.asarray(q, dtype=np.float64)
    if q.ndim != 2 or len(q) < 2:
        raise DataError(
            f"need at least two articulations (N, D) to compute eigengrasps, got {q.shape}",
            fix="synthesise more grasps for this hand",
        )
    n, d = q.shape
    C = q.T @ q / n
    evals, evecs = np.linalg.eigh(C)
    order = np.argsort(evals)[::-1]
    evals, evecs = np.maximum(evals[order], 0.0), evecs[:, order]
    E = np.zeros((k, d))
    explained = np.zeros(k)
    mean = q.mean(axis=0)
    total = float(evals.sum()) or 1.0
    for i in range(min(k, d)):
        v = evecs[:, i]
        if i == 0:
            v = v if v @ mean >= 0 else -v
        else:
            v = v if v[np.argmax(np.abs(v))] >= 0 else -v
        E[i] = np.sqrt(evals[i]) * v
        explained[i] = evals[i] / total
    return E, explained


def project(q: np.ndarray, E: np.ndarray) -> np.ndarray:
    """Least-squares amplitudes (N, k) of articulations (N, D) in the (non-zero) bases E (k, D)."""
    valid = np.linalg.norm(E, axis=1) > 0
    a = np.zeros((len(q), len(E)))
    a[:, valid] = np.linalg.lstsq(E[valid].T, np.asarray(q).T, rcond=None)[0].T
    return a
