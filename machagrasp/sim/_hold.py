"""The hold test: the metric every success rate in MachaGrasp uses (DESIGN.md, "The hold test").

``strict`` (default):
 1. place the hand at ``q`` kinematically; hand-object penetration over 5 mm fails (``penetration``), so does
    hand self-penetration (``self_collision``);
 2. start from a pre-shape opened by 20 % of each flex joint's range, ramp the position targets to ``q`` plus
    a squeeze of 10 % of the range along the closing direction (spread/wrist joints go straight to ``q``),
    settle;
 3. from that settled state, for each of ±x, ±y, ±z: reset to it and pull the object with m·g for 1 s.
    Success: in every direction the object moves < 2 cm and turns < 15° relative to the palm.
The verdict uses the maximum motion over time, so stopping a pull once a limit is crossed never changes it.

``paper``: the seed paper's lenient check: the hand at ``q``, gravity along -z of the object frame for 200
steps of 1/60 s, success = hand-object contact remains. Every result records its protocol.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

from ..hand import HandModel
from ..hand._spatial import matrix_to_quat_wxyz
from ..objects import ObjectModel
from ._config import Protocol, SimConfig
from ._scene import Scene, build_scene

DIRECTIONS = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.float64)
DIRECTION_NAMES = ("+x", "-x", "+y", "-y", "+z", "-z")


@dataclass(frozen=True)
class Frame:
    """One recorded instant, for playback."""

    phase: str
    """``close`` or a pull direction such as ``+x``."""
    time: float
    object_pos: np.ndarray
    """(3,) object position in the object (world) frame."""
    object_quat: np.ndarray
    """(4,) wxyz."""
    wrist_pos: np.ndarray
    wrist_quat: np.ndarray
    q: np.ndarray
    """(D,) the hand's independent joints."""


@dataclass(frozen=True)
class HoldResult:
    success: bool
    reason: str
    """``ok``, ``penetration``, ``self_collision``, ``no_contact``, ``slip`` (moved while touching), ``dropped``
    (moved and lost contact), ``unstable`` (the simulation diverged)."""
    protocol: Protocol
    translation: np.ndarray
    """(6,) max object translation (m) relative to the palm per direction (+x -x +y -y +z -z); NaN where the
    pull did not run; paper protocol: one entry."""
    rotation_deg: np.ndarray
    """(6,) max object rotation (degrees) per direction."""
    penetration: float
    """m, max hand-object penetration at the placed pose."""
    self_penetration: float
    contact_count: int
    """Hand-object contacts after closing (strict) or at the end (paper)."""
    settled_q: np.ndarray | None = None
    """(D,) the joints after closing and settling."""
    steps: int = 0
    """Physics steps simulated."""
    failed_direction: str | None = None
    trajectory: tuple[Frame, ...] = field(default=(), repr=False)

    def to_dict(self) -> dict:
        return {
            "success": self.success,
            "reason": self.reason,
            "protocol": self.protocol,
            "translation": [None if math.isnan(x) else round(float(x), 6) for x in self.translation],
            "rotation_deg": [None if math.isnan(x) else round(float(x), 4) for x in self.rotation_deg],
            "penetration": round(self.penetration, 6),
            "self_penetration": round(self.self_penetration, 6),
            "contact_count": self.contact_count,
            "steps": self.steps,
            "failed_direction": self.failed_direction,
        }


def _rotation_angle_deg(R: np.ndarray) -> float:
    return _trace_to_deg(float(np.trace(R)))


def _trace_to_deg(trace: float) -> float:
    """Rotation angle (deg) of a rotation matrix with this trace."""
    return math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1.0) / 2.0))))


class HoldTester:
    """Hold tests of one (hand, object) pair on one compiled scene (reuse it: compiling costs 10-700 ms)."""

    def __init__(
        self, hand: HandModel, obj: ObjectModel, config: SimConfig | None = None, scene: Scene | None = None
    ) -> None:
        self.config = config or SimConfig()
        self.scene = scene or build_scene(hand, obj, self.config)
        self.hand = hand
        self._state_spec = mujoco.mjtState.mjSTATE_INTEGRATION
        self._state = np.zeros(mujoco.mj_stateSize(self.scene.model, self._state_spec))

    # ------------------------------------------------------------------------------------------------
    def run(
        self,
        T_object_wrist: np.ndarray,
        q: np.ndarray,
        *,
        protocol: Protocol | None = None,
        record: bool = False,
    ) -> HoldResult:
        """Hold-test the articulation ``q`` (D,) at the wrist pose ``T_object_wrist`` (4, 4)."""
        q = np.asarray(q, dtype=np.float64)
        if q.shape != (self.hand.dof,):
            raise ValueError(f"q must have shape ({self.hand.dof},), got {q.shape}")
        proto = protocol or self.config.protocol
        if proto == "paper":
            return self._run_paper(T_object_wrist, q, record)
        return self._run_strict(T_object_wrist, q, record)

    def place(self, T_object_wrist: np.ndarray, q: np.ndarray) -> tuple[float, float, int]:
        """Kinematic placement: (hand-object penetration, self-penetration, contact count)."""
        sc = self.scene
        sc.reset()
        sc.set_wrist(T_object_wrist)
        sc.set_hand_q(q)
        sc.set_targets(q)
        mujoco.mj_forward(sc.model, sc.data)
        pen, _, contacts = sc.penetrations()
        return pen, sc.self_collision_check(), contacts

    def _frame(self, phase: str, t: float) -> Frame:
        d, sc = self.scene.data, self.scene
        return Frame(
            phase,
            t,
            d.qpos[sc.object_qpos : sc.object_qpos + 3].copy(),
            d.qpos[sc.object_qpos + 3 : sc.object_qpos + 7].copy(),
            d.qpos[sc.root_qpos : sc.root_qpos + 3].copy(),
            d.qpos[sc.root_qpos + 3 : sc.root_qpos + 7].copy(),
            sc.hand_q(),
        )

    def _run_strict(self, T: np.ndarray, q: np.ndarray, record: bool) -> HoldResult:
        cfg, sc, hand = self.config, self.scene, self.hand
        m, d = sc.model, sc.data
        nan6 = np.full(6, np.nan)
        pen, self_pen, _ = self.place(T, q)
        if pen > cfg.penetration_limit:
            return HoldResult(False, "penetration", "strict", nan6, nan6.copy(), pen, self_pen, 0)
        if self_pen > cfg.self_penetration_limit:
            return HoldResult(False, "self_collision", "strict", nan6, nan6.copy(), pen, self_pen, 0)

        span = hand.upper - hand.lower
        q_pre = np.clip(q - cfg.preshape_open * span * hand.closing_direction, hand.lower, hand.upper)
        q_tgt = np.clip(q + cfg.squeeze * span * hand.closing_direction, hand.lower, hand.upper)
        sc.reset()
        sc.set_wrist(T)
        sc.set_hand_q(q_pre)
        sc.set_targets(q_pre)
        mujoco.mj_forward(m, d)
        frames: list[Frame] = [self._frame("close", 0.0)] if record else []
        n_close = max(1, round(cfg.close_time / cfg.timestep))
        n_settle = max(1, round(cfg.settle_time / cfg.timestep))
        steps = 0
        for k in range(n_close):
            sc.set_targets(q_pre + (q_tgt - q_pre) * ((k + 1) / n_close))
            mujoco.mj_step(m, d)
            steps += 1
            if record and k % cfg.check_every == 0:
                frames.append(self._frame("close", d.time))
        mujoco.mj_step(m, d, nstep=n_settle)
        steps += n_settle
        if record:
            frames.append(self._frame("close", d.time))
        if not np.all(np.isfinite(d.qpos)):
            return HoldResult(False, "unstable", "strict", nan6, nan6.copy(), pen, self_pen, 0, steps=steps)
        _, _, contacts = sc.penetrations()
        settled = sc.hand_q()
        if contacts == 0:
            return HoldResult(
                False,
                "no_contact",
                "strict",
                nan6,
                nan6.copy(),
                pen,
                self_pen,
                0,
                settled,
                steps,
                trajectory=tuple(frames),
            )

        mujoco.mj_getState(m, d, self._state, self._state_spec)
        ctrl = d.ctrl.copy()
        p_ref, R_ref = sc.object_pose_in_palm()
        trans, rot = nan6.copy(), nan6.copy()
        force = cfg.object_mass * cfg.pull_accel
        n_pull = max(1, round(cfg.pull_time / cfg.timestep))
        chunk = max(1, cfg.check_every)
        rest_after = round(cfg.rest_after / cfg.timestep)
        rest_window = max(2 * chunk, round(cfg.rest_window / cfg.timestep))
        for i, direction in enumerate(DIRECTIONS):
            mujoco.mj_setState(m, d, self._state, self._state_spec)
            d.ctrl[:] = ctrl
            d.xfrc_applied[:] = 0.0
            d.xfrc_applied[sc.object_body, :3] = force * direction
            t0 = d.time
            max_t = 0.0
            min_tr = 3.0  # trace(R_ref^T R); the rotation angle grows as it falls
            done = 0
            window: list[tuple[int, np.ndarray, np.ndarray]] = []  # (step, p, R) of recent checks
            while done < n_pull:
                n = min(chunk, n_pull - done)
                mujoco.mj_step(m, d, nstep=n)
                done += n
                steps += n
                p, R = sc.object_pose_in_palm()
                dp = p - p_ref
                max_t = max(max_t, math.sqrt(float(dp @ dp)))
                min_tr = min(min_tr, float(np.vdot(R_ref, R)))
                max_r = _trace_to_deg(min_tr)
                if cfg.early_success and max_t < cfg.max_translation and max_r < cfg.max_rotation_deg:
                    window.append((done, p, R))
                    while window[0][0] < done - rest_window:
                        window.pop(0)
                    if done >= rest_after and window[0][0] <= done - rest_window // 2:
                        # Creep rate over the window; extrapolated (x2) over the rest of the pull, the
                        # motion stays under both limits, so the verdict cannot change: stop here.
                        span = (done - window[0][0]) * cfg.timestep
                        v = float(np.linalg.norm(p - window[0][1])) / span
                        w = _trace_to_deg(float(np.vdot(window[0][2], R))) / span
                        left = (n_pull - done) * cfg.timestep
                        if (
                            max_t + 2 * v * left < cfg.max_translation
                            and max_r + 2 * w * left < cfg.max_rotation_deg
                        ):
                            break
                if record:
                    frames.append(self._frame(DIRECTION_NAMES[i], d.time - t0))
                if not np.isfinite(max_t):
                    trans[i], rot[i] = max_t, max_r
                    d.xfrc_applied[:] = 0.0
                    return HoldResult(
                        False,
                        "unstable",
                        "strict",
                        trans,
                        rot,
                        pen,
                        self_pen,
                        contacts,
                        settled,
                        steps,
                        DIRECTION_NAMES[i],
                        tuple(frames),
                    )
                if max_t >= cfg.max_translation or max_r >= cfg.max_rotation_deg:
                    trans[i], rot[i] = max_t, max_r
                    touching = sc.penetrations()[2] > 0
                    d.xfrc_applied[:] = 0.0
                    return HoldResult(
                        False,
                        "slip" if touching else "dropped",
                        "strict",
                        trans,
                        rot,
                        pen,
                        self_pen,
                        contacts,
                        settled,
                        steps,
                        DIRECTION_NAMES[i],
                        tuple(frames),
                    )
            trans[i], rot[i] = max_t, max_r
        d.xfrc_applied[:] = 0.0
        return HoldResult(
            True,
            "ok",
            "strict",
            trans,
            rot,
            pen,
            self_pen,
            contacts,
            settled,
            steps,
            trajectory=tuple(frames),
        )

    def _run_paper(self, T: np.ndarray, q: np.ndarray, record: bool) -> HoldResult:
        cfg, sc = self.config, self.scene
        m, d = sc.model, sc.data
        pen, self_pen, _ = self.place(T, q)
        p0 = d.qpos[sc.object_qpos : sc.object_qpos + 3].copy()
        n = max(1, round(cfg.paper_steps * cfg.paper_dt / cfg.timestep))
        frames: list[Frame] = [self._frame("-z", 0.0)] if record else []
        saved = m.opt.gravity.copy()
        m.opt.gravity[:] = [0.0, 0.0, -9.81]
        try:
            chunk = max(1, cfg.check_every * 4)
            done = 0
            while done < n:
                k = min(chunk, n - done)
                mujoco.mj_step(m, d, nstep=k)
                done += k
                if record:
                    frames.append(self._frame("-z", d.time))
        finally:
            m.opt.gravity[:] = saved
        moved = float(np.linalg.norm(d.qpos[sc.object_qpos : sc.object_qpos + 3] - p0))
        _, _, contacts = sc.penetrations()
        ok = contacts > 0 and bool(np.all(np.isfinite(d.qpos)))
        trans = np.array([moved])
        return HoldResult(
            ok,
            "ok" if ok else "dropped",
            "paper",
            trans,
            np.array([np.nan]),
            pen,
            self_pen,
            contacts,
            sc.hand_q(),
            n,
            None if ok else "-z",
            tuple(frames),
        )


def hold_test(
    hand: HandModel,
    obj: ObjectModel,
    T_object_wrist: np.ndarray,
    q: np.ndarray,
    config: SimConfig | None = None,
    *,
    record: bool = False,
) -> HoldResult:
    """One hold test (builds the scene; use :class:`HoldTester` for many tests on one pair)."""
    return HoldTester(hand, obj, config).run(T_object_wrist, q, record=record)


def wrist_pose(position: np.ndarray, quat_wxyz: np.ndarray) -> np.ndarray:
    """(4, 4) ``T_object_wrist`` from a position and a wxyz quaternion."""
    from ..hand._spatial import quat_wxyz_to_matrix

    T = np.eye(4)
    T[:3, :3] = quat_wxyz_to_matrix(np.asarray(quat_wxyz, dtype=np.float64))
    T[:3, 3] = position
    return T


def pose_to_wxyz(T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return T[:3, 3].copy(), matrix_to_quat_wxyz(T[:3, :3])
