"""Errors in the GUI: a one-line text for the panels, and the guard that keeps a failing callback from
taking anything down."""

from __future__ import annotations

import traceback
from collections.abc import Callable
from typing import Protocol, TypeVar

import viser

from machagrasp.errors import MachaGraspError


def error_text(e: BaseException) -> str:
    """A :class:`MachaGraspError`'s own message (it says what to do); ``Type: message`` for anything else."""
    return str(e) if isinstance(e, MachaGraspError) else f"{type(e).__name__}: {e}"


class _Event(Protocol):
    """What :func:`guard` needs of an event: viser's ``GuiEvent`` and ``CommandEvent`` (hotkeys) both have it."""

    @property
    def client(self) -> viser.ClientHandle | None: ...


E = TypeVar("E", bound=_Event)


class Guard(Protocol):
    """A decorator for GUI and command callbacks (what :func:`guard` returns)."""

    def __call__(self, fn: Callable[[E], None], /) -> Callable[[E], None]: ...


def guard(report: Callable[[str], None]) -> Guard:
    """Decorator for GUI callbacks: an error becomes ``report("**Error:** ...")`` and a red notification in
    the tab that caused it (unexpected ones also print their traceback on the server)."""

    def decorate(fn: Callable[[E], None]) -> Callable[[E], None]:
        def wrapped(event: E) -> None:
            try:
                fn(event)
            except Exception as e:
                if not isinstance(e, MachaGraspError):
                    traceback.print_exc()
                report(f"**Error:** {error_text(e)}")
                if event.client is not None:
                    event.client.add_notification(
                        "MachaGrasp", error_text(e), color="red", auto_close_seconds=8.0
                    )

        return wrapped

    return decorate


def status_reporter(status: viser.GuiMarkdownHandle) -> tuple[Callable[[str], None], Guard]:
    """(report, guarded) for a panel whose status line is the markdown ``status``: ``report(text)`` shows text
    there, and ``guarded`` is :func:`guard` reporting into it."""

    def report(text: str) -> None:
        status.content = text

    return report, guard(report)
