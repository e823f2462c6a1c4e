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
    status: viser.GuiMarkdownHandle
    show_object: viser.GuiCheckboxHandle
    show_points: viser.GuiCheckboxHandle
    show_primitives: viser.GuiCheckboxHandle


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
    wrist: WristPanel
    model: ModelPanel
    eigengrasps: EigengraspPanel
    compare: ComparePanel
    hold: HoldPanel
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
) -> Panels:
    """Every panel, top to bottom. ``hands`` / ``objects``: the dropdown choices (bundled ones)."""
    return Panels(
        hand_object=_hand_object_panel(gui, hands, hand, objects, object_name, max_upload_mb),
        wrist=_wrist_panel(gui),
        model=_model_panel(gui),
        eigengrasps=_eigengrasp_panel(gui, n_sliders),
        compare=_compare_panel(gui),
        hold=_hold_panel(gui),
        kal=_kal_panel(gui),
    )


def _hand_object_panel(
    gui: viser.GuiApi,
    hands: Sequence[str],
    hand: str,
    objects: Sequence[str],
    object_name: str,
    max_upload_mb: float,
) -> HandObjectPanel:
    hand_choices = list(hands) if hand in hands else [*hands, hand]
    object_choices = list(objects) if object_name in objects else [*objects, object_name]
    with gui.add_folder("Hand & object"):
        return HandObjectPanel(
            hand=gui.add_dropdown("Hand", hand_choices, initial_value=hand),
            hand_path=gui.add_text("Hand URDF path", "", hint="a .urdf file on the server"),
            load_hand=gui.add_button("Load hand from path"),
            object=gui.add_dropdown("Object", object_choices, initial_value=object_name),
            seed=gui.add_number("Procedural seed", 0, min=0, max=10_000, step=1),
            object_path=gui.add_text("Object mesh path", "", hint="a mesh file on the server"),
            load_object=gui.add_button("Load object from path"),
            upload=gui.add_upload_button(
                f"Upload object mesh (≤ {max_upload_mb:g} MB)",
                hint=".obj .stl .ply .off .glb (metres)",
                icon=viser.Icon.UPLOAD,
            ),
            status=gui.add_markdown(""),
            show_object=gui.add_checkbox("Show object mesh", True),
            show_points=gui.add_checkbox("Show point cloud", True),
            show_primitives=gui.add_checkbox("Show collision primitives", False),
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
