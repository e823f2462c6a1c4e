"""Naive wrist-pose proposals, standing in for the paper's 6-DoF GraspNet.

From an object's surface points and outward normals: pick a point ``p`` with normal ``n``, turn the hand so
that its approach axis points along ``-n``, put the palm surface ``k·D`` off the object along ``n`` (D: the
hand's standoff scale, k drawn from a range), roll randomly about the approach axis, and draw the spread
joints of the open pre-shape. Poses whose open pre-shape already touches the object are rejected.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..hand import HandModel
from ..hand._spatial import axis_angle_to_matrix
from ._scene import Scene


@dataclass(frozen=True)
class ProposalConfig:
    standoff: tuple[float, float] = (0.05, 0.45)
    """Range of k: the palm surface sits k·D off the object surface."""
    spread_range: float = 0.0
    """Spread/wrist joints of the pre-shape are drawn uniformly from this central share of their range.
    The default 0 holds them at mid-range: a deterministic pre-shape keeps the closed articulation a
    function of (hand, object, wrist pose), which is what the model sees. With 0.5, a model trained on the
    oracle's grasps reached only 0.20 rad mean joint error (the mean pose: 0.23) and 7-13 % reproduction."""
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
    q = rng.uniform(centre - half, centre + half)
    flex = hand.closing_direction != 0
    opening_limit = np.where(hand.closing_direction > 0, hand.lower, hand.upper)
    q[flex] = opening_limit[flex]
    return q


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
