"""Probe: could the data engine store DRO-robust labels? At the wrist poses of stored unseen_real
grasps, close K pre-shapes (the data engine's draw), and count the poses where the stored grasp passes dro 2,
where some strict-stable candidate does, and how many strict-stable candidates there are. One-off; its figures are in README.md. Not a change to any data set.

python research/probes/dro_choice_probe.py PER_HAND K HAND[,HAND...]
"""

import sys

import numpy as np
from _sample import per_object

from machagrasp.data import candidate_preshapes, load_grasps
from machagrasp.hand import load_hand
from machagrasp.sim import HoldTester, close_hand, open_preshape

g = load_grasps("static_assets/data/unseen_real")
per_hand, k = int(sys.argv[1]), int(sys.argv[2])
for hname in sys.argv[3].split(","):
    hand = load_hand(hname)
    rng = np.random.default_rng(0)
    stored_dro, any_both, n_stable, poses = [], [], [], 0
    for obj, idx in per_object(g, hname, per_hand):
        tester = HoldTester(hand, obj)
        for j in idx:
            T, q = g.T_object_wrist[j], g.q[j, : hand.dof]
            stored_dro.append(tester.run(T, q, protocol="dro").success)
            both, stable = False, 0
            for q_open in candidate_preshapes(hand, open_preshape(hand, rng), k, rng, 0.8, 0.5):
                qc, Tc, _ = close_hand(tester, T, q_open)
                qc = np.clip(qc, hand.lower, hand.upper)
                if tester.run(Tc, qc).success:
                    stable += 1
                    both = both or tester.run(Tc, qc, protocol="dro").success
            any_both.append(both)
            n_stable.append(stable)
            poses += 1
    print(
        hname,
        "poses",
        poses,
        "| stored passes dro",
        np.mean(stored_dro).round(3),
        f"| some strict-stable candidate of {k} passes dro",
        np.mean(any_both).round(3),
        "| strict-stable candidates per pose (mean)",
        np.mean(n_stable).round(2),
        flush=True,
    )
