"""The Ray backend of :func:`machagrasp.procs.map_unordered`: a job's tasks on a running Ray cluster.

``--ray auto|ADDRESS`` on a command sends its tasks here; without it nothing imports this module, so the
local path never loads Ray. One task is one shard or one unit, exactly as in the local pool. Each worker
process applies the job's setup once (the packed files that replace the driver's paths, then the pool
initialiser) before its first task of the job; a worker that dies mid-task has its task retried elsewhere
(``max_retries``), and results come back to the driver, which writes them.
"""

from __future__ import annotations

import logging
import socket
import uuid
from collections.abc import Callable, Iterable, Iterator
from typing import Any, TypeVar

from .errors import ClusterError
from .paths import PackedFiles, install_packed

T = TypeVar("T")
R = TypeVar("R")

__all__ = ["TASK_RETRIES", "connect", "node_label", "ray_map"]

TASK_RETRIES = 3
"""Times a task whose worker process or node died is run again before the job fails."""

_JOINED: str | None = None
"""The address this process joined a cluster at."""

_APPLIED: str | None = None
"""The job whose setup this worker process has applied."""


def connect(address: str) -> Any:
    """Join the Ray cluster at ``address`` (``auto``: the one started on this machine with ``ray start``);
    returns the ``ray`` module. Joining the same address twice is a no-op."""
    try:
        import ray
    except ImportError:
        raise ClusterError(
            "--ray needs the ray package, which is not installed",
            fix="pip install 'machagrasp[ray]' (on the driver and on every node)",
        ) from None
    global _JOINED
    if ray.is_initialized():
        if address == _JOINED:
            return ray
        ray.shutdown()  # joined to another cluster before: leave it for this one
    if address != "auto":
        _check_reachable(address)
    try:
        ray.init(address=address, logging_level=logging.WARNING, log_to_driver=False)
    except (ConnectionError, RuntimeError, ValueError) as e:
        raise ClusterError(
            f"cannot reach a Ray cluster at {address!r} ({str(e).strip().splitlines()[0]})",
            fix="start one with `ray start --head` and pass --ray auto, or give the head's ADDRESS (host:6379)",
        ) from None
    _JOINED = address
    return ray


def _check_reachable(address: str, timeout: float = 5.0) -> None:
    """Refuse an ADDRESS whose port nothing answers on (Ray itself would wait on it for minutes)."""
    host, _, port = address.removeprefix("ray://").rpartition(":")
    fix = "start the head with `ray start --head` and give its address (host:6379), or --ray auto there"
    try:
        socket.create_connection((host or "127.0.0.1", int(port)), timeout=timeout).close()
    except ValueError:
        raise ClusterError(f"bad --ray address {address!r}", fix="write auto or HOST:PORT") from None
    except OSError as e:
        raise ClusterError(
            f"cannot reach a Ray cluster at {address!r} ({e.strerror or e})", fix=fix
        ) from None


def node_label() -> str:
    """The machine a task ran on: the host name, and on a Ray worker the Ray node's id (several nodes may
    share one host)."""
    host = socket.gethostname()
    try:
        import sys

        ray = sys.modules.get("ray")
        if ray is not None and ray.is_initialized():
            return f"{host}/{ray.get_runtime_context().get_node_id()[:12]}"
    except Exception:  # no runtime context: not a Ray process
        pass
    return host


def _run_task(
    job: str,
    setup: tuple[PackedFiles | None, Callable[..., None] | None, tuple[Any, ...]],
    fn: Callable[[Any], Any],
    task: Any,
) -> tuple[str, Any]:
    """One task on a Ray worker: the job's setup on this process's first task of the job, then ``fn``."""
    global _APPLIED
    if job != _APPLIED:
        files, initializer, initargs = setup
        if files is not None and files.files:
            install_packed(files)
        if initializer is not None:
            initializer(*initargs)
        _APPLIED = job
    return node_label(), fn(task)


def ray_map(
    address: str,
    fn: Callable[[T], R],
    tasks: Iterable[T],
    *,
    initializer: Callable[..., None] | None,
    initargs: tuple[Any, ...],
    maxtasksperchild: int | None,
    files: PackedFiles | None,
) -> Iterator[tuple[str, R]]:
    """``(node, fn(task))`` for every task, in completion order, each task on one CPU of the cluster."""
    ray = connect(address)
    options: dict[str, Any] = {"num_cpus": 1, "max_retries": TASK_RETRIES}
    if maxtasksperchild:
        options["max_calls"] = maxtasksperchild
    remote = ray.remote(**options)(_run_task)
    job = uuid.uuid4().hex
    setup = ray.put((files, initializer, initargs))
    f = ray.put(fn)
    pending = [remote.remote(job, setup, f, task) for task in tasks]
    try:
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            if pending:  # and every other one finished meanwhile, in one call
                more, pending = ray.wait(pending, num_returns=len(pending), timeout=0)
                ready += more
            for ref in ready:
                yield _result(ray, ref)
    finally:
        for ref in pending:  # an interrupted or failed driver leaves no task running
            ray.cancel(ref, force=True)


def _result(ray: Any, ref: Any) -> Any:
    """A finished task's value; a task's own error is raised as itself, a lost task as :class:`ClusterError`."""
    try:
        return ray.get(ref)
    except ray.exceptions.RayTaskError as e:
        cause = getattr(e, "cause", None)
        if isinstance(cause, BaseException):
            raise cause from None
        raise
    except ray.exceptions.RayError as e:
        raise ClusterError(
            f"a task failed on the cluster after {TASK_RETRIES} retries ({type(e).__name__})",
            fix="check the nodes (`ray status`) and run the command again: finished work is kept",
        ) from None
