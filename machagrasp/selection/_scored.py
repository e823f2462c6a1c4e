"""Scored decodes: candidate articulations at naive wrist proposals on training objects, each through the same
decode and labelled by the strict hold test — what the learned success score trains on.

At every proposal, three generators propose candidates, and one decode (the generator checkpoint's calibrated
depth band, the curl decode, a closing budget of 1.0) turns each into the articulation that is hold-tested:

* ``network``: the checkpoint's hypotheses;
* ``prior``: pre-shapes drawn from the per-hand prior as the data engine draws them (spread and wrist joints
  over the central four fifths of their range, flex joints up to half their range in from open);
* ``constant``: the mid-range pose and the constant open pose.

The objects are the training split of a training data set (never an evaluation object). The set is sharded
and resumable like ``machagrasp synth``'s::

    DIR/manifest.json                    the options, the checkpoint's hash, the versions, the hands, objects
    DIR/shards/shard-00003.npz           per shard: every candidate of its objects and hands
"""

from __future__ import annotations

import hashlib
import time
import zlib
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .._io import jsonable
from .._versions import package_versions
from ..data import (
    Q_PAD,
    REASON_CODE,
    list_shards,
    object_split,
    read_manifest,
    read_shard,
    shard_name,
    write_manifest,
    write_shard,
)
from ..errors import DataError
from ._candidates import GENERATORS as GENERATORS
from ._candidates import decode_mode, generate_candidates

SCHEMA = "scored-decodes/1"


@dataclass(frozen=True)
class ScoredConfig:
    """What a scored-decode set is made of (stored in its manifest; a resumed run must use the same)."""

    checkpoint: Path
    """The generator network (its hypotheses are the ``network`` candidates; its calibrated depth band the
    decode's)."""
    train_data: Path = Path("static_assets/data/train")
    """The training data set whose training-split objects the candidates are made on."""
    hands: tuple[str, ...] = ("shadowhand", "allegro", "barrett")
    n_objects: int = 200
    """Training-split objects used (spread evenly over the set's)."""
    proposals_per_object: int = 8
    prior: int = 8
    """Prior pre-shapes per proposal."""
    objects_per_shard: int = 4
    seed: int = 0
    split_seed: int = 0
    """The object split of ``train_data`` (``machagrasp train --split-seed``)."""
    max_close: float = 1.0
    """The decode's closing budget (fraction of a joint's range past its start)."""
    per_joint: bool = True
    """The curl decode (each flex joint stops on the links it moves); False: a finger's joints together."""

    def to_json(self) -> dict[str, Any]:
        d: dict[str, Any] = jsonable(self)
        d["checkpoint"], d["train_data"] = str(self.checkpoint), str(self.train_data)
        return d


def training_objects(cfg: ScoredConfig) -> list[str]:
    """The training-split objects of ``cfg.train_data``, ``cfg.n_objects`` of them spread evenly."""
    ids = [
        o for o in read_manifest(cfg.train_data)["object_ids"] if object_split(o, cfg.split_seed) == "train"
    ]
    if not ids:
        raise DataError("the training data set has no training-split objects", source=cfg.train_data)
    if cfg.n_objects < len(ids):
        ids = [ids[i] for i in np.linspace(0, len(ids) - 1, cfg.n_objects).round().astype(int)]
    return ids


def file_sha1(path: Path) -> str:
    h = hashlib.sha1()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def prepare_scored(cfg: ScoredConfig, out: Path) -> dict[str, Any]:
    """Create or check the set's manifest (a resumed run must use the same options and checkpoint, and the
    current strict version must give the verdicts the set already holds: a set that records no version was
    made by strict 2, which the current strict version equals on hands without prismatic joints)."""
    from ..hand import load_hand
    from ..sim import PROTOCOL_VERSIONS, has_prismatic, strict_label_holds

    if not Path(cfg.checkpoint).is_file():
        raise DataError("no generator checkpoint", source=cfg.checkpoint, fix="pass --checkpoint FILE")
    sha = file_sha1(Path(cfg.checkpoint))
    hands = [load_hand(h) for h in cfg.hands]
    entries = [
        {"name": h.name, "spec": s, "urdf_hash": h.urdf_hash, "dof": h.dof}
        for h, s in zip(hands, cfg.hands, strict=True)
    ]
    if (out / "manifest.json").is_file():
        manifest = read_manifest(out)
        if (
            manifest.get("schema") != SCHEMA
            or manifest["config"] != cfg.to_json()
            or manifest["checkpoint_sha1"] != sha
        ):
            raise DataError(
                "the folder holds scored decodes made with other options or another checkpoint",
                source=out,
                fix="resume with the same options and checkpoint, or write to a new --out folder",
            )
        version = int(manifest.get("protocol_version", 2))
        if not strict_label_holds(version, any(has_prismatic(h) for h in hands)):
            raise DataError(
                f"the set's verdicts were made by strict/{version}, which strict/{PROTOCOL_VERSIONS['strict']} "
                "does not give on its hands",
                source=out,
                fix="write to a new --out folder: its shards would mix two strict versions' verdicts",
            )
        return manifest
    ids = training_objects(cfg)
    manifest = {
        "schema_version": 1,
        "schema": SCHEMA,
        "created": time.strftime("%Y-%m-%dT%H:%M:%S"),
        "config": cfg.to_json(),
        "checkpoint_sha1": sha,
        "versions": package_versions(),
        "protocol_version": PROTOCOL_VERSIONS["strict"],
        "hands": entries,
        "object_ids": ids,
        "n_shards": (len(ids) + cfg.objects_per_shard - 1) // cfg.objects_per_shard,
        "generators": list(GENERATORS),
    }
    out.mkdir(parents=True, exist_ok=True)
    write_manifest(out, manifest)
    return manifest


Loader = Callable[[str], Any]
"""Loads a grasp network (a :class:`~machagrasp.predict.MachaGrasp`) from a checkpoint path; a module-level
function, so that worker processes can receive it."""

_MODEL: dict[str, Any] = {}


def _generator(loader: Loader, manifest: dict[str, Any]) -> Any:
    """The set's generator, loaded once per process (from this process's copy of the checkpoint on a cluster
    worker)."""
    from ..paths import local_file

    path = manifest["config"]["checkpoint"]
    if path not in _MODEL:
        _MODEL.clear()
        _MODEL[path] = loader(str(local_file(path)))
    return _MODEL[path]


def _shard_task(args: tuple[Loader, str, dict[str, Any], int]) -> dict[str, Any]:
    loader, out, manifest, index = args
    return run_scored_shard(_generator(loader, manifest), Path(out), manifest, index)


def _arrays_task(args: tuple[Loader, dict[str, Any], int]) -> tuple[int, dict[str, np.ndarray]]:
    loader, manifest, index = args
    return index, scored_shard_arrays(_generator(loader, manifest), manifest, index)


def _shard_counts(index: int, arrays: dict[str, np.ndarray]) -> dict[str, Any]:
    return {"index": index, "candidates": len(arrays["success"]), "holds": int(arrays["success"].sum())}


def run_scored_shard(model: Any, out: Path, manifest: dict[str, Any], index: int) -> dict[str, Any]:
    """Make and hold-test one shard's candidates with the generator ``model``, and write the shard."""
    arrays = scored_shard_arrays(model, manifest, index)
    write_shard(out / "shards" / shard_name(index), arrays)
    return _shard_counts(index, arrays)


def scored_shard_arrays(model: Any, manifest: dict[str, Any], index: int) -> dict[str, np.ndarray]:
    """Make and hold-test one shard's candidates with the generator ``model``; the shard's arrays."""
    from ..data import cached_object, hand_index_dtype
    from ..geometry import matrix_to_quat_wxyz
    from ..hand import cached_hand
    from ..sim import HoldTester, hold_margin, propose_wrist_poses

    cfg = manifest["config"]
    t_wall, t_cpu = time.perf_counter(), time.process_time()
    k = cfg["objects_per_shard"]
    ids = manifest["object_ids"][index * k : (index + 1) * k]
    cols: dict[str, list[np.ndarray]] = {}
    for oi, oid in enumerate(ids):
        obj = cached_object(oid)
        pts, nrm = obj.sample_surface(2048, seed=0)
        for hi, entry in enumerate(manifest["hands"]):
            hand = cached_hand(entry["spec"])
            tester = HoldTester(hand, obj)
            rng = np.random.default_rng([cfg["seed"], index, oi, hi])
            props = propose_wrist_poses(tester.scene, pts, nrm, cfg["proposals_per_object"], rng)
            if not len(props.T_object_wrist):
                continue
            mode = decode_mode(model, hand, cfg["max_close"], cfg["per_joint"])
            c = generate_candidates(
                model, hand, obj, props.T_object_wrist, props.q_open, rng, prior=cfg["prior"], mode=mode
            )
            strict = tester.config_for("strict")
            results = [tester.run(c.T_object_wrist[i], c.q[i]) for i in range(len(c.q))]
            qpad = np.zeros((len(c.q), Q_PAD), dtype=np.float32)
            qpad[:, : hand.dof] = c.q
            row: dict[str, np.ndarray] = {
                "hand_index": np.full(len(c.q), hi, dtype=hand_index_dtype(len(manifest["hands"]))),
                "object_index": np.full(len(c.q), oi, dtype=np.int16),
                "proposal": c.proposal.astype(np.int16),
                "generator": c.generator.astype(np.int8),
                "member": c.member.astype(np.int8),
                "wrist_pos": c.T_object_wrist[:, :3, 3].astype(np.float32),
                "wrist_quat": np.stack([matrix_to_quat_wxyz(T[:3, :3]) for T in c.T_object_wrist]).astype(
                    np.float32
                ),
                "q": qpad,
                "success": np.array([r.success for r in results], dtype=bool),
                "reason": np.array([REASON_CODE[r.reason] for r in results], dtype=np.uint8),
                "margin": np.array([hold_margin(r, strict) for r in results], dtype=np.float16),
                "penetration": np.array([r.penetration for r in results], dtype=np.float16),
            }
            for key, v in row.items():
                cols.setdefault(key, []).append(v)
    arrays = {key: np.concatenate(v) for key, v in cols.items()} if cols else _empty_columns()
    arrays["object_ids"] = np.array(ids, dtype=str)
    arrays["seconds"] = np.array([time.perf_counter() - t_wall, time.process_time() - t_cpu])
    return arrays


def _empty_columns() -> dict[str, np.ndarray]:
    ints = {
        "hand_index": np.int8,
        "object_index": np.int16,
        "proposal": np.int16,
        "generator": np.int8,
        "member": np.int8,
    }
    out: dict[str, np.ndarray] = {k: np.zeros(0, dtype=t) for k, t in ints.items()}
    out.update(
        wrist_pos=np.zeros((0, 3), np.float32),
        wrist_quat=np.zeros((0, 4), np.float32),
        q=np.zeros((0, Q_PAD), np.float32),
        success=np.zeros(0, bool),
        reason=np.zeros(0, np.uint8),
        margin=np.zeros(0, np.float16),
        penetration=np.zeros(0, np.float16),
    )
    return out


def pending_scored(out: Path, manifest: dict[str, Any], shard: tuple[int, int] | None = None) -> list[int]:
    done = {p.name for p in list_shards(out)}
    todo = [i for i in range(manifest["n_shards"]) if shard_name(i) not in done]
    return todo if shard is None else [i for i in todo if i % shard[1] == shard[0]]


def synthesise_scored(
    cfg: ScoredConfig,
    out: Path,
    loader: Loader,
    *,
    workers: int = 2,
    shard: tuple[int, int] | None = None,
    progress: bool = True,
    ray: str | None = None,
) -> dict[str, Any]:
    """Make (or resume) the set in ``out``: the pending shards in ``workers`` processes (each loads the
    generator with ``loader``), or on the Ray cluster at ``ray`` (which sends the shards back for this process
    to write), with a progress bar; returns :func:`scored_summary`."""
    from tqdm import tqdm

    manifest = prepare_scored(cfg, out)
    todo = pending_scored(out, manifest, shard)
    bar = tqdm(total=len(todo), desc="scored decodes", unit="shard", dynamic_ncols=True, disable=not progress)
    n = holds = 0
    try:
        for res in _iter_shards(loader, out, manifest, todo, workers, ray):
            n, holds = n + res["candidates"], holds + res["holds"]
            bar.set_postfix(candidates=n, hold=f"{holds / max(n, 1):.0%}")
            bar.update(1)
    finally:
        bar.close()
    return scored_summary(out)


def cluster_files(checkpoint: str | None, hands: Iterable[str], object_ids: Iterable[str]) -> Any:
    """What a Ray cluster's workers need of a selection job: the checkpoint's, the hands' and the objects'
    files (a :class:`~machagrasp.paths.PackedFiles`), so that no task reads a path of this machine."""
    from ..hand import pack_hands
    from ..objects import pack_objects
    from ..paths import PackedFiles

    own = PackedFiles.of({checkpoint: Path(checkpoint)}) if checkpoint else PackedFiles()
    return own.merged(pack_hands(dict.fromkeys(hands)), pack_objects(dict.fromkeys(object_ids)))


def _iter_shards(
    loader: Loader, out: Path, manifest: dict[str, Any], todo: list[int], workers: int, ray: str | None
) -> Iterator[dict[str, Any]]:
    """Each pending shard's counts as it is written: by the workers here, by this process on a cluster."""
    from ..procs import map_unordered, single_thread_worker

    if ray is None:
        tasks = [(loader, str(out), manifest, i) for i in todo]
        yield from map_unordered(_shard_task, tasks, workers, initializer=single_thread_worker)
        return
    files = cluster_files(
        manifest["config"]["checkpoint"], (h["spec"] for h in manifest["hands"]), manifest["object_ids"]
    )
    tasks_ = [(loader, manifest, i) for i in todo]
    for index, arrays in map_unordered(
        _arrays_task, tasks_, workers, initializer=single_thread_worker, ray=ray, files=files
    ):
        write_shard(out / "shards" / shard_name(index), arrays)
        yield _shard_counts(index, arrays)


def load_scored(dirs: Sequence[Path] | Path) -> dict[str, Any]:
    """Every candidate of one or more scored-decode sets: the columns concatenated, ``object_id`` (C,) per
    candidate, ``hands`` (the manifests' entries; ``hand_index`` into it, merged by URDF hash)."""
    dirs = [Path(dirs)] if isinstance(dirs, str | Path) else [Path(d) for d in dirs]
    hands: list[dict[str, Any]] = []
    by_hash: dict[str, int] = {}
    cols: dict[str, list[np.ndarray]] = {}
    for d in dirs:
        manifest = read_manifest(d)
        if manifest.get("schema") != SCHEMA:
            raise DataError(
                "not a scored-decode set", source=d, fix="make one with `machagrasp synth-scored`"
            )
        remap = []
        for h in manifest["hands"]:
            if h["urdf_hash"] not in by_hash:
                by_hash[h["urdf_hash"]] = len(hands)
                hands.append(h)
            remap.append(by_hash[h["urdf_hash"]])
        for path in list_shards(d):
            s = read_shard(path)
            ids = s.pop("object_ids")
            s.pop("seconds")
            s["hand_index"] = np.asarray(remap, dtype=np.int64)[s["hand_index"]]
            s["object_id"] = ids[s["object_index"]] if len(ids) else np.zeros(0, dtype=str)
            s["shard"] = np.full(len(s["success"]), zlib.crc32(f"{d}/{path.name}".encode()), dtype=np.int64)
            for k, v in s.items():
                cols.setdefault(k, []).append(v)
    out: dict[str, Any] = {k: np.concatenate(v) for k, v in cols.items()} if cols else {}
    out["hands"] = hands
    return out


def scored_summary(out: Path) -> dict[str, Any]:
    """Candidates and hold rates per hand and generator, from the shards on disk."""
    manifest = read_manifest(out)
    s = load_scored(out)
    summary: dict[str, Any] = {"shards_done": len(list_shards(out)), "shards_total": manifest["n_shards"]}
    if "success" not in s:
        return {**summary, "candidates": 0}
    summary["candidates"] = len(s["success"])
    per: dict[str, Any] = {}
    for hi, h in enumerate(s["hands"]):
        for gi, g in enumerate(GENERATORS):
            sel = (s["hand_index"] == hi) & (s["generator"] == gi)
            if sel.any():
                per.setdefault(h["name"], {})[g] = {
                    "candidates": int(sel.sum()),
                    "hold": round(float(s["success"][sel].mean()), 4),
                }
    summary["per_hand"] = per
    return summary
