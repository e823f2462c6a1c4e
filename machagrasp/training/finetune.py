"""Few-shot adaptation to a new hand: ``machagrasp finetune --checkpoint CKPT --hand HAND --data DIR --out RUN``.

As the paper (Sec. IV-E): start from the model trained on the base hands and fine-tune on about 100 objects
x 10 stable grasps of the new hand. The new hand's ground-truth eigengrasps come from its few-shot
articulations; the object encoder stays frozen; the morphology encoder and amplitude predictor adapt.

:class:`FinetuneArgs` inherits every option a training run shares (:class:`RunOptions`), with defaults for a
few-shot set; :func:`finetune_config` sets the rest of the :class:`TrainConfig` from the base checkpoint.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from ..checkpoint import read_meta
from .config import RunOptions, TrainConfig
from .train import train

SET_FROM_CHECKPOINT = (
    "canonical_signs",
    "hands",
    "hypotheses",
    "init_checkpoint",
    "local_points",
    "local_select",
    "n_points",
    "preset",
    "pretrained_objects",
)
"""The :class:`TrainConfig` options fine-tuning sets itself: the network (architecture, object encoder,
point count) is the base checkpoint's, and the hands are the new ``--hand``."""


@dataclass(frozen=True)
class FinetuneArgs(RunOptions):
    """Fine-tune a trained model on a new hand's few-shot grasps (every training option applies; the network,
    its point count and the hands come from ``--checkpoint`` and ``--hand``)."""

    epochs: int = 60
    batch_size: int = 64
    lr: float = 3e-4
    warmup_epochs: int = 3
    checkpoint: Path = field(kw_only=True)
    """The base model (e.g. static_assets/checkpoints/kal.safetensors)."""
    hand: str = field(kw_only=True)
    """The new hand's name as stored in the data set (e.g. robotiq3f)."""
    loss: Literal["kal", "mse"] | None = None
    """Default: the base checkpoint's loss."""
    name: str | None = None
    """Name stored in the checkpoint (default: the base model's name, "few-shot" and the hand)."""


def finetune_config(args: FinetuneArgs) -> TrainConfig:
    """The :class:`TrainConfig` of a fine-tuning run: every shared option as given, the others (see
    :data:`SET_FROM_CHECKPOINT`) from the base checkpoint's metadata and the new hand."""
    meta = read_meta(args.checkpoint)
    loss = args.loss or meta.get("loss", "kal")
    shared = {f.name: getattr(args, f.name) for f in dataclasses.fields(RunOptions)}
    return TrainConfig(
        **shared,
        loss=loss,
        hands=(args.hand,),
        init_checkpoint=args.checkpoint,
        name=args.name or f"{meta.get('name', loss.upper())} few-shot {args.hand}",
        n_points=int(meta.get("n_points", 1024)),
    )


def finetune(args: FinetuneArgs, progress: bool = True) -> dict[str, Any]:
    """Fine-tune the base checkpoint on the new hand's grasps; the run's summary (see :func:`train`)."""
    return train(finetune_config(args), progress=progress)
