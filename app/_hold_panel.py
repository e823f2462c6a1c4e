"""The hold-test panel: starting a test of every visible hand in the background (:class:`HoldJobs`), its
progress, the verdicts, and the choice of which recorded test to play back."""

from __future__ import annotations

from machagrasp.errors import MachaGraspError
from machagrasp.sim import PROTOCOLS

from ._hold_jobs import HoldJobs, HoldOutcome, HoldTask, SceneCache, format_outcome
from ._panels import HoldPanel, set_value
from ._state import ViewState

NO_PLAYBACK = "—"


def playback_label(outcome: HoldOutcome) -> str:
    """The playback dropdown's entry for ``outcome``, e.g. ``KAL (primary)``."""
    return f"{outcome.task.label} ({outcome.task.slot})"


class HoldResults:
    """Runs hold tests for ``state`` and shows their results in ``panel``.

    Args:
        panel: the "Hold test" widgets.
        state: the hands, object and wrist tested.
        scenes: the cached MuJoCo scenes of the current (hand, object).
    """

    def __init__(self, panel: HoldPanel, state: ViewState, scenes: SceneCache) -> None:
        self._panel = panel
        self._state = state
        self.jobs = HoldJobs(scenes, self._on_progress, self._on_done)
        self.outcomes: list[HoldOutcome] = []
        """The last finished batch (empty after the hand or object changed)."""

    def run(
        self, *, wait: bool = False, timeout: float = 120.0, protocol: str | None = None
    ) -> list[HoldOutcome]:
        """Hold-test every visible hand at the current wrist with ``protocol`` (default: the panel's choice),
        in the background; with ``wait``, block until done and return the outcomes (else ``[]``). Raises
        :class:`MachaGraspError` if a test is running or the protocol is unknown."""
        st = self._state
        chosen = protocol or str(self._panel.protocol.value)
        if chosen not in PROTOCOLS:
            raise MachaGraspError(f"unknown hold-test protocol {chosen!r}", fix=f"use one of {PROTOCOLS}")
        with st.lock:
            tasks = [
                HoldTask(s.name, s.label, st.hand, st.obj, st.T.copy(), s.q.copy(), chosen)
                for s in st.visible_slots()
            ]
            if not self.jobs.start(tasks):
                raise MachaGraspError("a hold test is already running", fix="wait for it to finish")
            self._panel.run.disabled = True
        if not wait:
            return []
        if not self.jobs.wait(timeout):
            raise MachaGraspError(f"the hold test took longer than {timeout:.0f} s")
        # _on_done ran in the job thread before it ended.
        return list(self.outcomes)

    def clear(self) -> None:
        """Forget the results (the hand or object changed); call under ``state.lock``."""
        self.outcomes = []
        for slot in self._state.slots.values():
            slot.outcome = None
        p = self._panel
        p.result.content = ""
        p.status.content = ""
        p.playback.options = (NO_PLAYBACK,)
        set_value(p.playback, NO_PLAYBACK)
        p.play.disabled = True
        p.frame.disabled = True

    def show(self, outcome: HoldOutcome) -> None:
        """Show ``outcome`` (a gallery grasp's test) as its hand's last hold test; call under ``state.lock``."""
        self._state.slots[outcome.task.slot].outcome = outcome
        self._panel.result.content = format_outcome(outcome)

    def chosen(self) -> HoldOutcome | None:
        """The outcome picked in the playback dropdown."""
        choice = self._panel.playback.value
        for o in self.outcomes:
            if choice == playback_label(o):
                return o
        return None

    def sync_frame_slider(self) -> None:
        """Size the frame slider to the chosen recording (disabled without one)."""
        with self._state.lock:
            o = self.chosen()
            p = self._panel
            n = len(o.result.trajectory) if o is not None and o.result is not None else 0
            p.play.disabled = n == 0
            p.frame.disabled = n == 0
            p.frame.max = max(1, n - 1)
            set_value(p.frame, 0)

    def _on_progress(self, value: float, text: str) -> None:
        p = self._panel
        p.progress.visible = value < 100.0
        p.progress.animated = value < 100.0
        set_value(p.progress, value)
        p.status.content = "" if text == "done" else f"{text} …"

    def _on_done(self, outcomes: list[HoldOutcome]) -> None:
        st, p = self._state, self._panel
        with st.lock:
            p.run.disabled = False
            if any(o.task.hand is not st.hand or o.task.obj is not st.obj for o in outcomes):
                p.result.content = "The hand or object changed while the test ran: run it again."
                return
            self.outcomes = outcomes
            for o in outcomes:
                st.slots[o.task.slot].outcome = o
            p.result.content = "\n\n".join(format_outcome(o) for o in outcomes)
            labels = [playback_label(o) for o in outcomes]
            if labels:
                p.playback.options = tuple(labels)
                set_value(p.playback, labels[0])
            self.sync_frame_slider()
