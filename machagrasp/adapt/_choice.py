"""Keep or discard the fine-tuned checkpoint: ``machagrasp adapt`` keeps it only where it holds more grasps.

The choice is made on its own held-out objects (``--choice-objects``), disjoint from the few-shot objects and
from the objects of the reported before/after (``--eval-objects``), so that the reported figures are not
biased by the choice that they judge. On every choice pose both checkpoints are hold-tested (paired): the
fine-tuned one is kept when it holds more of these poses than the base beyond chance, i.e. when of the poses
where the two differ it gains so many more than it loses that an exact one-sided sign test gives p <
:data:`ALPHA`. Otherwise the base is kept, which needs no change: a fine-tuning whose gain is within the noise
of a few hundred poses would as likely lose on the next objects.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

BASE = "base"
FINETUNED = "finetuned"
ALPHA = 0.05
"""The sign test's level below which the fine-tuned checkpoint's gain counts as real."""


@dataclass(frozen=True)
class Choice:
    """The keep-or-discard decision and the paired counts it rests on."""

    kept: str
    """:data:`FINETUNED` or :data:`BASE`."""
    objects: int
    poses: int
    base: int
    """Choice poses the base checkpoint holds."""
    finetuned: int
    """… and the fine-tuned one."""
    gained: int
    """Poses only the fine-tuned checkpoint holds."""
    lost: int
    """Poses only the base holds."""
    p_value: float
    """One-sided exact sign test on the poses where they differ: the chance of at least ``gained`` of
    ``gained + lost`` if fine-tuning changed nothing."""

    @property
    def reason(self) -> str:
        """Why, in one sentence."""
        counts = (
            f"on {self.poses} wrist poses of {self.objects} choice objects the fine-tuned checkpoint holds "
            f"{self.finetuned} and the base {self.base} ({self.gained} gained, {self.lost} lost)"
        )
        if self.kept == FINETUNED:
            return f"kept the fine-tuned checkpoint: {counts}, p = {self.p_value:.2g}"
        if self.finetuned > self.base:
            verdict = f"holds more, but within chance (p = {self.p_value:.2g} >= {ALPHA})"
        else:
            verdict = "holds no more" if self.finetuned == self.base else "holds fewer"
        return f"kept the base checkpoint, the fine-tuned one {verdict}: {counts}"

    def record(self) -> dict[str, Any]:
        return {**asdict(self), "reason": self.reason}


def sign_test(gained: int, lost: int) -> float:
    """P(X >= gained) for X ~ Binomial(gained + lost, 1/2); 1.0 when they never differ."""
    n = gained + lost
    if n == 0:
        return 1.0
    return float(sum(math.comb(n, k) for k in range(gained, n + 1)) / 2.0**n)


def choose(base_ok: np.ndarray, finetuned_ok: np.ndarray, objects: int) -> Choice:
    """The decision from the paired verdicts (one per choice pose, the same poses in the same order)."""
    base_ok, finetuned_ok = np.asarray(base_ok, bool), np.asarray(finetuned_ok, bool)
    if base_ok.shape != finetuned_ok.shape:
        raise ValueError(f"paired verdicts of unequal length: {base_ok.shape} and {finetuned_ok.shape}")
    gained = int((finetuned_ok & ~base_ok).sum())
    lost = int((base_ok & ~finetuned_ok).sum())
    p = sign_test(gained, lost)
    return Choice(
        kept=FINETUNED if gained > lost and p < ALPHA else BASE,
        objects=objects,
        poses=len(base_ok),
        base=int(base_ok.sum()),
        finetuned=int(finetuned_ok.sum()),
        gained=gained,
        lost=lost,
        p_value=p,
    )
