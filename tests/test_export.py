"""Exports (machagrasp/export.py): JSON, the MJCF scene and its keyframes, the gallery .npz, the Python
snippet, the .hand.toml overrides, and ``machagrasp predict --export DIR``."""

from __future__ import annotations

import io
import json
import shutil
import tomllib
from pathlib import Path

import mujoco
import numpy as np
import pytest
import torch

from machagrasp import export
from machagrasp.cli import main as cli_main
from machagrasp.errors import ArrayShapeError, ConfigError, HandConfigError
from machagrasp.export import Grasp
from machagrasp.hand import HandConfig, bundled_hands, load_hand, shared_hands
from machagrasp.objects import load_object
from machagrasp.sim import PROTOCOL_VERSIONS, HoldTester, build_scene, propose_wrist_poses


@pytest.fixture(scope="module")
def barrett_box() -> tuple[object, object, HoldTester]:
    hand, obj = load_hand("barrett"), load_object("box")
    return hand, obj, HoldTester(hand, obj)


@pytest.fixture(scope="module")
def grasps(barrett_box: tuple[object, object, HoldTester]) -> list[Grasp]:
    """Three hold-tested grasps at proposals: the open pre-shape closed halfway and the mid-range pose."""
    hand, obj, tester = barrett_box
    pts, nrm = obj.sample_surface(1024, seed=0)  # type: ignore[attr-defined]
    props = propose_wrist_poses(tester.scene, pts, nrm, 3, np.random.default_rng(3))
    cfg = tester.config_for("strict")
    out = []
    for i, (T, q_open) in enumerate(zip(props.T_object_wrist, props.q_open, strict=True)):
        q = (q_open + hand.mid_q) / 2 if i % 2 else hand.mid_q  # type: ignore[attr-defined]
        r = tester.run(T, q)
        out.append(Grasp(hand, obj, T, q, r, export.hold_margin(r, cfg), amplitudes=np.arange(3.0) + i))  # type: ignore[arg-type]
    return out


@pytest.fixture(scope="module")
def tiny_checkpoint(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from machagrasp.checkpoint import save_checkpoint
    from machagrasp.model import MachaGraspNet, ModelConfig

    torch.manual_seed(0)
    path = tmp_path_factory.mktemp("ckpt") / "tiny.safetensors"
    save_checkpoint(path, MachaGraspNet(ModelConfig.cpu()), {"name": "KAL", "loss": "kal", "n_points": 1024})
    return path


# ---------------------------------------------------------------------------------------------------------
def test_grasp_refuses_wrong_shapes(grasps: list[Grasp]) -> None:
    g = grasps[0]
    with pytest.raises(ArrayShapeError, match="8 DoF"):
        Grasp(g.hand, g.obj, g.T_object_wrist, np.zeros(7))
    with pytest.raises(ArrayShapeError, match="finite"):
        Grasp(g.hand, g.obj, np.full((4, 4), np.nan), g.q)


def test_json_record(grasps: list[Grasp]) -> None:
    g = grasps[1]
    assert g.result is not None
    rec = json.loads(export.grasp_json(g, checkpoint="kal.safetensors"))
    assert rec["format"] == export.GRASP_FORMAT and rec["format_version"] == export.GRASP_FORMAT_VERSION
    assert rec["hand"]["name"] == "barrett" and rec["hand"]["urdf_hash"] == g.hand.urdf_hash
    assert rec["object"]["object_id"] == g.obj.object_id == "mesh:box"
    assert list(rec["q"]) == list(g.hand.dof_names)
    assert np.array_equal([rec["q"][n] for n in g.hand.dof_names], g.q)  # exact, by joint name
    assert np.array_equal(rec["T_object_wrist"]["matrix"], g.T_object_wrist)
    from machagrasp.sim import wrist_pose

    T = wrist_pose(rec["T_object_wrist"]["position"], rec["T_object_wrist"]["quat_wxyz"])
    assert np.allclose(T, g.T_object_wrist, atol=1e-12)
    hold = rec["hold"]
    assert hold["protocol"] == "strict" and hold["protocol_version"] == PROTOCOL_VERSIONS["strict"]
    assert hold["success"] == g.result.success and hold["reason"] == g.result.reason
    assert hold["contact_count"] == g.result.contact_count
    # NaN (a pull that did not run, the margin of a failed test) is null, never invalid JSON.
    assert all(v is None or np.isfinite(v) for v in hold["translation_m"])
    assert rec["amplitudes"] == [1.0, 2.0, 3.0] and rec["checkpoint"] == "kal.safetensors"
    untested = json.loads(export.grasp_json(Grasp(g.hand, g.obj, g.T_object_wrist, g.q)))
    assert untested["hold"] is None and untested["model"] is None


def test_mjcf_opens_and_its_keyframe_is_the_grasp(grasps: list[Grasp], tmp_path: Path) -> None:
    g = grasps[1]
    path = tmp_path / "scene.xml"
    path.write_text(export.mjcf_scene(g))
    m = mujoco.MjModel.from_xml_path(str(path))  # self-contained: nothing but the one file
    assert m.nkey == 1 and m.key(0).name == "grasp"
    ref = build_scene(g.hand, g.obj)
    for k in ("nq", "nv", "nu", "nbody", "ngeom", "nmesh", "neq"):
        assert getattr(m, k) == getattr(ref.model, k), k
    qpos = m.key_qpos[0]
    assert np.array_equal(qpos[ref.dof_qpos], g.q)  # every digit
    pos, quat = qpos[ref.root_qpos : ref.root_qpos + 3], qpos[ref.root_qpos + 3 : ref.root_qpos + 7]
    assert np.array_equal(pos, g.T_object_wrist[:3, 3])
    assert np.allclose(mujoco_quat_to_matrix(quat), g.T_object_wrist[:3, :3], atol=1e-12)
    assert np.array_equal(qpos[ref.object_qpos : ref.object_qpos + 7], [0, 0, 0, 1, 0, 0, 0])
    assert np.array_equal(m.key_ctrl[0], g.q) and np.array_equal(m.key_mpos[0], pos)
    # Reset to the keyframe: the fingertip links sit where the hand's own kinematics puts them.
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    mujoco.mj_forward(m, d)
    poses = g.hand.kinematics(torch.float64).link_poses(g.q.copy())[0].numpy()
    for tip in g.hand.fingertips:
        i = g.hand.link_names.index(tip)
        want = g.T_object_wrist[:3, :3] @ poses[i, :3, 3] + g.T_object_wrist[:3, 3]
        assert np.allclose(d.body(f"h_{tip}").xpos, want, atol=1e-5), tip


def mujoco_quat_to_matrix(quat: np.ndarray) -> np.ndarray:
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, np.asarray(quat, dtype=np.float64))
    return R.reshape(3, 3)


def test_mjcf_with_a_keyframe_per_grasp_and_a_mimic_hand(grasps: list[Grasp], tmp_path: Path) -> None:
    xml = export.mjcf_scene(grasps)
    m = mujoco.MjModel.from_xml_string(xml)
    assert [m.key(i).name for i in range(m.nkey)] == ["grasp_0", "grasp_1", "grasp_2"]
    ref = build_scene(grasps[0].hand, grasps[0].obj)
    for i, g in enumerate(grasps):
        assert np.array_equal(m.key_qpos[i][ref.dof_qpos], g.q)
    other = Grasp(load_hand("allegro"), grasps[0].obj, grasps[0].T_object_wrist, load_hand("allegro").mid_q)
    with pytest.raises(ConfigError, match="share their hand"):
        export.mjcf_scene([grasps[0], other])
    with pytest.raises(ConfigError, match="no grasp"):
        export.mjcf_scene([])
    mimic = shared_hands().get("barrett")  # the real Barrett couples its distal joints by <mimic>
    if mimic is None:
        return
    hand = load_hand(mimic)
    assert hand.movable_names != hand.dof_names
    g = Grasp(hand, grasps[0].obj, grasps[0].T_object_wrist, hand.mid_q)
    m = mujoco.MjModel.from_xml_string(export.mjcf_scene(g))
    sc = build_scene(hand, g.obj)
    assert np.allclose(m.key_qpos[0][sc.movable_qpos], hand.movable_q(g.q), atol=1e-15)


def test_the_exported_scene_is_build_scenes_scene(grasps: list[Grasp]) -> None:
    g = grasps[0]
    m = mujoco.MjModel.from_xml_string(export.mjcf_scene(g))
    ref = build_scene(g.hand, g.obj).model
    for size in ("nq", "nv", "nu", "nbody", "njnt", "ngeom", "neq", "nexclude"):
        assert getattr(m, size) == getattr(ref, size), size
    assert [m.body(i).name for i in range(m.nbody)] == [ref.body(i).name for i in range(ref.nbody)]
    assert np.array_equal(m.jnt_qposadr, ref.jnt_qposadr)
    assert np.allclose(m.body_mass, ref.body_mass, rtol=1e-5) and np.allclose(
        m.geom_size, ref.geom_size, rtol=1e-5
    )
    assert np.allclose(m.actuator_forcerange, ref.actuator_forcerange) and m.opt.timestep == ref.opt.timestep


def test_gallery_npz(grasps: list[Grasp]) -> None:
    ranked = export.rank(grasps)
    z = np.load(io.BytesIO(export.gallery_npz(ranked)), allow_pickle=False)
    n, D = len(grasps), grasps[0].hand.dof
    assert z["T_object_wrist"].shape == (n, 4, 4) and z["q"].shape == (n, D)
    assert np.array_equal(z["q"], np.stack([g.q for g in ranked]))
    assert z["success"].tolist() == [g.success for g in ranked] and z["tested"].all()
    assert z["reason"].tolist() == [g.result.reason for g in ranked if g.result is not None]
    assert z["dof_names"].tolist() == list(grasps[0].hand.dof_names)
    assert str(z["urdf_hash"]) == grasps[0].hand.urdf_hash and str(z["object_id"]) == "mesh:box"
    assert z["amplitudes"].shape == (n, 3) and z["translation_m"].shape == (n, 6)
    assert set(z["protocol_version"].tolist()) == {PROTOCOL_VERSIONS["strict"]}


def test_rank_and_margin(grasps: list[Grasp]) -> None:
    g = grasps[0]
    assert g.result is not None
    from dataclasses import replace

    ok = replace(
        g.result, success=True, reason="ok", translation=np.full(6, 0.005), rotation_deg=np.full(6, 3.0)
    )
    cfg = HoldTester(g.hand, g.obj).config_for("strict")
    m = export.hold_margin(ok, cfg)
    assert m == pytest.approx(1 - max(0.005 / 0.02, 3.0 / 15.0))  # translation is the worse of the two
    failed = replace(g.result, success=False, reason="slip", contact_count=4)
    assert np.isnan(export.hold_margin(failed, cfg))
    wide = Grasp(g.hand, g.obj, g.T_object_wrist, g.q, ok, m)
    narrow = Grasp(g.hand, g.obj, g.T_object_wrist, g.q, ok, 0.1)
    f4 = Grasp(g.hand, g.obj, g.T_object_wrist, g.q, failed)
    f0 = Grasp(g.hand, g.obj, g.T_object_wrist, g.q, replace(failed, contact_count=0))
    untested = Grasp(g.hand, g.obj, g.T_object_wrist, g.q)
    assert export.rank([untested, f0, narrow, f4, wide]) == [wide, narrow, f4, f0, untested]


def test_python_snippet_reproduces_the_grasp(grasps: list[Grasp], tiny_checkpoint: Path) -> None:
    from machagrasp.predict import MachaGrasp

    model = MachaGrasp.from_checkpoint(tiny_checkpoint)
    g0 = grasps[1]
    pred = model.predict(g0.hand, g0.obj, g0.T_object_wrist)
    r = HoldTester(g0.hand, g0.obj).run(g0.T_object_wrist, pred.q[0])
    g = Grasp(g0.hand, g0.obj, g0.T_object_wrist, pred.q[0], r, amplitudes=pred.amplitudes[0], model="KAL")
    code = export.python_snippet(g, hand_ref="barrett", object_ref="box", checkpoint=tiny_checkpoint)
    ns: dict[str, object] = {}
    exec(compile(code, "grasp.py", "exec"), ns)  # the user's copy, run as they would run it
    assert np.array_equal(ns["q"], g.q) and np.array_equal(ns["T_object_wrist"], g.T_object_wrist)  # type: ignore[arg-type]
    assert np.allclose(ns["predicted"], g.q, atol=1e-5)  # type: ignore[arg-type]
    result = ns["result"]
    assert result.success == r.success and result.reason == r.reason  # type: ignore[attr-defined]
    assert "from machagrasp.predict import MachaGrasp" not in export.python_snippet(
        Grasp(g.hand, g.obj, g.T_object_wrist, g.q), hand_ref="barrett", object_ref="box"
    )


def test_hand_config_toml_round_trip(tmp_path: Path) -> None:
    cfg = HandConfig(
        palm_link="palm",
        fingertips=("finger_1_distal", "finger_2_distal"),
        lock={"j11": 0.25},
        closing={"j12": -1},
    )
    text = export.hand_config_toml(cfg)
    back = HandConfig.from_dict(tomllib.loads(text))
    assert (back.palm_link, back.fingertips, back.lock, back.closing) == (
        cfg.palm_link,
        cfg.fingertips,
        cfg.lock,
        cfg.closing,
    )
    odd = HandConfig(closing={"joint 1/a": 0})  # a key TOML cannot write bare
    assert HandConfig.from_dict(tomllib.loads(export.hand_config_toml(odd))).closing == {"joint 1/a": 0}
    assert tomllib.loads(export.hand_config_toml(HandConfig())) == {}
    with pytest.raises(HandConfigError, match="finite"):
        export.hand_config_toml(HandConfig(lock={"j11": float("nan")}))
    # A field a newer HandConfig adds (e.g. an approach-axis override) is written too, before the tables.
    from dataclasses import dataclass

    @dataclass(frozen=True)
    class Newer(HandConfig):
        approach_axis: tuple[float, float, float] | None = None

    newer = tomllib.loads(export.hand_config_toml(Newer(lock={"j11": 0.5}, approach_axis=(0.0, 0.0, 1.0))))
    assert newer == {"approach_axis": [0.0, 0.0, 1.0], "lock": {"j11": 0.5}}
    # Saved next to a URDF, load_hand reads it.
    shutil.copytree(bundled_hands()["barrett"].parent, tmp_path / "barrett")  # the URDF and its visual meshes
    urdf = tmp_path / "barrett" / "barrett.urdf"
    path = export.save_hand_config(urdf, HandConfig(lock={"j11": 0.5}))
    assert path == tmp_path / "barrett" / "barrett.hand.toml"
    hand = load_hand(urdf)
    assert "j11" not in hand.dof_names and hand.dof == 7


def test_predict_export_cli(
    tiny_checkpoint: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out_dir = tmp_path / "exports"
    argv = ["predict", "--hand", "barrett", "--object", "box", "--proposals", "2"]
    argv += ["--checkpoint", str(tiny_checkpoint), "--export", str(out_dir), "--json"]
    assert cli_main(argv) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert out["export"]["grasps"] == 2 and out["export"]["protocol"] == "strict"
    files = {k: Path(v) for k, v in out["export"]["files"].items()}
    assert sorted(p.name for p in out_dir.iterdir()) == ["gallery.npz", "grasp.json", "grasp.py", "scene.xml"]
    assert set(files.values()) == set(out_dir.iterdir())
    rec = json.loads(files["json"].read_text())
    assert rec["hold"]["protocol"] == "strict" and rec["model"] == "KAL"
    m = mujoco.MjModel.from_xml_path(str(files["mjcf"]))
    assert m.nkey == 2
    z = np.load(files["gallery"], allow_pickle=False)
    # grasp.json is the gallery's first (best) row, and scene.xml's first keyframe.
    assert np.array_equal([rec["q"][n] for n in z["dof_names"]], z["q"][0])
    sc = build_scene(load_hand("barrett"), load_object("box"))
    assert np.array_equal(m.key_qpos[0][sc.dof_qpos], z["q"][0])
    assert cli_main([*argv[:-1], "--protocol", "lenient"]) == 2
    assert "unknown hold-test protocol 'lenient'" in capsys.readouterr().err
