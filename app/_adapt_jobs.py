"""``machagrasp adapt`` in a child process, watched from a thread: so that the viewer's memory stays its own,
the GUI never waits, and a cancel can kill the whole run (its synthesis and evaluation pools included).

:class:`AdaptJob` runs one command at a time in its own session (process group), with stdout and stderr in
log files beside the run, polls the run's ``--progress-file`` (written by ``machagrasp adapt``) and
reports it, then reports how it ended: the ``--json`` summary on success, the last line of stderr on a
failure, or a cancel.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

AdaptState = Literal["idle", "running", "succeeded", "failed", "cancelled"]

STAGE_TEXT = {
    "synthesis": "few-shot synthesis",
    "finetune": "fine-tuning",
    "calibration": "calibration",
    "evaluation": "before/after hold test",
}


@dataclass(frozen=True)
class AdaptProgress:
    """One reading of the run's progress file."""

    state: str
    """``running`` or ``done``."""
    stage: str
    index: int
    stages: int
    done: int
    total: int
    unit: str
    fraction: float
    """The run's share done, 0 … 1."""

    def text(self) -> str:
        """E.g. ``[2/4] fine-tuning: 12/40 epochs``."""
        if self.state == "done":
            return f"[{self.stages}/{self.stages}] done"
        name = STAGE_TEXT.get(self.stage, self.stage)
        steps = f": {self.done}/{self.total} {self.unit}s" if self.total > 1 else ""
        return f"[{self.index + 1}/{self.stages}] {name}{steps}"


def read_progress(path: Path) -> AdaptProgress | None:
    """The progress in ``path`` (written atomically by ``machagrasp adapt --progress-file``); ``None`` when the
    file is missing or not a progress object."""
    try:
        d = json.loads(path.read_text())
        return AdaptProgress(
            state=str(d["state"]),
            stage=str(d["stage"]),
            index=int(d["index"]),
            stages=int(d["stages"]),
            done=int(d["done"]),
            total=int(d["total"]),
            unit=str(d["unit"]),
            fraction=min(max(float(d["fraction"]), 0.0), 1.0),
        )
    except (OSError, ValueError, KeyError, TypeError):
        return None


@dataclass(frozen=True)
class AdaptRequest:
    """One run: the command and the files it writes."""

    command: Sequence[str]
    out: Path
    """The run folder (``--out``); the logs go there too."""
    progress_file: Path
    checkpoint: Path
    """Where the adapted checkpoint appears (``out/adapted.safetensors``)."""
    label: str = ""
    """What is adapted, for the messages (e.g. the hand's name)."""
    context: dict[str, Any] = field(default_factory=dict)
    """Whatever the caller needs back with the outcome (the job does not read it)."""

    @property
    def stdout_log(self) -> Path:
        return self.out / "viewer-stdout.log"

    @property
    def stderr_log(self) -> Path:
        return self.out / "viewer-stderr.log"


@dataclass(frozen=True)
class AdaptOutcome:
    request: AdaptRequest
    state: AdaptState
    """``succeeded``, ``failed`` or ``cancelled``."""
    result: dict[str, Any] | None
    """The run's summary (``machagrasp adapt --json``) when it succeeded."""
    error: str | None
    """Why it failed: the last line of its stderr (and the exit code)."""
    returncode: int | None
    seconds: float


ProgressFn = Callable[[AdaptProgress], None]
DoneFn = Callable[[AdaptOutcome], None]


def last_line(text: str) -> str:
    """The last non-blank line of ``text`` (progress bars' carriage returns split lines too)."""
    lines = [s.strip() for s in text.replace("\r", "\n").splitlines() if s.strip()]
    return lines[-1] if lines else ""


def _summary(stdout: str) -> dict[str, Any] | None:
    """The ``--json`` summary: the last stdout line that is a JSON object."""
    for line in reversed(stdout.splitlines()):
        if line.startswith("{"):
            try:
                obj = json.loads(line)
            except ValueError:
                continue
            return obj if isinstance(obj, dict) else None
    return None


class AdaptJob:
    """Runs one :class:`AdaptRequest` at a time; ``on_progress`` and ``on_done`` are called from its thread.

    Args:
        on_progress: each new reading of the progress file.
        on_done: once per run, when the process has ended (after a cancel too).
        poll_s: how often the process and its progress file are looked at.
        kill_grace_s: after a cancel's SIGTERM, how long the process group has before SIGKILL.
    """

    def __init__(
        self, on_progress: ProgressFn, on_done: DoneFn, *, poll_s: float = 0.2, kill_grace_s: float = 0.5
    ) -> None:
        self._on_progress, self._on_done = on_progress, on_done
        self.poll_s, self.kill_grace_s = poll_s, kill_grace_s
        self._lock = threading.Lock()
        self._thread: threading.Thread | None = None
        self._proc: subprocess.Popen[bytes] | None = None
        self._cancelled = threading.Event()
        self.state: AdaptState = "idle"
        self.request: AdaptRequest | None = None
        self.progress: AdaptProgress | None = None
        """The latest reading of the running (or last) run."""
        self.last: AdaptOutcome | None = None

    @property
    def busy(self) -> bool:
        t = self._thread
        return t is not None and t.is_alive()

    @property
    def pid(self) -> int | None:
        """The running process's id (also its process group's)."""
        p = self._proc
        return p.pid if p is not None and p.poll() is None else None

    def start(self, request: AdaptRequest) -> bool:
        """Start ``request``; ``False`` (nothing started) while another run is going. Raises ``OSError`` when
        the command cannot be started."""
        with self._lock:
            if self.busy:
                return False
            request.out.mkdir(parents=True, exist_ok=True)
            request.progress_file.unlink(missing_ok=True)  # a stale reading is not this run's
            self._cancelled.clear()
            with request.stdout_log.open("wb") as out, request.stderr_log.open("wb") as err:
                self._proc = subprocess.Popen(
                    list(request.command),
                    stdin=subprocess.DEVNULL,
                    stdout=out,
                    stderr=err,
                    start_new_session=True,  # its own process group: a cancel reaches its workers
                )
            self.state, self.request, self.progress, self.last = "running", request, None, None
            self._thread = threading.Thread(
                target=self._watch, args=(request, self._proc), name="machagrasp-adapt", daemon=True
            )
            self._thread.start()
            return True

    def cancel(self) -> bool:
        """Stop the running process group (SIGTERM, then SIGKILL after ``kill_grace_s``) and wait for it;
        ``False`` when nothing was running. ``on_done`` reports ``cancelled``."""
        with self._lock:
            proc = self._proc
            if proc is None or not self.busy:
                return False
            self._cancelled.set()
            _signal_group(proc.pid, signal.SIGTERM)
            with contextlib.suppress(subprocess.TimeoutExpired):
                proc.wait(self.kill_grace_s)
            _signal_group(proc.pid, signal.SIGKILL)  # workers that outlived the leader, or a stuck leader
            proc.wait()
        self.wait(5.0)
        return True

    def wait(self, timeout: float | None = None) -> bool:
        """Wait for the running run to end (and ``on_done`` to return); ``True`` when none is running."""
        t = self._thread
        if t is not None and t is not threading.current_thread():
            t.join(timeout)
        return not self.busy

    def _watch(self, request: AdaptRequest, proc: subprocess.Popen[bytes]) -> None:
        t0, seen = time.monotonic(), -1.0
        while True:
            code = proc.poll()
            seen = self._read(request.progress_file, seen)
            if code is not None:
                break
            time.sleep(self.poll_s)
        self._read(request.progress_file, seen)
        outcome = self._outcome(request, code, time.monotonic() - t0)
        self.state, self.last = outcome.state, outcome
        self._on_done(outcome)

    def _read(self, path: Path, seen: float) -> float:
        """Report the progress file if it changed since ``seen`` (its mtime); the mtime now."""
        try:
            mtime = path.stat().st_mtime
        except OSError:
            return seen
        if mtime != seen and (p := read_progress(path)) is not None:
            self.progress = p
            self._on_progress(p)
        return mtime

    def _outcome(self, request: AdaptRequest, code: int, seconds: float) -> AdaptOutcome:
        if self._cancelled.is_set() and code != 0:  # a run that finished as the cancel came counts
            return AdaptOutcome(request, "cancelled", None, None, code, seconds)
        stdout = _read_text(request.stdout_log)
        result = _summary(stdout) if code == 0 else None
        if code == 0 and result is not None:
            return AdaptOutcome(request, "succeeded", result, None, code, seconds)
        why = last_line(_read_text(request.stderr_log))
        if code == 0:
            why = why or "no summary on stdout"
            error = f"the run ended without its summary ({why})"
        else:
            error = f"{why or 'no message on stderr'} (exit code {code})"
        return AdaptOutcome(request, "failed", None, error, code, seconds)


def _signal_group(pgid: int, sig: signal.Signals) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):  # the whole group is gone already
        os.killpg(pgid, sig)


def _read_text(path: Path) -> str:
    try:
        return path.read_text(errors="replace")
    except OSError:
        return ""
