"""Grasps in which the articulation is a choice: for each wrist proposal, several pre-shapes are closed by
the oracle and hold-tested, and the one that holds with the widest margin is kept.

With one fixed pre-shape (spread joints at mid-range) a stored articulation is only "how far each finger
closed", which a decode-time refinement computes from any start. Here the spread and thumb joints, and how
far each flex joint starts open, vary between candidates, so the kept articulation depends on the object
and the wrist pose.

The margin of a stable grasp is ``1 - max over the six pulls of max(translation / 2 cm, rotation / 15°)``:
1 for an object that does not move, 0 at the limits. Candidates after the first stop as soon as they move
more than the best margin allows (:meth:`~machagrasp.sim.HoldTester.run` with ``limits``), so a losing
candidate costs only the start of its pulls.

With anchor checks (e.g. ``("paper", "dro")``, :func:`best_with_anchor_checks`) the label is still a
strict-stable grasp that must also pass those hold tests (the anchors' checks; DRO-Grasp filters its own data
set with its validator the same way): the plain winner if it does, else the widest-margin other strict-stable
candidate that does, else one of up to ``extra`` more pre-shapes drawn from a generator of their own. So the
data set's proposals, which of them are stable, and every grasp whose plain winner passes are exactly what the
plain rule makes; where nothing passes the plain winner is kept and the ``anchors`` column says so.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from ..hand import HandModel
from ..sim import HoldTester, OracleGrasp, Protocol, hold_margin, oracle_grasp


@dataclass(frozen=True)
class Candidate:
    """The outcome of one proposal's search."""

    grasp: OracleGrasp
    """The kept grasp: the widest-margin stable candidate, else the first (failed) one, hold-tested under
    the standard limits."""
    margin: float
    """In (0, 1] for a stable grasp, NaN otherwise."""
    tried: int
    """Pre-shapes closed and tested."""
    anchors: int = -1
    """The kept grasp under the anchor checks: 1 passed them all, 0 did not, -1 none asked for (or the
    proposal has no strict-stable candidate)."""


def candidate_preshapes(
    hand: HandModel,
    q_open: np.ndarray,
    n: int,
    rng: np.random.Generator,
    spread_share: float,
    flex_open: float,
) -> np.ndarray:
    """(n, D): the proposal's own pre-shape first, then ``n - 1`` drawn ones: spread and wrist joints
    uniform over the central ``spread_share`` of their range, each flex joint between its opening limit and
    ``flex_open`` of its range in from it."""
    out = np.repeat(q_open[None], n, axis=0)
    if n == 1:
        return out
    span = hand.upper - hand.lower
    c = hand.closing_direction
    flex = c != 0
    half = span * spread_share / 2
    drawn = rng.uniform(hand.mid_q - half, hand.mid_q + half, size=(n - 1, hand.dof))
    inward = rng.uniform(0.0, flex_open, size=(n - 1, hand.dof)) * span * c  # toward closing
    drawn[:, flex] = (hand.opening_limit + inward)[:, flex]
    out[1:] = np.clip(drawn, hand.lower, hand.upper)
    return out


def best_of_preshapes(tester: HoldTester, T_object_wrist: np.ndarray, preshapes: np.ndarray) -> Candidate:
    """Close every pre-shape (K, D) at the wrist pose, hold-test it, and keep the widest-margin stable one.

    The kept grasp is exactly as a shard stores it (quantised) and its hold result is the standard test's,
    so a replay reproduces it bit for bit."""
    return _plain_best(tester, T_object_wrist, preshapes)[0]


def _plain_best(
    tester: HoldTester, T_object_wrist: np.ndarray, preshapes: np.ndarray
) -> tuple[Candidate, list[OracleGrasp]]:
    """:func:`best_of_preshapes` and every closed candidate but the kept one (hold results under the
    tightened limits each was tested with)."""
    cfg = tester.config_for("strict")
    closed: list[OracleGrasp] = []
    best: tuple[float, OracleGrasp] | None = None
    for q_open in preshapes:
        scale = 1.0 if best is None else 1.0 - best[0]  # a candidate must move less than this to win
        grasp = oracle_grasp(tester, T_object_wrist, q_open, stored=True, limits=scale)
        closed.append(grasp)
        if grasp.hold.success:
            m = hold_margin(grasp.hold, cfg)
            if best is None or m > best[0]:
                best = (m, grasp)
    if best is None:
        return Candidate(closed[0], float("nan"), len(preshapes)), closed[1:]
    m, winner = best
    losers = [g for g in closed if g is not winner]
    if winner is not closed[0]:  # tested under tightened limits: store the standard test's figures
        winner = _retested(tester, winner)
        m = hold_margin(winner.hold, cfg)
    return Candidate(winner, m, len(preshapes)), losers


def _retested(tester: HoldTester, grasp: OracleGrasp) -> OracleGrasp:
    """A closed candidate with its strict result under the standard limits."""
    return OracleGrasp(
        grasp.T_object_wrist, grasp.q, grasp.close_time, tester.run(grasp.T_object_wrist, grasp.q)
    )


def _passes(tester: HoldTester, grasp: OracleGrasp, checks: Sequence[Protocol]) -> bool:
    """Whether ``grasp`` passes every hold test in ``checks``."""
    return all(tester.run(grasp.T_object_wrist, grasp.q, protocol=p).success for p in checks)


def _passing(
    tester: HoldTester, ranked: list[tuple[float, OracleGrasp]], checks: Sequence[Protocol]
) -> tuple[float, OracleGrasp] | None:
    """The first of ``ranked`` (margin, grasp) that passes every protocol in ``checks``, else None."""
    return next(((m, g) for m, g in ranked if _passes(tester, g, checks)), None)


def _ranked(tester: HoldTester, grasps: list[OracleGrasp]) -> list[tuple[float, OracleGrasp]]:
    """The strict-stable ones of ``grasps`` with their margins, widest first (ties: in order)."""
    cfg = tester.config_for("strict")
    stable = [(hold_margin(g.hold, cfg), g) for g in grasps if g.hold.success]
    return sorted(stable, key=lambda mg: -mg[0])


def best_with_anchor_checks(
    tester: HoldTester,
    T_object_wrist: np.ndarray,
    preshapes: np.ndarray,
    checks: Sequence[Protocol],
    extra: Callable[[], np.ndarray] | None = None,
) -> Candidate:
    """:func:`best_of_preshapes`, preferring candidates that also pass the hold tests ``checks``.

    The plain rule's winner is kept if it passes them (so such a grasp is stored bit for bit as without the
    checks). Else the proposal's other strict-stable candidates (under the standard limits), then those of
    the pre-shapes ``extra()`` returns, are tried widest margin first, and the first that passes is kept;
    extras are drawn only for a proposal that has a strict-stable candidate, so which proposals are stable
    does not depend on the checks. If none passes, the plain winner is kept, marked as failing.
    """
    plain, losers = _plain_best(tester, T_object_wrist, preshapes)
    if not plain.grasp.hold.success:
        return plain
    if _passes(tester, plain.grasp, checks):
        return replace(plain, anchors=1)
    others = [_retested(tester, g) for g in losers]
    tried = plain.tried
    found = _passing(tester, _ranked(tester, others), checks)
    if found is None and extra is not None:
        more = [oracle_grasp(tester, T_object_wrist, q_open, stored=True) for q_open in extra()]
        tried += len(more)
        found = _passing(tester, _ranked(tester, more), checks)
    if found is None:
        return replace(plain, tried=tried, anchors=0)
    m, g = found
    return Candidate(g, m, tried, anchors=1)
