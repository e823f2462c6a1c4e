"""``machagrasp bench hold|synth|proposals|predict``: the project's speed figures.

Each command prints its figures and the process's peak resident memory (and its workers'), or, with
``--json``, one JSON object holding the same. Figures depend on the machine's load: on a shared machine,
compare numbers of one run with each other, and rerun before quoting one.

* ``hold``: strict hold tests per second with W worker processes on a fixed set of grasps (the closing
  oracle's results on seeded procedural objects, or the grasps of ``--data``), and the verdict agreement of
  the default settings with ``early_success=False`` and with ``timestep=0.002``: the speed-ups must leave
  the verdicts unchanged.
* ``synth``: stable grasps per CPU-hour per hand (``time.process_time`` of the shard workers) and the yield.
* ``proposals``: wrist proposals per second including the collision rejection, and the rejection rate.
* ``predict``: model latency at batch 1 with cached embeddings, throughput at batch 1024, prediction from
  a raw mesh file, and the ratio to the closing oracle's time per successful grasp on the same object;
  with ``--best N``, the selection instead: from the mesh file to the score's top-1 over N wrist proposals
  x K hypotheses (:func:`machagrasp.selection.best`), per stage.

The viewer's update latency is the app's own benchmark (``machagrasp-viewer --bench``): the library does not
depend on the app.
"""

from __future__ import annotations

import itertools
import json
import math
import tempfile
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, TypeVar

import numpy as np
import tyro

from ._io import even_subsample
from .errors import ConfigError
from .procs import map_unordered, peak_rss_mb, single_thread_worker

_T = TypeVar("_T")
_R = TypeVar("_R")

JsonFlag = Annotated[bool, tyro.conf.arg(name="json")]


def _emit(result: dict[str, Any], as_json: bool, lines: list[str]) -> None:
    """Print the figures (or the JSON object) and the peak RSS; workers report their own peak."""
    result["peak_rss_mb"] = peak_rss_mb()
    if as_json:
        print(json.dumps(result))
        return
    for line in lines:
        print(line)
    workers = result.get("peak_rss_workers_mb")
    print(
        f"peak RSS: {result['peak_rss_mb']:.1f} MB (this process)"
        + (f", {workers:.1f} MB (largest worker)" if workers else "")
    )


def _worker_init() -> None:
    """Pool initialiser: one torch thread, and the simulator imported before any task is timed."""
    single_thread_worker()
    from . import data, hand, sim  # noqa: F401


def _map(fn: Callable[[_T], _R], tasks: Iterable[_T], workers: int) -> Iterator[_R]:
    """:func:`~machagrasp.procs.map_unordered` (completion order) with the bench's worker initialiser; with
    one worker the tasks run here and this process's torch threads stay as they are."""
    return map_unordered(fn, tasks, workers, initializer=_worker_init if workers > 1 else None)


# -----------------------------------------------------------------------------------------------------
# bench hold
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class BenchHoldArgs:
    hand: str = "allegro"
    n: int = 200
    """Grasps in the fixed set."""
    workers: int = 2
    data: Path | None = None
    """Take the set from this data set (every stored attempt, stable or not) instead of synthesising it."""
    per_object: int = 10
    """Oracle grasps per procedural object when synthesising the set."""
    seed: int = 0
    json: JsonFlag = False


Grasp = tuple[str, np.ndarray, np.ndarray]
"""(object id, (4, 4) wrist pose, (D,) q)."""

_HOLD_CONFIGS: dict[str, dict[str, Any]] = {
    "default": {},
    "early_success=False": {"early_success": False},
    "timestep=0.002": {"timestep": 0.002},
}
"""The SimConfig overrides timed; the others' verdicts are compared with the default's."""


def _oracle_set(args: tuple[str, str, int, int]) -> tuple[str, list[Grasp]]:
    """One object's share of the fixed set: the closing oracle's results (successes and failures)."""
    from .data import cached_object
    from .hand import load_hand
    from .sim import HoldTester, close_hand, propose_wrist_poses

    hand_src, oid, k, seed = args
    hand = load_hand(hand_src)
    obj = cached_object(oid)
    tester = HoldTester(hand, obj)
    pts, nrm = obj.sample_surface(2048, seed=0)
    props = propose_wrist_poses(tester.scene, pts, nrm, k, np.random.default_rng([seed, k]))
    out = []
    for T, q_open in zip(props.T_object_wrist, props.q_open):
        q, T_sim, _ = close_hand(tester, T, q_open)
        out.append((oid, T_sim, q))
    return oid, out


def _hold_chunk(args: tuple[str, str, dict[str, Any], np.ndarray, np.ndarray]) -> dict[str, Any]:
    """Hold-test one object's grasps under one SimConfig (a worker task)."""
    from .data import cached_object
    from .hand import load_hand
    from .sim import HoldTester, SimConfig, StrictConfig

    hand_src, oid, cfg, T, q = args
    start = time.time()  # wall clock: comparable between the worker processes
    t0 = time.perf_counter()
    hand = load_hand(hand_src)
    tester = HoldTester(hand, cached_object(oid), SimConfig(strict=StrictConfig(**cfg)))
    t1, c1 = time.perf_counter(), time.process_time()
    res = [tester.run(T[i], q[i, : hand.dof]) for i in range(len(T))]
    t2, c2 = time.perf_counter(), time.process_time()
    return {
        "object": oid,
        "success": [r.success for r in res],
        "reasons": [r.reason for r in res],
        "steps": [r.steps for r in res],
        "compile_seconds": t1 - t0,
        "test_seconds": t2 - t1,
        "test_cpu_seconds": c2 - c1,
        "start": start,
        "end": time.time(),
        "peak_rss_mb": peak_rss_mb(),
    }


def _hold_set(args: BenchHoldArgs, hand: Any, src: str) -> tuple[list[Grasp], str]:
    """The fixed set of grasps, and where it comes from."""
    from .data import load_grasps, object_ids_for

    if args.data is not None:
        g = load_grasps(args.data, stable_only=False)
        sel = even_subsample(np.nonzero(g.hand_index == g.hand_id(hand.name))[0], args.n)
        grasps = [
            (str(g.object_ids[g.object_index[i]]), g.T_object_wrist[i], g.q[i, : hand.dof]) for i in sel
        ]
        return grasps, f"{len(grasps)} stored attempts of {hand.name} from {args.data}"
    n_obj = max(1, math.ceil(args.n / args.per_object))
    ids = object_ids_for(f"procedural:{n_obj},{args.seed}", None)
    parts = dict(_map(_oracle_set, [(src, o, args.per_object, args.seed) for o in ids], args.workers))
    grasps = [x for o in ids for x in parts[o]][: args.n]
    return grasps, f"closing-oracle grasps of {hand.name} on procedural:{n_obj},{args.seed} (seeded)"


def _hold_run(
    args: BenchHoldArgs, src: str, grasps: list[Grasp], by_obj: dict[str, list[int]], cfg: dict[str, Any]
) -> dict[str, Any]:
    """Time the set under one SimConfig. Wall time runs from the first test's start to the last one's end in
    any worker, so the workers' start-up is not counted. ``_ok`` holds the verdicts in ``by_obj`` order."""
    tasks = [
        (src, oid, cfg, np.stack([grasps[i][1] for i in idx]), np.stack([grasps[i][2] for i in idx]))
        for oid, idx in by_obj.items()
    ]
    done = {p["object"]: p for p in _map(_hold_chunk, tasks, args.workers)}
    parts = [done[oid] for oid in by_obj]
    wall = max(p["end"] for p in parts) - min(p["start"] for p in parts)
    ok = np.array([s for p in parts for s in p["success"]])
    steps = np.array([s for p in parts for s in p["steps"]])
    busy = sum(p["test_seconds"] for p in parts)
    cpu = sum(p["test_cpu_seconds"] for p in parts)
    return {
        "wall_seconds": round(wall, 3),
        "tests_per_second": round(len(ok) / wall, 2),
        "tests_per_worker_second": round(len(ok) / busy, 2) if busy else None,
        "tests_per_cpu_second": round(len(ok) / cpu, 2) if cpu else None,
        "projected_tests_per_second": round(args.workers * len(ok) / cpu, 1) if cpu else None,
        "compile_seconds": round(sum(p["compile_seconds"] for p in parts), 3),
        "successes": int(ok.sum()),
        "mean_steps": round(float(steps.mean()), 1),
        "_ok": ok,
        "_rss": max(p["peak_rss_mb"] for p in parts),
    }


def _agreement(ref: np.ndarray, other: np.ndarray) -> dict[str, int]:
    """How far two runs' verdicts on the same grasps agree."""
    return {
        "agree": int((ref == other).sum()),
        "n": len(ref),
        "pass_only_default": int((ref & ~other).sum()),
        "pass_only_other": int((~ref & other).sum()),
    }


def bench_hold(args: BenchHoldArgs) -> dict[str, Any]:
    """Hold tests per second on a fixed set under each of :data:`_HOLD_CONFIGS`, and their agreement."""
    from .hand import load_hand, resolve_hand_path

    if args.n < 1 or args.workers < 1:
        raise ConfigError("--n and --workers must be at least 1")
    hand = load_hand(args.hand)
    src = str(resolve_hand_path(args.hand))
    t0 = time.perf_counter()
    grasps, source = _hold_set(args, hand, src)
    if not grasps:
        raise ConfigError(f"no grasps of {hand.name} to test", fix="check --data / --hand")
    set_seconds = time.perf_counter() - t0
    by_obj: dict[str, list[int]] = {}
    for i, (oid, _, _) in enumerate(grasps):
        by_obj.setdefault(oid, []).append(i)
    runs = {name: _hold_run(args, src, grasps, by_obj, cfg) for name, cfg in _HOLD_CONFIGS.items()}
    worker_rss = max(run.pop("_rss") for run in runs.values())
    verdicts = {name: run.pop("_ok") for name, run in runs.items()}
    agreement = {name: _agreement(verdicts["default"], verdicts[name]) for name in list(_HOLD_CONFIGS)[1:]}
    return {
        "bench": "hold",
        "hand": hand.name,
        "protocol": "strict",
        "n": len(grasps),
        "workers": args.workers,
        "set": source,
        "set_seconds": round(set_seconds, 2),
        "runs": runs,
        "agreement": agreement,
        "target_tests_per_second": 50,
        "meets_target": runs["default"]["tests_per_second"] >= 50,
        "peak_rss_workers_mb": worker_rss,
    }


def bench_hold_main(argv: list[str]) -> int:
    args = tyro.cli(BenchHoldArgs, args=argv, prog="machagrasp bench hold")
    r = bench_hold(args)
    lines = [f"bench hold: {r['n']} grasps ({r['set']}), strict protocol, {r['workers']} workers"]
    for name, run in r["runs"].items():
        lines.append(
            f"  {name:<20} {run['tests_per_second']:7.1f} tests/s  ({run['tests_per_cpu_second']} per CPU-s, "
            f"{run['mean_steps']:.0f} steps/test, {run['successes']}/{r['n']} pass, wall {run['wall_seconds']} s "
            f"incl. {run['compile_seconds']} s of scene compilation summed over workers)"
        )
    for name, a in r["agreement"].items():
        lines.append(
            f"  verdicts default vs {name}: {a['agree']}/{a['n']} agree "
            f"(pass only default {a['pass_only_default']}, pass only {name} {a['pass_only_other']})"
        )
    lines.append(
        f"  target >= 50 tests/s with 2 workers: {'met' if r['meets_target'] else 'NOT met'} "
        f"(measured wall rate; {r['runs']['default']['projected_tests_per_second']} tests/s projected from "
        f"CPU time, i.e. on {r['workers']} otherwise idle cores)"
    )
    _emit(r, args.json, lines)
    return 0


# -----------------------------------------------------------------------------------------------------
# bench synth
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class BenchSynthArgs:
    hands: tuple[str, ...] = ("allegro", "barrett", "shadowhand")
    objects: str = "procedural:8,0"
    proposals: int = 16
    """Proposals per (hand, object)."""
    workers: int = 1
    objects_per_shard: int = 2
    preshapes: int = 4
    """The best-of-N generator's pre-shapes per proposal (the shipped train set's 4), measured beside the
    single-pre-shape oracle (N = 1) on the same objects."""
    tilt_deg: float = 20.0
    """The best-of-N generator's proposal tilt (the shipped train set's 20 deg)."""
    ray: str | None = None
    """``auto`` or a Ray cluster's ADDRESS: instead of the per-hand rates, synthesise the hands' objects (the
    single-pre-shape oracle) once on that cluster and once in a local pool with as many workers as the
    cluster has CPUs, and compare their wall-clock throughput and their stable grasps, bit for bit."""
    json: JsonFlag = False


GENERATORS: dict[str, dict[str, Any]] = {"oracle": {}, "best_of_n": {"replays": True}}
"""The generators ``bench synth`` measures: the single-pre-shape closing oracle, and best-of-N pre-shapes
on tilted proposals with a recorded perturbed replay (what the shipped data sets use)."""


def _synth_rate(args: BenchSynthArgs, spec: str, out: Path, extra: dict[str, Any]) -> dict[str, Any]:
    """Synthesise one hand's objects with one generator; its yield and stable grasps per CPU-hour."""
    from .data import SynthConfig, pending_shards, prepare, run_shards

    cfg = SynthConfig(
        hands=(spec,),
        objects=args.objects,
        proposals_per_object=args.proposals,
        objects_per_shard=args.objects_per_shard,
        **extra,
    )
    manifest = prepare(cfg, out)
    t = time.perf_counter()
    s = run_shards(out, manifest, pending_shards(out, manifest, None), workers=args.workers, progress=False)
    stable, attempts, cpu = s["stable"], s["attempts"], float(s["cpu_seconds"])
    return {
        "hand": manifest["hands"][0]["name"],
        "stable": stable,
        "attempts": attempts,
        "yield": round(stable / attempts, 4) if attempts else None,
        "cpu_seconds": round(cpu, 4),
        "wall_seconds": round(time.perf_counter() - t, 2),
        "stable_per_cpu_hour": round(stable / cpu * 3600, 1) if cpu > 0 else None,
    }


def bench_synth(args: BenchSynthArgs) -> dict[str, Any]:
    per_generator: dict[str, dict[str, dict[str, Any]]] = {}
    with tempfile.TemporaryDirectory(prefix="machagrasp-bench-synth-") as tmp:
        for gen, options in GENERATORS.items():
            extra: dict[str, Any] = dict(options)
            if gen == "best_of_n":
                extra.update(preshapes=args.preshapes, tilt_deg=args.tilt_deg)
            for spec in args.hands:
                r = _synth_rate(args, spec, Path(tmp) / gen / Path(spec).stem, extra)
                per_generator.setdefault(gen, {})[r.pop("hand")] = r
    kids = peak_rss_mb(children=True) if args.workers > 1 else None
    return {
        "peak_rss_workers_mb": kids or None,
        "bench": "synth",
        "objects": args.objects,
        "proposals_per_object": args.proposals,
        "workers": args.workers,
        "protocol": "strict",
        "preshapes": args.preshapes,
        "tilt_deg": args.tilt_deg,
        "per_generator": per_generator,
        "per_hand": per_generator["oracle"],
    }


def _timed_synthesis(cfg: Any, out: Path, workers: int, ray: str | None) -> dict[str, Any]:
    """One whole synthesis into ``out`` (the local pool, or the cluster at ``ray``): its wall seconds, stable
    grasps and their rate, and the shards each node made."""
    from .data import pending_shards, prepare, run_shards

    manifest = prepare(cfg, out)
    t = time.perf_counter()
    s = run_shards(
        out, manifest, pending_shards(out, manifest, None), workers=workers, progress=False, ray=ray
    )
    wall = time.perf_counter() - t
    return {
        "wall_seconds": round(wall, 2),
        "stable": s["stable"],
        "attempts": s["attempts"],
        "stable_per_wall_second": round(s["stable"] / wall, 3),
        "shards_per_node": {n: c["shards"] for n, c in s.get("per_node", {}).items()},
    }


def _same_shards(a: Path, b: Path) -> tuple[int, int]:
    """(shards whose every array but the timings is the same bytes in both sets, shards in ``a``)."""
    from .data import list_shards, read_shard

    same = 0
    shards = list_shards(a)
    for p in shards:
        other = b / "shards" / p.name
        if not other.is_file():
            continue
        x, y = read_shard(p), read_shard(other)
        keys = sorted(set(x) - {"seconds"})
        same += int(
            keys == sorted(set(y) - {"seconds"})
            and all(
                x[k].dtype == y[k].dtype and x[k].shape == y[k].shape and x[k].tobytes() == y[k].tobytes()
                for k in keys
            )
        )
    return same, len(shards)


def bench_synth_cluster(args: BenchSynthArgs) -> dict[str, Any]:
    """The cluster against the local pool with the same CPUs, on the same synthesis (see ``--ray``)."""
    from .cluster import connect
    from .data import SynthConfig

    assert args.ray is not None
    t = time.perf_counter()
    ray = connect(args.ray)
    connect_seconds = time.perf_counter() - t
    cpus = int(ray.cluster_resources().get("CPU", 1))
    nodes = sum(1 for n in ray.nodes() if n.get("Alive"))
    cfg = SynthConfig(
        hands=args.hands,
        objects=args.objects,
        proposals_per_object=args.proposals,
        objects_per_shard=args.objects_per_shard,
    )
    with tempfile.TemporaryDirectory(prefix="machagrasp-bench-synth-") as tmp:
        local = _timed_synthesis(cfg, Path(tmp) / "local", cpus, None)
        cluster = _timed_synthesis(cfg, Path(tmp) / "cluster", cpus, args.ray)
        same, shards = _same_shards(Path(tmp) / "local", Path(tmp) / "cluster")
    return {
        "peak_rss_workers_mb": peak_rss_mb(children=True) or None,
        "bench": "synth",
        "objects": args.objects,
        "proposals_per_object": args.proposals,
        "hands": list(args.hands),
        "cluster": {**cluster, "address": args.ray, "cpus": cpus, "nodes": nodes},
        "connect_seconds": round(connect_seconds, 2),
        "local": {**local, "workers": cpus},
        "throughput_ratio": round(cluster["stable_per_wall_second"] / local["stable_per_wall_second"], 3)
        if local["stable_per_wall_second"]
        else None,
        "identical_shards": same,
        "shards": shards,
        "bit_identical": same == shards and cluster["stable"] == local["stable"],
    }


def _cluster_lines(r: dict[str, Any]) -> list[str]:
    c, lo = r["cluster"], r["local"]
    return [
        f"bench synth --ray {c['address']}: {r['objects']} x {', '.join(r['hands'])}, "
        f"{r['proposals_per_object']} proposals per object, strict, single pre-shape",
        f"  cluster ({c['nodes']} nodes, {c['cpus']} CPUs): {c['stable']} stable in {c['wall_seconds']} s, "
        f"{c['stable_per_wall_second']} stable/s, shards per node {c['shards_per_node']} "
        f"(joining the cluster: {r['connect_seconds']} s)",
        f"  local pool ({lo['workers']} workers): {lo['stable']} stable in {lo['wall_seconds']} s, "
        f"{lo['stable_per_wall_second']} stable/s",
        f"  throughput cluster / local: {r['throughput_ratio']}x; shards identical bit for bit: "
        f"{r['identical_shards']}/{r['shards']}",
    ]


def bench_synth_main(argv: list[str]) -> int:
    args = tyro.cli(BenchSynthArgs, args=argv, prog="machagrasp bench synth")
    if args.ray is not None:
        r = bench_synth_cluster(args)
        _emit(r, args.json, _cluster_lines(r))
        return 0
    r = bench_synth(args)
    lines = [f"bench synth: {r['objects']}, {r['proposals_per_object']} proposals per object, strict"]
    for gen, hands in r["per_generator"].items():
        title = (
            "single pre-shape oracle"
            if gen == "oracle"
            else f"best of {args.preshapes}, tilt {args.tilt_deg:g} deg, replay"
        )
        lines.append(f" {title}:")
        for name, h in hands.items():
            lines.append(
                f"  {name:<14} {h['stable_per_cpu_hour'] or 0:9.0f} stable / CPU-hour   yield "
                f"{100 * (h['yield'] or 0):5.1f} % ({h['stable']}/{h['attempts']}), {h['cpu_seconds']} CPU-s"
            )
    _emit(r, args.json, lines)
    return 0


# -----------------------------------------------------------------------------------------------------
# bench proposals
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class BenchProposalsArgs:
    hand: str = "allegro"
    n: int = 2000
    """Proposals to generate (spread over the objects)."""
    objects: str = "procedural:4,0"
    seed: int = 0
    json: JsonFlag = False


def bench_proposals(args: BenchProposalsArgs) -> dict[str, Any]:
    from .data import cached_object, object_ids_for
    from .hand import load_hand
    from .sim import build_scene, propose_wrist_poses

    hand = load_hand(args.hand)
    ids = object_ids_for(args.objects, None)
    per = max(1, math.ceil(args.n / len(ids)))
    accepted = attempts = 0
    seconds = setup = 0.0
    for k, oid in enumerate(ids):
        t = time.perf_counter()
        obj = cached_object(oid)
        scene = build_scene(hand, obj)
        pts, nrm = obj.sample_surface(2048, seed=0)
        setup += time.perf_counter() - t
        t = time.perf_counter()
        props = propose_wrist_poses(scene, pts, nrm, per, np.random.default_rng([args.seed, k]))
        seconds += time.perf_counter() - t
        accepted += len(props.T_object_wrist)
        attempts += props.attempts
    return {
        "bench": "proposals",
        "hand": hand.name,
        "objects": args.objects,
        "proposals": accepted,
        "candidates": attempts,
        "seconds": round(seconds, 4),
        "setup_seconds": round(setup, 3),
        "proposals_per_second": round(accepted / seconds, 1) if seconds else None,
        "candidates_per_second": round(attempts / seconds, 1) if seconds else None,
        "rejection_rate": round(1 - accepted / attempts, 4) if attempts else None,
        "target_proposals_per_second": 1000,
    }


def bench_proposals_main(argv: list[str]) -> int:
    args = tyro.cli(BenchProposalsArgs, args=argv, prog="machagrasp bench proposals")
    r = bench_proposals(args)
    lines = [
        f"bench proposals: {r['hand']} on {r['objects']}: {r['proposals']} proposals from {r['candidates']} "
        f"candidates in {r['seconds']} s",
        f"  {r['proposals_per_second']} proposals/s (target >= 1000), {r['candidates_per_second']} candidates/s, "
        f"rejection rate {100 * (r['rejection_rate'] or 0):.1f} % (collision with the open pre-shape)",
        f"  scene compile + sampling (not counted): {r['setup_seconds']} s",
    ]
    _emit(r, args.json, lines)
    return 0


# -----------------------------------------------------------------------------------------------------
# bench predict
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class BenchPredictArgs:
    checkpoint: Path | None = None
    """Default: the bundled KAL checkpoint, else an untrained cpu-preset model."""
    hand: str = "allegro"
    mesh: Path | None = None
    """Mesh file for the raw-mesh and oracle figures (default: the demo mug)."""
    repeats: int = 200
    """Batch-1 predictions timed."""
    batch: int = 1024
    oracle_proposals: int = 16
    """Proposals on the mesh for the oracle comparison."""
    threads: int = 1
    """Torch intra-op threads (1: one core, as a robot controller would give it)."""
    seed: int = 0
    best: int = 0
    """Time the selection instead: N naive wrist proposals, the network's hypotheses at each, every candidate
    decoded and ranked, from the mesh file to the top-1 (0: the prediction figures). The checkpoint is
    ``predict --best``'s for the hand (``kal_select.safetensors`` or its own fine-tuned one, ranked by the
    score; the any-hand checkpoint, ranked by ε, on a hand no score was trained on)."""
    k: int | None = None
    """With ``--best``: hypotheses per proposal (default: all the network has)."""
    prior: int = 0
    """With ``--best``: prior pre-shapes added per proposal (the shipped selection adds 8)."""
    constants: bool = False
    """With ``--best``: add the two constant poses per proposal (the shipped selection does)."""
    best_repeats: int = 5
    """With ``--best``: selections timed (the median is reported)."""
    json: JsonFlag = False


def _median_seconds(fn: Callable[[], object], repeats: int) -> tuple[float, float, float]:
    """Median and 90th percentile wall seconds of ``repeats`` timed calls, and their median CPU seconds
    (process time, which on a shared machine counts the work rather than the waiting)."""
    ts, cs = [], []
    for _ in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        fn()
        ts.append(time.perf_counter() - t)
        cs.append(time.process_time() - c)
    return float(np.median(ts)), float(np.percentile(ts, 90)), float(np.median(cs))


def _bench_model(args: BenchPredictArgs, hand: Any) -> tuple[Any, str]:
    """The model to time (--checkpoint, the bundled KAL checkpoint, or an untrained one) and its source."""
    from .predict import MachaGrasp, default_checkpoints

    if args.checkpoint is not None:
        return MachaGrasp.from_checkpoint(args.checkpoint), f"checkpoint {args.checkpoint}"
    kal = default_checkpoints(hand)[0]
    if kal.is_file():
        return MachaGrasp.from_checkpoint(kal), f"bundled KAL checkpoint {kal}"
    return (
        MachaGrasp.untrained(name="untrained"),
        "untrained cpu-preset model (no bundled KAL checkpoint yet): speed only",
    )


def _latencies(
    args: BenchPredictArgs, model: Any, hand: Any, obj: Any, mesh: Path, T1: np.ndarray, Tb: np.ndarray
) -> dict[str, Any]:
    """Batch-1 latency and batched throughput with cached embeddings (with and without the checkpoint's
    decode-time refinement), and the time from a raw mesh file with nothing cached."""
    from .objects import load_object
    from .predict import DecodeMode, MachaGrasp

    model.predict(hand, obj, T1)
    lat, lat90, lat_cpu = _median_seconds(lambda: model.predict(hand, obj, T1), args.repeats)
    poses = itertools.cycle(Tb[:16])  # the first (up to) 16 proposals in turn, for any --batch
    lat_all, _, lat_all_cpu = _median_seconds(lambda: model.predict(hand, obj, next(poses)), args.repeats)
    model.predict(hand, obj, Tb)
    tb, _, tb_cpu = _median_seconds(lambda: model.predict(hand, obj, Tb), 3)
    net_only = MachaGrasp(model.net, model.meta, model.name)
    net_only.use_decode(DecodeMode())
    net_only.predict(hand, obj, Tb)
    lat_net, _, lat_net_cpu = _median_seconds(lambda: net_only.predict(hand, obj, T1), args.repeats)
    tb_net, _, _ = _median_seconds(lambda: net_only.predict(hand, obj, Tb), 3)

    def from_mesh() -> None:  # load + sample + encode + predict
        MachaGrasp(model.net, model.meta, model.name).predict(hand, load_object(mesh), T1)

    from_mesh()
    tm, _, _ = _median_seconds(from_mesh, 5)
    # Each verdict is taken on the figure as reported, so a figure and its verdict never disagree by rounding.
    lat90_ms = round(lat90 * 1000, 3)
    lat_net_ms = round(lat_net * 1000, 3)
    throughput = round(args.batch / tb, 1)
    from_mesh_ms = round(tm * 1000, 2)
    return {
        "latency_batch1_ms": round(lat * 1000, 3),
        "latency_batch1_p90_ms": lat90_ms,
        "latency_batch1_cpu_ms": round(lat_cpu * 1000, 3),
        "latency_batch1_over_proposals_ms": round(lat_all * 1000, 3),
        "latency_batch1_over_proposals_cpu_ms": round(lat_all_cpu * 1000, 3),
        "throughput_cpu_grasps_per_second": round(args.batch / tb_cpu, 1) if tb_cpu > 0 else None,
        "network_only_latency_batch1_cpu_ms": round(lat_net_cpu * 1000, 3),
        "target_latency_ms": 3.0,
        "target_network_only_latency_ms": 2.0,
        "decode_mode": model.decode_mode(hand).label,
        "network_only_latency_batch1_ms": lat_net_ms,
        "network_only_throughput_grasps_per_second": round(args.batch / tb_net, 1),
        "batch": args.batch,
        "throughput_grasps_per_second": throughput,
        "target_throughput": 2000,
        "from_mesh_ms": from_mesh_ms,
        "target_from_mesh_ms": 50.0,
        "meets": {
            "latency": lat90_ms <= 3.0,
            "network_only_latency": lat_net_ms <= 2.0,
            "throughput": throughput >= 2000,
            "from_mesh": from_mesh_ms <= 50.0,
        },
        "_latency_s": lat,
    }


def _against_oracle(
    model: Any, tester: Any, hand: Any, obj: Any, props: Any, proposal_s: float, latency_s: float
) -> dict[str, Any]:
    """Time per successful grasp of the closing oracle and of the model on the same proposals (the hold
    test is not timed)."""
    from .predict import MachaGrasp
    from .sim import close_hand

    t = time.perf_counter()
    closed = [close_hand(tester, T, q) for T, q in zip(props.T_object_wrist, props.q_open)]
    close_s = time.perf_counter() - t
    oracle_ok = sum(tester.run(Tc, qc).success for qc, Tc, _ in closed)
    fresh = MachaGrasp(model.net, model.meta, model.name)
    t = time.perf_counter()
    qm = fresh.predict(hand, obj, props.T_object_wrist).q
    model_s = time.perf_counter() - t
    model_ok = sum(tester.run(T, q).success for T, q in zip(props.T_object_wrist, qm))
    oracle_sps = (proposal_s + close_s) / oracle_ok if oracle_ok else None
    model_sps = (proposal_s + model_s) / model_ok if model_ok else None
    return {
        "oracle": {
            "proposals": len(props.T_object_wrist),
            "successes": int(oracle_ok),
            "seconds_per_success": round(oracle_sps, 5) if oracle_sps else None,
        },
        "model_on_proposals": {
            "successes": int(model_ok),
            "seconds_per_success": round(model_sps, 5) if model_sps else None,
        },
        "oracle_time_per_success_over_latency": round(oracle_sps / latency_s, 1) if oracle_sps else None,
        "oracle_over_model_time_per_success": round(oracle_sps / model_sps, 1)
        if oracle_sps and model_sps
        else None,
    }


SELECTION_TARGET_MS = 100.0
"""The selection's budget per object (N = 32 proposals x K = 8 hypotheses, one thread)."""


def bench_best(args: BenchPredictArgs) -> dict[str, Any]:
    """Time :func:`machagrasp.selection.best` from the mesh file to the top-1, per stage (median over
    ``best_repeats`` runs; the first, which builds the per-hand caches, is not timed)."""
    import torch

    from .hand import load_hand
    from .objects import demo_objects_dir, load_object
    from .predict import MachaGrasp, default_best_checkpoint

    torch.set_num_threads(max(1, args.threads))
    hand = load_hand(args.hand)
    ckpt = args.checkpoint or default_best_checkpoint(hand)[0]
    model = MachaGrasp.from_checkpoint(ckpt)
    mesh = args.mesh or demo_objects_dir() / "mug.obj"

    def once() -> Any:
        return model.best(
            hand,
            load_object(mesh),
            n_wrist=args.best,
            k=args.k,
            prior=args.prior,
            constants=args.constants,
            top=1,
            seed=args.seed,
        )

    once()
    runs, walls = [], []
    for _ in range(max(1, args.best_repeats)):
        t = time.perf_counter()
        runs.append(once())
        walls.append(time.perf_counter() - t)
    i = int(np.argsort(walls)[len(walls) // 2])
    r = runs[i]
    stages = {name: round(1000 * float(np.median([x.seconds[name] for x in runs])), 2) for name in r.seconds}
    total = 1000 * walls[i]
    top = r.grasps[0] if r.grasps else None
    return {
        "bench": "predict --best",
        "model": model.name,
        "checkpoint": str(ckpt),
        "hand": hand.name,
        "mesh": str(mesh),
        "torch_threads": torch.get_num_threads(),
        "proposals": r.proposals,
        "hypotheses": int(model.net.n_hypotheses if args.k is None else min(args.k, model.net.n_hypotheses)),
        "prior": args.prior,
        "constants": args.constants,
        "candidates": r.candidates,
        "per_object_ms": round(total, 1),
        "stage_ms": stages,
        "mesh_load_ms": round(total - sum(1000 * v for v in r.seconds.values()), 1),
        "candidates_per_second": round(r.candidates / walls[i], 1),
        "ranker": r.ranker,
        "top1": None if top is None else top.quality_text(),
        "target_per_object_ms": SELECTION_TARGET_MS,
        "meets": {"per_object": round(total, 1) <= SELECTION_TARGET_MS},
    }


def _bench_best_main(args: BenchPredictArgs) -> int:
    r = bench_best(args)
    st = r["stage_ms"]
    lines = [
        f"bench predict --best: {r['model']} ({r['checkpoint']}), {r['hand']}, mesh {r['mesh']}, "
        f"torch threads {r['torch_threads']}",
        f"  {r['proposals']} wrist proposals x ({r['hypotheses']} hypotheses + {r['prior']} prior pre-shapes"
        f"{' + 2 constant poses' if r['constants'] else ''}) = {r['candidates']} candidates",
        f"  mesh file to top-1: {r['per_object_ms']:.1f} ms per object (median of {args.best_repeats}; target <= "
        f"{r['target_per_object_ms']:g} ms), {r['candidates_per_second']:.0f} candidates/s",
        f"  stages: mesh load {r['mesh_load_ms']:.1f} ms, proposals {st['proposals']:.1f} ms, candidates "
        f"(network + decode + placement check) {st['candidates']:.1f} ms, contact features {st['features']:.1f} ms, "
        f"score + rank {st['score']:.1f} ms",
        f"  top-1 ({'by its success score' if r['ranker'] == 'score' else 'by ε'}): {r['top1']}",
        f"  target: {'met' if r['meets']['per_object'] else 'NOT met'}",
    ]
    _emit(r, args.json, lines)
    return 0


def bench_predict(args: BenchPredictArgs) -> dict[str, Any]:
    """Prediction latency, throughput and time from a mesh file, and the comparison with the oracle."""
    import torch

    from .hand import load_hand
    from .objects import demo_objects_dir, load_object
    from .sim import HoldTester, propose_wrist_poses

    torch.set_num_threads(max(1, args.threads))
    hand = load_hand(args.hand)
    model, model_source = _bench_model(args, hand)
    mesh = args.mesh or demo_objects_dir() / "mug.obj"
    obj = load_object(mesh)
    # wrist poses from the proposal sampler on the mesh
    tester = HoldTester(hand, obj)
    pts, nrm = obj.sample_surface(2048, seed=0)
    t = time.perf_counter()
    props = propose_wrist_poses(
        tester.scene, pts, nrm, args.oracle_proposals, np.random.default_rng(args.seed)
    )
    proposal_s = time.perf_counter() - t
    if len(props.T_object_wrist) == 0:
        raise ConfigError(f"no collision-free wrist proposal for {hand.name} on {mesh}")
    T1 = props.T_object_wrist[:1]
    Tb = props.T_object_wrist[np.arange(args.batch) % len(props.T_object_wrist)]
    latencies = _latencies(args, model, hand, obj, mesh, T1, Tb)
    latency_s = latencies.pop("_latency_s")
    return {
        "bench": "predict",
        "model": model.name,
        "model_source": model_source,
        "hand": hand.name,
        "mesh": str(mesh),
        "torch_threads": torch.get_num_threads(),
        "torch_interop_threads": torch.get_num_interop_threads(),
        **latencies,
        **_against_oracle(model, tester, hand, obj, props, proposal_s, latency_s),
    }


def bench_predict_main(argv: list[str]) -> int:
    args = tyro.cli(BenchPredictArgs, args=argv, prog="machagrasp bench predict")
    if args.best:
        return _bench_best_main(args)
    r = bench_predict(args)
    o, mo = r["oracle"], r["model_on_proposals"]
    missed = [k for k, ok in r["meets"].items() if not ok]
    lines = [
        f"bench predict: {r['model']} ({r['model_source']}), {r['hand']}, mesh {r['mesh']}",
        f"  torch threads {r['torch_threads']} (inter-op {r['torch_interop_threads']})",
        f"  cached embeddings, batch 1: {r['latency_batch1_ms']:.3f} ms median, "
        f"{r['latency_batch1_p90_ms']:.3f} ms p90 (target <= {r['target_latency_ms']:g} ms)",
        f"  batch 1 over the {min(16, r['batch'])} proposals: {r['latency_batch1_over_proposals_ms']:.3f} ms median",
        f"  batch {r['batch']}: {r['throughput_grasps_per_second']:.0f} grasps/s (target >= 2000)",
        f"  CPU time (scheduling on a shared machine excluded): batch 1 {r['latency_batch1_cpu_ms']:.3f} ms "
        f"({r['latency_batch1_over_proposals_cpu_ms']:.3f} ms over the proposals), batched "
        f"{r['throughput_cpu_grasps_per_second'] or 0:.0f} grasps/s, network alone "
        f"{r['network_only_latency_batch1_cpu_ms']:.3f} ms",
        f"  (decode mode {r['decode_mode']}; the network alone: {r['network_only_latency_batch1_ms']:.3f} ms "
        f"batch 1 (target <= {r['target_network_only_latency_ms']:g} ms), "
        f"{r['network_only_throughput_grasps_per_second']:.0f} grasps/s batched)",
        f"  from a raw mesh (load + sample + encode + predict): {r['from_mesh_ms']:.1f} ms (target <= 50 ms)",
        f"  closing oracle on the same poses: {o['successes']}/{o['proposals']} stable, "
        f"{o['seconds_per_success'] or '∞'} s per success (proposal + closing) = "
        f"{r['oracle_time_per_success_over_latency'] or '∞'} x the batch-1 latency",
        f"  model on the same poses: {mo['successes']}/{o['proposals']} stable, "
        f"{mo['seconds_per_success'] or '∞'} s per success; oracle / model time per success: "
        f"{r['oracle_over_model_time_per_success'] or '-'}",
        f"  targets: {'all met' if not missed else 'NOT met: ' + ', '.join(missed)}",
    ]
    _emit(r, args.json, lines)
    return 0


__all__ = [
    "BenchHoldArgs",
    "BenchPredictArgs",
    "BenchProposalsArgs",
    "BenchSynthArgs",
    "bench_best",
    "bench_hold",
    "bench_predict",
    "bench_proposals",
    "bench_synth",
]
