"""The grasp explorer: one viser server and the parts that make it up, behind one public API.

Everything the viewer *does* is a library call (``load_hand``, ``resolve_object``, the predictor,
``propose_wrist_poses``, ``HoldTester.run``); the app keeps GUI state and draws. The parts, one job each:

- :mod:`app._state`: what is shown (hand, object, wrist, the two slots, view options) and the lock;
- :mod:`app._loading`: what a hand or object choice, path or upload means;
- :mod:`app._models`: which model each hand uses, prediction and decoding;
- :mod:`app._scene`: the 3D scene; :mod:`app._readouts`: the panels' text;
- :mod:`app._hold_panel` and :mod:`app._playback`: hold tests and replaying them;
- :mod:`app._updates`: the update worker; :mod:`app._wiring` / :mod:`app._wiring_lab`: the GUI callbacks,
  panel by panel;
- :mod:`app._access`, :mod:`app._archive`, :mod:`app._upload_guard`: which server paths a visitor may name,
  zipped hands, uploads capped before they are buffered;
- :mod:`app._analysis`: the hand analysis panel and its 3D drawing; :mod:`app._gallery`: the grasp gallery;
  :mod:`app._exports`: the export panel's files (through :mod:`machagrasp.export`);
- :mod:`app._adapt_panel` and :mod:`app._adapt_jobs`: "Adapt to this hand" (``machagrasp adapt`` in a child
  process).

Threads:
- viser runs GUI and gizmo callbacks in its thread pool;
- one *update worker* applies wrist moves, coalescing a burst of gizmo updates into the newest pose, so a
  drag never queues up predictions; the time from a wrist update to the articulation being sent is
  recorded in :attr:`GraspViewer.latencies_ms`;
- hold tests run in their own thread (:class:`app._hold_jobs.HoldJobs`), playback in another.
- galleries fill in their own thread (:class:`app._gallery.GalleryJobs`), each with its own MuJoCo scenes;
- an adaptation runs in a child process in its own process group, watched by a thread
  (:class:`app._adapt_jobs.AdaptJob`); one at a time.
All state and scene writes happen under one re-entrant lock. Every browser tab shares one scene and one GUI
(a demo shows one grasp to a room); several visitors dragging at once only race to set the newest pose.
"""

from __future__ import annotations

import itertools
import threading
import time
import traceback
from collections import deque
from pathlib import Path

import numpy as np
import torch
import viser

from machagrasp._paths import cache_dir
from machagrasp.errors import MachaGraspError, UploadTooLargeError
from machagrasp.export import Grasp, gallery_npz, grasp_json, hand_config_toml, mjcf_scene, save_hand_config
from machagrasp.hand import HandConfig, HandModel
from machagrasp.objects import ObjectModel
from machagrasp.sim import propose_wrist_poses, wrist_from_surface

from . import _exports
from ._access import PathPolicy
from ._adapt_jobs import AdaptOutcome
from ._adapt_panel import SIZES, HandAdaptation, use_adapted
from ._analysis import AnalysisDrawing, fill_overrides
from ._archive import ArchiveLimits
from ._config import ViewerConfig
from ._errors import error_text
from ._gallery import GalleryJobs, GalleryTask, GalleryView
from ._hold_jobs import HoldOutcome, HoldTask, SceneCache, format_outcome
from ._hold_panel import HoldResults
from ._loading import (
    hand_choice,
    hand_choices,
    load_hand_spec,
    load_hand_upload,
    load_object_spec,
    load_upload,
    object_choice,
    object_choices,
    overrides_file,
    reload_hand,
)
from ._models import ModelSlots
from ._panels import MODE_LIVE, MODE_MANUAL, Panels, build_panels, set_value
from ._playback import Playback
from ._predictor import Predictor, predict_one
from ._readouts import Readouts
from ._scene import SceneView
from ._state import COMPARE, PRIMARY, HandOrigin, Slot, ViewState
from ._updates import UpdateWorker, WristRequest
from ._upload_guard import UploadGuard
from ._wiring import wire_callbacks
from ._wiring_lab import wire_lab_callbacks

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
        if not 1 <= cfg.gallery_size <= 32:
            raise MachaGraspError(f"gallery_size must be 1 … 32, got {cfg.gallery_size}")
        self.policy = PathPolicy.make(cfg.host, cfg.allow_paths)
        """Which server paths a visitor may name (the command line's own --hand / --object are trusted)."""
        hand, origin = load_hand_spec(cfg.hand)
        self.state = ViewState(
            hand=hand, obj=load_object_spec(cfg.object), origin=origin, object_ref=cfg.object
        )
        self.slots: dict[str, Slot] = self.state.slots
        self.models = ModelSlots(self.state, cfg, predictor, compare)
        self.latencies_ms: deque[float] = deque(maxlen=10_000)
        """Wrist update -> primary articulation sent (flushed to the clients), per applied update."""
        self._proposal_lock = threading.Lock()
        self._rng = np.random.default_rng(cfg.proposal_seed)
        self._scenes = SceneCache()
        self._hand_lock = threading.Lock()
        """One hand load at a time (an upload's folder is removed only when no load is using it)."""
        self.gallery_jobs = GalleryJobs()
        self._gallery_fills = 0
        self.analysis_drawing: AnalysisDrawing | None = None

        self.server = viser.ViserServer(host=cfg.host, port=cfg.port, label="MachaGrasp", verbose=verbose)
        self.server.gui.configure_theme(control_width="large", show_share_button=False)
        self.server.scene.set_up_direction("+z")
        self.upload_guard = UploadGuard(self.server, int(cfg.max_upload_mb * 1e6), self._on_upload_refused)
        self.panels: Panels = self._build_panels()
        self.scene = SceneView(self.server, self.state, cfg.n_points)
        self.readouts = Readouts(self.panels, self.state, self.models, self.scene)
        self.holds = HoldResults(self.panels.hold, self.state, self._scenes)
        self.playback = Playback(self.server, self.state, self.scene, self.panels.hold)
        self.gallery_view = GalleryView(self.server.gui, self.panels.gallery, self.state, self.show_grasp)
        self.adaptation = HandAdaptation(
            self.panels.adapt, self.state, self._adapt_dir, lambda outcome: use_adapted(self, outcome)
        )
        wire_callbacks(self)
        wire_lab_callbacks(self)
        self._updates = UpdateWorker(self._apply_wrist, self._on_update_error)

        with self.state.lock:
            self._install_object(self.state.obj)
            self._install_hand(self.state.hand, origin)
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
            paths=self.policy.describe(),
            paths_enabled=self.policy.enabled,
            gallery_size=cfg.gallery_size,
            adapt_sizes=tuple(SIZES),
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
            self._refresh()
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
            self._refresh()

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
        """Switch to another hand (URDF path or bundled name; trusted: no path policy). Raises
        :class:`MachaGraspError`."""
        with self._hand_lock:
            hand, origin = load_hand_spec(name_or_path)
            return self._set_hand(hand, origin)

    def load_hand_choice(self, text: str) -> HandModel:
        """A visitor's hand: a bundled name, or a typed URDF path checked by :attr:`policy` (the path and every
        mesh it names) before anything is read. Raises :class:`MachaGraspError`."""
        with self._hand_lock:
            hand, origin = load_hand_spec(text, policy=self.policy)
            return self._set_hand(hand, origin)

    def load_hand_archive(self, data: bytes, filename: str) -> HandModel:
        """Switch to a zipped hand (URDF + meshes) from an upload, unpacked into a private folder (see
        :mod:`app._archive`). Raises :class:`~machagrasp.errors.HandArchiveError` and the URDF's errors."""
        cfg = self.config
        limits = ArchiveLimits(int(cfg.max_upload_mb * 1e6), int(cfg.max_unpacked_mb * 1e6))
        with self._hand_lock:
            hand, origin = load_hand_upload(data, filename, limits)
            try:
                return self._set_hand(hand, origin)
            except BaseException:
                assert origin.upload is not None
                origin.upload.remove()
                raise

    def apply_overrides(self, config: HandConfig) -> HandModel:
        """Reload the current hand with ``config`` in place of its ``.hand.toml`` (nothing is written).
        Raises :class:`~machagrasp.errors.HandConfigError` when it names links or joints the hand lacks."""
        with self._hand_lock:
            origin = self.state.origin
            assert origin is not None
            return self._set_hand(reload_hand(origin, config), origin)

    def save_overrides(self) -> tuple[str, Path | bytes]:
        """The current hand's overrides as ``<stem>.hand.toml``: written beside a URDF loaded from a path (returns
        ``(name, path)``), else returned as bytes for a download (a bundled or uploaded hand)."""
        with self.state.lock:
            hand, origin = self.state.hand, self.state.origin
        assert origin is not None
        target = overrides_file(origin, self.policy)
        if target is None:
            return f"{origin.urdf.stem}.hand.toml", hand_config_toml(hand.config).encode()
        path = save_hand_config(target, hand.config)
        return path.name, path

    def _set_hand(self, hand: HandModel, origin: HandOrigin) -> HandModel:
        with self.state.lock:
            self.playback.stop()
            if self.models.use_default_checkpoints:  # the new hand may ship its own fine-tuned pair
                self.models.setup(None, None, hand)
            previous = self.state.origin
            self.state.hand = hand
            self._install_hand(hand, origin)
            if previous is not None and previous.upload is not None and previous.upload is not origin.upload:
                previous.upload.remove()
        self.reset_wrist()
        return hand

    def load_object(self, spec: str | Path, seed: int = 0) -> ObjectModel:
        """Switch to an object: a mesh path, a demo name, an object id (``procedural:<family>:<seed>``,
        ``mesh:<path>[@<scale>]``) or ``procedural/<family>`` (with ``seed``); trusted: no path policy.
        Raises :class:`MachaGraspError`."""
        return self._set_object(load_object_spec(spec, seed), str(spec))

    def load_object_choice(self, spec: str, seed: int = 0) -> ObjectModel:
        """A visitor's object: as :meth:`load_object`, with paths checked by :attr:`policy`."""
        return self._set_object(load_object_spec(spec, seed, policy=self.policy), spec)

    def load_object_bytes(self, data: bytes, filename: str) -> ObjectModel:
        """Switch to an uploaded mesh, parsed in memory (size-limited). Raises :class:`MachaGraspError`."""
        return self._set_object(load_upload(data, filename, self.config.max_upload_mb), Path(filename).name)

    def _set_object(self, obj: ObjectModel, ref: str) -> ObjectModel:
        with self.state.lock:
            self.playback.stop()
            self.state.obj = obj
            self.state.object_ref = obj.object_id if ref.startswith("procedural/") else ref
            self._install_object(obj)
            self.holds.clear()
            self._drop_gallery("the object changed")
        self.reset_wrist()
        return obj

    def _install_object(self, obj: ObjectModel) -> None:
        ho = self.panels.hand_object
        self.scene.install_object(obj, show_mesh=ho.show_object.value, show_points=ho.show_points.value)
        self._scenes.warm(self.state.hand, obj)

    def _install_hand(self, hand: HandModel, origin: HandOrigin) -> None:
        """(Re)draw both hands for ``hand``; amplitudes back to zero, results cleared, read-outs refreshed."""
        self.state.origin = origin
        warn = self.scene.install_hands(hand, show_primitives=self.panels.hand_object.show_primitives.value)
        self.models.reset_for_hand(hand)
        self.holds.clear()
        self._drop_gallery("the hand changed")
        self.readouts.models_info()
        self.apply_compare_visibility()
        self._scenes.warm(hand, self.state.obj)
        if self.analysis_drawing is not None:
            self.analysis_drawing.remove()
        self.analysis_drawing = AnalysisDrawing(
            self.server.scene, hand, visible=bool(self.panels.analysis.show.value)
        )
        fill_overrides(self.panels.analysis, hand)
        self.readouts.analysis()
        where = {
            "bundled": "bundled",
            "path": "from a path",
            "upload": f"uploaded ({origin.upload and origin.upload.name})",
        }
        self.readouts.status(
            f"Hand **{hand.name}** ({hand.dof} DoF, {where[origin.kind]}), object **{self.state.obj.name}**"
            + "".join(f"\n\n**Warning:** {w}" for w in warn[:3])
        )

    def show_analysis(self, visible: bool) -> None:
        """Draw (or hide) the hand analysis in the scene."""
        with self.state.lock:
            if self.analysis_drawing is not None:
                self.analysis_drawing.set_visible(visible)
                self.analysis_drawing.set_pose(self.state.T, self.state.primary.q)

    # ------------------------------------------------------------------------------------------------
    # Gallery
    # ------------------------------------------------------------------------------------------------
    @property
    def gallery(self) -> list[Grasp]:
        """The gallery's grasps, best first."""
        with self.state.lock:
            return list(self.state.gallery.grasps)

    def fill_gallery(
        self, n: int | None = None, *, wait: bool = False, timeout: float = 300.0
    ) -> list[Grasp]:
        """Propose ``n`` wrist poses (default: the panel's number), predict the main hand at each and hold-test
        them (the hold-test panel's protocol) in the background; rows appear as tests finish, best first. A
        running fill is dropped. With ``wait``, block and return the gallery. Raises
        :class:`MachaGraspError` when the main hand has no model."""
        st = self.state
        with st.lock:
            if st.primary.predictor is None:
                raise MachaGraspError(
                    "the main hand has no model", fix="load a checkpoint in the Model panel"
                )
            count = int(n if n is not None else self.panels.gallery.size.value)
            if not 1 <= count <= 32:
                raise MachaGraspError(f"a gallery holds 1 … 32 proposals, not {count}")
            self._gallery_fills += 1
            task = GalleryTask(
                st.hand, st.obj, count, str(self.panels.hold.protocol.value),  # type: ignore[arg-type]
                self.config.proposal_seed + 1000 * self._gallery_fills,
            )  # fmt: skip
            self.gallery_view.clear()
            self.gallery_view.progress(0.0, "starting")
        self.gallery_jobs.start(
            task, self._gallery_predict, self._gallery_progress, self._gallery_add, self._gallery_done
        )
        if wait and not self.gallery_jobs.wait(timeout):
            raise MachaGraspError(f"the gallery took longer than {timeout:.0f} s")
        return self.gallery

    def cancel_gallery(self) -> None:
        """Stop filling the gallery (the rows so far stay)."""
        self.gallery_jobs.cancel()
        with self.state.lock:
            self.gallery_view.progress(100.0, f"cancelled: {self.gallery_view.summary()}")

    def filter_gallery(self, only_successes: bool) -> None:
        with self.state.lock:
            self.state.gallery.only_successes = bool(only_successes)
            self.gallery_view.render()

    def step_gallery(self, delta: int) -> Grasp | None:
        """Show the listed grasp ``delta`` rows from the shown one (keys J / K); ``None`` for an empty list."""
        with self.state.lock:
            g = self.gallery_view.step(delta)
            if g is not None:
                self.show_grasp(g)
            return g

    def show_grasp(self, grasp: Grasp) -> None:
        """Put a gallery grasp into the scene: the wrist, the main hand's articulation and its hold result (the
        compare hand is predicted at the same pose). Raises :class:`MachaGraspError` for a grasp of another
        hand or object."""
        st = self.state
        with st.lock:
            if grasp.hand is not st.hand or grasp.obj is not st.obj:
                raise MachaGraspError(
                    "that grasp belongs to another hand or object", fix="fill the gallery again"
                )
            self.playback.stop()
            st.T = grasp.T_object_wrist.copy()
            self.scene.set_gizmo(st.T)
            p = st.primary
            p.q = grasp.q.copy()
            if grasp.amplitudes is not None:
                p.amplitudes = np.array(grasp.amplitudes, dtype=np.float64)
            if grasp.result is not None:
                task = HoldTask(
                    PRIMARY, p.label, st.hand, st.obj, st.T.copy(), p.q.copy(), grasp.result.protocol
                )
                p.outcome = HoldOutcome(task, grasp.result, None, float(grasp.extra.get("hold_seconds", 0.0)))
                self.panels.hold.result.content = format_outcome(p.outcome)
            if st.mode == MODE_LIVE and st.compare_visible:
                self.models.predict(st.compare)
            st.gallery.selected = grasp
            self.scene.draw_hands()
            self.server.flush()
            self._refresh()
            self.gallery_view.render()

    def _drop_gallery(self, why: str) -> None:
        """The hand or object changed: drop the running fill and the rows (call under ``state.lock``)."""
        self.gallery_jobs.cancel()
        if self.state.gallery.grasps or self.gallery_jobs.busy:
            self.gallery_view.clear(f"gallery cleared: {why}")

    def _gallery_predict(
        self, hand: HandModel, obj: ObjectModel, T: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, str]:
        st = self.state
        with st.lock:
            p = st.primary.predictor
            if hand is not st.hand or obj is not st.obj or p is None:
                raise MachaGraspError("the hand, object or model changed while the gallery filled")
            a, q = predict_one(p, hand, obj, T)
            return a, q, st.primary.label

    def _gallery_progress(self, value: float, text: str) -> None:
        with self.state.lock:
            self.gallery_view.progress(value, text if value < 100.0 else "")

    def _gallery_add(self, grasp: Grasp) -> None:
        with self.state.lock:
            if grasp.hand is self.state.hand and grasp.obj is self.state.obj:
                self.gallery_view.add(grasp)

    def _gallery_done(self, error: BaseException | None) -> None:
        with self.state.lock:
            text = self.gallery_view.summary() if error is None else f"**Error:** {error_text(error)}"
            self.gallery_view.progress(100.0, text)

    # ------------------------------------------------------------------------------------------------
    # Exports (bytes for a download; the files are machagrasp.export's)
    # ------------------------------------------------------------------------------------------------
    def current_grasp(self) -> Grasp:
        """The main hand as shown, with the hold result of exactly this pose and articulation if it was tested."""
        with self.state.lock:
            return _exports.current_grasp(self.state)

    def export_json(self) -> tuple[str, bytes]:
        """``(file name, JSON)`` of the grasp shown."""
        with self.state.lock:
            g, stem, ckpt = (
                _exports.current_grasp(self.state),
                _exports.file_stem(self.state),
                self.state.primary.checkpoint,
            )
        return f"{stem}_grasp.json", grasp_json(g, checkpoint=ckpt).encode()

    def export_mjcf(self) -> tuple[str, bytes]:
        """``(file name, MJCF)``: the hold test's MuJoCo scene with a keyframe at the grasp shown."""
        with self.state.lock:
            g, stem = _exports.current_grasp(self.state), _exports.file_stem(self.state)
        return f"{stem}_grasp.xml", mjcf_scene(g).encode()

    def export_gallery(self) -> tuple[str, bytes]:
        """``(file name, .npz)`` of the gallery, best first. Raises :class:`MachaGraspError` when it is empty."""
        with self.state.lock:
            grasps, stem = list(self.state.gallery.grasps), _exports.file_stem(self.state)
        if not grasps:
            raise MachaGraspError("the gallery is empty", fix="fill it first (Grasp gallery → Fill gallery)")
        return f"{stem}_gallery.npz", gallery_npz(grasps)

    def export_snippet(self) -> str:
        """A Python script that rebuilds the grasp shown with the public API (and shows it in the panel)."""
        with self.state.lock:
            code = _exports.snippet(self.state)
            origin = self.state.origin
        note = (
            "unzip the uploaded hand beside the script first"
            if origin is not None and origin.kind == "upload"
            else ""
        )
        self.panels.export.snippet.content = _exports.snippet_html(code, note)
        return code

    # ------------------------------------------------------------------------------------------------
    # Adapt to this hand
    # ------------------------------------------------------------------------------------------------
    def adapt_hand(
        self, size: str | None = None, *, wait: bool = False, timeout: float = 3600.0
    ) -> AdaptOutcome | None:
        """Run ``machagrasp adapt`` on the shown hand from the main checkpoint in a child process, with the
        ``size`` options (``Quick`` or ``Standard``; default: the panel's choice); progress and figures show
        in the panel, and on success the adapted checkpoint becomes the main model (the base the compare
        one). With ``wait``, block and return how it ended (else ``None``). Raises :class:`MachaGraspError`
        while another adaptation runs (one at a time), or when the main model is no checkpoint file."""
        self.adaptation.start(size)
        if not wait:
            return None
        if not self.adaptation.job.wait(timeout):
            raise MachaGraspError(f"the adaptation took longer than {timeout:.0f} s (it is still running)")
        return self.adaptation.job.last

    def cancel_adaptation(self) -> bool:
        """Kill the running adaptation's process group; ``False`` when none runs. A rerun resumes it."""
        return self.adaptation.cancel()

    def _adapt_dir(self) -> Path:
        return self.config.adapt_dir or cache_dir() / "viewer-adapt"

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
        """Stop the server (the port is free afterwards) and the viewer's threads; a running adaptation is
        cancelled (its process group killed; a later viewer resumes it) and an uploaded hand's folder is
        removed. Idempotent."""
        if not self._updates.request_stop():
            return
        self.gallery_jobs.cancel()
        self.adaptation.cancel()
        with self.state.lock:
            self.playback.stop()
        self._updates.join(timeout=5.0)
        self.holds.jobs.wait(timeout=15.0)
        self.gallery_jobs.wait(timeout=15.0)
        self.server.stop()
        origin = self.state.origin
        if origin is not None and origin.upload is not None:
            origin.upload.remove()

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
            st.update_ms = (time.perf_counter() - req.t0) * 1000.0
            self.latencies_ms.append(st.update_ms)
            if st.gallery.selected is not None:  # a moved wrist is the live view again
                st.gallery.selected = None
                self.gallery_view.render()
            if live and st.compare_visible:
                self.models.predict(st.compare)
            self.scene.draw_hands((COMPARE,))
            self.server.flush()
            self._refresh()

    def _refresh(self) -> None:
        """Read-outs, the analysis drawing at the shown articulation and the timing line (under the lock)."""
        st = self.state
        self.readouts.refresh()
        d = self.analysis_drawing
        if d is not None and d.visible and len(st.primary.q) == st.hand.dof:
            d.set_pose(st.T, st.primary.q)
        recent = np.fromiter(itertools.islice(reversed(self.latencies_ms), 200), dtype=np.float64)[::-1]
        self.readouts.timing(recent)  # the last 200 updates, without copying the whole history per update

    def _on_update_error(self, e: BaseException) -> None:
        traceback.print_exc()
        self.readouts.status(f"**Error:** {error_text(e)}")

    def _on_upload_refused(self, error: UploadTooLargeError, client_id: int) -> None:
        """An upload refused before buffering (viser's event loop): the status line and a red notification."""
        self.readouts.status(f"**Error:** {error}")
        client = self.server.get_clients().get(client_id)
        if client is not None:
            client.add_notification("MachaGrasp", str(error), color="red", auto_close_seconds=10.0)
