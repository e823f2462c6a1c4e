"""Does a checkpoint's articulation depend on how a URDF writes its joints' signs?

For procedural row hands with a thumb opposition joint, the same hand is written twice: plainly, and with
each movable joint reversed with chance 0.5 (``generate_hand(seed, reverse_share=0.5)``: axis negated, limits
``[lo, hi]`` as ``[-hi, -lo]``, mimic couplings rewritten; the same hand and motions), keeping the hands whose
opposition joint is among the reversed. At 4 evaluation proposals on a box, each checkpoint's network alone
(no decode) predicts q for both writings; the reversed writing's q is mapped back (reversed DoF negated) and
compared with the plain one's. A checkpoint that is indifferent to the writing gives the same physical q.

    python research/sign_convention/probe.py OUT.json kal multihand_kal [PATH.safetensors ...] --hands 20
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from machagrasp.hand import load_hand_from_string
from machagrasp.hand.procedural import generate_hand
from machagrasp.objects import load_object
from machagrasp.paths import static_assets
from machagrasp.predict import DecodeMode, MachaGrasp
from machagrasp.sim import HoldTester, evaluation_proposals


def pairs(n: int) -> list[tuple[int, str, str, set[str]]]:
    out = []
    for seed in range(2000):
        plain = generate_hand(seed)
        if plain.layout != "row" or "_opp_joint" not in plain.urdf:
            continue
        rev = generate_hand(seed, reverse_share=0.5)
        flipped = set(rev.reversed_joints)
        if any("_opp_" in j for j in flipped):
            out.append((seed, plain.urdf, rev.urdf, flipped))
        if len(out) == n:
            break
    return out


def measure(checkpoint: str, hand_pairs: list, obj) -> dict:
    path = (
        Path(checkpoint)
        if checkpoint.endswith(".safetensors")
        else static_assets() / "checkpoints" / f"{checkpoint}.safetensors"
    )
    model = MachaGrasp.from_checkpoint(path)
    model.use_decode(DecodeMode())
    all_err, opp_err, pinned = [], [], {"plain": [], "reversed": []}
    for _, plain_urdf, rev_urdf, flipped in hand_pairs:
        plain = load_hand_from_string(plain_urdf, source="plain.urdf")
        rev = load_hand_from_string(rev_urdf, source="reversed.urdf")
        props, _ = evaluation_proposals(HoldTester(plain, obj).scene, obj, "box", 4, 0)
        T = props.T_object_wrist
        if not len(T):
            continue
        sign = np.array([-1.0 if n in flipped else 1.0 for n in plain.dof_names])
        opp = [i for i, n in enumerate(plain.dof_names) if "_opp_" in n]
        q_plain, q_rev = model.predict(plain, obj, T).q, model.predict(rev, obj, T).q
        span = plain.upper - plain.lower
        all_err.append(float(np.mean(np.abs(q_plain - q_rev * sign))))
        opp_err.extend((np.abs(q_plain - q_rev * sign)[:, opp] / span[opp]).ravel().tolist())
        for key, hand, q in (("plain", plain, q_plain), ("reversed", rev, q_rev)):
            lo, hi = hand.lower[opp], hand.upper[opp]
            pinned[key].append(float(np.mean(np.minimum(q[:, opp] - lo, hi - q[:, opp]) < 0.05 * (hi - lo))))
    return {
        "hands": len(all_err),
        "mean_abs_dq_rad": round(float(np.mean(all_err)), 4),
        "opposition_dq_over_range_mean": round(float(np.mean(opp_err)), 4),
        "opposition_dq_over_range_max": round(float(np.max(opp_err)), 4),
        "opposition_within_5pc_of_a_limit": {k: round(float(np.mean(v)), 4) for k, v in pinned.items()},
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument(
        "checkpoints", nargs="+", help="stems in static_assets/checkpoints, or .safetensors paths"
    )
    ap.add_argument("--hands", type=int, default=20)
    args = ap.parse_args()
    hand_pairs = pairs(args.hands)
    obj = load_object("box")
    results = {
        "hand_seeds": [p[0] for p in hand_pairs],
        **{c: measure(c, hand_pairs, obj) for c in args.checkpoints},
    }
    with open(args.out, "w") as f:
        json.dump(results, f, indent=1)
    print(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
