"""The GUI callbacks, one function per panel: each widget event becomes a :class:`~app.GraspViewer` call.

A callback that may fail is wrapped in :func:`app._errors.guard` (the error shows in the status line and as
a notification; the server keeps serving). Values set by the viewer itself arrive with ``event.client`` set
to ``None``; the callbacks that would echo them back ignore those.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import viser
import viser.transforms as vtf

from machagrasp.errors import MachaGraspError

from ._errors import guard
from ._loading import is_procedural_choice
from ._panels import MODE_LIVE, MODE_MANUAL, set_value
from ._state import COMPARE, PRIMARY

if TYPE_CHECKING:
    from ._viewer import GraspViewer


def wire_callbacks(viewer: GraspViewer) -> None:
    """Connect every widget and the wrist gizmo to ``viewer``."""
    _wire_gizmo(viewer)
    _wire_hand_object(viewer)
    _wire_display(viewer)
    _wire_wrist(viewer)
    _wire_model(viewer)
    _wire_eigengrasps(viewer)
    _wire_compare(viewer)
    _wire_hold(viewer)
    _wire_kal(viewer)


def _wire_gizmo(viewer: GraspViewer) -> None:
    @viewer.scene.gizmo.on_update
    async def _(event: viser.TransformControlsEvent) -> None:
        # async: runs on viser's event loop in message order; it only hands the pose to the worker.
        T = np.eye(4)
        T[:3, :3] = vtf.SO3(np.asarray(event.target.wxyz)).as_matrix()
        T[:3, 3] = event.target.position
        viewer.set_wrist(T, _from_gizmo=True)


def _wire_hand_object(viewer: GraspViewer) -> None:
    """Hand and object choices, typed paths and the upload button."""
    ho, status = viewer.panels.hand_object, viewer.readouts.status
    guarded = guard(status)

    @ho.hand.on_update
    @guarded
    def _(event: viser.GuiEvent) -> None:
        if event.client is None:
            return
        status(f"loading hand {ho.hand.value} …")
        try:
            viewer.load_hand_choice(ho.hand.value)
        except Exception:
            if viewer.hand.name in ho.hand.options:  # show the hand that is still loaded
                set_value(ho.hand, viewer.hand.name)
            raise

    @ho.load_hand.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        path = ho.hand_path.value.strip()
        if not path:
            raise MachaGraspError("type a URDF path first", fix="or pick a bundled hand above")
        status(f"loading hand {path} …")
        viewer.load_hand_choice(path)

    @ho.object.on_update
    @guarded
    def _(event: viser.GuiEvent) -> None:
        if event.client is None:
            return
        status(f"loading object {ho.object.value} …")
        viewer.load_object_choice(ho.object.value, seed=int(ho.seed.value))

    @ho.seed.on_update
    @guarded
    def _(event: viser.GuiEvent) -> None:
        if event.client is not None and is_procedural_choice(ho.object.value):
            viewer.load_object_choice(ho.object.value, seed=int(ho.seed.value))

    @ho.load_object.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        path = ho.object_path.value.strip()
        if not path:
            raise MachaGraspError("type a mesh path first", fix="or pick an object above, or upload one")
        status(f"loading object {path} …")
        viewer.load_object_choice(path)

    @ho.upload.on_upload
    @guarded
    def _(_: viser.GuiEvent) -> None:
        f = ho.upload.value
        status(f"parsing {f.name} ({len(f.content) / 1e6:.1f} MB) …")
        viewer.load_object_bytes(f.content, f.name)


def _wire_display(viewer: GraspViewer) -> None:
    """The show-mesh / point-cloud / primitives checkboxes."""
    ho, lock, scene = viewer.panels.hand_object, viewer.state.lock, viewer.scene

    @ho.show_object.on_update
    def _(_: viser.GuiEvent) -> None:
        with lock:
            scene.show_mesh(ho.show_object.value)

    @ho.show_points.on_update
    def _(_: viser.GuiEvent) -> None:
        with lock:
            scene.show_points(ho.show_points.value)

    @ho.show_primitives.on_update
    def _(_: viser.GuiEvent) -> None:
        with lock:
            scene.show_primitives(ho.show_primitives.value)


def _wire_wrist(viewer: GraspViewer) -> None:
    p, guarded = viewer.panels.wrist, guard(viewer.readouts.status)

    @p.next_proposal.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.next_proposal()

    @p.reset.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.reset_wrist()


def _wire_model(viewer: GraspViewer) -> None:
    p, st, guarded = viewer.panels.model, viewer.state, guard(viewer.readouts.status)

    @p.mode.on_update
    @guarded
    def _(_: viser.GuiEvent) -> None:
        with st.lock:
            st.mode = p.mode.value
        if st.mode == MODE_LIVE:
            viewer.set_wrist(st.T)

    @p.predict.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.predict()

    @p.load_checkpoint.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.load_checkpoint(p.checkpoint.value.strip(), PRIMARY)


def _wire_eigengrasps(viewer: GraspViewer) -> None:
    p, st, guarded = viewer.panels.eigengrasps, viewer.state, guard(viewer.readouts.status)
    mode = viewer.panels.model.mode

    for slider in p.sliders:

        @slider.on_update
        @guarded
        def _(event: viser.GuiEvent) -> None:
            if event.client is None:  # set by the viewer itself (live prediction)
                return
            with st.lock:
                if st.mode == MODE_LIVE:
                    set_value(mode, MODE_MANUAL)  # dragging a slider takes over the hand
                viewer.drive_manual(np.array([s.value for s in p.sliders]))

    @p.zero.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.set_amplitudes(np.zeros(len(p.sliders)))


def _wire_compare(viewer: GraspViewer) -> None:
    """Show/hide the compare hand, overlaid or side by side, and its checkpoint."""
    p, st, scene, guarded = viewer.panels.compare, viewer.state, viewer.scene, guard(viewer.readouts.status)
    show_mesh = viewer.panels.hand_object.show_object

    @p.show.on_update
    @guarded
    def _(_: viser.GuiEvent) -> None:
        with st.lock:
            st.compare_visible = bool(p.show.value)
            viewer.apply_compare_visibility()
            scene.install_ghost(show_mesh=show_mesh.value)
            scene.frame_camera()
        viewer.set_wrist(st.T)

    @p.layout.on_update
    @guarded
    def _(_: viser.GuiEvent) -> None:
        with st.lock:
            st.layout = p.layout.value
            scene.install_ghost(show_mesh=show_mesh.value)
            scene.frame_camera()
            scene.draw_hands((COMPARE,))

    @p.load.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.load_checkpoint(p.checkpoint.value.strip(), COMPARE)
        with st.lock:
            viewer.apply_compare_visibility()


def _wire_hold(viewer: GraspViewer) -> None:
    """Run the hold test, choose a recording, play it or scrub through its frames."""
    p, lock, holds, guarded = (
        viewer.panels.hold,
        viewer.state.lock,
        viewer.holds,
        guard(viewer.readouts.status),
    )

    @p.run.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.run_hold_test()

    @p.playback.on_update
    def _(_: viser.GuiEvent) -> None:
        with lock:
            holds.sync_frame_slider()

    @p.play.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        o = holds.chosen()
        if o is not None:
            viewer.play(o.task.slot)

    @p.frame.on_update
    def _(event: viser.GuiEvent) -> None:
        if event.client is None:
            return
        with lock:
            o = holds.chosen()
            if o is not None:
                viewer.playback.scrub(o, int(p.frame.value))


def _wire_kal(viewer: GraspViewer) -> None:
    @viewer.panels.kal.enabled.on_update
    def _(_: viser.GuiEvent) -> None:
        with viewer.state.lock:
            viewer.readouts.kal()
