"""The "Grasp gallery" panel: filling it (:class:`~app._gallery.GalleryJobs`), the ranked list of hold-tested
grasps, stepping through it, and putting a chosen grasp into the scene.

Without a success score the list is ranked by the hold tests (:func:`machagrasp.export.rank`: passes by
margin first). With one, the main model's score picks the rows and orders them by predicted P(hold), then
predicted margin; each row shows its P(hold), and its hold-test result once that has run.

:class:`GraspGallery` owns the gallery (:class:`Gallery`) and the lock that guards it. It reads the view (hand,
object, main model) under the view's lock, and takes its own lock after that one, never before: the view's
wrist moves and hand changes reach the gallery while they hold the view's lock.
"""

from __future__ import annotations

import copy
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import viser

from machagrasp.errors import MachaGraspError
from machagrasp.export import Grasp, rank
from machagrasp.hand import HandModel
from machagrasp.objects import ObjectModel
from machagrasp.sim import Protocol

from ._errors import error_text
from ._gallery import GalleryCallbacks, GalleryJobs, GalleryTask
from ._hold_jobs import HoldOutcome, HoldTask
from ._panels import GalleryPanel, set_value
from ._predictor import PredictedSuccess, Predictor, has_score, predict_one
from ._state import PRIMARY, ViewState

ShowPoseFn = Callable[[np.ndarray, np.ndarray, np.ndarray | None, PredictedSuccess | None], None]
"""(T_object_wrist (4, 4), q (D,), amplitudes (K,) or ``None``, predicted success or ``None``): put a pose into
the scene as the main hand's."""

MAX_PROPOSALS = 32
"""The most proposals one gallery holds (the panel's "Proposals" number stops there too)."""


@dataclass
class Gallery:
    """The grasp gallery of the current hand and object: hold-tested proposals, best first."""

    grasps: list[Grasp] = field(default_factory=list)
    selected: Grasp | None = None
    """The grasp shown in the scene (``None``: the live view)."""
    only_successes: bool = False
    by_score: bool = False
    """The rows are a success score's picks in its order (P(hold), then predicted margin), tested or not."""

    def shown(self) -> list[Grasp]:
        """The rows listed: every grasp, or the passed ones only."""
        return [g for g in self.grasps if g.success] if self.only_successes else list(self.grasps)


def predicted_success(g: Grasp) -> PredictedSuccess | None:
    """A gallery row's predicted success (``None``: not picked by a score)."""
    p = g.extra.get("probability")
    if p is None:
        return None
    member = int(g.extra.get("member", 0)) + 1
    what = {
        "network": f"the network's hypothesis {member}",
        "prior": f"prior pre-shape {member}",
        "constant": "a constant pose",
    }.get(str(g.extra.get("generator")), "a candidate")
    where = f"gallery row {g.extra.get('rank', '?')}: {what}"
    return PredictedSuccess(float(p), float(g.extra.get("predicted_margin", float("nan"))), where)


def row_label(rank_no: int, g: Grasp, selected: bool) -> str:
    """A row of the ranked list: rank, P(hold) when a score picked it (ε when ε did), verdict, margin and
    contacts."""
    r = g.result
    mark = "▶ " if selected else ""
    s = predicted_success(g)
    if s is not None:
        score = f"P(hold) {s.probability:.2f} · "
    else:
        score = f"ε {float(g.extra['epsilon']):.3f} · " if "epsilon" in g.extra else ""
    if r is None:
        return f"{mark}{rank_no}. {score}not tested"
    verdict = "✓ holds" if r.success else f"✗ {r.reason}"
    margin = f"margin {g.margin:.2f}" if np.isfinite(g.margin) else "margin —"
    return f"{mark}{rank_no}. {score}{verdict} · {margin} · {r.contact_count} contacts"


class GalleryView:
    """Shows a :class:`Gallery` in ``panel``: progress, status and one button per listed grasp. Call it under
    the lock of whoever owns the gallery.

    Args:
        gui: the server's GUI (row buttons are added to the panel's folder).
        panel: the gallery widgets.
        gallery: the gallery shown (changed in place).
        on_pick: called (in viser's thread pool) with the grasp of a clicked row.
    """

    def __init__(
        self, gui: viser.GuiApi, panel: GalleryPanel, gallery: Gallery, on_pick: Callable[[Grasp], None]
    ) -> None:
        self._gui = gui
        self._panel = panel
        self.gallery = gallery
        self._on_pick = on_pick

    def clear(self, note: str = "") -> None:
        """Empty the list (the filter stays)."""
        self.gallery.grasps = []
        self.gallery.selected = None
        self.progress(100.0, "")
        self._panel.status.content = note
        self.render()

    def add(self, grasp: Grasp) -> None:
        """A new hold-tested grasp: re-rank and redraw; in a score's gallery it replaces its untested row (the
        order stays the score's)."""
        gal = self.gallery
        if not gal.by_score:
            gal.grasps = rank([*gal.grasps, grasp])
        else:
            at = [i for i, g in enumerate(gal.grasps) if g.extra.get("rank") == grasp.extra.get("rank")]
            if not at:
                return
            old, gal.grasps[at[0]] = gal.grasps[at[0]], grasp
            if gal.selected is old:
                gal.selected = grasp
        self.render()

    def set_ranked(self, rows: list[Grasp]) -> None:
        """A score's picks, best first (untested): they become the list, in that order."""
        self.gallery.grasps = list(rows)
        self.gallery.by_score = True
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
        text = f"{len(g)} grasps, {ok} hold"
        if self.gallery.by_score:
            tested = sum(x.tested for x in g)
            by = "ε" if g and all("probability" not in x.extra for x in g) else "P(hold)"
            text = f"{len(g)} grasps ranked by {by}, {tested} hold-tested, {ok} hold"
        return text + (" (showing successes only)" if self.gallery.only_successes else "")

    def render(self) -> None:
        """Rebuild the row buttons from the gallery (best first)."""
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


class GraspGallery:
    """The gallery of the shown hand and object: fills it in the background, lists it, shows a grasp.

    Args:
        gui: the server's GUI.
        panel: the "Grasp gallery" widgets.
        state: the view (hand, object, main model) the gallery is made for; read under its lock.
        protocol: the hold-test protocol a fill uses (the hold-test panel's choice).
        seed: the proposals' seed; each fill draws new ones from it.
        show_pose: puts a grasp's wrist pose and articulation into the scene (under the view's lock).
        show_outcome: shows a grasp's hold result as the main hand's last test (under the view's lock).
    """

    def __init__(
        self,
        gui: viser.GuiApi,
        panel: GalleryPanel,
        state: ViewState,
        *,
        protocol: Callable[[], str],
        seed: int,
        show_pose: ShowPoseFn,
        show_outcome: Callable[[HoldOutcome], None],
    ) -> None:
        self._state, self._panel, self._protocol, self._seed = state, panel, protocol, seed
        self._show_pose, self._show_outcome = show_pose, show_outcome
        self._lock = threading.RLock()
        """Guards the gallery and its rows; taken after the view's lock, never before."""
        self._view = GalleryView(gui, panel, Gallery(), self.show)
        self._fills = 0
        self._ranker: tuple[Predictor, Any] | None = None
        """(the main model, the fills' copy of it) for a main model with a success score."""
        self.jobs = GalleryJobs()

    # Reading ---------------------------------------------------------------------------------------
    def grasps(self) -> list[Grasp]:
        """The gallery's grasps, best first."""
        with self._lock:
            return list(self._view.gallery.grasps)

    @property
    def selected(self) -> Grasp | None:
        """The gallery grasp the scene shows (``None``: the live view)."""
        with self._lock:
            return self._view.gallery.selected

    # Filling ---------------------------------------------------------------------------------------
    def fill(self, n: int | None = None, *, wait: bool = False, timeout: float = 300.0) -> list[Grasp]:
        """Propose ``n`` wrist poses (default: the panel's number) and hold-test the main hand's grasps there in
        the background. Without a success score: its prediction at each, rows appearing as tests finish, best
        first. With one: the ``n`` candidates it rates best (:func:`machagrasp.selection.best`), listed at
        once by P(hold) and hold-tested in that order. A running fill is dropped. With ``wait``, block and
        return the gallery. Raises :class:`MachaGraspError` when the main hand has no model."""
        st = self._state
        with st.lock:
            p = st.primary.predictor
            if p is None:
                raise MachaGraspError(
                    "the main hand has no model", fix="load a checkpoint in the Model panel"
                )
            count = int(n if n is not None else self._panel.size.value)
            if not 1 <= count <= MAX_PROPOSALS:
                raise MachaGraspError(f"a gallery holds 1 … {MAX_PROPOSALS} proposals, not {count}")
            protocol: Protocol = self._protocol()  # type: ignore[assignment]
            ranker = self._ranker_for(p)
            with self._lock:
                self._fills += 1
                task = GalleryTask(
                    st.hand, st.obj, count, protocol, self._seed + 1000 * self._fills,
                    ranker=ranker, model=st.primary.label,
                )  # fmt: skip
                self._view.clear()
                self._view.gallery.by_score = ranker is not None
                self._view.progress(0.0, "starting")
        callbacks = GalleryCallbacks(self._on_progress, self._on_grasp, self._on_done, self._on_ranked)
        self.jobs.start(task, self._predict, callbacks)
        if wait and not self.jobs.wait(timeout):
            raise MachaGraspError(f"the gallery took longer than {timeout:.0f} s")
        return self.grasps()

    def _ranker_for(self, p: Predictor) -> Any:
        """The fills' own copy of the main model ``p`` when it has a success score (made once per model, under
        the view's lock: a model is not thread-safe), else ``None``."""
        if not has_score(p):
            return None
        if self._ranker is None or self._ranker[0] is not p:
            self._ranker = (p, copy.deepcopy(p))
        return self._ranker[1]

    def cancel(self) -> None:
        """Stop filling (the rows so far stay)."""
        self.jobs.cancel()
        with self._lock:
            self._view.progress(100.0, f"cancelled: {self._view.summary()}")

    def drop(self, why: str) -> None:
        """The hand or object changed: drop the running fill and the rows."""
        self.jobs.cancel()
        with self._lock:
            if self._view.gallery.grasps or self.jobs.busy:
                self._view.clear(f"gallery cleared: {why}")

    # Browsing --------------------------------------------------------------------------------------
    def filter(self, only_successes: bool) -> None:
        with self._lock:
            self._view.gallery.only_successes = bool(only_successes)
            self._view.render()

    def step(self, delta: int) -> Grasp | None:
        """Show the listed grasp ``delta`` rows from the shown one (keys J / K); ``None`` for an empty list."""
        with self._state.lock:
            with self._lock:
                g = self._view.step(delta)
            if g is not None:
                self.show(g)
            return g

    def show(self, grasp: Grasp) -> None:
        """Put a gallery grasp into the scene: the wrist, the main hand's articulation and its hold result (the
        compare hand is predicted at the same pose). Raises :class:`MachaGraspError` for a grasp of another
        hand or object."""
        st = self._state
        with st.lock:
            if grasp.hand is not st.hand or grasp.obj is not st.obj:
                raise MachaGraspError(
                    "that grasp belongs to another hand or object", fix="fill the gallery again"
                )
            self._show_pose(grasp.T_object_wrist, grasp.q, grasp.amplitudes, predicted_success(grasp))
            self._outcome(grasp)
            with self._lock:
                self._view.gallery.selected = grasp
                self._view.render()

    def _outcome(self, grasp: Grasp) -> None:
        """Show a shown grasp's hold result as the main hand's last test (under the view's lock)."""
        st = self._state
        if grasp.result is None:
            return
        task = HoldTask(
            PRIMARY,
            st.primary.label,
            st.hand,
            st.obj,
            st.T.copy(),
            st.primary.q.copy(),
            grasp.result.protocol,
        )
        seconds = float(grasp.extra.get("hold_seconds", 0.0))
        self._show_outcome(HoldOutcome(task, grasp.result, None, seconds))

    def deselect(self) -> None:
        """The wrist moved: the scene shows the live view again, no gallery row."""
        with self._lock:
            if self._view.gallery.selected is not None:
                self._view.gallery.selected = None
                self._view.render()

    # The fill's callbacks (its thread) -------------------------------------------------------------
    def _predict(
        self, hand: HandModel, obj: ObjectModel, T: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, str]:
        st = self._state
        with st.lock:
            p = st.primary.predictor
            if hand is not st.hand or obj is not st.obj or p is None:
                raise MachaGraspError("the hand, object or model changed while the gallery filled")
            a, q = predict_one(p, hand, obj, T)
            return a, q, st.primary.label

    def _on_progress(self, value: float, text: str) -> None:
        with self._lock:
            self._view.progress(value, text if value < 100.0 else "")

    def _on_grasp(self, grasp: Grasp) -> None:
        with self._state.lock:
            if grasp.hand is self._state.hand and grasp.obj is self._state.obj:
                with self._lock:
                    self._view.add(grasp)
                    shown = self._view.gallery.selected is grasp
                if shown:  # the row on screen got its test: show its result
                    self._outcome(grasp)

    def _on_ranked(self, rows: list[Grasp]) -> None:
        st = self._state
        with st.lock:
            if rows and rows[0].hand is st.hand and rows[0].obj is st.obj:
                with self._lock:
                    self._view.set_ranked(rows)

    def _on_done(self, error: BaseException | None) -> None:
        with self._lock:
            text = self._view.summary() if error is None else f"**Error:** {error_text(error)}"
            self._view.progress(100.0, text)
