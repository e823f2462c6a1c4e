"""``machagrasp calibrate``: choose a checkpoint's decode opening margin on validation grasps.

The strict hold test starts from a pre-shape and squeezes 10 % of each joint's range past ``q``, so a
slightly under-closed prediction is forgiven while an over-closed one fails the 5 mm penetration check.
Opening every flex joint of the prediction by a small fraction of its range trades the first for the second.
This command measures reproduction success on the validation split of a data set for each candidate margin
and for the contact refinement (:mod:`machagrasp.refine`), and writes the best decode mode into the
checkpoint (``meta["decode_margin"]``, ``meta["refine"]``), with the sweep for the record.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import numpy as np
import tyro

from .checkpoint import load_checkpoint, save_checkpoint
from .data import load_grasps, resolve_object
from .errors import ConfigError


@dataclass(frozen=True)
class CalibrateArgs:
    checkpoint: Path
    data: tuple[Path, ...]
    """Data sets whose validation split is used (never the test objects)."""
    margins: tuple[float, ...] = (0.0, 0.05, 0.1)
    refine: bool = True
    """Also try the contact refinement (:mod:`machagrasp.refine`, margin 0) as a decode mode."""
    split: str = "val"
    max_grasps_per_hand: int = 150
    hands: tuple[str, ...] | None = None
    write: bool = True
    """Write the best margin into the checkpoint (atomically)."""
    threads: int = 1
    json: Annotated[bool, tyro.conf.arg(name="json")] = False


def sweep(args: CalibrateArgs, progress: bool = True) -> dict:
    import torch
    from tqdm import tqdm

    from .hand import load_hand
    from .predict import MachaGrasp
    from .sim import HoldTester

    torch.set_num_threads(args.threads)
    if any(not 0.0 <= m < 0.5 for m in args.margins):
        raise ConfigError(f"margins must be fractions in [0, 0.5), got {args.margins}")
    model = MachaGrasp.from_checkpoint(args.checkpoint)
    grasps = load_grasps(list(args.data)).split(args.split)
    if args.hands:
        grasps = grasps.only_hands(args.hands)
    per_hand: dict[str, dict[str, float]] = {}
    modes = [(m, False) for m in args.margins] + ([(0.0, True)] if args.refine else [])
    total = {mode: [0, 0] for mode in modes}
    for h, entry in enumerate(grasps.hands):
        if entry["name"] not in model.meta.get("hands", []):
            continue
        hand = load_hand(entry["source"])
        idx = np.nonzero(grasps.hand_index == h)[0]
        if len(idx) > args.max_grasps_per_hand:
            idx = idx[np.linspace(0, len(idx) - 1, args.max_grasps_per_hand).round().astype(int)]
        ok = {mode: 0 for mode in modes}
        order = idx[np.argsort(grasps.object_index[idx], kind="stable")]
        tester, current = None, -1
        for i in tqdm(order, desc=f"calibrate {entry['name']}", disable=not progress, unit="grasp"):
            o = int(grasps.object_index[i])
            obj = resolve_object(str(grasps.object_ids[o]))
            if o != current:
                tester, current = HoldTester(hand, obj), o
            assert tester is not None
            T = grasps.T_object_wrist[i]
            for mode in modes:
                model.decode_margin, model.refine = mode
                q = model.predict(hand, obj, T).q[0]
                ok[mode] += tester.run(T, q).success
        per_hand[entry["name"]] = {_label(mode): ok[mode] / max(len(idx), 1) for mode in modes}
        for mode in modes:
            total[mode][0] += ok[mode]
            total[mode][1] += len(idx)
    rates = {mode: s / n for mode, (s, n) in total.items() if n}
    if not rates:
        raise ConfigError("no validation grasps of the checkpoint's hands", fix="check --data and --hands")
    best = max(rates, key=lambda mode: (rates[mode], -mode[0], -int(mode[1])))
    return {
        "checkpoint": str(args.checkpoint),
        "split": args.split,
        "best_margin": best[0],
        "best_refine": best[1],
        "rates": {_label(mode): r for mode, r in rates.items()},
        "per_hand": per_hand,
    }


def _label(mode: tuple[float, bool]) -> str:
    return "refine" if mode[1] else f"margin {mode[0]:g}"


def calibrate_main(argv: list[str]) -> int:
    args = tyro.cli(CalibrateArgs, args=argv, prog="machagrasp calibrate")
    res = sweep(args, progress=not args.json)
    if args.write:
        net, meta = load_checkpoint(args.checkpoint)
        meta = {**meta, "decode_margin": res["best_margin"], "refine": res["best_refine"], "calibration": res}
        meta.pop("model_config", None)
        save_checkpoint(args.checkpoint, net, meta)
    if args.json:
        print(json.dumps(res))
    else:
        best = "refine" if res["best_refine"] else f"margin {res['best_margin']:g}"
        print(f"{args.checkpoint}: best decode mode {best} ({'written' if args.write else 'not written'})")
        for m, r in res["rates"].items():
            print(f"  {m:<12} {r:.1%}   " + "  ".join(f"{h} {v[m]:.0%}" for h, v in res["per_hand"].items()))
    return 0
