"""``machagrasp synth`` and ``machagrasp stats``."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import tyro

from ..errors import DataError
from ._schema import read_manifest, write_manifest
from ._synth import SynthConfig, iter_synthesis, pending_shards, prepare, summarise


@dataclass(frozen=True)
class SynthArgs:
    out: Path
    """Data set folder (created; an existing one is resumed)."""
    hands: tuple[str, ...] = ("allegro", "barrett", "shadowhand")
    """Bundled hand names or URDF paths."""
    objects: str = "procedural:100,0"
    """``procedural:N[,SEED]`` or a folder of meshes."""
    families: tuple[str, ...] | None = None
    """Procedural families (default: all)."""
    proposals_per_object: int = 16
    max_stable_per_object: int | None = None
    objects_per_shard: int = 4
    points: int = 1024
    workers: int = 2
    shard: str | None = None
    """``I/N``: only shards with index % N == I (spread one synthesis over N machines or array jobs)."""
    protocol: Literal["strict"] = "strict"
    """The label: always our strict test (the anchors' checks are for comparisons, never labels)."""
    robust: bool = False
    """Keep only grasps that also survive one perturbed replay."""
    seed: int = 0
    scale: float = 1.0
    """Scale for mesh files (e.g. 0.001 for millimetres)."""
    preshapes: int = 1
    """Pre-shapes tried per wrist proposal (the widest-margin stable one is kept); 1: the proposal's own."""
    spread_share: float = 0.8
    """Drawn pre-shapes: spread joints over this central share of their range."""
    flex_open: float = 0.5
    """Drawn pre-shapes: flex joints start up to this share of their range in from their opening limit."""
    tilt_deg: float = 0.0
    """Wrist proposals lean up to this far off the surface normal."""
    replays: bool = False
    """Record a perturbed replay of every stable grasp without filtering on it."""
    anchor_checks: tuple[Literal["paper", "dro"], ...] = ()
    """Keep a strict-stable candidate that also passes these hold tests: the plain winner if it does, else the
    next widest margin that does (the label stays strict); the ``anchors`` column records whether it does."""
    anchor_extra: int = 16
    """With ``--anchor-checks``: more pre-shapes to draw for a stable proposal none of whose pass them."""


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
    from tqdm import tqdm

    args = tyro.cli(SynthArgs, args=argv, prog="machagrasp synth")
    cfg = SynthConfig(
        hands=args.hands,
        objects=args.objects,
        families=args.families,
        proposals_per_object=args.proposals_per_object,
        max_stable_per_object=args.max_stable_per_object,
        objects_per_shard=args.objects_per_shard,
        n_points=args.points,
        protocol=args.protocol,
        robust=args.robust,
        seed=args.seed,
        scale=args.scale,
        preshapes=args.preshapes,
        spread_share=args.spread_share,
        flex_open=args.flex_open,
        tilt_deg=args.tilt_deg,
        replays=args.replays,
        anchor_checks=args.anchor_checks,
        anchor_extra=args.anchor_extra,
    )
    manifest = prepare(cfg, args.out)
    todo = pending_shards(args.out, manifest, _parse_shard(args.shard))
    n_hands = len(manifest["hands"])
    done_before = manifest["n_shards"] - len(pending_shards(args.out, manifest, None))
    print(
        f"synth: {len(manifest['object_ids'])} objects x {n_hands} hands in {manifest['n_shards']} shards "
        f"({done_before} done, {len(todo)} to run here) -> {args.out}"
    )
    t0 = time.perf_counter()
    stable = attempts = 0
    bar = tqdm(total=len(todo), unit="shard", dynamic_ncols=True)
    try:
        for res in iter_synthesis(args.out, manifest, todo, args.workers):
            stable += res["stable"]
            attempts += res["attempts"]
            rate = stable / max(time.perf_counter() - t0, 1e-9)
            bar.set_postfix(stable=stable, yield_=f"{stable / max(attempts, 1):.0%}", per_s=f"{rate:.1f}")
            bar.update(1)
    finally:
        bar.close()
        summary = summarise(args.out)
        manifest = read_manifest(args.out)
        manifest["counts"] = summary
        write_manifest(args.out, manifest)
    print(
        json.dumps(
            {
                k: summary[k]
                for k in ("shards_done", "shards_total", "stable", "attempts", "stable_per_cpu_hour")
            }
        )
    )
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
    return 0
