"""Probe: the anchors' checks with MuJoCo's noslip solver off and at several iteration counts, on
stored strict grasps (paper 3 and dro 2 run it at 10). One-off; its figures are in README.md.

python research/probes/noslip_probe.py DATA PER_HAND PROTOCOL ITERS[,ITERS...] [HAND,HAND...]
e.g. python research/probes/noslip_probe.py static_assets/data/unseen_real 80 paper 0,5,10,20
"""

import sys
import time

import numpy as np
from _sample import per_object

from machagrasp.data import load_grasps
from machagrasp.hand import load_hand
from machagrasp.sim import DroConfig, HoldTester, PaperConfig, SimConfig

g = load_grasps(sys.argv[1])
per_hand, protocol = int(sys.argv[2]), sys.argv[3]
iterations = [int(k) for k in sys.argv[4].split(",")]
hands = sys.argv[5].split(",") if len(sys.argv) > 5 else ["shadowhand", "allegro", "barrett", "robotiq3f"]
for hname in hands:
    hand = load_hand(hname)
    configs = {
        k: SimConfig(paper=PaperConfig(noslip_iterations=k), dro=DroConfig(noslip_iterations=k))
        for k in iterations
    }
    passed: dict[int, list[bool]] = {k: [] for k in iterations}
    seconds = dict.fromkeys(iterations, 0.0)
    reasons: dict[int, dict[str, int]] = {k: {} for k in iterations}
    for obj, idx in per_object(g, hname, per_hand):
        testers = {k: HoldTester(hand, obj, c) for k, c in configs.items()}
        for j in idx:
            T, q = g.T_object_wrist[j], g.q[j, : hand.dof]
            for k, tester in testers.items():
                t0 = time.perf_counter()
                r = tester.run(T, q, protocol=protocol)  # type: ignore[arg-type]
                seconds[k] += time.perf_counter() - t0
                passed[k].append(r.success)
                reasons[k][r.reason] = reasons[k].get(r.reason, 0) + 1
    for k in iterations:
        n = len(passed[k])
        print(
            hname,
            protocol,
            "noslip",
            k,
            "n",
            n,
            "pass",
            np.mean(passed[k]).round(3),
            "s/grasp",
            round(seconds[k] / n, 3),
            reasons[k],
            flush=True,
        )
