"""Process helpers every command shares: peak memory, and "run here or in a spawned pool"."""

from __future__ import annotations

import resource
from collections.abc import Callable, Iterable, Iterator
from typing import Any, TypeVar

T = TypeVar("T")
R = TypeVar("R")

__all__ = ["map_unordered", "peak_rss_mb", "single_thread_worker"]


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
) -> Iterator[R]:
    """Yield ``fn(task)`` for every task, in completion order.

    One worker (or fewer than two tasks) runs here, in order, after calling the initialiser once, so there is
    no process start-up to wait for; more run in ``workers`` spawned processes (spawn, never fork: torch and
    MuJoCo hold threads). ``fn`` and the tasks must pickle in the second case.
    """
    tasks = list(tasks)
    if workers <= 1 or len(tasks) <= 1:
        if initializer is not None:
            initializer(*initargs)
        for task in tasks:
            yield fn(task)
        return
    import multiprocessing as mp

    ctx = mp.get_context("spawn")
    with ctx.Pool(
        min(workers, len(tasks)),
        initializer=initializer,
        initargs=initargs,
        maxtasksperchild=maxtasksperchild,
    ) as pool:
        yield from pool.imap_unordered(fn, tasks)
