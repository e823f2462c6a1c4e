"""The live view: the wrist, the two drawn hands, the models that articulate them, and the display options.

Every wrist move (the gizmo, a script, a proposal, a mode switch) goes through one update worker
(:class:`app._updates.UpdateWorker`), which coalesces a burst of moves into the newest pose, so that a drag never
queues up predictions. In live mode the models run at each applied pose; the time from a move being
requested to the main hand being sent is kept in :attr:`LiveView.latencies_ms`. Manual mode hands the main
hand to the amplitude sliders.

:class:`LiveView` reads and writes :class:`~app._state.ViewState` under its lock, which it takes itself.
"""

from __future__ import annotations

import itertools
import threading
import time
import traceback
from collections import deque
from collections.abc import Callable
from pathlib import Path

import numpy as np
import viser

from machagrasp.errors import MachaGraspError
from machagrasp.hand import HandModel
from machagrasp.objects import ObjectModel
from machagrasp.sim import propose_wrist_poses, wrist_from_surface

from ._analysis import AnalysisView
from ._errors import error_text
from ._hold_jobs import SceneCache
from ._models import ModelSlots
from ._panels import MODE_LIVE, MODE_MANUAL, Panels, set_value
from ._playback import Playback
from ._predictor import PredictedSuccess, Predictor
from ._readouts import Readouts
from ._scene import SceneView
from ._state import COMPARE, PRIMARY, ViewState
from ._updates import UpdateWorker, WristRequest

TIMING_WINDOW = 200
"""The updates the timing line's percentiles cover."""


class LiveView:
    """Moves the wrist, runs the models and draws both hands.

    Args:
        state: the view (its lock guards every read, write and scene update here).
        server: the viser server (flushed once the main hand is drawn).
        scene: the 3D scene.
        panels: the widgets (mode, sliders, checkpoints and display options are read and set here).
        models: the models behind the two hands.
        readouts: the panels' text.
        playback: the hold-test playback (a wrist move or a slider drag puts the live view back).
        analysis: the hand analysis, drawn at the shown pose.
        scenes: the MuJoCo scenes of the current (hand, object) (the proposal sampler's).
        proposal_seed: seed of the "next proposal" sampler.
        on_moved: called under the view's lock after each applied wrist move.
    """

    def __init__(
        self,
        state: ViewState,
        server: viser.ViserServer,
        scene: SceneView,
        panels: Panels,
        models: ModelSlots,
        readouts: Readouts,
        playback: Playback,
        analysis: AnalysisView,
        scenes: SceneCache,
        *,
        proposal_seed: int,
        on_moved: Callable[[], None],
    ) -> None:
        self._state, self._server, self._scene, self._panels = state, server, scene, panels
        self.models, self._readouts, self._playback, self._analysis = models, readouts, playback, analysis
        self._scenes, self._on_moved = scenes, on_moved
        self.latencies_ms: deque[float] = deque(maxlen=10_000)
        """Wrist update -> primary articulation sent (flushed to the clients), per applied update."""
        self._proposal_lock = threading.Lock()
        self._rng = np.random.default_rng(proposal_seed)
        self._updates = UpdateWorker(self._apply_wrist, self._on_update_error)

    # Reading ---------------------------------------------------------------------------------------
    def wrist(self) -> np.ndarray:
        """(4, 4) the current wrist pose (object frame)."""
        with self._state.lock:
            return self._state.T.copy()

    def q(self, slot: str = PRIMARY) -> np.ndarray:
        """(D,) the articulation the ``slot`` hand shows."""
        with self._state.lock:
            return self._state.slots[slot].q.copy()

    def amplitudes(self, slot: str = PRIMARY) -> np.ndarray:
        """(K,) the amplitudes behind the ``slot`` hand."""
        with self._state.lock:
            return self._state.slots[slot].amplitudes.copy()

    def shown_hand(self) -> HandModel:
        """The hand shown now."""
        with self._state.lock:
            return self._state.hand

    # The wrist -------------------------------------------------------------------------------------
    def set_wrist(self, T_object_wrist: np.ndarray, *, wait: bool = False, from_gizmo: bool = False) -> None:
        """Move the wrist to ``T_object_wrist`` (4, 4); the newest pose wins when updates arrive faster than
        they are applied. ``from_gizmo``: the gizmo sent it (and need not be moved)."""
        self._updates.request(np.array(T_object_wrist, dtype=np.float64).reshape(4, 4), from_gizmo=from_gizmo)
        if wait:
            self.wait_idle()

    def wait_idle(self, timeout: float = 10.0) -> bool:
        """Wait until every requested wrist move has been applied; ``False`` on timeout."""
        return self._updates.wait_idle(timeout)

    def reset_wrist(self) -> None:
        """The default pose: the approach axis pointing down at the object's top, palm 0.3·D above it."""
        st = self._state
        top = np.array([0.0, 0.0, float(st.obj.mesh.bounds[1][2])])
        self.set_wrist(wrist_from_surface(st.hand, top, np.array([0.0, 0.0, 1.0]), 0.3, 0.0))

    def next_proposal(self) -> np.ndarray:
        """Move the wrist to the next pose from the naive proposal sampler; returns it (4, 4)."""
        hand, obj = self._state.hand, self._state.obj
        with self._proposal_lock:
            scene = self._scenes.proposal_scene(hand, obj)
            points, normals = obj.sample_surface(1024, seed=0)
            props = propose_wrist_poses(scene, points, normals, 1, self._rng)
        if len(props.T_object_wrist) == 0:
            raise MachaGraspError(
                "the proposal sampler found no collision-free wrist pose",
                fix="try again, or another object",
            )
        T = props.T_object_wrist[0]
        self.set_wrist(T)
        return T

    def show_pose(
        self,
        T_object_wrist: np.ndarray,
        q: np.ndarray,
        amplitudes: np.ndarray | None,
        success: PredictedSuccess | None = None,
    ) -> None:
        """Show the main hand at ``T_object_wrist`` (4, 4) with ``q`` (D,) (and its ``amplitudes`` (K,), when
        known, and the success score's ``success``), as a gallery row does; in live mode the compare hand is
        predicted there."""
        st = self._state
        with st.lock:
            self._playback.stop()
            st.T = np.array(T_object_wrist, dtype=np.float64)
            self._scene.set_gizmo(st.T)
            st.primary.q = q.copy()
            st.primary.success = success
            if amplitudes is not None:
                st.primary.amplitudes = np.array(amplitudes, dtype=np.float64)
            if st.mode == MODE_LIVE and st.compare_visible:
                self.models.predict(st.compare)
            self._draw()

    # Models and sliders ----------------------------------------------------------------------------
    def set_mode(self, mode: str) -> None:
        """``MODE_LIVE`` or ``MODE_MANUAL``, through the mode dropdown (whose callback calls :meth:`apply_mode`)."""
        set_value(self._panels.model.mode, mode)

    def apply_mode(self, mode: str) -> None:
        """The mode dropdown changed: live mode predicts at the current wrist at once."""
        with self._state.lock:
            self._state.mode = mode
        if mode == MODE_LIVE:
            self.set_wrist(self._state.T)

    def predict(self) -> dict[str, np.ndarray]:
        """Run the models at the current wrist now (any mode); returns ``{slot: amplitudes (K,)}``."""
        st = self._state
        with st.lock:
            out = {}
            for slot in st.slots.values():
                if slot.predictor is not None and (slot.name == PRIMARY or st.compare_visible):
                    self.models.predict(slot)
                    out[slot.name] = slot.amplitudes.copy()
            self._draw()
            return out

    def set_amplitudes(self, amplitudes: np.ndarray) -> np.ndarray:
        """Drive the main hand from ``amplitudes`` (K,) (switching to manual mode); returns the decoded q (D,)."""
        with self._state.lock:
            self._take_over()
            self.drive_manual(np.asarray(amplitudes, dtype=np.float64))
            return self._state.primary.q.copy()

    def drive_from_sliders(self) -> None:
        """A slider was dragged: the sliders take the main hand over from the model (manual mode)."""
        with self._state.lock:
            self._take_over()
            self.drive_manual(np.array([s.value for s in self._panels.eigengrasps.sliders]))

    def drive_manual(self, amplitudes: np.ndarray) -> None:
        """Decode ``amplitudes`` (K,) into the main hand and draw it (no mode change)."""
        with self._state.lock:
            if not self.models.drive_manual(amplitudes):
                return
            self._playback.restore_live_view()
            self._draw()

    def load_checkpoint(self, path: str | Path, slot: str = PRIMARY) -> Predictor:
        """Use the checkpoint at ``path`` for ``slot``. Raises :class:`MachaGraspError`."""
        p = self.models.get(Path(path))
        with self._state.lock:
            self.models.use(slot, p, Path(path))
            self._readouts.models_info()
        self.set_wrist(self._state.T)
        return p

    def use_checkpoints(self, main: Path, compare: Path) -> None:
        """``main`` (read again from disk) as the main model and ``compare`` as the compare one, both named in
        the Model and Compare panels."""
        self.models.forget(main)
        self.load_checkpoint(main, PRIMARY)
        self.load_checkpoint(compare, COMPARE)
        with self._state.lock:
            set_value(self._panels.model.checkpoint, str(main))
            set_value(self._panels.compare.checkpoint, str(compare))
            self.apply_compare_visibility()

    # The compare hand and the display --------------------------------------------------------------
    def show_compare(self, visible: bool, *, show_mesh: bool) -> None:
        """Show or hide the compare hand (and, side by side, its copy of the object)."""
        st = self._state
        with st.lock:
            st.compare_visible = visible
            self.apply_compare_visibility()
            self._scene.install_ghost(show_mesh=show_mesh)
            self._scene.frame_camera()
        self.set_wrist(st.T)

    def set_layout(self, layout: str, *, show_mesh: bool) -> None:
        """``LAYOUT_OVERLAID`` or ``LAYOUT_SIDE`` for the compare hand."""
        with self._state.lock:
            self._state.layout = layout
            self._scene.install_ghost(show_mesh=show_mesh)
            self._scene.frame_camera()
            self._scene.draw_hands((COMPARE,))

    def apply_compare_visibility(self) -> None:
        """Draw the compare hand iff it is switched on and has a model; its controls need a model."""
        with self._state.lock:
            self._scene.apply_compare_visibility()
            self._readouts.compare_controls()

    def show_object_mesh(self, visible: bool) -> None:
        with self._state.lock:
            self._scene.show_mesh(visible)

    def show_points(self, visible: bool) -> None:
        with self._state.lock:
            self._scene.show_points(visible)

    def show_primitives(self, visible: bool) -> None:
        with self._state.lock:
            self._scene.show_primitives(visible)

    def show_colours(self) -> None:
        """Colour the hands as the KAL panel's and the Model panel's checkboxes say (KAL weights, P(hold))."""
        with self._state.lock:
            self._readouts.success()
            self._readouts.colours()

    # A new hand or object --------------------------------------------------------------------------
    def show_hand(self, hand: HandModel, *, follow_defaults: bool) -> list[str]:
        """Draw both hands for ``hand`` at zero amplitudes (a model that cannot handle it is set aside);
        ``follow_defaults``: load the hand's own default pair when the viewer follows the defaults. Returns
        the drawing's warnings (e.g. missing meshes)."""
        st = self._state
        with st.lock:
            self._playback.stop()
            if follow_defaults and self.models.use_default_checkpoints:
                self.models.setup(None, None, hand)
            st.hand = hand
            ho = self._panels.hand_object
            warnings = self._scene.install_hands(hand, show_primitives=ho.show_primitives.value)
            self.models.reset_for_hand(hand)
            self._readouts.models_info()
            self.apply_compare_visibility()
            self._scenes.warm(hand, st.obj)
            return warnings

    def show_object(self, obj: ObjectModel) -> None:
        """Draw ``obj`` (and the ghost copy, grid and camera that go with it)."""
        st = self._state
        with st.lock:
            self._playback.stop()
            st.obj = obj
            ho = self._panels.hand_object
            self._scene.install_object(obj, show_mesh=ho.show_object.value, show_points=ho.show_points.value)
            self._scenes.warm(st.hand, obj)

    # Stopping --------------------------------------------------------------------------------------
    def request_stop(self) -> bool:
        """Tell the update worker to end; ``False`` when it was told already."""
        return self._updates.request_stop()

    def join(self, timeout: float) -> None:
        """Stop a playback and wait for the update worker to end."""
        with self._state.lock:
            self._playback.stop()
        self._updates.join(timeout=timeout)

    # The update worker's job -----------------------------------------------------------------------
    def _apply_wrist(self, req: WristRequest) -> None:
        """Move the wrist; in live mode predict the main hand, send it (the latency stops here), then the
        compare hand."""
        st = self._state
        with st.lock:
            self._playback.restore_live_view()
            st.T = req.T
            if not req.from_gizmo:
                self._scene.set_gizmo(req.T)
            live = st.mode == MODE_LIVE
            if live:
                self.models.predict(st.primary)
            self._scene.draw_hands((PRIMARY,))
            self._server.flush()
            st.update_ms = (time.perf_counter() - req.t0) * 1000.0
            self.latencies_ms.append(st.update_ms)
            self._on_moved()
            if live and st.compare_visible:
                self.models.predict(st.compare)
            self._scene.draw_hands((COMPARE,))
            self._server.flush()
            self._refresh()

    def _take_over(self) -> None:
        """Manual mode (under the lock), through the dropdown."""
        if self._state.mode != MODE_MANUAL:
            self.set_mode(MODE_MANUAL)

    def _draw(self) -> None:
        """Both hands, sent, and the read-outs (under the lock)."""
        self._scene.draw_hands()
        self._server.flush()
        self._refresh()

    def _refresh(self) -> None:
        """Read-outs, the analysis drawing at the shown articulation and the timing line (under the lock)."""
        st = self._state
        self._readouts.refresh()
        self._analysis.follow(st.T, st.primary.q)
        recent = np.fromiter(itertools.islice(reversed(self.latencies_ms), TIMING_WINDOW), dtype=np.float64)
        self._readouts.timing(recent[::-1])

    def _on_update_error(self, e: BaseException) -> None:
        traceback.print_exc()
        self._readouts.status(f"**Error:** {error_text(e)}")
