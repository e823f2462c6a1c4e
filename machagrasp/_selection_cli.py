"""``machagrasp synth-scored`` and ``machagrasp train-score``: the scored-decode data set that trains the success
score, and its training (:mod:`machagrasp.selection`)."""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import tyro

from .errors import DataError
from .predict import MachaGrasp
from .selection import ScoredConfig, synthesise_scored


def load_generator(path: str) -> MachaGrasp:
    """The grasp network of a checkpoint (what the scored synthesis's and the selection's workers call; on a
    Ray worker, from its copy of the driver's file)."""
    from .paths import local_file

    return MachaGrasp.from_checkpoint(local_file(path))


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
    ray: str | None = None
    """``auto`` or a Ray cluster's ADDRESS (host:6379): run the shards on that cluster (``--workers`` is then
    unused), with the checkpoint's, hands' and objects' files sent along; this process writes them."""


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
            synthesise_scored(
                args.config, args.out, load_generator, workers=args.workers, shard=shard, ray=args.ray
            )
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


@dataclass(frozen=True)
class EvaluateSelectionArgs:
    """The selection metric on unseen objects: per object N naive wrist proposals, every generator's
    candidates hold-tested once, every ranker judged on the same verdicts (docs/design.md, "Metrics")."""

    checkpoint: Path
    """The network. With a success score (``machagrasp train-score``) the learned ranker is judged too;
    without one, ε, the heuristic and random order are (how ``best()`` ranks on a hand its checkpoint was
    not trained on), and ``--reproduction 0``, no ``--plot`` and no ``--from-candidates`` are needed."""
    data: tuple[Path, ...] = (Path("static_assets/data/unseen_real"), Path("static_assets/data/unseen_proc"))
    """Test data sets whose objects are used (never trained on)."""
    hands: tuple[str, ...] = ("shadowhand", "allegro", "barrett")
    max_objects: int = 40
    """Objects per hand, spread evenly over the test sets' objects (with ``--from-candidates``, over the
    file's objects of each hand)."""
    proposals: int = 32
    prior: int = 8
    seed: int = 0
    workers: int = 2
    out: Path | None = None
    """Results (JSON)."""
    candidates: Path | None = None
    """Every candidate with its verdict and scores (.npz), to judge other rankers offline. With
    ``--from-candidates`` and ``--beside`` it is written as the verdicts beside strict come in, and an
    existing one is resumed: the verdicts it holds are not made again."""
    report: Path | None = None
    """Markdown report."""
    plot: Path | None = None
    """The learned score's reliability diagram (PNG), one panel per hand."""
    from_candidates: Path | None = None
    """Judge ``--checkpoint``'s score on the candidates and verdicts of an earlier run's candidates file,
    without hold-testing anything again (the objects, proposals and candidates are that run's)."""
    reproduction: int = 150
    """Stored wrist poses per hand (spread evenly) where the score's top candidate of the network's
    hypotheses, and of as many prior pre-shapes, is hold-tested (0: skip)."""
    beside: tuple[Literal["paper", "dro"], ...] = ()
    """Protocols every candidate is also hold-tested under, to judge the rankers on their verdicts beside
    strict's (with ``--from-candidates``, only the verdicts the file lacks are made)."""
    ray: str | None = None
    """``auto`` or a Ray cluster's ADDRESS (host:6379): run the units on that cluster (``--workers`` is then
    unused), with the checkpoint's, hands' and objects' files sent along."""


def _even(items: list[Any], most: int) -> list[Any]:
    """At most ``most`` of ``items``, spread evenly over them in their order."""
    import numpy as np

    if len(items) <= most:
        return list(items)
    return [items[i] for i in np.linspace(0, len(items) - 1, most).round().astype(int)]


def _spread(units: dict[str, list[Any]], most: int) -> dict[str, list[Any]]:
    """At most ``most`` of each hand's units (objects, in the file's order), spread evenly over them."""
    return {h: _even(us, most) for h, us in units.items()}


def _judged_again(args: EvaluateSelectionArgs, path: Path) -> dict[str, list[Any]]:
    """The units of an earlier run's candidates file, rescored by ``--checkpoint``, with the verdicts beside
    strict that they lack (resumed from ``--candidates`` where it exists, and saved there as they come)."""
    from functools import partial

    from .selection import add_beside, load_candidates, merge_verdicts, rescore, save_candidates

    units = rescore(
        _spread(load_candidates(path), args.max_objects),
        str(args.checkpoint),
        load_generator,
        workers=args.workers,
        ray=args.ray,
    )
    save = None
    if args.candidates is not None:
        if args.candidates.exists():
            units, resumed = merge_verdicts(units, load_candidates(args.candidates))
            if resumed:
                print(f"resuming: {resumed} objects' verdicts beside strict from {args.candidates}")
        save = partial(save_candidates, args.candidates)
    return add_beside(units, args.beside, workers=args.workers, ray=args.ray, save=save)


def _check_args(args: EvaluateSelectionArgs) -> None:
    """A ConfigError where ``--checkpoint`` cannot serve what the options ask: a missing file, or no success
    score for an option that reads one (the check before any work)."""
    from .errors import ConfigError

    model = load_generator(str(args.checkpoint))
    if model.net.score is not None:
        return
    needs = [
        opt
        for opt, on in (
            (f"--reproduction {args.reproduction}", args.reproduction > 0),
            ("--plot", args.plot is not None),
            ("--from-candidates", args.from_candidates is not None),
        )
        if on
    ]
    if needs:
        raise ConfigError(
            f"the checkpoint {model.name!r} has no success score, and {', '.join(needs)} reads one",
            fix="train one with `machagrasp train-score` and load the checkpoint it writes, or leave "
            "out those options (--reproduction 0) to judge ε, the heuristic and random order",
        )
    print(
        f"{args.checkpoint} has no success score: judging ε, the contact-count heuristic and random order",
        file=sys.stderr,
    )


def evaluate_selection_main(argv: list[str]) -> int:
    from ._io import atomic_write_json, atomic_write_text
    from .checkpoint import read_meta
    from .data import read_manifest
    from .errors import ConfigError
    from .selection import (
        SelectionJob,
        candidate_versions,
        render_reliability,
        render_selection,
        run_reproduction,
        run_selection,
        save_candidates,
        selection_rows,
        summarise_selection,
    )
    from .sim import PROTOCOL_VERSIONS

    args = tyro.cli(EvaluateSelectionArgs, args=argv, prog="machagrasp evaluate-selection")
    _check_args(args)  # a missing file, or a missing score where one is needed, is an error before any work
    ids: list[str] = []
    for d in args.data:
        ids += [o for o in read_manifest(d)["object_ids"] if o not in ids]
    ids = _even(ids, args.max_objects)
    job = SelectionJob(str(args.checkpoint), args.proposals, args.prior, args.seed, beside=tuple(args.beside))
    if args.from_candidates is not None:
        units = _judged_again(args, args.from_candidates)
    else:
        units = run_selection(
            job, {h: ids for h in args.hands}, load_generator, workers=args.workers, ray=args.ray
        )
    versions = candidate_versions(units, ("strict", *args.beside))
    if args.reproduction and versions["strict"] != PROTOCOL_VERSIONS["strict"]:
        raise ConfigError(
            f"the stored verdicts are strict/{versions['strict']}, and reproduction with K would run "
            f"strict/{PROTOCOL_VERSIONS['strict']}: one report cannot hold both",
            fix="pass --reproduction 0, or make the candidates again with this version",
        )
    repro = run_reproduction(
        job, args.data, args.hands, args.reproduction, load_generator, workers=args.workers, ray=args.ray
    )
    per_hand = summarise_selection(units)
    meta = read_meta(args.checkpoint)
    out = {
        "kind": "selection",
        "protocols": ["strict", *args.beside],
        "protocol_versions": versions,
        "checkpoint": str(args.checkpoint),
        # what the network was trained on, so that a zero-shot report shows the hand was not
        "checkpoint_hands": meta.get("hands", []),
        "checkpoint_hand_hashes": meta.get("hand_hashes", []),
        "data": [str(d) for d in args.data],
        "objects_per_hand": len(ids),
        "proposals": args.proposals,
        "prior": args.prior,
        "command": "machagrasp evaluate-selection " + " ".join(argv),
        "per_hand": per_hand,
        "reproduction": repro,
        "results": selection_rows(per_hand, repro, versions),
    }
    if args.candidates is not None:
        save_candidates(args.candidates, units)
    if args.out is not None:
        atomic_write_json(args.out, out, indent=1)
    report = render_selection(out)
    if args.report is not None:
        atomic_write_text(args.report, report)
    if args.plot is not None:
        render_reliability(out, args.plot)
    print(report)
    return 0
