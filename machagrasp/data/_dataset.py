"""Loading data sets into memory, and the object-level train / val / seen-test split."""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import DataError
from ..geometry import quat_wxyz_to_matrix
from ._schema import list_shards, read_manifest, read_shard

SPLITS = ("train", "val", "test")


def object_split(object_id: str, seed: int = 0, ratios: tuple[float, float, float] = (0.8, 0.1, 0.1)) -> str:
    """Deterministic 8:1:1 split of objects (not grasps) from a hash of the id."""
    h = hashlib.sha1(f"{seed}:{object_id}".encode()).digest()
    u = int.from_bytes(h[:8], "little") / 2**64
    if u < ratios[0]:
        return "train"
    return "val" if u < ratios[0] + ratios[1] else "test"


@dataclass(frozen=True, eq=False)
class GraspSet:
    """Grasps of one or more data sets in memory. G grasps, n objects, H hands."""

    hands: tuple[dict[str, Any], ...]
    """(H,) manifest entries: name, source, urdf_hash, dof, joint_names."""
    object_ids: np.ndarray
    """(n,) str."""
    points: np.ndarray
    """(n, P, 3) float32 object point clouds (object frame)."""
    hand_index: np.ndarray
    """(G,) int64 into ``hands``."""
    object_index: np.ndarray
    """(G,) int64 into ``object_ids``."""
    T_object_wrist: np.ndarray
    """(G, 4, 4) float64."""
    q: np.ndarray
    """(G, 24) float64, zero beyond each hand's DoF."""
    success: np.ndarray
    """(G,) bool."""
    robust: np.ndarray
    """(G,) int8: 1 survived the perturbed replay, 0 did not, -1 not run."""
    reason: np.ndarray
    """(G,) uint8 (see REASONS)."""

    def __len__(self) -> int:
        return len(self.hand_index)

    def select(self, mask: np.ndarray) -> GraspSet:
        """Keep grasps where ``mask`` (G,) bool; objects and hands are kept as they are."""
        return replace(
            self,
            hand_index=self.hand_index[mask],
            object_index=self.object_index[mask],
            T_object_wrist=self.T_object_wrist[mask],
            q=self.q[mask],
            success=self.success[mask],
            robust=self.robust[mask],
            reason=self.reason[mask],
        )

    def hand_id(self, name: str) -> int:
        for i, h in enumerate(self.hands):
            if h["name"] == name:
                return i
        raise DataError(
            f"no hand {name!r} in the data set", fix=f"use one of {[h['name'] for h in self.hands]}"
        )

    def only_hands(self, names: Sequence[str]) -> GraspSet:
        """Keep the grasps of these hands and drop the other hands from ``hands`` (indices renumbered)."""
        ids = [self.hand_id(n) for n in names]
        remap = np.full(len(self.hands), -1, dtype=np.int64)
        remap[ids] = np.arange(len(ids))
        kept = self.select(np.isin(self.hand_index, ids))
        return replace(kept, hands=tuple(self.hands[i] for i in ids), hand_index=remap[kept.hand_index])

    def split(self, name: str, seed: int = 0) -> GraspSet:
        """The grasps whose *object* falls in split ``name`` (train / val / test)."""
        if name not in SPLITS:
            raise DataError(f"unknown split {name!r}", fix=f"use one of {SPLITS}")
        obj_split = np.array([object_split(o, seed) for o in self.object_ids])
        return self.select(obj_split[self.object_index] == name)

    def dof(self, hand: int) -> int:
        return int(self.hands[hand]["dof"])


def load_grasps(
    data_dirs: Sequence[Path] | Path, *, stable_only: bool = True, robust_only: bool = False
) -> GraspSet:
    """Read every shard of one or more data sets. Hands are merged by URDF hash."""
    dirs = [Path(data_dirs)] if isinstance(data_dirs, str | Path) else [Path(d) for d in data_dirs]
    hands: list[dict[str, Any]] = []
    by_hash: dict[str, int] = {}
    obj_ids: list[str] = []
    obj_index: dict[str, int] = {}
    points: list[np.ndarray] = []
    cols: dict[str, list[np.ndarray]] = {
        k: [] for k in ("hand_index", "object_index", "pos", "quat", "q", "success", "robust", "reason")
    }
    for d in dirs:
        manifest = read_manifest(d)
        remap = []
        for h in manifest["hands"]:
            if h["urdf_hash"] not in by_hash:
                by_hash[h["urdf_hash"]] = len(hands)
                hands.append(h)
            remap.append(by_hash[h["urdf_hash"]])
        shards = list_shards(d)
        if not shards:
            raise DataError("the data set has no shards yet", source=d, fix="run `machagrasp synth` first")
        for path in shards:
            s = read_shard(path)
            local = []
            for oid, pts in zip(s["object_ids"], s["points"]):
                oid = str(oid)
                if oid not in obj_index:
                    obj_index[oid] = len(obj_ids)
                    obj_ids.append(oid)
                    points.append(pts.astype(np.float32))
                local.append(obj_index[oid])
            keep = np.ones(len(s["success"]), dtype=bool)
            if stable_only:
                keep &= s["success"]
            if robust_only:
                keep &= s["robust"] == 1
            cols["hand_index"].append(
                np.asarray(remap, dtype=np.int64)[s["hand_index"][keep].astype(np.int64)]
            )
            cols["object_index"].append(
                np.asarray(local, dtype=np.int64)[s["object_index"][keep].astype(np.int64)]
            )
            for k, src in (
                ("pos", "wrist_pos"),
                ("quat", "wrist_quat"),
                ("q", "q"),
                ("success", "success"),
                ("robust", "robust"),
                ("reason", "reason"),
            ):
                cols[k].append(s[src][keep])
    G = sum(len(x) for x in cols["hand_index"])
    T = np.tile(np.eye(4), (G, 1, 1))
    if G:
        quat = np.concatenate(cols["quat"]).astype(np.float64)
        T[:, :3, :3] = np.stack([quat_wxyz_to_matrix(qq) for qq in quat])
        T[:, :3, 3] = np.concatenate(cols["pos"]).astype(np.float64)
    cat = {k: (np.concatenate(v) if v and G else np.zeros(0)) for k, v in cols.items()}
    return GraspSet(
        hands=tuple(hands),
        object_ids=np.array(obj_ids, dtype=str),
        points=np.stack(points) if points else np.zeros((0, 0, 3), np.float32),
        hand_index=cat["hand_index"].astype(np.int64),
        object_index=cat["object_index"].astype(np.int64),
        T_object_wrist=T,
        q=cat["q"].astype(np.float64).reshape(G, -1) if G else np.zeros((0, 0)),
        success=cat["success"].astype(bool),
        robust=cat["robust"].astype(np.int8),
        reason=cat["reason"].astype(np.uint8),
    )
