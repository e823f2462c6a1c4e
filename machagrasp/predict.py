"""Inference: ``MachaGrasp.from_checkpoint(path).predict(hand, object, T_object_wrist)`` (the command,
``machagrasp predict``, is :mod:`machagrasp._predict_cli`).

Per-hand results (morphology embedding ``m`` and eigengrasps ``E``) and per-object features ``f_obj`` are
cached, so repeated predictions for new wrist poses run only the amplitude predictor.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from .checkpoint import load_checkpoint, read_meta
from .decode import DecodeMode as DecodeMode
from .errors import ConfigError, ObjectError
from .hand import HandModel, hand_batch
from .model import MachaGraspNet, ModelConfig, MorphologyOutput, decode
from .objects import ObjectModel
from .paths import static_assets

REFINE_POINTS = 4096
"""Surface points of an ObjectModel used by the contact refinement."""


@dataclass(frozen=True)
class Prediction:
    q: np.ndarray
    """(B, D) articulation (independent DoF, URDF order), clipped to the joint limits."""
    amplitudes: np.ndarray
    """(B, K) eigengrasp amplitudes (zero for k >= DoF)."""
    joint_names: tuple[str, ...]
    T_object_wrist: np.ndarray
    """(B, 4, 4) the wrist poses predicted for."""


@dataclass(frozen=True)
class Hypotheses:
    q: np.ndarray
    """(B, H, D) each hypothesis's articulation (decoded, within the joint limits)."""
    amplitudes: np.ndarray
    """(B, H, K) their eigengrasp amplitudes."""
    joint_names: tuple[str, ...]
    T_object_wrist: np.ndarray
    """(B, 4, 4) the wrist poses."""


def checkpoints_dir() -> Path:
    return static_assets() / "checkpoints"


def trained_on(checkpoint: Path, hand: HandModel) -> bool:
    """Whether ``checkpoint`` was trained on this exact URDF (its metadata lists every URDF hash it used)."""
    return checkpoint.is_file() and meta_lists(read_meta(checkpoint), hand)


def meta_lists(meta: dict[str, Any], hand: HandModel) -> bool:
    """Whether a checkpoint's metadata lists this exact URDF among the hands it was trained on."""
    return hand.urdf_hash in meta.get("hand_hashes", [])


ZERO_SHOT = "anyhand_kal_canonical"
"""The checkpoint for a hand that no other shipped checkpoint was trained on: the one trained on the most hands
(the three training hands and the any-hand set's procedural ones), with canonical joint signs, so that its
articulation does not depend on how the URDF writes its joints."""


def default_checkpoints(hand: HandModel) -> tuple[Path, Path, str]:
    """(main checkpoint, compare checkpoint, label) for a hand, chosen by its URDF hash: its own fine-tuned
    KAL/MSE pair where one ships and was trained on this URDF; else the base pair where that was; else the
    any-hand checkpoint (:data:`ZERO_SHOT`) beside the base KAL: trained on the hand if it is one of its
    procedural hands, zero-shot otherwise."""
    d = checkpoints_dir()
    own = (d / f"{hand.name}_kal.safetensors", d / f"{hand.name}_mse.safetensors")
    if own[1].is_file() and trained_on(own[0], hand):
        return own[0], own[1], f"fine-tuned on {hand.name}"
    kal, mse = d / "kal.safetensors", d / "mse.safetensors"
    if trained_on(kal, hand):
        return kal, mse, "trained on this hand"
    zero_shot = d / f"{ZERO_SHOT}.safetensors"
    if trained_on(zero_shot, hand):  # one of the any-hand set's procedural hands
        return zero_shot, kal, "trained on this hand (the any-hand checkpoint)"
    if zero_shot.is_file():
        return zero_shot, kal, "zero-shot (not trained on this hand): the any-hand checkpoint"
    return kal, mse, "zero-shot (not trained on this hand)"


def default_best_checkpoint(hand: HandModel) -> tuple[Path, str]:
    """(checkpoint, why) that :meth:`MachaGrasp.best` uses for a hand by default: a scored checkpoint trained
    on this URDF (ranked by its score); else the any-hand checkpoint (:data:`ZERO_SHOT`), whose candidates are
    ranked by ε, because no score was trained on the hand (the model card's zero-shot selection: ε ranks as
    well or better there, and the score is not calibrated)."""
    scored = default_scored_checkpoints(hand)[0]
    if trained_on(scored, hand):
        return scored, "the hand's default scored checkpoint, ranked by its success score"
    zero_shot = checkpoints_dir() / f"{ZERO_SHOT}.safetensors"
    if zero_shot.is_file():
        return (
            zero_shot,
            "zero-shot (no score was trained on this hand): the any-hand checkpoint, ranked by ε",
        )
    return scored, "zero-shot (no score was trained on this hand): ranked by ε"


def default_scored_checkpoints(hand: HandModel) -> tuple[Path, Path]:
    """(KAL, MSE) checkpoints with several hypotheses and a success score, for :meth:`MachaGrasp.best`: the
    hand's own fine-tuned pair where one ships and was trained on this URDF, else the base pair."""
    d = checkpoints_dir()
    own = (d / f"{hand.name}_kal_select.safetensors", d / f"{hand.name}_mse_select.safetensors")
    if own[1].is_file() and trained_on(own[0], hand):
        return own
    return d / "kal_select.safetensors", d / "mse_select.safetensors"


class MachaGrasp:
    """A trained MachaGrasp model with per-hand and per-object caches. Not thread-safe (use one per thread
    or guard calls with a lock)."""

    def __init__(self, net: MachaGraspNet, meta: dict[str, Any], name: str | None = None) -> None:
        self.net = net.eval()
        self.meta = meta
        self.name = name or meta.get("name", "model")
        self.n_points = int(meta.get("n_points", 1024))
        self.decode_margin = float(meta.get("decode_margin", 0.0))
        """Fraction of each flex joint's range the decoded q is opened by (calibrated on validation data)."""
        self.refine = bool(meta.get("refine", False))
        """Move fingers onto the object's point cloud (:mod:`machagrasp.refine`) after decoding."""
        self.refine_depth = tuple(meta.get("refine_depth", (0.0, 0.002)))
        """(min_depth, tolerance) in m of the refinement: the band of point depth a finger settles in."""
        self.per_hand: dict[str, DecodeMode] = {
            h: DecodeMode(**v) for h, v in (meta.get("decode_per_hand") or {}).items()
        }
        """URDF hash -> the decode mode calibrated for that hand; other hands use the attributes above."""
        self._refiners: dict[tuple[str, float, float, float, bool], Any] = {}
        self._hands: OrderedDict[str, tuple[MorphologyOutput, torch.Tensor, torch.Tensor]] = OrderedDict()
        self._objects: OrderedDict[str, torch.Tensor] = OrderedDict()
        self._clouds: OrderedDict[str, Any] = OrderedDict()
        """Object id or point-cloud hash -> the refinement's indexed cloud (refine.ObjectCloud)."""

    @classmethod
    def from_checkpoint(cls, path: Path | str, name: str | None = None) -> MachaGrasp:
        net, meta = load_checkpoint(path)
        return cls(net, meta, name)

    @classmethod
    def untrained(
        cls, config: ModelConfig | None = None, name: str = "untrained", seed: int = 0
    ) -> MachaGrasp:
        """A randomly initialised model (for tests of wiring, not for grasps)."""
        torch.manual_seed(seed)
        return cls(MachaGraspNet(config or ModelConfig.cpu()), {"name": name, "n_points": 1024}, name)

    # ------------------------------------------------------------------------------------------------
    @torch.no_grad()
    def encode_hand(self, hand: HandModel) -> tuple[MorphologyOutput, torch.Tensor, torch.Tensor]:
        """(morphology output, lower (1, D_max), upper (1, D_max)); cached per URDF hash."""
        key = hand.urdf_hash + repr(sorted(hand.config.lock.items()))
        if key not in self._hands:
            d_max = self.net.cfg.morphology.d_max
            if hand.dof > d_max:
                raise ConfigError(
                    f"{hand.name} has {hand.dof} DoF; this model handles at most {d_max}",
                    fix="lock joints in a .hand.toml config or use a model with a larger d_max",
                )
            b = hand_batch([hand], d_max)
            morph = self.net.encode_hand(b.tokens, b.pad_mask, b.spd, b.anc, b.dof_index, b.dof, b.signs)
            _remember(self._hands, key, (morph, b.lower, b.upper), 16)
        return self._hands[key]

    def object_points(self, obj: ObjectModel | np.ndarray) -> tuple[str, np.ndarray]:
        if isinstance(obj, ObjectModel):
            pts, _ = obj.sample_surface(self.n_points, seed=0)
            return obj.object_id, pts
        pts = np.asarray(obj, dtype=np.float32)
        if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) < 128:
            raise ObjectError(
                f"a point cloud must be (N >= 128, 3), got {pts.shape}",
                fix="pass an ObjectModel or an (N, 3) array in metres",
            )
        if not np.all(np.isfinite(pts)):
            raise ObjectError("the point cloud holds NaN or inf", fix="drop invalid points")
        centre = pts.mean(axis=0)
        if np.linalg.norm(centre) > 0.005:
            raise ObjectError(
                f"the point cloud's centroid is {np.linalg.norm(centre) * 100:.1f} cm from the "
                "origin; the object frame has its origin at the centroid",
                fix="subtract the centroid from the points and express the wrist pose in that frame",
            )
        if np.max(np.ptp(pts, axis=0)) > 1.0:
            raise ObjectError(
                "the point cloud is over 1 m across: probably millimetres", fix="scale it by 0.001"
            )
        rng = np.random.default_rng(0)
        if len(pts) != self.n_points:
            pts = pts[rng.choice(len(pts), self.n_points, replace=len(pts) < self.n_points)]
        return hashlib.sha1(pts.tobytes()).hexdigest(), pts

    def _points_for(self, obj: ObjectModel | np.ndarray) -> torch.Tensor | None:
        """(1, N, 3) the object's cloud, for a model that sees it in the wrist frame; else None."""
        if not self.net.uses_local_points:
            return None
        return torch.from_numpy(np.ascontiguousarray(self.object_points(obj)[1]))[None].float()

    @torch.no_grad()
    def encode_object(self, obj: ObjectModel | np.ndarray) -> torch.Tensor:
        """f_obj (1, F); cached per object id (or point-cloud hash)."""
        key, pts = self.object_points(obj)
        if key not in self._objects:
            f_obj = self.net.encode_object(torch.from_numpy(np.ascontiguousarray(pts))[None].float())
            _remember(self._objects, key, f_obj, 64)
        return self._objects[key]

    def eigengrasps(self, hand: HandModel) -> np.ndarray:
        """(K, D) the hand's predicted eigengrasps."""
        morph, _, _ = self.encode_hand(hand)
        return morph.E[0, :, : hand.dof].numpy().copy()

    def decode_mode(self, hand: HandModel) -> DecodeMode:
        """The hand's calibrated decode mode, else the checkpoint-wide one."""
        if hand.urdf_hash in self.per_hand:
            return self.per_hand[hand.urdf_hash]
        return DecodeMode(self.decode_margin, self.refine, *self.refine_depth)

    def use_decode(self, mode: DecodeMode) -> None:
        """Decode every hand with ``mode``, ignoring the per-hand calibration (sweeps, benchmarks)."""
        self.decode_margin, self.refine = mode.margin, mode.refine
        self.refine_depth = (mode.min_depth, mode.tolerance)
        self.per_hand = {}

    def _finish(self, hand: HandModel, q: torch.Tensor, margin: float) -> np.ndarray:
        qn = q[:, : hand.dof].double().numpy()
        if margin:
            qn = qn - margin * (hand.upper - hand.lower) * hand.closing_direction
        # Joints above the palm (role "wrist", e.g. the real Shadow hand's WRJ1/2) are not articulation: the
        # wrist pose is an input, defined with them at mid-range (as in the proposals' pre-shape).
        wrist = hand.wrist_mask
        if wrist.any():
            qn[:, wrist] = hand.mid_q[wrist]
        return np.clip(qn, hand.lower, hand.upper)

    @torch.no_grad()
    def decode(self, hand: HandModel, amplitudes: np.ndarray) -> np.ndarray:
        """(B, K) amplitudes -> (B, D) q = sum_k a_k e_k (with the calibrated opening), clipped to limits."""
        morph, _, _ = self.encode_hand(hand)
        a = torch.as_tensor(np.atleast_2d(amplitudes), dtype=torch.float32)
        a = a * morph.eigengrasp_mask.float()
        return self._finish(hand, decode(a, morph.E), self.decode_mode(hand).margin)

    @property
    def n_hypotheses(self) -> int:
        """Articulations the network proposes per wrist pose (1 for the paper's model)."""
        return self.net.n_hypotheses

    @torch.no_grad()
    def amplitude_hypotheses(
        self, hand: HandModel, obj: ObjectModel | np.ndarray, T_object_wrist: np.ndarray
    ) -> np.ndarray:
        """(B, H, K) every hypothesis's eigengrasp amplitudes at wrist poses (4, 4) or (B, 4, 4); zero for
        k >= the hand's DoF."""
        T = _poses(T_object_wrist)
        morph, _, _ = self.encode_hand(hand)
        f_obj = self.encode_object(obj)
        t = torch.from_numpy(T[:, :3, 3]).float()
        R = torch.from_numpy(T[:, :3, :3]).float()
        a = self.net.predict_hypotheses(morph, f_obj, t, R, self._points_for(obj))
        return (a * morph.eigengrasp_mask.float()[:, None]).numpy().copy()

    @torch.no_grad()
    def hypotheses(
        self, hand: HandModel, obj: ObjectModel | np.ndarray, T_object_wrist: np.ndarray
    ) -> Hypotheses:
        """Every hypothesis's articulation at wrist poses ``T_object_wrist`` (4, 4) or (B, 4, 4), each through
        the hand's calibrated decode (as :meth:`predict` decodes its one)."""
        T = _poses(T_object_wrist)
        a = torch.from_numpy(self.amplitude_hypotheses(hand, obj, T))  # (B, H, K)
        morph, _, _ = self.encode_hand(hand)
        B, H, K = a.shape
        mode = self.decode_mode(hand)
        q = self._finish(hand, decode(a.reshape(B * H, K), morph.E), mode.margin)
        T_rep = np.repeat(T, H, axis=0)
        if mode.refine:
            q = self._refiner(hand, mode).refine(q, T_rep, self._refine_cloud(obj))
        return Hypotheses(q.reshape(B, H, -1), a.numpy(), hand.dof_names, T)

    def best(
        self,
        hand: HandModel,
        obj: ObjectModel,
        n_wrist: int = 32,
        k: int | None = None,
        *,
        top: int = 5,
        prior: int = 8,
        constants: bool = True,
        seed: int = 0,
        ranker: str | None = None,
    ):  # -> selection.Ranking
        """The ``top`` grasps on ``obj`` most likely to hold, best first: ``n_wrist`` naive wrist proposals,
        the network's first ``k`` hypotheses at each (default: all), ``prior`` prior pre-shapes and the
        constant poses, one decode; no physics (:func:`machagrasp.selection.best`). ``ranker``: ``score``
        (each with its calibrated probability), ``epsilon`` (each with its Ferrari–Canny ε), or None: the
        score where this checkpoint has one and was trained on this URDF, ε otherwise (:meth:`best_ranker`)."""
        from .selection import best

        return best(
            self,
            hand,
            obj,
            n_wrist=n_wrist,
            k=k,
            prior=prior,
            constants=constants,
            top=top,
            seed=seed,
            ranker=ranker or self.best_ranker(hand),
        )

    def best_ranker(self, hand: HandModel) -> str:
        """``score`` where this checkpoint has a success score and was trained on this exact URDF (its
        metadata lists the hash), else ``epsilon``: a score does not carry over to a hand it has not seen
        (the model card's zero-shot selection)."""
        return "score" if self.net.score is not None and meta_lists(self.meta, hand) else "epsilon"

    @torch.no_grad()
    def predict(
        self, hand: HandModel, obj: ObjectModel | np.ndarray, T_object_wrist: np.ndarray
    ) -> Prediction:
        """Articulations for wrist poses ``T_object_wrist`` (4, 4) or (B, 4, 4) in the object frame (a network
        with several hypotheses: the first's)."""
        T = _poses(T_object_wrist)
        morph, _, _ = self.encode_hand(hand)
        f_obj = self.encode_object(obj)
        t = torch.from_numpy(T[:, :3, 3]).float()
        R = torch.from_numpy(T[:, :3, :3]).float()
        a = self.net.predict_amplitudes(morph, f_obj, t, R, self._points_for(obj))
        mode = self.decode_mode(hand)
        q = self._finish(hand, decode(a, morph.E), mode.margin)
        if mode.refine:
            q = self._refiner(hand, mode).refine(q, T, self._refine_cloud(obj))
        return Prediction(q, a.numpy().copy(), hand.dof_names, T)

    def _refiner(self, hand: HandModel, mode: DecodeMode):  # -> ContactRefiner
        from .refine import ContactRefiner, RefineConfig

        key = (hand.urdf_hash, mode.min_depth, mode.tolerance, mode.max_close, mode.per_joint)
        if key not in self._refiners:
            cfg = RefineConfig(
                min_depth=mode.min_depth,
                tolerance=mode.tolerance,
                max_close=mode.max_close,
                per_joint=mode.per_joint,
            )
            self._refiners[key] = ContactRefiner(hand, cfg)
        return self._refiners[key]

    def _refine_cloud(self, obj: ObjectModel | np.ndarray):  # -> refine.ObjectCloud
        """The refinement's cloud of ``obj``, indexed once (:class:`~machagrasp.refine.ObjectCloud`) and
        cached per object id or point-cloud hash, as f_obj is. For an ObjectModel a denser cloud than the
        network's (REFINE_POINTS): sparse points let a finger edge slip between them."""
        from .refine import object_cloud

        if isinstance(obj, ObjectModel):
            key = obj.object_id
            if key not in self._clouds:
                _remember(self._clouds, key, object_cloud(obj.sample_surface(REFINE_POINTS, seed=1)[0]), 64)
        else:
            key, pts = self.object_points(obj)
            if key not in self._clouds:
                _remember(self._clouds, key, object_cloud(pts), 64)
        return self._clouds[key]

    def contact_refine(
        self,
        hand: HandModel,
        obj: ObjectModel,
        T_object_wrist: np.ndarray,
        q: np.ndarray,
        mode: DecodeMode | None = None,
    ) -> np.ndarray:
        """The decode-time contact refinement of any start ``q`` (B, D) at ``T_object_wrist`` (B, 4, 4), with
        ``mode`` (default: the hand's calibrated one): how the baselines get the same decode as the model."""
        mode = mode or self.decode_mode(hand)
        T = np.asarray(T_object_wrist, dtype=np.float64).reshape(-1, 4, 4)
        q = np.asarray(q, dtype=np.float64).reshape(len(T), -1)
        return self._refiner(hand, mode).refine(q, T, self._refine_cloud(obj))


def _poses(T_object_wrist: np.ndarray) -> np.ndarray:
    """(B, 4, 4) float64 wrist poses from (4, 4) or (B, 4, 4); anything else is a ConfigError."""
    T = np.asarray(T_object_wrist, dtype=np.float64)
    if T.shape == (4, 4):
        T = T[None]
    if T.ndim != 3 or T.shape[1:] != (4, 4) or not np.all(np.isfinite(T)):
        raise ConfigError(f"T_object_wrist must be finite (4, 4) or (B, 4, 4), got {T.shape}")
    return T


def _remember(cache: OrderedDict, key: str, value: Any, limit: int) -> None:
    """Store ``value`` under ``key`` in one of the model's caches, dropping the oldest entry past ``limit``."""
    cache[key] = value
    if len(cache) > limit:
        cache.popitem(last=False)
