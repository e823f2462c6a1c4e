"""The callbacks of the panels a visiting lab uses: the zipped-hand upload, the hand analysis and its
overrides, the grasp gallery (and its J / K keys), "Adapt to this hand" and the exports. Each widget event
becomes a call on the controller that owns the panel; errors go through :func:`app._errors.guard` (status line
+ notification)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Literal

import viser

from ._adapt_panel import HandAdaptation
from ._analysis import overrides_config
from ._errors import guard, status_reporter
from ._exports import Exports
from ._gallery_panel import GraspGallery
from ._hand_object import HandObjectLoader
from ._panels import Panels


def wire_lab_callbacks(
    panels: Panels,
    gui: viser.GuiApi,
    status: Callable[[str], None],
    *,
    loader: HandObjectLoader,
    gallery: GraspGallery,
    adaptation: HandAdaptation,
    exports: Exports,
) -> None:
    """Connect the lab panels' widgets (and the gallery's hotkeys, on ``gui``) to their controllers; the hand
    upload's errors go to ``status``, the other panels' to their own status lines."""
    _wire_hand_upload(panels, loader, status)
    _wire_analysis(panels, loader)
    _wire_gallery(panels, gui, gallery)
    _wire_adapt(panels, adaptation)
    _wire_export(panels, exports)


def _download(event: viser.GuiEvent, name: str, data: bytes) -> None:
    """Send a file to the tab that asked (none when the viewer itself set the value)."""
    if event.client is not None:
        event.client.send_file_download(name, data, save_immediately=True)


def _wire_hand_upload(panels: Panels, loader: HandObjectLoader, status: Callable[[str], None]) -> None:
    ho = panels.hand_object

    @ho.upload_hand.on_upload
    @guard(status)
    def _(_: viser.GuiEvent) -> None:
        f = ho.upload_hand.value
        status(f"unpacking {f.name} ({len(f.content) / 1e6:.1f} MB) …")
        loader.load_hand_archive(f.content, f.name)


def _wire_analysis(panels: Panels, loader: HandObjectLoader) -> None:
    a = panels.analysis

    report, guarded = status_reporter(a.status)

    @a.show.on_update
    def _(_: viser.GuiEvent) -> None:
        loader.show_analysis(bool(a.show.value))

    @a.apply.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        report("reloading the hand with the overrides …")
        hand = loader.apply_overrides(overrides_config(a, loader.hand.config))
        report(f"applied to **{hand.name}** (not saved)")

    @a.save.on_click
    @guarded
    def _(event: viser.GuiEvent) -> None:
        loader.apply_overrides(overrides_config(a, loader.hand.config))
        name, where = loader.save_overrides()
        if isinstance(where, Path):
            report(f"saved `{where}`")
        else:
            _download(event, name, where)
            report(f"`{name}` offered as a download (put it beside the URDF)")


def _wire_gallery(panels: Panels, gui: viser.GuiApi, gallery: GraspGallery) -> None:
    g = panels.gallery

    guarded = status_reporter(g.status)[1]

    @g.fill.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        gallery.fill(int(g.size.value))

    @g.cancel.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        gallery.cancel()

    @g.only_successes.on_update
    def _(_: viser.GuiEvent) -> None:
        gallery.filter(bool(g.only_successes.value))

    @g.previous.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        gallery.step(-1)

    @g.next.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        gallery.step(+1)

    keys: tuple[tuple[str, Literal["J", "K"], int], ...] = (
        ("Next grasp", "J", +1),
        ("Previous grasp", "K", -1),
    )
    for label, key, delta in keys:
        command = gui.add_command(label, description="step through the grasp gallery", hotkey=key)

        @guarded
        def step(_: viser.CommandEvent, delta: int = delta) -> None:
            gallery.step(delta)

        command.on_trigger(step)


def _wire_adapt(panels: Panels, adaptation: HandAdaptation) -> None:
    """Start (refused while one runs: the error and a notification) and cancel an adaptation."""
    a = panels.adapt

    report, guarded = status_reporter(a.status)

    @a.start.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        adaptation.start()

    @a.cancel.on_click
    @guarded
    def _(_: viser.GuiEvent) -> None:
        if not adaptation.cancel():
            report("no adaptation is running")


def _wire_export(panels: Panels, exports: Exports) -> None:
    x = panels.export

    report, guarded = status_reporter(x.status)

    for button, make in (
        (x.json, exports.json),
        (x.mjcf, exports.mjcf),
        (x.gallery, exports.gallery),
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
        exports.snippet()
        report("the snippet rebuilds this grasp with the public API")
