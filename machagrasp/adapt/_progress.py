"""``machagrasp adapt --progress-file FILE``: the run's progress as one small JSON object that every stage
rewrites (atomically) as it advances, for a program that watches the run (the viewer's "Adapt to this hand").

The object::

    {"version": 3, "state": "running" | "done", "stage": "finetune", "index": 1, "stages": 5,
     "done": 12, "total": 40, "unit": "epoch", "fraction": 0.525, "checkpoint": null, "time": 1718000000.0}

``index`` is the stage's place in :data:`~machagrasp.adapt.STAGES` (0-based), ``done`` / ``total`` its own
steps (shards, epochs, a calibration counted as one step, held-out objects) and ``fraction`` the run's
share done, each stage weighed by its typical share of a run's time (:data:`STAGE_WEIGHTS`): the finished
stages' weights plus ``done / total`` of the current one's. ``state`` becomes ``done`` (with
``checkpoint``, the adapted checkpoint's path) when every stage has finished; a process that exits while it
still says ``running`` failed or was stopped (its exit code and stderr tell which).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from .._io import atomic_write_json
from ._args import STAGES

PROGRESS_VERSION = 3
"""The progress object's version (the CHANGELOG says what each one changed)."""

STAGE_WEIGHTS: dict[str, float] = {
    "synthesis": 0.40,
    "finetune": 0.22,
    "calibration": 0.06,
    "choice": 0.14,
    "evaluation": 0.18,
}
"""Each stage's share of a run's wall time on 2 cores (Quick and default sizes alike), so that a fraction
read as "share of the time" gives a fair ETA."""


def progress_record(stage: str, done: int, total: int, unit: str) -> dict[str, Any]:
    """The progress object of ``stage`` with ``done`` of its ``total`` steps finished."""
    index = STAGES.index(stage)
    total = max(int(total), 1)
    done = min(max(int(done), 0), total)
    return {
        "version": PROGRESS_VERSION,
        "state": "running",
        "stage": stage,
        "index": index,
        "stages": len(STAGES),
        "done": done,
        "total": total,
        "unit": unit,
        "fraction": round(
            sum(STAGE_WEIGHTS[st] for st in STAGES[:index]) + STAGE_WEIGHTS[stage] * done / total, 4
        ),
        "checkpoint": None,
        "time": round(time.time(), 3),
    }


def report_progress(path: Path | None, stage: str, done: int, total: int, unit: str) -> None:
    """Write the progress of ``stage`` to ``path`` (nothing without a path)."""
    if path is not None:
        atomic_write_json(path, progress_record(stage, done, total, unit), indent=None)


def report_done(path: Path | None, checkpoint: Path) -> None:
    """Every stage finished: ``state`` ``done`` with the adapted checkpoint (nothing without a path)."""
    if path is None:
        return
    record = progress_record(STAGES[-1], 1, 1, "object")
    record.update(state="done", fraction=1.0, checkpoint=str(checkpoint))
    atomic_write_json(path, record, indent=None)
