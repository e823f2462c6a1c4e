"""The GUI callbacks of the core panels, one function per panel: each widget event becomes a call on the
controller that owns the panel (the live view, the hand and object loader, the hold test and its playback).

A callback that may fail is wrapped in :func:`app._errors.guard` (the error shows in the status line and as
a notification; the server keeps serving). Values set by the viewer itself arrive with ``event.client`` set
to ``None``; the callbacks that would echo them back ignore those.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import viser
import viser.transforms as vtf

from machagrasp.errors import MachaGraspError

from ._errors import guard
from ._hand_object import HandObjectLoader
from ._hold_panel import HoldResults
from ._live import LiveView
from ._loading import is_procedural_choice
from ._panels import Panels, set_value
from ._playback import Playback
from ._state import COMPARE, PRIMARY


def wire_callbacks(
    panels: Panels,
    gizmo: viser.TransformControlsHandle,
    status: Callable[[str], None],
    *,
    live: LiveView,
    loader: HandObjectLoader,
    holds: HoldResults,
    playback: Playback,
) -> None:
    """Connect the wrist ``gizmo`` and the core panels' widgets to their controllers; errors go to ``status``."""
    guarded = guard(status)
    _wire_gizmo(gizmo, live)
    _wire_hand_object(panels, loader, status)
    _wire_display(panels, live)

    @panels.wrist.next_proposal.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        live.next_proposal()

    @panels.wrist.reset.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        live.reset_wrist()

    _wire_model(panels, live, status)
    _wire_compare(panels, live, status)
    _wire_hold(panels, holds, playback, status)


def _wire_gizmo(gizmo: viser.TransformControlsHandle, live: LiveView) -> None:
    @gizmo.on_update
    async def _(event: viser.TransformControlsEvent) -> None:
        # async: runs on viser's event loop in message order; it only hands the pose to the worker.
        T = np.eye(4)
        T[:3, :3] = vtf.SO3(np.asarray(event.target.wxyz)).as_matrix()
        T[:3, 3] = event.target.position
        live.set_wrist(T, from_gizmo=True)


def _wire_hand_object(panels: Panels, loader: HandObjectLoader, status: Callable[[str], None]) -> None:
    """Hand and object choices, typed paths and the upload button."""
    ho, guarded = panels.hand_object, guard(status)

    @ho.hand.on_update
    @guarded
    def _(event: viser.GuiEvent) -> None:
        if event.client is None:
            return
        status(f"loading hand {ho.hand.value} …")
        try:
            loader.load_hand_choice(ho.hand.value)
        except Exception:
            if loader.hand.name in ho.hand.options:  # show the hand that is still loaded
                set_value(ho.hand, loader.hand.name)
            raise

    @ho.load_hand.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        path = ho.hand_path.value.strip()
        if not path:
            raise MachaGraspError("type a URDF path first", fix="or pick a bundled hand above")
        status(f"loading hand {path} …")
        loader.load_hand_choice(path)

    @ho.object.on_update
    @guarded
    def _(event: viser.GuiEvent) -> None:
        if event.client is None:
            return
        status(f"loading object {ho.object.value} …")
        loader.load_object_choice(ho.object.value, seed=int(ho.seed.value))

    @ho.seed.on_update
    @guarded
    def _(event: viser.GuiEvent) -> None:
        if event.client is not None and is_procedural_choice(ho.object.value):
            loader.load_object_choice(ho.object.value, seed=int(ho.seed.value))

    @ho.load_object.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        path = ho.object_path.value.strip()
        if not path:
            raise MachaGraspError("type a mesh path first", fix="or pick an object above, or upload one")
        status(f"loading object {path} …")
        loader.load_object_choice(path)

    @ho.upload.on_upload
    @guarded
    def _(_: viser.GuiEvent) -> None:
        f = ho.upload.value
        status(f"parsing {f.name} ({len(f.content) / 1e6:.1f} MB) …")
        loader.load_object_bytes(f.content, f.name)


def _wire_display(panels: Panels, live: LiveView) -> None:
    """The show-mesh / point-cloud / primitives checkboxes and the hand colours (KAL weights, P(hold))."""
    ho = panels.hand_object

    @ho.show_object.on_update
    def _(_: viser.GuiEvent) -> None:
        live.show_object_mesh(ho.show_object.value)

    @ho.show_points.on_update
    def _(_: viser.GuiEvent) -> None:
        live.show_points(ho.show_points.value)

    @ho.show_primitives.on_update
    def _(_: viser.GuiEvent) -> None:
        live.show_primitives(ho.show_primitives.value)

    @panels.kal.enabled.on_update
    def _(_: viser.GuiEvent) -> None:
        live.show_colours()

    @panels.model.success_colour.on_update
    def _(_: viser.GuiEvent) -> None:
        live.show_colours()


def _wire_model(panels: Panels, live: LiveView, status: Callable[[str], None]) -> None:
    """The mode, "predict now", the main checkpoint and the amplitude sliders."""
    p, e, guarded = panels.model, panels.eigengrasps, guard(status)

    @p.mode.on_update
    @guarded
    def _(_: viser.GuiEvent) -> None:
        live.apply_mode(p.mode.value)

    @p.predict.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        live.predict()

    @p.load_checkpoint.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        live.load_checkpoint(p.checkpoint.value.strip(), PRIMARY)

    for slider in e.sliders:

        @slider.on_update
        @guarded
        def _(event: viser.GuiEvent) -> None:
            if event.client is None:  # set by the viewer itself (live prediction)
                return
            live.drive_from_sliders()  # dragging a slider takes over the hand

    @e.zero.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        live.set_amplitudes(np.zeros(len(e.sliders)))


def _wire_compare(panels: Panels, live: LiveView, status: Callable[[str], None]) -> None:
    """Show/hide the compare hand, overlaid or side by side, and its checkpoint."""
    p, guarded = panels.compare, guard(status)
    show_mesh = panels.hand_object.show_object

    @p.show.on_update
    @guarded
    def _(_: viser.GuiEvent) -> None:
        live.show_compare(bool(p.show.value), show_mesh=show_mesh.value)

    @p.layout.on_update
    @guarded
    def _(_: viser.GuiEvent) -> None:
        live.set_layout(p.layout.value, show_mesh=show_mesh.value)

    @p.load.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        live.load_checkpoint(p.checkpoint.value.strip(), COMPARE)
        live.apply_compare_visibility()


def _wire_hold(panels: Panels, holds: HoldResults, playback: Playback, status: Callable[[str], None]) -> None:
    """Run the hold test, choose a recording, play it or scrub through its frames."""
    p, guarded = panels.hold, guard(status)

    @p.run.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        holds.run()

    @p.playback.on_update
    def _(_: viser.GuiEvent) -> None:
        holds.sync_frame_slider()

    @p.play.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        o = holds.chosen()
        if o is not None:
            playback.play(o.task.slot)

    @p.frame.on_update
    def _(event: viser.GuiEvent) -> None:
        if event.client is None:
            return
        o = holds.chosen()
        if o is not None:
            playback.scrub(o, int(p.frame.value))
