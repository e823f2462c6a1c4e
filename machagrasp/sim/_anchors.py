"""The anchors' hold tests, reproduced in MuJoCo so that our figures can stand beside theirs. Never a label.

``paper`` — the MachaGrasp authors' validator: the hand fixed at the wrist pose with start = target = ``q``
(no pre-shape, no squeeze), gravity 9.8 m/s^2 along the object frame's -y on the object only, 200 steps of
1/60 s; success = any hand-object contact remains at the end. No penetration check.

``dro`` — DRO-Grasp's validator: gravity off; each finger joint closes the way that turns its link toward
the object's origin (their controller); start 25 % of the way from ``q`` toward the opening limits, target
15 % of the way toward the closing limits, 100 steps of 0.01 s to close; then, without a reset, a push of
0.5 x the object's mass (0.5 m/s^2) along +x, +y, +z, -x, -y, -z in turn, 1 s each; success = the object
ends at most 2 cm from where the pushes began. No rotation, contact or penetration check.

:class:`~machagrasp.sim.PaperConfig` and :class:`~machagrasp.sim.DroConfig` hold their physics (friction,
density, gains) and its mapping.
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..hand import HandModel
from ._config import DroConfig, PaperConfig
from ._result import DIRECTION_NAMES, DIRECTIONS, DRO_PUSH_ORDER, HoldResult, Placement
from ._scene import Scene
from ._strict import Recorder


def run_paper(
    scene: Scene,
    T: np.ndarray,
    q: np.ndarray,
    placement: Placement,
    cfg: PaperConfig,
    record: Recorder | None,
) -> HoldResult:
    """The authors' check of ``q`` (D,) at ``T`` (4, 4). The scene's model carries the gravity."""
    m, d = scene.model, scene.data
    scene.reset()
    scene.set_wrist(T)
    scene.set_hand_q(q)
    scene.set_targets(q)
    mujoco.mj_forward(m, d)
    p0 = d.qpos[scene.object_qpos : scene.object_qpos + 3].copy()
    total = max(1, round(cfg.steps * cfg.step / cfg.timestep))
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


def dro_closing(scene: Scene, T: np.ndarray, q: np.ndarray) -> np.ndarray:
    """(D,) +1 / -1 / 0: which way each joint closes at this grasp, DRO-Grasp's way: the direction that turns
    the joint's link toward the object's origin. With the hand placed at ``T`` (4, 4) and ``q`` (D,), the
    link direction is from the joint's anchor to the next joint on its finger (the fingertip for the last),
    and the joint closes toward its upper limit where ``(axis x link) . (origin - anchor) >= 0``. Joints off
    the fingers, spread joints and prismatic joints keep the hand's fixed ``closing_direction`` (DRO lists
    its hands' abduction joints by hand and holds them)."""
    hand, m, d = scene.hand, scene.model, scene.data
    scene.set_wrist(T)
    scene.set_hand_q(q)
    mujoco.mj_kinematics(m, d)
    out = hand.closing_direction.astype(np.float64).copy()
    for tip, tip_point, chain in zip(hand.fingertips, hand.tip_points, hand.finger_dofs, strict=True):
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"h_{tip}")
        tip_world = d.xpos[b] + d.xmat[b].reshape(3, 3) @ tip_point
        joints = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, hand.dof_names[i]) for i in chain]
        for k, (i, j) in enumerate(zip(chain, joints, strict=True)):
            if hand.roles[i] != "flex" or m.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
                continue
            anchor = d.xanchor[j]
            distal = d.xanchor[joints[k + 1]] if k + 1 < len(joints) else tip_world
            normal = np.cross(d.xaxis[j], distal - anchor)
            out[i] = 1.0 if float(normal @ (-anchor)) >= 0.0 else -1.0
    return out


def dro_targets(
    hand: HandModel, q: np.ndarray, cfg: DroConfig, closing: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """(start (D,), target (D,)): ``open`` of the way toward the opening limits and ``close`` toward
    the closing limits, along ``closing`` (D,) (default: the hand's fixed ``closing_direction``); joints
    without a closing direction (spread, wrist) stay at ``q``."""
    c = hand.closing_direction if closing is None else closing
    open_limit = np.where(c > 0, hand.lower, np.where(c < 0, hand.upper, q))
    close_limit = np.where(c > 0, hand.upper, np.where(c < 0, hand.lower, q))
    return q + cfg.open * (open_limit - q), q + cfg.close * (close_limit - q)


def dro_start(scene: Scene, T: np.ndarray, q: np.ndarray, cfg: DroConfig) -> int:
    """Put the scene in DRO's start state for ``q`` (D,) at ``T`` (4, 4): the hand at the opened start,
    aimed at the closing target, the object free at rest. Returns the physics steps of DRO's closing."""
    scene.reset()
    q_start, q_target = dro_targets(scene.hand, q, cfg, dro_closing(scene, T, q))
    scene.set_wrist(T)
    scene.set_hand_q(q_start)
    scene.set_targets(q_target)
    mujoco.mj_forward(scene.model, scene.data)
    return max(1, round(cfg.close_steps * cfg.step / cfg.timestep))


def run_dro(
    scene: Scene, T: np.ndarray, q: np.ndarray, placement: Placement, cfg: DroConfig, record: Recorder | None
) -> HoldResult:
    """DRO-Grasp's check of ``q`` (D,) at ``T`` (4, 4)."""
    m, d = scene.model, scene.data
    steps = dro_start(scene, T, q, cfg)
    if record:
        record("close", 0.0)
    mujoco.mj_step(m, d, nstep=steps)
    if record:
        record("close", d.time)
    if not np.all(np.isfinite(d.qpos)):
        return placement.failed("dro", "unstable", steps=steps)
    contacts = scene.penetrations()[2]
    settled = scene.hand_q()
    moved, pushed = _dro_pushes(scene, cfg, record)
    ok = bool(np.isfinite(moved).all() and moved[-1] <= cfg.max_translation)
    trans = np.full(6, np.nan)
    trans[_DRO_ORDER] = moved
    if ok:
        reason = "ok"
    elif not np.isfinite(moved).all():
        reason = "unstable"
    elif contacts == 0:
        reason = "no_contact"
    else:
        reason = "slip" if scene.penetrations()[2] > 0 else "dropped"
    too_far = ~(moved <= cfg.max_translation)  # NaN / inf count as too far
    first_far = int(np.argmax(too_far))  # the first push that ended with the object > 2 cm out
    return HoldResult(
        ok,
        reason,
        "dro",
        trans,
        np.full(6, np.nan),
        placement.penetration,
        placement.self_penetration,
        contacts,
        settled,
        steps + pushed,
        None if ok else DIRECTION_NAMES[_DRO_ORDER[first_far]],
    )


_DRO_ORDER = np.array(DRO_PUSH_ORDER)


def _dro_pushes(scene: Scene, cfg: DroConfig, record: Recorder | None) -> tuple[np.ndarray, int]:
    """DRO's force phase: from the closed state, without a reset between them, push the object with
    ``object_mass * pull_accel`` along +x, +y, +z, -x, -y, -z (object frame = their world) for ``pull_time``
    each. Returns the object's distance (6,) from where the pushes began at the end of each push (the last
    is DRO's verdict) and the steps simulated."""
    m, d = scene.model, scene.data
    p0 = d.qpos[scene.object_qpos : scene.object_qpos + 3].copy()
    force = float(m.body_mass[scene.object_body]) * cfg.pull_accel
    n_push = max(1, round(cfg.pull_time / cfg.timestep))
    chunk = n_push if record is None else max(1, 4 * cfg.check_every)
    out = np.full(6, np.inf)
    t0 = d.time
    try:
        for k, i in enumerate(_DRO_ORDER):
            d.xfrc_applied[scene.object_body, :3] = force * DIRECTIONS[i]
            done = 0
            while done < n_push:  # in chunks, for the playback frames
                n = min(chunk, n_push - done)
                mujoco.mj_step(m, d, nstep=n)
                done += n
                if record:
                    record(DIRECTION_NAMES[i], d.time - t0)
            p = d.qpos[scene.object_qpos : scene.object_qpos + 3]
            if not np.isfinite(p).all():
                return out, (k + 1) * n_push
            out[k] = float(np.linalg.norm(p - p0))
    finally:
        d.xfrc_applied[:] = 0.0
    return out, 6 * n_push
