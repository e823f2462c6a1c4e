"""``machagrasp calibrate``: choose a checkpoint's decode mode per hand on validation grasps.

The strict hold test starts from a pre-shape and squeezes 10 % of each joint's range past ``q``, so a
slightly under-closed prediction is forgiven while an over-closed one fails the 5 mm penetration check.
Two decode-time corrections trade one failure for the other: opening every flex joint by a fraction of its
range (a margin), and the contact refinement (:mod:`machagrasp.refine`), which moves each finger until the
deepest object point in its links lies in a depth band. This command measures reproduction success on the
validation split for each candidate mode and hand, and writes the best mode of each hand into the checkpoint
(``meta["decode_per_hand"]``, keyed by URDF hash) and the best overall mode as the default for other hands
(``decode_margin``, ``refine``, ``refine_depth``), with the sweep for the record.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import tyro

from ._io import even_subsample
from .checkpoint import load_checkpoint, save_checkpoint
from .data import cached_object, load_grasps
from .errors import ConfigError
from .predict import DecodeMode


@dataclass(frozen=True)
class CalibrateArgs:
    checkpoint: Path
    data: tuple[Path, ...]
    """Data sets whose validation split is used (never the test objects)."""
    margins: tuple[float, ...] = (0.0, 0.05, 0.1)
    refine_bands: tuple[float, ...] = (0.0, 2.0, 1.0, 3.0, 2.0, 4.0)
    """Refinement depth bands to try, as flat (min_depth, tolerance) pairs in mm; empty: no refinement."""
    split: str = "val"
    max_grasps_per_hand: int = 150
    hands: tuple[str, ...] | None = None
    write: bool = True
    """Write the best margin into the checkpoint (atomically)."""
    threads: int = 1
    json: Annotated[bool, tyro.conf.arg(name="json")] = False


def candidate_modes(args: CalibrateArgs) -> list[DecodeMode]:
    if any(not 0.0 <= m < 0.5 for m in args.margins):
        raise ConfigError(f"margins must be fractions in [0, 0.5), got {args.margins}")
    bands = args.refine_bands
    if len(bands) % 2 or any(not 0.0 <= b <= 5.0 for b in bands):
        raise ConfigError(
            f"--refine-bands takes (min_depth, tolerance) pairs in mm within [0, 5], got {bands}",
            fix="e.g. --refine-bands 0 2 1 3",
        )
    pairs = [(bands[i], bands[i + 1]) for i in range(0, len(bands), 2)]
    if any(lo >= hi for lo, hi in pairs):
        raise ConfigError(f"each refinement band needs min_depth < tolerance, got {pairs}")
    return [DecodeMode(margin=m) for m in args.margins] + [
        DecodeMode(refine=True, min_depth=lo / 1000, tolerance=hi / 1000) for lo, hi in pairs
    ]


def sweep(args: CalibrateArgs, progress: bool = True) -> dict:
    import torch
    from tqdm import tqdm

    from .hand import load_hand
    from .predict import MachaGrasp
    from .sim import HoldTester

    torch.set_num_threads(args.threads)
    modes = candidate_modes(args)
    model = MachaGrasp.from_checkpoint(args.checkpoint)
    grasps = load_grasps(list(args.data)).split(args.split)
    if args.hands:
        grasps = grasps.only_hands(args.hands)
    per_hand: dict[str, dict[str, float]] = {}
    best_per_hand: dict[str, dict] = {}
    total = {mode: [0, 0] for mode in modes}
    for h, entry in enumerate(grasps.hands):
        if entry["name"] not in model.meta.get("hands", []):
            continue
        hand = load_hand(entry["source"])
        idx = even_subsample(np.nonzero(grasps.hand_index == h)[0], args.max_grasps_per_hand)
        ok = {mode: 0 for mode in modes}
        order = idx[np.argsort(grasps.object_index[idx], kind="stable")]
        tester, current = None, -1
        for i in tqdm(order, desc=f"calibrate {entry['name']}", disable=not progress, unit="grasp"):
            o = int(grasps.object_index[i])
            obj = cached_object(str(grasps.object_ids[o]))
            if o != current:
                tester, current = HoldTester(hand, obj), o
            assert tester is not None
            T = grasps.T_object_wrist[i]
            for mode in modes:
                model.per_hand = {hand.urdf_hash: mode}
                q = model.predict(hand, obj, T).q[0]
                ok[mode] += tester.run(T, q).success
        per_hand[entry["name"]] = {mode.label: ok[mode] / max(len(idx), 1) for mode in modes}
        best = max(modes, key=lambda mode: (ok[mode], _simplicity(mode)))
        best_per_hand[hand.urdf_hash] = {"hand": entry["name"], **asdict(best)}
        for mode in modes:
            total[mode][0] += ok[mode]
            total[mode][1] += len(idx)
    rates = {mode: s / n for mode, (s, n) in total.items() if n}
    if not rates:
        raise ConfigError("no validation grasps of the checkpoint's hands", fix="check --data and --hands")
    best = max(rates, key=lambda mode: (rates[mode], _simplicity(mode)))
    return {
        "checkpoint": str(args.checkpoint),
        "split": args.split,
        "best": asdict(best),
        "best_label": best.label,
        "best_per_hand": best_per_hand,
        "rates": {mode.label: r for mode, r in rates.items()},
        "per_hand": per_hand,
    }


def _simplicity(mode: DecodeMode) -> tuple:
    """Tie-break: no refinement before refinement, then the smaller margin / narrower band."""
    return (-int(mode.refine), -mode.margin, -mode.tolerance, -mode.min_depth)


def calibrated_meta(meta: dict[str, Any], res: dict[str, Any]) -> dict[str, Any]:
    """A checkpoint's metadata with a calibration sweep's result (:func:`sweep`): the best decode overall and
    per hand, and the whole sweep; the model configuration is dropped (the network records its own)."""
    b = res["best"]
    per_hand = {
        k: {f: v[f] for f in ("margin", "refine", "min_depth", "tolerance")}
        for k, v in res["best_per_hand"].items()
    }
    out = {
        **meta,
        "decode_margin": b["margin"],
        "refine": b["refine"],
        "refine_depth": [b["min_depth"], b["tolerance"]],
        "decode_per_hand": per_hand,
        "calibration": res,
    }
    out.pop("model_config", None)
    return out


def calibrate_main(argv: list[str]) -> int:
    args = tyro.cli(CalibrateArgs, args=argv, prog="machagrasp calibrate")
    res = sweep(args, progress=not args.json)
    if args.write:
        net, meta = load_checkpoint(args.checkpoint)
        save_checkpoint(args.checkpoint, net, calibrated_meta(meta, res))
    if args.json:
        print(json.dumps(res))
    else:
        print(
            f"{args.checkpoint}: overall best decode mode {res['best_label']} ({'written' if args.write else 'not written'})"
        )
        for m, r in res["rates"].items():
            print(f"  {m:<20} {r:.1%}   " + "  ".join(f"{h} {v[m]:.0%}" for h, v in res["per_hand"].items()))
        for v in res["best_per_hand"].values():
            print(
                f"  {v['hand']}: {DecodeMode(**{k: v[k] for k in ('margin', 'refine', 'min_depth', 'tolerance')}).label}"
            )
    return 0
