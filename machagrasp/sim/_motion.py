"""Watching the object move relative to the palm: the pulls of the strict and dro protocols, and the
strict protocol's release.

The verdict uses the maximum motion over time, sampled every ``check_every`` steps, so stopping once a limit
is crossed never changes it. With ``early_success`` a pull also ends early once its measured creep,
extrapolated (x2) over the rest of the pull, keeps the object under both limits.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np

from ._config import StrictConfig
from ._scene import Scene


def trace_to_deg(trace: float) -> float:
    """Rotation angle (deg) of a rotation matrix with this trace."""
    return math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1.0) / 2.0))))


@dataclass(frozen=True)
class Motion:
    """The largest motion of the object relative to the palm over one watched interval."""

    translation: float
    """m (inf or NaN if the simulation diverged)."""
    rotation_deg: float
    steps: int
    """Physics steps simulated."""
    crossed: bool
    """A limit was crossed (the interval stopped there)."""

    @property
    def unstable(self) -> bool:
        return not math.isfinite(self.translation)


class _Creep:
    """Recent (step, position, rotation) samples, for the early end of a pull."""

    def __init__(self, cfg: StrictConfig, chunk: int) -> None:
        self.window = max(2 * chunk, round(cfg.rest_window / cfg.timestep))
        self.start_after = round(cfg.rest_after / cfg.timestep)
        self.samples: deque[tuple[int, np.ndarray, np.ndarray]] = deque()

    def settled(self, cfg: StrictConfig, done: int, total: int, p, R, max_t: float, max_r: float) -> bool:
        """Whether the creep measured over the window, extrapolated (x2) over the steps left, stays under
        both limits: then the verdict cannot change, and the pull may stop."""
        self.samples.append((done, p, R))
        while self.samples[0][0] < done - self.window:
            self.samples.popleft()
        first_step, p0, R0 = self.samples[0]
        if done < self.start_after or first_step > done - self.window // 2:
            return False
        span = (done - first_step) * cfg.timestep
        left = (total - done) * cfg.timestep
        v = float(np.linalg.norm(p - p0)) / span
        w = trace_to_deg(float(np.vdot(R0, R))) / span
        rot_ok = cfg.max_rotation_deg is None or max_r + 2 * w * left < cfg.max_rotation_deg
        return max_t + 2 * v * left < cfg.max_translation and rot_ok


def _crossed(cfg: StrictConfig, max_t: float, max_r: float) -> bool:
    too_far = max_t >= cfg.max_translation or not math.isfinite(max_t)
    return too_far or (cfg.max_rotation_deg is not None and max_r >= cfg.max_rotation_deg)


def watch(
    scene: Scene,
    cfg: StrictConfig,
    n_steps: int,
    *,
    early_success: bool,
    reference: tuple[np.ndarray, np.ndarray] | None = None,
    on_sample: Callable[[], None] | None = None,
) -> Motion:
    """Step ``n_steps`` (fewer if a limit is crossed or, with ``early_success``, the object has come to rest),
    tracking the object's pose relative to the palm against ``reference`` (position (3,), rotation (3, 3) in
    the palm frame; default: the current one, which must be up to date, i.e. not right after mj_setState)."""
    m, d = scene.model, scene.data
    p_ref, R_ref = reference if reference is not None else scene.object_pose_in_palm()
    chunk = max(1, cfg.check_every)
    creep = _Creep(cfg, chunk) if early_success else None
    max_t, min_trace, done = 0.0, 3.0, 0  # trace(R_ref^T R) falls as the rotation angle grows
    while done < n_steps:
        n = min(chunk, n_steps - done)
        mujoco.mj_step(m, d, nstep=n)
        done += n
        p, R = scene.object_pose_in_palm()
        dp = p - p_ref
        max_t = max(max_t, math.sqrt(float(dp @ dp))) if np.isfinite(dp).all() else math.inf
        min_trace = min(min_trace, float(np.vdot(R_ref, R)))
        max_r = trace_to_deg(min_trace)
        if on_sample is not None:
            on_sample()
        if _crossed(cfg, max_t, max_r):
            return Motion(max_t, max_r, done, True)
        if creep is not None and creep.settled(cfg, done, n_steps, p, R, max_t, max_r):
            break
    return Motion(max_t, trace_to_deg(min_trace), done, False)


@dataclass(frozen=True)
class Pulls:
    """The six pulls from one closed state."""

    translation: np.ndarray
    """(6,) m, NaN after the failing pull."""
    rotation_deg: np.ndarray
    """(6,)"""
    steps: int
    failed: int | None
    """Index into DIRECTIONS of the first pull that crossed a limit (or diverged)."""
    unstable: bool


def pull_six_ways(
    scene: Scene,
    cfg: StrictConfig,
    directions: np.ndarray,
    on_sample: Callable[[int], None] | None = None,
) -> Pulls:
    """From the current state, for each direction (6, 3): reset to that state, push the object with
    ``object_mass * pull_accel`` along it for ``pull_time`` and watch its motion; stop at the first failure."""
    m, d = scene.model, scene.data
    spec = mujoco.mjtState.mjSTATE_INTEGRATION
    state = np.zeros(mujoco.mj_stateSize(m, spec))
    mujoco.mj_getState(m, d, state, spec)
    ctrl = d.ctrl.copy()
    reference = scene.object_pose_in_palm()  # of the state every pull starts from
    force = float(m.body_mass[scene.object_body]) * cfg.pull_accel
    n_pull = max(1, round(cfg.pull_time / cfg.timestep))
    trans, rot = np.full(6, np.nan), np.full(6, np.nan)
    steps = 0
    try:
        for i, direction in enumerate(directions):
            mujoco.mj_setState(m, d, state, spec)
            d.ctrl[:] = ctrl
            d.xfrc_applied[:] = 0.0
            d.xfrc_applied[scene.object_body, :3] = force * direction
            sample = None if on_sample is None else (lambda i=i: on_sample(i))
            motion = watch(
                scene, cfg, n_pull, early_success=cfg.early_success, reference=reference, on_sample=sample
            )
            trans[i], rot[i] = motion.translation, motion.rotation_deg
            steps += motion.steps
            if motion.crossed:
                return Pulls(trans, rot, steps, i, motion.unstable)
    finally:
        d.xfrc_applied[:] = 0.0
    return Pulls(trans, rot, steps, None, False)
