"""The grasp explorer: one viser server, its scene, its panels, and the callbacks that tie them together.

Everything the viewer *does* is a library call (``load_hand``, ``load_object``, the predictor,
``propose_wrist_poses``, ``HoldTester.run``); this module keeps GUI state only.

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
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
import viser
import viser.transforms as vtf

from machagrasp.errors import MachaGraspError
from machagrasp.hand import HandModel, bundled_hands, load_hand
from machagrasp.objects import ObjectModel, list_demo_objects, load_object, load_object_bytes, object_from_id
from machagrasp.objects import procedural as procedural_objects
from machagrasp.sim import propose_wrist_poses, wrist_from_surface

from ._config import ViewerConfig
from ._hand_drawing import NO_JOINT_COLOR, HandDrawing, kal_color, link_dof_index, pose_wxyz
from ._hold_jobs import HoldJobs, HoldOutcome, HoldTask, SceneCache, format_outcome
from ._object_drawing import GHOST_COLOR, ObjectDrawing
from ._panels import (
    LAYOUT_OVERLAID,
    LAYOUT_SIDE,
    MODE_LIVE,
    MODE_MANUAL,
    Panels,
    build_panels,
    set_value,
)
from ._predictor import (
    N_EIGENGRASPS,
    Predictor,
    decode_one,
    default_checkpoints,
    load_predictor,
    n_eigengrasps,
    predict_one,
)

PRIMARY, COMPARE = "primary", "compare"
COMPARE_TINT = (255, 140, 30)
PROCEDURAL_PREFIX = "procedural/"
MAX_PLAYBACK_FRAMES = 240


@dataclass
class Slot:
    """One drawn hand: its model and what it currently shows."""

    name: str
    """``primary`` or ``compare``."""
    predictor: Predictor | None = None
    """The model in use (``None``: none loaded, or it cannot handle the current hand)."""
    loaded: Predictor | None = None
    """The model as loaded, kept across hands that it cannot handle."""
    checkpoint: Path | None = None
    amplitudes: np.ndarray = field(default_factory=lambda: np.zeros(N_EIGENGRASPS))
    """(K,)."""
    q: np.ndarray = field(default_factory=lambda: np.zeros(0))
    """(D,)."""
    drawing: HandDrawing | None = None
    outcome: HoldOutcome | None = None

    @property
    def label(self) -> str:
        if self.predictor is None:
            return "hand" if self.name == PRIMARY else "compare"
        return str(self.predictor.name)


@dataclass
class _Request:
    T: np.ndarray
    t0: float
    from_gizmo: bool
    seq: int


def _err(e: BaseException) -> str:
    return str(e) if isinstance(e, MachaGraspError) else f"{type(e).__name__}: {e}"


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
        self._lock = threading.RLock()
        self._hand: HandModel = load_hand(cfg.hand)
        self._obj: ObjectModel = self._resolve_object(cfg.object, seed=0)
        self._use_default_checkpoints = predictor is None and compare is None and cfg.checkpoint is None
        self._predictor_cache: dict[Path, Predictor] = {}
        self._checkpoint_label = "custom" if predictor is not None else ""
        self._model_errors: list[str] = []
        """Why a checkpoint could not be loaded."""
        self._hand_errors: list[str] = []
        """Why a loaded model cannot handle the current hand."""
        self.slots = {PRIMARY: Slot(PRIMARY), COMPARE: Slot(COMPARE)}
        self._mode = MODE_LIVE
        self._layout = LAYOUT_OVERLAID
        self._compare_visible = True
        self._T = np.eye(4)
        self._proposal_lock = threading.Lock()
        self._rng = np.random.default_rng(cfg.proposal_seed)
        self.n_predictions = 0
        """Model forward passes run because of a wrist move, "predict now" or a mode switch."""
        self.latencies_ms: deque[float] = deque(maxlen=10_000)
        """Wrist update -> primary articulation sent (flushed to the clients), per applied update."""
        self._setup_models(predictor, compare)

        # Server, scene and panels.
        self.server = viser.ViserServer(host=cfg.host, port=cfg.port, label="MachaGrasp", verbose=verbose)
        self.server.gui.configure_theme(control_width="large", show_share_button=False)
        self.server.scene.set_up_direction("+z")
        self._scenes = SceneCache()
        self._jobs = HoldJobs(self._scenes, self._on_hold_progress, self._on_hold_done)
        self._hold_outcomes: list[HoldOutcome] = []
        self._playback_token = 0
        self._playback_thread: threading.Thread | None = None
        self._showing_frame = False
        self.panels: Panels = build_panels(
            self.server.gui,
            hands=sorted(bundled_hands()),
            hand=self._hand.name if self._hand.name in bundled_hands() else cfg.hand,
            objects=[*list_demo_objects(), *(PROCEDURAL_PREFIX + f for f in procedural_objects.FAMILIES)],
            object_name=self._obj.name if self._obj.name in list_demo_objects() else cfg.object,
            n_sliders=max(
                N_EIGENGRASPS, *(n_eigengrasps(s.predictor, self._hand) for s in self.slots.values())
            ),
            max_upload_mb=cfg.max_upload_mb,
        )
        set_value(self.panels.model.checkpoint, str(self.slots[PRIMARY].checkpoint or ""))
        set_value(self.panels.compare.checkpoint, str(self.slots[COMPARE].checkpoint or ""))
        self._grid = self.server.scene.add_grid(
            "/grid", width=1.2, height=1.2, cell_size=0.02, section_size=0.1, plane="xy"
        )
        self._gizmo = self.server.scene.add_transform_controls("/wrist", scale=0.1, depth_test=False)
        self._object_drawing: ObjectDrawing | None = None
        self._ghost: ObjectDrawing | None = None
        self._wire_callbacks()

        # Update worker.
        self._cond = threading.Condition()
        self._pending: _Request | None = None
        self._req_seq = 0
        self._done_seq = 0
        self._stopping = False
        self._worker = threading.Thread(
            target=self._worker_loop, name="machagrasp-viewer-update", daemon=True
        )
        self._worker.start()

        with self._lock:
            self._install_object(self._obj)
            self._install_hand(self._hand)
        self.reset_wrist()
        self.wait_idle(30.0)

    # ------------------------------------------------------------------------------------------------
    # Public API (what the GUI callbacks, the example, the tests and the benchmark call)
    # ------------------------------------------------------------------------------------------------
    @property
    def url(self) -> str:
        host = self.server.get_host()
        host = "127.0.0.1" if host in ("0.0.0.0", "") else host
        return f"http://{host}:{self.server.get_port()}"

    @property
    def hand(self) -> HandModel:
        return self._hand

    @property
    def obj(self) -> ObjectModel:
        return self._obj

    @property
    def T_object_wrist(self) -> np.ndarray:
        """(4, 4) the current wrist pose (object frame)."""
        with self._lock:
            return self._T.copy()

    @property
    def mode(self) -> str:
        return self._mode

    def q(self, slot: str = PRIMARY) -> np.ndarray:
        """(D,) the articulation the ``slot`` hand shows."""
        with self._lock:
            return self.slots[slot].q.copy()

    def amplitudes(self, slot: str = PRIMARY) -> np.ndarray:
        """(K,) the amplitudes behind the ``slot`` hand."""
        with self._lock:
            return self.slots[slot].amplitudes.copy()

    def set_wrist(self, T_object_wrist: np.ndarray, *, wait: bool = False, _from_gizmo: bool = False) -> None:
        """Move the wrist to ``T_object_wrist`` (4, 4). In live mode the models run; the newest pose wins when
        updates arrive faster than they are applied."""
        T = np.array(T_object_wrist, dtype=np.float64).reshape(4, 4)
        with self._cond:
            self._req_seq += 1
            self._pending = _Request(T, time.perf_counter(), _from_gizmo, self._req_seq)
            self._cond.notify_all()
        if wait:
            self.wait_idle()

    def wait_idle(self, timeout: float = 10.0) -> bool:
        """Wait until every requested wrist move has been applied; ``False`` on timeout."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while self._done_seq < self._req_seq:
                left = deadline - time.monotonic()
                if left <= 0:
                    return False
                self._cond.wait(left)
        return True

    def reset_wrist(self) -> None:
        """The default pose: the approach axis pointing down at the object's top, palm 0.3·D above it."""
        top = np.array([0.0, 0.0, float(self._obj.mesh.bounds[1][2])])
        self.set_wrist(wrist_from_surface(self._hand, top, np.array([0.0, 0.0, 1.0]), 0.3, 0.0))

    def next_proposal(self) -> np.ndarray:
        """Move the wrist to the next pose from the naive proposal sampler; returns it (4, 4)."""
        hand, obj = self._hand, self._obj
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
        with self._lock:
            out = {}
            for slot in self.slots.values():
                if slot.predictor is not None and (slot.name == PRIMARY or self._compare_visible):
                    self._predict_slot(slot)
                    out[slot.name] = slot.amplitudes.copy()
            self._draw_hands()
            self.server.flush()
            self._refresh_readouts()
            return out

    def set_amplitudes(self, amplitudes: np.ndarray) -> np.ndarray:
        """Drive the main hand from ``amplitudes`` (K,) (manual mode); returns the decoded q (D,)."""
        with self._lock:
            if self._mode != MODE_MANUAL:
                self.set_mode(MODE_MANUAL)
            self._drive_manual(np.asarray(amplitudes, dtype=np.float64))
            return self.slots[PRIMARY].q.copy()

    def set_compare(self, visible: bool | None = None, layout: str | None = None) -> None:
        """Show/hide the compare hand; ``layout``: ``LAYOUT_OVERLAID`` or ``LAYOUT_SIDE``."""
        if visible is not None:
            set_value(self.panels.compare.show, visible)
        if layout is not None:
            set_value(self.panels.compare.layout, layout)

    def load_hand(self, name_or_path: str | Path) -> HandModel:
        """Switch to another hand (URDF path or bundled name). Raises :class:`MachaGraspError`."""
        hand = load_hand(name_or_path)
        with self._lock:
            self._stop_playback()
            if self._use_default_checkpoints:  # the new hand may ship its own fine-tuned pair
                self._setup_models(None, None, hand=hand)
            self._hand = hand
            self._install_hand(hand)
        self.reset_wrist()
        return hand

    def load_object(self, spec: str | Path, seed: int = 0) -> ObjectModel:
        """Switch to an object: a mesh path, a demo name, ``procedural:<family>:<seed>`` or
        ``procedural/<family>`` (with ``seed``). Raises :class:`MachaGraspError`."""
        return self._set_object(self._resolve_object(str(spec), seed))

    def load_object_bytes(self, data: bytes, filename: str) -> ObjectModel:
        """Switch to an uploaded mesh, parsed in memory (size-limited). Raises :class:`MachaGraspError`."""
        suffix = Path(filename).suffix or ".obj"
        obj = load_object_bytes(
            data,
            suffix,
            name=Path(filename).name,
            max_bytes=int(self.config.max_upload_mb * 1e6),
        )
        return self._set_object(obj)

    def load_checkpoint(self, path: str | Path, slot: str = PRIMARY) -> Predictor:
        """Use the checkpoint at ``path`` for ``slot``. Raises :class:`MachaGraspError`."""
        p = self._get_predictor(Path(path))
        with self._lock:
            self._use_default_checkpoints = False
            self.slots[slot].predictor = self.slots[slot].loaded = p
            self.slots[slot].checkpoint = Path(path)
            self._checkpoint_label = "custom"
            self._model_errors = []
            self._refresh_slider_state()
        self.set_wrist(self._T)
        return p

    def run_hold_test(self, *, wait: bool = False, timeout: float = 120.0) -> list[HoldOutcome]:
        """Hold-test every visible hand at the current wrist, in the background. With ``wait``, block until
        done and return the outcomes (else ``[]``). Raises :class:`MachaGraspError` if a test is running."""
        with self._lock:
            tasks = [
                HoldTask(s.name, s.label, self._hand, self._obj, self._T.copy(), s.q.copy())
                for s in self._visible_slots()
            ]
            if not self._jobs.start(tasks):
                raise MachaGraspError("a hold test is already running", fix="wait for it to finish")
            self.panels.hold.run.disabled = True
        if not wait:
            return []
        if not self._jobs.wait(timeout):
            raise MachaGraspError(f"the hold test took longer than {timeout:.0f} s")
        # on_done ran in the job thread before it ended.
        return list(self._hold_outcomes)

    @property
    def hold_outcomes(self) -> list[HoldOutcome]:
        return list(self._hold_outcomes)

    def play(self, slot: str = PRIMARY, *, wait: bool = False, fps: float = 30.0) -> None:
        """Play back the recorded object and finger motion of ``slot``'s last hold test in the scene."""
        with self._lock:
            outcome = self.slots[slot].outcome
            if outcome is None or outcome.result is None or not outcome.result.trajectory:
                raise MachaGraspError(
                    f"no recorded hold test for the {slot} hand", fix="run a hold test first"
                )
            self._stop_playback()
            self._playback_token += 1
            token = self._playback_token
            self._playback_thread = threading.Thread(
                target=self._playback_loop,
                args=(slot, outcome, token, fps),
                name="machagrasp-playback",
                daemon=True,
            )
            self._playback_thread.start()
            thread = self._playback_thread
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
        with self._cond:
            if self._stopping:
                return
            self._stopping = True
            self._cond.notify_all()
        with self._lock:
            self._stop_playback()
        self._worker.join(timeout=5.0)
        self._jobs.wait(timeout=15.0)
        self.server.stop()

    # ------------------------------------------------------------------------------------------------
    # Models
    # ------------------------------------------------------------------------------------------------
    def _get_predictor(self, path: Path) -> Predictor:
        if path not in self._predictor_cache:
            self._predictor_cache[path] = load_predictor(path)
        return self._predictor_cache[path]

    def _setup_models(
        self, predictor: Predictor | None, compare: Predictor | None, hand: HandModel | None = None
    ) -> None:
        """Fill both slots: injected models (plus any checkpoint path in the config), or the config's
        checkpoint paths, falling back to the hand's default (KAL, MSE) pair."""
        cfg, hand = self.config, hand or self._hand
        errors: list[str] = []
        paths: dict[str, Path | None] = {PRIMARY: cfg.checkpoint, COMPARE: cfg.compare}
        injected = {PRIMARY: predictor, COMPARE: compare}
        if predictor is not None or compare is not None:
            self._checkpoint_label = "custom"
        elif cfg.checkpoint is None or cfg.compare is None:
            try:
                kal, mse, label = default_checkpoints(hand.name)
                paths = {PRIMARY: cfg.checkpoint or kal, COMPARE: cfg.compare or mse}
                self._checkpoint_label = label if cfg.checkpoint is None and cfg.compare is None else "custom"
            except Exception as e:  # the prediction module is young: never let it take the viewer down
                errors.append(_err(e))
                self._checkpoint_label = "none"
        else:
            self._checkpoint_label = "custom"
        for name in (PRIMARY, COMPARE):
            slot = self.slots[name]
            p, path = injected[name], paths[name]
            if p is None and path is not None:
                try:
                    p = self._get_predictor(path)
                except Exception as e:
                    errors.append(f"{name} checkpoint: {_err(e)}")
                    path = None
            slot.predictor = slot.loaded = p
            slot.checkpoint = path if injected[name] is None else None
        self._model_errors = errors

    def _predict_slot(self, slot: Slot) -> None:
        if slot.predictor is None:
            return
        a, q = predict_one(slot.predictor, self._hand, self._obj, self._T)
        slot.amplitudes = a
        slot.q = q
        self.n_predictions += 1

    def _drive_manual(self, amplitudes: np.ndarray) -> None:
        slot = self.slots[PRIMARY]
        if slot.predictor is None:
            return
        K = n_eigengrasps(slot.predictor, self._hand)
        a = np.zeros(K)
        n = min(K, len(amplitudes))
        a[:n] = amplitudes[:n]
        a[min(K, self._hand.dof) :] = 0.0
        slot.amplitudes = a
        slot.q = decode_one(slot.predictor, self._hand, a)
        self._restore_live_view()
        self._draw_hands()
        self.server.flush()
        self._refresh_readouts()

    # ------------------------------------------------------------------------------------------------
    # Scene
    # ------------------------------------------------------------------------------------------------
    def _resolve_object(self, spec: str, seed: int) -> ObjectModel:
        if spec.startswith(PROCEDURAL_PREFIX):
            return procedural_objects.generate(spec[len(PROCEDURAL_PREFIX) :], int(seed))
        if spec.startswith("procedural:"):
            return object_from_id(spec)
        return load_object(spec)

    def _set_object(self, obj: ObjectModel) -> ObjectModel:
        with self._lock:
            self._stop_playback()
            self._obj = obj
            self._install_object(obj)
            self._clear_hold_results()
        self.reset_wrist()
        return obj

    def _side_offset(self) -> np.ndarray:
        return np.array([0.0, 2.0 * float(np.max(self._obj.extent)) + 0.3, 0.0])

    def _compare_T_world(self) -> np.ndarray:
        if self._layout != LAYOUT_SIDE:
            return self._T
        T = self._T.copy()
        T[:3, 3] += self._side_offset()
        return T

    def _install_object(self, obj: ObjectModel) -> None:
        """(Re)draw the object, the grid under it, the ghost copy for side-by-side, and frame the camera."""
        scene = self.server.scene
        if self._object_drawing is not None:
            self._object_drawing.remove()
        self._object_drawing = ObjectDrawing(scene, obj, "/object", n_points=self.config.n_points)
        self._object_drawing.show_mesh(self.panels.hand_object.show_object.value)
        self._object_drawing.show_points(self.panels.hand_object.show_points.value)
        self._install_ghost()
        zmin = float(obj.mesh.bounds[0][2])
        self._grid.position = (0.0, 0.0, zmin)
        self._frame_camera()
        self._scenes.warm(self._hand, obj)

    def _install_ghost(self) -> None:
        if self._ghost is not None:
            self._ghost.remove()
            self._ghost = None
        if self._layout == LAYOUT_SIDE and self._compare_visible:
            self._ghost = ObjectDrawing(
                self.server.scene,
                self._obj,
                "/object_compare",
                color=GHOST_COLOR,
                with_points=False,
                offset=self._side_offset(),
            )
            self._ghost.show_mesh(self.panels.hand_object.show_object.value)

    def _frame_camera(self) -> None:
        r = float(np.max(self._obj.extent))
        d = max(0.22, 2.6 * r)
        position = np.array([0.9 * d, -1.1 * d, 0.8 * d])
        look_at = np.zeros(3)
        if self._layout == LAYOUT_SIDE and self._compare_visible:
            look_at = self._side_offset() / 2
            position = position * 1.6 + look_at
        self.server.initial_camera.position = position
        self.server.initial_camera.look_at = look_at
        for client in self.server.get_clients().values():
            client.camera.position = position
            client.camera.look_at = look_at

    def _install_hand(self, hand: HandModel) -> None:
        """(Re)draw both hands for ``hand``; amplitudes back to zero."""
        scene = self.server.scene
        show_prims = self.panels.hand_object.show_primitives.value
        self._hand_errors = []
        warn: list[str] = []
        for slot in self.slots.values():
            if slot.drawing is not None:
                slot.drawing.remove()
            tint = COMPARE_TINT if slot.name == COMPARE else None
            slot.drawing = HandDrawing(
                scene,
                hand,
                f"/hands/{slot.name}",
                tint=tint,
                opacity=0.55 if slot.name == COMPARE else None,
                show_primitives=show_prims,
            )
            warn += slot.drawing.warnings
            slot.amplitudes = np.zeros(N_EIGENGRASPS)
            slot.q = hand.mid_q.copy()
            slot.predictor = slot.loaded
            if slot.predictor is not None:
                try:
                    slot.amplitudes = np.zeros(n_eigengrasps(slot.predictor, hand))
                    slot.q = decode_one(slot.predictor, hand, slot.amplitudes)
                except Exception as e:  # e.g. more DoF than the model handles: draw the hand, no model
                    self._hand_errors.append(f"{slot.label} on {hand.name}: {_err(e)}")
                    slot.predictor = None
        self._link_dof = link_dof_index(hand)
        self._clear_hold_results()
        self._refresh_slider_state()
        self._apply_compare_visibility()
        self._scenes.warm(hand, self._obj)
        self._set_status(
            f"Hand **{hand.name}** ({hand.dof} DoF), object **{self._obj.name}**"
            + ("".join(f"\n\n**Warning:** {w}" for w in warn[:3]))
        )

    def _visible_slots(self) -> list[Slot]:
        out = [self.slots[PRIMARY]]
        if self._compare_visible and self.slots[COMPARE].predictor is not None:
            out.append(self.slots[COMPARE])
        return out

    def _apply_compare_visibility(self) -> None:
        cmp = self.slots[COMPARE]
        if cmp.drawing is not None:
            cmp.drawing.set_visible(self._compare_visible and cmp.predictor is not None)
        p = self.panels.compare
        p.show.disabled = cmp.predictor is None
        p.layout.disabled = cmp.predictor is None

    def _draw_hands(self, slots: tuple[str, ...] = (PRIMARY, COMPARE)) -> None:
        with self.server.atomic():
            for name in slots:
                slot = self.slots[name]
                if slot.drawing is None:
                    continue
                T = self._T if name == PRIMARY else self._compare_T_world()
                slot.drawing.set_pose(T, slot.q)

    # ------------------------------------------------------------------------------------------------
    # Wrist updates
    # ------------------------------------------------------------------------------------------------
    def _worker_loop(self) -> None:
        while True:
            with self._cond:
                while self._pending is None and not self._stopping:
                    self._cond.wait()
                if self._stopping:
                    return
                req = self._pending
                self._pending = None
            assert req is not None
            try:
                self._apply_wrist(req)
            except Exception as e:  # shown in the GUI; the worker keeps serving
                traceback.print_exc()
                self._set_status(f"**Error:** {_err(e)}")
            with self._cond:
                self._done_seq = max(self._done_seq, req.seq)
                self._cond.notify_all()

    def _apply_wrist(self, req: _Request) -> None:
        with self._lock:
            self._restore_live_view()
            self._T = req.T
            if not req.from_gizmo:
                self._gizmo.wxyz, self._gizmo.position = pose_wxyz(req.T)
            live = self._mode == MODE_LIVE
            primary, compare = self.slots[PRIMARY], self.slots[COMPARE]
            if live:
                self._predict_slot(primary)
            self._draw_hands((PRIMARY,))
            self.server.flush()
            self.latencies_ms.append((time.perf_counter() - req.t0) * 1000.0)
            if live and self._compare_visible:
                self._predict_slot(compare)
            self._draw_hands((COMPARE,))
            self.server.flush()
            self._refresh_readouts()

    # ------------------------------------------------------------------------------------------------
    # Read-outs
    # ------------------------------------------------------------------------------------------------
    def _set_status(self, text: str) -> None:
        self.panels.hand_object.status.content = text

    def _refresh_slider_state(self) -> None:
        primary = self.slots[PRIMARY]
        K = n_eigengrasps(primary.predictor, self._hand)
        for k, s in enumerate(self.panels.eigengrasps.sliders):
            s.disabled = primary.predictor is None or k >= min(K, self._hand.dof)
        label = self._checkpoint_label or "—"
        lines = []
        for slot in self.slots.values():
            role = "main hand" if slot.name == PRIMARY else "compare hand (orange)"
            where = f"`{slot.checkpoint.name}`" if slot.checkpoint else "(given in code)"
            lines.append(f"- {role}: **{slot.label}** {where}" if slot.predictor else f"- {role}: no model")
        info = f"**Checkpoints: {label}**\n\n" + "\n".join(lines)
        if self._model_errors or self._hand_errors:
            info += "\n\n" + "\n\n".join(f"**Warning:** {e}" for e in self._model_errors + self._hand_errors)
        self.panels.model.info.content = info
        self.panels.model.predict.disabled = primary.predictor is None

    def _refresh_readouts(self) -> None:
        """Sliders (programmatic: the slider callbacks ignore it), joint angles, compare table, wrist, KAL."""
        primary, compare = self.slots[PRIMARY], self.slots[COMPARE]
        for k, s in enumerate(self.panels.eigengrasps.sliders):
            v = float(primary.amplitudes[k]) if k < len(primary.amplitudes) else 0.0
            set_value(s, round(float(np.clip(v, s.min, s.max)), 2))
        hand = self._hand
        rows = ["| joint | q | range |", "|---|---|---|"]
        for i, name in enumerate(hand.dof_names):
            prismatic = hand.joint(name).type == "prismatic"
            f, unit = (1000.0, "mm") if prismatic else (180.0 / np.pi, "°")
            rows.append(
                f"| {name} | {primary.q[i] * f:.1f}{unit} | {hand.lower[i] * f:.0f} … {hand.upper[i] * f:.0f} |"
            )
        self.panels.eigengrasps.joints.content = "\n".join(rows)
        if compare.predictor is not None:
            K = max(len(primary.amplitudes), len(compare.amplitudes))
            head = "| | " + " | ".join(f"a{k + 1}" for k in range(K)) + " |"
            sep = "|---" * (K + 1) + "|"

            def row(s: Slot) -> str:
                vals = [f"{s.amplitudes[k]:.2f}" if k < len(s.amplitudes) else "" for k in range(K)]
                return f"| {s.label} | " + " | ".join(vals) + " |"

            dq = np.degrees(np.abs(primary.q - compare.q)) if len(compare.q) == len(primary.q) else None
            tail = f"\n\nmean |Δq| = {float(dq.mean()):.1f}°" if dq is not None and dq.size else ""
            self.panels.compare.amplitudes.content = "\n".join([head, sep, row(primary), row(compare)]) + tail
        else:
            self.panels.compare.amplitudes.content = "no compare checkpoint loaded"
        t = self._T[:3, 3]
        r = vtf.SO3.from_matrix(self._T[:3, :3]).as_rpy_radians()
        rpy = np.degrees([float(r[0]), float(r[1]), float(r[2])])
        self.panels.wrist.readout.content = (
            f"xyz = ({t[0]:+.3f}, {t[1]:+.3f}, {t[2]:+.3f}) m  \n"
            f"rpy = ({rpy[0]:+.0f}, {rpy[1]:+.0f}, {rpy[2]:+.0f})°"
        )
        self._refresh_kal()

    def _refresh_kal(self) -> None:
        enabled = self.panels.kal.enabled.value
        if not enabled:
            for slot in self.slots.values():
                if slot.drawing is not None:
                    slot.drawing.set_link_colors(None)
            self.panels.kal.legend.content = ""
            return
        hand = self._hand
        legend = ""
        for slot in self.slots.values():
            if slot.drawing is None or len(slot.q) != hand.dof:
                continue
            w = hand.kal_weights(slot.q)
            wmax = float(np.max(w))
            colors = [NO_JOINT_COLOR if d < 0 else kal_color(float(w[d]), wmax) for d in self._link_dof]
            slot.drawing.set_link_colors(colors)
            if slot.name == PRIMARY:
                rows = ["| joint | KAL weight |", "|---|---|"]
                rows += [f"| {n} | {float(v):.2f} |" for n, v in zip(hand.dof_names, w)]
                legend = "blue = low, red = high (weights at the shown pose, mean 1); grey: no joint\n\n"
                legend += "\n".join(rows)
        self.panels.kal.legend.content = legend

    # ------------------------------------------------------------------------------------------------
    # Hold tests and playback
    # ------------------------------------------------------------------------------------------------
    def _clear_hold_results(self) -> None:
        self._hold_outcomes = []
        for slot in self.slots.values():
            slot.outcome = None
        p = self.panels.hold
        p.result.content = ""
        p.status.content = ""
        p.playback.options = ("—",)
        set_value(p.playback, "—")
        p.play.disabled = True
        p.frame.disabled = True

    def _on_hold_progress(self, value: float, text: str) -> None:
        p = self.panels.hold
        p.progress.visible = value < 100.0
        p.progress.animated = value < 100.0
        set_value(p.progress, value)
        p.status.content = "" if text == "done" else f"{text} …"

    def _on_hold_done(self, outcomes: list[HoldOutcome]) -> None:
        with self._lock:
            p = self.panels.hold
            p.run.disabled = False
            if any(o.task.hand is not self._hand or o.task.obj is not self._obj for o in outcomes):
                p.result.content = "The hand or object changed while the test ran: run it again."
                return
            self._hold_outcomes = outcomes
            labels = []
            for o in outcomes:
                self.slots[o.task.slot].outcome = o
                labels.append(f"{o.task.label} ({o.task.slot})")
            p.result.content = "\n\n".join(format_outcome(o) for o in outcomes)
            if labels:
                p.playback.options = tuple(labels)
                set_value(p.playback, labels[0])
            self._sync_frame_slider()

    def _outcome_for_choice(self) -> HoldOutcome | None:
        choice = self.panels.hold.playback.value
        for o in self._hold_outcomes:
            if choice == f"{o.task.label} ({o.task.slot})":
                return o
        return None

    def _sync_frame_slider(self) -> None:
        o = self._outcome_for_choice()
        p = self.panels.hold
        n = len(o.result.trajectory) if o is not None and o.result is not None else 0
        p.play.disabled = n == 0
        p.frame.disabled = n == 0
        p.frame.max = max(1, n - 1)
        set_value(p.frame, 0)

    def _show_frame(self, slot_name: str, outcome: HoldOutcome, index: int) -> None:
        """Draw recorded frame ``index``: object pose, wrist pose, fingers."""
        assert outcome.result is not None
        frames = outcome.result.trajectory
        f = frames[int(np.clip(index, 0, len(frames) - 1))]
        side = slot_name == COMPARE and self._layout == LAYOUT_SIDE
        offset = self._side_offset() if side else np.zeros(3)
        T_obj = np.eye(4)
        T_obj[:3, :3] = vtf.SO3(np.asarray(f.object_quat)).as_matrix()
        T_obj[:3, 3] = f.object_pos
        T_wrist = np.eye(4)
        T_wrist[:3, :3] = vtf.SO3(np.asarray(f.wrist_quat)).as_matrix()
        T_wrist[:3, 3] = np.asarray(f.wrist_pos) + offset
        drawing = self._ghost if side else self._object_drawing
        slot = self.slots[slot_name]
        with self.server.atomic():
            if drawing is not None:
                drawing.set_pose(T_obj)
            if slot.drawing is not None:
                slot.drawing.set_pose(T_wrist, np.asarray(f.q))
            if not side:  # overlaid: hide the other hand while its object moves
                other = self.slots[COMPARE if slot_name == PRIMARY else PRIMARY]
                if other.drawing is not None:
                    other.drawing.set_visible(False)
        self._showing_frame = True
        self.panels.hold.status.content = f"Playback {outcome.task.label}: `{f.phase}` t = {f.time:.2f} s"

    def _restore_live_view(self) -> None:
        """Undo a playback frame: object at rest, both hands at the live state."""
        if not self._showing_frame:
            return
        self._showing_frame = False
        with self.server.atomic():
            if self._object_drawing is not None:
                self._object_drawing.rest()
            if self._ghost is not None:
                self._ghost.rest()
            primary = self.slots[PRIMARY].drawing
            if primary is not None:
                primary.set_visible(True)
            self._apply_compare_visibility()
            self._draw_hands()
        self.panels.hold.status.content = ""

    def _stop_playback(self) -> None:
        self._playback_token += 1
        self._restore_live_view()

    def _playback_loop(self, slot: str, outcome: HoldOutcome, token: int, fps: float) -> None:
        assert outcome.result is not None
        n = len(outcome.result.trajectory)
        step = max(1, int(np.ceil(n / MAX_PLAYBACK_FRAMES)))
        indices = [*range(0, n, step), n - 1]
        for i in indices:
            with self._lock:
                if token != self._playback_token:
                    return
                self._show_frame(slot, outcome, i)
                set_value(self.panels.hold.frame, i)  # programmatic: the slider callback ignores it
            time.sleep(1.0 / fps)
        time.sleep(0.5)
        with self._lock:
            if token == self._playback_token:
                self._restore_live_view()

    # ------------------------------------------------------------------------------------------------
    # Callbacks
    # ------------------------------------------------------------------------------------------------
    def _guard(self, fn: Callable[[viser.GuiEvent], None]) -> Callable[[viser.GuiEvent], None]:
        """Run a GUI callback, turning any error into a message in the panel and a notification."""

        def wrapped(event: viser.GuiEvent) -> None:
            try:
                fn(event)
            except Exception as e:
                if not isinstance(e, MachaGraspError):
                    traceback.print_exc()
                self._set_status(f"**Error:** {_err(e)}")
                if event.client is not None:
                    event.client.add_notification("MachaGrasp", _err(e), color="red", auto_close_seconds=8.0)

        return wrapped

    def _wire_callbacks(self) -> None:
        P = self.panels
        ho = P.hand_object

        @self._gizmo.on_update
        async def _(event: viser.TransformControlsEvent) -> None:
            # async: runs on viser's event loop in message order; it only hands the pose to the worker.
            T = np.eye(4)
            T[:3, :3] = vtf.SO3(np.asarray(event.target.wxyz)).as_matrix()
            T[:3, 3] = event.target.position
            self.set_wrist(T, _from_gizmo=True)

        @ho.hand.on_update
        @self._guard
        def _(event: viser.GuiEvent) -> None:
            if event.client is None:
                return
            self._set_status(f"loading hand {ho.hand.value} …")
            try:
                self.load_hand(ho.hand.value)
            except Exception:
                if self._hand.name in ho.hand.options:  # show the hand that is still loaded
                    set_value(ho.hand, self._hand.name)
                raise

        @ho.load_hand.on_click
        @self._guard
        def _(event: viser.GuiEvent) -> None:
            path = ho.hand_path.value.strip()
            if not path:
                raise MachaGraspError("type a URDF path first", fix="or pick a bundled hand above")
            self._set_status(f"loading hand {path} …")
            self.load_hand(path)

        @ho.object.on_update
        @self._guard
        def _(event: viser.GuiEvent) -> None:
            if event.client is None:
                return
            self._set_status(f"loading object {ho.object.value} …")
            self.load_object(ho.object.value, seed=int(ho.seed.value))

        @ho.seed.on_update
        @self._guard
        def _(event: viser.GuiEvent) -> None:
            if event.client is not None and ho.object.value.startswith(PROCEDURAL_PREFIX):
                self.load_object(ho.object.value, seed=int(ho.seed.value))

        @ho.load_object.on_click
        @self._guard
        def _(event: viser.GuiEvent) -> None:
            path = ho.object_path.value.strip()
            if not path:
                raise MachaGraspError("type a mesh path first", fix="or pick an object above, or upload one")
            self._set_status(f"loading object {path} …")
            self.load_object(path)

        @ho.upload.on_upload
        @self._guard
        def _(event: viser.GuiEvent) -> None:
            f = ho.upload.value
            self._set_status(f"parsing {f.name} ({len(f.content) / 1e6:.1f} MB) …")
            self.load_object_bytes(f.content, f.name)

        @ho.show_object.on_update
        def _(_: viser.GuiEvent) -> None:
            with self._lock:
                for d in (self._object_drawing, self._ghost):
                    if d is not None:
                        d.show_mesh(ho.show_object.value)

        @ho.show_points.on_update
        def _(_: viser.GuiEvent) -> None:
            with self._lock:
                if self._object_drawing is not None:
                    self._object_drawing.show_points(ho.show_points.value)

        @ho.show_primitives.on_update
        def _(_: viser.GuiEvent) -> None:
            with self._lock:
                for slot in self.slots.values():
                    if slot.drawing is not None:
                        slot.drawing.show_primitives(ho.show_primitives.value)

        @P.wrist.next_proposal.on_click
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            self.next_proposal()

        @P.wrist.reset.on_click
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            self.reset_wrist()

        @P.model.mode.on_update
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            with self._lock:
                self._mode = P.model.mode.value
            if self._mode == MODE_LIVE:
                self.set_wrist(self._T)

        @P.model.predict.on_click
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            self.predict()

        @P.model.load_checkpoint.on_click
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            self.load_checkpoint(P.model.checkpoint.value.strip(), PRIMARY)

        for slider in P.eigengrasps.sliders:

            @slider.on_update
            @self._guard
            def _(event: viser.GuiEvent) -> None:
                if event.client is None:  # set by the viewer itself (live prediction)
                    return
                with self._lock:
                    if self._mode == MODE_LIVE:
                        set_value(P.model.mode, MODE_MANUAL)  # dragging a slider takes over the hand
                    self._drive_manual(np.array([s.value for s in P.eigengrasps.sliders]))

        @P.eigengrasps.zero.on_click
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            self.set_amplitudes(np.zeros(len(P.eigengrasps.sliders)))

        @P.compare.show.on_update
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            with self._lock:
                self._compare_visible = bool(P.compare.show.value)
                self._apply_compare_visibility()
                self._install_ghost()
                self._frame_camera()
            self.set_wrist(self._T)

        @P.compare.layout.on_update
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            with self._lock:
                self._layout = P.compare.layout.value
                self._install_ghost()
                self._frame_camera()
                self._draw_hands((COMPARE,))

        @P.compare.load.on_click
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            self.load_checkpoint(P.compare.checkpoint.value.strip(), COMPARE)
            with self._lock:
                self._apply_compare_visibility()

        @P.hold.run.on_click
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            self.run_hold_test()

        @P.hold.playback.on_update
        def _(_: viser.GuiEvent) -> None:
            with self._lock:
                self._sync_frame_slider()

        @P.hold.play.on_click
        @self._guard
        def _(_: viser.GuiEvent) -> None:
            o = self._outcome_for_choice()
            if o is not None:
                self.play(o.task.slot)

        @P.hold.frame.on_update
        def _(event: viser.GuiEvent) -> None:
            if event.client is None:
                return
            with self._lock:
                o = self._outcome_for_choice()
                if o is not None and o.result is not None and o.result.trajectory:
                    self._playback_token += 1  # stop a running playback; keep this frame shown
                    self._show_frame(o.task.slot, o, int(P.hold.frame.value))

        @P.kal.enabled.on_update
        def _(_: viser.GuiEvent) -> None:
            with self._lock:
                self._refresh_kal()
