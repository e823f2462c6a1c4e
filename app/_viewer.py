"""The grasp explorer: one viser server and the parts that make it up, behind one public API.

Everything the viewer *does* is a library call (``load_hand``, ``resolve_object``, the predictor,
``propose_wrist_poses``, ``HoldTester.run``); the app keeps GUI state and draws. The parts, one job each:

- :mod:`app._state`: what is shown (hand, object, wrist, the two slots, view options) and the lock;
- :mod:`app._loading`: what a hand or object choice, path or upload means;
- :mod:`app._models`: which model each hand uses, prediction and decoding;
- :mod:`app._scene`: the 3D scene; :mod:`app._readouts`: the panels' text;
- :mod:`app._hold_panel` and :mod:`app._playback`: hold tests and replaying them;
- :mod:`app._updates`: the update worker; :mod:`app._wiring`: the GUI callbacks, panel by panel.

Threads:
- viser runs GUI and gizmo callbacks in its thread pool;
- one *update worker* applies wrist moves, coalescing a burst of gizmo updates into the newest pose, so a
  drag never queues up predictions; the time from a wrist update to the articulation being sent is
  recorded in :attr:`GraspViewer.latencies_ms`;
- hold tests run in their own thread (:class:`app._hold_jobs.HoldJobs`), playback in another.
All state and scene writes happen under one re-entrant lock; the GUI is shared by every browser tab.
"""

from __future__ import annotations

import threading
import time
import traceback
from collections import deque
from pathlib import Path

import numpy as np
import torch
import viser

from machagrasp.errors import MachaGraspError
from machagrasp.hand import HandModel, load_hand
from machagrasp.objects import ObjectModel
from machagrasp.sim import propose_wrist_poses, wrist_from_surface

from ._config import ViewerConfig
from ._errors import error_text
from ._hold_jobs import HoldOutcome, SceneCache
from ._hold_panel import HoldResults
from ._loading import hand_choice, hand_choices, load_object_spec, load_upload, object_choice, object_choices
from ._models import ModelSlots
from ._panels import MODE_LIVE, MODE_MANUAL, Panels, build_panels, set_value
from ._playback import Playback
from ._predictor import Predictor
from ._readouts import Readouts
from ._scene import SceneView
from ._state import COMPARE, PRIMARY, Slot, ViewState
from ._updates import UpdateWorker, WristRequest
from ._wiring import wire_callbacks

__all__ = ["COMPARE", "PRIMARY", "GraspViewer", "Slot"]


class GraspViewer:
    """The running viewer. Starts serving on construction; :meth:`stop` frees the port.

    Args:
        config: hand, object, checkpoints, host and port.
        predictor, compare: models to use instead of loading checkpoints (tests, scripts). When either is
            given, no checkpoint is loaded for that slot; ``compare=None`` with a given ``predictor`` and
            no ``config.compare`` means no compare hand.
        verbose: let viser print its banner.

    Raises:
        MachaGraspError: the hand or object given in ``config`` cannot be loaded.
    """

    def __init__(
        self,
        config: ViewerConfig | None = None,
        *,
        predictor: Predictor | None = None,
        compare: Predictor | None = None,
        verbose: bool = False,
    ) -> None:
        self.config = cfg = config or ViewerConfig()
        if cfg.torch_threads > 0:
            torch.set_num_threads(cfg.torch_threads)
        self.state = ViewState(hand=load_hand(cfg.hand), obj=load_object_spec(cfg.object))
        self.slots: dict[str, Slot] = self.state.slots
        self.models = ModelSlots(self.state, cfg, predictor, compare)
        self.latencies_ms: deque[float] = deque(maxlen=10_000)
        """Wrist update -> primary articulation sent (flushed to the clients), per applied update."""
        self._proposal_lock = threading.Lock()
        self._rng = np.random.default_rng(cfg.proposal_seed)
        self._scenes = SceneCache()

        self.server = viser.ViserServer(host=cfg.host, port=cfg.port, label="MachaGrasp", verbose=verbose)
        self.server.gui.configure_theme(control_width="large", show_share_button=False)
        self.server.scene.set_up_direction("+z")
        self.panels: Panels = self._build_panels()
        self.scene = SceneView(self.server, self.state, cfg.n_points)
        self.readouts = Readouts(self.panels, self.state, self.models, self.scene)
        self.holds = HoldResults(self.panels.hold, self.state, self._scenes)
        self.playback = Playback(self.server, self.state, self.scene, self.panels.hold)
        wire_callbacks(self)
        self._updates = UpdateWorker(self._apply_wrist, self._on_update_error)

        with self.state.lock:
            self._install_object(self.state.obj)
            self._install_hand(self.state.hand)
        self.reset_wrist()
        self.wait_idle(30.0)

    def _build_panels(self) -> Panels:
        cfg, st = self.config, self.state
        panels = build_panels(
            self.server.gui,
            hands=hand_choices(),
            hand=hand_choice(st.hand, cfg.hand),
            objects=object_choices(),
            object_name=object_choice(st.obj, cfg.object),
            n_sliders=self.models.n_sliders(st.hand),
            max_upload_mb=cfg.max_upload_mb,
        )
        set_value(panels.model.checkpoint, str(st.primary.checkpoint or ""))
        set_value(panels.compare.checkpoint, str(st.compare.checkpoint or ""))
        return panels

    # ------------------------------------------------------------------------------------------------
    # Read-only views (the example, the tests and the benchmark read them)
    # ------------------------------------------------------------------------------------------------
    @property
    def url(self) -> str:
        host = self.server.get_host()
        host = "127.0.0.1" if host in ("0.0.0.0", "") else host
        return f"http://{host}:{self.server.get_port()}"

    @property
    def hand(self) -> HandModel:
        return self.state.hand

    @property
    def obj(self) -> ObjectModel:
        return self.state.obj

    @property
    def T_object_wrist(self) -> np.ndarray:
        """(4, 4) the current wrist pose (object frame)."""
        with self.state.lock:
            return self.state.T.copy()

    @property
    def mode(self) -> str:
        return self.state.mode

    @property
    def n_predictions(self) -> int:
        """Model forward passes run because of a wrist move, "predict now" or a mode switch."""
        return self.models.n_predictions

    @property
    def hold_outcomes(self) -> list[HoldOutcome]:
        return list(self.holds.outcomes)

    def q(self, slot: str = PRIMARY) -> np.ndarray:
        """(D,) the articulation the ``slot`` hand shows."""
        with self.state.lock:
            return self.slots[slot].q.copy()

    def amplitudes(self, slot: str = PRIMARY) -> np.ndarray:
        """(K,) the amplitudes behind the ``slot`` hand."""
        with self.state.lock:
            return self.slots[slot].amplitudes.copy()

    # ------------------------------------------------------------------------------------------------
    # Wrist and models (what the GUI callbacks, the example, the tests and the benchmark call)
    # ------------------------------------------------------------------------------------------------
    def set_wrist(self, T_object_wrist: np.ndarray, *, wait: bool = False, _from_gizmo: bool = False) -> None:
        """Move the wrist to ``T_object_wrist`` (4, 4). In live mode the models run; the newest pose wins when
        updates arrive faster than they are applied."""
        self._updates.request(
            np.array(T_object_wrist, dtype=np.float64).reshape(4, 4), from_gizmo=_from_gizmo
        )
        if wait:
            self.wait_idle()

    def wait_idle(self, timeout: float = 10.0) -> bool:
        """Wait until every requested wrist move has been applied; ``False`` on timeout."""
        return self._updates.wait_idle(timeout)

    def reset_wrist(self) -> None:
        """The default pose: the approach axis pointing down at the object's top, palm 0.3·D above it."""
        top = np.array([0.0, 0.0, float(self.state.obj.mesh.bounds[1][2])])
        self.set_wrist(wrist_from_surface(self.state.hand, top, np.array([0.0, 0.0, 1.0]), 0.3, 0.0))

    def next_proposal(self) -> np.ndarray:
        """Move the wrist to the next pose from the naive proposal sampler; returns it (4, 4)."""
        hand, obj = self.state.hand, self.state.obj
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

    def set_mode(self, mode: str) -> None:
        """``MODE_LIVE`` ("Live prediction") or ``MODE_MANUAL`` ("Manual")."""
        set_value(self.panels.model.mode, mode)  # the callback does the rest

    def predict(self) -> dict[str, np.ndarray]:
        """Run the models at the current wrist now (any mode); returns ``{slot: amplitudes (K,)}``."""
        st = self.state
        with st.lock:
            out = {}
            for slot in self.slots.values():
                if slot.predictor is not None and (slot.name == PRIMARY or st.compare_visible):
                    self.models.predict(slot)
                    out[slot.name] = slot.amplitudes.copy()
            self.scene.draw_hands()
            self.server.flush()
            self.readouts.refresh()
            return out

    def set_amplitudes(self, amplitudes: np.ndarray) -> np.ndarray:
        """Drive the main hand from ``amplitudes`` (K,) (manual mode); returns the decoded q (D,)."""
        with self.state.lock:
            if self.state.mode != MODE_MANUAL:
                self.set_mode(MODE_MANUAL)
            self.drive_manual(np.asarray(amplitudes, dtype=np.float64))
            return self.slots[PRIMARY].q.copy()

    def drive_manual(self, amplitudes: np.ndarray) -> None:
        """Decode ``amplitudes`` (K,) into the main hand and draw it (no mode change; the sliders call it)."""
        with self.state.lock:
            if not self.models.drive_manual(amplitudes):
                return
            self.playback.restore_live_view()
            self.scene.draw_hands()
            self.server.flush()
            self.readouts.refresh()

    def set_compare(self, visible: bool | None = None, layout: str | None = None) -> None:
        """Show/hide the compare hand; ``layout``: ``LAYOUT_OVERLAID`` or ``LAYOUT_SIDE``."""
        if visible is not None:
            set_value(self.panels.compare.show, visible)
        if layout is not None:
            set_value(self.panels.compare.layout, layout)

    def load_checkpoint(self, path: str | Path, slot: str = PRIMARY) -> Predictor:
        """Use the checkpoint at ``path`` for ``slot``. Raises :class:`MachaGraspError`."""
        p = self.models.get(Path(path))
        with self.state.lock:
            self.models.use(slot, p, Path(path))
            self.readouts.models_info()
        self.set_wrist(self.state.T)
        return p

    # ------------------------------------------------------------------------------------------------
    # Hand and object
    # ------------------------------------------------------------------------------------------------
    def load_hand(self, name_or_path: str | Path) -> HandModel:
        """Switch to another hand (URDF path or bundled name). Raises :class:`MachaGraspError`."""
        hand = load_hand(name_or_path)
        with self.state.lock:
            self.playback.stop()
            if self.models.use_default_checkpoints:  # the new hand may ship its own fine-tuned pair
                self.models.setup(None, None, hand)
            self.state.hand = hand
            self._install_hand(hand)
        self.reset_wrist()
        return hand

    def load_object(self, spec: str | Path, seed: int = 0) -> ObjectModel:
        """Switch to an object: a mesh path, a demo name, an object id (``procedural:<family>:<seed>``,
        ``mesh:<path>[@<scale>]``) or ``procedural/<family>`` (with ``seed``). Raises
        :class:`MachaGraspError`."""
        return self._set_object(load_object_spec(spec, seed))

    def load_object_bytes(self, data: bytes, filename: str) -> ObjectModel:
        """Switch to an uploaded mesh, parsed in memory (size-limited). Raises :class:`MachaGraspError`."""
        return self._set_object(load_upload(data, filename, self.config.max_upload_mb))

    def _set_object(self, obj: ObjectModel) -> ObjectModel:
        with self.state.lock:
            self.playback.stop()
            self.state.obj = obj
            self._install_object(obj)
            self.holds.clear()
        self.reset_wrist()
        return obj

    def _install_object(self, obj: ObjectModel) -> None:
        ho = self.panels.hand_object
        self.scene.install_object(obj, show_mesh=ho.show_object.value, show_points=ho.show_points.value)
        self._scenes.warm(self.state.hand, obj)

    def _install_hand(self, hand: HandModel) -> None:
        """(Re)draw both hands for ``hand``; amplitudes back to zero, results cleared, read-outs refreshed."""
        warn = self.scene.install_hands(hand, show_primitives=self.panels.hand_object.show_primitives.value)
        self.models.reset_for_hand(hand)
        self.holds.clear()
        self.readouts.models_info()
        self.apply_compare_visibility()
        self._scenes.warm(hand, self.state.obj)
        self.readouts.status(
            f"Hand **{hand.name}** ({hand.dof} DoF), object **{self.state.obj.name}**"
            + "".join(f"\n\n**Warning:** {w}" for w in warn[:3])
        )

    def apply_compare_visibility(self) -> None:
        """Draw the compare hand iff it is switched on and has a model; its controls need a model."""
        self.scene.apply_compare_visibility()
        self.readouts.compare_controls()

    # ------------------------------------------------------------------------------------------------
    # Hold tests and playback
    # ------------------------------------------------------------------------------------------------
    def run_hold_test(
        self, *, wait: bool = False, timeout: float = 120.0, protocol: str | None = None
    ) -> list[HoldOutcome]:
        """Hold-test every visible hand at the current wrist, in the background, with ``protocol`` (default:
        the panel's selector: ``strict``, ``paper`` or ``dro``). With ``wait``, block until done and return
        the outcomes (else ``[]``). Raises :class:`MachaGraspError` if a test is running."""
        return self.holds.run(wait=wait, timeout=timeout, protocol=protocol)

    def play(self, slot: str = PRIMARY, *, wait: bool = False, fps: float = 30.0) -> None:
        """Play back the recorded object and finger motion of ``slot``'s last hold test in the scene."""
        thread = self.playback.play(slot, fps=fps)
        if wait:
            thread.join()

    def screenshot(
        self, path: str | Path, *, height: int = 720, width: int = 1280, timeout: float = 60.0
    ) -> Path:
        """Render the 3D view in a connected browser tab (viser's ``get_render``) and save it as an image.

        Raises :class:`MachaGraspError` when no tab is connected; viser's ``TimeoutError`` when the tab
        returns no frame within ``timeout`` (software WebGL on a busy CPU can take many seconds a frame)."""
        from PIL import Image

        clients = list(self.server.get_clients().values())
        if not clients:
            raise MachaGraspError("no browser tab is connected", fix=f"open {self.url} first")
        image = clients[0].get_render(height=height, width=width, transport_format="jpeg", timeout=timeout)
        out = Path(path)
        out.parent.mkdir(parents=True, exist_ok=True)
        Image.fromarray(image).save(out)
        return out

    def stop(self) -> None:
        """Stop the server (the port is free afterwards) and the viewer's threads. Idempotent."""
        if not self._updates.request_stop():
            return
        with self.state.lock:
            self.playback.stop()
        self._updates.join(timeout=5.0)
        self.holds.jobs.wait(timeout=15.0)
        self.server.stop()

    # ------------------------------------------------------------------------------------------------
    # The update worker's job
    # ------------------------------------------------------------------------------------------------
    def _apply_wrist(self, req: WristRequest) -> None:
        """Move the wrist; in live mode predict the main hand, send it (the latency stops here), then the
        compare hand."""
        st = self.state
        with st.lock:
            self.playback.restore_live_view()
            st.T = req.T
            if not req.from_gizmo:
                self.scene.set_gizmo(req.T)
            live = st.mode == MODE_LIVE
            if live:
                self.models.predict(st.primary)
            self.scene.draw_hands((PRIMARY,))
            self.server.flush()
            self.latencies_ms.append((time.perf_counter() - req.t0) * 1000.0)
            if live and st.compare_visible:
                self.models.predict(st.compare)
            self.scene.draw_hands((COMPARE,))
            self.server.flush()
            self.readouts.refresh()

    def _on_update_error(self, e: BaseException) -> None:
        traceback.print_exc()
        self.readouts.status(f"**Error:** {error_text(e)}")
