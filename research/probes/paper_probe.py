"""Probe: how the paper check's verdict on stored strict grasps depends on its duration, and where
gravity points relative to the palm in the failures. One-off; its figures are in README.md."""

import sys

import numpy as np
from _sample import per_object

from machagrasp.data import load_grasps
from machagrasp.hand import load_hand
from machagrasp.sim import HoldTester, PaperConfig, SimConfig

g = load_grasps(sys.argv[1])
per_hand = int(sys.argv[2])
for hname in ["shadowhand", "allegro", "barrett"]:
    hand = load_hand(hname)
    res = {s: [] for s in (24, 200)}
    cos = []
    for obj, idx in per_object(g, hname, per_hand):
        testers = {s: HoldTester(hand, obj, SimConfig(paper=PaperConfig(steps=s))) for s in res}
        for j in idx:
            T, q = g.T_object_wrist[j], g.q[j, : hand.dof]
            for s, t in testers.items():
                res[s].append(t.run(T, q, protocol="paper").success)
            # gravity (object frame -y) against the wrist's approach axis (wrist z in the object frame)
            cos.append(float(-T[1, 2]))
    cos = np.array(cos)
    ok200 = np.array(res[200])
    ok24 = np.array(res[24])
    print(
        hname,
        "n",
        len(ok200),
        "0.4 s:",
        ok24.mean().round(3),
        "3.33 s:",
        ok200.mean().round(3),
        "| cos(gravity, approach) mean: pass",
        cos[ok200].mean().round(2),
        "fail",
        cos[~ok200].mean().round(2),
        "| pass rate when gravity points along the approach (cos>0.3):",
        ok200[cos > 0.3].mean().round(2),
        "against it (cos<-0.3):",
        ok200[cos < -0.3].mean().round(2),
        flush=True,
    )
