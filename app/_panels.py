"""The GUI panels: widget handles in dataclasses, built once on the server's (shared) GUI.

Only widgets live here; what they do is wired in :mod:`app._wiring`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import viser
from viser._gui_handles import GuiProgressBarHandle

from machagrasp.sim import PROTOCOLS

MODE_LIVE = "Live prediction"
MODE_MANUAL = "Manual"
LAYOUT_OVERLAID = "Overlaid"
LAYOUT_SIDE = "Side by side"
AMPLITUDE_RANGE = 3.0
"""Sliders span ±3: eigengrasps are whitened PCA bases, so amplitudes have unit variance."""


@dataclass
class HandObjectPanel:
    hand: viser.GuiDropdownHandle[str]
    hand_path: viser.GuiTextHandle
    load_hand: viser.GuiButtonHandle
    object: viser.GuiDropdownHandle[str]
    seed: viser.GuiNumberHandle[int]
    object_path: viser.GuiTextHandle
    load_object: viser.GuiButtonHandle
    upload: viser.GuiUploadButtonHandle
    upload_hand: viser.GuiUploadButtonHandle
    status: viser.GuiMarkdownHandle
    show_object: viser.GuiCheckboxHandle
    show_points: viser.GuiCheckboxHandle
    show_primitives: viser.GuiCheckboxHandle


@dataclass
class AnalysisPanel:
    """What the hand analysis decided (drawn in 3D too), and the overrides that change it."""

    show: viser.GuiCheckboxHandle
    summary: viser.GuiMarkdownHandle
    roles: viser.GuiMarkdownHandle
    unsure: viser.GuiMarkdownHandle
    palm: viser.GuiDropdownHandle[str]
    fingertips: viser.GuiTextHandle
    approach: viser.GuiTextHandle
    closing: viser.GuiTextHandle
    lock: viser.GuiTextHandle
    apply: viser.GuiButtonHandle
    save: viser.GuiButtonHandle
    status: viser.GuiMarkdownHandle


@dataclass
class GalleryPanel:
    size: viser.GuiNumberHandle[int]
    fill: viser.GuiButtonHandle
    cancel: viser.GuiButtonHandle
    progress: GuiProgressBarHandle
    status: viser.GuiMarkdownHandle
    only_successes: viser.GuiCheckboxHandle
    previous: viser.GuiButtonHandle
    next: viser.GuiButtonHandle
    rows_folder: viser.GuiFolderHandle
    rows: list[viser.GuiButtonHandle]
    """One button per listed grasp, best first (rebuilt as results arrive)."""


@dataclass
class AdaptPanel:
    """ "Adapt to this hand": ``machagrasp adapt`` on the current hand in a subprocess, its progress and its
    before/after hold-test figures (wired in :mod:`app._wiring_lab`, run by :mod:`app._adapt_panel`)."""

    size: viser.GuiDropdownHandle[str]
    start: viser.GuiButtonHandle
    cancel: viser.GuiButtonHandle
    progress: GuiProgressBarHandle
    status: viser.GuiMarkdownHandle
    result: viser.GuiMarkdownHandle


@dataclass
class ExportPanel:
    json: viser.GuiButtonHandle
    mjcf: viser.GuiButtonHandle
    gallery: viser.GuiButtonHandle
    python: viser.GuiButtonHandle
    snippet: viser.GuiHtmlHandle
    status: viser.GuiMarkdownHandle


@dataclass
class WristPanel:
    next_proposal: viser.GuiButtonHandle
    reset: viser.GuiButtonHandle
    readout: viser.GuiMarkdownHandle


@dataclass
class ModelPanel:
    mode: viser.GuiDropdownHandle[str]
    predict: viser.GuiButtonHandle
    checkpoint: viser.GuiTextHandle
    load_checkpoint: viser.GuiButtonHandle
    info: viser.GuiMarkdownHandle
    success: viser.GuiMarkdownHandle
    """The success score's P(hold) for the main hand (empty without a score)."""
    success_colour: viser.GuiCheckboxHandle
    """Colour the main hand by that P(hold) (shown only for a main model with a score)."""
    timing: viser.GuiMarkdownHandle


@dataclass
class EigengraspPanel:
    sliders: list[viser.GuiSliderHandle[float]]
    zero: viser.GuiButtonHandle
    joints: viser.GuiMarkdownHandle


@dataclass
class ComparePanel:
    show: viser.GuiCheckboxHandle
    layout: viser.GuiDropdownHandle[str]
    checkpoint: viser.GuiTextHandle
    load: viser.GuiButtonHandle
    amplitudes: viser.GuiMarkdownHandle


@dataclass
class HoldPanel:
    protocol: viser.GuiDropdownHandle[str]
    run: viser.GuiButtonHandle
    progress: GuiProgressBarHandle
    status: viser.GuiMarkdownHandle
    result: viser.GuiMarkdownHandle
    playback: viser.GuiDropdownHandle[str]
    play: viser.GuiButtonHandle
    frame: viser.GuiSliderHandle[int]


@dataclass
class KalPanel:
    enabled: viser.GuiCheckboxHandle
    legend: viser.GuiMarkdownHandle


@dataclass
class Panels:
    hand_object: HandObjectPanel
    analysis: AnalysisPanel
    wrist: WristPanel
    model: ModelPanel
    eigengrasps: EigengraspPanel
    compare: ComparePanel
    hold: HoldPanel
    gallery: GalleryPanel
    adapt: AdaptPanel
    export: ExportPanel
    kal: KalPanel


def build_panels(
    gui: viser.GuiApi,
    *,
    hands: Sequence[str],
    hand: str,
    objects: Sequence[str],
    object_name: str,
    n_sliders: int,
    max_upload_mb: float,
    paths: str,
    paths_enabled: bool,
    gallery_size: int,
    adapt_sizes: Sequence[str] = ("Quick", "Standard"),
) -> Panels:
    """Every panel, top to bottom. ``hands`` / ``objects``: the dropdown choices (bundled ones); ``paths``:
    where typed paths may point (the path fields are disabled when ``paths_enabled`` is false); ``adapt_sizes``:
    the run sizes of "Adapt to this hand", the first one preselected."""
    return Panels(
        hand_object=_hand_object_panel(
            gui, hands, hand, objects, object_name, max_upload_mb, paths=paths, paths_enabled=paths_enabled
        ),
        analysis=_analysis_panel(gui),
        wrist=_wrist_panel(gui),
        model=_model_panel(gui),
        eigengrasps=_eigengrasp_panel(gui, n_sliders),
        compare=_compare_panel(gui),
        hold=_hold_panel(gui),
        gallery=_gallery_panel(gui, gallery_size),
        adapt=_adapt_panel(gui, adapt_sizes),
        export=_export_panel(gui),
        kal=_kal_panel(gui),
    )


def _hand_object_panel(
    gui: viser.GuiApi,
    hands: Sequence[str],
    hand: str,
    objects: Sequence[str],
    object_name: str,
    max_upload_mb: float,
    *,
    paths: str,
    paths_enabled: bool,
) -> HandObjectPanel:
    hand_choices = list(hands) if hand in hands else [*hands, hand]
    object_choices = list(objects) if object_name in objects else [*objects, object_name]
    off = not paths_enabled
    with gui.add_folder("Hand & object"):
        return HandObjectPanel(
            hand=gui.add_dropdown("Hand", hand_choices, initial_value=hand),
            hand_path=gui.add_text(
                "Hand URDF path", "", hint=f"a .urdf file on the server: {paths}", disabled=off
            ),
            load_hand=gui.add_button("Load hand from path", disabled=off),
            object=gui.add_dropdown("Object", object_choices, initial_value=object_name),
            seed=gui.add_number("Procedural seed", 0, min=0, max=10_000, step=1),
            object_path=gui.add_text(
                "Object mesh path", "", hint=f"a mesh file on the server: {paths}", disabled=off
            ),
            load_object=gui.add_button("Load object from path", disabled=off),
            upload=gui.add_upload_button(
                f"Upload object mesh (≤ {max_upload_mb:g} MB)",
                hint=".obj .stl .ply .off .glb (metres)",
                icon=viser.Icon.UPLOAD,
            ),
            upload_hand=gui.add_upload_button(
                f"Upload hand (.zip ≤ {max_upload_mb:g} MB)",
                hint="a zip of the URDF and its meshes (relative paths)",
                icon=viser.Icon.UPLOAD,
                mime_type="application/zip",
            ),
            status=gui.add_markdown(""),
            show_object=gui.add_checkbox("Show object mesh", True),
            show_points=gui.add_checkbox("Show point cloud", True),
            show_primitives=gui.add_checkbox("Show collision primitives", False),
        )


def _analysis_panel(gui: viser.GuiApi) -> AnalysisPanel:
    with gui.add_folder("Hand analysis"):
        show = gui.add_checkbox(
            "Draw the analysis",
            False,
            hint="palm (purple), approach axis (blue), fingertips (red), closing direction of each joint "
            "(green: flex, orange: spread axis)",
        )
        summary = gui.add_markdown("")
        roles = gui.add_markdown("")
        unsure = gui.add_markdown("")
        with gui.add_folder("Overrides (.hand.toml)", expand_by_default=False):
            return AnalysisPanel(
                show=show,
                summary=summary,
                roles=roles,
                unsure=unsure,
                palm=gui.add_dropdown("Palm link", ("(automatic)",), initial_value="(automatic)"),
                fingertips=gui.add_text(
                    "Fingertips", "", hint="link names, comma-separated; empty: automatic"
                ),
                approach=gui.add_text(
                    "Approach axis", "", hint="x, y, z in the wrist frame; empty: automatic"
                ),
                closing=gui.add_text(
                    "Closing signs", "", hint="joint=+1 (closes up), joint=-1, joint=0 (spread)"
                ),
                lock=gui.add_text("Locked joints", "", hint="joint=value (radians): held, no longer a DoF"),
                apply=gui.add_button("Apply overrides"),
                save=gui.add_button("Save .hand.toml"),
                status=gui.add_markdown(""),
            )


def _gallery_panel(gui: viser.GuiApi, size: int) -> GalleryPanel:
    with gui.add_folder("Grasp gallery"):
        n = gui.add_number(
            "Proposals", size, min=1, max=32, step=1, hint="wrist proposals to predict and test"
        )
        fill = gui.add_button("Fill gallery", icon=viser.Icon.LAYOUT_GRID)
        cancel = gui.add_button("Cancel gallery", disabled=True)
        progress = gui.add_progress_bar(0.0, visible=False)
        status = gui.add_markdown("")
        only = gui.add_checkbox("Only successes", False)
        previous = gui.add_button("Previous grasp (K)", icon=viser.Icon.ARROW_UP)
        nxt = gui.add_button("Next grasp (J)", icon=viser.Icon.ARROW_DOWN)
        rows_folder = gui.add_folder("Ranked grasps")
    return GalleryPanel(n, fill, cancel, progress, status, only, previous, nxt, rows_folder, [])


def _adapt_panel(gui: viser.GuiApi, sizes: Sequence[str]) -> AdaptPanel:
    with gui.add_folder("Adapt to this hand", expand_by_default=False):
        return AdaptPanel(
            size=gui.add_dropdown(
                "Run size",
                tuple(sizes),
                initial_value=sizes[0],
                hint="Quick: 40 few-shot objects, 15 epochs, 6 held-out objects (about a minute on 2 cores); "
                "Standard: machagrasp adapt's defaults (about 5 minutes)",
            ),
            start=gui.add_button(
                "Adapt to this hand",
                icon=viser.Icon.WAND,
                hint="machagrasp adapt from the main checkpoint, in a background process (one at a time; a "
                "rerun resumes)",
            ),
            cancel=gui.add_button("Cancel adaptation", disabled=True),
            progress=gui.add_progress_bar(0.0, visible=False),
            status=gui.add_markdown(""),
            result=gui.add_markdown(""),
        )


def _export_panel(gui: viser.GuiApi) -> ExportPanel:
    with gui.add_folder("Export"):
        return ExportPanel(
            json=gui.add_button("Grasp as JSON", icon=viser.Icon.DOWNLOAD),
            mjcf=gui.add_button("MuJoCo scene (MJCF)", icon=viser.Icon.DOWNLOAD),
            gallery=gui.add_button("Gallery as .npz", icon=viser.Icon.DOWNLOAD),
            python=gui.add_button("Copy as Python", icon=viser.Icon.CODE),
            snippet=gui.add_html(""),
            status=gui.add_markdown(""),
        )


def _wrist_panel(gui: viser.GuiApi) -> WristPanel:
    with gui.add_folder("Wrist"):
        return WristPanel(
            next_proposal=gui.add_button("Next proposal", icon=viser.Icon.ARROW_RIGHT),
            reset=gui.add_button("Reset wrist"),
            readout=gui.add_markdown(""),
        )


def _model_panel(gui: viser.GuiApi) -> ModelPanel:
    with gui.add_folder("Model"):
        return ModelPanel(
            mode=gui.add_dropdown("Mode", (MODE_LIVE, MODE_MANUAL), initial_value=MODE_LIVE),
            predict=gui.add_button("Predict now"),
            checkpoint=gui.add_text("Checkpoint", "", hint="path of the main checkpoint"),
            load_checkpoint=gui.add_button("Load checkpoint"),
            info=gui.add_markdown(""),
            success=gui.add_markdown(""),
            success_colour=gui.add_checkbox(
                "Colour the hand by P(hold)",
                True,
                hint="red: the score expects the hold test to fail, green: to pass (KAL colours win when on)",
                visible=False,
            ),
            timing=gui.add_markdown(""),
        )


def _eigengrasp_panel(gui: viser.GuiApi, n_sliders: int) -> EigengraspPanel:
    with gui.add_folder("Eigengrasps"):
        return EigengraspPanel(
            sliders=[
                gui.add_slider(
                    f"a{k + 1}",
                    min=-AMPLITUDE_RANGE,
                    max=AMPLITUDE_RANGE,
                    step=0.01,
                    initial_value=0.0,
                    hint=f"amplitude of eigengrasp {k + 1}",
                )
                for k in range(n_sliders)
            ],
            zero=gui.add_button("Zero amplitudes"),
            joints=gui.add_markdown(""),
        )


def _compare_panel(gui: viser.GuiApi) -> ComparePanel:
    with gui.add_folder("Compare"):
        return ComparePanel(
            show=gui.add_checkbox("Show compare hand", True),
            layout=gui.add_dropdown("Layout", (LAYOUT_OVERLAID, LAYOUT_SIDE), initial_value=LAYOUT_OVERLAID),
            checkpoint=gui.add_text("Compare checkpoint", "", hint="path of the second checkpoint"),
            load=gui.add_button("Load compare checkpoint"),
            amplitudes=gui.add_markdown(""),
        )


def _hold_panel(gui: viser.GuiApi) -> HoldPanel:
    with gui.add_folder("Hold test"):
        return HoldPanel(
            protocol=gui.add_dropdown(
                "Protocol",
                PROTOCOLS,
                initial_value="strict",
                hint="strict: ours (1 g pulls, 2 cm / 15°, ≤ 5 mm penetration); paper / dro: the anchors' checks",
            ),
            run=gui.add_button("Run hold test", icon=viser.Icon.PLAYER_PLAY),
            progress=gui.add_progress_bar(0.0, visible=False),
            status=gui.add_markdown(""),
            result=gui.add_markdown(""),
            playback=gui.add_dropdown("Playback of", ("—",), initial_value="—"),
            play=gui.add_button("Play simulation", disabled=True),
            frame=gui.add_slider("Frame", min=0, max=1, step=1, initial_value=0, disabled=True),
        )


def _kal_panel(gui: viser.GuiApi) -> KalPanel:
    with gui.add_folder("KAL weights", expand_by_default=False):
        return KalPanel(
            enabled=gui.add_checkbox("Colour links by KAL weight", False),
            legend=gui.add_markdown(""),
        )


def set_value(handle: Any, value: object) -> None:
    """``handle.value = value`` (viser's value setter accepts more types than its getter returns, which mypy
    reads as a read-only property). A programmatic set runs the handle's callbacks with ``client=None``."""
    handle.value = value
