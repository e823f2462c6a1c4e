"""The four bundled hand URDFs (``static_assets/hands``): well-formed, collision primitives only (visuals may
be their generated meshes), loadable by yourdfpy, pytorch_kinematics and MuJoCo, physically plausible, and
closing as their joint values increase."""

from __future__ import annotations

import importlib.util
import re
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import pytest
import pytorch_kinematics as pk
import torch
import yourdfpy

HANDS_DIR = Path(__file__).resolve().parents[1] / "static_assets" / "hands"


@dataclass(frozen=True)
class Spec:
    dof: int
    tips: tuple[str, ...]
    """The empty fingertip links, each on a fixed joint at the end of a distal link."""
    flex: str
    """Regex of the flexion joints (the others are held at mid-range in the closing test)."""
    palm_front: tuple[float, float, float]
    """A point in front of the palm, where the fingers meet when they close (root frame, m)."""
    mass: float
    """Total mass of the hand's links (kg)."""


SPECS = {
    "shadowhand": Spec(
        22,
        ("fftip", "mftip", "rftip", "lftip", "thtip"),
        r"^(FF|MF|RF|LF)J[123]$|^THJ[41]$",
        (0.05, 0.0, 0.07),
        0.689,
    ),
    "allegro": Spec(
        16,
        ("link_3_tip", "link_7_tip", "link_11_tip", "link_15_tip"),
        r"^joint_(1|2|3|5|6|7|9|10|11|14|15)$",
        (0.05, 0.0, 0.06),
        1.08,
    ),
    "barrett": Spec(
        8, ("finger_1_tip", "finger_2_tip", "finger_3_tip"), r"^j[123][23]$", (0.0, 0.0, 0.12), 0.98
    ),
    "robotiq3f": Spec(
        11,
        ("finger_A_tip", "finger_B_tip", "finger_C_tip"),
        r"^finger_[ABC]_joint_[123]$",
        (0.0, 0.0, 0.15),
        2.3,
    ),
}
EXPECTED_NAMES = {
    "shadowhand": [f"{f}J{i}" for f in ("FF", "MF", "RF") for i in (4, 3, 2, 1)]
    + [f"LFJ{i}" for i in (5, 4, 3, 2, 1)]
    + [f"THJ{i}" for i in (5, 4, 3, 2, 1)],
    "allegro": [f"joint_{i}" for i in range(16)],
    "barrett": ["j11", "j12", "j13", "j21", "j22", "j23", "j32", "j33"],
    "robotiq3f": [
        "finger_A_joint_1",
        "finger_A_joint_2",
        "finger_A_joint_3",
        "palm_finger_B_joint",
        "finger_B_joint_1",
        "finger_B_joint_2",
        "finger_B_joint_3",
        "palm_finger_C_joint",
        "finger_C_joint_1",
        "finger_C_joint_2",
        "finger_C_joint_3",
    ],
}


def urdf_path(name: str) -> Path:
    return HANDS_DIR / name / f"{name}.urdf"


@pytest.fixture(scope="module", params=sorted(SPECS))
def hand(request: pytest.FixtureRequest) -> tuple[str, Spec, yourdfpy.URDF]:
    name = request.param
    return name, SPECS[name], yourdfpy.URDF.load(str(urdf_path(name)))


def limits(urdf: yourdfpy.URDF) -> tuple[np.ndarray, np.ndarray]:
    names = urdf.actuated_joint_names
    return (
        np.array([urdf.joint_map[j].limit.lower for j in names]),
        np.array([urdf.joint_map[j].limit.upper for j in names]),
    )


def test_xml_structure(hand: tuple[str, Spec, yourdfpy.URDF]) -> None:
    name, _, _ = hand
    root = ET.parse(urdf_path(name)).getroot()
    links = [e.get("name") for e in root.findall("link")]
    joints = root.findall("joint")
    joint_names = [j.get("name") for j in joints]
    assert len(set(links)) == len(links), "duplicate link names"
    assert len(set(joint_names)) == len(joint_names), "duplicate joint names"
    children = [j.find("child").get("link") for j in joints]
    assert len(set(children)) == len(children)
    roots = [link for link in links if link not in children]
    assert roots == ["palm"]
    assert root.findall(".//collision//mesh") == [] and root.findall(".//mimic") == []
    for mesh in root.findall(".//visual//mesh"):  # generated visual meshes (build_hands.py), next to the URDF
        assert (urdf_path(name).parent / mesh.get("filename", "")).is_file()
    for j in joints:
        assert j.get("type") in ("revolute", "fixed")
        for e in j.iter():
            for v in e.attrib.values():
                for tok in v.split():
                    if re.fullmatch(r"[-+0-9.eE]+", tok):
                        assert np.isfinite(float(tok))


def test_yourdfpy(hand: tuple[str, Spec, yourdfpy.URDF]) -> None:
    name, spec, urdf = hand
    assert urdf.base_link == "palm"
    assert urdf.actuated_joint_names == EXPECTED_NAMES[name]
    assert len(urdf.actuated_joint_names) == spec.dof
    lower, upper = limits(urdf)
    assert np.all(np.isfinite(lower)) and np.all(np.isfinite(upper)) and np.all(lower < upper)
    for j in urdf.actuated_joint_names:
        lim = urdf.joint_map[j].limit
        assert lim.effort > 0 and lim.velocity > 0
    # The palm is a real link with a box; every collision is a primitive, with one visual each (a primitive or
    # the generated mesh of that primitive).
    assert any(c.geometry.box is not None for c in urdf.link_map["palm"].collisions)
    for link in urdf.link_map.values():
        for g in [c.geometry for c in link.collisions]:
            assert g.mesh is None
            assert sum(x is not None for x in (g.box, g.cylinder, g.sphere)) == 1
        for g in [v.geometry for v in link.visuals]:
            assert sum(x is not None for x in (g.box, g.cylinder, g.sphere, g.mesh)) == 1
        assert len(link.visuals) == len(link.collisions) <= 2
        if link.collisions:
            assert link.inertial is not None and link.inertial.mass > 0
    # Each fingertip link is empty and sits on a fixed joint at the end of a distal link with geometry.
    for tip in spec.tips:
        assert not urdf.link_map[tip].collisions
        (joint,) = [j for j in urdf.joint_map.values() if j.child == tip]
        assert joint.type == "fixed"
        assert urdf.link_map[joint.parent].collisions
    tips = sorted(n for n, link in urdf.link_map.items() if not link.collisions)
    assert tips == sorted(spec.tips)


def test_masses_and_inertias(hand: tuple[str, Spec, yourdfpy.URDF]) -> None:
    _, spec, urdf = hand
    total = sum(link.inertial.mass for link in urdf.link_map.values() if link.inertial is not None)
    assert total == pytest.approx(spec.mass, rel=0.02)
    for link in urdf.link_map.values():
        if link.inertial is None:
            continue
        inertia = np.asarray(link.inertial.inertia)
        assert np.allclose(inertia, inertia.T)
        a, b, c = np.sort(np.linalg.eigvalsh(inertia))
        assert a > 0 and a + b >= c * (1 - 1e-9), link.name


def test_pytorch_kinematics(hand: tuple[str, Spec, yourdfpy.URDF]) -> None:
    name, spec, urdf = hand
    chain = pk.build_chain_from_urdf(urdf_path(name).read_bytes()).to(dtype=torch.float64)
    assert len(chain.get_joint_parameter_names()) == spec.dof
    assert chain.get_joint_parameter_names() == urdf.actuated_joint_names
    lower, upper = limits(urdf)
    q = np.random.default_rng(0).uniform(lower, upper)
    fk = chain.forward_kinematics(torch.tensor(q[None], dtype=torch.float64))
    urdf.update_cfg(q)
    for tip in spec.tips:
        T_pk = fk[tip].get_matrix()[0].numpy()
        assert np.allclose(T_pk, urdf.get_transform(tip, urdf.base_link), atol=1e-6)


def test_mujoco(hand: tuple[str, Spec, yourdfpy.URDF]) -> None:
    name, spec, urdf = hand
    model = mujoco.MjModel.from_xml_path(str(urdf_path(name)))
    assert model.njnt == spec.dof
    assert all(t == mujoco.mjtJoint.mjJNT_HINGE for t in model.jnt_type)
    assert [model.joint(i).name for i in range(model.njnt)] == urdf.actuated_joint_names
    # The root (palm) is static, so MuJoCo fuses it into the world body.
    palm_mass = urdf.link_map["palm"].inertial.mass
    assert model.body_mass[1:].sum() == pytest.approx(spec.mass - palm_mass, rel=0.02)
    data = mujoco.MjData(model)
    lower, upper = limits(urdf)
    data.qpos[:] = (lower + upper) / 2
    mujoco.mj_step(model, data)
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.xpos))
    # Keeping the empty tip bodies (no static fusion) compiles too.
    mj_spec = mujoco.MjSpec.from_file(str(urdf_path(name)))
    mj_spec.compiler.fusestatic = False
    assert mj_spec.compile().njnt == spec.dof


def test_closes_with_increasing_joint_values(hand: tuple[str, Spec, yourdfpy.URDF]) -> None:
    _, spec, urdf = hand
    lower, upper = limits(urdf)
    mid = (lower + upper) / 2
    flex = np.array([re.match(spec.flex, j) is not None for j in urdf.actuated_joint_names])
    assert flex.sum() >= 2 * len(spec.tips)
    front = np.asarray(spec.palm_front)

    def tip_distances(q: np.ndarray) -> np.ndarray:
        urdf.update_cfg(q)
        return np.array(
            [np.linalg.norm(urdf.get_transform(t, urdf.base_link)[:3, 3] - front) for t in spec.tips]
        )

    d_open = tip_distances(np.where(flex, lower, mid))
    d_closed = tip_distances(np.where(flex, upper, mid))
    assert np.all(d_closed < d_open - 0.03), (d_open, d_closed)
    # And the first steps of closing from the open pose move every fingertip towards the palm front.
    d_start = tip_distances(np.where(flex, lower + 0.1 * (upper - lower), mid))
    assert np.all(d_start < d_open)


def test_files_match_their_generator() -> None:
    """``static_assets/hands/build_hands.py`` is the record of the numbers: the files must be its output."""
    module_spec = importlib.util.spec_from_file_location("build_hands", HANDS_DIR / "build_hands.py")
    assert module_spec is not None and module_spec.loader is not None
    module = importlib.util.module_from_spec(module_spec)
    sys.modules[module_spec.name] = module  # dataclasses look their module up there
    try:
        module_spec.loader.exec_module(module)
    finally:
        del sys.modules[module_spec.name]
    for make in (module.shadowhand, module.allegro, module.barrett, module.robotiq3f):
        h = make()
        assert urdf_path(h.name).read_text() == h.to_xml(), (
            f"regenerate {h.name}: python {module_spec.origin}"
        )
