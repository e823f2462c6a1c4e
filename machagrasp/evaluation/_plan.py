"""Planning an evaluation: the checkpoints, hands, test and training data, and the (hand, object) units."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .._io import even_subsample
from ..errors import ConfigError
from ._args import EvaluateArgs
from ._baselines import HandBaselines
from ._job import Unit
from ._names import BASELINES, NN, PCA_MEAN


def resolve_hands(specs: tuple[str, ...], notes: list[str]) -> dict[str, Path]:
    """hand label -> URDF path; real hands that are absent are skipped with a note. ``shared[:NAME]`` names
    the real hands of ../shared/assets/hands, ``more[:NAME]`` those of ../shared/assets/more_hands."""
    from ..hand import more_hands, resolve_hand_path, shared_hands

    tables = {"shared": (shared_hands, "hands"), "more": (more_hands, "more_hands")}
    out: dict[str, Path] = {}
    for spec in specs:
        kind = spec.split(":", 1)[0]
        if kind in tables and (spec == kind or spec.startswith(f"{kind}:")):
            find, folder = tables[kind]
            table = find()
            names = sorted(table) if spec == kind else [spec.split(":", 1)[1]]
            if not table:
                notes.append(f"skipped {spec}: the real hands in ../shared/assets/{folder} are absent")
                continue
            for n in names:
                if n not in table:
                    notes.append(f"skipped {kind}:{n}: not among the real hands ({', '.join(sorted(table))})")
                    continue
                out[f"{kind}:{n}"] = table[n]
            continue
        path = resolve_hand_path(spec)
        out[Path(spec).stem if spec.endswith(".urdf") else spec] = path
    if not out:
        raise ConfigError("no hand to evaluate", fix="give --hands, e.g. --hands allegro barrett")
    return out


def parse_margins(text: str | None) -> tuple[float, ...]:
    """``--margin-sweep`` text -> the decode opening margins (fractions in [0, 1))."""
    if not text:
        return ()
    try:
        vals = tuple(float(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise ConfigError(f"bad --margin-sweep {text!r}", fix="write e.g. 0,0.02,0.05,0.1") from None
    if not vals or any(not 0.0 <= v < 1.0 for v in vals):
        raise ConfigError(f"bad --margin-sweep {text!r}: margins are fractions in [0, 1)", fix="e.g. 0,0.05")
    return vals


def _decode_labels(model: Any) -> dict[str, str]:
    """Hand name (or ``other hands``) -> the decode mode a MachaGrasp model uses for it."""
    from ..predict import DecodeMode

    names = {k: v["hand"] for k, v in model.meta.get("calibration", {}).get("best_per_hand", {}).items()}
    labels = {names.get(k, k[:8]): mode.label for k, mode in model.per_hand.items()}
    labels["other hands"] = DecodeMode(model.decode_margin, model.refine, *model.refine_depth).label
    return labels


def load_checkpoints(paths: tuple[Path, ...]) -> tuple[list[tuple[str, str]], list[dict[str, Any]]]:
    """(method name, path) per checkpoint, names made unique, and what the results say about each. Loading
    them all first fails fast on a missing or foreign file."""
    from ..predict import MachaGrasp

    checkpoints: list[tuple[str, str]] = []
    info = []
    for path in paths:
        model = MachaGrasp.from_checkpoint(path)
        name = model.name
        taken = {n for n, _ in checkpoints} | set(BASELINES)
        k = 2
        while name in taken:
            name, k = f"{model.name}#{k}", k + 1
        checkpoints.append((name, str(path)))
        info.append(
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
    return checkpoints, info


@dataclass
class Plan:
    """Everything an evaluation measures, resolved before any unit runs."""

    checkpoints: list[tuple[str, str]]
    ckpt_info: list[dict[str, Any]]
    hand_paths: dict[str, Path]
    hands: dict[str, Any]
    """hand label -> HandModel."""
    test: Any
    """The test GraspSet (in the chosen object split)."""
    train_dirs: list[Path] = field(default_factory=list)
    baselines: dict[str, HandBaselines] = field(default_factory=dict)
    train_objects: set[str] = field(default_factory=set)
    proposal_objects: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


def make_plan(args: EvaluateArgs) -> Plan:
    """Load the checkpoints, hands, test data and the baselines' training data."""
    from ..data import load_grasps
    from ..hand import load_hand

    unknown = set(args.baselines) - set(BASELINES)
    if unknown:
        raise ConfigError(f"unknown baselines {sorted(unknown)}", fix=f"use some of {' '.join(BASELINES)}")
    checkpoints, ckpt_info = load_checkpoints((args.checkpoint, *args.compare))
    notes: list[str] = []
    hand_paths = resolve_hands(args.hands, notes)
    test = load_grasps(list(args.data))
    if args.split != "all":
        test = test.split(args.split, args.split_seed)
    plan = Plan(checkpoints, ckpt_info, hand_paths, {k: load_hand(p) for k, p in hand_paths.items()}, test)
    plan.notes = notes
    _add_training_baselines(plan, args)
    plan.proposal_objects = _proposal_objects(args, test)
    return plan


def _add_training_baselines(plan: Plan, args: EvaluateArgs) -> None:
    """The PCA-mean and nearest-neighbour baselines of each hand with training grasps."""
    from ..data import load_grasps

    plan.train_dirs = [Path(d) for d in args.train_data]
    if not plan.train_dirs:
        own = plan.ckpt_info[0]["data"] or []
        plan.train_dirs = [Path(d) for d in own if (Path(d) / "manifest.json").is_file()]
    if not {PCA_MEAN, NN} & set(args.baselines):
        return
    if not plan.train_dirs:
        plan.notes.append(
            "no training data (--train-data): the PCA-mean and nearest-neighbour baselines are not run"
        )
        return
    train = load_grasps(plan.train_dirs)
    if args.train_split == "train":
        train = train.split("train", args.split_seed)
    plan.train_objects = {str(o) for o in train.object_ids[np.unique(train.object_index)]}
    train_hash = {h["urdf_hash"]: i for i, h in enumerate(train.hands)}
    for label, hand in plan.hands.items():
        if hand.urdf_hash in train_hash:
            hi = train_hash[hand.urdf_hash]
            if np.any(train.hand_index == hi):
                plan.baselines[label] = HandBaselines.from_grasps(train, hi, hand.dof)
        if label not in plan.baselines:
            plan.notes.append(f"{label}: no training grasps, so no PCA-mean / nearest-neighbour rows")


def _proposal_objects(args: EvaluateArgs, test: Any) -> list[str]:
    """The objects of the proposal metric: --objects, or every test object in the split (also those
    without a stable grasp)."""
    from ..data import object_ids_for, object_split

    if args.objects:
        ids = object_ids_for(args.objects, None)
    else:
        ids = [
            str(o)
            for o in test.object_ids
            if args.split == "all" or object_split(str(o), args.split_seed) == args.split
        ]
    return ids if args.max_objects is None else ids[: args.max_objects]


def make_units(plan: Plan, args: EvaluateArgs) -> tuple[list[Unit], dict[str, dict[str, Any]]]:
    """The (hand, object) units, and per hand what the results report about it."""
    units: list[Unit] = []
    hand_info: dict[str, dict[str, Any]] = {}
    with_proposals = args.proposals_per_object > 0
    for label, hand in plan.hands.items():
        info: dict[str, Any] = {
            "source": str(plan.hand_paths[label]),
            "name": hand.name,
            "urdf_hash": hand.urdf_hash,
            "dof": hand.dof,
            "trained_on": {c["name"]: hand.urdf_hash in (c["hand_hashes"] or []) for c in plan.ckpt_info},
            "test_grasps": 0,
            "test_objects": 0,
            "proposal_objects": len(plan.proposal_objects) if with_proposals else 0,
            "train_grasps": len(plan.baselines[label].q) if label in plan.baselines else 0,
        }
        info["zero_shot"] = not any(info["trained_on"].values())
        per_obj = _test_grasps(plan, args, label, info)
        hand_info[label] = info
        empty = (np.zeros((0, 4, 4)), np.zeros((0, hand.dof)))
        for oid in dict.fromkeys([*per_obj, *plan.proposal_objects]):
            T, q = per_obj.get(oid, empty)
            units.append(Unit(label, oid, T, q, oid in plan.proposal_objects and with_proposals))
    return units, hand_info


def _test_grasps(
    plan: Plan, args: EvaluateArgs, label: str, info: dict[str, Any]
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """object id -> (wrist poses, q) of the hand's stored test grasps to reproduce; counts go into info."""
    hand, test = plan.hands[label], plan.test
    test_hash = {h["urdf_hash"]: i for i, h in enumerate(test.hands)}
    if hand.urdf_hash not in test_hash:
        plan.notes.append(f"{label}: no stored grasps in the test data, so no reproduction rows")
        return {}
    idx = np.nonzero(test.hand_index == test_hash[hand.urdf_hash])[0]
    objs = list(dict.fromkeys(int(o) for o in test.object_index[idx]))
    if args.max_objects is not None:
        objs = objs[: args.max_objects]
    idx = even_subsample(idx[np.isin(test.object_index[idx], objs)], args.max_grasps_per_hand)
    per_obj = {}
    for o in dict.fromkeys(int(o) for o in test.object_index[idx]):
        sel = idx[test.object_index[idx] == o]
        per_obj[str(test.object_ids[o])] = (test.T_object_wrist[sel], test.q[sel, : hand.dof])
    info["test_grasps"] = len(idx)
    info["test_objects"] = len(per_obj)
    overlap = sorted(set(per_obj) & plan.train_objects)
    if overlap:
        plan.notes.append(
            f"{label}: {len(overlap)} test objects are also in the training data "
            "(pass --split test, or test data of held-out objects)"
        )
    return per_obj
