"""``machagrasp synth-scored``: the scored-decode data set that trains the success score."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import tyro

from ..errors import DataError
from ._scored import ScoredConfig, synthesise_scored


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
    print(json.dumps(synthesise_scored(args.config, args.out, workers=args.workers, shard=shard)))
    return 0
