"""Uploads capped *before* they are buffered.

What viser (1.1.1, the locked version) does with an upload: the browser announces it
(``FileTransferStartUpload``: name, declared size, part count) and sends it in 512 kB parts
(``FileTransferPart``); the server keeps every part in memory, with no size limit at all, and only when all
parts are in does it join them and call the button's ``on_upload``. A 2 GB file is therefore 2 GB of server
memory before the app sees a byte, and a client that declares a small size but sends large parts is
buffered until the end too. The only bound is the websocket's per-message limit (``max_size``, 50 MiB, set
inside viser's server): each message is read whole before any handler runs.

:class:`UploadGuard` wraps viser's two handlers (the only way in, through viser's private handler table):
an announcement over the limit, or beyond the number of uploads allowed in flight, is refused and never
buffered; a part that would take a transfer past its declared size or the limit drops the transfer and its
buffered parts. Refused clients get a red notification; the browser's own "uploading" spinner for that file
stays up, as viser's client has no way to be told. Legitimate uploads go through viser unchanged.
"""

from __future__ import annotations

import inspect
import threading
from collections.abc import Callable
from typing import Any

import viser
from viser import _messages

from machagrasp.errors import UploadTooLargeError

MAX_IN_FLIGHT = 4
"""Uploads buffered at once, all clients together (each at most the limit)."""


class UploadGuard:
    """Refuses uploads larger than ``max_bytes`` before viser buffers them.

    Args:
        server: the viser server whose upload handlers are wrapped.
        max_bytes: the largest upload accepted.
        on_refused: called with the refusal (a :class:`UploadTooLargeError`) and the client's id.

    Raises:
        RuntimeError: viser's internals are not the ones this guard was written for (another version).
    """

    def __init__(
        self,
        server: viser.ViserServer,
        max_bytes: int,
        on_refused: Callable[[UploadTooLargeError, int], None],
        *,
        max_in_flight: int = MAX_IN_FLIGHT,
    ) -> None:
        self.max_bytes = int(max_bytes)
        self.max_in_flight = max_in_flight
        self.refused: list[str] = []
        """Every refusal's message, oldest first (the tests read it)."""
        self._on_refused = on_refused
        self._lock = threading.Lock()
        ws = getattr(server, "_websock_server", None)
        handlers = getattr(ws, "_incoming_handlers", None)
        self._states: dict[str, Any] | None = getattr(server.gui, "_current_file_upload_states", None)
        start_cls, part_cls = _messages.FileTransferStartUpload, _messages.FileTransferPart
        if (
            not isinstance(handlers, dict)
            or self._states is None
            or start_cls not in handlers
            or part_cls not in handlers
        ):
            raise RuntimeError(
                f"viser {viser.__version__}: the upload internals this guard wraps are missing; "
                "update app/_upload_guard.py for this version"
            )
        self._start_handlers = list(handlers[start_cls])
        self._part_handlers = list(handlers[part_cls])
        handlers[start_cls] = [self._on_start]
        handlers[part_cls] = [self._on_part]

    def _refuse(self, client_id: int, message: str) -> None:
        error = UploadTooLargeError(message, fix=f"upload at most {self.max_bytes / 1e6:g} MB")
        with self._lock:
            self.refused.append(str(error))
        self._on_refused(error, client_id)

    async def _on_start(self, client_id: Any, message: _messages.FileTransferStartUpload) -> None:
        assert self._states is not None
        size = int(message.size_bytes)
        if size > self.max_bytes or size < 0:
            self._refuse(
                client_id, f"{message.filename!r} is {size / 1e6:.1f} MB, more than the server accepts"
            )
            return
        if len(self._states) >= self.max_in_flight:
            self._refuse(
                client_id, f"{message.filename!r}: {len(self._states)} uploads are already in progress"
            )
            return
        for handler in self._start_handlers:
            if inspect.isawaitable(out := handler(client_id, message)):
                await out

    async def _on_part(self, client_id: Any, message: _messages.FileTransferPart) -> None:
        assert self._states is not None
        state = self._states.get(message.transfer_uuid)
        if state is None:
            return  # refused (or unknown): nothing is kept
        declared = min(int(state["total_bytes"]), self.max_bytes)
        if int(state["transferred_bytes"]) + len(message.content) > declared:
            self._states.pop(message.transfer_uuid, None)
            self._refuse(client_id, f"{state['filename']!r} sent more bytes than it announced")
            return
        for handler in self._part_handlers:
            if inspect.isawaitable(out := handler(client_id, message)):
                await out
