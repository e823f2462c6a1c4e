"""The run folder of ``machagrasp adapt``: where each stage's output lies, the run record (``adapt.json``:
the options each stage ran with and its times), and the timing of a stage (wall and CPU, children
included)."""

from __future__ import annotations

import json
import os
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .._io import atomic_write_json
from ..errors import AdaptFolderError
from ._args import STAGES


@dataclass
class AdaptFolder:
    """The files of one adapt run under ``out``."""

    out: Path
    record: dict[str, Any] = field(default_factory=dict)
    """What ``adapt.json`` holds: ``options`` (stage -> options) and ``stages`` (stage -> times, counts)."""

    @property
    def data(self) -> Path:
        """The few-shot data set (``machagrasp synth`` layout)."""
        return self.out / "data"

    @property
    def run(self) -> Path:
        """The fine-tuning run folder (``machagrasp finetune`` layout)."""
        return self.out / "finetune"

    @property
    def finetuned(self) -> Path:
        """The fine-tuned, calibrated checkpoint: the candidate that the choice stage weighs against the base."""
        return self.out / "finetuned.safetensors"

    @property
    def checkpoint(self) -> Path:
        """The run's result: the checkpoint the choice kept (the fine-tuned one or the base), with the choice
        in its metadata (``adapt_choice``)."""
        return self.out / "adapted.safetensors"

    @property
    def calibration(self) -> Path:
        return self.out / "calibration.json"

    @property
    def choice(self) -> Path:
        """The choice stage's verdicts per object and its decision."""
        return self.out / "choice.json"

    @property
    def evaluation(self) -> Path:
        return self.out / "evaluation.json"

    @property
    def record_path(self) -> Path:
        return self.out / "adapt.json"

    def open(self, options: dict[str, dict[str, Any]]) -> None:
        """Create the folder, or check that the stages it holds ran with ``options``; then record them."""
        self.out.mkdir(parents=True, exist_ok=True)
        if self.record_path.is_file():
            try:
                self.record = json.loads(self.record_path.read_text())
            except ValueError:
                raise AdaptFolderError(
                    "adapt.json is not readable JSON",
                    source=self.record_path,
                    fix="delete it or use a new --out",
                ) from None
        before = self.record.get("options", {})
        for stage in STAGES:
            if stage in before and before[stage] != options[stage]:
                changed = sorted(k for k in options[stage] if before[stage].get(k) != options[stage][k])
                raise AdaptFolderError(
                    f"the folder holds a run whose {stage} used other options ({', '.join(changed)})",
                    source=self.out,
                    fix="rerun with the same options, or use a new --out",
                )
        self.record = {"options": options, "stages": self.record.get("stages", {})}
        self.save()

    def save(self) -> None:
        atomic_write_json(self.record_path, self.record)

    def finish(self, stage: str, entry: dict[str, Any]) -> None:
        """Record a finished stage's times and counts."""
        self.record["stages"][stage] = entry
        self.save()


def cpu_seconds() -> float:
    """CPU seconds of this process and of its finished children (worker pools) so far."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


@contextmanager
def timed() -> Iterator[dict[str, float]]:
    """Measure the ``with`` block: the yielded dict gets ``wall_s`` and ``cpu_s`` when it ends."""
    t_wall, t_cpu = time.perf_counter(), cpu_seconds()
    times: dict[str, float] = {}
    try:
        yield times
    finally:
        times["wall_s"] = round(time.perf_counter() - t_wall, 1)
        times["cpu_s"] = round(cpu_seconds() - t_cpu, 1)
