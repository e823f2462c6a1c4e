"""A behaviour snapshot of the library through its public API, for checking that a refactor changes nothing.

    python research/behaviour_check/snapshot.py OUT.json [--per-hand 20]

For every shipped data set it hold-tests an even sample of each hand's stored stable grasps (of at most
four hands, evenly, per set) under every protocol and records each result field by field; for every shipped grasp checkpoint it records the network's
and the decode's articulation at a few stored wrist poses; and for every bundled hand the closing oracle's
grasp at a few naive wrist proposals. Run it from two checkouts (``PYTHONPATH=CHECKOUT``) and compare the two
files with ``compare.py``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

import machagrasp
from machagrasp.data import load_grasps
from machagrasp.hand import load_hand
from machagrasp.objects import object_from_id
from machagrasp.predict import MachaGrasp
from machagrasp.sim import PROTOCOLS, HoldTester, oracle_grasp, propose_wrist_poses

ROOT = Path(machagrasp.__file__).resolve().parents[1]
"""The checkout whose package runs (``PYTHONPATH`` picks it); its shipped data and checkpoints are used."""
DATA = ROOT / "static_assets" / "data"
CKPT = ROOT / "static_assets" / "checkpoints"


def _even(idx: np.ndarray, n: int) -> np.ndarray:
    if len(idx) <= n:
        return idx
    return idx[np.round(np.linspace(0, len(idx) - 1, n)).astype(int)]


def _result(res) -> dict:
    def arr(x):
        return None if x is None else np.asarray(x, dtype=np.float64).round(12).tolist()

    return {
        "success": bool(res.success),
        "reason": res.reason,
        "protocol": res.protocol,
        "protocol_version": int(res.protocol_version),
        "translation": arr(res.translation),
        "rotation_deg": arr(res.rotation_deg),
        "penetration": round(float(res.penetration), 12),
        "self_penetration": round(float(res.self_penetration), 12),
        "contact_count": int(res.contact_count),
        "settled_q": arr(res.settled_q),
        "steps": int(res.steps),
        "failed_direction": res.failed_direction,
    }


def _scored(data: Path) -> bool:
    """A scored-decode set (``machagrasp synth-scored``): candidates, not stored grasps to replay."""
    return "schema" in json.loads((data / "manifest.json").read_text())


HANDS_PER_SET = 4
"""A set of more hands (the any-hand set) is sampled at this many, evenly: every set of the bundled hands whole."""


def _sample(data: Path, per_hand: int):
    g = load_grasps(data)
    for h in _even(np.arange(len(g.hands)), HANDS_PER_SET):
        entry = g.hands[int(h)]
        idx = _even(np.nonzero((g.hand_index == h) & g.success)[0], per_hand)
        yield entry, g, idx


def hold_tests(per_hand: int) -> dict:
    out: dict = {}
    for data in sorted(p for p in DATA.iterdir() if p.is_dir() and not _scored(p)):
        rows = []
        for entry, g, idx in _sample(data, per_hand):
            hand = load_hand(entry["spec"])
            testers: dict[str, HoldTester] = {}
            for i in idx:
                oid = str(g.object_ids[g.object_index[i]])
                if oid not in testers:
                    testers[oid] = HoldTester(hand, object_from_id(oid))
                T, q = g.T_object_wrist[i], g.q[i, : hand.dof]
                for p in PROTOCOLS:
                    rows.append(
                        {
                            "hand": entry["name"],
                            "grasp": int(i),
                            **_result(testers[oid].run(T, q, protocol=p)),
                        }
                    )
        out[data.name] = rows
        print(f"hold tests: {data.name} {len(rows)}", flush=True)
    return out


def predictions(per_hand: int) -> dict:
    out: dict = {}
    g = load_grasps(DATA / "unseen_real")
    for ckpt in sorted(CKPT.glob("*.safetensors")):
        if ckpt.stem == "pointnet_ae":
            continue
        model = MachaGrasp.from_checkpoint(ckpt)
        rows = []
        for h, entry in enumerate(g.hands):
            hand = load_hand(entry["spec"])
            idx = _even(np.nonzero(g.hand_index == h)[0], per_hand // 4)
            for o in dict.fromkeys(int(x) for x in g.object_index[idx]):
                sel = idx[g.object_index[idx] == o]
                obj = object_from_id(str(g.object_ids[o]))
                pred = model.predict(hand, obj, g.T_object_wrist[sel])
                rows.append(
                    {"hand": entry["name"], "grasps": sel.tolist(), "q": np.round(pred.q, 6).tolist()}
                )
        out[ckpt.stem] = rows
        print(f"predictions: {ckpt.stem}", flush=True)
    return out


def oracle(n: int) -> dict:
    from machagrasp.hand import bundled_hands
    from machagrasp.objects import procedural

    out: dict = {}
    obj = procedural.generate("box", 3)
    pts, nrm = obj.sample_surface(1024, 0)
    for name in sorted(bundled_hands()):
        tester = HoldTester(load_hand(name), obj)
        props = propose_wrist_poses(tester.scene, pts, nrm, n, np.random.default_rng(0))
        rows = []
        for T, q_open in zip(props.T_object_wrist, props.q_open, strict=True):
            grasp = oracle_grasp(tester, T, q_open)
            rows.append(
                {
                    "T": np.round(grasp.T_object_wrist, 9).tolist(),
                    "q": np.round(grasp.q, 9).tolist(),
                    **_result(grasp.hold),
                }
            )
        out[name] = {"proposals": np.round(props.T_object_wrist, 9).tolist(), "grasps": rows}
        print(f"oracle: {name}", flush=True)
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("out", type=Path)
    ap.add_argument("--per-hand", type=int, default=20)
    args = ap.parse_args()
    snap = {"hold": hold_tests(args.per_hand), "predict": predictions(args.per_hand), "oracle": oracle(6)}
    args.out.write_text(json.dumps(snap, indent=0, sort_keys=True))


if __name__ == "__main__":
    main()
