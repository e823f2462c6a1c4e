"""Ranking candidates by the learned success score, and :func:`best`: the grasps on an object that should
hold, without running physics.

``best`` draws naive wrist proposals, generates candidates at each (the network's hypotheses, and optionally
prior pre-shapes and the constant poses), decodes them all the same way, scores every one and returns them
best first, at most ``max_per_pose`` from one wrist pose (so that the top five come from at least three).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from ..errors import ConfigError
from ._candidates import GENERATORS, Candidates, decode_mode, generate_candidates
from ._features import contact_features

FEATURE_POINTS = 1024
"""Surface points (with normals) the contact features are computed on (as in training)."""
EPSILON_POINTS = 2048
"""Surface points (with normals, seed 0) the ε ranker's contacts are found on (as evaluate-selection's)."""


SELECTION_RANKERS = ("score", "epsilon")
"""How :func:`best` orders candidates: the learned success score (calibrated on the hands its checkpoint was
trained on), or the Ferrari–Canny ε of each decoded grasp's contacts with the contact-count heuristic breaking
ties (evaluate-selection's ``epsilon`` ranker; needs no score, and ranks better on hands no score has seen)."""


@dataclass(frozen=True)
class RankedGrasp:
    """One candidate, with what ranked it."""

    T_object_wrist: np.ndarray
    """(4, 4) the wrist pose (a naive proposal)."""
    q: np.ndarray
    """(D,) the decoded articulation."""
    probability: float | None
    """Calibrated P(the strict hold test passes) (ranked by the score; None when ranked by ε)."""
    margin: float | None
    """Predicted margin if it holds (1: the object does not move, 0: at the limits; None when ranked by ε)."""
    epsilon: float | None
    """The Ferrari–Canny ε of its contacts (ranked by ε; None when ranked by the score)."""
    generator: str
    """Which generator proposed it (:data:`~machagrasp.selection.GENERATORS`)."""
    member: int
    """The hypothesis, prior draw or constant within its generator."""
    proposal: int
    """Index of its wrist proposal."""

    def quality_text(self) -> str:
        """What ranked it, for a person: ``P(hold) 0.93`` or ``ε 0.142``."""
        if self.probability is not None:
            return f"P(hold) {self.probability:.2f}"
        return f"ε {self.epsilon:.3f}" if self.epsilon is not None else "unranked"


@dataclass(frozen=True)
class Ranking:
    grasps: tuple[RankedGrasp, ...]
    """Best first (see :func:`best`)."""
    candidates: int
    proposals: int
    seconds: dict[str, float]
    """Wall time per stage: proposals, candidates (with the decode and the placement check), features (ε's
    contacts and hulls when ranked by ε), score."""
    ranker: str = "score"
    """Which of :data:`SELECTION_RANKERS` ordered them."""


def check_score(model: Any) -> Any:
    """The network's success score, or a ConfigError saying how to get one."""
    score = model.net.score
    if score is None:
        raise ConfigError(
            f"the checkpoint {model.name!r} has no success score",
            fix="train one with `machagrasp train-score` and load the checkpoint it writes",
        )
    return score


@torch.no_grad()
def score_candidates(
    model: Any, hand: Any, obj: Any, T: np.ndarray, q: np.ndarray, features: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(C,) calibrated P(success) and (C,) predicted margin of candidates (T (C, 4, 4), q (C, D)) with their
    contact ``features`` (C, n)."""
    score = check_score(model)
    morph, _, _ = model.encode_hand(hand)
    f = model.net.normalized_object(model.encode_object(obj))
    d_max = model.net.cfg.morphology.d_max
    qp = np.zeros((len(q), d_max), dtype=np.float32)
    qp[:, : hand.dof] = q
    score.eval()
    logit, margin = score(
        morph.m,
        f,
        torch.from_numpy(T[:, :3, 3]).float(),
        torch.from_numpy(T[:, :3, :3]).float(),
        torch.from_numpy(qp),
        torch.from_numpy(np.asarray(features, dtype=np.float32)),
    )
    return score.probability(logit).numpy().astype(np.float64), margin.numpy().astype(np.float64)


def placement_ok(scene: Any, T: np.ndarray, q: np.ndarray) -> np.ndarray:
    """(C,) bool: the candidates (T (C, 4, 4), q (C, D)) whose kinematic placement in ``scene`` lies within the
    strict test's penetration limits (hand-object and self): the others fail it before any physics, so no
    ranking should return them. Collision detection only, no simulation step."""
    from ..sim import StrictConfig, placement

    cfg = StrictConfig()
    out = np.zeros(len(q), dtype=bool)
    for i in range(len(q)):
        p = placement(scene, T[i], q[i])
        out[i] = p.penetration <= cfg.penetration_limit and p.self_penetration <= cfg.self_penetration_limit
    return out


def rank(
    probability: np.ndarray, margin: np.ndarray, proposal: np.ndarray, top: int, max_per_pose: int
) -> np.ndarray:
    """Indices of the ``top`` best candidates: by probability, then margin, at most ``max_per_pose`` from one
    proposal (fewer if the candidates run out)."""
    order = np.lexsort((-margin, -probability))
    taken: dict[int, int] = {}
    out = []
    for i in order:
        p = int(proposal[i])
        if taken.get(p, 0) >= max_per_pose:
            continue
        taken[p] = taken.get(p, 0) + 1
        out.append(int(i))
        if len(out) == top:
            break
    return np.array(out, dtype=np.int64)


def best(
    model: Any,
    hand: Any,
    obj: Any,
    *,
    n_wrist: int = 32,
    k: int | None = None,
    prior: int = 8,
    constants: bool = True,
    top: int = 5,
    max_per_pose: int = 2,
    seed: int = 0,
    scene: Any = None,
    ranker: str = "score",
) -> Ranking:
    """The ``top`` grasps on ``obj`` the ``ranker`` (:data:`SELECTION_RANKERS`) rates most likely to hold; a
    candidate that cuts into the object (or itself) beyond the strict test's limits at placement gets
    probability 0 (ε: comes after every placed one).

    Args:
        model: a :class:`~machagrasp.predict.MachaGrasp` with a success score.
        n_wrist: naive wrist proposals (:func:`machagrasp.sim.propose_wrist_poses`, seeded by ``seed``).
        k: the network's hypotheses used per proposal (default: all of them).
        prior: prior pre-shapes added per proposal; constants: add the mid-range and open poses.
        max_per_pose: at most this many of the returned grasps share a wrist pose.
        scene: a compiled :class:`~machagrasp.sim.Scene` of the pair for the proposals' collision check
            (default: built here; no physics is stepped either way).
    """
    from ..sim import build_scene, propose_wrist_poses

    if ranker == "score":
        check_score(model)
    elif ranker != "epsilon":
        raise ConfigError(f"unknown ranker {ranker!r}", fix=f"use one of {', '.join(SELECTION_RANKERS)}")
    t0 = time.perf_counter()
    sc = scene if scene is not None else build_scene(hand, obj)
    pts, nrm = obj.sample_surface(2048, seed=0)
    rng = np.random.default_rng(seed)
    props = propose_wrist_poses(sc, pts, nrm, n_wrist, rng)
    t1 = time.perf_counter()
    if not len(props.T_object_wrist):
        times = {"proposals": t1 - t0, "candidates": 0.0, "features": 0.0, "score": 0.0}
        return Ranking((), 0, 0, times, ranker)
    mode = decode_mode(model, hand, 1.0, True)
    c = generate_candidates(
        model,
        hand,
        obj,
        props.T_object_wrist,
        props.q_open,
        rng,
        prior=prior,
        mode=mode,
        k=k,
        constants=constants,
    )
    ok = placement_ok(sc, c.T_object_wrist, c.q)
    t2 = time.perf_counter()
    # the strict test fails the others at placement: they are ranked last and are not featurised
    pick = _by_epsilon if ranker == "epsilon" else _by_score
    grasps, t3 = pick(model, hand, obj, c, np.flatnonzero(ok), top, max_per_pose)
    t4 = time.perf_counter()
    return Ranking(
        grasps,
        len(c.q),
        len(props.T_object_wrist),
        {"proposals": t1 - t0, "candidates": t2 - t1, "features": t3 - t2, "score": t4 - t3},
        ranker,
    )


def _by_score(
    model: Any, hand: Any, obj: Any, c: Candidates, placed: np.ndarray, top: int, max_per_pose: int
) -> tuple[tuple[RankedGrasp, ...], float]:
    """The ``top`` candidates by the success score (the ``placed`` ones featurised and scored, the others at
    probability 0), and the time the features were done."""
    from ..refine import ContactRefiner

    fp, fn = obj.sample_surface(FEATURE_POINTS, seed=2)
    feats = contact_features(ContactRefiner(hand), c.T_object_wrist[placed], c.q[placed], fp, fn)
    t = time.perf_counter()
    p, margin = np.zeros(len(c.q)), np.zeros(len(c.q))
    if len(placed):
        p[placed], margin[placed] = score_candidates(
            model, hand, obj, c.T_object_wrist[placed], c.q[placed], feats
        )
    chosen = rank(p, margin, c.proposal, top, max_per_pose)
    return tuple(_ranked(c, i, probability=float(p[i]), margin=float(margin[i])) for i in chosen), t


def _by_epsilon(
    model: Any, hand: Any, obj: Any, c: Candidates, placed: np.ndarray, top: int, max_per_pose: int
) -> tuple[tuple[RankedGrasp, ...], float]:
    """The ``top`` candidates by ε, the heuristic breaking ties (the ``placed`` ones measured, the others
    last, reported at ε 0), and the time ε was done."""
    from ..quality import analytic_quality

    C = len(c.q)
    eps, tie = np.full(C, -np.inf), np.zeros(C)
    if len(placed):
        pts, nrm = obj.sample_surface(EPSILON_POINTS, seed=0)
        a = analytic_quality(hand, c.q[placed], c.T_object_wrist[placed], pts, nrm)
        eps[placed], tie[placed] = a.epsilon, a.heuristic()
    t = time.perf_counter()
    chosen = rank(eps, tie, c.proposal, top, max_per_pose)
    return tuple(_ranked(c, i, epsilon=max(float(eps[i]), 0.0)) for i in chosen), t


def _ranked(
    c: Candidates,
    i: int,
    *,
    probability: float | None = None,
    margin: float | None = None,
    epsilon: float | None = None,
) -> RankedGrasp:
    return RankedGrasp(
        c.T_object_wrist[i],
        c.q[i],
        probability,
        margin,
        epsilon,
        GENERATORS[int(c.generator[i])],
        int(c.member[i]),
        int(c.proposal[i]),
    )


@dataclass(frozen=True)
class ScoredHypotheses:
    """The network's hypotheses at one or more wrist poses, each decoded and scored."""

    q: np.ndarray
    """(B, H, D) decoded articulations."""
    amplitudes: np.ndarray
    """(B, H, K) their eigengrasp amplitudes."""
    probability: np.ndarray
    """(B, H) calibrated P(success)."""
    margin: np.ndarray
    """(B, H) predicted margin."""

    @property
    def best(self) -> np.ndarray:
        """(B,) index of each pose's best-scored hypothesis (probability, then margin)."""
        return np.lexsort((-self.margin, -self.probability), axis=-1)[:, 0]


def score_hypotheses(model: Any, hand: Any, obj: Any, T_object_wrist: np.ndarray) -> ScoredHypotheses:
    """Every hypothesis of the network at wrist poses (4, 4) or (B, 4, 4), through the selection's decode
    (the calibrated band, the curl decode, a closing budget of 1.0), with the success score's probability and
    margin: what a live view shows while the wrist moves (no proposals, no physics)."""
    T = np.asarray(T_object_wrist, dtype=np.float64).reshape(-1, 4, 4)
    B = len(T)
    a = model.amplitude_hypotheses(hand, obj, T)  # (B, H, K)
    H = a.shape[1]
    q0 = model.decode(hand, a.reshape(B * H, -1))
    Tr = np.repeat(T, H, axis=0)
    q = model.contact_refine(hand, obj, Tr, q0, decode_mode(model, hand, 1.0, True))
    fp, fn = _feature_cloud(obj)
    feats = contact_features(_refiner(hand), Tr, q, fp, fn)
    p, m = score_candidates(model, hand, obj, Tr, q, feats)
    return ScoredHypotheses(q.reshape(B, H, -1), a, p.reshape(B, H), m.reshape(B, H))


_REFINERS: dict[tuple[str, str], Any] = {}
_CLOUDS: dict[str, tuple[np.ndarray, np.ndarray]] = {}


def _refiner(hand: Any) -> Any:
    """The hand's contact refiner (its precomputation kept for the next call; a few hands at a time)."""
    from ..refine import ContactRefiner

    key = (hand.urdf_hash, repr(sorted(hand.config.lock.items())))
    if key not in _REFINERS:
        if len(_REFINERS) >= 8:
            _REFINERS.pop(next(iter(_REFINERS)))
        _REFINERS[key] = ContactRefiner(hand)
    return _REFINERS[key]


def _feature_cloud(obj: Any) -> tuple[np.ndarray, np.ndarray]:
    """The object's feature points and normals (kept for the next call; a few objects at a time)."""
    if obj.object_id not in _CLOUDS:
        if len(_CLOUDS) >= 16:
            _CLOUDS.pop(next(iter(_CLOUDS)))
        _CLOUDS[obj.object_id] = obj.sample_surface(FEATURE_POINTS, seed=2)
    return _CLOUDS[obj.object_id]
