"""The "Adapt to this hand" panel: ``machagrasp adapt`` on the shown hand from the main checkpoint, in a
child process (:class:`~app._adapt_jobs.AdaptJob`), with its progress, a cancel, and on success the adapted
checkpoint as the main model (the base one as the compare hand) and the before/after figures.

One adaptation runs at a time (every tab shares one viewer): a second start while one runs is refused with a
:class:`~machagrasp.errors.MachaGraspError`. Runs live in ``<adapt_dir>/<hand>-<key>-<size>``, one folder per
(hand, overrides, base checkpoint, size), so starting the same adaptation again resumes what a cancel or a
failure left (``machagrasp adapt`` skips finished stages and keeps finished shards and epochs).
"""

from __future__ import annotations

import hashlib
import re
import shutil
import sys
import threading
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, Protocol

from machagrasp.adapt import AdaptFolder, method_labels
from machagrasp.errors import MachaGraspError
from machagrasp.export import hand_config_path, hand_config_toml, save_hand_config
from machagrasp.hand import HandConfig, HandModel

from ._adapt_jobs import AdaptJob, AdaptOutcome, AdaptProgress, AdaptRequest
from ._errors import error_text
from ._panels import AdaptPanel, set_value
from ._state import HandOrigin, ViewState

QUICK: tuple[str, ...] = (
    "--objects", "procedural:40,1",
    "--grasps-per-object", "6",
    "--proposals-per-object", "12",
    "--min-grasps", "30",
    "--epochs", "15",
    "--calibration-grasps", "30",
    "--choice-objects", "procedural:6,98",
    "--eval-objects", "procedural:6,99",
    "--eval-proposals", "6",
)  # fmt: skip
"""A short run: 40 few-shot objects (up to 6 stable grasps of 12 proposals each), 15 epochs, 30 calibration
grasps, 6 choice and 6 report objects x 6 wrist proposals (a fraction of the default run's work)."""

SIZES: dict[str, tuple[str, ...]] = {"Quick": QUICK, "Standard": ()}
"""The panel's run sizes -> ``machagrasp adapt`` options (Standard: the command's defaults)."""

CommandFn = Callable[[str, Path, Path, Path, Sequence[str]], list[str]]

ETA_MIN_GAIN = 0.02
"""The share of the run that must have been done since the first progress reading before an ETA is shown."""
ETA_MIN_SECONDS = 3.0
"""… and the seconds that must have passed since it (the first readings of a run come in a burst)."""


def eta_seconds(
    elapsed_s: float, fraction: float, start_fraction: float = 0.0, *, done: bool = False
) -> float | None:
    """The seconds left, extrapolated linearly from the share done in ``elapsed_s`` (``fraction`` now,
    ``start_fraction`` when the clock started: a resumed run starts part done); ``0.0`` once ``done`` or at
    ``fraction`` 1, ``None`` ("estimating") before ``ETA_MIN_GAIN`` of the run in ``ETA_MIN_SECONDS``.

    The fraction weighs each stage by its typical share of a run (``machagrasp adapt``'s progress file does),
    which varies with the hand and the machine, so this is a rough figure that corrects itself as the run goes."""
    if done or fraction >= 1.0:
        return 0.0
    gained = fraction - start_fraction
    if gained < ETA_MIN_GAIN or elapsed_s < ETA_MIN_SECONDS:
        return None
    return elapsed_s * (1.0 - fraction) / gained


def eta_text(seconds: float | None) -> str:
    """``estimating…``, ``~40 s left``, ``~3 min left``, ``~1 h 05 min left``, or ``finishing…`` at 0 (every
    step reported, the run writing its results)."""
    if seconds is None:
        return "estimating…"
    if seconds <= 0.0:
        return "finishing…"
    if seconds < 60.0:
        return f"~{max(5, 5 * round(seconds / 5))} s left"
    minutes = round(seconds / 60.0)
    if minutes < 60:
        return f"~{minutes} min left"
    return f"~{minutes // 60} h {minutes % 60:02d} min left"


def kept_share(previous: AdaptProgress | None, reading: AdaptProgress) -> float:
    """The share of the run ``reading`` shows done that took no work since ``previous``: at a stage's first
    reading, what it found done already (a resumed run's kept shards or epochs, or the whole stage when it was
    done before). The ETA leaves it out of the run's rate."""
    if previous is None or previous.stage == reading.stage:
        return 0.0
    return max(reading.fraction - previous.fraction, 0.0)


def adapt_command(hand: str, base: Path, out: Path, progress_file: Path, options: Sequence[str]) -> list[str]:
    """The ``machagrasp adapt`` command line for ``hand`` from ``base`` into ``out`` (``--json`` summary on
    stdout, progress in ``progress_file`` instead of bars on stderr)."""
    return [
        sys.executable, "-m", "machagrasp.cli", "adapt",
        "--hand", hand,
        "--out", str(out),
        "--checkpoint", str(base),
        "--progress-file", str(progress_file),
        "--json",
        "--no-progress",
        *options,
    ]  # fmt: skip


def hand_key(hand: HandModel) -> str:
    """What makes two loaded hands the same one for an adaptation: the URDF's physics and the overrides."""
    return f"{hand.urdf_hash}:{hand_config_toml(hand.config)}"


def run_folder(work_dir: Path, hand: HandModel, base: Path, size: str) -> Path:
    """The run folder of (hand, overrides, base checkpoint, size), so that a rerun resumes it."""
    key = hashlib.sha256(f"{hand_key(hand)}|{base.resolve()}".encode()).hexdigest()[:10]
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", hand.name)[:40] or "hand"
    return work_dir / f"{name}-{key}-{size.lower()}"


def hand_spec(hand: HandModel, origin: HandOrigin, out: Path) -> str:
    """What ``--hand`` gets: the bundled name, the URDF path, or for an upload a copy of its folder in the run
    folder (the upload's own is removed when the hand changes) with the shown overrides beside the URDF.
    Raises :class:`MachaGraspError` when a bundled or path hand shows overrides its files lack."""
    if origin.upload is not None:
        copy = out / "hand"
        shutil.copytree(origin.upload.folder, copy, dirs_exist_ok=True)
        urdf = copy / origin.upload.urdf_in_archive
        save_hand_config(urdf, hand.config)
        return str(urdf)
    path = hand_config_path(origin.urdf)
    on_disk = HandConfig.load(path) if path.is_file() else HandConfig()
    if hand_config_toml(on_disk) != hand_config_toml(hand.config):
        raise MachaGraspError(
            "the hand shows overrides that are not in its .hand.toml, and machagrasp adapt reads the hand "
            "from its files",
            fix="save the overrides beside the URDF first (Hand analysis → Save .hand.toml), or upload the "
            "hand as a zip",
        )
    return origin.ref if origin.kind == "bundled" else str(origin.urdf.resolve())


def figures_markdown(result: dict[str, Any]) -> str:
    """The before/after hold-test figures of an adapt summary (``machagrasp adapt --json``), with the choice
    between the fine-tuned and the base checkpoint, as markdown."""
    ev = result["evaluation"]
    labels = method_labels(result)
    lines = []
    if result.get("choice"):
        lines += [f"**Choice** ({result.get('choice_objects', '')}): {result['choice']}", ""]
    lines += [
        f"**Held-out objects** ({result.get('eval_objects', '')}): {ev['objects']} objects, {ev['poses']} "
        "wrist proposals, the same for every row; strict hold test",
        "",
        "| | holds | 95 % CI |",
        "|---|---|---|",
    ]
    for m, label in labels.items():
        e = ev["methods"].get(m)
        if e is not None:
            lo, hi = e["ci95"]
            lines.append(f"| {label} | {e['successes']}/{e['n']} ({e['rate']:.0%}) | {lo:.0%} – {hi:.0%} |")
    if ev.get("paired"):
        p = ev["paired"]
        lines += ["", f"after vs before, pose by pose: **{p['gained']} gained, {p['lost']} lost**"]
    stages = result.get("stages", {})
    ran = set(result.get("ran", stages))
    times = ", ".join(
        f"{s} {e['wall_s']:.0f} s" + ("" if s in ran else " (before)") for s, e in stages.items()
    )
    if times:
        lines += ["", f"stages (wall): {times}"]
    lines += ["", f"checkpoint: `{result['checkpoint']}`"]
    return "\n".join(lines)


class ModelHost(Protocol):
    """What an adaptation's result is handed to (:class:`app._live.LiveView` is one)."""

    def shown_hand(self) -> HandModel:
        """The hand shown now."""
        ...

    def use_checkpoints(self, main: Path, compare: Path) -> None:
        """``main`` (read again from disk) as the main model, ``compare`` as the compare one."""
        ...


def use_adapted(host: ModelHost, outcome: AdaptOutcome) -> str:
    """Load a finished run's checkpoint as the main model (the base as the compare hand) if the hand it was
    made for is still shown; what was done, as markdown."""
    req = outcome.request
    ckpt, base = req.checkpoint, Path(req.context["base"])
    if hand_key(host.shown_hand()) != req.context["hand_key"]:
        return (
            f"The hand changed while it ran: show **{req.label}** again and load `{ckpt}` in the Model panel."
        )
    host.use_checkpoints(ckpt, base)  # read again: a rerun rewrote the file
    if (outcome.result or {}).get("kept") == "base":
        return (
            "The base checkpoint was kept (fine-tuning did not hold more on the choice objects): the main "
            "and the compare hand both show it."
        )
    return "Main hand: the adapted checkpoint; compare hand: the base one (before)."


class HandAdaptation:
    """Starts, follows and cancels adaptations of ``state``'s hand and shows them in ``panel``.

    Args:
        panel: the "Adapt to this hand" widgets.
        state: the hand and the main checkpoint adapted.
        work_dir: returns the folder the run folders go in (asked at each start).
        use_result: called with a successful outcome (from the job's thread); returns a markdown line
            saying what it did with the checkpoint (see :func:`use_adapted`).
    """

    def __init__(
        self,
        panel: AdaptPanel,
        state: ViewState,
        work_dir: Callable[[], Path],
        use_result: Callable[[AdaptOutcome], str],
    ) -> None:
        self._panel, self._state, self._work_dir, self._use_result = panel, state, work_dir, use_result
        self.job = AdaptJob(self._on_progress, self._on_done)
        self.command: CommandFn = adapt_command
        """Builds the command line (tests put a stand-in for ``machagrasp adapt`` here)."""
        self._start_lock = threading.Lock()
        self._t0 = time.monotonic()
        self._eta_from: tuple[float, float] | None = None
        """(time, fraction) the running run's ETA is measured from: its first progress reading (the child's
        start-up left out), the fraction raised by each :func:`kept_share`."""
        self._last: AdaptProgress | None = None
        self._bases: dict[Path, Path] = {}
        """adapted checkpoint -> its base: adapting with an adapted main model starts from its base again
        (and so finds its own run folder, finished), rather than fine-tuning twice."""

    def start(self, size: str | None = None) -> AdaptRequest:
        """Adapt the shown hand from the main checkpoint (from its base, if it is an adaptation's result) with
        the ``size`` options (default: the panel's choice), in the background. Raises
        :class:`MachaGraspError` while another adaptation runs, for an unknown size, or when the main hand's
        model is no checkpoint file."""
        chosen = size or str(self._panel.size.value)
        if chosen not in SIZES:
            raise MachaGraspError(f"unknown run size {chosen!r}", fix=f"use one of {tuple(SIZES)}")
        with self._start_lock:
            self._refuse_if_busy()
            st = self._state
            with st.lock:
                hand, origin, base = st.hand, st.origin, st.primary.checkpoint
            if base is None or origin is None:
                raise MachaGraspError(
                    "the main hand's model is not a checkpoint file", fix="load one in the Model panel first"
                )
            base = self._bases.get(base, base)
            out = run_folder(self._work_dir(), hand, base, chosen)
            spec = hand_spec(hand, origin, out)
            progress = out / "progress.json"
            request = AdaptRequest(
                command=self.command(spec, base, out, progress, SIZES[chosen]),
                out=out,
                progress_file=progress,
                checkpoint=AdaptFolder(out).checkpoint,
                label=hand.name,
                context={"hand_key": hand_key(hand), "base": str(base), "size": chosen},
            )
            try:
                started = self.job.start(request)
            except OSError as e:
                raise MachaGraspError(f"cannot start machagrasp adapt ({e})") from None
            if not started:
                self._refuse_if_busy()
                raise MachaGraspError("an adaptation is already running", fix="wait for it")
            self._t0, self._eta_from, self._last = time.monotonic(), None, None
            self._show_running(f"**{hand.name}** ({chosen.lower()}): starting … (run folder `{out}`)")
        return request

    def run(
        self, size: str | None = None, *, wait: bool = False, timeout: float = 3600.0
    ) -> AdaptOutcome | None:
        """:meth:`start`; with ``wait``, block and return how it ended (else ``None``). Raises
        :class:`MachaGraspError` as :meth:`start` does, and when ``timeout`` (s) passes first."""
        self.start(size)
        if not wait:
            return None
        if not self.job.wait(timeout):
            raise MachaGraspError(f"the adaptation took longer than {timeout:.0f} s (it is still running)")
        return self.job.last

    def _refuse_if_busy(self) -> None:
        if self.job.busy:
            req, p = self.job.request, self.job.progress
            where = f", {p.text()}" if p is not None else ""
            raise MachaGraspError(
                f"an adaptation is already running ({req.label if req else '?'}{where}); one runs at a time",
                fix="wait for it, or press Cancel adaptation",
            )

    def cancel(self) -> bool:
        """Stop the running adaptation (its whole process group); ``False`` when none runs."""
        return self.job.cancel()

    def _show_running(self, text: str) -> None:
        p = self._panel
        p.start.disabled = True
        p.cancel.disabled = False
        p.progress.visible = True
        p.progress.animated = True
        set_value(p.progress, 0.0)
        p.status.content = text
        p.result.content = ""

    def _on_progress(self, progress: AdaptProgress) -> None:
        p = self._panel
        set_value(p.progress, 100.0 * progress.fraction)
        req = self.job.request
        now = time.monotonic()
        if self._eta_from is None:
            self._eta_from = (now, progress.fraction)
        else:
            self._eta_from = (self._eta_from[0], self._eta_from[1] + kept_share(self._last, progress))
        self._last = progress
        t_from, f_from = self._eta_from
        times = f"{now - self._t0:.0f} s elapsed"
        if progress.state != "done":  # done: the text says so
            times += f", {eta_text(eta_seconds(now - t_from, progress.fraction, f_from))}"
        p.status.content = f"**{req.label if req else ''}**: {progress.text()} … ({times})"

    def _on_done(self, outcome: AdaptOutcome) -> None:
        p, req = self._panel, outcome.request
        p.start.disabled = False
        p.cancel.disabled = True
        p.progress.visible = False
        p.progress.animated = False
        if outcome.state == "cancelled":
            p.status.content = (
                f"**{req.label}**: cancelled after {outcome.seconds:.0f} s. Finished stages, shards and epochs "
                "are kept: *Adapt to this hand* again resumes."
            )
            return
        if outcome.state == "failed" or outcome.result is None:
            p.status.content = (
                f"**Error:** adapting {req.label} failed: {outcome.error} (log: `{req.stderr_log}`)"
            )
            return
        p.result.content = figures_markdown(outcome.result)
        self._bases[req.checkpoint] = Path(req.context["base"])
        try:
            done = self._use_result(outcome)
        except Exception as e:  # the figures stay; the checkpoint is on disk
            done = f"**Error:** the adapted checkpoint could not be loaded: {error_text(e)}"
        p.status.content = f"**{req.label}** adapted in {outcome.seconds:.0f} s. {done}"
