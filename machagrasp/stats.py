"""Binomial rates with 95 % Wilson score intervals (every success rate in the reports carries one)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["rate_entry", "wilson_interval"]


def wilson_interval(successes: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """95 % Wilson score interval of a binomial rate (``(0, 1)`` when ``n == 0``)."""
    if n <= 0:
        return 0.0, 1.0
    p = successes / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    lo = 0.0 if successes == 0 else max(0.0, centre - half)
    hi = 1.0 if successes == n else min(1.0, centre + half)
    return lo, hi


def rate_entry(ok: np.ndarray) -> dict[str, Any]:
    """Boolean outcomes -> ``{"n", "successes", "rate", "ci95"}`` (rate ``None`` when there are none)."""
    n, k = len(ok), int(np.sum(ok))
    lo, hi = wilson_interval(k, n)
    return {"n": n, "successes": k, "rate": k / n if n else None, "ci95": [round(lo, 4), round(hi, 4)]}
