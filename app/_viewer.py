"""The grasp explorer: one viser server and the controllers that make it up, behind one public API.

Everything the viewer *does* is a library call (``load_hand``, ``resolve_object``, the predictor,
``propose_wrist_poses``, ``HoldTester.run``); the app keeps GUI state and draws. :class:`GraspViewer` builds the
parts and delegates each public call to the controller that owns it:

- :class:`~app._live.LiveView` (:mod:`app._live`): the wrist, the modes, the two hands' models and
  articulations (a main model with a success score shows its best-scored hypothesis and its P(hold)), the
  compare hand and the display options;
- :class:`~app._hand_object.HandObjectLoader`: switching hands and objects (choices, typed paths, uploads) and
  the hand analysis' overrides;
- :class:`~app._hold_panel.HoldResults` and :class:`~app._playback.Playback`: hold tests and replaying them;
- :class:`~app._gallery_panel.GraspGallery`: the grasp gallery;
- :class:`~app._exports.Exports`: the export panel's files (through :mod:`machagrasp.export`);
- :class:`~app._adapt_panel.HandAdaptation`: "Adapt to this hand" (``machagrasp adapt`` in a child process).

Below them: :mod:`app._state` (what is shown, and its lock), :mod:`app._models` (which model each hand uses),
:mod:`app._scene` (the 3D scene), :mod:`app._readouts` (the panels' text), :mod:`app._analysis` (the hand
analysis), :mod:`app._loading` with :mod:`app._access`, :mod:`app._archive` and :mod:`app._upload_guard` (what a
choice, path or upload means; which server paths a visitor may name; zipped hands; uploads capped before they
are buffered). :mod:`app._wiring` and :mod:`app._wiring_lab` connect each panel's widgets to its controller.

Threads:
- viser runs GUI and gizmo callbacks in its thread pool;
- one *update worker* applies wrist moves, coalescing a burst of gizmo updates into the newest pose
  (:class:`app._updates.UpdateWorker`);
- hold tests run in their own thread (:class:`app._hold_jobs.HoldJobs`), playback in another;
- galleries fill in their own thread (:class:`app._gallery.GalleryJobs`), each with its own MuJoCo scenes
  (and, ranking by a success score, its own copy of the main model);
- an adaptation runs in a child process in its own process group, watched by a thread
  (:class:`app._adapt_jobs.AdaptJob`); one at a time.

Locks: the view (:class:`~app._state.ViewState`: hand, object, wrist, both hands, every scene update) has one
re-entrant lock, which the controllers take themselves. A controller's own state has its own lock (the
gallery's rows, the hand loads, the proposal sampler, the adaptation's start), always taken after the view's,
never before. Every browser tab shares one scene and one GUI (a demo shows one grasp to a room); several
visitors dragging at once only race to set the newest pose.
"""

from __future__ import annotations

from collections import deque
from pathlib import Path

import numpy as np
import torch
import viser

from machagrasp.errors import MachaGraspError, UploadTooLargeError
from machagrasp.export import Grasp
from machagrasp.hand import HandConfig, HandModel
from machagrasp.objects import ObjectModel
from machagrasp.paths import cache_dir

from ._access import PathPolicy
from ._adapt_jobs import AdaptOutcome
from ._adapt_panel import SIZES, HandAdaptation, use_adapted
from ._analysis import AnalysisDrawing, AnalysisView
from ._archive import ArchiveLimits
from ._config import ViewerConfig
from ._exports import Exports
from ._gallery import GalleryJobs
from ._gallery_panel import MAX_PROPOSALS, GraspGallery
from ._hand_object import HandObjectLoader
from ._hold_jobs import HoldOutcome, SceneCache
from ._hold_panel import HoldResults
from ._live import LiveView
from ._loading import (
    hand_choice,
    hand_choices,
    load_hand_spec,
    load_object_spec,
    object_choice,
    object_choices,
)
from ._models import ModelSlots
from ._panels import Panels, build_panels, set_value
from ._playback import Playback
from ._predictor import Predictor
from ._readouts import Readouts
from ._scene import SceneView
from ._state import PRIMARY, Slot, ViewState
from ._upload_guard import UploadGuard
from ._wiring import wire_callbacks
from ._wiring_lab import wire_lab_callbacks

__all__ = ["GraspViewer"]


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
        if not 1 <= cfg.gallery_size <= MAX_PROPOSALS:
            raise MachaGraspError(f"gallery_size must be 1 … {MAX_PROPOSALS}, got {cfg.gallery_size}")
        self.policy = PathPolicy.make(cfg.host, cfg.allow_paths)
        """Which server paths a visitor may name (the command line's own --hand / --object are trusted)."""
        hand, origin = load_hand_spec(cfg.hand)
        self.state = st = ViewState(
            hand=hand, obj=load_object_spec(cfg.object), origin=origin, object_ref=cfg.object
        )
        self.slots: dict[str, Slot] = st.slots
        self.models = ModelSlots(st, cfg, predictor, compare)

        self.server = viser.ViserServer(host=cfg.host, port=cfg.port, label="MachaGrasp", verbose=verbose)
        self.server.gui.configure_theme(control_width="large", show_share_button=False)
        self.server.scene.set_up_direction("+z")
        self.upload_guard = UploadGuard(self.server, int(cfg.max_upload_mb * 1e6), self._upload_refused)
        self.panels: Panels = self._build_panels()
        self._build_controllers()
        self._wire()
        self.loader.install()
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

    def _build_controllers(self) -> None:
        cfg, st, panels = self.config, self.state, self.panels
        scenes = SceneCache()
        self.scene = SceneView(self.server, st, cfg.n_points)
        self.readouts = Readouts(panels, st, self.models, self.scene)
        self.holds = HoldResults(panels.hold, st, scenes)
        self.playback = Playback(self.server, st, self.scene, panels.hold)
        self.analysis = AnalysisView(self.server.scene, panels.analysis)
        self.live = LiveView(
            st, self.server, self.scene, panels, self.models, self.readouts, self.playback, self.analysis,
            scenes, proposal_seed=cfg.proposal_seed, on_moved=lambda: self.grasp_gallery.deselect(),
        )  # fmt: skip
        self.latencies_ms: deque[float] = self.live.latencies_ms
        """Wrist update -> primary articulation sent (flushed to the clients), per applied update."""
        self.grasp_gallery = GraspGallery(
            self.server.gui, panels.gallery, st, protocol=lambda: str(panels.hold.protocol.value),
            seed=cfg.proposal_seed, show_pose=self.live.show_pose, show_outcome=self.holds.show,
        )  # fmt: skip
        self.loader = HandObjectLoader(
            st, self.live, self.analysis, self.readouts.status, policy=self.policy,
            limits=ArchiveLimits(int(cfg.max_upload_mb * 1e6), int(cfg.max_unpacked_mb * 1e6)),
            max_upload_mb=cfg.max_upload_mb, on_change=self._forget_results,
        )  # fmt: skip
        self.exports = Exports(st, panels.export, self.grasp_gallery)
        self.adaptation = HandAdaptation(
            panels.adapt,
            st,
            lambda: cfg.adapt_dir or cache_dir() / "viewer-adapt",
            lambda outcome: use_adapted(self.live, outcome),
        )

    def _wire(self) -> None:
        status = self.readouts.status
        wire_callbacks(
            self.panels, self.scene.gizmo, status,
            live=self.live, loader=self.loader, holds=self.holds, playback=self.playback,
        )  # fmt: skip
        wire_lab_callbacks(
            self.panels, self.server.gui, status,
            loader=self.loader, gallery=self.grasp_gallery, adaptation=self.adaptation, exports=self.exports,
        )  # fmt: skip

    def _forget_results(self, why: str) -> None:
        """The hand or object changed: its hold results and gallery go (under the view's lock)."""
        self.holds.clear()
        self.grasp_gallery.drop(why)

    def _upload_refused(self, error: UploadTooLargeError, client_id: int) -> None:
        """An upload refused before buffering (viser's event loop): the status line and a red notification."""
        self.readouts.status(f"**Error:** {error}")
        client = self.server.get_clients().get(client_id)
        if client is not None:
            client.add_notification("MachaGrasp", str(error), color="red", auto_close_seconds=10.0)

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
        return self.live.wrist()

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

    @property
    def gallery(self) -> list[Grasp]:
        """The gallery's grasps, best first."""
        return self.grasp_gallery.grasps()

    @property
    def gallery_jobs(self) -> GalleryJobs:
        """The gallery's background fills (``busy`` while one runs)."""
        return self.grasp_gallery.jobs

    @property
    def analysis_drawing(self) -> AnalysisDrawing | None:
        """The shown hand's analysis in the scene."""
        return self.analysis.drawing

    def q(self, slot: str = PRIMARY) -> np.ndarray:
        """(D,) the articulation the ``slot`` hand shows."""
        return self.live.q(slot)

    def amplitudes(self, slot: str = PRIMARY) -> np.ndarray:
        """(K,) the amplitudes behind the ``slot`` hand."""
        return self.live.amplitudes(slot)

    # ------------------------------------------------------------------------------------------------
    # Wrist and models (what the GUI callbacks, the example, the tests and the benchmark call)
    # ------------------------------------------------------------------------------------------------
    def set_wrist(self, T_object_wrist: np.ndarray, *, wait: bool = False, _from_gizmo: bool = False) -> None:
        """Move the wrist to ``T_object_wrist`` (4, 4). In live mode the models run; the newest pose wins when
        updates arrive faster than they are applied."""
        self.live.set_wrist(T_object_wrist, wait=wait, from_gizmo=_from_gizmo)

    def wait_idle(self, timeout: float = 10.0) -> bool:
        """Wait until every requested wrist move has been applied; ``False`` on timeout."""
        return self.live.wait_idle(timeout)

    def reset_wrist(self) -> None:
        """The default pose: the approach axis pointing down at the object's top, palm 0.3·D above it."""
        self.live.reset_wrist()

    def next_proposal(self) -> np.ndarray:
        """Move the wrist to the next pose from the naive proposal sampler; returns it (4, 4)."""
        return self.live.next_proposal()

    def set_mode(self, mode: str) -> None:
        """``MODE_LIVE`` ("Live prediction") or ``MODE_MANUAL`` ("Manual")."""
        self.live.set_mode(mode)

    def predict(self) -> dict[str, np.ndarray]:
        """Run the models at the current wrist now (any mode); returns ``{slot: amplitudes (K,)}``."""
        return self.live.predict()

    def set_amplitudes(self, amplitudes: np.ndarray) -> np.ndarray:
        """Drive the main hand from ``amplitudes`` (K,) (manual mode); returns the decoded q (D,)."""
        return self.live.set_amplitudes(amplitudes)

    def drive_manual(self, amplitudes: np.ndarray) -> None:
        """Decode ``amplitudes`` (K,) into the main hand and draw it (no mode change; the sliders call it)."""
        self.live.drive_manual(amplitudes)

    def set_compare(self, visible: bool | None = None, layout: str | None = None) -> None:
        """Show/hide the compare hand; ``layout``: ``LAYOUT_OVERLAID`` or ``LAYOUT_SIDE`` (through the Compare
        panel's widgets, whose callbacks do the rest)."""
        if visible is not None:
            set_value(self.panels.compare.show, visible)
        if layout is not None:
            set_value(self.panels.compare.layout, layout)

    def load_checkpoint(self, path: str | Path, slot: str = PRIMARY) -> Predictor:
        """Use the checkpoint at ``path`` for ``slot``. Raises :class:`MachaGraspError`."""
        return self.live.load_checkpoint(path, slot)

    def apply_compare_visibility(self) -> None:
        """Draw the compare hand iff it is switched on and has a model; its controls need a model."""
        self.live.apply_compare_visibility()

    # ------------------------------------------------------------------------------------------------
    # Hand and object
    # ------------------------------------------------------------------------------------------------
    def load_hand(self, name_or_path: str | Path) -> HandModel:
        """Switch to another hand (URDF path or bundled name; trusted: no path policy). Raises
        :class:`MachaGraspError`."""
        return self.loader.load_hand(name_or_path)

    def load_hand_choice(self, text: str) -> HandModel:
        """A visitor's hand: a bundled name, or a typed URDF path checked by :attr:`policy` (the path and every
        mesh it names) before anything is read. Raises :class:`MachaGraspError`."""
        return self.loader.load_hand_choice(text)

    def load_hand_archive(self, data: bytes, filename: str) -> HandModel:
        """Switch to a zipped hand (URDF + meshes) from an upload, unpacked into a private folder (see
        :mod:`app._archive`). Raises :class:`~machagrasp.errors.HandArchiveError` and the URDF's errors."""
        return self.loader.load_hand_archive(data, filename)

    def apply_overrides(self, config: HandConfig) -> HandModel:
        """Reload the current hand with ``config`` in place of its ``.hand.toml`` (nothing is written).
        Raises :class:`~machagrasp.errors.HandConfigError` when it names links or joints the hand lacks."""
        return self.loader.apply_overrides(config)

    def save_overrides(self) -> tuple[str, Path | bytes]:
        """The current hand's overrides as ``<stem>.hand.toml``: written beside a URDF loaded from a path (returns
        ``(name, path)``), else returned as bytes for a download (a bundled or uploaded hand)."""
        return self.loader.save_overrides()

    def load_object(self, spec: str | Path, seed: int = 0) -> ObjectModel:
        """Switch to an object: a mesh path, a demo name, an object id (``procedural:<family>:<seed>``,
        ``mesh:<path>[@<scale>]``) or ``procedural/<family>`` (with ``seed``); trusted: no path policy.
        Raises :class:`MachaGraspError`."""
        return self.loader.load_object(spec, seed)

    def load_object_choice(self, spec: str, seed: int = 0) -> ObjectModel:
        """A visitor's object: as :meth:`load_object`, with paths checked by :attr:`policy`."""
        return self.loader.load_object_choice(spec, seed)

    def load_object_bytes(self, data: bytes, filename: str) -> ObjectModel:
        """Switch to an uploaded mesh, parsed in memory (size-limited). Raises :class:`MachaGraspError`."""
        return self.loader.load_object_bytes(data, filename)

    def show_analysis(self, visible: bool) -> None:
        """Draw (or hide) the hand analysis in the scene."""
        self.loader.show_analysis(visible)

    # ------------------------------------------------------------------------------------------------
    # Gallery
    # ------------------------------------------------------------------------------------------------
    def fill_gallery(
        self, n: int | None = None, *, wait: bool = False, timeout: float = 300.0
    ) -> list[Grasp]:
        """Propose ``n`` wrist poses (default: the panel's number) and hold-test the main hand's grasps there
        (the hold-test panel's protocol) in the background. Without a success score: the model's prediction
        at each, rows appearing as tests finish, best first. With one: the ``n`` candidates the score rates
        best, listed at once by P(hold) (each row's ``extra["probability"]``) and hold-tested in that order.
        A running fill is dropped. With ``wait``, block and return the gallery. Raises
        :class:`MachaGraspError` when the main hand has no model."""
        return self.grasp_gallery.fill(n, wait=wait, timeout=timeout)

    def cancel_gallery(self) -> None:
        """Stop filling the gallery (the rows so far stay)."""
        self.grasp_gallery.cancel()

    def filter_gallery(self, only_successes: bool) -> None:
        self.grasp_gallery.filter(only_successes)

    def step_gallery(self, delta: int) -> Grasp | None:
        """Show the listed grasp ``delta`` rows from the shown one (keys J / K); ``None`` for an empty list."""
        return self.grasp_gallery.step(delta)

    def show_grasp(self, grasp: Grasp) -> None:
        """Put a gallery grasp into the scene: the wrist, the main hand's articulation and its hold result (the
        compare hand is predicted at the same pose). Raises :class:`MachaGraspError` for a grasp of another
        hand or object."""
        self.grasp_gallery.show(grasp)

    # ------------------------------------------------------------------------------------------------
    # Exports (bytes for a download; the files are machagrasp.export's)
    # ------------------------------------------------------------------------------------------------
    def current_grasp(self) -> Grasp:
        """The main hand as shown, with the hold result of exactly this pose and articulation if it was tested."""
        return self.exports.current_grasp()

    def export_json(self) -> tuple[str, bytes]:
        """``(file name, JSON)`` of the grasp shown."""
        return self.exports.json()

    def export_mjcf(self) -> tuple[str, bytes]:
        """``(file name, MJCF)``: the hold test's MuJoCo scene with a keyframe at the grasp shown."""
        return self.exports.mjcf()

    def export_gallery(self) -> tuple[str, bytes]:
        """``(file name, .npz)`` of the gallery, best first. Raises :class:`MachaGraspError` when it is empty."""
        return self.exports.gallery()

    def export_snippet(self) -> str:
        """A Python script that rebuilds the grasp shown with the public API (and shows it in the panel)."""
        return self.exports.snippet()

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
        return self.adaptation.run(size, wait=wait, timeout=timeout)

    def cancel_adaptation(self) -> bool:
        """Kill the running adaptation's process group; ``False`` when none runs. A rerun resumes it."""
        return self.adaptation.cancel()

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
        if not self.live.request_stop():
            return
        self.grasp_gallery.jobs.cancel()
        self.adaptation.cancel()
        self.live.join(timeout=5.0)
        self.holds.jobs.wait(timeout=15.0)
        self.grasp_gallery.jobs.wait(timeout=15.0)
        self.server.stop()
        self.loader.remove_upload()
