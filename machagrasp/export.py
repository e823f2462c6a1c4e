"""Taking grasps away: a grasp as JSON, a MuJoCo MJCF scene with a keyframe at each grasp, a gallery as
``.npz``, a Python snippet that reproduces a grasp with the public API, and a hand's overrides as
``<stem>.hand.toml``.

The viewer (``app/``) and ``machagrasp predict --export DIR`` both call these; nothing here draws.

A :class:`Grasp` is one (hand, object, wrist pose, articulation) with its hold-test result, if it was tested.
Formats (every number in SI units, quaternions ``wxyz``, ``T_object_wrist`` the wrist's pose in the object
frame, whose origin is the object's surface centroid):

- **JSON** (:func:`grasp_record`): ``q`` by joint name (the independent DoF) and every movable joint's value
  (mimic followers derived), ``T_object_wrist`` as a matrix and as position + quaternion, the hand's name and
  physics hash, the object id, and the hold result with its ``protocol`` and ``protocol_version``.
- **MJCF** (:func:`mjcf_scene`): the hold test's own scene (:func:`machagrasp.sim.build_scene`: the hand welded
  to a mocap body, position actuators, the object as a free body of convex parts), written by MuJoCo's
  ``MjSpec.to_xml`` with every mesh inline, so the one file opens in ``python -m mujoco.viewer``; one keyframe
  per grasp (``qpos``: the hand root at the wrist pose, the joints at ``q``, the object at rest; ``mpos`` /
  ``mquat``: the wrist pose; ``ctrl``: ``q``). Gravity is off, as in the strict test.
- **Gallery** (:func:`gallery_npz`): one row per grasp, in the order given (rank order), plain arrays only.
"""

from __future__ import annotations

import io
import json
import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import __version__
from ._io import atomic_write, atomic_write_text, jsonable
from .errors import ArrayShapeError, ConfigError, HandConfigError
from .hand import HandConfig, HandModel, config_path_for
from .objects import ObjectModel
from .sim import HoldResult, Scene, SimConfig, pose_to_wxyz, scene_and_spec
from .sim import hold_margin as hold_margin

GRASP_FORMAT = "machagrasp.grasp"
GRASP_FORMAT_VERSION = 1
GALLERY_FORMAT = "machagrasp.gallery"
GALLERY_FORMAT_VERSION = 1
FRAMES_NOTE = (
    "T_object_wrist: the wrist (the URDF's root link) in the object frame, whose origin is the object's "
    "surface centroid; metres, radians, quaternions wxyz"
)


@dataclass(frozen=True, eq=False)
class Grasp:
    """One grasp: a hand at a wrist pose around an object with an articulation, and its hold test if run
    (``T_object_wrist`` and ``q`` are stored as float64 copies)."""

    hand: HandModel
    obj: ObjectModel
    T_object_wrist: np.ndarray
    """(4, 4) the wrist's pose in the object frame."""
    q: np.ndarray
    """(D,) the independent DoF, in ``hand.dof_names`` order."""
    result: HoldResult | None = None
    """The hold test of exactly this (T, q), or ``None`` when it was not tested."""
    margin: float = float("nan")
    """``1 - max(motion / limit)`` over the pulls of a passed test (see :func:`hold_margin`); NaN otherwise."""
    amplitudes: np.ndarray | None = None
    """(K,) the eigengrasp amplitudes behind ``q``, when a model made it."""
    model: str | None = None
    """The model's name (``KAL`` ...) when ``q`` is its prediction at ``T_object_wrist``; ``None`` when the
    articulation was set by hand (amplitude sliders)."""
    extra: dict[str, Any] = field(default_factory=dict)
    """Anything else to record in the JSON (e.g. the proposal it came from)."""

    def __post_init__(self) -> None:
        T = np.array(self.T_object_wrist, dtype=np.float64)
        q = np.array(self.q, dtype=np.float64)
        if T.shape != (4, 4) or not np.all(np.isfinite(T)):
            raise ArrayShapeError(f"T_object_wrist must be a finite (4, 4) transform, got shape {T.shape}")
        if q.shape != (self.hand.dof,) or not np.all(np.isfinite(q)):
            raise ArrayShapeError(
                f"q has shape {q.shape}, the hand {self.hand.name!r} has {self.hand.dof} DoF",
                fix=f"one finite value per independent joint, in the order {', '.join(self.hand.dof_names)}",
            )
        object.__setattr__(self, "T_object_wrist", T)
        object.__setattr__(self, "q", q)

    @property
    def tested(self) -> bool:
        return self.result is not None

    @property
    def success(self) -> bool:
        return self.result is not None and self.result.success


# -----------------------------------------------------------------------------------------------------
# Ranking
# -----------------------------------------------------------------------------------------------------
def rank(grasps: Sequence[Grasp]) -> list[Grasp]:
    """Best first: passed grasps by margin (widest first; NaN margins after the numbers), then failed ones by
    contact count, then untested ones; ties keep their order."""

    def key(g: Grasp) -> tuple[int, float]:
        if g.result is None:
            return (3, 0.0)
        if g.result.success:
            return (0, -g.margin) if math.isfinite(g.margin) else (1, 0.0)
        return (2, -float(g.result.contact_count))

    return sorted(grasps, key=key)


# -----------------------------------------------------------------------------------------------------
# JSON
# -----------------------------------------------------------------------------------------------------
def hand_record(hand: HandModel) -> dict[str, Any]:
    """The hand's identity: name, ``<robot name>``, physics hash (``urdf_hash``) and DoF order."""
    return {
        "name": hand.name,
        "robot_name": hand.robot_name,
        "urdf_hash": hand.urdf_hash,
        "dof_names": list(hand.dof_names),
    }


def object_record(obj: ObjectModel) -> dict[str, Any]:
    """The object's identity: its id (``procedural:...``, ``mesh:...``, ``upload:<sha1>``) and name."""
    return {"object_id": obj.object_id, "name": obj.name}


def hold_record(result: HoldResult | None, margin: float = float("nan")) -> dict[str, Any] | None:
    """The hold result as plain values (NaN -> ``None``), without the recorded trajectory."""
    if result is None:
        return None
    return jsonable(
        {
            "success": result.success,
            "reason": result.reason,
            "protocol": result.protocol,
            "protocol_version": result.protocol_version,
            "margin": margin,
            "translation_m": result.translation,
            "rotation_deg": result.rotation_deg,
            "penetration_m": result.penetration,
            "self_penetration_m": result.self_penetration,
            "contact_count": result.contact_count,
            "failed_direction": result.failed_direction,
            "settled_q": result.settled_q,
            "steps": result.steps,
        }
    )


def pose_record(T: np.ndarray) -> dict[str, Any]:
    """A (4, 4) transform as ``{"matrix", "position", "quat_wxyz"}``."""
    position, quat = pose_to_wxyz(np.asarray(T, dtype=np.float64))
    return {"matrix": np.asarray(T).tolist(), "position": position.tolist(), "quat_wxyz": quat.tolist()}


def grasp_record(grasp: Grasp, *, checkpoint: str | Path | None = None) -> dict[str, Any]:
    """The grasp as a JSON-ready dict (see the module docstring); ``checkpoint``: the model file, if any."""
    hand = grasp.hand
    return jsonable(
        {
            "format": GRASP_FORMAT,
            "format_version": GRASP_FORMAT_VERSION,
            "machagrasp_version": __version__,
            "frames": FRAMES_NOTE,
            "hand": hand_record(hand),
            "object": object_record(grasp.obj),
            "T_object_wrist": pose_record(grasp.T_object_wrist),
            "q": {n: float(v) for n, v in zip(hand.dof_names, grasp.q, strict=True)},
            "joint_positions": {
                n: float(v) for n, v in zip(hand.movable_names, hand.movable_q(grasp.q), strict=True)
            },
            "amplitudes": None if grasp.amplitudes is None else np.asarray(grasp.amplitudes),
            "model": grasp.model,
            "checkpoint": None if checkpoint is None else str(checkpoint),
            "hold": hold_record(grasp.result, grasp.margin),
            **({"extra": grasp.extra} if grasp.extra else {}),
        }
    )


def grasp_json(grasp: Grasp, *, checkpoint: str | Path | None = None) -> str:
    """:func:`grasp_record` as indented JSON text."""
    return json.dumps(grasp_record(grasp, checkpoint=checkpoint), indent=2) + "\n"


# -----------------------------------------------------------------------------------------------------
# MJCF
# -----------------------------------------------------------------------------------------------------
def keyframe(scene: Scene, grasp: Grasp) -> dict[str, list[float]]:
    """The keyframe of ``grasp`` in ``scene``: ``qpos`` (hand root at the wrist pose, joints at q, mimic
    followers derived, object at rest), ``mpos`` / ``mquat`` (the wrist mocap) and ``ctrl`` (q)."""
    scene.reset()
    scene.set_wrist(grasp.T_object_wrist)
    scene.set_hand_q(grasp.q)
    position, quat = pose_to_wxyz(grasp.T_object_wrist)
    return {
        "qpos": scene.data.qpos.tolist(),
        "mpos": position.tolist(),
        "mquat": quat.tolist(),
        "ctrl": np.clip(grasp.q, grasp.hand.lower, grasp.hand.upper).tolist(),
    }


def mjcf_scene(grasps: Grasp | Sequence[Grasp], config: SimConfig | None = None) -> str:
    """A self-contained MJCF scene (meshes inline) of the grasps' hand and object, with one keyframe per grasp
    (``grasp`` for a single one, else ``grasp_0``, ``grasp_1`` ... in the order given).

    Raises:
        ConfigError: no grasp, or grasps of different hands or objects.
        SimulationError: the scene cannot be built.
    """
    items = [grasps] if isinstance(grasps, Grasp) else list(grasps)
    if not items:
        raise ConfigError("no grasp to export", fix="export at least one grasp")
    hand, obj = items[0].hand, items[0].obj
    if any(g.hand.urdf_hash != hand.urdf_hash or g.obj.object_id != obj.object_id for g in items):
        raise ConfigError("the grasps of one MJCF scene must share their hand and object")
    scene, spec = scene_and_spec(hand, obj, (config or SimConfig()).strict)
    spec.modelname = f"{hand.name}__{obj.name}"
    root = ET.fromstring(spec.to_xml())
    # MjSpec.to_xml writes 6 significant digits; the keyframes are written here with every digit (repr), so
    # that a keyframe's qpos reads back as the exported q exactly.
    frames = ET.SubElement(root, "keyframe")
    for i, g in enumerate(items):
        values = {k: " ".join(repr(float(x)) for x in v) for k, v in keyframe(scene, g).items()}
        values["name"] = "grasp" if len(items) == 1 else f"grasp_{i}"
        ET.SubElement(frames, "key", values)
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"


# -----------------------------------------------------------------------------------------------------
# Gallery (.npz)
# -----------------------------------------------------------------------------------------------------
def gallery_arrays(grasps: Sequence[Grasp]) -> dict[str, np.ndarray]:
    """The grasps (one hand, one object) as plain arrays, one row each in the order given.

    Keys: ``T_object_wrist`` (N, 4, 4), ``q`` (N, D), ``amplitudes`` (N, K; NaN rows where unknown), ``tested``,
    ``success`` (N,) bool, ``margin``, ``penetration_m`` (N,), ``translation_m``, ``rotation_deg`` (N, 6; NaN
    where not measured), ``contacts``, ``protocol_version`` (N,) int (-1 untested), ``reason``, ``protocol``,
    ``model`` (N,) str, ``probability`` (N,: a success score's P(hold), NaN where none), ``epsilon`` (N,: the
    Ferrari–Canny ε that ranked it, NaN where none) and ``generator`` (N,
    str: the candidate generator that proposed it, "" where none), ``dof_names`` (D,) str, and the scalars
    ``hand``, ``urdf_hash``, ``object_id``, ``format``, ``format_version``.

    Raises:
        ConfigError: no grasp, or grasps of different hands or objects.
    """
    if not grasps:
        raise ConfigError("the gallery is empty", fix="fill it first")
    hand, obj = grasps[0].hand, grasps[0].obj
    if any(g.hand.urdf_hash != hand.urdf_hash or g.obj.object_id != obj.object_id for g in grasps):
        raise ConfigError("a gallery holds grasps of one hand and one object")
    K = max((len(g.amplitudes) for g in grasps if g.amplitudes is not None), default=0)
    amps = np.full((len(grasps), K), np.nan)
    for i, g in enumerate(grasps):
        if g.amplitudes is not None:
            amps[i, : len(g.amplitudes)] = g.amplitudes

    def motion(g: Grasp, name: str) -> np.ndarray:
        out = np.full(6, np.nan)
        if g.result is not None:
            v = np.asarray(getattr(g.result, name), dtype=np.float64)[:6]
            out[: len(v)] = v
        return out

    res = [g.result for g in grasps]
    return {
        "T_object_wrist": np.stack([g.T_object_wrist for g in grasps]),
        "q": np.stack([g.q for g in grasps]),
        "amplitudes": amps,
        "tested": np.array([r is not None for r in res]),
        "success": np.array([g.success for g in grasps]),
        "margin": np.array([g.margin for g in grasps], dtype=np.float64),
        "penetration_m": np.array([np.nan if r is None else r.penetration for r in res]),
        "translation_m": np.stack([motion(g, "translation") for g in grasps]),
        "rotation_deg": np.stack([motion(g, "rotation_deg") for g in grasps]),
        "contacts": np.array([-1 if r is None else r.contact_count for r in res], dtype=np.int64),
        "protocol_version": np.array([-1 if r is None else r.protocol_version for r in res], dtype=np.int64),
        "reason": np.array(["untested" if r is None else r.reason for r in res]),
        "protocol": np.array(["" if r is None else r.protocol for r in res]),
        "model": np.array([g.model or "" for g in grasps]),
        "probability": np.array([float(g.extra.get("probability", np.nan)) for g in grasps]),
        "epsilon": np.array([float(g.extra.get("epsilon", np.nan)) for g in grasps]),
        "generator": np.array([str(g.extra.get("generator", "")) for g in grasps]),
        "dof_names": np.array(hand.dof_names),
        "hand": np.array(hand.name),
        "urdf_hash": np.array(hand.urdf_hash),
        "object_id": np.array(obj.object_id),
        "format": np.array(GALLERY_FORMAT),
        "format_version": np.array(GALLERY_FORMAT_VERSION),
    }


def gallery_npz(grasps: Sequence[Grasp]) -> bytes:
    """:func:`gallery_arrays` as the bytes of a compressed ``.npz`` (``np.load`` reads it without pickle)."""
    buf = io.BytesIO()
    np.savez_compressed(buf, **gallery_arrays(grasps))  # type: ignore[arg-type]
    return buf.getvalue()


# -----------------------------------------------------------------------------------------------------
# Python snippet
# -----------------------------------------------------------------------------------------------------
def _array_literal(a: np.ndarray) -> str:
    """A nested-list literal whose floats read back bit for bit (``repr``)."""
    return repr(np.asarray(a, dtype=np.float64).tolist())


def python_snippet(
    grasp: Grasp,
    *,
    hand_ref: str,
    object_ref: str,
    checkpoint: str | Path | None = None,
    protocol: str | None = None,
) -> str:
    """A runnable script that rebuilds ``grasp`` with the public API: loads the hand (``hand_ref``: a bundled
    name or a URDF path) and the object (``object_ref``: a demo name, a mesh path or an object id), sets the
    exported ``T_object_wrist`` and ``q`` (exact), re-predicts ``q`` with ``checkpoint`` when the grasp is a
    model's prediction, and runs the hold test (``protocol``: the grasp's own, else ``strict``)."""
    r = grasp.result
    proto = protocol or (r.protocol if r is not None else "strict")
    lines = [
        f'"""{grasp.hand.name} on {grasp.obj.name}: one grasp exported by MachaGrasp {__version__}."""',
        "import numpy as np",
        "",
        "from machagrasp.hand import load_hand",
        "from machagrasp.objects import load_object",
        "from machagrasp.sim import HoldTester",
        "",
        f"hand = load_hand({hand_ref!r})",
        f"obj = load_object({object_ref!r})",
        "# the wrist's pose in the object frame (origin: the object's surface centroid; metres)",
        f"T_object_wrist = np.array({_array_literal(grasp.T_object_wrist)})",
        f"q = np.array({_array_literal(grasp.q)})  # radians, in the order of hand.dof_names",
        "assert hand.dof_names == " + repr(tuple(grasp.hand.dof_names)),
    ]
    if "probability" in grasp.extra:  # chosen by a success score among candidates: predict does not remake it
        lines += [
            "",
            f"# chosen by {grasp.model or 'the'} success score (P(hold) {float(grasp.extra['probability']):.2f}) among "
            f"the candidates of MachaGrasp.best; re-rank with model.best(hand, obj)",
        ]
    elif "epsilon" in grasp.extra:  # chosen by ε among the candidates of a checkpoint's network
        lines += [
            "",
            f"# chosen by Ferrari–Canny ε ({float(grasp.extra['epsilon']):.3f}) among the candidates of "
            f"MachaGrasp.best with {grasp.model or 'the checkpoint'}; re-rank with model.best(hand, obj)",
        ]
    elif grasp.model is not None and checkpoint is not None:
        lines += [
            "",
            "from machagrasp.predict import MachaGrasp",
            "",
            f"model = MachaGrasp.from_checkpoint({str(checkpoint)!r})  # {grasp.model}",
            "predicted = model.predict(hand, obj, T_object_wrist).q[0]",
            'print("largest difference to the exported q (rad):", float(np.abs(predicted - q).max()))',
        ]
    verdict = (
        f"exported: success={r.success}, reason={r.reason!r}" if r is not None else "not tested on export"
    )
    lines += [
        "",
        f"result = HoldTester(hand, obj).run(T_object_wrist, q, protocol={proto!r})",
        f"print(result.success, result.reason)  # {verdict}",
    ]
    return "\n".join(lines) + "\n"


# -----------------------------------------------------------------------------------------------------
# Hand overrides (.hand.toml)
# -----------------------------------------------------------------------------------------------------
def _toml_key(key: str) -> str:
    bare = key and all(c.isascii() and (c.isalnum() or c in "_-") for c in key)
    return key if bare else json.dumps(key)


def _toml_number(value: float, where: str) -> str:
    if not math.isfinite(value):
        raise HandConfigError(f"{where} must be a finite number, got {value}", element=where)
    return repr(float(value))


_EDITED_FIELDS = ("palm_link", "fingertips", "lock", "closing", "source")


def _other_fields(config: HandConfig) -> dict[str, Any]:
    """Fields of a (newer) :class:`HandConfig` beyond the four written by name, that are set."""
    import dataclasses

    out = {}
    for f in dataclasses.fields(config):
        v = getattr(config, f.name)
        if (
            f.name not in _EDITED_FIELDS
            and v is not None
            and not (isinstance(v, tuple | list | dict) and not v)
        ):
            out[f.name] = v
    return out


def _toml_value(value: Any, where: str) -> str:
    """A TOML value: a string, a bool, a number or an array of them."""
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float | np.integer | np.floating):
        return str(int(value)) if isinstance(value, int | np.integer) else _toml_number(float(value), where)
    if isinstance(value, tuple | list | np.ndarray):
        return "[" + ", ".join(_toml_value(v, where) for v in np.asarray(value).tolist()) + "]"
    raise HandConfigError(f"cannot write {where} = {value!r} as TOML", element=where)


def hand_config_toml(config: HandConfig) -> str:
    """The overrides of ``config`` as a ``<stem>.hand.toml`` text that :meth:`HandConfig.load` reads back to the
    same config (empty overrides give a file with comments only)."""
    out = [
        "# MachaGrasp hand overrides (machagrasp/hand/_config.py); the automatic analysis stays the check."
    ]
    if config.palm_link is not None:
        out.append(f"palm_link = {json.dumps(config.palm_link)}")
    if config.fingertips:
        out.append("fingertips = [" + ", ".join(json.dumps(t) for t in config.fingertips) + "]")
    out += [f"{_toml_key(k)} = {_toml_value(v, k)}" for k, v in _other_fields(config).items()]
    if config.lock:
        out += ["", "[lock]"]
        out += [f"{_toml_key(k)} = {_toml_number(v, f'lock.{k}')}" for k, v in config.lock.items()]
    if config.closing:
        out += ["", "[closing]  # +1 closes towards the upper limit, -1 towards the lower, 0 = spread (held)"]
        out += [f"{_toml_key(k)} = {int(v)}" for k, v in config.closing.items()]
    return "\n".join(out) + "\n"


def hand_config_path(urdf_path: str | Path) -> Path:
    """Where :func:`machagrasp.hand.load_hand` looks for a URDF's overrides: ``<stem>.hand.toml`` beside it."""
    return config_path_for(Path(urdf_path))


def save_hand_config(urdf_path: str | Path, config: HandConfig) -> Path:
    """Write ``config`` as ``<stem>.hand.toml`` next to the URDF (atomically); returns the path."""
    path = hand_config_path(urdf_path)
    atomic_write_text(path, hand_config_toml(config))
    return path


# -----------------------------------------------------------------------------------------------------
# Everything at once (``machagrasp predict --export DIR``)
# -----------------------------------------------------------------------------------------------------
def write_exports(
    directory: str | Path,
    grasps: Sequence[Grasp],
    *,
    hand_ref: str,
    object_ref: str,
    checkpoint: str | Path | None = None,
    ranked: bool = False,
) -> dict[str, Path]:
    """Write the grasps, best first, into ``directory``: ``grasp.json`` and ``grasp.py`` (the best one),
    ``scene.xml`` (a keyframe per grasp, ``grasp_0`` the best; ``grasp`` when there is one), ``gallery.npz``
    (all). Best first is by the hold test (:func:`rank`), or, with ``ranked``, the order given (e.g. a
    success score's). Returns ``{"json", "python", "mjcf", "gallery"}`` -> path."""
    ranked_grasps = list(grasps) if ranked else rank(grasps)
    if not ranked_grasps:
        raise ConfigError("no grasp to export", fix="predict at least one grasp")
    out = Path(directory)
    paths = {
        "json": out / "grasp.json",
        "python": out / "grasp.py",
        "mjcf": out / "scene.xml",
        "gallery": out / "gallery.npz",
    }
    best = ranked_grasps[0]
    atomic_write_text(paths["json"], grasp_json(best, checkpoint=checkpoint))
    atomic_write_text(
        paths["python"], python_snippet(best, hand_ref=hand_ref, object_ref=object_ref, checkpoint=checkpoint)
    )
    atomic_write_text(paths["mjcf"], mjcf_scene(ranked_grasps if len(ranked_grasps) > 1 else best))
    data = gallery_npz(ranked_grasps)
    atomic_write(paths["gallery"], lambda f: f.write(data))
    return paths
