"""Process helpers every command shares: peak memory, and "run here, in a spawned pool or on a Ray cluster"."""

from __future__ import annotations

import resource
import socket
from collections.abc import Callable, Iterable, Iterator
from typing import TYPE_CHECKING, Any, TypeVar

if TYPE_CHECKING:
    from .paths import PackedFiles

T = TypeVar("T")
R = TypeVar("R")

__all__ = ["map_on_nodes", "map_unordered", "peak_rss_mb", "single_thread_worker"]


def peak_rss_mb(children: bool = False) -> float:
    """Peak resident set size (MB) of this process, or of its largest finished child (``children``).

    For this process it reads Linux's ``VmHWM``, the high-water mark of the current address space, which
    starts afresh at ``exec``: ``getrusage``'s ``ru_maxrss`` survives ``exec``, so a command started from a
    large process (a test run, a notebook) would report its parent's size. Elsewhere, ``ru_maxrss``."""
    if not children:
        try:
            with open("/proc/self/status", encoding="ascii") as f:
                for line in f:
                    if line.startswith("VmHWM:"):
                        return round(int(line.split()[1]) / 1024.0, 1)  # kB
        except OSError:
            pass
    who = resource.RUSAGE_CHILDREN if children else resource.RUSAGE_SELF
    return round(resource.getrusage(who).ru_maxrss / 1024.0, 1)


def single_thread_worker() -> None:
    """Pool initialiser: one torch thread per worker process (the workers are the parallelism)."""
    import torch

    torch.set_num_threads(1)


def map_unordered(
    fn: Callable[[T], R],
    tasks: Iterable[T],
    workers: int,
    *,
    initializer: Callable[..., None] | None = single_thread_worker,
    initargs: tuple[Any, ...] = (),
    maxtasksperchild: int | None = None,
    ray: str | None = None,
    files: PackedFiles | None = None,
) -> Iterator[R]:
    """Yield ``fn(task)`` for every task, in completion order (:func:`map_on_nodes` without the nodes)."""
    for _node, result in map_on_nodes(
        fn,
        tasks,
        workers,
        initializer=initializer,
        initargs=initargs,
        maxtasksperchild=maxtasksperchild,
        ray=ray,
        files=files,
    ):
        yield result


def map_on_nodes(
    fn: Callable[[T], R],
    tasks: Iterable[T],
    workers: int,
    *,
    initializer: Callable[..., None] | None = single_thread_worker,
    initargs: tuple[Any, ...] = (),
    maxtasksperchild: int | None = None,
    ray: str | None = None,
    files: PackedFiles | None = None,
) -> Iterator[tuple[str, R]]:
    """Yield ``(node, fn(task))`` for every task, in completion order; ``node`` names the machine it ran on.

    Without ``ray``: one worker (or fewer than two tasks) runs here, in order, after calling the initialiser
    once, so there is no process start-up to wait for; more run in ``workers`` spawned processes (spawn, never
    fork: torch and MuJoCo hold threads), and ``node`` is this host. ``fn`` and the tasks must pickle in the
    second case.

    With ``ray`` (``auto`` or a cluster's address): every task runs on one CPU of that Ray cluster
    (:func:`machagrasp.cluster.ray_map`), whatever ``workers`` says; each worker process unpacks ``files``
    (the hands', objects' and checkpoints' files the tasks name by their paths here) and calls the
    initialiser before its first task, and a task whose worker dies is retried.
    """
    if ray is not None:
        from .cluster import ray_map

        yield from ray_map(
            ray,
            fn,
            tasks,
            initializer=initializer,
            initargs=initargs,
            maxtasksperchild=maxtasksperchild,
            files=files,
        )
        return
    host = socket.gethostname()
    tasks = list(tasks)
    if workers <= 1 or len(tasks) <= 1:
        if initializer is not None:
            initializer(*initargs)
        for task in tasks:
            yield host, fn(task)
        return
    import multiprocessing as mp

    ctx = mp.get_context("spawn")
    with ctx.Pool(
        min(workers, len(tasks)),
        initializer=initializer,
        initargs=initargs,
        maxtasksperchild=maxtasksperchild,
    ) as pool:
        for result in pool.imap_unordered(fn, tasks):
            yield host, result
