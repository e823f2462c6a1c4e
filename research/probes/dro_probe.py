"""Probe: what DRO's closing (dro 2: 25 % open -> 15 % closed, free object, no gravity) does to stored strict
grasps: how far the object travels while the hand closes, split by the verdict. One-off; its figures are in README.md."""

import sys

import mujoco
import numpy as np
from _sample import per_object

from machagrasp.data import load_grasps
from machagrasp.hand import load_hand
from machagrasp.sim import HoldTester
from machagrasp.sim._anchors import dro_start

g = load_grasps(sys.argv[1])
per_hand = int(sys.argv[2])
for hname in ["shadowhand", "allegro", "barrett"]:
    hand = load_hand(hname)
    moved, ok, reason = [], [], []
    for obj, idx in per_object(g, hname, per_hand):
        t = HoldTester(hand, obj)
        sc, cfg = t.scene_for("dro"), t.config_for("dro")
        for j in idx:
            T, q = g.T_object_wrist[j], g.q[j, : hand.dof]
            r = t.run(T, q, protocol="dro")
            ok.append(r.success)
            reason.append(r.reason)
            steps = dro_start(sc, T, q, cfg)
            p0 = sc.data.qpos[sc.object_qpos : sc.object_qpos + 3].copy()
            mujoco.mj_step(sc.model, sc.data, nstep=steps)
            moved.append(float(np.linalg.norm(sc.data.qpos[sc.object_qpos : sc.object_qpos + 3] - p0)))
    moved = np.array(moved) * 100
    ok = np.array(ok)
    nc = np.array([x == "no_contact" for x in reason])
    print(
        hname,
        "n",
        len(ok),
        "pass",
        ok.mean().round(3),
        "no_contact",
        int(nc.sum()),
        "| object travel while closing, median cm: pass",
        np.median(moved[ok]).round(1),
        "no_contact",
        (np.median(moved[nc]).round(1) if nc.any() else "-"),
        flush=True,
    )
