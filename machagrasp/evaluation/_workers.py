"""The processes that run an evaluation's units: with ``--workers`` above one, each spawned process loads the
checkpoints once (:func:`init_worker`) and then evaluates units (:func:`run_unit`) as they come.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

from ..errors import MachaGraspError
from ..paths import PackedFiles, local_file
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
        w.models[name] = MachaGrasp.from_checkpoint(local_file(path), name)
    _WORKER = w


def run_unit(unit: Unit) -> dict[str, Any]:
    """Evaluate one unit in this (initialised) process; a unit that cannot run reports its error."""
    assert _WORKER is not None, "worker not initialised"
    try:
        return evaluate_unit(_WORKER, unit)
    except MachaGraspError as e:
        return {"hand": unit.hand, "object": unit.object_id, "error": str(e), "records": [], "sweep": []}


def pack_job(job: Job, units: list[Unit]) -> PackedFiles:
    """The files cluster workers need for the job: its checkpoints, its hands' URDFs and meshes, and the
    units' object meshes (the job names them by paths on this machine)."""
    from ..hand import pack_hands
    from ..objects import pack_objects

    checkpoints = PackedFiles.of({path: Path(path) for _, path in job.checkpoints})
    return checkpoints.merged(pack_hands(job.hands.values()), pack_objects(u.object_id for u in units))


def iter_units(
    job: Job, units: list[Unit], workers: int, *, ray: str | None = None
) -> Iterator[dict[str, Any]]:
    """Each unit's results, in completion order (each names its hand and object); on the Ray cluster at
    ``ray`` when given."""
    files = pack_job(job, units) if ray is not None else None
    return map_unordered(
        run_unit, units, workers, initializer=init_worker, initargs=(job,), ray=ray, files=files
    )
