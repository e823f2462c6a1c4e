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
from typing import Annotated, Literal

import numpy as np
import tyro

from .._io import even_subsample


@dataclass(frozen=True)
class HoldtestArgs:
    data: Path
    """Data set folder written by ``machagrasp synth``."""
    limit: int | None = None
    """Replay at most this many stable grasps per hand (evenly spread over the data set)."""
    protocol: Literal["strict", "paper", "dro", "all"] = "strict"
    """Hold-test protocol; ``all`` replays under each. ``strict`` replays a data set under the strict version
    that labelled it (its manifest's ``protocol_version``; 1 where none is recorded)."""
    perturb: bool = False
    """Also replay with 1 mm / 1 deg wrist and 0.01 rad joint noise and report that rate."""
    seed: int = 0
    json: Annotated[bool, tyro.conf.arg(name="json")] = False


def replay(
    data: Path,
    *,
    limit: int | None = None,
    protocol: str = "strict",
    perturb: bool = False,
    seed: int = 0,
    progress: bool = True,
) -> dict:
    """Re-run the hold test on a data set's stored stable grasps; per-hand success rates and reasons."""
    from tqdm import tqdm

    from ..hand import load_hand
    from ..sim import PROTOCOL_VERSIONS, HoldTester, SimConfig
    from ._dataset import load_grasps
    from ._objects import cached_object
    from ._schema import read_manifest
    from ._synth import perturb as perturb_grasp

    grasps = load_grasps(data)
    labelled_with = int(read_manifest(data, check_versions=False).get("protocol_version", 1))
    version = labelled_with if protocol == "strict" else PROTOCOL_VERSIONS[protocol]
    # strict 1 let the object float while the hand closed; replaying its labels needs that procedure
    cfg = SimConfig(protocol=protocol, hold_while_closing=not (protocol == "strict" and version < 2))  # type: ignore[arg-type]
    rng = np.random.default_rng(seed)
    out: dict = {
        "data": str(data),
        "protocol": protocol,
        "protocol_version": version,
        "labelled_with": f"strict/{labelled_with}",
        "per_hand": {},
    }
    total = ok_total = 0
    for h, entry in enumerate(grasps.hands):
        idx = even_subsample(np.nonzero(grasps.hand_index == h)[0], limit)
        hand = load_hand(entry["source"])
        reasons: Counter[str] = Counter()
        ok = ok_p = 0
        testers: dict[int, HoldTester] = {}
        t0 = time.perf_counter()
        for i in tqdm(idx, desc=entry["name"], disable=not progress, unit="grasp"):
            o = int(grasps.object_index[i])
            if o not in testers:
                testers = {o: HoldTester(hand, cached_object(str(grasps.object_ids[o])), cfg)}
            tester = testers[o]
            T, q = grasps.T_object_wrist[i], grasps.q[i, : hand.dof]
            res = tester.run(T, q)
            ok += res.success
            reasons[res.reason] += 1
            if perturb:
                Tp, qp = perturb_grasp(T, q, rng)
                ok_p += tester.run(Tp, np.clip(qp, hand.lower, hand.upper)).success
        n = len(idx)
        entry_out = {
            "replayed": n,
            "success_rate": ok / n if n else None,
            "reasons": dict(reasons),
            "seconds": round(time.perf_counter() - t0, 2),
        }
        if perturb:
            entry_out["perturbed_success_rate"] = ok_p / n if n else None
        out["per_hand"][entry["name"]] = entry_out
        total += n
        ok_total += ok
    out["replayed"] = total
    out["success_rate"] = ok_total / total if total else None
    return out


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
