"""The processes that run an evaluation's units: with ``--workers`` above one, each spawned process loads the
checkpoints once (:func:`init_worker`) and then evaluates units (:func:`run_unit`) as they come.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from ..errors import MachaGraspError
from ..procs import map_unordered
from ._job import Job, Unit, Worker
from ._unit import evaluate_unit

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
    assert _WORKER is not None, "worker not initialised"
    try:
        return evaluate_unit(_WORKER, unit)
    except MachaGraspError as e:
        return {"hand": unit.hand, "object": unit.object_id, "error": str(e), "records": [], "sweep": []}


def iter_units(job: Job, units: list[Unit], workers: int) -> Iterator[dict[str, Any]]:
    """Each unit's results, in completion order (each names its hand and object)."""
    return map_unordered(run_unit, units, workers, initializer=init_worker, initargs=(job,))
