"""The work units, one per (hand, object), and the processes that run them.

Everything here pickles: with ``--workers`` above one, each spawned process loads the checkpoints once
(:func:`init_worker`) and then evaluates units (:func:`run_unit`) as they come.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import MachaGraspError
from ..procs import map_unordered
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


_WORKER: Worker | None = None


def init_worker(job: Job) -> None:
    """Pool initialiser: torch threads, and every checkpoint loaded once per process."""
    global _WORKER
    import torch

    from ..predict import MachaGrasp

    torch.set_num_threads(max(1, job.threads))
    w = Worker(job)
    for name, path in job.checkpoints:
        w.models[name] = MachaGrasp.from_checkpoint(path, name)
    _WORKER = w


def run_unit(unit: Unit) -> dict[str, Any]:
    """Evaluate one unit in this (initialised) process; a unit that cannot run reports its error."""
    from ._unit import evaluate_unit

    assert _WORKER is not None, "worker not initialised"
    try:
        return evaluate_unit(_WORKER, unit)
    except MachaGraspError as e:
        return {"hand": unit.hand, "object": unit.object_id, "error": str(e), "records": [], "sweep": []}


def iter_units(job: Job, units: list[Unit], workers: int) -> Iterator[dict[str, Any]]:
    """Each unit's results, in completion order (each names its hand and object)."""
    return map_unordered(run_unit, units, workers, initializer=init_worker, initargs=(job,))
