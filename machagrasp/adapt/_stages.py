"""The first three stages of ``machagrasp adapt``: few-shot synthesis, fine-tuning and decode calibration.

Each reuses the command that does the job alone (``synth``, ``finetune``, ``calibrate``) through its
functions, shows a progress bar with an ETA, and leaves its output in the run folder.
"""

from __future__ import annotations

import csv
import threading
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .._io import atomic_write_json
from ..errors import TooFewGraspsError
from ._args import AdaptArgs
from ._folder import AdaptFolder
from ._progress import report_progress

if TYPE_CHECKING:
    from ..data import SynthConfig


# ---------------------------------------------------------------------------------------------------
# Synthesis
# ---------------------------------------------------------------------------------------------------
def synth_config(args: AdaptArgs, hand_spec: str, n_points: int) -> SynthConfig:
    """The few-shot synthesis of ``args``: one hand, the strict label, up to ``grasps_per_object`` stable
    grasps per object from the closing oracle (``preshapes`` pre-shapes per proposal)."""
    from ..data import SynthConfig

    return SynthConfig(
        hands=(hand_spec,),
        objects=args.objects,
        families=args.families,
        proposals_per_object=args.proposals_per_object,
        max_stable_per_object=args.grasps_per_object,
        objects_per_shard=args.objects_per_shard,
        n_points=n_points,
        seed=args.seed,
        preshapes=args.preshapes,
        tilt_deg=args.tilt_deg,
    )


def synthesis_pending(folder: AdaptFolder, cfg: SynthConfig) -> list[int]:
    """Create or check the data set's manifest; the shards still to synthesise."""
    from ..data import pending_shards, prepare

    manifest = prepare(cfg, folder.data)
    return pending_shards(folder.data, manifest, None)


def run_synthesis(args: AdaptArgs, folder: AdaptFolder, cfg: SynthConfig, desc: str) -> None:
    """Synthesise the pending shards (``workers`` processes, or the Ray cluster at ``--ray``), one progress
    step per shard (on the bar and in
    ``--progress-file``), with the counts stored in the manifest as ``machagrasp synth`` does."""
    from ..data import pending_shards, prepare, run_shards

    manifest = prepare(cfg, folder.data)
    todo = pending_shards(folder.data, manifest, None)
    run_shards(
        folder.data,
        manifest,
        todo,
        workers=args.workers,
        progress=args.progress,
        desc=desc,
        ray=args.ray,
        on_shard=lambda done, total: report_progress(args.progress_file, "synthesis", done, total, "shard"),
    )


def synthesis_counts(folder: AdaptFolder) -> dict[str, Any]:
    """Stable grasps, attempts and objects of the finished synthesis."""
    from ..data import summarise

    s = summarise(folder.data)
    return {k: s[k] for k in ("objects", "stable", "attempts", "cpu_seconds", "stable_per_cpu_hour")}


def check_yield(
    counts: dict[str, Any], args: AdaptArgs, hand_name: str, hand_spec: str, object_id: str
) -> None:
    """Too few stable grasps to fine-tune on: a typed error naming the likely cause (with no wrist proposal
    at all, the proposals' own diagnosis on the first object)."""
    if counts["stable"] >= args.min_grasps:
        return
    if counts["attempts"] == 0:
        _diagnose_proposals(hand_spec, object_id)
    raise TooFewGraspsError(
        f"the closing oracle found {counts['stable']} stable grasps of {hand_name} in {counts['attempts']} "
        f"attempts on {counts['objects']} objects (need --min-grasps {args.min_grasps}); the hand analysis "
        "(palm, approach axis or closing directions) is probably off for this hand",
        fix=f"check `machagrasp hand inspect {args.hand}` and fix it in a .hand.toml, or raise "
        "--proposals-per-object / --objects",
    )


def _diagnose_proposals(hand_spec: str, object_id: str) -> None:
    """Raise the :class:`~machagrasp.errors.NoProposalError` that names why no collision-free wrist proposal
    of the hand is found on the object (returns if proposals are found after all)."""
    import numpy as np

    from ..data import cached_object
    from ..hand import load_hand
    from ..sim import HoldTester, propose_at_least

    obj = cached_object(object_id)
    pts, nrm = obj.sample_surface(2048, seed=0)
    propose_at_least(HoldTester(load_hand(hand_spec), obj).scene, pts, nrm, 8, np.random.default_rng(0))


# ---------------------------------------------------------------------------------------------------
# Fine-tuning
# ---------------------------------------------------------------------------------------------------
def finetune_args(args: AdaptArgs, folder: AdaptFolder, base: Path, hand_name: str):  # -> FinetuneArgs
    """The fine-tuning of ``args`` on the few-shot data, always resumable (``resume``)."""
    from ..training.finetune import FinetuneArgs

    return FinetuneArgs(
        data=(folder.data,),
        out=folder.run,
        epochs=args.epochs,
        batch_size=args.batch_size,
        lr=args.lr,
        n_rotations=args.n_rotations,
        seed=args.seed,
        threads=args.threads,
        resume=True,
        checkpoint=base,
        hand=hand_name,
    )


def finetune_done(folder: AdaptFolder, epochs: int) -> bool:
    """The run reached ``epochs`` and wrote its best checkpoint."""
    from ..training.run_state import RunFolder

    return (folder.run / "best.safetensors").is_file() and RunFolder(folder.run).read_summary(
        epochs
    ) is not None


def run_finetune(
    ft_args: Any, desc: str, progress: bool, on_epoch: Callable[[int], None] | None = None
) -> dict[str, Any]:
    """Fine-tune (resuming a half-done run) with one progress step per epoch (``on_epoch(epochs done)`` too);
    the run's summary."""
    from ..training.finetune import finetune

    with EpochBar(ft_args.out / "log.csv", ft_args.epochs, desc, progress, on_epoch=on_epoch):
        return finetune(ft_args, progress=False)


class EpochBar:
    """A progress bar over a training run's epochs, fed from its ``log.csv`` (one row per finished epoch)
    by a polling thread while the run trains in this one; ``on_epoch(epochs done)`` is called at the start and
    whenever that count grows."""

    def __init__(
        self,
        log: Path,
        epochs: int,
        desc: str,
        enabled: bool,
        every_s: float = 0.5,
        on_epoch: Callable[[int], None] | None = None,
    ) -> None:
        self.log, self.epochs, self.desc, self.enabled, self.every_s = log, epochs, desc, enabled, every_s
        self.on_epoch = on_epoch
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._poll, daemon=True)

    def __enter__(self) -> EpochBar:
        from tqdm import tqdm

        self.done = min(len(self._rows()), self.epochs)
        """Epochs counted so far (a disabled bar counts nothing itself)."""
        self.bar = tqdm(
            total=self.epochs, initial=self.done, desc=self.desc, unit="epoch", disable=not self.enabled
        )
        if self.on_epoch is not None:
            self.on_epoch(self.done)
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()
        self._update()
        self.bar.close()

    def _rows(self) -> list[dict[str, str]]:
        """The log's complete rows (a row being appended right now is left for the next poll)."""
        try:
            with self.log.open(newline="") as f:
                rows = list(csv.DictReader(f))
        except (OSError, csv.Error):
            return []
        return [r for r in rows if r.get("rss_mb") and r.get("val_mae")]

    def _poll(self) -> None:
        while not self._stop.wait(self.every_s):
            self._update()

    def _update(self) -> None:
        rows = self._rows()
        done = min(len(rows), self.epochs)
        if done > self.done:
            self.bar.set_postfix(val_mae=f"{rows[-1]['val_mae']} rad", refresh=False)
            self.bar.update(done - self.done)
            self.done = done
            if self.on_epoch is not None:
                self.on_epoch(done)


# ---------------------------------------------------------------------------------------------------
# Calibration
# ---------------------------------------------------------------------------------------------------
def calibrate_args(args: AdaptArgs, folder: AdaptFolder, hand_name: str):  # -> CalibrateArgs
    """The decode calibration of ``args``: every mode on the few-shot data's validation objects."""
    from ..calibrate import CalibrateArgs

    return CalibrateArgs(
        checkpoint=folder.run / "best.safetensors",
        data=(folder.data,),
        margins=args.margins,
        refine_bands=args.refine_bands,
        split="val",
        max_grasps_per_hand=args.calibration_grasps,
        hands=(hand_name,),
        write=False,
        threads=1,
    )


def run_calibration(cal_args: Any, folder: AdaptFolder, progress: bool) -> dict[str, Any]:
    """Sweep the decode modes on the fine-tuned checkpoint, then write it, calibrated, as the candidate
    (``finetuned.safetensors``, atomically, after ``calibration.json``); the sweep's result."""
    from ..calibrate import calibrated_meta, sweep
    from ..checkpoint import load_checkpoint, save_checkpoint

    res = sweep(cal_args, progress=progress)
    net, meta = load_checkpoint(cal_args.checkpoint)
    atomic_write_json(folder.calibration, res)
    save_checkpoint(folder.finetuned, net, calibrated_meta(meta, res))
    return res
