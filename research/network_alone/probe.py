"""The network alone (no decode, opening margin 0), strict, at the stored wrist poses of the unseen test sets:
does a penetration and contact term in training make articulations that hold before the decode?

    python research/network_alone/probe.py OUT.json NAME=CHECKPOINT [NAME=CHECKPOINT ...] [--stored 150]

Per training hand, at ``--stored`` stored grasps' wrist poses spread evenly over ``unseen_real`` +
``unseen_proc`` (as ``evaluate`` picks them), for each checkpoint: the strict success of its first hypothesis
alone and, for a network with several hypotheses, of the hypothesis its success score rates best (when it has
one) and of the hypothesis nearest the stored grasp (the WTA oracle: what the set covers); and the hand-object
penetration (mm) at placement, median over the poses, of the first hypothesis.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

DATA = Path("static_assets/data")
HANDS = ("shadowhand", "allegro", "barrett")
_MODELS: dict[str, Any] = {}


def _model(path: str) -> Any:
    """(the network decoded alone, the same network with its calibrated decode for the score), loaded once."""
    if path not in _MODELS:
        import torch

        from machagrasp.predict import DecodeMode, MachaGrasp

        torch.set_num_threads(1)
        m = MachaGrasp.from_checkpoint(path)
        m.use_decode(DecodeMode())
        _MODELS[path] = (m, MachaGrasp.from_checkpoint(path))
    return _MODELS[path]


def _unit(task: tuple[str, str, np.ndarray, np.ndarray, dict[str, str]]) -> dict[str, Any]:
    from machagrasp.data import cached_object
    from machagrasp.hand import cached_hand
    from machagrasp.sim import HoldTester, placement

    hand_name, oid, T, q_stored, ckpts = task
    hand, obj = cached_hand(hand_name), cached_object(oid)
    tester = HoldTester(hand, obj)
    out: dict[str, Any] = {"hand": hand_name, "object": oid}
    for name, path in ckpts.items():
        m, calibrated = _model(path)
        a = m.amplitude_hypotheses(hand, obj, T)  # (n, H, K)
        n, H = a.shape[:2]
        q_all = np.asarray(m.decode(hand, a.reshape(n * H, -1))).reshape(n, H, -1)
        picks = {"first": np.zeros(n, dtype=int)}
        if H > 1:
            err = np.abs(q_all - q_stored[:, None]).mean(axis=2)
            picks["nearest the stored grasp"] = err.argmin(axis=1)
            if m.net.score is not None:
                from machagrasp.selection import score_hypotheses

                s = score_hypotheses(calibrated, hand, obj, T)
                # the score rates decoded candidates; here it picks which raw hypothesis to keep
                picks["score's best"] = s.best
        res: dict[str, Any] = {}
        for pick, idx in picks.items():
            q = q_all[np.arange(n), idx]
            res[pick] = [bool(tester.run(T[i], q[i]).success) for i in range(n)]
        q0 = q_all[:, 0]
        res["penetration_mm"] = [
            1000.0 * float(placement(tester.scene, T[i], q0[i]).penetration) for i in range(n)
        ]
        out[name] = res
    return out


def _tasks(
    n_stored: int, ckpts: dict[str, str]
) -> list[tuple[str, str, np.ndarray, np.ndarray, dict[str, str]]]:
    from machagrasp.data import load_grasps

    g = load_grasps([DATA / "unseen_real", DATA / "unseen_proc"])
    tasks = []
    for name in HANDS:
        h = g.hand_id(name)
        dof = g.hands[h]["dof"]
        idx = np.flatnonzero(g.hand_index == h)
        if len(idx) > n_stored:
            idx = idx[np.linspace(0, len(idx) - 1, n_stored).round().astype(int)]
        for o in dict.fromkeys(int(x) for x in g.object_index[idx]):
            sel = idx[g.object_index[idx] == o]
            tasks.append((name, str(g.object_ids[o]), g.T_object_wrist[sel], g.q[sel, :dof], ckpts))
    return tasks


def main() -> None:
    from tqdm import tqdm

    from machagrasp.evaluation import wilson_interval
    from machagrasp.procs import map_unordered

    ap = argparse.ArgumentParser()
    ap.add_argument("out", type=Path)
    ap.add_argument("checkpoints", nargs="+", help="NAME=PATH")
    ap.add_argument("--stored", type=int, default=150)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    ckpts = dict(c.split("=", 1) for c in args.checkpoints)
    tasks = _tasks(args.stored, ckpts)
    units = list(tqdm(map_unordered(_unit, tasks, args.workers), total=len(tasks), desc="network alone"))
    table: dict[str, Any] = {}
    for hand in HANDS:
        for name in ckpts:
            rows = [u[name] for u in units if u["hand"] == hand]
            entry: dict[str, Any] = {}
            for pick in rows[0]:
                xs = [x for r in rows for x in r[pick]]
                if pick == "penetration_mm":
                    entry["median_penetration_mm"] = round(float(np.median(xs)), 2)
                    continue
                k, n = int(sum(xs)), len(xs)
                lo, hi = wilson_interval(k, n)
                entry[pick] = {"n": n, "successes": k, "rate": k / n, "ci95": [round(lo, 4), round(hi, 4)]}
            table.setdefault(hand, {})[name] = entry
    args.out.write_text(json.dumps({"network_alone": table, "args": vars(args)}, indent=1, default=str))
    for hand, by in table.items():
        for name, e in by.items():
            rates = {p: f"{100 * v['rate']:.1f} %" for p, v in e.items() if isinstance(v, dict)}
            print(f"{hand:11s} {name:10s} {rates} median penetration {e['median_penetration_mm']} mm")


if __name__ == "__main__":
    main()
