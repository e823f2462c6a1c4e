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
from _support import ALL_HANDS, FIXTURES, get_hand, hand_path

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
    "more:schunk_svh_hand": 9,
    "more:panda_gripper": 1,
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
# robotiq_3finger URDF closes towards its lower limits, the Panda gripper's fingers meet at 0).
CLOSES_UP = {
    "bundled:shadowhand": 1,
    "bundled:allegro": 1,
    "bundled:barrett": 1,
    "bundled:robotiq3f": 1,
    "shared:allegro": 1,
    "shared:barrett": 1,
    "shared:robotiq_3finger": -1,
    "shared:shadowhand": 1,
    "more:schunk_svh_hand": 1,
    "more:panda_gripper": -1,
}
REDUNDANT_SINCE_THE_CHECK = {"bundled:shadowhand": {"LFJ3", "LFJ2", "LFJ1"}}
"""Config entries the automatic analysis does not need: the mid-range rule gets the Shadow Hand's little
finger wrong (its cupped tip reaches past the grasp centre at mid-range), and the curl check overrules it.
The entries in static_assets/hands/shadowhand/shadowhand.hand.toml can go."""


@pytest.mark.parametrize("spec", sorted(CLOSES_UP))
def test_closing_directions(spec):
    """Every flex joint closes the right way, automatically (a config entry is never needed, and none but
    the known ones is redundant)."""
    hand = get_hand(spec)
    flex = [d for d in range(hand.dof) if hand.roles[d] == "flex"]
    assert flex
    for d in flex:
        assert hand.closing_direction[d] == CLOSES_UP[spec], (spec, hand.dof_names[d])
        assert hand.closing_auto[d] == CLOSES_UP[spec], (spec, hand.dof_names[d])
    redundant = {
        n for n in hand.config.closing if hand.closing_auto[hand.dof_names.index(n)] == hand.config.closing[n]
    }
    assert redundant <= REDUNDANT_SINCE_THE_CHECK.get(spec, set()), (
        f"{spec}: config entries {redundant} are redundant"
    )


def test_check_overrules_the_mid_range_rule_where_it_misses(shared_dir):
    """The shared Shadow Hand's little finger and the SVH's pinky are curled past the grasp centre at
    mid-range, so the mid-range gradient points the wrong way; the check's answer is taken, with a warning
    naming the [closing] key, and the check agrees with the rule everywhere else."""
    for spec, missed in (
        ("shared:shadowhand", {"LFJ3", "LFJ2", "LFJ1"}),
        ("more:schunk_svh_hand", {"right_hand_Pinky"}),
    ):
        hand = get_hand(spec)
        warned = {w.subject for w in hand.warnings}
        assert warned == missed, spec
        for w in hand.warnings:
            assert w.key == f"closing.{w.subject}" and "taken from the check" in w.message
            assert "[closing]" in str(w) and ".hand.toml" in str(w)
        for d, name in enumerate(hand.dof_names):
            if hand.roles[d] == "flex":
                assert np.sign(hand.closing_check[d]) == hand.closing_auto[d], (spec, name)


EXPECTED_SPREAD = {
    "bundled:allegro": {"joint_0", "joint_4", "joint_8", "joint_12", "joint_13"},
    "bundled:barrett": {"j11", "j21"},
    "bundled:robotiq3f": {"palm_finger_B_joint", "palm_finger_C_joint"},
    "bundled:shadowhand": {"FFJ4", "MFJ4", "RFJ4", "LFJ5", "LFJ4", "THJ5", "THJ4", "THJ3"},
    "shared:allegro": {"joint_0.0", "joint_4.0", "joint_8.0", "joint_12.0", "joint_13.0"},
    "shared:barrett": {"bh_j11_joint"},
    "shared:robotiq_3finger": {"gripper_fingerB_knuckle", "gripper_fingerC_knuckle"},
    "shared:shadowhand": {"FFJ4", "MFJ4", "RFJ4", "LFJ5", "LFJ4", "THJ5", "THJ4", "THJ3"},
    "more:schunk_svh_hand": {"right_hand_Thumb_Opposition", "right_hand_Finger_Spread"},
    "more:panda_gripper": set(),  # one prismatic DoF: nothing to spread
}
"""Abduction, thumb rotation and cupping joints (axis across the finger's distal flexion axis)."""


@pytest.mark.parametrize("spec", ALL_HANDS)
def test_spread_joints_recognised(spec):
    """Exactly the abduction joints are marked spread, and only flex joints have a closing sign."""
    hand = get_hand(spec)
    for d, role in enumerate(hand.roles):
        if role != "flex":
            assert hand.closing_direction[d] == 0
    spread = {n for n, r in zip(hand.dof_names, hand.roles) if r == "spread"}
    assert spread == EXPECTED_SPREAD[spec]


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

    path = Path(bundled_hands()["allegro"])
    text = path.read_text()

    def identity(urdf: str) -> str:
        return load_hand_from_string(urdf, source=str(path), urdf_dir=path.parent).urdf_hash

    base = identity(text)
    styled = text.replace(
        "</link>",
        '<visual><geometry><sphere radius="0.01"/></geometry></visual></link>',
        1,
    )
    reformatted = "\n\n".join(text.splitlines())
    assert identity(styled) == base
    assert identity(reformatted) == base
    first_upper = text.index('upper="')
    moved = text[: first_upper + 7] + "0" + text[first_upper + 7 :]  # a joint limit changes
    assert identity(moved) != base


# --- a tree a plain lowest-common-ancestor rule gets wrong: fingers on a small mount fixed to the palm --
THUMB_MOUNT = FIXTURES / "thumb_mount_hand.urdf"
FINGERS = ("index", "middle", "ring", "pinky")


def test_thumb_mount_hand_palm_is_the_rigid_body_not_the_mount():
    """All five fingers hang off thumb_base, a small mount fixed to the palm: the palm is the rigid body
    {base, thumb_base} (base_link, the geometry-less root, is skipped), and base (the big box nearest where
    the fingers attach) stands for it, not the fingers' lowest common ancestor."""
    hand = load_hand(THUMB_MOUNT)
    assert hand.wrist_link == "base"
    assert hand.palm_link == "base" and set(hand.palm_links) == {"base", "thumb_base"}
    assert hand.fingertips == (*[f"{f}_L2" for f in FINGERS], "thumb_L2")
    assert np.allclose(hand.tip_points, [[0, 0, 0.05]] * 4 + [[-0.06, 0, 0]])  # the *_tip frames
    # the fingers' chains start below the palm body: the mount's fixed joint is not part of a finger
    assert all(len(d) == 1 for d in hand.finger_dofs[:4])


def test_thumb_mount_hand_closes_towards_the_upper_limits():
    """q2 = 1.06 q1 + 0.72 curls the fingers past the grasp centre at mid-range, so the mid-range rule says
    'lower limit'; the check overrules it (with a warning naming the key), the thumb's swing is held."""
    hand = load_hand(THUMB_MOUNT)
    roles = dict(zip(hand.dof_names, hand.roles))
    closing = dict(zip(hand.dof_names, hand.closing_direction))
    assert roles == {**{f"{f}_q1": "flex" for f in FINGERS}, "thumb_q1": "spread", "thumb_q2": "flex"}
    assert closing == {**{f"{f}_q1": 1 for f in FINGERS}, "thumb_q1": 0, "thumb_q2": 1}
    warned = {w.key: w for w in hand.warnings}
    assert set(warned) == {f"closing.{f}_q1" for f in FINGERS}
    for w in warned.values():
        assert "mid-range rule lower limit" in w.message and w.suggestion.endswith("= +1")


def test_thumb_mount_hand_approach_leaves_the_palm_front():
    """The approach axis leaves the palm's front (-y) towards the fingers (+z) and agrees with the
    fingertip cloud; the palm surface is on the palm box."""
    hand = load_hand(THUMB_MOUNT)
    assert hand.approach_axis @ np.array([0.0, -1.0, 0.0]) > np.cos(np.radians(45))
    assert hand.approach_axis[2] > 0
    assert not any(w.key == "approach_axis" for w in hand.warnings)
    assert hand.palm_surface[1] == pytest.approx(-0.015, abs=1e-6)  # the box's front face


def test_config_settles_the_warnings_and_sets_the_approach_axis(tmp_path):
    """The keys the warnings name settle them; approach_axis replaces the automatic axis."""
    urdf = tmp_path / "thumb_mount_hand.urdf"
    urdf.write_text(THUMB_MOUNT.read_text())
    lines = ["approach_axis = [0.0, -1.0, 0.0]", "[closing]"] + [
        w.suggestion for w in load_hand(urdf).warnings
    ]
    (tmp_path / "thumb_mount_hand.hand.toml").write_text("\n".join(lines) + "\n")
    hand = load_hand(urdf)
    assert hand.warnings == ()
    assert np.allclose(hand.approach_axis, [0.0, -1.0, 0.0])
    assert np.allclose(hand.palm_surface, [0.0, -0.015, hand.palm_centre[2]])
    assert cli_main(["hand", "inspect", str(urdf)]) == 0


@pytest.mark.parametrize(
    "value", ["[0, 0]", "[0, 0, 0]", '["x", 0, 1]', "[0, 0, nan]", "1.0", "[true, 0, 0]"]
)
def test_bad_approach_axis_is_a_config_error(tmp_path, value):
    from machagrasp.errors import HandConfigError

    cfg = tmp_path / "c.hand.toml"
    cfg.write_text(f"approach_axis = {value}\n")
    with pytest.raises(HandConfigError) as info:
        load_hand(THUMB_MOUNT, config=cfg)
    assert "approach_axis" in str(info.value) and "->" in str(info.value)


def test_inspect_names_the_key_that_settles_each_warning(capsys):
    assert cli_main(["hand", "inspect", str(THUMB_MOUNT)]) == 0
    text = capsys.readouterr().out
    assert "analysis unsure (4)" in text and "thumb_mount_hand.hand.toml" in text
    for f in FINGERS:
        assert f"[closing] {f}_q1 = +1" in text
    assert cli_main(["hand", "inspect", str(THUMB_MOUNT), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert {w["key"] for w in out["warnings"]} == {f"closing.{f}_q1" for f in FINGERS}
    assert out["palm_links"] == ["base", "thumb_base"] and len(out["closing_check"]) == 6
    assert cli_main(["hand", "inspect", "allegro"]) == 0
    assert "sure of every closing direction" in capsys.readouterr().out


def test_approach_check_flags_an_axis_off_the_fingertip_cloud():
    """The approach axis is checked against the fingertips over random poses: 45 deg off is a warning that
    names approach_axis and suggests the cloud's direction."""
    from machagrasp.hand._analysis import Approach, _approach_warning
    from machagrasp.hand._checks import APPROACH_MAX_DEG, approach_check

    cloud = np.random.default_rng(0).normal([0.0, 0.0, 0.1], 0.01, size=(200, 3))
    good = approach_check(cloud, np.zeros(3), np.array([0.0, 0.0, 1.0]))
    off = approach_check(cloud, np.zeros(3), np.array([1.0, 0.0, 0.0]))
    assert good.angle_deg < 10 and off.angle_deg > APPROACH_MAX_DEG
    assert np.allclose(off.cloud_axis, [0, 0, 1], atol=0.05)
    approach = Approach(np.zeros(3), np.zeros(3), np.zeros(3), np.array([1.0, 0.0, 0.0]), 0.05)
    w = _approach_warning(approach, off)
    assert w.key == "approach_axis" and w.suggestion.startswith("approach_axis = [")
    assert "set approach_axis = [" in str(w)
