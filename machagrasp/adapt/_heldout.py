"""The held-out stages of ``machagrasp adapt``: checkpoints hold-tested on objects the synthesis never used.

On every object, the wrist proposals of ``machagrasp evaluate`` (:func:`machagrasp.sim.evaluation_proposals`:
the same seed gives the same poses as ``evaluate --seed``); at each pose every checkpoint's articulation, with
its own decode for this hand, is hold-tested with the strict protocol, and optionally the closing oracle from
the proposal's open pre-shape. Every method sees the same poses, so the comparisons are paired: pose by pose,
the ones each method holds and another drops.
"""

from __future__ import annotations

import functools
import hashlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

ORACLE = "oracle"
"""The closing oracle's method name."""


@dataclass(frozen=True)
class ObjectTask:
    """One held-out object's work (picklable, for the worker processes)."""

    hand: str
    """URDF path or bundled hand name."""
    object_id: str
    checkpoints: tuple[tuple[str, str], ...]
    """(method name, checkpoint path) of every checkpoint tested."""
    proposals: int
    seed: int
    oracle: bool


@functools.lru_cache(maxsize=4)
def _model(path: str):  # -> MachaGrasp
    from ..paths import local_file
    from ..predict import MachaGrasp

    return MachaGrasp.from_checkpoint(local_file(path))


def poses_digest(T: np.ndarray) -> str:
    """A short fingerprint of wrist poses (float64 bytes), to check that two runs tested the same ones."""
    return hashlib.sha1(np.ascontiguousarray(T, dtype=np.float64).tobytes()).hexdigest()[:16]


def evaluate_object(task: ObjectTask) -> dict[str, Any]:
    """Hold-test every method at the object's evaluation proposals; per method, success and failure reason
    per pose."""
    from ..data import cached_object
    from ..hand import cached_hand
    from ..sim import HoldTester, close_hand, evaluation_proposals

    hand, obj = cached_hand(task.hand), cached_object(task.object_id)
    tester = HoldTester(hand, obj)
    props, _ = evaluation_proposals(tester.scene, obj, task.object_id, task.proposals, task.seed)
    T = props.T_object_wrist
    out: dict[str, Any] = {"object": task.object_id, "poses": len(T), "poses_sha1": poses_digest(T)}
    if not len(T):
        return out
    for name, path in task.checkpoints:
        q = _model(path).predict(hand, obj, T).q
        out[name] = _holds(tester, T, q)
    if task.oracle:
        closed = [close_hand(tester, T[i], props.q_open[i]) for i in range(len(T))]
        Ts = np.array([c[1] for c in closed])
        qs = np.array([c[0] for c in closed])
        out[ORACLE] = _holds(tester, Ts, qs)
    return out


def _holds(tester: Any, T: np.ndarray, q: np.ndarray) -> dict[str, list]:
    results = [tester.run(T[i], q[i]) for i in range(len(q))]
    return {"success": [bool(r.success) for r in results], "reasons": [r.reason for r in results]}


def run_heldout(
    tasks: list[ObjectTask],
    workers: int,
    desc: str,
    progress: bool,
    on_object: Callable[[int], None] | None = None,
    *,
    ray: str | None = None,
) -> list[dict[str, Any]]:
    """Every object's results, in the order of ``tasks``, with a progress bar over the objects (and
    ``on_object(objects done)`` at the start and after each one); on the Ray cluster at ``ray`` when given,
    with the hand's, objects' and checkpoints' files sent along."""
    from tqdm import tqdm

    from ..procs import map_unordered, single_thread_worker

    results: dict[str, dict[str, Any]] = {}
    shown = [name for name, _ in tasks[0].checkpoints] if tasks else []
    tally = dict.fromkeys(shown, 0)
    n_poses = 0
    bar = tqdm(total=len(tasks), desc=desc, unit="object", disable=not progress)
    if on_object is not None:
        on_object(0)
    try:
        init = single_thread_worker if workers > 1 or ray is not None else None
        files = _pack_tasks(tasks) if ray is not None else None
        for res in map_unordered(evaluate_object, tasks, workers, initializer=init, ray=ray, files=files):
            results[res["object"]] = res
            n_poses += res["poses"]
            for m in shown:
                tally[m] += sum(res.get(m, {}).get("success", []))
            n = max(n_poses, 1)
            bar.set_postfix(poses=n_poses, **{m: f"{k / n:.0%}" for m, k in tally.items()})
            bar.update(1)
            if on_object is not None:
                on_object(len(results))
    finally:
        bar.close()
    return [results[t.object_id] for t in tasks]


def summarise(per_object: list[dict[str, Any]], pair: tuple[str, str] | None = None) -> dict[str, Any]:
    """Per method: poses, successes, rate and its 95 % Wilson interval, and the failure reasons; for
    ``pair`` (new, old), the paired counts: poses only ``new`` holds (``gained``), only ``old`` (``lost``)."""
    from ..evaluation import wilson_interval

    n = sum(r["poses"] for r in per_object)
    names = list(dict.fromkeys(k for r in per_object for k, v in r.items() if isinstance(v, dict)))
    ok = {m: successes(per_object, m) for m in names}
    methods = {}
    for m, arr in ok.items():
        if len(arr) != n or n == 0:
            continue
        lo, hi = wilson_interval(int(arr.sum()), n)
        reasons: dict[str, int] = {}
        for r in per_object:
            for reason in r.get(m, {}).get("reasons", []):
                reasons[reason] = reasons.get(reason, 0) + 1
        methods[m] = {"n": n, "successes": int(arr.sum()), "rate": float(arr.mean()), "ci95": [lo, hi]}
        methods[m]["reasons"] = reasons
    paired = {}
    if pair is not None and pair[0] in methods and pair[1] in methods:
        new, old = ok[pair[0]], ok[pair[1]]
        paired = {"gained": int((new & ~old).sum()), "lost": int((old & ~new).sum())}
    return {"objects": len(per_object), "poses": n, "methods": methods, "paired": paired}


def successes(per_object: list[dict[str, Any]], method: str) -> np.ndarray:
    """(poses,) whether ``method`` held each pose, over the objects in order."""
    return np.array([s for r in per_object for s in r.get(method, {}).get("success", [])], bool)


def _pack_tasks(tasks: list[ObjectTask]):  # -> PackedFiles
    """The hands', objects' and checkpoints' files the tasks name by their paths on this machine."""
    from pathlib import Path

    from ..hand import pack_hands
    from ..objects import pack_objects
    from ..paths import PackedFiles

    checkpoints = PackedFiles.of({p: Path(p) for t in tasks for _, p in t.checkpoints})
    hands = pack_hands(dict.fromkeys(t.hand for t in tasks))
    return checkpoints.merged(hands, pack_objects(t.object_id for t in tasks))
