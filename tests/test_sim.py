"""The MuJoCo scene, the hold test, the closing oracle and the proposals."""

from __future__ import annotations

import functools

import mujoco
import numpy as np
import pytest
from _support import get_hand, hand_path

from machagrasp.hand import load_hand
from machagrasp.objects import procedural
from machagrasp.sim import (
    HoldTester,
    SimConfig,
    StrictConfig,
    build_scene,
    oracle_grasp,
    propose_wrist_poses,
    wrist_from_surface,
)

HANDS = [
    "bundled:allegro",
    "bundled:barrett",
    "bundled:shadowhand",
    "bundled:robotiq3f",
    "shared:allegro",
    "shared:barrett",
    "shared:shadowhand",
    "shared:robotiq_3finger",
]


@functools.cache
def _tester(spec: str, family: str = "box", seed: int = 3) -> HoldTester:
    return HoldTester(get_hand(spec), procedural.generate(family, seed))


@functools.cache
def _stable_grasp(spec: str, family: str = "box", seed: int = 3):
    """A grasp found by the oracle that passes the strict hold test."""
    tester = _tester(spec, family, seed)
    pts, nrm = tester.scene.obj.sample_surface(1024, 0)
    rng = np.random.default_rng(0)
    for _ in range(6):
        props = propose_wrist_poses(tester.scene, pts, nrm, 6, rng)
        for T, q_open in zip(props.T_object_wrist, props.q_open):
            g = oracle_grasp(tester, T, q_open)
            if g.hold.success:
                return g
    pytest.fail(f"the oracle found no stable grasp for {spec} in 36 proposals")


@pytest.mark.parametrize("spec", HANDS)
def test_scene_smoke(spec):
    """Every hand builds, steps without NaN, and keeps its joints where the actuators hold them."""
    hand = get_hand(spec)
    scene = build_scene(hand, procedural.generate("sphere", 1))
    m, d = scene.model, scene.data
    assert m.nu == hand.dof
    assert m.neq == 2 + sum(j.mimic is not None for j in hand.joints)  # wrist weld + object hold + mimic
    far = np.eye(4)
    far[:3, 3] = [0.0, 0.0, 0.6]
    scene.reset()
    scene.set_wrist(far)
    scene.set_hand_q(hand.mid_q)
    scene.set_targets(hand.mid_q)
    mujoco.mj_step(m, d, nstep=100)
    assert np.all(np.isfinite(d.qpos))
    assert np.allclose(scene.hand_q(), hand.mid_q, atol=0.05)
    assert np.allclose(d.qpos[scene.root_qpos : scene.root_qpos + 3], far[:3, 3], atol=1e-3)


def test_shared_barrett_mimic_equalities(shared_dir):
    hand = load_hand(shared_dir / "hands" / "barrett" / "barrett.urdf")
    scene = build_scene(hand, procedural.generate("box", 0))
    m, d = scene.model, scene.data
    joint_eqs = [i for i in range(m.neq) if m.eq_type[i] == mujoco.mjtEq.mjEQ_JOINT]
    assert len(joint_eqs) == 4
    # drive the leaders; the followers follow through the equalities
    far = np.eye(4)
    far[:3, 3] = [0.0, 0.0, 0.6]
    scene.reset()
    scene.set_wrist(far)
    q = hand.lower + 0.5 * (hand.upper - hand.lower)
    scene.set_targets(q)
    mujoco.mj_step(m, d, nstep=400)
    full = d.qpos[scene.movable_qpos]
    assert np.allclose(full, hand.movable_q(scene.hand_q()), atol=2e-3)
    j13 = hand.movable_names.index("bh_j13_joint")
    assert full[j13] > 0.1


@pytest.mark.parametrize("spec", ["bundled:allegro", "bundled:barrett", "shared:allegro"])
def test_known_good_grasp_passes_and_replays(spec):
    g = _stable_grasp(spec)
    tester = _tester(spec)
    again = tester.run(g.T_object_wrist, g.q)
    assert again.success and again.reason == "ok" and again.protocol == "strict"
    assert np.nanmax(again.translation) < 0.02 and np.nanmax(again.rotation_deg) < 15
    # a fresh tester (fresh model and data) gives the same verdict and figures: deterministic
    fresh = HoldTester(get_hand(spec), procedural.generate("box", 3)).run(g.T_object_wrist, g.q)
    assert fresh.success and np.allclose(fresh.translation, again.translation, equal_nan=True)


@pytest.mark.parametrize("spec", ["bundled:allegro", "bundled:barrett"])
def test_open_hand_fails(spec):
    g = _stable_grasp(spec)
    hand = get_hand(spec)
    opening_limit = np.where(
        hand.closing_direction > 0, hand.lower, np.where(hand.closing_direction < 0, hand.upper, g.q)
    )
    res = _tester(spec).run(g.T_object_wrist, opening_limit)
    assert not res.success and res.reason in ("no_contact", "slip", "dropped")


@pytest.mark.parametrize("spec", ["bundled:allegro", "bundled:barrett", "shared:allegro"])
def test_closed_hand_inside_object_fails_with_penetration(spec):
    """At a stable grasp's wrist pose, the fully closed hand passes through the object: penetration."""
    hand = get_hand(spec)
    g = _stable_grasp(spec)
    closed = np.where(
        hand.closing_direction > 0, hand.upper, np.where(hand.closing_direction < 0, hand.lower, g.q)
    )
    res = _tester(spec).run(g.T_object_wrist, closed)
    assert not res.success and res.reason == "penetration" and res.penetration > 0.005


def test_paper_protocol_is_labelled_and_deterministic():
    g = _stable_grasp("bundled:barrett")
    tester = _tester("bundled:barrett")
    a = tester.run(g.T_object_wrist, g.q, protocol="paper")
    b = tester.run(g.T_object_wrist, g.q, protocol="paper")
    assert a.protocol == "paper" and a.steps == round(200 * (1 / 60) * 120)  # 2 substeps of 1/120 s
    assert a.success == b.success and np.allclose(a.translation, b.translation)
    far = g.T_object_wrist.copy()
    far[:3, 3] += 5.0 * far[:3, :3] @ -get_hand("bundled:barrett").approach_axis  # hand backed off 5 m
    miss = tester.run(far, g.q, protocol="paper")
    assert not miss.success and miss.reason == "dropped"


def test_early_success_keeps_verdicts():
    """The early exit at rest gives the same verdict as the full 1 s pulls on the oracle's grasps."""
    hand = get_hand("bundled:barrett")
    obj = procedural.generate("cylinder", 5)
    full = HoldTester(hand, obj, SimConfig(strict=StrictConfig(early_success=False)))
    fast = HoldTester(hand, obj, SimConfig())
    pts, nrm = obj.sample_surface(1024, 0)
    props = propose_wrist_poses(full.scene, pts, nrm, 8, np.random.default_rng(1))
    verdicts = []
    for T, q_open in zip(props.T_object_wrist, props.q_open):
        g = oracle_grasp(full, T, q_open)
        b = fast.run(g.T_object_wrist, g.q)
        verdicts.append((g.hold.success, b.success, g.hold.steps, b.steps))
    assert all(a == b for a, b, _, _ in verdicts)
    assert any(a for a, _, _, _ in verdicts)
    assert sum(s for *_, s in verdicts) < sum(s for *_, s, _ in verdicts)


def test_record_trajectory_for_playback():
    g = _stable_grasp("bundled:barrett")
    res = _tester("bundled:barrett").run(g.T_object_wrist, g.q, record=True)
    phases = {f.phase for f in res.trajectory}
    assert "close" in phases and {"+x", "-z"} <= phases
    assert all(f.q.shape == (8,) and np.isfinite(f.object_pos).all() for f in res.trajectory)


def test_proposals_face_the_object_and_do_not_collide():
    hand = get_hand("bundled:allegro")
    tester = _tester("bundled:allegro")
    pts, nrm = tester.scene.obj.sample_surface(1024, 0)
    props = propose_wrist_poses(tester.scene, pts, nrm, 20, np.random.default_rng(3))
    assert len(props.T_object_wrist) == 20 and props.attempts >= 20
    for T, i in zip(props.T_object_wrist, props.point_index):
        approach_world = T[:3, :3] @ hand.approach_axis
        assert approach_world @ nrm[i] == pytest.approx(-1.0, abs=1e-6)
        palm_surface = T[:3, :3] @ hand.palm_surface + T[:3, 3]
        gap = (palm_surface - pts[i]) @ nrm[i]
        assert 0.05 * hand.standoff_scale - 1e-9 <= gap <= 0.45 * hand.standoff_scale + 1e-9
    for T, q_open in zip(props.T_object_wrist, props.q_open):
        pen, _, _ = tester.place(T, q_open)
        assert pen == 0.0


def test_wrist_from_surface_roll():
    hand = get_hand("bundled:barrett")
    p, n = np.array([0.0, 0.0, 0.05]), np.array([0.0, 0.0, 1.0])
    T0 = wrist_from_surface(hand, p, n, 0.2, 0.0)
    T1 = wrist_from_surface(hand, p, n, 0.2, 1.0)
    assert np.allclose(T0[:3, :3] @ hand.approach_axis, [0, 0, -1])
    assert np.allclose(T1[:3, :3] @ hand.approach_axis, [0, 0, -1])
    assert not np.allclose(T0, T1)
    assert hand_path("bundled:barrett").is_file()
