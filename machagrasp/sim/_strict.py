"""The strict hold test, the label of every MachaGrasp data set (protocol version in ``PROTOCOL_VERSIONS``).

1. Place the hand at ``q`` kinematically; hand-object penetration over 5 mm fails (``penetration``), so does
   hand self-penetration (``self_collision``).
2. Start from a pre-shape opened by 20 % of each flex joint's range and ramp the position targets to ``q``
   plus a squeeze of 10 % of the range along the closing direction (spread and wrist joints go straight to
   ``q``), then settle, the object held still meanwhile as a table would hold it; then it is released and
   slides for 0.1 s, against a fading damping, into the balance of the finger forces.
3. From that state, for each of ±x, ±y, ±z: reset to it and pull the object with m·g for 1 s. Success: in
   every direction the object moves < 2 cm and turns < 15° relative to the palm.
"""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np

from ..hand import HandModel
from ._config import StrictConfig
from ._motion import Motion, pull_six_ways, watch
from ._result import DIRECTION_NAMES, DIRECTIONS, HoldResult, Placement
from ._scene import Scene

Recorder = Callable[[str, float], None]
"""``record(phase, time)``: append a playback frame of the scene's current state."""


def strict_targets(hand: HandModel, q: np.ndarray, cfg: StrictConfig) -> tuple[np.ndarray, np.ndarray]:
    """(pre-shape (D,), final targets (D,)): opened by ``preshape_open`` and squeezed by ``squeeze`` of each
    joint's range along its closing direction, within the limits."""
    span = hand.upper - hand.lower
    q_pre = np.clip(q - cfg.preshape_open * span * hand.closing_direction, hand.lower, hand.upper)
    q_tgt = np.clip(q + cfg.squeeze * span * hand.closing_direction, hand.lower, hand.upper)
    return q_pre, q_tgt


def close_onto_object(
    scene: Scene,
    T: np.ndarray,
    q_pre: np.ndarray,
    q_tgt: np.ndarray,
    cfg: StrictConfig,
    record: Recorder | None,
) -> int:
    """Ramp the targets from ``q_pre`` to ``q_tgt`` over ``close_time`` and settle, the object held still;
    returns the steps taken. The object stays held afterwards (the caller releases it)."""
    m, d = scene.model, scene.data
    scene.reset()
    scene.hold_object(True)
    scene.set_wrist(T)
    scene.set_hand_q(q_pre)
    scene.set_targets(q_pre)
    mujoco.mj_forward(m, d)
    if record:
        record("close", 0.0)
    n_close = max(1, round(cfg.close_time / cfg.timestep))
    n_settle = max(1, round(cfg.settle_time / cfg.timestep))
    for k in range(n_close):
        scene.set_targets(q_pre + (q_tgt - q_pre) * ((k + 1) / n_close))
        mujoco.mj_step(m, d)
        if record and k % cfg.check_every == 0:
            record("close", d.time)
    mujoco.mj_step(m, d, nstep=n_settle)
    if record:
        record("close", d.time)
    return n_close + n_settle


def run_strict(
    scene: Scene,
    T: np.ndarray,
    q: np.ndarray,
    placement: Placement,
    cfg: StrictConfig,
    record: Recorder | None,
) -> HoldResult:
    """The strict test of ``q`` (D,) at ``T`` (4, 4), after the kinematic ``placement``."""
    if placement.penetration > cfg.penetration_limit:
        return placement.failed("strict", "penetration")
    if placement.self_penetration > cfg.self_penetration_limit:
        return placement.failed("strict", "self_collision")

    q_pre, q_tgt = strict_targets(scene.hand, q, cfg)
    steps = close_onto_object(scene, T, q_pre, q_tgt, cfg, record)
    if not np.all(np.isfinite(scene.data.qpos)):
        return placement.failed("strict", "unstable", steps=steps)
    contacts = scene.penetrations()[2]
    settled = scene.hand_q()
    if contacts == 0:
        return placement.failed("strict", "no_contact", settled_q=settled, steps=steps)

    def verdict(ok: bool, reason: str, trans, rot, failed: str | None = None) -> HoldResult:
        p = placement
        return HoldResult(
            ok,
            reason,
            "strict",
            trans,
            rot,
            p.penetration,
            p.self_penetration,
            contacts,
            settled,
            steps,
            failed,
        )

    motion = release(scene, cfg, record)
    steps += motion.steps
    if motion.unstable:
        nan6 = np.full(6, np.nan)
        return verdict(False, "unstable", nan6, nan6.copy(), "release")

    t0 = scene.data.time
    on_pull = (lambda i: record(DIRECTION_NAMES[i], scene.data.time - t0)) if record else None
    pulls = pull_six_ways(scene, cfg, DIRECTIONS, on_pull)
    steps += pulls.steps
    if pulls.failed is None:
        return verdict(True, "ok", pulls.translation, pulls.rotation_deg)
    reason = "unstable" if pulls.unstable else _slip_or_drop(scene)
    return verdict(False, reason, pulls.translation, pulls.rotation_deg, DIRECTION_NAMES[pulls.failed])


def release(scene: Scene, cfg: StrictConfig, record: Recorder | None) -> Motion:
    """Let go of the held object and let it settle for ``release_time`` against a fading damping
    (``release_tau``); returns its motion relative to the palm meanwhile."""
    m, d = scene.model, scene.data
    scene.hold_object(False)
    n_release = max(1, round(cfg.release_time / cfg.timestep))
    dofs = slice(scene.object_dof, scene.object_dof + 6)
    saved = m.dof_damping[dofs].copy()
    if cfg.release_tau is not None:
        body = scene.object_body
        full = np.concatenate([np.full(3, m.body_mass[body]), m.body_inertia[body]]) / cfg.release_tau
    chunk = max(1, cfg.check_every)
    done, worst = 0, Motion(0.0, 0.0, 0, False)
    reference = scene.object_pose_in_palm()
    try:
        while done < n_release:
            if cfg.release_tau is not None:
                m.dof_damping[dofs] = full * max(0.0, 1.0 - done / n_release)
            n = min(chunk, n_release - done)
            motion = watch(scene, cfg, n, early_success=False, reference=reference)
            done += motion.steps
            worst = Motion(
                max(worst.translation, motion.translation),
                max(worst.rotation_deg, motion.rotation_deg),
                done,
                worst.crossed or motion.crossed,
            )
            if record:
                record("release", d.time)
            if motion.unstable:
                break
    finally:
        m.dof_damping[dofs] = saved
    return worst


def _slip_or_drop(scene: Scene) -> str:
    """``slip`` if the object still touches the hand, else ``dropped``."""
    return "slip" if scene.penetrations()[2] > 0 else "dropped"
