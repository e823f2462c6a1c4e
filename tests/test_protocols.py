"""The three hold-test protocols: strict (ours, version 2 holds the object while the hand closes), paper and
dro (the anchors' checks). Sanity: an open hand far away fails all three, stored strict successes mostly
pass the anchors' checks, a hand 1 cm inside the object passes paper (no penetration check) and fails
strict, every protocol is deterministic and every result carries its protocol and version."""

from __future__ import annotations

import functools

import mujoco
import numpy as np
import pytest
from _support import get_hand

from machagrasp._io import even_subsample
from machagrasp.data import load_grasps
from machagrasp.errors import ArrayShapeError, ConfigError
from machagrasp.objects import object_from_id, procedural
from machagrasp.sim import (
    PROTOCOL_VERSIONS,
    PROTOCOLS,
    DroConfig,
    HoldTester,
    PaperConfig,
    SimConfig,
    StrictConfig,
    oracle_grasp,
    propose_wrist_poses,
)
from machagrasp.sim._anchors import dro_closing, dro_targets
from machagrasp.sim._hold import object_volume


@functools.cache
def _tester(spec: str) -> HoldTester:
    return HoldTester(get_hand(spec), procedural.generate("box", 3))


@functools.cache
def _stable(spec: str):
    tester = _tester(spec)
    pts, nrm = tester.obj.sample_surface(1024, 0)
    rng = np.random.default_rng(0)
    for _ in range(6):
        props = propose_wrist_poses(tester.scene, pts, nrm, 6, rng)
        for T, q_open in zip(props.T_object_wrist, props.q_open, strict=True):
            g = oracle_grasp(tester, T, q_open)
            if g.hold.success:
                return g
    pytest.fail(f"no stable {spec} grasp in 36 proposals")


def test_protocol_settings_follow_the_anchors() -> None:
    cfg = SimConfig()
    assert cfg.of("strict") == StrictConfig() and cfg.of("paper") == PaperConfig()
    shadow = HoldTester(get_hand("bundled:shadowhand"), procedural.generate("box", 3)).config_for("paper")
    allegro = _tester("bundled:allegro").config_for("paper")
    assert isinstance(shadow, PaperConfig) and isinstance(allegro, PaperConfig)
    assert (shadow.kp, allegro.kp) == (
        10.0,
        20.0,
    )  # the authors' per-hand stiffness, from PaperConfig.hand_kp
    assert PaperConfig(hand_kp=(("allegro", 7.0),)).for_hand("allegro").kp == 7.0
    assert allegro.friction[0] == 7.0 and allegro.object_density == 15.0 and allegro.force_limit == 100.0
    assert allegro.kv == 0.1 and allegro.gravity == (0.0, -9.8, 0.0)
    assert (
        round(allegro.steps * allegro.step / allegro.timestep) == 400
    )  # 200 steps of 1/60 s, 2 substeps each
    dro = _tester("bundled:allegro").config_for("dro")
    assert isinstance(dro, DroConfig)
    assert (dro.kp, dro.kv, dro.friction[0], dro.object_density) == (1000.0, 200.0, 3.0, 500.0)
    assert dro.pull_accel == 0.5 and dro.max_translation == 0.02 and dro.max_rotation_deg is None
    assert dro.urdf_effort and dro.joint_damping == 0.0
    # PhysX's friction sticks; MuJoCo's creeps unless the noslip solver runs; strict keeps none
    assert allegro.noslip_iterations == dro.noslip_iterations == 10 and StrictConfig().noslip_iterations == 0
    for bad in (lambda: SimConfig().of("lenient"), lambda: SimConfig(protocol="lenient")):  # type: ignore[arg-type]
        with pytest.raises(ConfigError, match="unknown hold-test protocol"):
            bad()
    assert set(PROTOCOL_VERSIONS) == set(PROTOCOLS)
    assert {c.name: c.version for c in (StrictConfig, PaperConfig, DroConfig)} == PROTOCOL_VERSIONS


def test_scaled_limits_stop_a_test_earlier_and_leave_paper_alone() -> None:
    strict = StrictConfig().with_limits(0.5)
    assert strict.max_translation == 0.01 and strict.max_rotation_deg == 7.5
    assert (
        DroConfig().with_limits(0.5).max_rotation_deg is None
        and PaperConfig().with_limits(0.5) == PaperConfig()
    )


def test_anchor_scenes_carry_their_physics() -> None:
    tester = _tester("bundled:allegro")
    volume = object_volume(tester.obj)
    for protocol, density in (("paper", 15.0), ("dro", 500.0)):
        scene = tester.scene_for(protocol)
        assert scene.model.body_mass[scene.object_body] == pytest.approx(density * volume)
        assert scene.model.geom_friction[scene.object_geom][0, 0] == pytest.approx(
            tester.config_for(protocol).friction[0]
        )
        assert scene.model.opt.noslip_iterations == 10
    assert tester.scene.model.opt.noslip_iterations == 0
    paper = tester.scene_for("paper")
    assert np.allclose(paper.model.opt.gravity, [0, -9.8, 0])
    assert np.allclose(tester.scene.model.opt.gravity, 0.0)  # strict: gravity off
    dro = tester.scene_for("dro")
    efforts = [tester.hand.joint(n).effort for n in tester.hand.dof_names]
    assert np.allclose(dro.model.actuator_forcerange[:, 1], efforts)  # Isaac's default: the URDF's effort


def test_dro_start_and_target_straddle_q() -> None:
    hand = get_hand("bundled:allegro")
    q = hand.mid_q
    start, target = dro_targets(hand, q, DroConfig())
    flex = hand.closing_direction != 0
    toward_open = (start - q) * hand.closing_direction
    toward_closed = (target - q) * hand.closing_direction
    assert np.all(toward_open[flex] < 0) and np.all(toward_closed[flex] > 0)
    assert np.allclose(start[~flex], q[~flex]) and np.allclose(target[~flex], q[~flex])


def _distal_distance(scene, T: np.ndarray, q: np.ndarray, finger: int, k: int) -> float:
    """Distance from the object's origin to the distal end of joint ``k`` of finger ``finger``'s chain: the
    next joint's anchor, or the fingertip point for the last joint."""
    hand, m, d = scene.hand, scene.model, scene.data
    chain = hand.finger_dofs[finger]
    scene.set_wrist(T)
    scene.set_hand_q(q)
    mujoco.mj_kinematics(m, d)
    if k + 1 < len(chain):
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, hand.dof_names[chain[k + 1]])
        return float(np.linalg.norm(d.xanchor[j]))
    b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"h_{hand.fingertips[finger]}")
    return float(np.linalg.norm(d.xpos[b] + d.xmat[b].reshape(3, 3) @ hand.tip_points[finger]))


@pytest.mark.parametrize("spec", ["bundled:allegro", "bundled:shadowhand"])
def test_dro_closing_turns_each_link_toward_the_object(spec: str) -> None:
    """DRO's controller: a small step of each flex joint along its returned direction brings the joint's
    distal end (the next joint on the finger, or the fingertip) nearer the object's origin."""
    g = _stable(spec)
    hand = get_hand(spec)
    scene = _tester(spec).scene_for("dro")
    T, q = g.T_object_wrist, g.q
    closing = dro_closing(scene, T, q)
    checked = 0
    for finger, chain in enumerate(hand.finger_dofs):
        for k, i in enumerate(chain):
            if hand.roles[i] != "flex":
                continue
            step = np.zeros(hand.dof)
            step[i] = 1e-3 * closing[i]
            assert closing[i] in (-1.0, 1.0)
            before = _distal_distance(scene, T, q, finger, k)
            assert _distal_distance(scene, T, q + step, finger, k) <= before + 1e-9, hand.dof_names[i]
            checked += 1
    assert checked >= 6
    assert np.all(closing[hand.closing_direction == 0] == 0)


@pytest.mark.parametrize("protocol", PROTOCOLS)
def test_open_hand_far_from_the_object_fails_every_protocol(protocol: str) -> None:
    g = _stable("bundled:barrett")
    hand = get_hand("bundled:barrett")
    far = g.T_object_wrist.copy()
    far[:3, 3] += 0.5 * (far[:3, :3] @ -hand.approach_axis)  # backed off 50 cm
    opened = np.where(
        hand.closing_direction > 0, hand.lower, np.where(hand.closing_direction < 0, hand.upper, g.q)
    )
    res = _tester("bundled:barrett").run(far, opened, protocol=protocol)  # type: ignore[arg-type]
    assert (
        not res.success and res.protocol == protocol and res.protocol_version == PROTOCOL_VERSIONS[protocol]
    )


@pytest.mark.parametrize("protocol", PROTOCOLS)
def test_every_protocol_is_deterministic(protocol: str) -> None:
    g = _stable("bundled:allegro")
    a = _tester("bundled:allegro").run(g.T_object_wrist, g.q, protocol=protocol)  # type: ignore[arg-type]
    fresh = HoldTester(get_hand("bundled:allegro"), procedural.generate("box", 3))
    b = fresh.run(g.T_object_wrist, g.q, protocol=protocol)  # type: ignore[arg-type]
    assert (a.success, a.reason, a.steps) == (b.success, b.reason, b.steps)
    assert np.array_equal(a.translation, b.translation, equal_nan=True)


def test_a_hand_1cm_inside_the_object_passes_paper_and_fails_strict() -> None:
    hand = get_hand("bundled:barrett")
    g = _stable("bundled:barrett")
    tester = _tester("bundled:barrett")
    push = hand.approach_axis  # in the wrist frame: deeper into the object
    for depth in np.arange(0.0, 0.06, 0.001):  # the first wrist shift that puts the hand 1 cm inside
        inside = g.T_object_wrist.copy()
        inside[:3, 3] += depth * (inside[:3, :3] @ push)
        if tester.place(inside, g.q)[0] >= 0.01:
            break
    else:
        pytest.fail("pushing the wrist 6 cm in never penetrated 1 cm")
    strict = tester.run(inside, g.q)
    paper = tester.run(inside, g.q, protocol="paper")
    assert strict.reason == "penetration" and strict.penetration >= 0.01
    assert paper.success and paper.penetration >= 0.01, paper


def test_recorded_strict_test_shows_close_release_and_pulls() -> None:
    g = _stable("bundled:allegro")
    res = _tester("bundled:allegro").run(g.T_object_wrist, g.q, record=True)
    phases = {f.phase for f in res.trajectory}
    assert {"close", "release", "+x"} <= phases


def test_bad_joint_vector_is_a_typed_error() -> None:
    with pytest.raises(ArrayShapeError, match="DoF"):
        _tester("bundled:allegro").run(np.eye(4), np.zeros(3))


def test_stored_strict_successes_pass_the_anchors_checks(shared_dir) -> None:
    """On a fixed sample of the shipped unseen_real set (16 stored grasps per hand, spread evenly as
    ``evaluate`` picks them), the authors' check (paper) and DRO's (dro) each pass at least 90 %. The set keeps,
    of each proposal's strict-stable candidates, one that passes both where one exists (``synth --anchor-checks
    paper dro``), so this checks that the stored grasps replay under the anchors' checks as they were labelled
    (the same physics in a fresh scene). The set's objects are the shared ContactDB scans."""
    grasps = load_grasps("static_assets/data/unseen_real")
    passed = {"paper": 0, "dro": 0}
    n = 0
    for name in ("shadowhand", "allegro", "barrett", "robotiq3f"):
        hand = get_hand(f"bundled:{name}")
        testers: dict[str, HoldTester] = {}
        for i in even_subsample(np.flatnonzero(grasps.hand_index == grasps.hand_id(name)), 16):
            oid = str(grasps.object_ids[grasps.object_index[i]])
            tester = testers.setdefault(oid, HoldTester(hand, object_from_id(oid)))
            for protocol in passed:
                passed[protocol] += tester.run(
                    grasps.T_object_wrist[i], grasps.q[i, : hand.dof], protocol=protocol
                ).success  # type: ignore[arg-type]
            n += 1
    assert n == 64
    assert passed["paper"] >= 0.9 * n and passed["dro"] >= 0.9 * n, passed
