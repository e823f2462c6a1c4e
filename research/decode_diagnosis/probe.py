"""Which decode, and which start, decides the strict outcome? (the diagnosis before generate-and-select)

    python research/decode_diagnosis/probe.py OUT.json [--stored 150] [--objects 20] [--proposals 20]

Per training hand (shadowhand, allegro, barrett), at the wrist poses of stored grasps on the unseen test
sets (spread evenly, as ``evaluate`` picks them) and at naive wrist proposals on their objects (seeded as
``evaluate`` seeds them), it hold-tests (strict):

* the shipped KAL network and a constant mid-range start, each through today's decode (a finger's flex
  joints move together and stop at its first touch) and through the curl decode (each flex joint stops when
  a link it moves touches; distal joints keep curling), with the calibrated depth band and a closing budget
  of 1.0;
* the network alone;
* the closing oracle from its default pre-shape (flex open, spread at mid-range; at stored poses the
  stored spread joints), from the network's q, and from the constant mid-range pose.

A second part measures the labels' own noise: at ``--noise`` stored training wrist poses, the data engine's
best-of-4 choice is re-run with two new seeds, and the joint MAE between the two new labels (and each
against the stored one) is set beside the network's validation error.
"""

from __future__ import annotations

import argparse
import json
import zlib
from pathlib import Path
from typing import Any

import numpy as np

DATA = Path("static_assets/data")
CKPT = Path("static_assets/checkpoints")
HANDS = ("shadowhand", "allegro", "barrett")
METHODS = (
    "KAL + finger decode",
    "KAL + curl decode",
    "mid + finger decode",
    "mid + curl decode",
    "KAL alone",
    "oracle (default pre-shape)",
    "oracle from KAL's q",
    "oracle from mid",
)


def _even(idx: np.ndarray, n: int) -> np.ndarray:
    if len(idx) <= n:
        return idx
    return idx[np.linspace(0, len(idx) - 1, n).round().astype(int)]


def _unit(task: tuple[str, str, np.ndarray, np.ndarray, int]) -> dict[str, Any]:
    """One (hand, object): every method at its stored poses (T (n, 4, 4), q (n, D)) and at ``n_prop``
    seeded proposals."""
    import dataclasses

    from machagrasp.data import cached_object
    from machagrasp.hand import cached_hand
    from machagrasp.predict import DecodeMode
    from machagrasp.sim import HoldTester, close_hand, propose_wrist_poses

    hand_name, oid, T_stored, q_stored, n_prop = task
    hand, obj = cached_hand(hand_name), cached_object(oid)
    tester = HoldTester(hand, obj)
    calibrated, model = _models()
    mode = calibrated.decode_mode(hand)
    finger = DecodeMode(refine=True, min_depth=mode.min_depth, tolerance=mode.tolerance, max_close=1.0)
    curl = dataclasses.replace(finger, per_joint=True)
    out: dict[str, Any] = {"hand": hand_name, "object": oid}
    rng = np.random.default_rng([0, zlib.crc32(hand.urdf_hash.encode()), zlib.crc32(oid.encode())])
    pts, nrm = obj.sample_surface(2048, seed=0)
    props = propose_wrist_poses(tester.scene, pts, nrm, n_prop, rng) if n_prop else None
    sets = {"reproduction": (T_stored, hand.flex_opened(q_stored) if len(q_stored) else q_stored)}
    if props is not None and len(props.T_object_wrist):
        sets["proposal"] = (props.T_object_wrist, props.q_open)
    for metric, (T, q_open) in sets.items():
        if not len(T):
            continue
        q_net = model.predict(hand, obj, T).q
        mid = np.tile(hand.mid_q, (len(T), 1))
        starts = {
            "KAL + finger decode": model.contact_refine(hand, obj, T, q_net, finger),
            "KAL + curl decode": model.contact_refine(hand, obj, T, q_net, curl),
            "mid + finger decode": model.contact_refine(hand, obj, T, mid, finger),
            "mid + curl decode": model.contact_refine(hand, obj, T, mid, curl),
            "KAL alone": q_net,
        }
        res = {m: [bool(tester.run(T[i], q[i]).success) for i in range(len(T))] for m, q in starts.items()}
        for name, q0 in (
            ("oracle (default pre-shape)", q_open),
            ("oracle from KAL's q", q_net),
            ("oracle from mid", mid),
        ):
            ok = []
            for i in range(len(T)):
                q, Ts, _ = close_hand(tester, T[i], q0[i])
                ok.append(bool(tester.run(Ts, q).success))
            res[name] = ok
        out[metric] = res
    return out


_MODELS: Any = None


def _models() -> Any:
    """(the shipped KAL with its calibrated decode, the same network decoded alone), loaded once."""
    global _MODELS
    if _MODELS is None:
        import torch

        from machagrasp.predict import DecodeMode, MachaGrasp

        torch.set_num_threads(1)
        alone = MachaGrasp.from_checkpoint(CKPT / "kal.safetensors")
        alone.use_decode(DecodeMode())
        _MODELS = (MachaGrasp.from_checkpoint(CKPT / "kal.safetensors"), alone)
    return _MODELS


def _tasks(n_stored: int, n_objects: int, n_prop: int) -> list[tuple[str, str, np.ndarray, np.ndarray, int]]:
    from machagrasp.data import load_grasps

    g = load_grasps([DATA / "unseen_real", DATA / "unseen_proc"])
    tasks = []
    for name in HANDS:
        h = g.hand_id(name)
        dof = g.hands[h]["dof"]
        idx = _even(np.flatnonzero(g.hand_index == h), n_stored)
        objects = list(dict.fromkeys(int(o) for o in g.object_index[g.hand_index == h]))
        propose_on = set(objects[:n_objects])
        for o in dict.fromkeys([*(int(x) for x in g.object_index[idx]), *propose_on]):
            sel = idx[g.object_index[idx] == o]
            tasks.append(
                (
                    name,
                    str(g.object_ids[o]),
                    g.T_object_wrist[sel],
                    g.q[sel, :dof],
                    n_prop if o in propose_on else 0,
                )
            )
    return tasks


def _noise_case(task: tuple[str, str, np.ndarray, np.ndarray, int]) -> list[list[float]]:
    """For each stored grasp (T, q) of one (hand, object): [MAE(new1, new2), MAE(new1, stored),
    MAE(new2, stored)] (rad, over the hand's DoF), where new1 and new2 are the engine's best-of-4 choice at T
    with two new seeds; NaN where a new choice holds nothing."""
    from machagrasp.data import best_of_preshapes, cached_object, candidate_preshapes
    from machagrasp.hand import cached_hand
    from machagrasp.sim import HoldTester

    hand_name, oid, T, q, seed = task
    hand = cached_hand(hand_name)
    tester = HoldTester(hand, cached_object(oid))
    q_open = hand.flex_opened(hand.mid_q)
    rows = []
    for i in range(len(T)):
        new = []
        for s in (1, 2):
            rng = np.random.default_rng([seed, s, zlib.crc32(oid.encode()), i])
            c = best_of_preshapes(tester, T[i], candidate_preshapes(hand, q_open, 4, rng, 0.8, 0.5))
            new.append(c.grasp.q if c.grasp.hold.success else None)

        def mae(a, b):
            return float("nan") if a is None or b is None else float(np.mean(np.abs(a - b)))

        rows.append([mae(new[0], new[1]), mae(new[0], q[i]), mae(new[1], q[i])])
    return rows


def _noise_tasks(n: int) -> list[tuple[str, str, np.ndarray, np.ndarray, int]]:
    from machagrasp.data import load_grasps, object_split

    g = load_grasps(DATA / "train")
    tasks = []
    for name in HANDS:
        h = g.hand_id(name)
        dof = g.hands[h]["dof"]
        val = np.array([object_split(str(o)) == "val" for o in g.object_ids])
        idx = _even(np.flatnonzero((g.hand_index == h) & val[g.object_index]), n // len(HANDS))
        for o in dict.fromkeys(int(x) for x in g.object_index[idx]):
            sel = idx[g.object_index[idx] == o]
            tasks.append((name, str(g.object_ids[o]), g.T_object_wrist[sel], g.q[sel, :dof], 7))
    return tasks


def _wilson(k: int, n: int) -> list[float]:
    from machagrasp.evaluation import wilson_interval

    lo, hi = wilson_interval(k, n)
    return [round(lo, 4), round(hi, 4)]


def main() -> None:
    from tqdm import tqdm

    from machagrasp.procs import map_unordered

    ap = argparse.ArgumentParser()
    ap.add_argument("out", type=Path)
    ap.add_argument("--stored", type=int, default=150)
    ap.add_argument("--objects", type=int, default=20)
    ap.add_argument("--proposals", type=int, default=20)
    ap.add_argument("--noise", type=int, default=200)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    units = []
    tasks = _tasks(args.stored, args.objects, args.proposals)
    for r in tqdm(map_unordered(_unit, tasks, args.workers), total=len(tasks), desc="decodes"):
        units.append(r)
    table: dict[str, Any] = {}
    for hand in HANDS:
        for metric in ("reproduction", "proposal"):
            for m in METHODS:
                ok = [x for u in units if u["hand"] == hand and metric in u for x in u[metric][m]]
                table.setdefault(hand, {}).setdefault(metric, {})[m] = {
                    "n": len(ok),
                    "successes": int(sum(ok)),
                    "rate": sum(ok) / max(len(ok), 1),
                    "ci95": _wilson(int(sum(ok)), len(ok)),
                }
    noise_rows: dict[str, list[list[float]]] = {}
    ntasks = _noise_tasks(args.noise) if args.noise else []
    for task, rows in zip(ntasks, map_unordered(_noise_case, ntasks, 1), strict=True):
        noise_rows.setdefault(task[0], []).extend(rows)
    noise = {
        h: {
            "cases": len(r),
            "both_stable": int(np.sum(np.isfinite(np.array(r)[:, 0]))) if r else 0,
            "mae_new_vs_new": float(np.nanmean(np.array(r)[:, 0])) if r else None,
            "mae_new_vs_stored": float(np.nanmean(np.array(r)[:, 1:])) if r else None,
        }
        for h, r in noise_rows.items()
    }
    args.out.write_text(
        json.dumps({"decodes": table, "label_noise": noise, "args": vars(args)}, indent=1, default=str)
    )
    for hand, by in table.items():
        for metric, ms in by.items():
            print(hand, metric, {m: f"{100 * v['rate']:.1f} % (n={v['n']})" for m, v in ms.items()})
    print(json.dumps(noise, indent=1))


if __name__ == "__main__":
    main()
