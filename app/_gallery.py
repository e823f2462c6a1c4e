"""Filling a grasp gallery in a background thread: N wrist proposals for a hand and object, the main model's
articulation at each, and their hold tests (the panel around it is :mod:`app._gallery_panel`).

Two fills, each a sequence of library calls:

- a model without a success score: :func:`machagrasp.sim.propose_wrist_poses`, the model's prediction at each
  proposal (through the caller's ``predict``, which takes the view's lock: a model is not thread-safe), then
  :meth:`machagrasp.sim.HoldTester.run` and :func:`machagrasp.export.hold_margin` for each;
- a model with a success score: :func:`machagrasp.selection.best` at N proposals picks the N candidates the
  score rates most likely to hold (the network's hypotheses, prior pre-shapes and constant poses, at most two
  per pose; no physics), reported at once in the score's order, then each is hold-tested in that order. It
  runs on the fill's own copy of the model (:attr:`GalleryTask.ranker`), so ranking never holds the view's
  lock and a drag during a fill stays as quick as without one.

The jobs have their own :class:`~app._hold_jobs.SceneCache`, so they never share a MuJoCo scene with the
hold-test panel's thread; a fill waits for the one it replaced to stop, so two never share one either.

Stale work is dropped: a new fill, a cancel, or a change of hand or object bumps the job token, and the
running job stops at its next step without reporting.
"""

from __future__ import annotations

import dataclasses
import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from machagrasp.errors import MachaGraspError
from machagrasp.export import Grasp, hold_margin
from machagrasp.hand import HandModel
from machagrasp.objects import ObjectModel
from machagrasp.selection import RankedGrasp, best
from machagrasp.sim import HoldTester, Protocol, propose_wrist_poses

from ._hold_jobs import SceneCache

PredictFn = Callable[[HandModel, ObjectModel, np.ndarray], tuple[np.ndarray, np.ndarray, str]]
"""(hand, obj, T) -> (amplitudes (K,), q (D,), model name); raises when the hand or object changed."""


@dataclass(frozen=True)
class GalleryTask:
    hand: HandModel
    obj: ObjectModel
    n: int
    """Wrist proposals (and, ranked by a score, the rows kept)."""
    protocol: Protocol
    seed: int
    ranker: Any = None
    """A copy of the main model with a success score, used by this fill's thread alone (``None``: no score;
    the fill predicts at each proposal through its ``predict``)."""
    model: str = ""
    """The ranker's name (the rows' ``model``)."""


@dataclass(frozen=True)
class GalleryCallbacks:
    """What a fill reports, from its thread (only while it is the current fill)."""

    progress: Callable[[float, str], None]
    """(percent, what it is doing)."""
    grasp: Callable[[Grasp], None]
    """A hold-tested grasp (ranked by a score: the tested version of the row of the same ``extra["rank"]``)."""
    done: Callable[[BaseException | None], None]
    """The fill ended (the error that ended it, if any)."""
    ranked: Callable[[list[Grasp]], None]
    """The score's rows, untested, best first (a fill with a ranker only, before any hold test)."""


def ranked_row(task: GalleryTask, rank_no: int, g: RankedGrasp) -> Grasp:
    """An untested gallery row from the score's ``rank_no``-th (1-based) pick: its probability, predicted
    margin, generator, member and proposal go to ``extra``."""
    extra: dict[str, Any] = {
        "rank": rank_no,
        "generator": g.generator,
        "member": g.member,
        "proposal": g.proposal,
    }
    ranked_by = (("probability", g.probability), ("predicted_margin", g.margin), ("epsilon", g.epsilon))
    extra.update({k: v for k, v in ranked_by if v is not None})
    return Grasp(task.hand, task.obj, g.T_object_wrist, g.q, model=task.model, extra=extra)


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

    def start(self, task: GalleryTask, predict: PredictFn, callbacks: GalleryCallbacks) -> int:
        """Start filling (the running job is dropped; the new one starts once it has stopped); returns the
        job's token."""
        with self._lock:
            self._token += 1
            token = self._token
            self._thread = threading.Thread(
                target=self._run,
                args=(task, token, predict, callbacks, self._thread),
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
        cb: GalleryCallbacks,
        previous: threading.Thread | None,
    ) -> None:
        if previous is not None:
            previous.join()  # it stops at its next step; its scenes and model are then free
        try:
            if task.ranker is not None:
                self._fill_ranked(task, token, cb)
            else:
                self._fill(task, token, predict, cb)
        except Exception as e:  # shown in the panel; the server stays up
            if not isinstance(e, MachaGraspError):
                traceback.print_exc()
            if self.current(token):
                cb.done(e)
            return
        if self.current(token):
            cb.done(None)

    def _fill(self, task: GalleryTask, token: int, predict: PredictFn, cb: GalleryCallbacks) -> None:
        hand, obj, n = task.hand, task.obj, task.n
        cb.progress(0.0, "preparing the MuJoCo scene")
        tester = self.scenes.tester(hand, obj)
        points, normals = obj.sample_surface(1024, seed=0)
        props = propose_wrist_poses(tester.scene, points, normals, n, np.random.default_rng(task.seed))
        if len(props.T_object_wrist) == 0:
            raise _no_proposal()
        cfg = tester.config_for(task.protocol)
        total = len(props.T_object_wrist)
        for i, T in enumerate(props.T_object_wrist):
            if not self.current(token):
                return
            cb.progress(
                100.0 * i / total, f"grasp {i + 1}/{total}: predicting and hold-testing ({task.protocol})"
            )
            a, q, model = predict(hand, obj, T)
            t0 = time.perf_counter()
            result = tester.run(T, q, protocol=task.protocol)
            if not self.current(token):
                return
            cb.grasp(
                Grasp(
                    hand, obj, T, q, result, hold_margin(result, cfg), amplitudes=a, model=model,
                    extra={"proposal": i, "hold_seconds": round(time.perf_counter() - t0, 3)},
                )
            )  # fmt: skip
        cb.progress(100.0, "done")

    def _fill_ranked(self, task: GalleryTask, token: int, cb: GalleryCallbacks) -> None:
        """The ranking's ``n`` best candidates at ``n`` proposals, reported untested, then hold-tested in order:
        by the success score on a hand the model was trained on, by ε on another (``MachaGrasp.best_ranker``)."""
        cb.progress(0.0, "preparing the MuJoCo scene")
        tester = self.scenes.tester(task.hand, task.obj)
        by = task.ranker.best_ranker(task.hand)
        what = "the success score" if by == "score" else "ε (the score was not trained on this hand)"
        cb.progress(0.0, f"ranking the candidates at {task.n} wrist proposals by {what}")
        ranking = best(
            task.ranker, task.hand, task.obj, n_wrist=task.n, top=task.n, seed=task.seed, scene=tester.scene,
            ranker=by,
        )  # fmt: skip
        if not ranking.grasps:
            raise _no_proposal()
        if not self.current(token):
            return
        rows = [ranked_row(task, i + 1, g) for i, g in enumerate(ranking.grasps)]
        cb.ranked(rows)
        for i, row in enumerate(rows):
            if not self.current(token):
                return
            cb.progress(
                100.0 * i / len(rows),
                f"grasp {i + 1}/{len(rows)} by P(hold): hold-testing ({task.protocol})",
            )
            tested = self._tested(tester, row, task.protocol)
            if not self.current(token):
                return
            cb.grasp(tested)
        cb.progress(100.0, "done")

    @staticmethod
    def _tested(tester: HoldTester, row: Grasp, protocol: Protocol) -> Grasp:
        """``row`` with its hold test (result, margin, seconds)."""
        t0 = time.perf_counter()
        result = tester.run(row.T_object_wrist, row.q, protocol=protocol)
        extra = {**row.extra, "hold_seconds": round(time.perf_counter() - t0, 3)}
        margin = hold_margin(result, tester.config_for(protocol))
        return dataclasses.replace(row, result=result, margin=margin, extra=extra)


def _no_proposal() -> MachaGraspError:
    return MachaGraspError(
        "the proposal sampler found no collision-free wrist pose", fix="try another object"
    )
