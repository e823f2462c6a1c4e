"""``machagrasp synth`` and ``machagrasp stats``."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated

import tyro

from ..errors import DataError
from ._schema import read_manifest
from ._synth import SynthConfig, pending_shards, prepare, run_shards, summarise


@dataclass(frozen=True)
class SynthArgs:
    """``machagrasp synth``: synthesise grasps with the closing oracle into a sharded, resumable data set."""

    out: Path
    """Data set folder (created; an existing one is resumed with the same options)."""
    data: tyro.conf.OmitArgPrefixes[SynthConfig] = field(default_factory=SynthConfig)
    """What the data set is made of (stored in its manifest)."""
    workers: int = 2
    shard: str | None = None
    """``I/N``: only shards with index % N == I (spread one synthesis over N machines or array jobs)."""
    ray: str | None = None
    """``auto`` or a Ray cluster's ADDRESS (host:6379): run the shards on that cluster (``--workers`` is then
    unused); this process writes them. Default: local processes."""


def _parse_shard(text: str | None) -> tuple[int, int] | None:
    if text is None:
        return None
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError:
        raise DataError(f"bad --shard {text!r}", fix="write I/N, e.g. 0/4") from None
    if not 0 <= i < n:
        raise DataError(f"bad --shard {text!r}: need 0 <= I < N", fix="e.g. --shard 3/8")
    return i, n


def synth_main(argv: list[str]) -> int:
    args = tyro.cli(SynthArgs, args=argv, prog="machagrasp synth")
    if args.ray is not None:
        from ..cluster import connect

        connect(args.ray)  # an unreachable cluster fails here, before the data set's folder is made
    manifest = prepare(args.data, args.out)
    todo = pending_shards(args.out, manifest, _parse_shard(args.shard))
    n_hands = len(manifest["hands"])
    done_before = manifest["n_shards"] - len(pending_shards(args.out, manifest, None))
    print(
        f"synth: {len(manifest['object_ids'])} objects x {n_hands} hands in {manifest['n_shards']} shards "
        f"({done_before} done, {len(todo)} to run here) -> {args.out}"
    )
    summary = run_shards(args.out, manifest, todo, workers=args.workers, ray=args.ray)
    keys = ("shards_done", "shards_total", "stable", "attempts", "stable_per_cpu_hour")
    print(json.dumps({k: summary[k] for k in keys}))
    return 0


@dataclass(frozen=True)
class StatsArgs:
    data: tyro.conf.Positional[Path]
    json: Annotated[bool, tyro.conf.arg(name="json")] = False


def stats_main(argv: list[str]) -> int:
    args = tyro.cli(StatsArgs, args=argv, prog="machagrasp stats")
    s = summarise(args.data)
    if args.json:
        print(json.dumps(s))
        return 0
    print(
        f"{args.data}: {s['shards_done']}/{s['shards_total']} shards, {s['objects']} objects, "
        f"{s['stable']} stable of {s['attempts']} attempts ({s['stable'] / max(s['attempts'], 1):.1%})"
    )
    print(
        f"  cpu time {s['cpu_seconds'] / 3600:.2f} core-hours, {s['stable_per_cpu_hour']} stable per core-hour"
    )
    checks = ", ".join(read_manifest(args.data)["config"].get("anchor_checks", ()))
    for hand, c in s["per_hand"].items():
        print(
            f"  {hand:<14} {c['stable']:>7} stable / {c['attempts']:>7}  yield {c['stable'] / max(c['attempts'], 1):.1%}"
            f"  objects with one {c['objects_with_stable']} / {s['objects']}"
        )
        if "anchor_checks" in c:
            a = c["anchor_checks"]
            print(f"      also pass {checks}: {a['passed']} / {a['checked']}")
        for fam, fc in sorted(s["per_family"].get(hand, {}).items()):
            print(
                f"      {fam:<14} {fc['stable']:>6} / {fc['attempts']:>6}  {fc['stable'] / max(fc['attempts'], 1):.0%}"
            )
    print(
        "  reasons: " + ", ".join(f"{k} {v}" for k, v in sorted(s["reasons"].items(), key=lambda kv: -kv[1]))
    )
    for node, c in sorted(s.get("per_node", {}).items()):
        print(
            f"  node {node}: {c['shards']} shards, {c['stable']} stable in {c['worker_wall_seconds']:.0f} "
            f"worker-seconds ({c['stable_per_worker_hour']} stable per worker-hour)"
        )
    return 0
