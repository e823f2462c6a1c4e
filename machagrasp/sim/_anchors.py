"""The anchors' hold tests, reproduced in MuJoCo so that our figures can stand beside theirs. Never a label.

``paper`` — the MachaGrasp authors' validator: the hand fixed at the wrist pose with start = target = ``q``
(no pre-shape, no squeeze), gravity 9.8 m/s^2 along the object frame's -y on the object only, 200 steps of
1/60 s; success = any hand-object contact remains at the end. No penetration check.

``dro`` — DRO-Grasp's validator: gravity off; start 25 % of the way from ``q`` toward the opening limits,
target 15 % of the way toward the closing limits, 100 steps of 0.01 s to close; then, from that state, a
push of 0.5 x the object's mass (0.5 m/s^2) along each of ±x, ±y, ±z for 1 s; success = the object moves
at most 2 cm in every direction. No rotation or penetration check.

:func:`~machagrasp.sim.protocol_config` holds their physics (friction, density, gains) and its mapping.
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..hand import HandModel
from ._config import SimConfig
from ._motion import pull_six_ways
from ._result import DIRECTION_NAMES, DIRECTIONS, HoldResult, Placement
from ._scene import Scene
from ._strict import Recorder


def run_paper(
    scene: Scene, T: np.ndarray, q: np.ndarray, placement: Placement, cfg: SimConfig, record: Recorder | None
) -> HoldResult:
    """The authors' check of ``q`` (D,) at ``T`` (4, 4). The scene's model carries the gravity."""
    m, d = scene.model, scene.data
    scene.reset()
    scene.set_wrist(T)
    scene.set_hand_q(q)
    scene.set_targets(q)
    mujoco.mj_forward(m, d)
    p0 = d.qpos[scene.object_qpos : scene.object_qpos + 3].copy()
    total = max(1, round(cfg.paper_steps * (1.0 / 60.0) / cfg.timestep))
    chunk = max(1, 4 * cfg.check_every)
    if record:
        record("gravity", 0.0)
    done = 0
    while done < total:
        n = min(chunk, total - done)
        mujoco.mj_step(m, d, nstep=n)
        done += n
        if record:
            record("gravity", d.time)
    finite = bool(np.all(np.isfinite(d.qpos)))
    moved = float(np.linalg.norm(d.qpos[scene.object_qpos : scene.object_qpos + 3] - p0))
    contacts = scene.penetrations()[2] if finite else 0
    ok = finite and contacts > 0
    reason = "ok" if ok else ("unstable" if not finite else "dropped")
    return HoldResult(
        ok,
        reason,
        "paper",
        np.array([moved]),
        np.array([np.nan]),
        placement.penetration,
        placement.self_penetration,
        contacts,
        scene.hand_q(),
        done,
        None if ok else "gravity",
    )


def dro_targets(hand: HandModel, q: np.ndarray, cfg: SimConfig) -> tuple[np.ndarray, np.ndarray]:
    """(start (D,), target (D,)): ``dro_open`` of the way toward the opening limits and ``dro_close`` toward
    the closing limits; joints without a closing direction (spread, wrist) stay at ``q``."""
    c = hand.closing_direction
    open_limit = np.where(c > 0, hand.lower, np.where(c < 0, hand.upper, q))
    close_limit = np.where(c > 0, hand.upper, np.where(c < 0, hand.lower, q))
    return q + cfg.dro_open * (open_limit - q), q + cfg.dro_close * (close_limit - q)


def run_dro(
    scene: Scene, T: np.ndarray, q: np.ndarray, placement: Placement, cfg: SimConfig, record: Recorder | None
) -> HoldResult:
    """DRO-Grasp's check of ``q`` (D,) at ``T`` (4, 4)."""
    m, d = scene.model, scene.data
    q_start, q_target = dro_targets(scene.hand, q, cfg)
    scene.reset()
    scene.set_wrist(T)
    scene.set_hand_q(q_start)
    scene.set_targets(q_target)
    mujoco.mj_forward(m, d)
    if record:
        record("close", 0.0)
    steps = max(1, round(cfg.dro_close_steps * cfg.dro_step / cfg.timestep))
    mujoco.mj_step(m, d, nstep=steps)
    if record:
        record("close", d.time)
    if not np.all(np.isfinite(d.qpos)):
        return placement.failed("dro", "unstable", steps=steps)
    contacts = scene.penetrations()[2]
    settled = scene.hand_q()
    if contacts == 0:
        return placement.failed("dro", "no_contact", settled_q=settled, steps=steps)
    t0 = d.time
    on_pull = (lambda i: record(DIRECTION_NAMES[i], d.time - t0)) if record else None
    pulls = pull_six_ways(scene, cfg, DIRECTIONS, on_pull)
    ok = pulls.failed is None
    if ok:
        reason = "ok"
    elif pulls.unstable:
        reason = "unstable"
    else:
        reason = "slip" if scene.penetrations()[2] > 0 else "dropped"
    return HoldResult(
        ok,
        reason,
        "dro",
        pulls.translation,
        pulls.rotation_deg,
        placement.penetration,
        placement.self_penetration,
        contacts,
        settled,
        steps + pulls.steps,
        None if ok else DIRECTION_NAMES[pulls.failed],  # type: ignore[index]
    )
