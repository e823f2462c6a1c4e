"""The on-disk data set: a folder with a manifest and atomic, compressed shards.

::

    DATA_DIR/
      manifest.json          config, package versions, seeds, hands (name, URDF hash, DoF, joints), counts
      shards/shard-00007.npz one block of objects, all hands: every attempted grasp with its hold result

A shard holds, for its ``n`` objects and ``G`` grasp attempts:

=================  ==============  ==============================================================
key                shape, dtype    meaning
=================  ==============  ==============================================================
object_ids         (n,) str        ids from which the objects are rebuilt (``procedural:mug:17``)
object_scales      (n,) float32
points             (n, P, 3) f16   the object's surface point cloud (object frame), stored once
hand_index         (G,) int8       index into ``manifest["hands"]`` (int16 in a set of more than 128 hands)
object_index       (G,) int16      index into this shard's objects
wrist_pos          (G, 3) float32  T_object_wrist translation
wrist_quat         (G, 4) float32  T_object_wrist rotation, wxyz
q                  (G, 24) float32 independent DoF, zero-padded beyond the hand's DoF
success            (G,) bool       strict (or the run's protocol) hold test passed
reason             (G,) uint8      index into ``REASONS``
translation        (G, 6) float16  max object translation per pull direction (m), NaN if not run
rotation           (G, 6) float16  max rotation per direction (deg)
penetration        (G,) float16    m, at the placed pose
robust             (G,) int8       perturbed replay: 1 passed, 0 failed, -1 not run
margin             (G,) float16    1 - worst pull motion / limit of a stable grasp, NaN otherwise (*)
tried              (G,) int8       pre-shapes closed and tested for this proposal (*)
anchors            (G,) int8       the kept grasp passed the set's ``anchor_checks``: 1, 0; -1 not asked (**)
seconds            (2,) float64    the shard's wall and CPU seconds
=================  ==============  ==============================================================

(*) since the best-of-N generator; shards without them read as NaN and 1.
(**) since anchor checks (``SynthConfig.anchor_checks``); shards without it read as -1.

Shards are written to a temporary name and renamed, so a crash never leaves half a shard; a resumed run
skips the shards that exist.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from .._io import atomic_write
from .._versions import warn_on_version_drift
from ..errors import DataError

SCHEMA_VERSION = 1
Q_PAD = 24
REASONS = ("ok", "penetration", "self_collision", "no_contact", "slip", "dropped", "unstable")
REASON_CODE = {r: i for i, r in enumerate(REASONS)}

GRASP_KEYS = (
    "hand_index",
    "object_index",
    "wrist_pos",
    "wrist_quat",
    "q",
    "success",
    "reason",
    "translation",
    "rotation",
    "penetration",
    "robust",
)


CHOICE_KEYS = ("margin", "tried", "anchors")
"""Per-grasp columns of the best-of-N generator (absent from older shards)."""


def shard_name(index: int) -> str:
    return f"shard-{index:05d}.npz"


def write_shard(path: Path, arrays: dict[str, np.ndarray]) -> None:
    atomic_write(path, lambda f: np.savez_compressed(f, allow_pickle=False, **arrays))


def read_shard(path: Path) -> dict[str, np.ndarray]:
    try:
        with np.load(path, allow_pickle=False) as z:
            return {k: z[k] for k in z.files}
    except Exception as e:
        raise DataError(
            f"cannot read shard ({e})", source=path, fix="delete it and resume the synthesis"
        ) from None


def write_manifest(data_dir: Path, manifest: dict[str, Any]) -> None:
    text = json.dumps(manifest, indent=2, sort_keys=False)
    atomic_write(data_dir / "manifest.json", lambda f: f.write(text.encode()))


def read_manifest(data_dir: Path, *, check_versions: bool = True) -> dict[str, Any]:
    """The data set's manifest; warns (:class:`~machagrasp.errors.VersionDriftWarning`) when it was made with
    other versions of a mesh- or verdict-making package than those installed."""
    path = Path(data_dir) / "manifest.json"
    if not path.is_file():
        raise DataError(
            "no manifest.json: not a MachaGrasp data set",
            source=data_dir,
            fix="point --data at a folder written by `machagrasp synth`",
        )
    try:
        manifest = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise DataError(f"unreadable manifest ({e})", source=path) from None
    if manifest.get("schema_version") != SCHEMA_VERSION:
        raise DataError(
            f"schema version {manifest.get('schema_version')}, this MachaGrasp reads {SCHEMA_VERSION}",
            source=path,
            fix="regenerate the data set with this version",
        )
    if check_versions:
        warn_on_version_drift(manifest.get("versions", {}), path)
    return manifest


def strict_label_version(manifest: dict[str, Any], source: Path, *, fix: str) -> int:
    """The strict version that labelled the data set of ``manifest`` (1 where none is recorded), or a
    :class:`~machagrasp.errors.DataError` with ``fix`` if the current strict test would give other labels.

    A label of an earlier strict version is accepted where that version differs from the current one only on
    prismatic joints and none of the set's hands has one (:func:`~machagrasp.sim.strict_label_holds`): the
    compiled scenes are the same, and so is every verdict. A set labelled by another protocol than strict is
    not checked here."""
    from ..hand import load_hand
    from ..sim import PROTOCOL_VERSIONS, has_prismatic, strict_label_holds

    version = int(manifest.get("protocol_version", 1))
    if (
        manifest.get("config", {}).get("protocol", "strict") != "strict"
        or version == PROTOCOL_VERSIONS["strict"]
    ):
        return version
    sliding = [h["name"] for h in manifest["hands"] if has_prismatic(load_hand(_hand_file(h)))]
    if not strict_label_holds(version, bool(sliding)):
        why = f" and its hands {sliding} have prismatic joints, which" if sliding else ", which"
        raise DataError(
            f"the data set was labelled by strict/{version}{why} strict/{PROTOCOL_VERSIONS['strict']} "
            "tests otherwise",
            source=source,
            fix=fix,
        )
    return version


def _hand_file(entry: dict[str, Any]) -> str:
    """Where a manifest's hand entry loads from: its recorded source, or its spec (a bundled hand's name)
    where the set was made in another checkout."""
    return entry["source"] if Path(entry["source"]).is_file() else entry["spec"]


def list_shards(data_dir: Path) -> list[Path]:
    return sorted((Path(data_dir) / "shards").glob("shard-*.npz"))
