"""The grasp gallery: N wrist proposals for the current hand and object, the main model's prediction at each,
their hold tests in a background thread, and the ranked list in the panel.

Every step is a library call: :func:`machagrasp.sim.propose_wrist_poses`, the model (through the viewer's
lock: a model is not thread-safe), :meth:`machagrasp.sim.HoldTester.run`, and
:func:`machagrasp.export.hold_margin` / :func:`~machagrasp.export.rank`. The gallery has its own
:class:`~app._hold_jobs.SceneCache`, so it never shares a MuJoCo scene with the hold-test panel's thread.

Stale work is dropped: a new fill, a cancel, or a change of hand or object bumps the job token, and the
running job stops at its next step without touching the panel.
"""

from __future__ import annotations

import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import viser

from machagrasp.errors import MachaGraspError
from machagrasp.export import Grasp, hold_margin, rank
from machagrasp.hand import HandModel
from machagrasp.objects import ObjectModel
from machagrasp.sim import Protocol, propose_wrist_poses

from ._errors import error_text
from ._hold_jobs import SceneCache
from ._panels import GalleryPanel, set_value
from ._state import Gallery, ViewState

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


def row_label(rank_no: int, g: Grasp, selected: bool) -> str:
    """A row of the ranked list: rank, verdict, margin and contacts."""
    r = g.result
    mark = "▶ " if selected else ""
    if r is None:
        return f"{mark}{rank_no}. not tested"
    verdict = "✓ holds" if r.success else f"✗ {r.reason}"
    margin = f"margin {g.margin:.2f}" if np.isfinite(g.margin) else "margin —"
    return f"{mark}{rank_no}. {verdict} · {margin} · {r.contact_count} contacts"


class GalleryView:
    """Shows ``state.gallery`` in ``panel``: progress, status and one button per listed grasp.

    Args:
        gui: the server's GUI (row buttons are added to the panel's folder).
        panel: the gallery widgets.
        state: the gallery shown (read and written under ``state.lock``).
        on_pick: called (in viser's thread pool) with the grasp of a clicked row.
    """

    def __init__(
        self, gui: viser.GuiApi, panel: GalleryPanel, state: ViewState, on_pick: Callable[[Grasp], None]
    ) -> None:
        self._gui = gui
        self._panel = panel
        self._state = state
        self._on_pick = on_pick

    @property
    def gallery(self) -> Gallery:
        return self._state.gallery

    def clear(self, note: str = "") -> None:
        """Empty the list (the hand or object changed); call under ``state.lock``."""
        self._state.gallery = Gallery(only_successes=self.gallery.only_successes)
        self.progress(100.0, "")
        self._panel.status.content = note
        self.render()

    def add(self, grasp: Grasp) -> None:
        """A new hold-tested grasp: re-rank and redraw; call under ``state.lock``."""
        self.gallery.grasps = rank([*self.gallery.grasps, grasp])
        self.render()

    def progress(self, value: float, text: str) -> None:
        p = self._panel
        running = value < 100.0
        p.progress.visible = running
        p.progress.animated = running
        set_value(p.progress, value)
        p.fill.disabled = running
        p.cancel.disabled = not running
        if text:
            p.status.content = f"{text} …" if running else text

    def summary(self) -> str:
        g = self.gallery.grasps
        ok = sum(x.success for x in g)
        return f"{len(g)} grasps, {ok} hold" + (
            " (showing successes only)" if self.gallery.only_successes else ""
        )

    def render(self) -> None:
        """Rebuild the row buttons from the gallery (best first); call under ``state.lock``."""
        p = self._panel
        for b in p.rows:
            b.remove()
        p.rows = []
        shown = self.gallery.shown()
        with p.rows_folder:
            for i, g in enumerate(shown):
                ok = g.success
                b = self._gui.add_button(
                    row_label(i + 1, g, g is self.gallery.selected), color="green" if ok else "gray"
                )
                b.on_click(self._picker(g))
                p.rows.append(b)
        p.previous.disabled = p.next.disabled = not shown

    def _picker(self, grasp: Grasp) -> Callable[[viser.GuiEvent], None]:
        def pick(event: viser.GuiEvent) -> None:
            try:
                self._on_pick(grasp)
            except Exception as e:
                self._panel.status.content = f"**Error:** {error_text(e)}"

        return pick

    def step(self, delta: int) -> Grasp | None:
        """The listed grasp ``delta`` rows from the selected one (the first when none is selected)."""
        shown = self.gallery.shown()
        if not shown:
            return None
        sel = self.gallery.selected
        i = shown.index(sel) + delta if sel in shown else (0 if delta >= 0 else len(shown) - 1)
        return shown[int(np.clip(i, 0, len(shown) - 1))]
