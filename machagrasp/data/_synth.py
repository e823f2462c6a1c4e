"""The data engine: objects x hands x wrist proposals -> closing oracle -> hold test -> shards.

Work is split into shards of a few objects (all hands each). Shards are independent: worker processes (or
machines, with ``shard=(I, N)``) take them in any order, write them atomically, and a resumed run skips
the finished ones, so an interrupted synthesis loses at most the shards in flight.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import tyro

from .._io import jsonable
from .._versions import package_versions
from ..errors import DataError
from ..paths import PackedFiles
from ..procs import map_on_nodes, single_thread_worker
from ..sim import PROTOCOL_VERSIONS
from ._objects import cached_object, object_ids_for
from ._schema import (
    CHOICE_KEYS,
    GRASP_KEYS,
    Q_PAD,
    REASON_CODE,
    SCHEMA_VERSION,
    list_shards,
    read_manifest,
    read_shard,
    shard_name,
    strict_label_version,
    write_manifest,
    write_shard,
)


@dataclass(frozen=True)
class SynthConfig:
    """What a data set is made of: its manifest stores these options, and a resumed synthesis must use the
    same ones. ``machagrasp synth`` parses them (with :class:`~machagrasp.data.SynthRun`'s)."""

    hands: tuple[str, ...] = ("allegro", "barrett", "shadowhand")
    """Bundled hand names or URDF paths."""
    objects: str = "procedural:100,0"
    """``procedural:N[,SEED]`` or a folder of meshes."""
    families: tuple[str, ...] | None = None
    """Procedural families to draw from (default: all)."""
    proposals_per_object: int = 16
    """Wrist proposals tried per (hand, object)."""
    max_stable_per_object: int | None = None
    """Stop proposing for a (hand, object) once this many stable grasps are found."""
    objects_per_shard: int = 4
    n_points: Annotated[int, tyro.conf.arg(name="points")] = 1024
    """Points of each object's stored point cloud."""
    protocol: Literal["strict"] = "strict"
    """The label: always our strict test (the anchors' checks are for comparisons, never labels)."""
    robust: bool = False
    """Keep only grasps that also survive one perturbed replay (1 mm / 1 deg wrist, 0.01 rad joints)."""
    seed: int = 0
    scale: float = 1.0
    """Scale applied to mesh files (e.g. 0.001 for millimetres)."""
    preshapes: int = 1
    """Pre-shapes closed and hold-tested per wrist proposal; the widest-margin stable one is kept
    (:func:`~machagrasp.data.best_of_preshapes`). 1: the proposal's own pre-shape only (spread joints at
    mid-range)."""
    spread_share: float = 0.8
    """Drawn pre-shapes: spread and wrist joints uniform over this central share of their range."""
    flex_open: float = 0.5
    """Drawn pre-shapes: each flex joint starts up to this share of its range in from its opening limit."""
    tilt_deg: float = 0.0
    """Wrist proposals lean up to this far off the surface normal."""
    replays: bool = False
    """Record one perturbed replay of every stable grasp (the ``robust`` column) without filtering on it
    (``robust`` filters)."""
    anchor_checks: tuple[Literal["paper", "dro"], ...] = ()
    """Hold-test protocols the kept candidate should also pass: the plain winner if it does, else the
    widest-margin other strict-stable candidate that does (the label is still strict; the ``anchors`` column
    records whether it does; :func:`~machagrasp.data.best_with_anchor_checks`). Empty: the plain rule."""
    anchor_extra: int = 16
    """With ``anchor_checks``: pre-shapes drawn (from a generator of their own) for a stable proposal none of
    whose ``preshapes`` passes them."""

    def to_json(self) -> dict[str, Any]:
        """The options as the manifest stores them (no families, also an empty tuple, is ``None``)."""
        d: dict[str, Any] = jsonable(self)
        d["families"] = d["families"] or None
        return d

    @classmethod
    def from_manifest(cls, manifest: dict[str, Any]) -> SynthConfig:
        """The options a data set was made with; those added since its manifest was written take their
        defaults, which keep the behaviour that made it."""
        stored = manifest["config"]
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(stored) - known)
        if unknown:
            raise DataError(
                f"the manifest's options {unknown} are not known to this machagrasp",
                fix="use the machagrasp version that made the data set",
            )
        values: dict[str, Any] = {k: tuple(v) if isinstance(v, list) else v for k, v in stored.items()}
        return cls(**values)


def _hand_entry(spec: str) -> dict[str, Any]:
    from ..hand import load_hand, resolve_hand_path

    hand = load_hand(spec)
    path = resolve_hand_path(spec)
    return {
        "name": hand.name,
        "spec": spec,
        "source": str(path),
        "urdf_hash": hand.urdf_hash,
        "dof": hand.dof,
        "joint_names": list(hand.dof_names),
    }


def prepare(cfg: SynthConfig, out: Path) -> dict[str, Any]:
    """Create or check the data set's manifest; returns it. A resumed run must use the same options, and the
    current strict version must give the labels the set already holds (:func:`strict_label_version`)."""
    unknown = [p for p in cfg.anchor_checks if p not in PROTOCOL_VERSIONS or p == cfg.protocol]
    if unknown:
        raise DataError(
            f"anchor checks {unknown} are not other hold-test protocols than the label's ({cfg.protocol})",
            fix=f"choose from {', '.join(p for p in PROTOCOL_VERSIONS if p != cfg.protocol)}",
        )
    out.mkdir(parents=True, exist_ok=True)
    hands = [_hand_entry(h) for h in cfg.hands]
    object_ids = object_ids_for(cfg.objects, cfg.families, cfg.scale)
    n_shards = (len(object_ids) + cfg.objects_per_shard - 1) // cfg.objects_per_shard
    if (out / "manifest.json").is_file():
        manifest = read_manifest(out)
        if SynthConfig.from_manifest(manifest).to_json() != cfg.to_json() or [
            h["urdf_hash"] for h in manifest["hands"]
        ] != [h["urdf_hash"] for h in hands]:
            raise DataError(
                "the folder holds a synthesis with other options or hands",
                source=out,
                fix="resume with the same options, or write to a new --out folder",
            )
        strict_label_version(
            manifest, out, fix="write to a new --out folder: its shards would mix two strict versions' labels"
        )
        return manifest
    manifest = {
        "schema_version": SCHEMA_VERSION,
        "created": time.strftime("%Y-%m-%dT%H:%M:%S"),
        "config": cfg.to_json(),
        "versions": package_versions(),
        "protocol_version": PROTOCOL_VERSIONS[cfg.protocol],
        **(
            {"anchor_check_versions": {p: PROTOCOL_VERSIONS[p] for p in cfg.anchor_checks}}
            if cfg.anchor_checks
            else {}
        ),
        "hands": hands,
        "object_ids": object_ids,
        "n_shards": n_shards,
        "counts": {},
    }
    write_manifest(out, manifest)
    return manifest


def shard_objects(manifest: dict[str, Any], index: int) -> list[str]:
    k = manifest["config"]["objects_per_shard"]
    return manifest["object_ids"][index * k : (index + 1) * k]


# ---------------------------------------------------------------------------------------------------
# One shard (runs in a worker process)
# ---------------------------------------------------------------------------------------------------
def perturb(
    T: np.ndarray,
    q: np.ndarray,
    rng: np.random.Generator,
    trans: float = 0.001,
    rot_deg: float = 1.0,
    joint: float = 0.01,
) -> tuple[np.ndarray, np.ndarray]:
    """The robustness perturbation (``robust`` synthesis, ``holdtest --perturb``): Gaussian noise of 1 mm on
    the wrist position, 1 deg about a random axis on its orientation, and 0.01 rad per joint."""
    from ..geometry import axis_angle_to_matrix

    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    Tp = T.copy()
    Tp[:3, :3] = axis_angle_to_matrix(axis, np.radians(rot_deg) * rng.normal()) @ T[:3, :3]
    Tp[:3, 3] = T[:3, 3] + rng.normal(scale=trans, size=3)
    return Tp, q + rng.normal(scale=joint, size=q.shape)


def _load_hands(manifest: dict[str, Any]) -> list[Any]:
    """The manifest's hands, refusing any whose URDF changed since the synthesis started."""
    from ..hand import load_hand

    hands = [load_hand(h["source"]) for h in manifest["hands"]]
    for h, entry in zip(hands, manifest["hands"]):
        if h.urdf_hash != entry["urdf_hash"]:
            raise DataError(
                f"hand {entry['name']} changed since the synthesis started",
                source=entry["source"],
                fix="finish with the original URDF or start a new data set",
            )
    return hands


def _add_row(
    rows: dict[str, list],
    g: Any,
    robust: int,
    hand_index: int,
    object_index: int,
    margin: float = float("nan"),
    tried: int = 1,
    filter_robust: bool = True,
    anchors: int = -1,
) -> bool:
    """Append one attempt to the shard's columns; returns whether it is stored as stable (with
    ``filter_robust``, a failed perturbed replay makes it unstable)."""
    from ..geometry import matrix_to_quat_wxyz

    qpad = np.zeros(Q_PAD, dtype=np.float32)
    qpad[: len(g.q)] = g.q
    ok = bool(g.hold.success and (robust != 0 or not filter_robust))
    rows["hand_index"].append(hand_index)
    rows["object_index"].append(object_index)
    rows["wrist_pos"].append(g.T_object_wrist[:3, 3])
    rows["wrist_quat"].append(matrix_to_quat_wxyz(g.T_object_wrist[:3, :3]))
    rows["q"].append(qpad)
    rows["success"].append(ok)
    rows["reason"].append(REASON_CODE[g.hold.reason])  # "ok" + robust 0: failed replay
    rows["translation"].append(g.hold.translation)
    rows["rotation"].append(g.hold.rotation_deg)
    rows["penetration"].append(g.hold.penetration)
    rows["robust"].append(robust)
    rows["margin"].append(margin)
    rows["tried"].append(tried)
    rows["anchors"].append(anchors)
    return ok


def _synthesise_pair(
    tester: Any,
    pts: np.ndarray,
    nrm: np.ndarray,
    rng: np.random.Generator,
    cfg: SynthConfig,
    rows: dict[str, list],
    where: tuple[int, int],
    seed_key: Sequence[int],
) -> None:
    """Propose, close and hold-test up to ``proposals_per_object`` grasps of one (hand, object), in batches
    of 8, stopping early at ``max_stable_per_object``; each attempt goes into ``rows`` with
    ``where = (hand index, object index)``. With ``preshapes > 1`` each proposal keeps the widest-margin
    stable grasp of that many pre-shapes; with ``anchor_checks``, one that also passes them (extra pre-shapes
    from a generator seeded by ``seed_key`` and the proposal's number)."""
    from ..sim import ProposalConfig, propose_wrist_poses
    from ._choice import best_of_preshapes, best_with_anchor_checks, candidate_preshapes

    hand, limit = tester.hand, cfg.max_stable_per_object
    draw = (cfg.spread_share, cfg.flex_open)
    proposal_cfg = ProposalConfig(tilt_deg=cfg.tilt_deg)
    stable = tried = 0
    while tried < cfg.proposals_per_object:
        batch = min(8, cfg.proposals_per_object - tried)
        props = propose_wrist_poses(tester.scene, pts, nrm, batch, rng, proposal_cfg)
        if len(props.T_object_wrist) == 0:
            return
        for T, q_open in zip(props.T_object_wrist, props.q_open, strict=True):
            tried += 1
            shapes = candidate_preshapes(hand, q_open, cfg.preshapes, rng, *draw)
            if cfg.anchor_checks:
                side = np.random.default_rng([*seed_key, tried, 1])  # leaves rng's stream as it was

                def extra(q_open=q_open, side=side) -> np.ndarray:
                    return candidate_preshapes(hand, q_open, cfg.anchor_extra + 1, side, *draw)[1:]

                more = extra if cfg.anchor_extra else None
                found = best_with_anchor_checks(tester, T, shapes, cfg.anchor_checks, more)
            else:
                found = best_of_preshapes(tester, T, shapes)
            g = found.grasp
            robust = -1
            if g.hold.success and (cfg.robust or cfg.replays):
                Tp, qp = perturb(g.T_object_wrist, g.q, rng)
                robust = int(tester.run(Tp, np.clip(qp, hand.lower, hand.upper)).success)
            stable += int(
                _add_row(rows, g, robust, *where, found.margin, found.tried, cfg.robust, found.anchors)
            )
            if limit and stable >= limit:
                return


def hand_index_dtype(n_hands: int) -> type[np.signedinteger]:
    """The dtype of a shard's ``hand_index`` in a set of ``n_hands`` hands: int8, or int16 past 128 hands (so
    a set of fewer hands stores the same bytes as ever)."""
    return np.int8 if n_hands <= np.iinfo(np.int8).max + 1 else np.int16


def _shard_arrays(
    rows: dict[str, list],
    ids: list[str],
    points: list[np.ndarray],
    n_points: int,
    seconds: list[float],
    n_hands: int,
) -> dict[str, np.ndarray]:
    """The shard's columns as the arrays :func:`write_shard` stores, for a set of ``n_hands`` hands."""
    G = len(rows["success"])
    return {
        "object_ids": np.array(ids, dtype=str),
        "object_scales": np.array([resolve_scale(o) for o in ids], dtype=np.float32),
        "points": np.stack(points) if points else np.zeros((0, n_points, 3), np.float16),
        "hand_index": np.array(rows["hand_index"], dtype=hand_index_dtype(n_hands)),
        "object_index": np.array(rows["object_index"], dtype=np.int16),
        "wrist_pos": np.array(rows["wrist_pos"], dtype=np.float32).reshape(G, 3),
        "wrist_quat": np.array(rows["wrist_quat"], dtype=np.float32).reshape(G, 4),
        "q": np.array(rows["q"], dtype=np.float32).reshape(G, Q_PAD),
        "success": np.array(rows["success"], dtype=bool),
        "reason": np.array(rows["reason"], dtype=np.uint8),
        "translation": np.array(rows["translation"], dtype=np.float16).reshape(G, -1),
        "rotation": np.array(rows["rotation"], dtype=np.float16).reshape(G, -1),
        "penetration": np.array(rows["penetration"], dtype=np.float16),
        "robust": np.array(rows["robust"], dtype=np.int8),
        "margin": np.array(rows["margin"], dtype=np.float16),
        "tried": np.array(rows["tried"], dtype=np.int8),
        "anchors": np.array(rows["anchors"], dtype=np.int8),
        "seconds": np.array(seconds),
    }


def synthesise_shard(manifest: dict[str, Any], index: int) -> dict[str, np.ndarray]:
    """Synthesise one shard; returns the arrays :func:`write_shard` stores (nothing is written)."""
    from ..sim import HoldTester, SimConfig

    cfg = SynthConfig.from_manifest(manifest)
    t_wall, t_cpu = time.perf_counter(), time.process_time()
    ids = shard_objects(manifest, index)
    hands = _load_hands(manifest)
    sim_cfg = SimConfig(protocol=cfg.protocol)
    rows: dict[str, list] = {k: [] for k in (*GRASP_KEYS, *CHOICE_KEYS)}
    points = []
    for oi, oid in enumerate(ids):
        obj = cached_object(oid)
        pts, nrm = obj.sample_surface(max(cfg.n_points, 2048), seed=0)
        points.append(pts[: cfg.n_points].astype(np.float16))
        for hi, hand in enumerate(hands):
            key = [cfg.seed, index, oi, hi]
            tester = HoldTester(hand, obj, sim_cfg)
            _synthesise_pair(tester, pts, nrm, np.random.default_rng(key), cfg, rows, (hi, oi), key)
    seconds = [time.perf_counter() - t_wall, time.process_time() - t_cpu]
    return _shard_arrays(rows, ids, points, cfg.n_points, seconds, len(hands))


def shard_counts(arrays: dict[str, np.ndarray], index: int, n_hands: int) -> dict[str, Any]:
    """A written shard's counts, as :func:`iter_synthesis` yields them."""
    return {
        "index": index,
        "attempts": len(arrays["success"]),
        "stable": int(arrays["success"].sum()),
        "per_hand": [int(arrays["success"][arrays["hand_index"] == h].sum()) for h in range(n_hands)],
        "cpu_seconds": float(arrays["seconds"][1]),
    }


def run_shard(out: Path, manifest: dict[str, Any], index: int) -> dict[str, Any]:
    """Synthesise one shard and write it; returns its counts."""
    arrays = synthesise_shard(manifest, index)
    write_shard(out / "shards" / shard_name(index), arrays)
    return shard_counts(arrays, index, len(manifest["hands"]))


def resolve_scale(object_id: str) -> float:
    if "@" in object_id and object_id.startswith("mesh:"):
        try:
            return float(object_id.rsplit("@", 1)[1])
        except ValueError:
            return 1.0
    return 1.0


# ---------------------------------------------------------------------------------------------------
# Driver
# ---------------------------------------------------------------------------------------------------
def pending_shards(out: Path, manifest: dict[str, Any], shard: tuple[int, int] | None) -> list[int]:
    done = {p.name for p in list_shards(out)}
    todo = [i for i in range(manifest["n_shards"]) if shard_name(i) not in done]
    if shard is not None:
        i, n = shard
        todo = [k for k in todo if k % n == i]
    return todo


def _run(args: tuple[str, dict[str, Any], int]) -> dict[str, Any]:
    out, manifest, index = args
    return run_shard(Path(out), manifest, index)


def _synthesise(args: tuple[dict[str, Any], int]) -> tuple[int, dict[str, np.ndarray]]:
    manifest, index = args
    return index, synthesise_shard(manifest, index)


def pack_synthesis(manifest: dict[str, Any]) -> PackedFiles:
    """The files a cluster worker needs for the data set's shards: its hands' URDFs and meshes, and the mesh
    files of its objects (the manifest names both by paths on this machine)."""
    from ..hand import pack_hands
    from ..objects import pack_objects

    return pack_hands(h["source"] for h in manifest["hands"]).merged(pack_objects(manifest["object_ids"]))


def iter_synthesis(
    out: Path, manifest: dict[str, Any], todo: Sequence[int], workers: int, *, ray: str | None = None
) -> Iterator[dict[str, Any]]:
    """Run the pending shards (here, in ``workers`` spawned processes, or on the Ray cluster at ``ray``),
    yielding each one's counts, with the ``node`` that made it, as it finishes. Run here, this process's
    torch threads stay as they are. On a cluster the workers send the shards back and this process writes
    them, atomically, where a local run would: the same shards, array for array (all but their timings).
    Each shard's node goes into the manifest, on a cluster before the shard is written, so that a driver
    killed in between leaves no shard on disk without its node."""
    if ray is None:
        for node, res in map_on_nodes(
            _run,
            [(str(out), manifest, i) for i in todo],
            workers,
            initializer=single_thread_worker if workers > 1 else None,
            maxtasksperchild=50,
        ):
            _record_nodes(out, {shard_name(res["index"]): node})
            yield {**res, "node": node}
        return
    for node, (index, arrays) in map_on_nodes(
        _synthesise,
        [(manifest, i) for i in todo],
        workers,
        initializer=single_thread_worker,
        maxtasksperchild=50,
        ray=ray,
        files=pack_synthesis(manifest),
    ):
        _record_nodes(out, {shard_name(index): node})  # first: a shard on disk always has its node
        write_shard(out / "shards" / shard_name(index), arrays)
        yield {**shard_counts(arrays, index, len(manifest["hands"])), "node": node}


def _record_nodes(out: Path, nodes: dict[str, str]) -> None:
    """Add ``{shard name: node}`` to the manifest's record of which node made each shard (a rerun shard's
    node replaces the one before; :func:`summarise` reads the records of the shards on disk only)."""
    stored = read_manifest(out, check_versions=False)
    stored.setdefault("nodes", {}).update(nodes)
    stored["nodes"] = dict(sorted(stored["nodes"].items()))
    write_manifest(out, stored)


def run_shards(
    out: Path,
    manifest: dict[str, Any],
    todo: Sequence[int],
    *,
    workers: int,
    progress: bool = True,
    desc: str = "synth",
    on_shard: Callable[[int, int], None] | None = None,
    ray: str | None = None,
) -> dict[str, Any]:
    """Run the pending shards ``todo`` of the data set in ``out`` (``workers`` processes, or the Ray cluster
    at ``ray``), with a progress bar (shards, stable grasps, yield, rate and ETA) and ``on_shard(shards done,
    shards in all)`` before the first and after each one. The manifest records the node that made each shard
    (:func:`iter_synthesis`); its counts are brought up to date at the end, also when interrupted; returns them
    (:func:`summarise`)."""
    from tqdm import tqdm

    total = manifest["n_shards"]
    done = total - len(pending_shards(out, manifest, None))
    stable = attempts = 0
    t0 = time.perf_counter()
    bar = tqdm(total=len(todo), desc=desc, unit="shard", dynamic_ncols=True, disable=not progress)
    if on_shard is not None:
        on_shard(done, total)
    try:
        for res in iter_synthesis(out, manifest, todo, workers, ray=ray):
            stable, attempts, done = stable + res["stable"], attempts + res["attempts"], done + 1
            rate = stable / max(time.perf_counter() - t0, 1e-9)
            bar.set_postfix(stable=stable, yield_=f"{stable / max(attempts, 1):.0%}", per_s=f"{rate:.1f}")
            bar.update(1)
            if on_shard is not None:
                on_shard(done, total)
    finally:
        bar.close()
        summary = summarise(out)
        stored = read_manifest(out)
        stored["counts"] = summary
        write_manifest(out, stored)
    return summary


def summarise(out: Path) -> dict[str, Any]:
    """Counts per hand (attempts, stable grasps, objects with at least one stable grasp) and per object family,
    from the shards on disk."""
    manifest = read_manifest(out)
    names = [h["name"] for h in manifest["hands"]]
    per_hand: dict[str, dict[str, Any]] = {
        n: {"attempts": 0, "stable": 0, "objects_with_stable": 0} for n in names
    }
    per_family: dict[str, dict[str, dict[str, int]]] = {}
    reasons: dict[str, int] = {}
    cpu = wall = 0.0
    shards = list_shards(out)
    n_objects = 0
    from ._schema import REASONS

    nodes: dict[str, str] = manifest.get("nodes", {})
    per_node: dict[str, dict[str, Any]] = {}
    for path in shards:
        s = read_shard(path)
        if path.name in nodes:
            _count_node(per_node.setdefault(nodes[path.name], {}), s)
        n_objects += len(s["object_ids"])
        cpu += float(s["seconds"][1])
        wall += float(s["seconds"][0])
        fam = np.array([_family(o) for o in s["object_ids"]])
        for h, n in enumerate(names):
            sel = s["hand_index"] == h
            per_hand[n]["attempts"] += int(sel.sum())
            per_hand[n]["stable"] += int(s["success"][sel].sum())
            per_hand[n]["objects_with_stable"] += len(np.unique(s["object_index"][sel & s["success"]]))
            if "anchors" in s and (s["anchors"][sel] >= 0).any():  # kept grasps under the anchor checks
                kept = sel & s["success"] & (s["anchors"] >= 0)
                entry = per_hand[n].setdefault("anchor_checks", {"checked": 0, "passed": 0})
                entry["checked"] += int(kept.sum())
                entry["passed"] += int((s["anchors"][kept] == 1).sum())
            for f in np.unique(fam):
                fsel = sel & (fam[s["object_index"]] == f)
                entry = per_family.setdefault(n, {}).setdefault(str(f), {"attempts": 0, "stable": 0})
                entry["attempts"] += int(fsel.sum())
                entry["stable"] += int(s["success"][fsel].sum())
        for code, count in zip(*np.unique(s["reason"], return_counts=True)):
            reasons[REASONS[code]] = reasons.get(REASONS[code], 0) + int(count)
        if (s["robust"] >= 0).any():
            reasons["robust_replay_failed"] = reasons.get("robust_replay_failed", 0) + int(
                (s["robust"] == 0).sum()
            )
    total = sum(v["stable"] for v in per_hand.values())
    return {
        "shards_done": len(shards),
        "shards_total": manifest["n_shards"],
        "objects": n_objects,
        "stable": total,
        "attempts": sum(v["attempts"] for v in per_hand.values()),
        "per_hand": per_hand,
        "per_family": per_family,
        "reasons": reasons,
        "cpu_seconds": round(cpu, 3),
        "worker_wall_seconds": round(wall, 1),
        "stable_per_cpu_hour": round(total / cpu * 3600, 1) if cpu > 0 else None,
        **({"per_node": per_node} if per_node else {}),
    }


def _count_node(entry: dict[str, Any], shard: dict[str, np.ndarray]) -> None:
    """Add one shard to its node's counts: shards, stable grasps, worker wall seconds, and the stable grasps
    per worker-hour they make."""
    entry["shards"] = entry.get("shards", 0) + 1
    entry["stable"] = entry.get("stable", 0) + int(shard["success"].sum())
    entry["worker_wall_seconds"] = round(
        entry.get("worker_wall_seconds", 0.0) + float(shard["seconds"][0]), 1
    )
    wall = entry["worker_wall_seconds"]
    entry["stable_per_worker_hour"] = round(entry["stable"] / wall * 3600, 1) if wall > 0 else None


def _family(object_id: str) -> str:
    parts = object_id.split(":")
    return parts[1] if parts[0] == "procedural" and len(parts) == 3 else "mesh"
