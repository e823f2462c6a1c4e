"""The closing oracle (GraspIt!-style), which generates the training grasps and is the "GraspIt!" row of
every comparison.

From the open pre-shape at a wrist pose, every flex joint's position target moves towards its closing limit
at a constant speed while the object is held still (a weld to the world); a finger stops where
it meets the object (the actuators are force-limited) and its distal joints keep curling, as in GraspIt!.
When the joints stall (or the time is up) the reached ``q`` is recorded, with the wrist pose *as simulated*
(the wrist weld and the object hold are stiff but not rigid: squeezing fingers push both by a few mm, and
the pair (pose, q) must stay consistent), and hold-tested.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..geometry import matrix_to_quat_wxyz, quat_wxyz_to_matrix
from ._hold import HoldTester
from ._result import HoldResult


@dataclass(frozen=True)
class OracleConfig:
    close_speed: float = 2.5
    """Fraction of each joint's range per second the targets travel."""
    max_time: float = 1.0
    """s; closing stops here even if joints still move."""
    stall_speed: float = 0.05
    """rad/s (m/s): below this for every joint counts as stalled."""
    stall_time: float = 0.08
    """s the joints must stay below the stall speed."""


@dataclass(frozen=True)
class OracleGrasp:
    T_object_wrist: np.ndarray
    """(4, 4) the wrist pose relative to the object at the end of closing."""
    q: np.ndarray
    """(D,) the closed articulation."""
    close_time: float
    """Simulated seconds the closing took."""
    hold: HoldResult


def close_hand(
    tester: HoldTester, T_object_wrist: np.ndarray, q_open: np.ndarray, config: OracleConfig | None = None
) -> tuple[np.ndarray, np.ndarray, float]:
    """Close from ``q_open`` (D,) at the wrist pose; returns the reached q (D,, within the limits), the
    simulated wrist pose in the object frame (4, 4) and the simulated time."""
    cfg = config or OracleConfig()
    sc, hand = tester.scene, tester.hand
    m, d = sc.model, sc.data
    span = hand.upper - hand.lower
    closing = hand.closing_direction
    limit = np.where(closing != 0, hand.closing_limit, q_open)
    try:
        sc.reset()
        sc.hold_object(True)
        sc.set_wrist(T_object_wrist)
        sc.set_hand_q(q_open)
        sc.set_targets(q_open)
        mujoco.mj_forward(m, d)
        dt = m.opt.timestep
        step_delta = cfg.close_speed * span * closing * dt
        target = q_open.copy()
        n_max = int(cfg.max_time / dt)
        n_stall_needed = max(1, int(cfg.stall_time / dt))
        still = 0
        chunk = 4
        k = 0
        while k < n_max:
            target = np.where(
                closing > 0,
                np.minimum(target + chunk * step_delta, limit),
                np.where(closing < 0, np.maximum(target + chunk * step_delta, limit), target),
            )
            sc.set_targets(target)
            mujoco.mj_step(m, d, nstep=chunk)
            k += chunk
            reached = bool(np.all(np.abs(target - limit) < 1e-9))
            speed = float(np.max(np.abs(d.qvel[sc.dof_qvel])))
            still = still + chunk if (speed < cfg.stall_speed and (reached or k * dt > 0.2)) else 0
            if still >= n_stall_needed:
                break
        return hand.clip(sc.hand_q()), sc.wrist_in_object(), float(d.time)
    finally:
        sc.hold_object(False)


def as_stored(T_object_wrist: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The grasp exactly as a data set stores it (float32 position, wxyz quaternion and joints), so that a
    replay of the stored grasp reproduces its verdict bit for bit."""
    Tq = np.eye(4)
    quat = matrix_to_quat_wxyz(T_object_wrist[:3, :3]).astype(np.float32).astype(np.float64)
    Tq[:3, :3] = quat_wxyz_to_matrix(quat)
    Tq[:3, 3] = T_object_wrist[:3, 3].astype(np.float32)
    return Tq, q.astype(np.float32).astype(np.float64)


def oracle_grasp(
    tester: HoldTester,
    T_object_wrist: np.ndarray,
    q_open: np.ndarray,
    config: OracleConfig | None = None,
    *,
    stored: bool = False,
    limits: float = 1.0,
) -> OracleGrasp:
    """Close from ``q_open`` (D,) at the wrist pose, then hold-test the result with the tester's protocol.

    ``stored``: test the grasp as a data set stores it (:func:`as_stored`). ``limits``: scale the test's
    motion limits (:meth:`HoldTester.run`)."""
    q, T, t = close_hand(tester, T_object_wrist, q_open, config)
    if stored:
        T, q = as_stored(T, q)
    return OracleGrasp(T, q, t, tester.run(T, q, limits=limits))
