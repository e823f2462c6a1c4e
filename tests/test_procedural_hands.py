"""Procedural hands (machagrasp.hand.procedural): seeded, varied, and the analysis recovers their ground
truth on every one; synthesis yields stable grasps on nearly all; the thumb-mount fixture synthesises."""

from __future__ import annotations

import hashlib
import re
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from _support import FIXTURES

from machagrasp.bench_hands import bench_hand, format_summary, summarise
from machagrasp.hand import load_hand, load_hand_from_string
from machagrasp.hand.procedural import LAYOUTS, generate_hand, generate_hands, truth_mismatches

N_ANALYSED = 500
N_SYNTHESISED = 32


@pytest.fixture(scope="module")
def hands():
    return generate_hands(N_ANALYSED)


def test_same_seed_same_hand_other_seed_other_hand():
    a, b = generate_hand(7), generate_hand(7)
    assert a.urdf == b.urdf and a.truth is not None and b.truth is not None
    assert a.truth.closing == b.truth.closing and np.array_equal(a.truth.palm_normal, b.truth.palm_normal)
    assert generate_hand(8).urdf != a.urdf
    assert generate_hand(7, layout="jaw").layout == "jaw"
    # the generator is part of the test data: change its trees deliberately (this digest with them)
    digest = hashlib.sha1("".join(_tree_text(generate_hand(s).urdf) for s in range(5)).encode()).hexdigest()
    assert digest == TREES_DIGEST


TREES_DIGEST = "26ed2548e6d5b401320df96d39decce4cc03ab4e"
"""sha1 of the link and joint names and types of hands 0-4 (not the numbers, whose last digit could differ
between CPUs)."""


def _tree_text(urdf: str) -> str:
    return " ".join(re.findall(r'<(?:link|joint) name="[^"]+"(?: type="[^"]+")?', urdf))


def _count(pattern: str, text: str) -> int:
    return len(re.findall(pattern, text))


def test_the_generator_covers_what_the_issue_asks_for(hands):
    """Over the 500 hands: every layout, 2-5 fingers, 1-4 phalanges, spread and opposition joints, mimic
    couplings (the 0.72 rad offset among them), prismatic jaws, both closing signs, tip frames and pads, and
    every mounting (world link, posts, wrist joints, a finger mount, a back plate), primitives only."""
    layouts = Counter(h.layout for h in hands)
    assert set(layouts) == set(LAYOUTS) and min(layouts.values()) >= 40
    fingered = [h for h in hands if h.layout != "jaw"]
    n_fingers = Counter(len(h.truth.fingertips) for h in fingered)
    assert set(n_fingers) == {2, 3, 4, 5}
    phalanges = Counter(
        max(int(m) for m in re.findall(rf'name="{f}_l(\d)"', h.urdf))
        for h in fingered
        for f in {re.match(r"(th|f\d)_", t).group(1) for t in h.truth.fingertips}
    )
    assert set(phalanges) == {1, 2, 3, 4}
    text = "".join(h.urdf for h in hands)
    for what in ("_spread_joint", "th_opp_joint", "<mimic", 'offset="0.72350"', 'type="prismatic"'):
        assert what in text, what
    for what in ('name="world"', 'name="post"', "wrist0_joint", "finger_mount", "back_plate", "_pad", "_tip"):
        assert what in text, what
    assert "<mesh" not in text
    signs = Counter(s for h in hands for s in h.truth.closing.values())
    assert signs[1] > 100 and signs[-1] > 100 and signs[0] > 100
    roles = Counter(r for h in hands for r in h.truth.roles.values())
    assert set(roles) == {"flex", "spread", "wrist"}


def test_analysis_recovers_the_truth_of_every_procedural_hand(hands):
    """Palm, fingertips, roles, closing signs and the approach side on 500 hands, none wrong."""
    wrong = {}
    for h in hands:
        hand = load_hand_from_string(h.urdf, source=f"{h.name}.urdf")
        found = truth_mismatches(hand, h.truth)
        if found:
            wrong[h.name] = found
    assert not wrong, wrong


def test_truth_mismatches_sees_a_wrong_analysis():
    """The comparison is not blind: a hand whose config flips a closing sign and names another palm is
    reported on both."""
    from machagrasp.hand import HandConfig

    ph = generate_hand(3)
    flex = next(n for n, r in ph.truth.roles.items() if r == "flex")
    cfg = HandConfig(palm_link=ph.truth.fingertips[0], closing={flex: -ph.truth.closing[flex]})
    hand = load_hand_from_string(ph.urdf, source=f"{ph.name}.urdf", config=cfg)
    found = "; ".join(truth_mismatches(hand, ph.truth))
    assert "palm" in found and f"{flex}: closes" in found


def test_synthesis_yields_stable_grasps_on_procedural_hands():
    """The closing oracle finds a grasp that holds (strict) on a box or a cylinder for >= 95 % of the first
    32 fingered hands, 6 proposals per object (parallel-jaw grippers are left out: see bench_hands)."""
    seeds = [s for s in range(200) if generate_hand(s).layout != "jaw"][:N_SYNTHESISED]
    results = [bench_hand(s) for s in seeds]
    summary = summarise(results)
    assert summary["analysis_correct"] == 1.0, format_summary(summary)
    assert not summary["errors"], summary["errors"]
    assert summary["fingered_yield"] >= 0.95, format_summary(summary)
    assert all(r.proposals > 0 for r in results), [r.name for r in results if not r.proposals]


def test_thumb_mount_hand_synthesises():
    """Fingers on a small mount fixed to the palm (a tree whose palm a plain lowest-common-ancestor rule gets
    wrong, leaving almost no valid proposal): proposals come easily and grasps hold."""
    from machagrasp.objects import object_from_id
    from machagrasp.sim import HoldTester, oracle_grasp, propose_wrist_poses

    hand = load_hand(FIXTURES / "thumb_mount_hand.urdf")
    obj = object_from_id("procedural:cylinder:12")
    tester = HoldTester(hand, obj)
    points, normals = obj.sample_surface(1024, 0)
    props = propose_wrist_poses(tester.scene, points, normals, 8, np.random.default_rng(0))
    assert len(props.T_object_wrist) == 8 and props.attempts <= 80
    stable = [oracle_grasp(tester, T, q).hold.success for T, q in zip(props.T_object_wrist, props.q_open)]
    assert sum(stable) >= 2, stable


def test_hand_generate_writes_loadable_hands_deterministically(tmp_path, capsys):
    from machagrasp.cli import main
    from machagrasp.hand import load_hand

    assert main(["hand", "generate", str(tmp_path / "a"), "3", "--seed", "4"]) == 0
    paths = capsys.readouterr().out.split()
    assert len(paths) == 3 and all(load_hand(p).dof >= 1 for p in paths)
    assert main(["hand", "generate", str(tmp_path / "b"), "3", "--seed", "4"]) == 0
    for p in paths:
        assert (tmp_path / "b" / Path(p).name).read_text() == Path(p).read_text()
    assert not any("jaw" in Path(p).name for p in paths)


N_REVERSED = 60


def _joint_motions(urdf: str) -> dict[str, tuple[np.ndarray, tuple[float, float]]]:
    """Movable joint -> (axis, (lower, upper)) as written."""
    pattern = r'<joint name="([^"]+)"[^>]*>(?:(?!</joint>).)*?<axis xyz="([^"]+)"/>\s*<limit lower="([^"]+)" upper="([^"]+)"'
    return {
        m[0]: (np.array([float(x) for x in m[1].split()]), (float(m[2]), float(m[3])))
        for m in re.findall(pattern, urdf, re.S)
    }


def test_a_reversed_sign_convention_is_the_same_hand_moving_the_same_way():
    """``reverse_share``: the same hand (tree, geometry, truth up to the reversed joints' closing signs), each
    reversed joint's limits negated and swapped, and at q and its image (reversed DoF negated) every fingertip
    in the same place, mimic followers included; the analysis recovers the truth of every such hand."""
    import torch

    n_reversed = n_negative_opposition = 0
    for seed in range(N_REVERSED):
        plain, rev = generate_hand(seed), generate_hand(seed, reverse_share=0.5)
        assert generate_hand(seed, reverse_share=0.0).urdf == plain.urdf
        assert _tree_text(rev.urdf) == _tree_text(plain.urdf)
        a, b = (
            load_hand_from_string(plain.urdf, source="a.urdf"),
            load_hand_from_string(rev.urdf, source="b.urdf"),
        )
        assert truth_mismatches(b, rev.truth) == ()
        assert a.dof_names == b.dof_names
        ma, mb = _joint_motions(plain.urdf), _joint_motions(rev.urdf)
        assert ma.keys() == mb.keys()
        flipped = {j for j in ma if not np.allclose(ma[j][0], mb[j][0], atol=1e-5)}
        assert rev.reversed_joints == flipped and plain.reversed_joints == frozenset()
        for j in ma:
            lo, hi = ma[j][1]
            if j in flipped:
                np.testing.assert_allclose(mb[j][0], -ma[j][0], atol=2e-6)
                assert mb[j][1] == pytest.approx((-hi, -lo), abs=2e-5), j
            else:
                assert mb[j][1] == ma[j][1], j
        n_reversed += len(flipped)
        n_negative_opposition += sum(1 for j in flipped if "_opp_" in j and mb[j][1][1] <= 1e-6)
        sign = np.array([-1.0 if name in flipped else 1.0 for name in a.dof_names])
        for k, d in zip(sign, a.dof_names):
            assert rev.truth.closing[d] == int(k) * plain.truth.closing[d]
        rng = np.random.default_rng(seed)
        q = rng.uniform(a.lower, a.upper, size=(4, a.dof))
        tips_a = a.kinematics(torch.float64).tip_positions(q).detach().numpy()
        tips_b = b.kinematics(torch.float64).tip_positions(q * sign).detach().numpy()
        np.testing.assert_allclose(tips_b, tips_a, atol=1e-6)
    assert n_reversed > 100 and n_negative_opposition > 0


def test_hand_generate_writes_reversed_sign_conventions(tmp_path, capsys):
    from machagrasp.cli import main

    assert main(["hand", "generate", str(tmp_path / "r"), "4", "--seed", "4", "--reverse-share", "0.5"]) == 0
    paths = [Path(p) for p in capsys.readouterr().out.split()]
    assert [p.read_text() for p in paths] == [
        generate_hand(4_000_000 + int(p.stem.rsplit("_", 1)[1]) % 1_000_000, reverse_share=0.5).urdf
        for p in paths
    ]
    assert main(["hand", "generate", str(tmp_path / "x"), "1", "--reverse-share", "1.5"]) == 2
