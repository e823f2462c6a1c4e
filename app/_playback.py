"""Playing back a hold test's recorded motion in the scene: object pose, wrist pose and fingers per frame, in
a thread of its own; any wrist move or slider drag puts the live view back."""

from __future__ import annotations

import threading
import time

import numpy as np
import viser
import viser.transforms as vtf

from machagrasp.errors import MachaGraspError

from ._hold_jobs import HoldOutcome
from ._panels import LAYOUT_SIDE, HoldPanel, set_value
from ._scene import SceneView
from ._state import COMPARE, PRIMARY, ViewState

MAX_PLAYBACK_FRAMES = 240
"""Longer recordings are subsampled to about this many frames."""


def _matrix(quat_wxyz: np.ndarray, position: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = vtf.SO3(np.asarray(quat_wxyz)).as_matrix()
    T[:3, 3] = position
    return T


class Playback:
    """Shows recorded frames over the live view and puts the live view back.

    Args:
        server: the viser server (for batching scene updates).
        state: the viewer state (its lock guards every frame drawn).
        scene: the drawings moved.
        panel: the "Hold test" widgets (status line, frame slider).
    """

    def __init__(
        self, server: viser.ViserServer, state: ViewState, scene: SceneView, panel: HoldPanel
    ) -> None:
        self._server = server
        self._state = state
        self._scene = scene
        self._panel = panel
        self._token = 0
        """Bumped to stop a running playback (its loop compares its own token)."""
        self._thread: threading.Thread | None = None
        self._showing_frame = False

    def play(self, slot: str, *, fps: float = 30.0) -> threading.Thread:
        """Start playing ``slot``'s last recorded hold test; returns the playback thread.
        Raises :class:`MachaGraspError` when there is no recording."""
        with self._state.lock:
            outcome = self._state.slots[slot].outcome
            if outcome is None or outcome.result is None or not outcome.result.trajectory:
                raise MachaGraspError(
                    f"no recorded hold test for the {slot} hand", fix="run a hold test first"
                )
            self.stop()
            self._token += 1
            self._thread = threading.Thread(
                target=self._loop,
                args=(slot, outcome, self._token, fps),
                name="machagrasp-playback",
                daemon=True,
            )
            self._thread.start()
            return self._thread

    def scrub(self, outcome: HoldOutcome, index: int) -> None:
        """Show frame ``index`` of ``outcome`` and keep it (stops a running playback)."""
        with self._state.lock:
            if outcome.result is not None and outcome.result.trajectory:
                self._token += 1
                self.show_frame(outcome.task.slot, outcome, index)

    def stop(self) -> None:
        """Stop a running playback and put the live view back; call under ``state.lock``."""
        self._token += 1
        self.restore_live_view()

    def show_frame(self, slot_name: str, outcome: HoldOutcome, index: int) -> None:
        """Draw recorded frame ``index``: object pose, wrist pose, fingers."""
        assert outcome.result is not None
        frames = outcome.result.trajectory
        f = frames[int(np.clip(index, 0, len(frames) - 1))]
        side = slot_name == COMPARE and self._state.layout == LAYOUT_SIDE
        offset = self._scene.side_offset() if side else np.zeros(3)
        T_obj = _matrix(f.object_quat, f.object_pos)
        T_wrist = _matrix(f.wrist_quat, np.asarray(f.wrist_pos) + offset)
        drawing = self._scene.ghost if side else self._scene.object_drawing
        slot = self._state.slots[slot_name]
        with self._server.atomic():
            if drawing is not None:
                drawing.set_pose(T_obj)
            if slot.drawing is not None:
                slot.drawing.set_pose(T_wrist, np.asarray(f.q))
            if not side:  # overlaid: hide the other hand while its object moves
                other = self._state.slots[COMPARE if slot_name == PRIMARY else PRIMARY]
                if other.drawing is not None:
                    other.drawing.set_visible(False)
        self._showing_frame = True
        self._panel.status.content = f"Playback {outcome.task.label}: `{f.phase}` t = {f.time:.2f} s"

    def restore_live_view(self) -> None:
        """Undo a playback frame: object at rest, both hands at the live state; call under ``state.lock``."""
        if not self._showing_frame:
            return
        self._showing_frame = False
        with self._server.atomic():
            self._scene.rest_objects()
            primary = self._state.primary.drawing
            if primary is not None:
                primary.set_visible(True)
            self._scene.apply_compare_visibility()
            self._scene.draw_hands()
        self._panel.status.content = ""

    def _loop(self, slot: str, outcome: HoldOutcome, token: int, fps: float) -> None:
        assert outcome.result is not None
        n = len(outcome.result.trajectory)
        step = max(1, int(np.ceil(n / MAX_PLAYBACK_FRAMES)))
        for i in [*range(0, n, step), n - 1]:
            with self._state.lock:
                if token != self._token:
                    return
                self.show_frame(slot, outcome, i)
                set_value(self._panel.frame, i)  # programmatic: the slider callback ignores it
            time.sleep(1.0 / fps)
        time.sleep(0.5)
        with self._state.lock:
            if token == self._token:
                self.restore_live_view()
