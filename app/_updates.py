"""The update worker: one thread that applies wrist moves, coalescing a burst of gizmo updates into the newest
pose, so that a drag never queues up predictions."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class WristRequest:
    """One requested wrist move."""

    T: np.ndarray
    """(4, 4) the new wrist pose, object frame."""
    t0: float
    """``time.perf_counter()`` when it was requested (for the latency figure)."""
    from_gizmo: bool
    """Sent by the gizmo itself (so the gizmo need not be moved)."""
    seq: int


class UpdateWorker:
    """Runs ``apply(request)`` for the newest pending request, one at a time, in a daemon thread.

    Args:
        apply: applies one move; an error it raises goes to ``on_error`` and the worker keeps serving.
        on_error: reports an error of ``apply``.
    """

    def __init__(
        self, apply: Callable[[WristRequest], None], on_error: Callable[[BaseException], None]
    ) -> None:
        self._apply = apply
        self._on_error = on_error
        self._cond = threading.Condition()
        self._pending: WristRequest | None = None
        self._req_seq = 0
        self._done_seq = 0
        self._stopping = False
        self._thread = threading.Thread(target=self._loop, name="machagrasp-viewer-update", daemon=True)
        self._thread.start()

    def request(self, T: np.ndarray, *, from_gizmo: bool) -> None:
        """Ask for a move to ``T`` (4, 4); replaces a request not yet started."""
        with self._cond:
            self._req_seq += 1
            self._pending = WristRequest(T, time.perf_counter(), from_gizmo, self._req_seq)
            self._cond.notify_all()

    def wait_idle(self, timeout: float) -> bool:
        """Wait until every requested move has been applied; ``False`` on timeout."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while self._done_seq < self._req_seq:
                left = deadline - time.monotonic()
                if left <= 0:
                    return False
                self._cond.wait(left)
        return True

    def request_stop(self) -> bool:
        """Tell the thread to end after the move in progress; ``False`` when it was told already."""
        with self._cond:
            if self._stopping:
                return False
            self._stopping = True
            self._cond.notify_all()
            return True

    def join(self, timeout: float) -> None:
        self._thread.join(timeout=timeout)

    def _loop(self) -> None:
        while True:
            with self._cond:
                while self._pending is None and not self._stopping:
                    self._cond.wait()
                if self._stopping:
                    return
                req = self._pending
                self._pending = None
            assert req is not None
            try:
                self._apply(req)
            except Exception as e:  # shown in the GUI; the worker keeps serving
                self._on_error(e)
            with self._cond:
                self._done_seq = max(self._done_seq, req.seq)
                self._cond.notify_all()
