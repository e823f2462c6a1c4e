"""Strict 3 on prismatic joints: a sliding joint is driven as the tip of a revolute finger of the reference
length (``Physics.slide_lever_arm``), revolute hands compile and run exactly as under strict 2 (strict 3
with the lever arm off), a procedural jaw holds a box that strict 2's drive lets go, and the labels of an
earlier strict version are accepted only where the current one gives the same."""

from __future__ import annotations

import dataclasses
import functools
import json
from pathlib import Path

import mujoco
import numpy as np
import pytest
from _support import get_hand

from machagrasp.cli import main
from machagrasp.data import SynthConfig, prepare, read_manifest, strict_label_version
from machagrasp.data._replay_cli import replay
from machagrasp.errors import DataError
from machagrasp.hand import HandModel, load_hand, load_hand_from_string
from machagrasp.hand.procedural import generate_hand
from machagrasp.objects import procedural
from machagrasp.sim import (
    PROTOCOL_VERSIONS,
    Drive,
    DroConfig,
    HoldResult,
    HoldTester,
    PaperConfig,
    SimConfig,
    StrictConfig,
    has_prismatic,
    oracle_grasp,
    propose_wrist_poses,
    scene_and_spec,
    strict_label_holds,
)

STRICT_2 = StrictConfig(slide_lever_arm=None)
"""Strict 2's drive: strict 3 with a sliding joint taking the revolute numbers as they are."""
JAW_SEED = 58
"""A procedural parallel-jaw gripper (``generate_hand(58).layout == "jaw"``)."""


@functools.cache
def _jaw() -> HandModel:
    ph = generate_hand(JAW_SEED)
    assert ph.layout == "jaw"
    return load_hand_from_string(ph.urdf, source=f"{ph.name}.urdf")


def _slide_ids(model: mujoco.MjModel) -> np.ndarray:
    return np.flatnonzero(model.jnt_type == mujoco.mjtJoint.mjJNT_SLIDE)


# ---------------------------------------------------------------------------------------------------
# The rule
# ---------------------------------------------------------------------------------------------------
def test_a_sliding_joint_gets_the_drive_of_a_5_cm_revolute_fingertip() -> None:
    cfg = StrictConfig()
    assert StrictConfig.version == PROTOCOL_VERSIONS["strict"] == 3
    r = cfg.slide_lever_arm
    assert r == 0.05
    assert cfg.drive(prismatic=False) == Drive(cfg.kp, cfg.kv, cfg.force_limit, 0.15, 0.01)
    slide = cfg.drive(prismatic=True)
    # torque tau at the joint is tau / r at the tip, an angle theta is r theta there
    assert slide.force_limit == pytest.approx(cfg.force_limit / r) == pytest.approx(20.0)
    assert slide.kp == pytest.approx(cfg.kp / r**2) == pytest.approx(3200.0)
    assert slide.kv == 0.0
    assert slide.damping == pytest.approx(60.0) and slide.armature == pytest.approx(4.0)
    # the same closing dynamics: natural frequency and damping ratio of the revolute joint
    rev = cfg.drive(prismatic=False)
    assert slide.kp / slide.armature == pytest.approx(rev.kp / rev.armature)
    assert slide.damping / np.sqrt(slide.kp * slide.armature) == pytest.approx(
        rev.damping / np.sqrt(rev.kp * rev.armature)
    )
    # a squeeze of a stroke's share presses as the revolute tip does after the same travel
    travel = cfg.squeeze * 0.04  # a 4 cm stroke
    assert min(slide.kp * travel, slide.force_limit) == pytest.approx(
        min(rev.kp * travel / r, rev.force_limit) / r
    )
    # the anchors' validators give a slide the revolute numbers, as Isaac Gym does
    for anchor in (PaperConfig(), DroConfig()):
        d = anchor.drive(prismatic=True)
        assert (d.kp, d.force_limit) == (anchor.kp, anchor.force_limit)


def test_the_compiled_jaw_has_the_derived_drive_on_every_sliding_joint() -> None:
    hand = _jaw()
    assert has_prismatic(hand)
    obj = procedural.generate("box", 3)
    model = scene_and_spec(hand, obj, StrictConfig())[1].compile()
    slide = StrictConfig().drive(prismatic=True)
    joints = _slide_ids(model)
    assert len(joints) == 2
    dofs = model.jnt_dofadr[joints]
    assert np.allclose(model.dof_damping[dofs], slide.damping)
    assert np.allclose(model.dof_armature[dofs], slide.armature)
    assert model.nu == hand.dof
    on_slide = np.isin(model.actuator_trnid[:, 0], joints)
    assert on_slide.any()
    for a in range(model.nu):
        d = StrictConfig().drive(prismatic=bool(on_slide[a]))
        assert model.actuator_gainprm[a, 0] == pytest.approx(d.kp)
        assert list(model.actuator_forcerange[a]) == pytest.approx([-d.force_limit, d.force_limit])
    old = scene_and_spec(hand, obj, STRICT_2)[1].compile()
    assert np.allclose(old.actuator_gainprm[:, 0], 8.0) and np.allclose(old.actuator_forcerange[:, 1], 1.0)
    assert np.allclose(old.dof_armature[dofs], 0.01)


# ---------------------------------------------------------------------------------------------------
# Revolute hands: strict 3 is strict 2, bit for bit
# ---------------------------------------------------------------------------------------------------
def _same_result(a: HoldResult, b: HoldResult) -> bool:
    for f in dataclasses.fields(HoldResult):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if f.name == "trajectory":
            if len(x) != len(y):
                return False
            for fa, fb in zip(x, y, strict=True):
                for g in dataclasses.fields(fa):
                    u, v = getattr(fa, g.name), getattr(fb, g.name)
                    if not (np.array_equal(u, v) if isinstance(u, np.ndarray) else u == v):
                        return False
        elif isinstance(x, np.ndarray) or isinstance(y, np.ndarray):
            if x is None or y is None or not np.array_equal(x, y, equal_nan=True):
                return False
        elif x != y:
            return False
    return True


@pytest.mark.parametrize("name", ["barrett", "robotiq3f", "allegro"])
def test_a_revolute_hand_compiles_and_holds_exactly_as_under_strict_2(name: str) -> None:
    hand = get_hand(f"bundled:{name}")
    assert not has_prismatic(hand)
    obj = procedural.generate("box", 3)
    new_scene, new_spec = scene_and_spec(hand, obj, StrictConfig())
    old_scene, old_spec = scene_and_spec(hand, obj, STRICT_2)
    assert new_spec.to_xml() == old_spec.to_xml()
    new = HoldTester(hand, obj, SimConfig(), scene=new_scene)
    old = HoldTester(hand, obj, SimConfig(strict=STRICT_2), scene=old_scene)
    points, normals = obj.sample_surface(1024, 0)
    props = propose_wrist_poses(new.scene, points, normals, 2, np.random.default_rng(0))
    for T, q_open in zip(props.T_object_wrist, props.q_open, strict=True):
        g_new, g_old = oracle_grasp(new, T, q_open), oracle_grasp(old, T, q_open)
        assert np.array_equal(g_new.q, g_old.q) and _same_result(g_new.hold, g_old.hold)
        a = new.run(g_new.T_object_wrist, g_new.q, record=True)
        b = old.run(g_new.T_object_wrist, g_new.q, record=True)
        assert len(a.trajectory) > 0 and _same_result(a, b)


def test_the_comparison_sees_a_sliding_joint() -> None:
    """The check above can fail: on a jaw the two drives compile other scenes."""
    obj = procedural.generate("box", 3)
    assert (
        scene_and_spec(_jaw(), obj, StrictConfig())[1].to_xml()
        != scene_and_spec(_jaw(), obj, STRICT_2)[1].to_xml()
    )


# ---------------------------------------------------------------------------------------------------
# A jaw holds
# ---------------------------------------------------------------------------------------------------
def test_a_procedural_jaw_holds_a_box_that_strict_2_lets_go() -> None:
    """At the same naive proposals the closing oracle finds grasps of a box that the strict test passes;
    under strict 2's drive not one holds, and the same closed grasp fails when replayed with it."""
    hand, obj = _jaw(), procedural.generate("box", 23)
    new = HoldTester(hand, obj)
    old = HoldTester(hand, obj, SimConfig(strict=STRICT_2))
    points, normals = obj.sample_surface(1024, 0)
    props = propose_wrist_poses(new.scene, points, normals, 12, np.random.default_rng(0))
    held = []
    for T, q_open in zip(props.T_object_wrist, props.q_open, strict=True):
        assert not oracle_grasp(old, T, q_open).hold.success
        g = oracle_grasp(new, T, q_open)
        if g.hold.success:
            held.append(g)
            replayed = old.run(g.T_object_wrist, g.q)
            assert not replayed.success and replayed.reason in ("slip", "dropped"), replayed
    assert len(held) >= 3, f"{len(held)} of {len(props.T_object_wrist)} proposals held"


# ---------------------------------------------------------------------------------------------------
# Versions of labels
# ---------------------------------------------------------------------------------------------------
def test_a_strict_2_label_holds_only_without_prismatic_joints() -> None:
    assert strict_label_holds(3, prismatic=True) and strict_label_holds(3, prismatic=False)
    assert strict_label_holds(2, prismatic=False) and not strict_label_holds(2, prismatic=True)
    assert not strict_label_holds(1, prismatic=False)


def _tiny_synth(out: Path, hand: str) -> Path:
    """A data set of ``hand`` on four boxes, with at least one stable grasp."""
    args = ["synth", "--out", str(out), "--hands", hand, "--objects", "procedural:4,3", "--families", "box"]
    args += ["--proposals-per-object", "8", "--points", "64", "--workers", "1", "--preshapes", "1"]
    assert main(args) == 0
    assert read_manifest(out)["counts"]["per_hand"][load_hand(hand).name]["stable"] > 0
    return out


def _relabel(data: Path, version: int) -> None:
    path = data / "manifest.json"
    manifest = json.loads(path.read_text())
    manifest["protocol_version"] = version
    path.write_text(json.dumps(manifest))


@pytest.fixture(scope="module")
def jaw_urdf(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("jaw") / "jaw.urdf"
    path.write_text(generate_hand(JAW_SEED).urdf)
    return path


def test_a_strict_2_data_set_of_revolute_hands_replays_and_resumes_under_strict_3(tmp_path) -> None:
    data = _tiny_synth(tmp_path / "barrett", "barrett")
    _relabel(data, 2)
    manifest = read_manifest(data)
    assert strict_label_version(manifest, data, fix="-") == 2
    res = replay(data, progress=False)
    assert res["labelled_with"] == "strict/2" and res["protocol_version"] == 3
    cfg = SynthConfig.from_manifest(manifest)
    assert prepare(cfg, data)["protocol_version"] == 2  # the resume keeps its label's version
    _relabel(data, 1)
    with pytest.raises(DataError, match="strict/1"):
        replay(data, progress=False)


def test_a_strict_2_data_set_with_a_prismatic_hand_must_be_relabelled(tmp_path, jaw_urdf, capsys) -> None:
    data = _tiny_synth(tmp_path / "jaw", str(jaw_urdf))
    assert replay(data, progress=False)["labelled_with"] == "strict/3"
    _relabel(data, 2)
    with pytest.raises(DataError, match="prismatic") as err:
        replay(data, progress=False)
    assert err.value.fix is not None and "relabel" in err.value.fix
    assert main(["holdtest", "--data", str(data)]) == 2
    assert "machagrasp synth" in capsys.readouterr().err
    with pytest.raises(DataError, match="prismatic"):
        prepare(SynthConfig.from_manifest(read_manifest(data)), data)
    # another protocol's replay does not depend on the strict label
    assert replay(data, protocol="paper", progress=False)["protocol"] == "paper"


@pytest.mark.parametrize(
    "data", sorted(p.parent for p in Path("static_assets/data").glob("*/manifest.json")), ids=lambda p: p.name
)
def test_every_shipped_data_set_carries_the_labels_the_current_strict_test_gives(data: Path) -> None:
    """A set of revolute hands stands as strict 2 labelled it (the compiled scenes are the same); a set with a
    prismatic joint must be labelled by the current strict version (a scored-decode set records no version: it
    was made by strict 2, on revolute hands)."""
    manifest = read_manifest(data)
    prismatic = any(has_prismatic(load_hand(h["spec"])) for h in manifest["hands"])
    version = int(manifest.get("protocol_version", 2))
    assert strict_label_holds(version, prismatic=prismatic)
    if "protocol_version" in manifest:
        assert strict_label_version(manifest, data, fix="-") == version


def test_a_scored_decode_set_resumes_only_where_its_verdicts_stand(tmp_path, jaw_urdf) -> None:
    """The manifest records the strict version; one that records none was made by strict 2."""
    from machagrasp.selection import ScoredConfig
    from machagrasp.selection._scored import prepare_scored

    checkpoint = tmp_path / "any.safetensors"
    checkpoint.write_bytes(b"hashed, not read")
    for hand, stands in (("barrett", True), (str(jaw_urdf), False)):
        cfg = ScoredConfig(checkpoint=checkpoint, hands=(hand,), n_objects=2)
        out = tmp_path / Path(hand).stem
        assert prepare_scored(cfg, out)["protocol_version"] == PROTOCOL_VERSIONS["strict"]
        manifest = json.loads((out / "manifest.json").read_text())
        del manifest["protocol_version"]
        (out / "manifest.json").write_text(json.dumps(manifest))
        if stands:
            assert "protocol_version" not in prepare_scored(cfg, out)
        else:
            with pytest.raises(DataError, match="strict/2"):
                prepare_scored(cfg, out)
