"""``machagrasp synth-scored`` and ``machagrasp train-score``: the scored-decode data set that trains the success
score, and its training (:mod:`machagrasp.selection`)."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import tyro

from .errors import DataError
from .predict import MachaGrasp
from .selection import ScoredConfig, synthesise_scored


def load_generator(path: str) -> MachaGrasp:
    """The grasp network of a checkpoint (what the scored synthesis's workers call)."""
    return MachaGrasp.from_checkpoint(path)


@dataclass(frozen=True)
class SynthScoredArgs:
    """Candidates from every generator at naive wrist proposals on training objects, decoded and hold-tested
    (strict); sharded and resumable."""

    out: Path
    """Data set folder (created; an existing one is resumed with the same options)."""
    config: tyro.conf.OmitArgPrefixes[ScoredConfig] = field(
        default_factory=lambda: ScoredConfig(checkpoint=Path("static_assets/checkpoints/kal.safetensors"))
    )
    workers: int = 2
    shard: str | None = None
    """``I/N``: only shards with index % N == I."""


def synth_scored_main(argv: list[str]) -> int:
    args = tyro.cli(SynthScoredArgs, args=argv, prog="machagrasp synth-scored")
    shard = None
    if args.shard is not None:
        try:
            i, n = (int(x) for x in args.shard.split("/"))
        except ValueError:
            raise DataError(f"bad --shard {args.shard!r}", fix="write I/N, e.g. 0/4") from None
        if not 0 <= i < n:
            raise DataError(f"bad --shard {args.shard!r}: need 0 <= I < N", fix="e.g. --shard 3/8")
        shard = (i, n)
    print(
        json.dumps(
            synthesise_scored(args.config, args.out, load_generator, workers=args.workers, shard=shard)
        )
    )
    return 0


def train_score_main(argv: list[str]) -> int:
    from .selection import ScoreTrainConfig, train_score

    cfg = tyro.cli(ScoreTrainConfig, args=argv, prog="machagrasp train-score")
    m = train_score(cfg, MachaGrasp.from_checkpoint(cfg.checkpoint))
    print(
        json.dumps(
            {
                k: m[k]
                for k in ("candidates", "val_objects", "best_epoch", "temperature", "val_auc", "val_ece")
            }
        )
    )
    print(f"wrote {cfg.out / 'scored.safetensors'} and {cfg.out / 'score.json'}")
    return 0
