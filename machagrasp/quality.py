"""Analytic grasp quality: the Ferrari–Canny ε of the grasp wrench space, from contact points and normals.

Each contact can push with a unit normal force inside its friction cone, linearised by ``n_edges`` edges
``f_j = n + μ (cos θ_j t₁ + sin θ_j t₂)``, and (a soft finger, as MuJoCo's ``condim`` 4 contacts) twist about
its normal by up to ``γ`` times that force. Every such force and torque ``(f, p × f + τ)`` is a wrench; the
torques are divided by the object's radius ``ρ`` so that both halves are in newtons. The grasp wrench space is
the convex hull of the contacts' primitive wrenches (the L∞ sum of unit normal forces, Ferrari and Canny's
"Q∞"), and ε is the radius of the largest ball about the origin inside it: > 0 exactly when the grasp is in
force closure (any external wrench can be resisted), 0 otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from scipy.spatial import ConvexHull, QhullError

if TYPE_CHECKING:
    from .hand import HandModel

__all__ = ["AnalyticQuality", "analytic_quality", "contact_wrenches", "ferrari_canny", "ferrari_canny_batch"]


def _tangents(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(..., 3) unit normals -> two (..., 3) unit tangents, orthogonal to each other and to the normal."""
    helper = np.where(np.abs(n[..., :1]) < 0.9, np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    t1 = np.cross(n, helper)
    t1 /= np.linalg.norm(t1, axis=-1, keepdims=True)
    return t1, np.cross(n, t1)


def _wrench_parts(
    p: np.ndarray, n: np.ndarray, friction: float, torsion: float, radius: float, n_edges: int
) -> list[np.ndarray]:
    """The primitive wrenches of contacts ``p``, ``n`` (..., C, 3), as blocks (..., C * rows, 6): the
    friction cone's edges, contact by contact, then (with ``torsion``) the twists one way and the other."""
    n = n / np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-12)
    t1, t2 = _tangents(n)
    theta = 2 * np.pi * np.arange(n_edges) / n_edges
    f = n[..., None, :] + friction * (
        np.cos(theta)[:, None] * t1[..., None, :] + np.sin(theta)[:, None] * t2[..., None, :]
    )  # (..., C, n_edges, 3)
    tau = np.cross(np.broadcast_to(p[..., None, :], f.shape), f)
    lead = f.shape[:-3]
    parts = [np.concatenate([f, tau / radius], axis=-1).reshape(*lead, -1, 6)]
    if torsion > 0:
        for sign in (1.0, -1.0):
            parts.append(np.concatenate([n, (np.cross(p, n) + sign * torsion * n) / radius], axis=-1))
    return parts


def contact_wrenches(
    points: np.ndarray,
    normals: np.ndarray,
    *,
    friction: float = 1.0,
    torsion: float = 0.0,
    radius: float = 1.0,
    n_edges: int = 8,
) -> np.ndarray:
    """The primitive wrenches of contacts.

    Args:
        points: (C, 3) contact points in the object frame (origin: the object's centre), metres.
        normals: (C, 3) contact normals pointing *into* the object (the direction a finger pushes).
        friction: Coulomb coefficient μ of the friction cone.
        torsion: γ (m): a soft finger resists a twist about its normal up to γ times its normal force.
        radius: ρ (m): torques are divided by it (the object's largest distance from its centre).
        n_edges: edges of the linearised friction cone.

    Returns (C * (n_edges + 2 * (torsion > 0)), 6) wrenches ``(f, τ / ρ)``.
    """
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    n = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    return np.concatenate(_wrench_parts(p, n, friction, torsion, radius, n_edges))


SEPARATION_STEPS = 512
"""Gilbert steps spent at most per wrench set looking for a plane that puts every wrench on one side of the
origin."""
_SURE_STEPS = 48
"""Steps every set gets; after them the walk goes on only while its last :data:`_COMPACT` steps proved a set
open (a step of the batch costs far less than the hull it can save)."""
_STALLED = 1e-3
"""A set whose Gilbert iterate is this short (the wrenches are of order 1) has the origin inside its hull or
within this of it: it stops walking and goes to the hull."""
_COMPACT = 16
"""Steps between dropping the settled sets from the walk."""


def _separated(w: np.ndarray, steps: int = SEPARATION_STEPS, tol: float = 1e-9) -> np.ndarray:
    """(B,) bool for wrench sets ``w`` (B, R, 6): True where a direction ``u`` was found with ``u · w_j > tol
    |u|`` for every wrench, which proves the origin lies outside their hull (no force closure, ε = 0).

    Gilbert's algorithm walks from the sets' centroids towards each hull's point nearest the origin; every
    iterate is such a direction where the origin is outside, so the clearly open grasps settle in a few
    steps and the nearly open ones in a few hundred. A set leaves the walk once proven, or once its iterate
    is shorter than :data:`_STALLED` (the origin is inside or at the boundary); after :data:`_SURE_STEPS`
    the walk stops once it stops paying. False proves nothing: those go to the exact hull."""
    out = np.zeros(len(w), dtype=bool)
    idx = np.arange(len(w))
    x = w.mean(axis=1)
    found = 0
    for step_no in range(steps):
        rows = np.arange(len(idx))
        dots = np.einsum("brk,bk->br", w, x)
        j = dots.argmin(axis=1)
        norm = np.linalg.norm(x, axis=1)
        proven = dots[rows, j] > tol * norm
        out[idx[proven]] = True
        if (step_no + 1) % _COMPACT == 0:
            keep = ~proven & (norm >= _STALLED)
            settled = int(out.sum())
            if not keep.any() or (step_no + 1 >= _SURE_STEPS and settled == found):
                break
            found = settled
            idx, w, x, j, rows = idx[keep], w[keep], x[keep], j[keep], rows[: int(keep.sum())]
        step = x - w[rows, j]
        gain = np.einsum("bk,bk->b", x, step) / np.maximum(np.einsum("bk,bk->b", step, step), 1e-30)
        x = x - np.clip(gain, 0.0, 1.0)[:, None] * step
    return out


def _hull_epsilon(w: np.ndarray) -> float:
    try:
        hull = ConvexHull(w)
    except (QhullError, ValueError):  # degenerate: the wrenches span fewer than 6 dimensions
        return 0.0
    offsets = -hull.equations[:, -1]  # facet planes a·x + b <= 0 inside, |a| = 1: distance = -b
    return max(0.0, float(offsets.min()))


def ferrari_canny_batch(
    points: np.ndarray,
    normals: np.ndarray,
    valid: np.ndarray,
    *,
    friction: float = 1.0,
    torsion: float = 0.0,
    radius: float,
    n_edges: int = 8,
) -> np.ndarray:
    """(B,) ε of B contact sets at once: set ``b`` is ``points[b][valid[b]]`` with its ``normals`` (points and
    normals (B, C, 3), valid (B, C) bool), each exactly :func:`ferrari_canny` of that set with this
    ``radius``. The sets an open half-space of wrenches proves out of force closure (:func:`_separated`)
    skip the hull."""
    p = np.asarray(points, dtype=np.float64).reshape(len(valid), -1, 3)
    n = np.asarray(normals, dtype=np.float64).reshape(p.shape)
    valid = np.asarray(valid, dtype=bool).reshape(p.shape[:2])
    out = np.zeros(len(p))
    todo = np.flatnonzero(valid.sum(axis=1) >= 2)
    if not len(todo):
        return out
    v = valid[todo, :, None]
    p, n = np.where(v, p[todo], 0.0), np.where(v, n[todo], np.array([0.0, 0.0, 1.0]))  # inert unused rows
    parts = _wrench_parts(p, n, friction, torsion, radius, n_edges)
    keep = [np.repeat(valid[todo], n_edges, axis=1)] + [valid[todo]] * (len(parts) - 1)
    w = np.concatenate(parts, axis=1)  # (T, rows, 6)
    mask = np.concatenate(keep, axis=1)
    first = w[np.arange(len(w)), mask.argmax(axis=1)]
    open_ = _separated(np.where(mask[..., None], w, first[:, None]))  # masked rows repeat a real one
    for i in np.flatnonzero(~open_):
        out[todo[i]] = _hull_epsilon(np.concatenate([b[i][k[i]] for b, k in zip(parts, keep)]))
    return out


def ferrari_canny(
    points: np.ndarray,
    normals: np.ndarray,
    *,
    friction: float = 1.0,
    torsion: float = 0.0,
    radius: float | None = None,
    n_edges: int = 8,
) -> float:
    """Ferrari–Canny ε (N, for unit normal forces) of contacts ``points`` (C, 3) with inward ``normals``
    (C, 3): the distance from the origin to the nearest facet of the grasp wrench space's hull, 0 when the
    origin is not strictly inside it (no force closure; fewer than two contacts never are). ``radius``
    defaults to the contacts' largest distance from the origin. See :func:`contact_wrenches`."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(p) < 2:
        return 0.0
    rho = float(radius) if radius is not None else max(float(np.linalg.norm(p, axis=1).max()), 1e-6)
    w = contact_wrenches(p, normals, friction=friction, torsion=torsion, radius=rho, n_edges=n_edges)
    return _hull_epsilon(w)


@dataclass(frozen=True)
class AnalyticQuality:
    """Physics-free qualities of B grasps of one hand and object (:func:`analytic_quality`)."""

    epsilon: np.ndarray
    """(B,) Ferrari–Canny ε of the touching links' contacts."""
    contacts: np.ndarray
    """(B,) int: links touching the object (within the reach)."""
    fingers: np.ndarray
    """(B,) int: fingers with a touching link."""
    penetration: np.ndarray
    """(B,) m: the deepest an object point lies inside a link (0 when none does)."""

    def heuristic(self, penetration_limit: float = 0.005) -> np.ndarray:
        """(B,) a contact-count score: fingers touching, then links touching, zero past the penetration limit
        (the hold test fails a grasp that cuts in deeper)."""
        score = self.fingers + self.contacts / 100.0
        return np.where(self.penetration > penetration_limit, 0.0, score)


def analytic_quality(
    hand: HandModel,
    q: np.ndarray,
    T_object_wrist: np.ndarray,
    points: np.ndarray,
    normals: np.ndarray,
    *,
    friction: float = 1.0,
    torsion: float = 0.02,
    reach: float = 0.003,
) -> AnalyticQuality:
    """ε and the contact counts of grasps (q (B, D), T_object_wrist (B, 4, 4)) on an object given by its
    surface ``points`` and outward ``normals`` (N, 3, object frame). A link touches where an object point
    lies inside its collision primitive or within ``reach`` of it; the contact's normal is the surface's,
    reversed. ``friction`` and ``torsion`` default to the strict hold test's (MuJoCo's sliding and
    torsional coefficients)."""
    from .refine import ContactRefiner

    c = ContactRefiner(hand).contacts(q, T_object_wrist, points, normals, reach)
    rho = max(float(np.linalg.norm(np.asarray(points), axis=1).max()), 1e-6)
    touching = c.touching
    eps = ferrari_canny_batch(c.point, -c.normal, touching, friction=friction, torsion=torsion, radius=rho)
    fingers = np.array([len(np.unique(c.link_finger[t])) for t in touching], dtype=np.int64)
    pen = (
        np.where(touching, np.maximum(c.depth, 0.0), 0.0).max(axis=1)
        if touching.size
        else np.zeros(len(touching))
    )
    return AnalyticQuality(eps, touching.sum(axis=1), fingers, pen)
