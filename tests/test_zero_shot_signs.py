"""The default zero-shot checkpoint on procedural hands whose thumb opposition joint is written with the
opposite sign convention (``generate_hand(..., reverse_share=...)``: the same hand and motions, that joint's
axis and limits negated): it must oppose the thumb there, not pin it at a limit, as a checkpoint that learnt
one sign convention does (the three-hand ``kal`` pins a third of such thumbs); with canonical joint signs, its
articulation, decode included, is the plain writing's."""

from __future__ import annotations

import numpy as np
import pytest

from machagrasp.hand import load_hand_from_string
from machagrasp.hand.procedural import generate_hand
from machagrasp.objects import load_object
from machagrasp.predict import ZERO_SHOT, MachaGrasp, default_checkpoints
from machagrasp.sim import HoldTester, evaluation_proposals

N_HANDS = 12


def _reversed_thumb_pairs(n: int) -> list[tuple[str, str, set[str]]]:
    """(plain URDF, reversed URDF, the joints written reversed) of the first ``n`` row hands whose opposition
    joint is among them."""
    out = []
    for seed in range(400):
        plain = generate_hand(seed)
        if plain.layout != "row" or "_opp_joint" not in plain.urdf:
            continue
        rev = generate_hand(seed, reverse_share=0.5)
        flipped = set(rev.reversed_joints)
        if any("_opp_" in j for j in flipped):
            out.append((plain.urdf, rev.urdf, flipped))
        if len(out) == n:
            return out
    raise AssertionError(f"fewer than {n} such hands in 400 seeds")


@pytest.fixture(scope="module")
def predictions() -> list[dict[str, np.ndarray]]:
    """Per hand: the default checkpoint's opposition angles at 4 proposals on a box for the reversed writing,
    and that joint's limits as written."""
    obj = load_object("box")
    out = []
    for plain_urdf, rev_urdf, flipped in _reversed_thumb_pairs(N_HANDS):
        plain = load_hand_from_string(plain_urdf, source="plain.urdf")
        rev = load_hand_from_string(rev_urdf, source="reversed.urdf")
        ckpt, _, label = default_checkpoints(rev)
        assert label.startswith("zero-shot") and ckpt.stem == ZERO_SHOT
        model = MachaGrasp.from_checkpoint(ckpt)
        props, _ = evaluation_proposals(HoldTester(plain, obj).scene, obj, "box", 4, 0)
        T = props.T_object_wrist
        assert len(T) > 0
        opp = [i for i, n in enumerate(rev.dof_names) if "_opp_" in n and n in flipped]
        sign = np.array([-1.0 if n in flipped else 1.0 for n in rev.dof_names])
        q = model.predict(rev, obj, T).q
        out.append(
            {
                "q": q[:, opp],
                "lower": rev.lower[opp],
                "upper": rev.upper[opp],
                "as_plain": q * sign,
                "plain": model.predict(plain, obj, T).q,
                "plain_opp": (plain.lower[opp], plain.upper[opp]),
                "opp": opp,
            }
        )
    return out


def _pinned(q: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    return np.minimum(q - lo, hi - q) < 0.05 * (hi - lo)


def test_the_reversed_thumb_is_at_a_limit_no_more_than_the_plain_one(predictions) -> None:
    """A learnt sign convention shows as a reversed thumb driven to a limit (the three-hand ``kal`` does that on
    half of these hands); here a thumb is at a limit only where the plain writing's is too, and rarely."""
    pinned_hands = 0
    for p in predictions:
        rev = _pinned(p["q"], p["lower"], p["upper"])
        plain = _pinned(p["plain"][:, p["opp"]], *p["plain_opp"])
        assert np.array_equal(rev, plain)
        pinned_hands += bool(rev.any())
    assert pinned_hands <= len(predictions) // 6


def test_the_reversed_writing_gets_the_plain_writings_articulation(predictions) -> None:
    for p in predictions:
        np.testing.assert_allclose(p["as_plain"], p["plain"], atol=1e-4)
