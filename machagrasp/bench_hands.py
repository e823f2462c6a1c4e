"""``bench hands``: the hand analysis and synthesis on procedural hands (:mod:`machagrasp.hand.procedural`).

For each of ``n`` generated hands: load it, compare the analysis with the hand's ground truth (palm,
fingertips, roles, closing signs, approach side), then synthesise on a few procedural objects: naive wrist
proposals (:func:`~machagrasp.sim.propose_wrist_poses`), the closing oracle, the strict hold test. A hand
*yields* when at least one of its grasps holds. The summary gives the analysis accuracy and the yield per
layout, with their 95 % Wilson intervals.

Parallel-jaw grippers are counted apart, in their own layout row and outside the fingered hands' yield, so
that the fingered figure measures hands with fingers alone. A jaw's sliding joints are driven as the strict
test drives every prismatic joint (:meth:`~machagrasp.sim.Physics.drive`).
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import tyro

from ._io import atomic_write_json, jsonable
from .errors import ConfigError, MachaGraspError
from .procs import map_unordered

DEFAULT_OBJECTS = ("procedural:cylinder:12", "procedural:box:23")
"""A 4.3 x 7.5 cm cylinder and a 4.1 x 4.9 x 5.1 cm box: graspable by every generated hand's opening."""


@dataclass(frozen=True)
class HandBench:
    """One procedural hand's result."""

    name: str
    seed: int
    layout: str
    dof: int
    mismatches: tuple[str, ...]
    """Where the analysis differs from the truth (empty: recovered)."""
    proposals: int
    """Wrist proposals made, over all objects."""
    attempts: int
    """Candidates drawn to make them."""
    stable: int
    """Grasps that passed the strict hold test."""
    seconds: float
    error: str | None = None
    """A MachaGraspError's message, if loading or simulating failed."""

    @property
    def yields(self) -> bool:
        return self.stable > 0


def bench_hand(seed: int, objects: Sequence[str] = DEFAULT_OBJECTS, proposals: int = 6) -> HandBench:
    """Analyse and synthesise on procedural hand ``seed``: ``proposals`` wrist proposals per object (seeded
    by the hand's seed), each closed by the oracle and hold-tested (strict)."""
    from .hand import load_hand_from_string
    from .hand.procedural import generate_hand, truth_mismatches

    t0 = time.perf_counter()
    ph = generate_hand(seed)
    try:
        hand = load_hand_from_string(ph.urdf, source=f"{ph.name}.urdf")
    except MachaGraspError as e:
        return HandBench(
            ph.name, seed, ph.layout, 0, ("does not load",), 0, 0, 0, time.perf_counter() - t0, str(e)
        )
    assert ph.truth is not None
    mismatches = truth_mismatches(hand, ph.truth)
    made = drawn = stable = 0
    error = None
    try:
        for k, object_id in enumerate(objects):
            m, a, s = _synthesise(hand, object_id, proposals, np.random.default_rng([seed, k]))
            made, drawn, stable = made + m, drawn + a, stable + s
    except MachaGraspError as e:
        error = str(e)
    return HandBench(
        ph.name, seed, ph.layout, hand.dof, mismatches, made, drawn, stable, time.perf_counter() - t0, error
    )


def _synthesise(hand: Any, object_id: str, proposals: int, rng: np.random.Generator) -> tuple[int, int, int]:
    """(proposals made, candidates drawn, stable grasps) of ``hand`` on one object."""
    from .objects import object_from_id
    from .sim import HoldTester, oracle_grasp, propose_wrist_poses

    obj = object_from_id(object_id)
    tester = HoldTester(hand, obj)
    points, normals = obj.sample_surface(1024, 0)
    props = propose_wrist_poses(tester.scene, points, normals, proposals, rng)
    stable = sum(
        oracle_grasp(tester, T, q).hold.success
        for T, q in zip(props.T_object_wrist, props.q_open, strict=True)
    )
    return len(props.T_object_wrist), props.attempts, int(stable)


def _bench_task(args: tuple[int, tuple[str, ...], int]) -> HandBench:
    return bench_hand(args[0], args[1], args[2])


def bench_procedural_hands(
    n: int = 500,
    seed: int = 0,
    objects: Sequence[str] = DEFAULT_OBJECTS,
    proposals: int = 6,
    workers: int = 1,
    progress: Callable[[str], None] | None = None,
) -> list[HandBench]:
    """:func:`bench_hand` on procedural hands ``seed * 1_000_000 + i`` for ``i < n`` (the hands of
    :func:`~machagrasp.hand.procedural.generate_hands`), in ``workers`` processes; ``progress`` gets a line
    with the rate and ETA every 10 hands. Results in seed order."""
    if n < 1 or proposals < 1 or not objects:
        raise ConfigError(
            f"need n >= 1, proposals >= 1 and objects (got n={n}, proposals={proposals}, {len(objects)} objects)",
            fix="pass --n and --proposals of at least 1 and one or more --objects",
        )
    tasks = [(seed * 1_000_000 + i, tuple(objects), proposals) for i in range(n)]
    out: list[HandBench] = []
    t0 = time.perf_counter()
    for r in map_unordered(_bench_task, tasks, workers):
        out.append(r)
        if progress is not None and (len(out) % 10 == 0 or len(out) == n):
            rate = len(out) / max(time.perf_counter() - t0, 1e-9)
            progress(f"  {len(out)}/{n} hands  {rate:.2f} hands/s  ETA {(n - len(out)) / rate:.0f} s")
    return sorted(out, key=lambda r: r.seed)


def summarise(results: Sequence[HandBench]) -> dict[str, Any]:
    """Analysis accuracy (all hands) and synthesis yield per layout, with Wilson intervals; the hands the
    analysis got wrong and the hands that yielded nothing, by name."""
    from .evaluation import wilson_interval

    layouts: dict[str, dict[str, Any]] = {}
    for lay in sorted({r.layout for r in results}):
        rs = [r for r in results if r.layout == lay]
        k = sum(r.yields for r in rs)
        layouts[lay] = {"hands": len(rs), "yield": k / len(rs), "yield_ci": wilson_interval(k, len(rs))}
    grasping = [r for r in results if r.layout != "jaw"]
    k_right = sum(not r.mismatches for r in results)
    k_yield = sum(r.yields for r in grasping)
    return {
        "hands": len(results),
        "analysis_correct": k_right / len(results) if results else 0.0,
        "analysis_ci": wilson_interval(k_right, len(results)),
        "fingered_hands": len(grasping),
        "fingered_yield": k_yield / len(grasping) if grasping else 0.0,
        "fingered_yield_ci": wilson_interval(k_yield, len(grasping)),
        "per_layout": layouts,
        "wrong_analysis": {r.name: list(r.mismatches) for r in results if r.mismatches},
        "no_stable_grasp": [r.name for r in results if not r.yields],
        "errors": {r.name: r.error for r in results if r.error},
        "seconds_per_hand": float(np.mean([r.seconds for r in results])) if results else 0.0,
    }


def format_summary(s: dict[str, Any]) -> str:
    """The summary as a few lines of text."""
    lo, hi = s["analysis_ci"]
    ylo, yhi = s["fingered_yield_ci"]
    lines = [
        f"{s['hands']} procedural hands, {s['seconds_per_hand']:.2f} s each",
        f"  analysis recovers the truth: {s['analysis_correct']:.1%} [{lo:.1%}, {hi:.1%}]",
        f"  fingered hands with a stable grasp: {s['fingered_yield']:.1%} [{ylo:.1%}, {yhi:.1%}] "
        f"of {s['fingered_hands']}",
    ]
    for lay, v in s["per_layout"].items():
        a, b = v["yield_ci"]
        lines.append(f"    {lay:<8} {v['hands']:>4} hands  yield {v['yield']:.1%} [{a:.1%}, {b:.1%}]")
    for name, why in list(s["wrong_analysis"].items())[:10]:
        lines.append(f"  wrong: {name}: {'; '.join(why)}")
    if s["errors"]:
        lines.append(f"  errors: {len(s['errors'])} (see --out)")
    return "\n".join(lines)


@dataclass(frozen=True)
class BenchHandsArgs:
    n: int = 500
    """How many procedural hands."""
    seed: int = 0
    """Hands ``seed * 1_000_000 + i``."""
    proposals: int = 6
    """Wrist proposals per hand and object."""
    objects: tuple[str, ...] = DEFAULT_OBJECTS
    """Object ids to grasp."""
    workers: int = 1
    out: Path | None = None
    """Write the summary and every hand's result as JSON here."""
    json: Annotated[bool, tyro.conf.arg(name="json")] = False
    """Print the summary as JSON instead of text."""


def bench_hands_main(argv: list[str]) -> int:
    """``machagrasp bench hands``: the analysis and synthesis over procedural hands."""
    args = tyro.cli(BenchHandsArgs, args=argv, prog="machagrasp bench hands")
    results = bench_procedural_hands(
        args.n, args.seed, args.objects, args.proposals, args.workers, progress=None if args.json else print
    )
    summary = summarise(results)
    if args.out is not None:
        atomic_write_json(args.out, {"summary": summary, "hands": jsonable([vars(r) for r in results])})
    print(json.dumps(jsonable(summary)) if args.json else format_summary(summary))
    return 0
