"""What an evaluation's workers share: the job, the work units (one per (hand, object)) and a process's
state. Everything here pickles."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ._baselines import HandBaselines


@dataclass(frozen=True)
class Job:
    """What every worker needs."""

    checkpoints: tuple[tuple[str, str], ...]
    """(method name, checkpoint path)."""
    hands: dict[str, str]
    """hand label -> URDF path."""
    baselines: dict[str, HandBaselines]
    """hand label -> its training baselines (absent: PCA mean and NN are not run for the hand)."""
    methods: tuple[str, ...]
    """Enabled baselines."""
    protocols: tuple[str, ...]
    proposals_per_object: int
    seed: int
    margins: tuple[float, ...]
    threads: int
    decode_budget: float = 1.0
    """The closing budget (``max_close``) of the baselines' decode."""


@dataclass(frozen=True)
class Unit:
    """One (hand, object) pair: the stored grasps to reproduce on it, and whether to propose on it."""

    hand: str
    object_id: str
    T: np.ndarray
    """(n, 4, 4) stored wrist poses to reproduce (n may be 0)."""
    q: np.ndarray
    """(n, D) stored articulations."""
    proposals: bool
    """Run the proposal metric on this object."""


@dataclass
class Worker:
    """A process's state: the job, its loaded models, and the hands loaded so far."""

    job: Job
    models: dict[str, Any] = field(default_factory=dict)
    hands: dict[str, Any] = field(default_factory=dict)

    def hand(self, label: str) -> Any:
        """The hand ``label``, loaded on first use."""
        from ..hand import load_hand

        if label not in self.hands:
            self.hands[label] = load_hand(self.job.hands[label])
        return self.hands[label]
