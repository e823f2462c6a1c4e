"""Filling a grasp gallery in a background thread: N wrist proposals for a hand and object, the main model's
prediction at each, and their hold tests (the panel around it is :mod:`app._gallery_panel`).

Every step is a library call: :func:`machagrasp.sim.propose_wrist_poses`, the model (through the caller's
``predict``, which takes the view's lock: a model is not thread-safe), :meth:`machagrasp.sim.HoldTester.run`,
and :func:`machagrasp.export.hold_margin`. The jobs have their own :class:`~app._hold_jobs.SceneCache`, so they
never share a MuJoCo scene with the hold-test panel's thread.

Stale work is dropped: a new fill, a cancel, or a change of hand or object bumps the job token, and the
running job stops at its next step without reporting.
"""

from __future__ import annotations

import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from machagrasp.errors import MachaGraspError
from machagrasp.export import Grasp, hold_margin
from machagrasp.hand import HandModel
from machagrasp.objects import ObjectModel
from machagrasp.sim import Protocol, propose_wrist_poses

from ._hold_jobs import SceneCache

PredictFn = Callable[[HandModel, ObjectModel, np.ndarray], tuple[np.ndarray, np.ndarray, str]]
"""(hand, obj, T) -> (amplitudes (K,), q (D,), model name); raises when the hand or object changed."""


@dataclass(frozen=True)
class GalleryTask:
    hand: HandModel
    obj: ObjectModel
    n: int
    protocol: Protocol
    seed: int


class GalleryJobs:
    """Fills galleries one at a time in a daemon thread; starting one drops the running one."""

    def __init__(self) -> None:
        self.scenes = SceneCache()
        self._lock = threading.Lock()
        self._token = 0
        self._thread: threading.Thread | None = None

    @property
    def busy(self) -> bool:
        t = self._thread
        return t is not None and t.is_alive()

    def current(self, token: int) -> bool:
        return token == self._token

    def cancel(self) -> None:
        """Drop the running job (it stops at its next step)."""
        with self._lock:
            self._token += 1

    def start(
        self,
        task: GalleryTask,
        predict: PredictFn,
        on_progress: Callable[[float, str], None],
        on_grasp: Callable[[Grasp], None],
        on_done: Callable[[BaseException | None], None],
    ) -> int:
        """Start filling (the running job is dropped); returns the job's token."""
        with self._lock:
            self._token += 1
            token = self._token
            self._thread = threading.Thread(
                target=self._run,
                args=(task, token, predict, on_progress, on_grasp, on_done),
                name="machagrasp-gallery",
                daemon=True,
            )
            self._thread.start()
        return token

    def wait(self, timeout: float | None = None) -> bool:
        t = self._thread
        if t is not None:
            t.join(timeout)
        return not self.busy

    def _run(
        self,
        task: GalleryTask,
        token: int,
        predict: PredictFn,
        on_progress: Callable[[float, str], None],
        on_grasp: Callable[[Grasp], None],
        on_done: Callable[[BaseException | None], None],
    ) -> None:
        try:
            self._fill(task, token, predict, on_progress, on_grasp)
        except Exception as e:  # shown in the panel; the server stays up
            if not isinstance(e, MachaGraspError):
                traceback.print_exc()
            if self.current(token):
                on_done(e)
            return
        if self.current(token):
            on_done(None)

    def _fill(
        self,
        task: GalleryTask,
        token: int,
        predict: PredictFn,
        on_progress: Callable[[float, str], None],
        on_grasp: Callable[[Grasp], None],
    ) -> None:
        hand, obj, n = task.hand, task.obj, task.n
        on_progress(0.0, "preparing the MuJoCo scene")
        tester = self.scenes.tester(hand, obj)
        points, normals = obj.sample_surface(1024, seed=0)
        props = propose_wrist_poses(tester.scene, points, normals, n, np.random.default_rng(task.seed))
        if len(props.T_object_wrist) == 0:
            raise MachaGraspError(
                "the proposal sampler found no collision-free wrist pose", fix="try another object"
            )
        cfg = tester.config_for(task.protocol)
        total = len(props.T_object_wrist)
        for i, T in enumerate(props.T_object_wrist):
            if not self.current(token):
                return
            on_progress(
                100.0 * i / total, f"grasp {i + 1}/{total}: predicting and hold-testing ({task.protocol})"
            )
            a, q, model = predict(hand, obj, T)
            t0 = time.perf_counter()
            result = tester.run(T, q, protocol=task.protocol)
            if not self.current(token):
                return
            on_grasp(
                Grasp(
                    hand, obj, T, q, result, hold_margin(result, cfg), amplitudes=a, model=model,
                    extra={"proposal": i, "hold_seconds": round(time.perf_counter() - t0, 3)},
                )
            )  # fmt: skip
        on_progress(100.0, "done")
