"""Ranking and calibration metrics of a success score: AUC, expected calibration error, reliability bins."""

from __future__ import annotations

import numpy as np


def auc(score: np.ndarray, label: np.ndarray) -> float | None:
    """Area under the ROC curve of ``score`` (N,) for boolean ``label`` (N,): the probability that a random
    success scores above a random failure (ties count half). None without both classes."""
    s = np.asarray(score, dtype=np.float64)
    y = np.asarray(label, dtype=bool)
    n_pos, n_neg = int(y.sum()), int((~y).sum())
    if n_pos == 0 or n_neg == 0:
        return None
    order = np.argsort(s, kind="mergesort")
    ranks = np.empty(len(s))
    sorted_s = s[order]
    # average ranks over ties
    i = 0
    while i < len(s):
        j = i
        while j + 1 < len(s) and sorted_s[j + 1] == sorted_s[i]:
            j += 1
        ranks[order[i : j + 1]] = (i + j) / 2 + 1
        i = j + 1
    return float((ranks[y].sum() - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))


def reliability(p: np.ndarray, label: np.ndarray, bins: int = 10) -> list[dict[str, float]]:
    """Per equal-width probability bin with candidates: its count, mean predicted probability and observed
    success rate."""
    p = np.asarray(p, dtype=np.float64)
    y = np.asarray(label, dtype=bool)
    idx = np.minimum((p * bins).astype(int), bins - 1)
    out = []
    for b in range(bins):
        sel = idx == b
        if sel.any():
            out.append(
                {
                    "bin": b,
                    "n": int(sel.sum()),
                    "predicted": float(p[sel].mean()),
                    "observed": float(y[sel].mean()),
                }
            )
    return out


def expected_calibration_error(p: np.ndarray, label: np.ndarray, bins: int = 10) -> float:
    """ECE: the count-weighted mean over probability bins of |mean predicted − observed rate|."""
    rows = reliability(p, label, bins)
    n = sum(r["n"] for r in rows)
    return float(sum(r["n"] * abs(r["predicted"] - r["observed"]) for r in rows) / max(n, 1))
