"""The callbacks of the panels a visiting lab uses: the zipped-hand upload, the hand analysis and its
overrides, the grasp gallery (and its J / K keys), "Adapt to this hand" and the exports. Each widget event becomes a
:class:`~app.GraspViewer` call; errors go through :func:`app._errors.guard` (status line + notification)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import viser

from ._analysis import overrides_config
from ._errors import guard, status_reporter

if TYPE_CHECKING:
    from ._viewer import GraspViewer


def wire_lab_callbacks(viewer: GraspViewer) -> None:
    _wire_hand_upload(viewer)
    _wire_analysis(viewer)
    _wire_gallery(viewer)
    _wire_adapt(viewer)
    _wire_export(viewer)


def _download(event: viser.GuiEvent, name: str, data: bytes) -> None:
    """Send a file to the tab that asked (none when the viewer itself set the value)."""
    if event.client is not None:
        event.client.send_file_download(name, data, save_immediately=True)


def _wire_hand_upload(viewer: GraspViewer) -> None:
    ho, status = viewer.panels.hand_object, viewer.readouts.status

    @ho.upload_hand.on_upload
    @guard(status)
    def _(_: viser.GuiEvent) -> None:
        f = ho.upload_hand.value
        status(f"unpacking {f.name} ({len(f.content) / 1e6:.1f} MB) …")
        viewer.load_hand_archive(f.content, f.name)


def _wire_analysis(viewer: GraspViewer) -> None:
    a = viewer.panels.analysis

    report, guarded = status_reporter(a.status)

    @a.show.on_update
    def _(_: viser.GuiEvent) -> None:
        viewer.show_analysis(bool(a.show.value))

    @a.apply.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        report("reloading the hand with the overrides …")
        hand = viewer.apply_overrides(overrides_config(a, viewer.hand.config))
        report(f"applied to **{hand.name}** (not saved)")

    @a.save.on_click
    @guarded
    def _(event: viser.GuiEvent) -> None:
        viewer.apply_overrides(overrides_config(a, viewer.hand.config))
        name, where = viewer.save_overrides()
        if isinstance(where, Path):
            report(f"saved `{where}`")
        else:
            _download(event, name, where)
            report(f"`{name}` offered as a download (put it beside the URDF)")


def _wire_gallery(viewer: GraspViewer) -> None:
    g = viewer.panels.gallery

    guarded = status_reporter(g.status)[1]

    @g.fill.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.fill_gallery(int(g.size.value))

    @g.cancel.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.cancel_gallery()

    @g.only_successes.on_update
    def _(_: viser.GuiEvent) -> None:
        viewer.filter_gallery(bool(g.only_successes.value))

    @g.previous.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.step_gallery(-1)

    @g.next.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.step_gallery(+1)

    keys: tuple[tuple[str, Literal["J", "K"], int], ...] = (
        ("Next grasp", "J", +1),
        ("Previous grasp", "K", -1),
    )
    for label, key, delta in keys:
        command = viewer.server.gui.add_command(
            label, description="step through the grasp gallery", hotkey=key
        )

        @guarded
        def step(_: viser.CommandEvent, delta: int = delta) -> None:
            viewer.step_gallery(delta)

        command.on_trigger(step)


def _wire_adapt(viewer: GraspViewer) -> None:
    """Start (refused while one runs: the error and a notification) and cancel an adaptation."""
    a = viewer.panels.adapt

    report, guarded = status_reporter(a.status)

    @a.start.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.adapt_hand()

    @a.cancel.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        if not viewer.cancel_adaptation():
            report("no adaptation is running")


def _wire_export(viewer: GraspViewer) -> None:
    x = viewer.panels.export

    report, guarded = status_reporter(x.status)

    for button, make in (
        (x.json, viewer.export_json),
        (x.mjcf, viewer.export_mjcf),
        (x.gallery, viewer.export_gallery),
    ):

        @button.on_click
        @guarded
        def _(event: viser.GuiEvent, make: Callable[[], tuple[str, bytes]] = make) -> None:
            name, data = make()
            _download(event, name, data)
            report(f"`{name}` ({len(data) / 1e3:.0f} kB)")

    @x.python.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        viewer.export_snippet()
        report("the snippet rebuilds this grasp with the public API")
