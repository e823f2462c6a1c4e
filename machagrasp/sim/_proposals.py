"""Naive wrist-pose proposals, standing in for the paper's 6-DoF GraspNet.

From an object's surface points and outward normals: pick a point ``p`` with normal ``n``, turn the hand so
that its approach axis points along ``-n``, put the palm surface ``k·D`` off the object along ``n`` (D: the
hand's standoff scale, k drawn from a range), roll randomly about the approach axis, and draw the spread
joints of the open pre-shape. Poses whose open pre-shape already touches the object are rejected.

A caller that needs a pose uses :func:`propose_at_least`: too few poses raise a
:class:`~machagrasp.errors.NoProposalError` naming the likely cause.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..errors import NoProposalError
from ..geometry import axis_angle_to_matrix
from ..hand import HandModel
from ..objects import ObjectModel
from ._scene import Scene


@dataclass(frozen=True)
class ProposalConfig:
    standoff: tuple[float, float] = (0.05, 0.45)
    """Range of k: the palm surface sits k·D off the object surface."""
    spread_range: float = 0.0
    """Spread/wrist joints of the pre-shape are drawn uniformly from this central share of their range.
    The default 0 holds them at mid-range: a deterministic pre-shape keeps the closed articulation a
    function of (hand, object, wrist pose), which is what the model sees (a drawn one makes part of each
    label unpredictable from them; the data engine draws its extra pre-shapes itself)."""
    clearance: float = 0.0
    """m: a proposal is rejected if the open pre-shape comes closer than this to the object."""
    tilt_deg: float = 0.0
    """The approach direction leans up to this far off the surface normal (uniform angle, random azimuth);
    0 approaches along -n (and draws no random numbers for it, so older data sets rebuild exactly)."""
    max_attempts: int = 50
    """Attempts per requested proposal before giving up."""


@dataclass(frozen=True)
class Proposals:
    T_object_wrist: np.ndarray
    """(N, 4, 4) wrist poses in the object frame."""
    q_open: np.ndarray
    """(N, D) open pre-shapes: flex joints at their opening limit, spread joints drawn."""
    point_index: np.ndarray
    """(N,) index of the surface point each pose aims at."""
    attempts: int
    """How many candidates were drawn to get N collision-free ones."""


def _align(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rotation (3, 3) taking unit vector a onto unit vector b."""
    v = np.cross(a, b)
    c = float(a @ b)
    s = float(np.linalg.norm(v))
    if s < 1e-9:
        if c > 0:
            return np.eye(3)
        perp = np.cross(a, [1.0, 0.0, 0.0])
        if np.linalg.norm(perp) < 1e-6:
            perp = np.cross(a, [0.0, 1.0, 0.0])
        return axis_angle_to_matrix(perp / np.linalg.norm(perp), np.pi)
    return axis_angle_to_matrix(v / s, np.arctan2(s, c))


def open_preshape(hand: HandModel, rng: np.random.Generator, spread_range: float = 0.0) -> np.ndarray:
    """(D,) flex joints at their opening limit; spread and wrist joints drawn from the central part of
    their range."""
    centre = hand.mid_q
    half = (hand.upper - hand.lower) * spread_range / 2
    return hand.flex_opened(rng.uniform(centre - half, centre + half))


def wrist_from_surface(hand: HandModel, p: np.ndarray, n: np.ndarray, k: float, roll: float) -> np.ndarray:
    """(4, 4) T_object_wrist aiming the approach axis at -n, palm surface k·D off the point p."""
    target = -n / max(np.linalg.norm(n), 1e-12)
    R = axis_angle_to_matrix(target, roll) @ _align(hand.approach_axis, target)
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p - target * (k * hand.standoff_scale) - R @ hand.palm_surface
    return T


def propose_wrist_poses(
    scene: Scene,
    points: np.ndarray,
    normals: np.ndarray,
    n: int,
    rng: np.random.Generator,
    config: ProposalConfig | None = None,
) -> Proposals:
    """Up to ``n`` collision-free proposals (fewer only if ``max_attempts * n`` candidates were not enough).

    Args:
        scene: the hand-object scene used for the collision check.
        points, normals: (P, 3) object surface samples (object frame) and their outward unit normals.
    """
    cfg = config or ProposalConfig()
    hand, m, d = scene.hand, scene.model, scene.data
    poses: list[np.ndarray] = []
    qs: list[np.ndarray] = []
    idx: list[int] = []
    attempts = 0
    while len(poses) < n and attempts < cfg.max_attempts * n:
        attempts += 1
        i = int(rng.integers(len(points)))
        k = float(rng.uniform(*cfg.standoff))
        normal = normals[i] if cfg.tilt_deg <= 0 else tilted(normals[i], cfg.tilt_deg, rng)
        T = wrist_from_surface(hand, points[i], normal, k, float(rng.uniform(0, 2 * np.pi)))
        q_open = open_preshape(hand, rng, cfg.spread_range)
        scene.reset()
        scene.set_wrist(T)
        scene.set_hand_q(q_open)
        mujoco.mj_kinematics(m, d)
        mujoco.mj_collision(m, d)
        if _touches_object(scene, cfg.clearance):
            continue
        poses.append(T)
        qs.append(q_open)
        idx.append(i)
    return Proposals(
        np.array(poses).reshape(-1, 4, 4),
        np.array(qs).reshape(-1, hand.dof),
        np.array(idx, dtype=np.int64),
        attempts,
    )


def tilted(n: np.ndarray, max_deg: float, rng: np.random.Generator) -> np.ndarray:
    """(3,) the unit vector ``n`` turned by an angle uniform in [0, max_deg] about a random perpendicular."""
    n = n / max(np.linalg.norm(n), 1e-12)
    helper = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(n, helper)
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    azimuth = rng.uniform(0, 2 * np.pi)
    axis = np.cos(azimuth) * u + np.sin(azimuth) * v
    return axis_angle_to_matrix(axis, np.radians(rng.uniform(0.0, max_deg))) @ n


def _touches_object(scene: Scene, clearance: float) -> bool:
    geoms, dist = scene.contacts()
    if len(dist) == 0:
        return False
    h = scene.hand_geom[geoms]
    o = scene.object_geom[geoms]
    ho = (h[:, 0] & o[:, 1]) | (h[:, 1] & o[:, 0])
    return bool(np.any(dist[ho] < clearance))


# -----------------------------------------------------------------------------------------------------
# The proposals of the evaluations
# -----------------------------------------------------------------------------------------------------
def evaluation_rng(seed: int, hand: HandModel, object_id: str) -> np.random.Generator:
    """The generator of an evaluation's draws at (hand, object): seeded by ``seed``, the hand's URDF hash and
    the object's id, so that every method and every command sees the same draws for the same triple."""
    import zlib

    return np.random.default_rng([seed, zlib.crc32(hand.urdf_hash.encode()), zlib.crc32(object_id.encode())])


def evaluation_proposals(
    scene: Scene, obj: ObjectModel, object_id: str, n: int, seed: int
) -> tuple[Proposals, np.random.Generator]:
    """The naive wrist proposals at which ``machagrasp evaluate``, ``evaluate-selection`` and ``adapt`` test a
    hand on an object: up to ``n`` poses from :func:`evaluation_rng` over 2048 surface samples (seed 0), and
    the generator, for the caller's further draws (e.g. prior pre-shapes)."""
    rng = evaluation_rng(seed, scene.hand, object_id)
    pts, nrm = obj.sample_surface(2048, seed=0)
    return propose_wrist_poses(scene, pts, nrm, n, rng), rng


# -----------------------------------------------------------------------------------------------------
# At least one proposal, or a typed error naming the likely cause
# -----------------------------------------------------------------------------------------------------
def propose_at_least(
    scene: Scene,
    points: np.ndarray,
    normals: np.ndarray,
    n: int,
    rng: np.random.Generator,
    config: ProposalConfig | None = None,
    minimum: int = 1,
) -> Proposals:
    """:func:`propose_wrist_poses` for a caller that needs at least ``minimum`` poses: fewer raise a
    :class:`~machagrasp.errors.NoProposalError` that names the likely cause (:func:`proposal_failure`)."""
    props = propose_wrist_poses(scene, points, normals, n, rng, config)
    if len(props.T_object_wrist) < minimum:
        raise proposal_failure(scene, points, normals, props, config or ProposalConfig())
    return props


PROBES = 24
"""Candidates the diagnosis draws."""


def proposal_failure(
    scene: Scene, points: np.ndarray, normals: np.ndarray, props: Proposals, config: ProposalConfig
) -> NoProposalError:
    """The error for too few collision-free proposals, naming the likely cause. Over :data:`PROBES`
    candidates it sees which hand links touch the object: mostly the palm's rigid body (the palm surface the
    proposals put k·D off the object is not the hand's front: a wrong palm link or approach axis); else the
    fingers, and then the fingertips' opening across the approach axis says whether the closing directions
    look reversed (the "open" pre-shape is narrower than the closed one) or the object is wider than the
    hand opens."""
    hand = scene.hand
    palm_hits, finger_hits = _touching(scene, points, normals, config)
    opening, closed = _opening(hand, open_end=True), _opening(hand, open_end=False)
    width = float(np.min(scene.obj.mesh.extents))
    if palm_hits > finger_hits:
        cause = "palm"
    elif opening < closed:
        cause = "closing"
    elif opening < width:
        cause = "wide"
    else:
        cause = "none"
    unsure = sorted({w.key for w in hand.warnings})
    doubts = f"; the hand analysis is unsure of {', '.join(unsure)}" if unsure else ""
    what, fix = _CAUSES[cause]
    return NoProposalError(
        f"{len(props.T_object_wrist)} collision-free wrist proposals of {hand.name!r} on {scene.obj.name!r} "
        f"after {props.attempts} candidates: "
        + what.format(opening=opening * 100, closed=closed * 100, width=width * 100)
        + doubts,
        source=hand.source,
        element="proposals",
        fix=fix,
    )


_CAUSES = {
    "palm": (
        "the palm's own body reaches into the object, so the palm surface the proposals stand off from is "
        "not the hand's front (palm link or approach axis wrong)",
        "check palm and approach axis in `machagrasp hand inspect`; set palm_link or approach_axis in the "
        "hand's .hand.toml",
    ),
    "closing": (
        "the fingers touch it, and the 'open' pre-shape spans {opening:.1f} cm across the approach axis, less "
        "than the closed one ({closed:.1f} cm): the closing directions look reversed",
        "check the closing column of `machagrasp hand inspect`; set the reversed DoF under [closing] in the "
        "hand's .hand.toml",
    ),
    "wide": (
        "the fingers touch it: the open hand spans {opening:.1f} cm across the approach axis, the object is "
        "{width:.1f} cm at its narrowest",
        "grasp a smaller object (or scale it with --scale), or check the closing directions in "
        "`machagrasp hand inspect` ([closing] in the hand's .hand.toml fixes a wrong one)",
    ),
    "none": (
        "the fingers touch it, although the open hand spans {opening:.1f} cm across the "
        "approach axis and the object is {width:.1f} cm at its narrowest",
        "check the hand's closing directions and approach axis with `machagrasp hand inspect` (the .hand.toml "
        "keys [closing] and approach_axis fix them), or try another object",
    ),
}


def _touching(scene: Scene, points: np.ndarray, normals: np.ndarray, cfg: ProposalConfig) -> tuple[int, int]:
    """Over :data:`PROBES` candidates, (hand-object contacts of the palm's rigid body, of the other links)."""
    hand, m, d = scene.hand, scene.model, scene.data
    rng = np.random.default_rng(0)
    palm_bodies = {m.body(f"h_{name}").id for name in hand.palm_links}
    palm = other = 0
    for _ in range(PROBES):
        i = int(rng.integers(len(points)))
        T = wrist_from_surface(
            hand, points[i], normals[i], float(rng.uniform(*cfg.standoff)), rng.uniform(0, 6.3)
        )
        scene.reset()
        scene.set_wrist(T)
        scene.set_hand_q(open_preshape(hand, rng, cfg.spread_range))
        mujoco.mj_kinematics(m, d)
        mujoco.mj_collision(m, d)
        geoms, dist = scene.contacts()
        for g1, g2 in geoms[dist < cfg.clearance]:
            g = g1 if scene.hand_geom[g1] and scene.object_geom[g2] else g2 if scene.hand_geom[g2] else -1
            if g >= 0 and (scene.object_geom[g1] or scene.object_geom[g2]):
                palm += int(m.geom_bodyid[g] in palm_bodies)
                other += int(m.geom_bodyid[g] not in palm_bodies)
    return palm, other


def _opening(hand: HandModel, open_end: bool) -> float:
    """m: how far apart the fingertips are across the approach axis with the flex joints at their opening
    (``open_end``) or closing limits, the other joints at mid-range (one fingertip: twice its distance from
    the axis)."""
    import torch

    q = hand.open_q(1.0) if open_end else hand.open_q(-1.0)
    tips = hand.kinematics(torch.float64).tip_positions(q)[0].numpy()
    rel = tips - hand.palm_centre
    across = rel - np.outer(rel @ hand.approach_axis, hand.approach_axis)
    if len(across) == 1:
        return 2.0 * float(np.linalg.norm(across[0]))
    return float(np.max(np.linalg.norm(across[:, None] - across[None], axis=-1)))
