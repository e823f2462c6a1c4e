"""``machagrasp evaluate``: success rates and timings of MachaGrasp checkpoints beside the baselines.

Metrics (DESIGN.md, "Metrics"), per hand and per protocol:

* **reproduction**: the wrist poses of the stored stable grasps in the test data (held-out objects); each
  method's articulation at each pose; the share that passes the hold test;
* **proposal**: wrist poses from :func:`machagrasp.sim.propose_wrist_poses` on the test objects (seeded, the
  same poses for every method); the share that passes.

Methods, measured side by side in one run:

* every checkpoint given (named by its ``MachaGrasp.name``, e.g. ``KAL``, ``MSE``);
* ``oracle``: the GraspIt!-style closing oracle (:func:`machagrasp.sim.close_hand`) from the proposal's open
  pre-shape, or, for reproduction, from the open pre-shape at the stored pose with the spread joints at the
  stored q. Like the synthesis, it is hold-tested at the wrist pose *as simulated* at the end of closing;
* ``pca_mean``: the mean of the hand's training articulations, whatever the object and pose;
* ``nn``: the articulation of the training grasp of that hand whose (wrist translation, rot6d, object
  descriptor) is nearest (:class:`HandBaselines`);
* ``stored`` (reproduction only): the stored ground-truth q itself, a sanity row that is 1.0 by
  construction (shards hold grasps exactly as they were hold-tested).

**Time per successful grasp** = (proposal time + the method's own time: prediction, retrieval or the
oracle's closing simulation) / successes. The hold test is not part of a method's time; its time is
reported separately, and so is the scene compilation every method shares.

Work is split into one unit per (hand, object): one :class:`~machagrasp.sim.HoldTester`, one batched
prediction per model and metric. Units run in ``--workers`` processes.
"""

from __future__ import annotations

import json
import math
import os
import time
import zlib
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import tyro

from ._versions import package_versions
from .errors import ConfigError, DataError, MachaGraspError

ORACLE, PCA_MEAN, NN, STORED = "oracle", "pca_mean", "nn", "stored"
BASELINES = (ORACLE, PCA_MEAN, NN, STORED)
LABELS = {ORACLE: "Oracle (closing)", PCA_MEAN: "PCA mean", NN: "NN retrieval", STORED: "Stored GT"}
METRICS = ("reproduction", "proposal")


# -----------------------------------------------------------------------------------------------------
# Options
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class EvaluateArgs:
    """``machagrasp evaluate``: reproduction and proposal success, joint errors and time per success."""

    checkpoint: Path
    """The model to evaluate (``.safetensors`` from ``machagrasp train``)."""
    data: tuple[Path, ...]
    """Test data set folders (stored stable grasps on held-out objects)."""
    json_out: Annotated[Path, tyro.conf.arg(name="json")]
    """Where to write the results (JSON)."""
    report: Path
    """Where to write the Markdown report."""
    compare: tuple[Path, ...] = ()
    """Further checkpoints measured side by side (e.g. the MSE ablation)."""
    hands: tuple[str, ...] = ("allegro", "barrett", "shadowhand")
    """Bundled hand names, URDF paths, ``shared:NAME`` for a real hand in ../shared/assets/hands, or
    ``shared`` for all of them (skipped with a note where absent)."""
    objects: str | None = None
    """Objects for the proposal metric: a folder of meshes or ``procedural:N[,SEED]`` (default: the test
    data's objects)."""
    train_data: tuple[Path, ...] = ()
    """Training data for the PCA-mean and nearest-neighbour baselines (default: the checkpoint's own)."""
    train_split: Literal["train", "all"] = "train"
    """Which objects of --train-data the baselines may use."""
    split: Literal["all", "train", "val", "test"] = "all"
    """Use only the test data's objects in this object split (e.g. ``test`` for the seen-test split of a
    training data set)."""
    split_seed: int = 0
    protocol: Literal["strict", "paper", "both"] = "strict"
    proposals_per_object: int = 50
    max_objects: int | None = None
    """Per hand and metric, use at most this many objects (the first ones)."""
    max_grasps_per_hand: int | None = None
    """Reproduce at most this many stored grasps per hand (evenly spread)."""
    baselines: tuple[str, ...] = BASELINES
    """Which baselines to run (oracle pca_mean nn stored)."""
    margin_sweep: str | None = None
    """Comma-separated decode opening margins, e.g. ``0,0.02,0.05,0.1``: reproduction success of --checkpoint
    for each (MachaGrasp.decode_margin)."""
    plot: Path | None = None
    """Bar chart of success per hand and method (PNG)."""
    workers: int = 1
    """Processes for the (hand, object) units."""
    threads: int = 1
    """Torch threads per process (1 keeps model timings comparable with the single-threaded simulator)."""
    seed: int = 0
    progress: bool = True


# -----------------------------------------------------------------------------------------------------
# Statistics
# -----------------------------------------------------------------------------------------------------
def wilson_interval(successes: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """95 % Wilson score interval of a binomial rate (``(0, 1)`` when ``n == 0``)."""
    if n <= 0:
        return 0.0, 1.0
    p = successes / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    lo = 0.0 if successes == 0 else max(0.0, centre - half)
    hi = 1.0 if successes == n else min(1.0, centre + half)
    return lo, hi


# -----------------------------------------------------------------------------------------------------
# Baselines
# -----------------------------------------------------------------------------------------------------
def object_descriptor(points: np.ndarray) -> np.ndarray:
    """(P, 3) object-frame points -> (6,): standard deviations along the principal axes (descending) and the
    extents along them (m). Invariant to rotations of the object, cheap, and enough to tell a pen from a mug."""
    p = np.asarray(points, dtype=np.float64)
    p = p - p.mean(axis=0)
    evals, evecs = np.linalg.eigh(p.T @ p / max(len(p), 1))
    order = np.argsort(evals)[::-1]
    proj = p @ evecs[:, order]
    return np.concatenate([np.sqrt(np.maximum(evals[order], 0.0)), np.ptp(proj, axis=0)])


def pose_features(T_object_wrist: np.ndarray) -> np.ndarray:
    """(N, 4, 4) -> (N, 9): wrist translation (m) and rot6d (the first two columns of R)."""
    T = np.asarray(T_object_wrist, dtype=np.float64).reshape(-1, 4, 4)
    return np.concatenate([T[:, :3, 3], T[:, :3, 0], T[:, :3, 1]], axis=1)


_BLOCKS = (slice(0, 3), slice(3, 9), slice(9, 15))
"""Feature blocks: translation (3), rot6d (6), object descriptor (6)."""


@dataclass(frozen=True, eq=False)
class HandBaselines:
    """One hand's training articulations, for the PCA-mean and nearest-neighbour baselines.

    Nearest-neighbour features are [translation (3), rot6d (6), object descriptor (6)], each dimension
    standardised over the training grasps, each block scaled by 1/sqrt(its size) so that position,
    orientation and object weigh the same.
    """

    mean_q: np.ndarray
    """(D,) mean training articulation."""
    q: np.ndarray
    """(N, D) training articulations."""
    features: np.ndarray
    """(N, 15) weighted, standardised features."""
    offset: np.ndarray
    """(15,) feature means."""
    scale: np.ndarray
    """(15,) per-dimension divisor (std / block weight)."""
    n_objects: int

    @classmethod
    def from_grasps(cls, grasps: Any, hand_index: int, dof: int) -> HandBaselines:
        """From a GraspSet's grasps of hand ``hand_index`` (stable grasps only)."""
        sel = np.nonzero(grasps.hand_index == hand_index)[0]
        if len(sel) == 0:
            raise DataError("no training grasps for this hand")
        q = grasps.q[sel, :dof].astype(np.float64)
        desc = np.stack([object_descriptor(p) for p in grasps.points])
        raw = np.concatenate([pose_features(grasps.T_object_wrist[sel]), desc[grasps.object_index[sel]]], 1)
        offset = raw.mean(axis=0)
        std = np.maximum(raw.std(axis=0), 1e-6)
        weight = np.zeros(raw.shape[1])
        for b in _BLOCKS:
            weight[b] = 1.0 / math.sqrt(b.stop - b.start)
        scale = std / weight
        return cls(
            q.mean(axis=0),
            q,
            (raw - offset) / scale,
            offset,
            scale,
            len(np.unique(grasps.object_index[sel])),
        )

    def nearest(self, T_object_wrist: np.ndarray, descriptor: np.ndarray) -> np.ndarray:
        """(B, 4, 4) wrist poses on an object with ``descriptor`` (6,) -> (B, D) nearest training q."""
        poses = pose_features(T_object_wrist)
        raw = np.concatenate([poses, np.broadcast_to(descriptor, (len(poses), 6))], axis=1)
        f = (raw - self.offset) / self.scale
        # squared distances in chunks: (B, N) = |f|^2 - 2 f.F + |F|^2
        ff = np.einsum("nd,nd->n", self.features, self.features)
        out = np.empty(len(f), dtype=np.int64)
        for s in range(0, len(f), 256):
            c = f[s : s + 256]
            d2 = ff[None, :] - 2.0 * c @ self.features.T
            out[s : s + 256] = np.argmin(d2, axis=1)
        return self.q[out].copy()


# -----------------------------------------------------------------------------------------------------
# The work units (picklable; run in worker processes)
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Job:
    """What every worker needs."""

    checkpoints: tuple[tuple[str, str], ...]
    """(method name, checkpoint path)."""
    hands: dict[str, str]
    """hand label -> URDF path."""
    baselines: dict[str, HandBaselines]
    """hand label -> its training baselines (absent: PCA mean and NN are not run for the hand)."""
    methods: tuple[str, ...]
    """Enabled baselines."""
    protocols: tuple[str, ...]
    proposals_per_object: int
    seed: int
    margins: tuple[float, ...]
    threads: int


@dataclass(frozen=True)
class _Unit:
    hand: str
    object_id: str
    T: np.ndarray
    """(n, 4, 4) stored wrist poses to reproduce (n may be 0)."""
    q: np.ndarray
    """(n, D) stored articulations."""
    proposals: bool
    """Run the proposal metric on this object."""


@dataclass
class _Worker:
    job: _Job
    models: dict[str, Any] = field(default_factory=dict)
    hands: dict[str, Any] = field(default_factory=dict)


_WORKER: _Worker | None = None


def _init_worker(job: _Job) -> None:
    global _WORKER
    import torch

    from .predict import MachaGrasp

    torch.set_num_threads(max(1, job.threads))
    w = _Worker(job)
    for name, path in job.checkpoints:
        w.models[name] = MachaGrasp.from_checkpoint(path, name)
    _WORKER = w


def _run_unit(unit: _Unit) -> dict[str, Any]:
    assert _WORKER is not None, "worker not initialised"
    try:
        return _evaluate_unit(_WORKER, unit)
    except MachaGraspError as e:
        return {"hand": unit.hand, "object": unit.object_id, "error": str(e), "records": [], "sweep": []}


def _flex_open(hand: Any, q: np.ndarray) -> np.ndarray:
    """(n, D) -> the open pre-shape at q: flex joints at their opening limit, spread joints kept."""
    out = np.array(q, dtype=np.float64, copy=True)
    flex = hand.closing_direction != 0
    opening_limit = np.where(hand.closing_direction > 0, hand.lower, hand.upper)
    out[:, flex] = opening_limit[flex]
    return out


def _evaluate_unit(w: _Worker, unit: _Unit) -> dict[str, Any]:
    from .data import resolve_object
    from .hand import load_hand
    from .predict import DecodeMode, MachaGrasp
    from .sim import HoldTester, SimConfig, close_hand, propose_wrist_poses

    job = w.job
    if unit.hand not in w.hands:
        w.hands[unit.hand] = load_hand(job.hands[unit.hand])
    hand = w.hands[unit.hand]
    t0 = time.perf_counter()
    obj = resolve_object(unit.object_id)
    tester = HoldTester(hand, obj, SimConfig())
    setup = time.perf_counter() - t0
    out: dict[str, Any] = {
        "hand": unit.hand,
        "object": unit.object_id,
        "error": None,
        "setup_seconds": setup,
        "records": [],
        "sweep": [],
        "model_errors": {},
    }
    base = job.baselines.get(unit.hand)
    flex_squeeze = (tester.config.squeeze * (hand.upper - hand.lower))[hand.closing_direction != 0]

    def hold(T: np.ndarray, q: np.ndarray) -> dict[str, tuple[np.ndarray, list[str], float]]:
        res = {}
        for p in job.protocols:
            t = time.perf_counter()
            rs = [tester.run(T[i], q[i], protocol=p) for i in range(len(q))]  # type: ignore[arg-type]
            res[p] = (
                np.array([r.success for r in rs], dtype=bool),
                [r.reason for r in rs],
                time.perf_counter() - t,
            )
        return res

    def record(
        metric: str, method: str, T: np.ndarray, q: np.ndarray, seconds: float, q_gt: np.ndarray | None
    ):
        err = clos = None
        if q_gt is not None and len(q):
            err = np.abs(q - q_gt)
            clos = ((q - q_gt) * hand.closing_direction)[:, hand.closing_direction != 0]
        for p, (ok, reasons, hold_s) in hold(T, q).items():
            out["records"].append(
                {
                    "metric": metric,
                    "method": method,
                    "protocol": p,
                    "success": ok,
                    "reasons": reasons,
                    "method_seconds": seconds,
                    "hold_seconds": hold_s,
                    "abs_error": err,
                    "closing_error": clos,
                    "over_closed": None if clos is None else np.any(clos > flex_squeeze + 1e-9, axis=1),
                }
            )

    def predict(name: str, T: np.ndarray, margin: float | None = None) -> tuple[np.ndarray, float]:
        m = w.models[name]
        fresh = MachaGrasp(m.net, m.meta, m.name)  # empty caches: each metric pays its own encoding
        if margin is not None:  # the sweep: this margin alone, for every hand
            fresh.use_decode(DecodeMode(margin=margin))
        t = time.perf_counter()
        q = fresh.predict(hand, obj, T).q
        return q, time.perf_counter() - t

    def run_methods(metric: str, T: np.ndarray, q_open: np.ndarray, q_gt: np.ndarray | None) -> None:
        for name in w.models:
            try:
                q, dt = predict(name, T)
            except ConfigError as e:  # e.g. more DoF than the model's d_max
                out["model_errors"][name] = str(e)
                continue
            record(metric, name, T, q, dt, q_gt)
        if ORACLE in job.methods:
            t = time.perf_counter()
            qs, Ts = [], []
            for i in range(len(T)):
                qc, Tc, _ = close_hand(tester, T[i], q_open[i])
                qs.append(np.clip(qc, hand.lower, hand.upper))
                Ts.append(Tc)
            dt = time.perf_counter() - t
            record(
                metric, ORACLE, np.array(Ts).reshape(-1, 4, 4), np.array(qs).reshape(-1, hand.dof), dt, q_gt
            )
        if base is not None and PCA_MEAN in job.methods:
            t = time.perf_counter()
            q = np.tile(base.mean_q, (len(T), 1))
            record(metric, PCA_MEAN, T, q, time.perf_counter() - t, q_gt)
        if base is not None and NN in job.methods:
            t = time.perf_counter()
            pts, _ = obj.sample_surface(2048, seed=0)
            q = base.nearest(T, object_descriptor(pts[:1024]))
            record(metric, NN, T, q, time.perf_counter() - t, q_gt)

    # --- reproduction -------------------------------------------------------------------------------
    if len(unit.q):
        q_gt = np.asarray(unit.q, dtype=np.float64)
        run_methods("reproduction", unit.T, _flex_open(hand, q_gt), q_gt)
        if STORED in job.methods:
            record("reproduction", STORED, unit.T, q_gt, 0.0, q_gt)
        if job.margins and job.checkpoints:
            name = job.checkpoints[0][0]
            for margin in job.margins:
                try:
                    q, _ = predict(name, unit.T, margin)
                except ConfigError:
                    break
                for p, (ok, _, hold_s) in hold(unit.T, q).items():
                    out["sweep"].append(
                        {"margin": margin, "protocol": p, "success": ok, "hold_seconds": hold_s}
                    )

    # --- proposals ----------------------------------------------------------------------------------
    if unit.proposals and job.proposals_per_object > 0:
        rng = np.random.default_rng(
            [job.seed, zlib.crc32(hand.urdf_hash.encode()), zlib.crc32(unit.object_id.encode())]
        )
        t = time.perf_counter()
        pts, nrm = obj.sample_surface(2048, seed=0)
        props = propose_wrist_poses(tester.scene, pts, nrm, job.proposals_per_object, rng)
        out["proposal_seconds"] = time.perf_counter() - t
        out["n_proposals"] = len(props.T_object_wrist)
        out["proposal_attempts"] = props.attempts
        if len(props.T_object_wrist):
            run_methods("proposal", props.T_object_wrist, props.q_open, None)
    return out


# -----------------------------------------------------------------------------------------------------
# Planning: hands, data, baselines, units
# -----------------------------------------------------------------------------------------------------
def _resolve_hands(specs: tuple[str, ...], notes: list[str]) -> dict[str, Path]:
    """hand label -> URDF path; real hands that are absent are skipped with a note."""
    from .hand import resolve_hand_path, shared_hands

    out: dict[str, Path] = {}
    for spec in specs:
        if spec == "shared" or spec.startswith("shared:"):
            table = shared_hands()
            names = sorted(table) if spec == "shared" else [spec.split(":", 1)[1]]
            if not table:
                notes.append(f"skipped {spec}: the real hands in ../shared/assets/hands are absent")
                continue
            for n in names:
                if n not in table:
                    notes.append(f"skipped shared:{n}: not among the real hands ({', '.join(sorted(table))})")
                    continue
                out[f"shared:{n}"] = table[n]
            continue
        path = resolve_hand_path(spec)
        out[Path(spec).stem if spec.endswith(".urdf") else spec] = path
    if not out:
        raise ConfigError("no hand to evaluate", fix="give --hands, e.g. --hands allegro barrett")
    return out


def _even(idx: np.ndarray, limit: int | None) -> np.ndarray:
    if limit is None or len(idx) <= limit:
        return idx
    return idx[np.linspace(0, len(idx) - 1, limit).round().astype(int)]


def _decode_labels(model: Any) -> dict[str, str]:
    """Hand name (or ``other hands``) -> the decode mode a MachaGrasp model uses for it."""
    from .predict import DecodeMode

    names = {k: v["hand"] for k, v in model.meta.get("calibration", {}).get("best_per_hand", {}).items()}
    labels = {names.get(k, k[:8]): mode.label for k, mode in model.per_hand.items()}
    labels["other hands"] = DecodeMode(model.decode_margin, model.refine, *model.refine_depth).label
    return labels


def _parse_margins(text: str | None) -> tuple[float, ...]:
    if not text:
        return ()
    try:
        vals = tuple(float(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise ConfigError(f"bad --margin-sweep {text!r}", fix="write e.g. 0,0.02,0.05,0.1") from None
    if not vals or any(not 0.0 <= v < 1.0 for v in vals):
        raise ConfigError(f"bad --margin-sweep {text!r}: margins are fractions in [0, 1)", fix="e.g. 0,0.05")
    return vals


def run_evaluation(args: EvaluateArgs) -> dict[str, Any]:
    """Run the whole evaluation; returns the results (also written to ``args.json_out`` etc.)."""
    import torch
    from tqdm import tqdm

    from .data import load_grasps, object_ids_for, object_split
    from .hand import load_hand
    from .predict import MachaGrasp

    t_start = time.perf_counter()
    torch.set_num_threads(max(1, args.threads))
    unknown = set(args.baselines) - set(BASELINES)
    if unknown:
        raise ConfigError(f"unknown baselines {sorted(unknown)}", fix=f"use some of {' '.join(BASELINES)}")
    protocols = ("strict", "paper") if args.protocol == "both" else (args.protocol,)
    margins = _parse_margins(args.margin_sweep)
    notes: list[str] = []

    # --- checkpoints (fail fast on a missing / foreign file) ----------------------------------------
    checkpoints: list[tuple[str, str]] = []
    ckpt_info = []
    for path in (args.checkpoint, *args.compare):
        model = MachaGrasp.from_checkpoint(path)
        name = model.name
        taken = {n for n, _ in checkpoints} | set(BASELINES)
        k = 2
        while name in taken:
            name, k = f"{model.name}#{k}", k + 1
        checkpoints.append((name, str(path)))
        ckpt_info.append(
            {
                "name": name,
                "path": str(path),
                "loss": model.meta.get("loss"),
                "preset": model.meta.get("preset"),
                "hands": model.meta.get("hands"),
                "hand_hashes": model.meta.get("hand_hashes", []),
                "decode_margin": model.decode_margin,
                "decode": _decode_labels(model),
                "data": model.meta.get("data"),
            }
        )

    # --- hands, test data ---------------------------------------------------------------------------
    hand_paths = _resolve_hands(args.hands, notes)
    hands = {label: load_hand(p) for label, p in hand_paths.items()}
    test = load_grasps(list(args.data))
    if args.split != "all":
        test = test.split(args.split, args.split_seed)
    test_hash = {h["urdf_hash"]: i for i, h in enumerate(test.hands)}

    # --- training data for the baselines ------------------------------------------------------------
    train_dirs = [Path(d) for d in args.train_data]
    if not train_dirs:
        train_dirs = [Path(d) for d in (ckpt_info[0]["data"] or []) if (Path(d) / "manifest.json").is_file()]
    baselines: dict[str, HandBaselines] = {}
    train_objects: set[str] = set()
    wants_train = bool({PCA_MEAN, NN} & set(args.baselines))
    if wants_train and not train_dirs:
        notes.append(
            "no training data (--train-data): the PCA-mean and nearest-neighbour baselines are not run"
        )
    elif wants_train:
        train = load_grasps(train_dirs)
        if args.train_split == "train":
            train = train.split("train", args.split_seed)
        train_objects = {str(o) for o in train.object_ids[np.unique(train.object_index)]}
        train_hash = {h["urdf_hash"]: i for i, h in enumerate(train.hands)}
        for label, hand in hands.items():
            if hand.urdf_hash in train_hash:
                hi = train_hash[hand.urdf_hash]
                if np.any(train.hand_index == hi):
                    baselines[label] = HandBaselines.from_grasps(train, hi, hand.dof)
            if label not in baselines:
                notes.append(f"{label}: no training grasps, so no PCA-mean / nearest-neighbour rows")

    # --- proposal objects ---------------------------------------------------------------------------
    if args.objects:
        proposal_objects = object_ids_for(args.objects, None)
    else:
        # every object of the test data (also those without a stable grasp), in the chosen split
        proposal_objects = [
            str(o)
            for o in test.object_ids
            if args.split == "all" or object_split(str(o), args.split_seed) == args.split
        ]
    if args.max_objects is not None:
        proposal_objects = proposal_objects[: args.max_objects]

    # --- units --------------------------------------------------------------------------------------
    units: list[_Unit] = []
    hand_info: dict[str, dict[str, Any]] = {}
    for label, hand in hands.items():
        info: dict[str, Any] = {
            "source": str(hand_paths[label]),
            "name": hand.name,
            "urdf_hash": hand.urdf_hash,
            "dof": hand.dof,
            "trained_on": {c["name"]: hand.urdf_hash in (c["hand_hashes"] or []) for c in ckpt_info},
            "test_grasps": 0,
            "test_objects": 0,
            "proposal_objects": len(proposal_objects) if args.proposals_per_object > 0 else 0,
            "train_grasps": len(baselines[label].q) if label in baselines else 0,
        }
        info["zero_shot"] = not any(info["trained_on"].values())
        per_obj: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        if hand.urdf_hash in test_hash:
            idx = np.nonzero(test.hand_index == test_hash[hand.urdf_hash])[0]
            objs = list(dict.fromkeys(int(o) for o in test.object_index[idx]))
            if args.max_objects is not None:
                objs = objs[: args.max_objects]
            idx = idx[np.isin(test.object_index[idx], objs)]
            idx = _even(idx, args.max_grasps_per_hand)
            for o in dict.fromkeys(int(o) for o in test.object_index[idx]):
                sel = idx[test.object_index[idx] == o]
                per_obj[str(test.object_ids[o])] = (test.T_object_wrist[sel], test.q[sel, : hand.dof])
            info["test_grasps"] = len(idx)
            info["test_objects"] = len(per_obj)
            overlap = sorted(set(per_obj) & train_objects)
            if overlap:
                notes.append(
                    f"{label}: {len(overlap)} test objects are also in the training data "
                    "(pass --split test, or test data of held-out objects)"
                )
        else:
            notes.append(f"{label}: no stored grasps in the test data, so no reproduction rows")
        hand_info[label] = info
        empty = (np.zeros((0, 4, 4)), np.zeros((0, hand.dof)))
        for oid in dict.fromkeys([*per_obj, *proposal_objects]):
            T, q = per_obj.get(oid, empty)
            units.append(_Unit(label, oid, T, q, oid in proposal_objects and args.proposals_per_object > 0))

    job = _Job(
        tuple(checkpoints),
        {k: str(v) for k, v in hand_paths.items()},
        baselines,
        tuple(b for b in BASELINES if b in args.baselines),
        protocols,
        args.proposals_per_object,
        args.seed,
        margins,
        args.threads,
    )

    # --- run ----------------------------------------------------------------------------------------
    results: list[dict[str, Any]] = []
    bar = tqdm(total=len(units), desc="evaluate", unit="pair", disable=not args.progress, dynamic_ncols=True)
    tests = 0
    try:
        for res in _iter_units(job, units, args.workers):
            results.append(res)
            tests += sum(len(r["success"]) for r in res["records"]) + sum(
                len(r["success"]) for r in res["sweep"]
            )
            bar.set_postfix(hand=res["hand"], hold_tests=tests)
            bar.update(1)
    finally:
        bar.close()

    out = summarise(results, hand_info, checkpoints, protocols, margins)
    out.update(
        {
            "created": time.strftime("%Y-%m-%dT%H:%M:%S"),
            "versions": package_versions(),
            "machine": {"cpus": os.cpu_count(), "torch_threads": args.threads, "workers": args.workers},
            "checkpoints": ckpt_info,
            "test_data": [str(d) for d in args.data],
            "test_split": args.split,
            "train_data": [str(d) for d in train_dirs],
            "train_split": args.train_split,
            "proposal_objects": args.objects or "test data objects",
            "proposals_per_object": args.proposals_per_object,
            "seed": args.seed,
            "notes": notes + out.pop("notes"),
            "wall_seconds": round(time.perf_counter() - t_start, 2),
        }
    )
    return out


def _iter_units(job: _Job, units: list[_Unit], workers: int):
    if workers <= 1 or len(units) <= 1:
        _init_worker(job)
        for u in units:
            yield _run_unit(u)
        return
    import multiprocessing as mp

    ctx = mp.get_context("spawn")
    with ctx.Pool(workers, initializer=_init_worker, initargs=(job,)) as pool:
        yield from pool.imap_unordered(_run_unit, units)


# -----------------------------------------------------------------------------------------------------
# Aggregation
# -----------------------------------------------------------------------------------------------------
def _rate_entry(ok: np.ndarray) -> dict[str, Any]:
    n, k = len(ok), int(np.sum(ok))
    lo, hi = wilson_interval(k, n)
    return {"n": n, "successes": k, "rate": k / n if n else None, "ci95": [round(lo, 4), round(hi, 4)]}


def summarise(
    units: list[dict[str, Any]],
    hand_info: dict[str, dict[str, Any]],
    checkpoints: list[tuple[str, str]],
    protocols: tuple[str, ...],
    margins: tuple[float, ...],
) -> dict[str, Any]:
    """Per-unit records -> per (protocol, hand, metric, method) rates, intervals, timings and joint errors."""
    notes: list[str] = []
    groups: dict[tuple[str, str, str, str], list[dict[str, Any]]] = {}
    proposal_seconds: dict[str, float] = {}
    setup_seconds: dict[str, float] = {}
    proposals: dict[str, list[int]] = {}
    sweep: dict[tuple[str, str, float], list[dict[str, Any]]] = {}
    for u in units:
        h = u["hand"]
        if u["error"]:
            notes.append(f"{h} on {u['object']}: skipped ({u['error']})")
            continue
        for name, err in u.get("model_errors", {}).items():
            msg = f"{h}: {name} cannot predict ({err})"
            if msg not in notes:
                notes.append(msg)
        setup_seconds[h] = setup_seconds.get(h, 0.0) + u["setup_seconds"]
        if "proposal_seconds" in u:
            proposal_seconds[h] = proposal_seconds.get(h, 0.0) + u["proposal_seconds"]
            p = proposals.setdefault(h, [0, 0])
            p[0] += u["n_proposals"]
            p[1] += u["proposal_attempts"]
        for r in u["records"]:
            groups.setdefault((r["protocol"], h, r["metric"], r["method"]), []).append(r)
        for s in u["sweep"]:
            sweep.setdefault((s["protocol"], h, s["margin"]), []).append(s)

    hand_order = {h: i for i, h in enumerate(hand_info)}
    method_order = {m: i for i, m in enumerate([n for n, _ in checkpoints] + list(BASELINES))}

    def order(key: tuple[str, str, str, str]) -> tuple[int, int, int, int]:
        p, h, metric, method = key
        return protocols.index(p), hand_order.get(h, 99), METRICS.index(metric), method_order.get(method, 99)

    rows: list[dict[str, Any]] = []
    for (protocol, h, metric, method), recs in sorted(groups.items(), key=lambda kv: order(kv[0])):
        ok = np.concatenate([r["success"] for r in recs])
        method_s = sum(r["method_seconds"] for r in recs)
        prop_s = proposal_seconds.get(h, 0.0) if metric == "proposal" else 0.0
        hold_s = sum(r["hold_seconds"] for r in recs)
        row: dict[str, Any] = {
            "protocol": protocol,
            "hand": h,
            "metric": metric,
            "method": method,
            **_rate_entry(ok),
            "method_seconds": round(method_s, 6),
            "proposal_seconds": round(prop_s, 6),
            "seconds_per_success": round((method_s + prop_s) / ok.sum(), 7) if ok.sum() else None,
            "hold_seconds": round(hold_s, 3),
            "hold_seconds_per_test": round(hold_s / len(ok), 5) if len(ok) else None,
            "reasons": dict(Counter(x for r in recs for x in r["reasons"])),
        }
        errs = [r["abs_error"] for r in recs if r["abs_error"] is not None]
        if errs:
            e = np.concatenate(errs)
            c = np.concatenate([r["closing_error"] for r in recs if r["closing_error"] is not None])
            over = np.concatenate([r["over_closed"] for r in recs if r["over_closed"] is not None])
            row["mean_abs_error"] = round(float(e.mean()), 5)
            row["mean_abs_error_per_joint"] = [round(float(x), 5) for x in e.mean(axis=0)]
            row["mean_closing_error"] = round(float(c.mean()), 5)
            row["over_closing_rate"] = round(float(over.mean()), 4)
        rows.append(row)

    per_hand: dict[str, Any] = {}
    for r in rows:
        per_hand.setdefault(r["hand"], {}).setdefault(r["metric"], {}).setdefault(r["method"], {})[
            r["protocol"]
        ] = r
    for h, info in hand_info.items():
        info["setup_seconds"] = round(setup_seconds.get(h, 0.0), 3)
        if h in proposals:
            n, att = proposals[h]
            info["proposals"] = n
            info["proposal_attempts"] = att
            info["proposal_rejection_rate"] = round(1 - n / att, 4) if att else None

    sweep_rows = []
    for (protocol, h, margin), recs in sorted(
        sweep.items(), key=lambda kv: (hand_order.get(kv[0][1], 99), protocols.index(kv[0][0]), kv[0][2])
    ):
        ok = np.concatenate([r["success"] for r in recs])
        sweep_rows.append({"protocol": protocol, "hand": h, "margin": margin, **_rate_entry(ok)})
    return {
        "protocols": list(protocols),
        "methods": [n for n, _ in checkpoints]
        + [m for m in BASELINES if any(r["method"] == m for r in rows)],
        "hands": hand_info,
        "results": rows,
        "per_hand": per_hand,
        "margin_sweep": {
            "model": checkpoints[0][0] if margins else None,
            "margins": list(margins),
            "rows": sweep_rows,
        },
        "notes": notes,
    }


# -----------------------------------------------------------------------------------------------------
# Report and plot
# -----------------------------------------------------------------------------------------------------
def _label(method: str) -> str:
    return LABELS.get(method, method)


def _pct(r: dict[str, Any] | None) -> str:
    if r is None or r["rate"] is None:
        return "–"
    lo, hi = r["ci95"]
    return f"{100 * r['rate']:.1f} % ({r['successes']}/{r['n']}) [{100 * lo:.0f}–{100 * hi:.0f}]"


def _duration(seconds: float) -> str:
    if seconds >= 1.0:
        return f"{seconds:.2f} s"
    if seconds >= 1e-3:
        return f"{seconds * 1e3:.1f} ms"
    return f"{seconds * 1e6:.0f} µs"


def render_report(out: dict[str, Any]) -> str:
    """The Markdown report of an evaluation's results."""
    methods = out["methods"]
    ph = out["per_hand"]
    hands = list(out["hands"])
    lines = [
        "# MachaGrasp evaluation",
        "",
        f"- created {out['created']}, {out['wall_seconds']} s wall; {out['machine']['cpus']} CPUs, "
        f"{out['machine']['workers']} worker(s), {out['machine']['torch_threads']} torch thread(s)",
        f"- test data: {', '.join(out['test_data'])} (object split: {out['test_split']}); "
        f"proposal objects: {out['proposal_objects']}, {out['proposals_per_object']} proposals per object, "
        f"seed {out['seed']}",
        f"- training data of the baselines: {', '.join(out['train_data']) or 'none'} ({out['train_split']})",
    ]
    for c in out["checkpoints"]:
        lines.append(
            f"- **{c['name']}**: `{c['path']}` (loss {c['loss']}, preset {c['preset']}, trained on "
            f"{', '.join(c['hands'] or []) or '?'}; decode: "
            + ", ".join(f"{h} {label}" for h, label in c.get("decode", {}).items())
            + ")"
        )
    lines += [
        "",
        "Rates: share passing the hold test (successes/n) [95 % Wilson interval, %]. Every row records its "
        "protocol. `Stored GT` replays the stored articulations (1.0 by construction).",
        "",
    ]
    for protocol in out["protocols"]:
        for metric in METRICS:
            present = [
                m for m in methods if any(metric in ph.get(h, {}) and m in ph[h][metric] for h in hands)
            ]
            if not present:
                continue
            lines += [f"## {metric.capitalize()} success ({protocol})", ""]
            lines.append("| hand | " + " | ".join(_label(m) for m in present) + " |")
            lines.append("|---" * (len(present) + 1) + "|")
            for h in hands:
                cells = [_pct(ph.get(h, {}).get(metric, {}).get(m, {}).get(protocol)) for m in present]
                zs = " (zero-shot)" if out["hands"][h]["zero_shot"] else ""
                lines.append(f"| {h}{zs} | " + " | ".join(cells) + " |")
            lines.append("")
    protocol = out["protocols"][0]
    lines += [
        f"## Time per successful grasp ({protocol})",
        "",
        "Proposal + prediction (+ the oracle's closing simulation) time per success; the hold test itself "
        "is not included (its time per test is in brackets). Scene compilation, shared by all methods, is "
        "under Hands.",
        "",
    ]
    for metric in METRICS:
        present = [m for m in methods if any(m in ph.get(h, {}).get(metric, {}) for h in hands)]
        if not present:
            continue
        lines.append(f"| {metric} | " + " | ".join(_label(m) for m in present) + " |")
        lines.append("|---" * (len(present) + 1) + "|")
        for h in hands:
            cells = []
            for m in present:
                r = ph.get(h, {}).get(metric, {}).get(m, {}).get(protocol)
                if r is None:
                    cells.append("–")
                    continue
                sps = "∞" if r["seconds_per_success"] is None else _duration(r["seconds_per_success"])
                cells.append(f"{sps} [{_duration(r['hold_seconds_per_test'] or 0.0)}]")
            lines.append(f"| {h} | " + " | ".join(cells) + " |")
        lines.append("")
    lines += [
        "## Joint errors against the stored grasps (reproduction)",
        "",
        "Mean absolute error (rad, m for prismatic joints); over-closing: share of grasps where a joint closes "
        "past the stored q by more than the hold test's squeeze (10 % of its range); closing error: mean "
        "signed error along the closing direction (> 0: more closed).",
        "",
        "| hand | method | MAE | over-closing | closing error |",
        "|---|---|---|---|---|",
    ]
    for h in hands:
        for m in methods:
            r = ph.get(h, {}).get("reproduction", {}).get(m, {}).get(protocol)
            if r is None or "mean_abs_error" not in r or m == STORED:
                continue
            lines.append(
                f"| {h} | {_label(m)} | {r['mean_abs_error']:.4f} | {100 * r['over_closing_rate']:.1f} % | "
                f"{r['mean_closing_error']:+.4f} |"
            )
    lines.append("")
    sw = out["margin_sweep"]
    if sw["rows"]:
        lines += [f"## Decode-margin sweep ({sw['model']}, reproduction)", ""]
        lines.append("| hand | protocol | " + " | ".join(f"margin {m:g}" for m in sw["margins"]) + " |")
        lines.append("|---" * (len(sw["margins"]) + 2) + "|")
        keys = list(dict.fromkeys((r["hand"], r["protocol"]) for r in sw["rows"]))
        for h, p in keys:
            by_m = {r["margin"]: r for r in sw["rows"] if r["hand"] == h and r["protocol"] == p}
            lines.append(f"| {h} | {p} | " + " | ".join(_pct(by_m.get(m)) for m in sw["margins"]) + " |")
        lines.append("")
    lines += [
        "## Hands",
        "",
        "| hand | DoF | zero-shot | test grasps | test objects | proposals (rejected) | setup s |",
    ]
    lines.append("|---|---|---|---|---|---|---|")
    for h, info in out["hands"].items():
        rej = info.get("proposal_rejection_rate")
        props = f"{info.get('proposals', 0)} ({'–' if rej is None else f'{100 * rej:.0f} %'})"
        lines.append(
            f"| {h} | {info['dof']} | {'yes' if info['zero_shot'] else 'no'} | {info['test_grasps']} | "
            f"{info['test_objects']} | {props} | {info['setup_seconds']} |"
        )
    lines.append("")
    if out["notes"]:
        lines += ["## Notes", "", *[f"- {n}" for n in out["notes"]], ""]
    lines.append(
        "Timings were measured on a shared machine; compare methods within one run, not across runs."
    )
    return "\n".join(lines) + "\n"


def render_plot(out: dict[str, Any], path: Path) -> None:
    """Bar chart: success per hand (groups) and method (bars), one panel per (metric, protocol)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ph, hands, methods = out["per_hand"], list(out["hands"]), out["methods"]
    panels = [(m, p) for p in out["protocols"] for m in METRICS if any(m in ph.get(h, {}) for h in hands)]
    if not panels:
        panels = [("reproduction", out["protocols"][0])]
    fig, axes = plt.subplots(
        len(panels),
        1,
        figsize=(max(6.0, 1.6 * len(hands) * max(1, len(methods)) / 3), 3.2 * len(panels)),
        squeeze=False,
    )
    width = 0.8 / max(1, len(methods))
    x = np.arange(len(hands))
    for ax, (metric, protocol) in zip(axes[:, 0], panels):
        for j, m in enumerate(methods):
            rates, lo, hi = [], [], []
            for h in hands:
                r = ph.get(h, {}).get(metric, {}).get(m, {}).get(protocol)
                rate = r["rate"] if r is not None and r["rate"] is not None else np.nan
                rates.append(rate)
                lo.append(rate - r["ci95"][0] if r is not None and r["rate"] is not None else 0.0)
                hi.append(r["ci95"][1] - rate if r is not None and r["rate"] is not None else 0.0)
            ax.bar(
                x + (j - (len(methods) - 1) / 2) * width,
                rates,
                width,
                yerr=[lo, hi],
                capsize=2,
                label=_label(m),
            )
        ax.set_xticks(x, hands)
        ax.set_ylim(0, 1.05)
        ax.set_ylabel("success")
        ax.set_title(f"{metric} success ({protocol})")
        ax.grid(axis="y", alpha=0.3)
    axes[0, 0].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


# -----------------------------------------------------------------------------------------------------
# CLI
# -----------------------------------------------------------------------------------------------------
def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def evaluate_main(argv: list[str]) -> int:
    from .data._schema import atomic_write_bytes

    args = tyro.cli(EvaluateArgs, args=argv, prog="machagrasp evaluate")
    if args.workers < 1 or args.threads < 1:
        raise ConfigError("--workers and --threads must be at least 1")
    out = run_evaluation(args)
    out["command"] = "machagrasp evaluate " + " ".join(argv)
    text = json.dumps(_jsonable(out), indent=1)
    atomic_write_bytes(args.json_out, lambda f: f.write(text.encode()))
    report = render_report(out)
    atomic_write_bytes(args.report, lambda f: f.write(report.encode()))
    if args.plot is not None:
        render_plot(out, args.plot)
    print(report)
    print(f"wrote {args.json_out}, {args.report}" + (f", {args.plot}" if args.plot else ""))
    return 0
