"""What the viewer shows right now: the hand, the object, the wrist pose, the two drawn hands, the view options.

One :class:`ViewState` is shared by the viewer's controllers; its re-entrant ``lock`` guards every read and
write of it and every scene update (viser's callbacks, the update worker, the hold-test, gallery and playback
threads all take it). A controller with state of its own keeps it, and its own lock, to itself; such a lock
is taken after this one, never before (see :mod:`app._viewer`).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from machagrasp.hand import HandModel
from machagrasp.objects import ObjectModel

from ._archive import UnpackedHand
from ._hand_drawing import HandDrawing
from ._hold_jobs import HoldOutcome
from ._panels import LAYOUT_OVERLAID, LAYOUT_SIDE, MODE_LIVE
from ._predictor import N_EIGENGRASPS, PredictedSuccess, Predictor

PRIMARY, COMPARE = "primary", "compare"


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
    model_ms: float = float("nan")
    """Wall time of the model's last prediction (network, and the contact refinement where it runs)."""
    success: PredictedSuccess | None = None
    """The success score's prediction for the shown articulation (``None``: no score, or a hand-set one)."""

    @property
    def label(self) -> str:
        if self.predictor is None:
            return "hand" if self.name == PRIMARY else "compare"
        return str(self.predictor.name)


@dataclass(frozen=True)
class HandOrigin:
    """Where the shown hand came from: what the overrides are saved beside and what a snippet loads."""

    kind: str
    """``bundled``, ``path`` (a URDF on the server) or ``upload`` (a zipped hand)."""
    ref: str
    """What ``load_hand`` takes to load it again: the bundled name, the URDF path, or for an upload the URDF's
    path inside the archive (where it lies once unzipped)."""
    urdf: Path
    """The URDF file read (for an upload: in its private temporary folder)."""
    upload: UnpackedHand | None = None


@dataclass
class ViewState:
    """The viewer's state; read and write it under ``lock``."""

    hand: HandModel
    obj: ObjectModel
    slots: dict[str, Slot] = field(default_factory=lambda: {PRIMARY: Slot(PRIMARY), COMPARE: Slot(COMPARE)})
    mode: str = MODE_LIVE
    """``MODE_LIVE`` (the models follow the wrist) or ``MODE_MANUAL`` (the sliders drive the main hand)."""
    layout: str = LAYOUT_OVERLAID
    compare_visible: bool = True
    """The "Show compare hand" checkbox."""
    T: np.ndarray = field(default_factory=lambda: np.eye(4))
    """(4, 4) the wrist pose, object frame."""
    origin: HandOrigin | None = None
    object_ref: str = ""
    """What ``load_object`` takes to load the object again (a demo name, a path, an id; an upload's file name)."""
    update_ms: float = float("nan")
    """The last wrist update: request -> main hand sent."""
    lock: threading.RLock = field(default_factory=threading.RLock)

    @property
    def primary(self) -> Slot:
        return self.slots[PRIMARY]

    @property
    def compare(self) -> Slot:
        return self.slots[COMPARE]

    @property
    def side_by_side(self) -> bool:
        """Whether the compare hand sits beside the main one, on its own copy of the object."""
        return self.layout == LAYOUT_SIDE and self.compare_visible

    def visible_slots(self) -> list[Slot]:
        """The main hand, and the compare hand when it is shown and has a model."""
        out = [self.primary]
        if self.compare_visible and self.compare.predictor is not None:
            out.append(self.compare)
        return out
