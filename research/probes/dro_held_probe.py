"""Probe: is the free closing all that fails stored strict grasps under DRO's check (dro 2)? Runs each
grasp as dro 2 and again with the object held still while the hand closes (as strict 2 does), released at once
for DRO's pushes and verdict. One-off; its figures are in README.md.

python research/probes/dro_held_probe.py PER_HAND HAND[,HAND...]   (on static_assets/data/unseen_real)
"""

import sys

import mujoco
import numpy as np
from _sample import per_object

from machagrasp.data import load_grasps
from machagrasp.hand import load_hand
from machagrasp.sim import HoldTester
from machagrasp.sim._anchors import _dro_pushes, dro_start

g = load_grasps("static_assets/data/unseen_real")
for hname in sys.argv[2].split(","):
    hand = load_hand(hname)
    free, held = [], []
    for obj, idx in per_object(g, hname, int(sys.argv[1])):
        t = HoldTester(hand, obj)
        sc, cfg = t.scene_for("dro"), t.config_for("dro")
        for j in idx:
            T, q = g.T_object_wrist[j], g.q[j, : hand.dof]
            free.append(t.run(T, q, protocol="dro").success)
            steps = dro_start(sc, T, q, cfg)
            sc.hold_object(True)
            mujoco.mj_step(sc.model, sc.data, nstep=steps)
            sc.hold_object(False)
            moved, _ = _dro_pushes(sc, cfg, None)
            held.append(bool(np.isfinite(moved).all() and moved[-1] <= cfg.max_translation))
    free_a, held_a = np.array(free), np.array(held)
    print(
        hname,
        "n",
        len(free_a),
        "dro 2 (free closing)",
        free_a.mean().round(3),
        "| object held while closing, released for the pushes",
        held_a.mean().round(3),
        flush=True,
    )
