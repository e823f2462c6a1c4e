"""HandModel structure, tokens and graph, DoF counts, closing directions, CLI."""

from __future__ import annotations

import json
import random
import re
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from _support import get_hand, hand_path

from machagrasp.cli import main as cli_main
from machagrasp.hand import D_MAX, TOKEN_DIM, bundled_hands, hand_batch, load_hand, load_hand_from_string

EXPECTED_DOF = {
    "bundled:shadowhand": 22,
    "bundled:allegro": 16,
    "bundled:barrett": 8,
    "bundled:robotiq3f": 11,
    "shared:allegro": 16,
    "shared:barrett": 4,
    "shared:shadowhand": 24,
    "shared:robotiq_3finger": 11,
}


@pytest.mark.parametrize("spec", sorted(EXPECTED_DOF))
def test_dof_counts(spec):
    hand = get_hand(spec)
    assert hand.dof == EXPECTED_DOF[spec]
    toks = hand.tokens()
    assert toks.tokens.shape == (len(hand.joints), TOKEN_DIM)
    assert toks.movable_mask.sum() == hand.dof


@pytest.mark.parametrize("spec", sorted(EXPECTED_DOF))
def test_load_under_one_second(spec):
    path = hand_path(spec)
    get_hand(spec)  # warm imports
    t0 = time.perf_counter()
    load_hand(path)
    assert time.perf_counter() - t0 < 1.0


def test_barrett_mimic_followers(shared_dir):
    hand = load_hand(shared_dir / "hands" / "barrett" / "barrett.urdf")
    followers = {j.name: j.mimic.joint for j in hand.joints if j.mimic}
    assert followers == {
        "bh_j33_joint": "bh_j32_joint",
        "bh_j13_joint": "bh_j12_joint",
        "bh_j21_joint": "bh_j11_joint",
        "bh_j23_joint": "bh_j22_joint",
    }
    q = hand.mid_q
    qm = hand.movable_q(q)
    i13, i12 = hand.movable_names.index("bh_j13_joint"), hand.dof_names.index("bh_j12_joint")
    assert qm[i13] == pytest.approx(0.344262295082 * q[i12])


def test_shadowhand_skips_world_root(shared_dir):
    hand = load_hand(shared_dir / "hands" / "shadowhand" / "shadowhand.urdf")
    assert hand.wrist_link == "forearm"
    assert hand.palm_link == "palm"  # not the forearm, the largest fixed geom
    assert "world_joint" not in {j.name for j in hand.joints}
    assert hand.roles[hand.dof_names.index("WRJ1")] == "wrist"
    assert set(hand.fingertips) == {"ffdistal", "mfdistal", "rfdistal", "lfdistal", "thdistal"}


def test_tokens_layout(any_hand):
    hand = any_hand
    toks = hand.tokens()
    for j, row in zip(hand.joints, toks.tokens):
        assert row[0] == pytest.approx(j.lower) and row[1] == pytest.approx(j.upper)
        assert np.allclose(row[5:8], j.origin_xyz, atol=1e-6)
        assert np.allclose(row[8:11], j.axis)
        assert row[11] in (0, 1, 2, 3) and row[21] in (0, 1, 2, 3)
        if not j.movable:
            assert row[0] == row[1] == 0 and not row[8:11].any()
        assert row[21] == hand.link(j.child).primitive.code
    assert np.all(np.isfinite(toks.tokens))


def test_graph_matrices(any_hand):
    toks = any_hand.tokens()
    spd, anc = toks.spd, toks.anc
    M = len(toks.joint_names)
    assert (
        np.array_equal(spd, spd.T) and np.all(np.diag(spd) == 0) and np.all(spd[~np.eye(M, dtype=bool)] > 0)
    )
    assert np.all(np.diag(anc) == 0)
    # ancestor hops are at most the undirected distance, and the relation is antisymmetric
    rel = anc > 0
    assert not np.any(rel & rel.T)
    assert np.all(anc[rel] == spd[rel])
    joints = {j.name: j for j in any_hand.joints}
    for i, name in enumerate(toks.joint_names):
        parent = next(
            (k for k, n in enumerate(toks.joint_names) if joints[n].child == joints[name].parent), None
        )
        if parent is not None:
            assert anc[i, parent] == 1 and spd[i, parent] == 1


def _shuffle_joints(text: str, seed: int) -> str:
    root = ET.fromstring(text)
    joints = root.findall("joint")
    for j in joints:
        root.remove(j)
    random.Random(seed).shuffle(joints)
    for j in joints:
        root.append(j)
    return ET.tostring(root, encoding="unicode")


def test_tokens_independent_of_joint_order(any_hand):
    hand = any_hand
    text = Path(hand.source).read_text()
    shuffled = load_hand_from_string(
        _shuffle_joints(text, 1), source=hand.source, urdf_dir=Path(hand.source).parent
    )
    a, b = hand.tokens(), shuffled.tokens()
    ia = {n: i for i, n in enumerate(a.joint_names)}
    ib = {n: i for i, n in enumerate(b.joint_names)}
    assert set(ia) == set(ib)
    for n in ia:
        assert np.allclose(a.tokens[ia[n]], b.tokens[ib[n]]), n
        for m in ia:
            assert a.spd[ia[n], ia[m]] == b.spd[ib[n], ib[m]]
            assert a.anc[ia[n], ia[m]] == b.anc[ib[n], ib[m]]
    assert set(hand.dof_names) == set(shuffled.dof_names)
    assert np.allclose(sorted(hand.kal_weights(hand.mid_q)), sorted(shuffled.kal_weights(shuffled.mid_q)))


def test_hand_batch_padding():
    specs = [s for s in EXPECTED_DOF if s.startswith("shared") or s.startswith("bundled")]
    hands = []
    for s in specs:
        try:
            hands.append(get_hand(s))
        except pytest.skip.Exception:
            continue
    if len(hands) < 2:
        pytest.skip("need two hands")
    batch = hand_batch(hands)
    M = max(len(h.joints) for h in hands)
    assert batch.tokens.shape == (len(hands), M, TOKEN_DIM) and batch.dof_mask.shape == (len(hands), D_MAX)
    for b, h in enumerate(hands):
        m = len(h.joints)
        assert not batch.pad_mask[b, :m].any() and batch.pad_mask[b, m:].all()
        assert (batch.spd[b, m:] == -1).all() and (batch.anc[b, :, m:] == -1).all()
        assert (batch.dof_index[b, m:] == -1).all()
        assert int(batch.dof[b]) == h.dof and int(batch.dof_mask[b].sum()) == h.dof
        assert (batch.tokens[b, m:] == 0).all()


def test_palm_and_approach(any_hand):
    hand = any_hand
    assert np.linalg.norm(hand.approach_axis) == pytest.approx(1.0)
    assert 0.01 < hand.standoff_scale < 0.3
    # the palm surface is between the palm centre and the grasp centre
    t = (hand.palm_surface - hand.palm_centre) @ hand.approach_axis
    assert 0 <= t <= np.linalg.norm(hand.grasp_centre - hand.palm_centre)


# Closing ground truth: which way each flex joint curls the finger (manufacturer convention; the shared
# robotiq_3finger URDF closes towards its lower limits).
CLOSES_UP = {
    "bundled:shadowhand": 1,
    "bundled:allegro": 1,
    "bundled:barrett": 1,
    "bundled:robotiq3f": 1,
    "shared:allegro": 1,
    "shared:barrett": 1,
    "shared:robotiq_3finger": -1,
    "shared:shadowhand": 1,
}


@pytest.mark.parametrize("spec", sorted(CLOSES_UP))
def test_closing_directions(spec):
    """Every flex joint closes the right way; for bundled hands the automatic rule is right or the hand's
    config overrides exactly where it is wrong (shadowhand's little finger)."""
    hand = get_hand(spec)
    flex = [d for d in range(hand.dof) if hand.roles[d] == "flex"]
    assert flex
    overridden = set(hand.config.closing)
    known_miss = {"LFJ3", "LFJ2", "LFJ1"} if spec == "shared:shadowhand" else set()
    for d in flex:
        if hand.dof_names[d] not in known_miss:
            assert hand.closing_direction[d] == CLOSES_UP[spec], (spec, hand.dof_names[d])
    for name in overridden:
        d = hand.dof_names.index(name)
        assert hand.closing_auto[d] != hand.closing_direction[d], f"{spec}: config entry {name} is redundant"
    if spec == "shared:shadowhand":  # no config ships with third-party data: the rule's known miss
        lf = [hand.dof_names.index(n) for n in ("LFJ3", "LFJ2", "LFJ1")]
        assert np.all(hand.closing_auto[lf] == -1)


def test_spread_joints_recognised(any_hand):
    """Abduction joints (axis across the finger's distal axis) are marked spread and have no closing sign."""
    hand = any_hand
    for d, role in enumerate(hand.roles):
        if role != "flex":
            assert hand.closing_direction[d] == 0
    assert any(r == "spread" for r in hand.roles) or hand.name == "barrett"


def test_cli_inspect_json(capsys, any_hand):
    assert cli_main(["hand", "inspect", hand_path_for(any_hand), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in (
        "name",
        "dof",
        "joint_names",
        "mimic",
        "fingertips",
        "tokens_shape",
        "movable_mask",
        "kal_weights",
        "closing_direction",
    ):
        assert key in out
    assert out["dof"] == any_hand.dof and out["tokens_shape"] == [len(any_hand.joints), 31]
    assert len(out["kal_weights"]) == any_hand.dof and sum(out["movable_mask"]) == any_hand.dof


def hand_path_for(hand) -> str:
    return hand.source


def test_cli_inspect_table_and_errors(capsys, any_hand):
    assert cli_main(["hand", "inspect", any_hand.source]) == 0
    text = capsys.readouterr().out
    for name in any_hand.dof_names:
        assert re.search(rf"\b{re.escape(name)}\b", text)
    assert cli_main(["hand", "inspect", "/no/such/hand.urdf"]) == 2
    err = capsys.readouterr().err
    assert "neither a URDF file nor a bundled hand" in err and "Traceback" not in err


def test_hand_identity_ignores_visuals_and_formatting_but_not_physics() -> None:
    """Data sets, checkpoints and calibrations are keyed by the physics hash: re-styled visuals keep them."""
    from machagrasp.hand import load_hand_from_string

    text = Path(bundled_hands()["allegro"]).read_text()
    base = load_hand_from_string(text, source=str(bundled_hands()["allegro"])).urdf_hash
    styled = text.replace(
        "</link>",
        '<visual><geometry><sphere radius="0.01"/></geometry></visual></link>',
        1,
    )
    reformatted = "\n\n".join(text.splitlines())
    assert load_hand_from_string(styled, source=str(bundled_hands()["allegro"])).urdf_hash == base
    assert load_hand_from_string(reformatted, source=str(bundled_hands()["allegro"])).urdf_hash == base
    first_upper = text.index('upper="')
    moved = text[: first_upper + 7] + "0" + text[first_upper + 7 :]  # a joint limit changes
    assert load_hand_from_string(moved, source=str(bundled_hands()["allegro"])).urdf_hash != base
