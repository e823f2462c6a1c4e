"""``machagrasp holdtest --data DATA_DIR``: replay a data set's stored grasps in a fresh process.

It lives in the data layer because it reads stored data sets; the hold test itself is :mod:`machagrasp.sim`,
which imports nothing from :mod:`machagrasp.data`.
"""

from __future__ import annotations

import json
import time
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Literal

import numpy as np
import tyro

from .._io import even_subsample

if TYPE_CHECKING:
    from ..paths import PackedFiles
    from ..sim import SimConfig


@dataclass(frozen=True)
class HoldtestArgs:
    data: Path
    """Data set folder written by ``machagrasp synth``."""
    limit: int | None = None
    """Replay at most this many stable grasps per hand (evenly spread over the data set)."""
    protocol: Literal["strict", "paper", "dro", "all"] = "strict"
    """Hold-test protocol; ``all`` replays under each. ``strict`` needs a data set whose labels the current
    strict version gives (its manifest's ``protocol_version``, or an earlier one that differs only on
    prismatic joints when no hand of the set has one)."""
    perturb: bool = False
    """Also replay with 1 mm / 1 deg wrist and 0.01 rad joint noise and report that rate."""
    seed: int = 0
    workers: int = 1
    """Processes replaying objects in parallel; the rates do not depend on it."""
    ray: str | None = None
    """``auto`` or a Ray cluster's ADDRESS (host:6379): replay the (hand, object) groups on that cluster
    (``--workers`` is then unused). Default: local processes."""
    json: Annotated[bool, tyro.conf.arg(name="json")] = False


@dataclass(frozen=True)
class _Task:
    """The stored grasps of one (hand, object) pair: what one worker replays."""

    hand_index: int
    hand_source: str
    object_index: int
    object_id: str
    T_object_wrist: np.ndarray
    """(n, 4, 4)."""
    q: np.ndarray
    """(n, D)."""
    config: SimConfig
    perturb: bool
    seed: int


@dataclass(frozen=True)
class _Part:
    hand_index: int
    n: int
    ok: int
    ok_perturbed: int
    reasons: Counter[str]
    seconds: float


def _replay_task(task: _Task) -> _Part:
    """Replay one object's grasps; the perturbations draw from a generator seeded by (seed, hand, object),
    so the result does not depend on which worker runs it or in which order."""
    from ..hand import cached_hand
    from ..sim import HoldTester
    from ._objects import cached_object
    from ._synth import perturb as perturb_grasp

    t0 = time.perf_counter()
    hand = cached_hand(task.hand_source)
    tester = HoldTester(hand, cached_object(task.object_id), task.config)
    rng = np.random.default_rng([task.seed, task.hand_index, task.object_index])
    reasons: Counter[str] = Counter()
    ok = ok_p = 0
    for T, q in zip(task.T_object_wrist, task.q, strict=True):
        res = tester.run(T, q[: hand.dof])
        ok += res.success
        reasons[res.reason] += 1
        if task.perturb:
            Tp, qp = perturb_grasp(T, q[: hand.dof], rng)
            ok_p += tester.run(Tp, np.clip(qp, hand.lower, hand.upper)).success
    return _Part(task.hand_index, len(task.q), ok, ok_p, reasons, time.perf_counter() - t0)


RELABEL = (
    "relabel it: re-synthesise it with `machagrasp synth` into a new folder (then replay that with "
    "`machagrasp holdtest`), or replay it with the machagrasp version that made it"
)
"""What to do with a data set whose strict labels the current strict version would not give."""


def replay(
    data: Path,
    *,
    limit: int | None = None,
    protocol: str = "strict",
    perturb: bool = False,
    seed: int = 0,
    progress: bool = True,
    workers: int = 1,
    ray: str | None = None,
) -> dict:
    """Re-run the hold test on a data set's stored stable grasps; per-hand success rates and reasons.
    ``workers`` > 1 replays the (hand, object) groups in that many processes, ``ray`` on the Ray cluster at
    that address, with the hands' and objects' files sent along (same figures). A strict replay refuses a set
    whose labels the current strict version would not give (:func:`~machagrasp.data.strict_label_version`):
    a strict 2 set of hands without prismatic joints replays under strict 3, one with a prismatic hand must be
    relabelled first."""
    from tqdm import tqdm

    from ..procs import map_unordered
    from ..sim import PROTOCOL_VERSIONS, SimConfig, check_protocol
    from ._dataset import load_grasps
    from ._schema import read_manifest, strict_label_version

    grasps = load_grasps(data)
    manifest = read_manifest(data, check_versions=False)
    labelled_with = int(manifest.get("protocol_version", 1))
    if protocol == "strict":
        strict_label_version(manifest, data, fix=RELABEL)
    version = PROTOCOL_VERSIONS[check_protocol(protocol)]
    cfg = SimConfig(protocol=protocol)  # type: ignore[arg-type]
    tasks = _replay_tasks(grasps, limit, cfg, perturb, seed)
    parts: list[_Part] = []
    bar = tqdm(total=sum(len(t.q) for t in tasks), disable=not progress, unit="grasp", desc=protocol)
    files = _pack_replay(grasps) if ray is not None else None
    for part in map_unordered(_replay_task, tasks, workers, ray=ray, files=files):
        parts.append(part)
        bar.update(part.n)
    bar.close()
    out: dict = {
        "data": str(data),
        "protocol": protocol,
        "protocol_version": version,
        "labelled_with": f"strict/{labelled_with}",
        "per_hand": {},
    }
    for h, entry in enumerate(grasps.hands):
        mine = [p for p in parts if p.hand_index == h]
        n = sum(p.n for p in mine)
        ok = sum(p.ok for p in mine)
        entry_out = {
            "replayed": n,
            "success_rate": ok / n if n else None,
            "reasons": dict(sum((p.reasons for p in mine), Counter())),
            "seconds": round(sum(p.seconds for p in mine), 2),
        }
        if perturb:
            entry_out["perturbed_success_rate"] = sum(p.ok_perturbed for p in mine) / n if n else None
        out["per_hand"][entry["name"]] = entry_out
    total = sum(p.n for p in parts)
    out["replayed"] = total
    out["success_rate"] = sum(p.ok for p in parts) / total if total else None
    return out


def _replay_tasks(grasps: Any, limit: int | None, cfg: SimConfig, perturb: bool, seed: int) -> list[_Task]:
    """One task per (hand, object) of the loaded grasps, with at most ``limit`` stable grasps per hand spread
    evenly over the set."""
    tasks: list[_Task] = []
    for h, entry in enumerate(grasps.hands):
        idx = even_subsample(np.nonzero(grasps.hand_index == h)[0], limit)
        for o in dict.fromkeys(int(x) for x in grasps.object_index[idx]):  # objects in first-seen order
            sel = idx[grasps.object_index[idx] == o]
            tasks.append(
                _Task(
                    h,
                    entry["source"],
                    o,
                    str(grasps.object_ids[o]),
                    grasps.T_object_wrist[sel],
                    grasps.q[sel],
                    cfg,
                    perturb,
                    seed,
                )
            )
    return tasks


def _pack_replay(grasps: Any) -> PackedFiles:
    """The hands' and objects' files cluster workers need to replay the loaded grasps."""
    from ..hand import pack_hands
    from ..objects import pack_objects

    return pack_hands(h["source"] for h in grasps.hands).merged(
        pack_objects(str(o) for o in grasps.object_ids)
    )


def holdtest_main(argv: list[str]) -> int:
    from ..sim import PROTOCOLS

    args = tyro.cli(HoldtestArgs, args=argv, prog="machagrasp holdtest")
    protocols = PROTOCOLS if args.protocol == "all" else (args.protocol,)
    results = {
        p: replay(
            args.data,
            limit=args.limit,
            protocol=p,
            perturb=args.perturb,
            seed=args.seed,
            progress=not args.json,
            workers=args.workers,
            ray=args.ray,
        )
        for p in protocols
    }
    if args.json:
        print(
            json.dumps(
                results[protocols[0]]
                if len(protocols) == 1
                else {"data": str(args.data), "protocols": results}
            )
        )
        return 0
    for p, res in results.items():
        _print_replay(args, p, res)
    return 0


def _print_replay(args: HoldtestArgs, protocol: str, res: dict) -> None:
    print(
        f"{args.data} ({protocol}/{res['protocol_version']}, labelled with {res['labelled_with']}): "
        f"{res['replayed']} stable grasps replayed, success {(res['success_rate'] or 0):.1%}"
    )
    for name, r in res["per_hand"].items():
        extra = f", perturbed {r['perturbed_success_rate']:.1%}" if args.perturb and r["replayed"] else ""
        rate = f"{r['success_rate']:.1%}" if r["replayed"] else "-"
        print(f"  {name:<14} {r['replayed']:>6} replayed  success {rate}{extra}  {r['reasons']}")
