"""The run folder: its options (``config.json``), log, inference checkpoints, resume state (``state.pt``)
and summary, each written atomically except the appended log."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch

from .._io import atomic_write, atomic_write_json
from ..checkpoint import save_checkpoint, torch_load_safe
from ..data import GraspSet
from ..errors import ConfigError
from ..model import MachaGraspNet
from ..procs import peak_rss_mb
from .config import TrainConfig
from .data import HandTable
from .distributed import barrier
from .loop import Trainer
from .run_log import start_log


@dataclass(frozen=True)
class RunFolder:
    """The files of one run under ``out``."""

    out: Path

    @property
    def log(self) -> Path:
        return self.out / "log.csv"

    @property
    def state(self) -> Path:
        return self.out / "state.pt"

    @property
    def summary(self) -> Path:
        return self.out / "summary.json"

    def prepare(self, resume: bool, rank: int, world: int) -> None:
        """Create the folder (rank 0); a folder that holds a run already needs ``resume``."""
        if rank == 0:
            self.out.mkdir(parents=True, exist_ok=True)
        barrier(world)
        if self.state.exists() and not resume:
            raise ConfigError(
                "the run folder already holds a run",
                source=self.out,
                fix="pass --resume to continue it, or choose a new --out",
            )

    def start(self, cfg: TrainConfig, start_epoch: int) -> None:
        """A new log (and ``config.json``) unless the run resumes after an epoch with its log in place."""
        if start_epoch == 0 or not self.log.exists():
            start_log(self.log)
            atomic_write_json(self.out / "config.json", cfg)

    def save_checkpoints(self, net: MachaGraspNet, meta: dict[str, Any], improved: bool) -> None:
        """``last.safetensors`` always, ``best.safetensors`` when the validation loss ``improved``."""
        save_checkpoint(self.out / "last.safetensors", net, meta)
        if improved:
            save_checkpoint(self.out / "best.safetensors", net, meta)

    def save_state(self, trainer: Trainer, epoch: int, best: float) -> None:
        """What resuming after ``epoch`` (counted from 1) needs: weights, optimizer, schedule, RNG."""
        state = {
            "net": trainer.step.net.state_dict(),
            "opt": trainer.opt.state_dict(),
            "sched": trainer.sched.state_dict(),
            "epoch": epoch,
            "best": best,
            "gen": trainer.batches.gen.get_state(),
        }
        atomic_write(self.state, lambda f: torch.save(state, f))

    def load_state(self, trainer: Trainer) -> tuple[int, float]:
        """Restore the saved state into ``trainer``; (epochs done, best validation loss)."""
        st = torch_load_safe(self.state)
        trainer.step.net.load_state_dict(st["net"])
        trainer.opt.load_state_dict(st["opt"])
        trainer.sched.load_state_dict(st["sched"])
        trainer.batches.gen.set_state(st["gen"])
        return int(st["epoch"]), float(st["best"])

    def read_summary(self, epochs: int) -> dict[str, Any] | None:
        """The summary written when the run reached ``epochs``, or None (absent, unreadable, or another)."""
        try:
            summary = json.loads(self.summary.read_text())
        except (OSError, ValueError):
            return None
        if not isinstance(summary, dict) or summary.get("epochs") != epochs:
            return None
        return summary

    def write_summary(self, summary: dict[str, Any]) -> None:
        atomic_write_json(self.summary, summary)


def run_meta(
    cfg: TrainConfig, grasps: GraspSet, hands: HandTable, n_train: int, n_val: int, meta_init: dict[str, Any]
) -> dict[str, Any]:
    """The checkpoint metadata of a run (``epoch`` and ``val`` are added per checkpoint)."""
    names = [h["name"] for h in grasps.hands]
    return {
        "name": cfg.name or cfg.loss.upper(),
        "loss": cfg.loss,
        "preset": cfg.preset,
        "n_points": cfg.n_points,
        "hands": names,
        "hand_hashes": [h["urdf_hash"] for h in grasps.hands],
        "data": [str(d) for d in cfg.data],
        "train_grasps": n_train,
        "val_grasps": n_val,
        "eigengrasp_explained": dict(zip(names, hands.explained)),
        "decode_margin": float(meta_init.get("decode_margin", 0.0)),
        "init_checkpoint": str(cfg.init_checkpoint) if cfg.init_checkpoint else None,
    }


def make_summary(
    epochs: int, best: float, val: dict[str, float], n_train: int, n_val: int, seconds: float, world: int
) -> dict[str, Any]:
    """What ``summary.json`` holds after ``epochs`` epochs."""
    return {
        "epochs": epochs,
        "best_val_loss": best,
        "val": val,
        "train_grasps": n_train,
        "val_grasps": n_val,
        "seconds": round(seconds, 1),
        "peak_rss_mb": peak_rss_mb(),
        "world_size": world,
    }
