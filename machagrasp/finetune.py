"""Few-shot adaptation to a new hand: ``machagrasp finetune --checkpoint CKPT --hand HAND --data DIR --out RUN``.

As the paper (Sec. IV-E): start from the model trained on the base hands and fine-tune on about 100 objects
x 10 stable grasps of the new hand. The new hand's ground-truth eigengrasps come from its few-shot
articulations; the object encoder stays frozen; the morphology encoder and amplitude predictor adapt.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import tyro

from .train import TrainConfig, train


@dataclass(frozen=True)
class FinetuneArgs:
    checkpoint: Path
    """The base model (e.g. static_assets/checkpoints/kal.safetensors)."""
    hand: str
    """The new hand's name as stored in the data set (e.g. robotiq3f)."""
    data: tuple[Path, ...]
    """Few-shot data set(s) holding the new hand's grasps."""
    out: Path
    loss: Literal["kal", "mse"] | None = None
    """Default: the base checkpoint's loss."""
    epochs: int = 60
    batch_size: int = 64
    lr: float = 3e-4
    warmup_epochs: int = 3
    freeze_morphology: bool = False
    name: str | None = None
    seed: int = 0
    threads: int | None = None
    resume: bool = False


def finetune_main(argv: list[str]) -> int:
    from .checkpoint import read_meta

    args = tyro.cli(FinetuneArgs, args=argv, prog="machagrasp finetune")
    meta = read_meta(args.checkpoint)
    loss = args.loss or meta.get("loss", "kal")
    cfg = TrainConfig(
        data=args.data,
        out=args.out,
        loss=loss,
        epochs=args.epochs,
        batch_size=args.batch_size,
        lr=args.lr,
        warmup_epochs=args.warmup_epochs,
        hands=(args.hand,),
        init_checkpoint=args.checkpoint,
        freeze_morphology=args.freeze_morphology,
        name=args.name or f"{meta.get('name', loss.upper())} few-shot {args.hand}",
        seed=args.seed,
        threads=args.threads,
        resume=args.resume,
        n_points=int(meta.get("n_points", 1024)),
    )
    train(cfg)
    return 0
