"""Candidate articulations at wrist poses: every generator's starts, each through one decode.

* ``network``: the grasp network's hypotheses;
* ``prior``: pre-shapes drawn from the per-hand prior as the data engine draws them (spread and wrist joints
  over the central four fifths of their range, flex joints up to half their range in from open);
* ``constant``: the mid-range pose and the constant open pose.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..data import candidate_preshapes
from ..decode import DecodeMode
from ..errors import ConfigError

GENERATORS = ("network", "prior", "constant")
"""Candidate generators, by their code in the ``generator`` column."""


@dataclass(frozen=True)
class Candidates:
    """One (hand, object)'s candidates, as a shard stores them (C candidates)."""

    proposal: np.ndarray
    """(C,) int: the proposal's index (its wrist pose is ``T_object_wrist``)."""
    generator: np.ndarray
    """(C,) int: index into :data:`GENERATORS`."""
    member: np.ndarray
    """(C,) int: the hypothesis, prior draw or constant (0 mid, 1 open) within its generator."""
    T_object_wrist: np.ndarray
    """(C, 4, 4)."""
    q: np.ndarray
    """(C, D) the decoded articulations."""
    extra: dict[str, np.ndarray] = field(default_factory=dict)


def decode_mode(model: Any, hand: Any, max_close: float, per_joint: bool) -> Any:
    """The decode every candidate goes through: the model's calibrated depth band for ``hand`` (its
    default band where it has none), with ``max_close`` and ``per_joint``."""
    cal = model.decode_mode(hand)
    lo, hi = (cal.min_depth, cal.tolerance) if cal.refine else (0.0, DecodeMode().tolerance)
    return DecodeMode(refine=True, min_depth=lo, tolerance=hi, max_close=max_close, per_joint=per_joint)


def generate_candidates(
    model: Any,
    hand: Any,
    obj: Any,
    T: np.ndarray,
    q_open: np.ndarray,
    rng: np.random.Generator,
    *,
    prior: int,
    mode: Any,
    k: int | None = None,
    constants: bool = True,
) -> Candidates:
    """Every generator's candidates at the wrist poses ``T`` (P, 4, 4) (with their open pre-shapes
    ``q_open`` (P, D)), each through ``mode``'s decode: the network's first ``k`` hypotheses (all by
    default; 0: none), ``prior`` prior pre-shapes (drawn from ``rng``) and, with ``constants``, the mid-range
    and open poses."""
    P, D = len(T), hand.dof
    a = model.amplitude_hypotheses(hand, obj, T)[:, :k]  # (P, H, K)
    H = a.shape[1]
    model_start = model.decode(hand, a.reshape(P * H, -1))  # the network's articulations, not yet refined
    drawn = (
        np.stack([candidate_preshapes(hand, q_open[i], prior + 1, rng, 0.8, 0.5)[1:] for i in range(P)])
        if prior
        else np.zeros((P, 0, D))
    )
    consts = np.stack([hand.mid_q, hand.open_q(0.25)])[: 2 if constants else 0]
    starts = [
        (0, model_start.reshape(P, H, D)),
        (1, drawn),
        (2, np.broadcast_to(consts, (P, len(consts), D))),
    ]
    proposal, generator, member, qs = [], [], [], []
    for g, q in starts:
        n = q.shape[1]
        if n == 0:
            continue
        proposal.append(np.repeat(np.arange(P), n))
        generator.append(np.full(P * n, g))
        member.append(np.tile(np.arange(n), P))
        qs.append(q.reshape(P * n, D))
    if not qs:
        raise ConfigError(
            "no candidate generator is on", fix="use the network's hypotheses, prior draws or constants"
        )
    q0 = np.concatenate(qs)
    idx = np.concatenate(proposal)
    Tc = T[idx]
    q_dec = model.contact_refine(hand, obj, Tc, q0, mode)
    return Candidates(idx, np.concatenate(generator), np.concatenate(member), Tc, q_dec)
