"""The last stage of ``machagrasp adapt``: the base and the adapted checkpoint on held-out objects.

On every held-out object, seeded naive wrist proposals (:func:`machagrasp.sim.propose_wrist_poses`); at
each pose the base checkpoint's articulation ("before", with its own decode for this hand) and the adapted
one's ("after", with the calibrated decode) are hold-tested with the strict protocol, and optionally the
closing oracle from the proposal's open pre-shape. Every method sees the same poses, so the comparison is
paired: the summary counts the poses each one holds and the other drops.
"""

from __future__ import annotations

import functools
import zlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

METHODS: tuple[str, ...] = ("before", "after", "oracle")


@dataclass(frozen=True)
class ObjectTask:
    """One held-out object's work (picklable, for the worker processes)."""

    hand: str
    """URDF path or bundled hand name."""
    object_id: str
    before: str
    """The base checkpoint."""
    after: str
    """The adapted checkpoint."""
    proposals: int
    seed: int
    oracle: bool


@functools.lru_cache(maxsize=4)
def _model(path: str):  # -> MachaGrasp
    from ..paths import local_file
    from ..predict import MachaGrasp

    return MachaGrasp.from_checkpoint(local_file(path))


def evaluate_object(task: ObjectTask) -> dict[str, Any]:
    """Hold-test every method at the object's seeded wrist proposals; per method, success and failure
    reason per pose."""
    from ..data import cached_object
    from ..hand import cached_hand
    from ..sim import HoldTester, close_hand, propose_wrist_poses

    hand, obj = cached_hand(task.hand), cached_object(task.object_id)
    tester = HoldTester(hand, obj)
    rng = np.random.default_rng([task.seed, zlib.crc32(task.object_id.encode())])
    pts, nrm = obj.sample_surface(2048, seed=0)
    props = propose_wrist_poses(tester.scene, pts, nrm, task.proposals, rng)
    T = props.T_object_wrist
    out: dict[str, Any] = {"object": task.object_id, "poses": len(T)}
    if not len(T):
        return out
    for name, path in (("before", task.before), ("after", task.after)):
        q = _model(path).predict(hand, obj, T).q
        out[name] = _holds(tester, T, q)
    if task.oracle:
        closed = [close_hand(tester, T[i], props.q_open[i]) for i in range(len(T))]
        Ts = np.array([c[1] for c in closed])
        qs = np.array([c[0] for c in closed])
        out["oracle"] = _holds(tester, Ts, qs)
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
    tally = {"before": 0, "after": 0, "n": 0}
    bar = tqdm(total=len(tasks), desc=desc, unit="object", disable=not progress)
    if on_object is not None:
        on_object(0)
    try:
        init = single_thread_worker if workers > 1 or ray is not None else None
        files = _pack_tasks(tasks) if ray is not None else None
        for res in map_unordered(evaluate_object, tasks, workers, initializer=init, ray=ray, files=files):
            results[res["object"]] = res
            tally["n"] += res["poses"]
            for m in ("before", "after"):
                tally[m] += sum(res.get(m, {}).get("success", []))
            n = max(tally["n"], 1)
            bar.set_postfix(
                poses=tally["n"], before=f"{tally['before'] / n:.0%}", after=f"{tally['after'] / n:.0%}"
            )
            bar.update(1)
            if on_object is not None:
                on_object(len(results))
    finally:
        bar.close()
    return [results[t.object_id] for t in tasks]


def summarise(per_object: list[dict[str, Any]]) -> dict[str, Any]:
    """Per method: poses, successes, rate and its 95 % Wilson interval; the paired counts of after vs
    before (poses only the adapted checkpoint holds, only the base holds); the failure reasons."""
    from ..evaluation import wilson_interval

    ok = {
        m: np.array([s for r in per_object for s in r.get(m, {}).get("success", [])], bool) for m in METHODS
    }
    n = sum(r["poses"] for r in per_object)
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
    if "before" in methods and "after" in methods:
        paired = {
            "gained": int((ok["after"] & ~ok["before"]).sum()),
            "lost": int((ok["before"] & ~ok["after"]).sum()),
        }
    return {"objects": len(per_object), "poses": n, "methods": methods, "paired": paired}


def _pack_tasks(tasks: list[ObjectTask]):  # -> PackedFiles
    """The hands', objects' and checkpoints' files the tasks name by their paths on this machine."""
    from pathlib import Path

    from ..hand import pack_hands
    from ..objects import pack_objects
    from ..paths import PackedFiles

    checkpoints = PackedFiles.of({p: Path(p) for t in tasks for p in (t.before, t.after)})
    hands = pack_hands(dict.fromkeys(t.hand for t in tasks))
    return checkpoints.merged(hands, pack_objects(t.object_id for t in tasks))
