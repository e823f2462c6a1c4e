"""Hold tests in a background thread, so the GUI never waits on physics.

A :class:`HoldJobs` runs one batch at a time (one task per visible hand) on cached
:class:`machagrasp.sim.HoldTester` objects (compiling a MuJoCo scene takes a while, so one is kept per
(hand, object)), and reports progress and results through callbacks.
"""

from __future__ import annotations

import threading
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from machagrasp.hand import HandModel
from machagrasp.objects import ObjectModel
from machagrasp.sim import (
    DIRECTION_NAMES,
    DRO_PUSH_ORDER,
    HoldResult,
    HoldTester,
    Protocol,
    Scene,
    build_scene,
    protocol_label,
)


class SceneCache:
    """The hold tester and the proposal scene of the current (hand, object), built once each.

    Proposals get their own scene so that "next proposal" never waits for a running hold test. Only the
    latest pair is kept (memory stays flat while the user switches hands and objects).
    """

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._key: tuple[str, str] | None = None
        self._tester: HoldTester | None = None
        self._proposal_scene: Scene | None = None
        self._build_lock = threading.Lock()

    @staticmethod
    def key(hand: HandModel, obj: ObjectModel) -> tuple[str, str]:
        return hand.urdf_hash + hand.source, obj.object_id

    def _reset_if_new(self, key: tuple[str, str]) -> None:
        if key != self._key:
            self._key, self._tester, self._proposal_scene = key, None, None

    def tester(self, hand: HandModel, obj: ObjectModel) -> HoldTester:
        key = self.key(hand, obj)
        with self._build_lock:
            with self._lock:
                self._reset_if_new(key)
                if self._tester is not None:
                    return self._tester
            tester = HoldTester(hand, obj)
            with self._lock:
                self._reset_if_new(key)
                self._tester = tester
            return tester

    def proposal_scene(self, hand: HandModel, obj: ObjectModel) -> Scene:
        key = self.key(hand, obj)
        with self._lock:
            self._reset_if_new(key)
            if self._proposal_scene is not None:
                return self._proposal_scene
        scene = build_scene(hand, obj)
        with self._lock:
            self._reset_if_new(key)
            self._proposal_scene = scene
        return scene

    def warm(self, hand: HandModel, obj: ObjectModel) -> threading.Thread:
        """Build both in a background thread (the first hold test then starts at once)."""

        def run() -> None:
            try:
                self.proposal_scene(hand, obj)
                self.tester(hand, obj)
            except Exception:  # reported when the user asks for a hold test or a proposal
                pass

        t = threading.Thread(target=run, name="machagrasp-warm-scene", daemon=True)
        t.start()
        return t


@dataclass(frozen=True)
class HoldTask:
    """One hold test: which hand drawing it belongs to and what to simulate."""

    slot: str
    """``primary`` or ``compare``."""
    label: str
    """Shown in the panel, e.g. ``KAL``."""
    hand: HandModel
    obj: ObjectModel
    T_object_wrist: np.ndarray
    """(4, 4)."""
    q: np.ndarray
    """(D,)."""
    protocol: Protocol = "strict"
    """Which hold test: ``strict`` (ours), ``paper`` or ``dro`` (the anchors')."""


@dataclass(frozen=True)
class HoldOutcome:
    task: HoldTask
    result: HoldResult | None
    """``None`` when the simulation raised (see ``error``)."""
    error: str | None
    seconds: float


def format_outcome(outcome: HoldOutcome) -> str:
    """Markdown: pass/fail, reason and the per-direction displacement of one hold test."""
    t = outcome.task
    r = outcome.result
    if r is None:
        return f"**{t.label}: error** — {outcome.error}"
    verdict = "**PASS**" if r.success else "**FAIL**"
    lines = [
        f"**{t.label}**: {verdict} — reason `{r.reason}` ({protocol_label(r.protocol)}, {outcome.seconds:.1f} s, "
        f"{r.contact_count} contacts, penetration {r.penetration * 1000:.1f} mm)",
        "",
    ]
    if r.protocol == "paper":
        lines.append(f"object moved {float(r.translation[0]) * 1000:.1f} mm under gravity")
        return "\n".join(lines)
    if r.protocol == "dro":  # one sequence of pushes; the verdict is the distance after the last
        lines += ["| push | distance from the start (mm) |", "|---|---|"]
        for i in DRO_PUSH_ORDER:
            d = r.translation[i]
            lines.append(f"| {DIRECTION_NAMES[i]} | {'—' if not np.isfinite(d) else f'{d * 1000:.1f}'} |")
        return "\n".join(lines)
    lines += ["| dir | move (mm) | turn (°) |", "|---|---|---|"]
    for name, d, a in zip(DIRECTION_NAMES, r.translation, r.rotation_deg, strict=True):
        dm = "—" if np.isnan(d) else f"{d * 1000:.1f}"
        da = "—" if np.isnan(a) else f"{a:.1f}"
        lines.append(f"| {name} | {dm} | {da} |")
    if r.failed_direction == "release":
        lines.append("the object slipped out as the table released it")
    return "\n".join(lines)


ProgressFn = Callable[[float, str], None]
DoneFn = Callable[[list[HoldOutcome]], None]


class HoldJobs:
    """Runs batches of :class:`HoldTask` one after another in a daemon thread."""

    def __init__(self, scenes: SceneCache, on_progress: ProgressFn, on_done: DoneFn) -> None:
        self._scenes = scenes
        self._on_progress = on_progress
        self._on_done = on_done
        self._thread: threading.Thread | None = None
        self._lock = threading.Lock()
        self.last: list[HoldOutcome] = []

    @property
    def busy(self) -> bool:
        t = self._thread
        return t is not None and t.is_alive()

    def start(self, tasks: Sequence[HoldTask]) -> bool:
        """Start a batch; ``False`` (nothing started) if one is still running or ``tasks`` is empty."""
        with self._lock:
            if self.busy or not tasks:
                return False
            self._thread = threading.Thread(
                target=self._run, args=(list(tasks),), name="machagrasp-hold-test", daemon=True
            )
            self._thread.start()
            return True

    def wait(self, timeout: float | None = None) -> bool:
        """Wait for the running batch; ``True`` when none is running any more."""
        t = self._thread
        if t is not None:
            t.join(timeout)
        return not self.busy

    def _run(self, tasks: list[HoldTask]) -> None:
        outcomes: list[HoldOutcome] = []
        n = len(tasks)
        for i, task in enumerate(tasks):
            self._on_progress(100.0 * i / n, f"{task.label}: preparing the MuJoCo scene ({i + 1}/{n})")
            t0 = time.perf_counter()
            try:
                tester = self._scenes.tester(task.hand, task.obj)
                self._on_progress(100.0 * (i + 0.3) / n, f"{task.label}: simulating ({i + 1}/{n})")
                result = tester.run(task.T_object_wrist, task.q, protocol=task.protocol, record=True)
                outcomes.append(HoldOutcome(task, result, None, time.perf_counter() - t0))
            except Exception as e:  # the GUI shows it; the server stays up
                traceback.print_exc()
                outcomes.append(HoldOutcome(task, None, f"{type(e).__name__}: {e}", time.perf_counter() - t0))
        self.last = outcomes
        self._on_progress(100.0, "done")
        self._on_done(outcomes)
