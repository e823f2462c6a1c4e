"""Bad hand input gives typed MachaGraspError subclasses naming the file, the element and the fix; odd trees
through predict and synthesis, and a hand without wrist proposals, raise nothing else."""

from __future__ import annotations

import contextlib
import re

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from machagrasp.errors import (
    DuplicateNameError,
    MachaGraspError,
    MeshUnitsError,
    MissingMeshError,
    MultipleRootsError,
    NoMovableJointError,
    NonFiniteValueError,
    URDFParseError,
    URDFStructureError,
)
from machagrasp.hand import load_hand, load_hand_from_string
from machagrasp.hand.procedural import ODD_KINDS, generate_hand, generate_odd_hand

GOOD = """<robot name="tiny">
  <link name="palm"><collision><geometry><box size="0.08 0.08 0.02"/></geometry></collision></link>
  <link name="prox"><collision><origin xyz="0 0 0.02"/><geometry><cylinder radius="0.008" length="0.04"/></geometry></collision></link>
  <link name="dist"><collision><origin xyz="0 0 0.015"/><geometry><sphere radius="0.009"/></geometry></collision></link>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="prox"/><origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="prox"/><child link="dist"/><origin xyz="0 0 0.04"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1.5" effort="1" velocity="1"/><mimic joint="j1" multiplier="0.5"/></joint>
  <joint name="jt" type="fixed"><parent link="dist"/><child link="tip"/><origin xyz="0 0 0.03"/></joint>
</robot>"""


def test_good_tiny_hand_loads():
    hand = load_hand_from_string(GOOD, source="tiny.urdf")
    assert hand.dof == 1 and hand.fingertips == ("dist",)
    assert np.allclose(hand.tip_points[0], [0, 0, 0.03])


@pytest.mark.parametrize(
    ("mutate", "error", "words"),
    [
        (lambda s: s.replace("</robot>", ""), URDFParseError, "not well-formed"),
        (lambda s: s.replace("<robot", "<rabbit").replace("</robot>", "</rabbit>"), URDFParseError, "<robot"),
        (lambda s: s.replace('name="prox"', 'name="palm"', 1), DuplicateNameError, "unique"),
        (lambda s: s.replace('name="j2"', 'name="j1"'), DuplicateNameError, "unique"),
        (
            lambda s: s.replace('<link name="tip"/>', '<link name="tip"/><link name="stray"/>'),
            MultipleRootsError,
            "no parent joint",
        ),
        (
            lambda s: s.replace(
                'upper="1.5" effort="1" velocity="1"/></joint>\n  <joint name="j2"',
                'upper="nan" effort="1" velocity="1"/></joint>\n  <joint name="j2"',
            ),
            NonFiniteValueError,
            "NaN",
        ),
        (lambda s: s.replace('xyz="0 0 0.04"', 'xyz="0 inf 0.04"'), NonFiniteValueError, "infinite"),
        (lambda s: s.replace('type="revolute"', 'type="fixed"'), NoMovableJointError, "movable"),
        (lambda s: s.replace('type="revolute"', 'type="floating"', 1), URDFParseError, "not supported"),
        (
            lambda s: s.replace('<child link="dist"/>', '<child link="nowhere"/>'),
            URDFStructureError,
            "not defined",
        ),
        (lambda s: s.replace('<mimic joint="j1"', '<mimic joint="ghost"'), URDFStructureError, "mimic"),
        (lambda s: s.replace('lower="0" upper="1.5"', 'lower="2" upper="1.5"', 1), URDFParseError, "above"),
        (lambda s: s.replace('<axis xyz="1 0 0"/>', '<axis xyz="0 0 0"/>', 1), URDFParseError, "zero"),
        (lambda s: s.replace('xyz="0 0 0.04"', 'xyz="0 0"'), URDFParseError, "3 numbers"),
    ],
)
def test_bad_urdfs(mutate, error, words):
    with pytest.raises(error) as info:
        load_hand_from_string(mutate(GOOD), source="tiny.urdf")
    msg = str(info.value)
    assert "tiny.urdf" in msg and words in msg and "->" in msg  # file, what, and a fix


def test_missing_mesh(tmp_path):
    text = GOOD.replace(
        '<geometry><sphere radius="0.009"/></geometry>',
        '<geometry><mesh filename="meshes/tip.stl"/></geometry>',
    )
    (tmp_path / "h.urdf").write_text(text)
    with pytest.raises(MissingMeshError) as info:
        load_hand(tmp_path / "h.urdf")
    assert "meshes/tip.stl" in str(info.value) and "link 'dist'" in str(info.value)


def test_corrupt_mesh(tmp_path):
    text = GOOD.replace(
        '<geometry><sphere radius="0.009"/></geometry>', '<geometry><mesh filename="tip.stl"/></geometry>'
    )
    (tmp_path / "h.urdf").write_text(text)
    (tmp_path / "tip.stl").write_bytes(b"solid x\n garbage \x00\x01")
    with pytest.raises(MissingMeshError):
        load_hand(tmp_path / "h.urdf")


def test_millimetre_mesh(tmp_path):
    trimesh.creation.box(extents=(18.0, 18.0, 30.0)).export(tmp_path / "tip.stl")  # 18 x 30 mm, in mm
    text = GOOD.replace(
        '<geometry><sphere radius="0.009"/></geometry>', '<geometry><mesh filename="tip.stl"/></geometry>'
    )
    (tmp_path / "h.urdf").write_text(text)
    with pytest.raises(MeshUnitsError) as info:
        load_hand(tmp_path / "h.urdf")
    assert 'scale="0.001 0.001 0.001"' in str(info.value)
    (tmp_path / "h.urdf").write_text(
        text.replace('filename="tip.stl"', 'filename="tip.stl" scale="0.001 0.001 0.001"')
    )
    hand = load_hand(tmp_path / "h.urdf")
    assert hand.link("dist").primitive.name in ("box", "cylinder")
    assert (
        np.allclose(sorted(hand.link("dist").primitive.size)[-1], 0.03, atol=1e-6)
        or hand.link("dist").primitive.name == "cylinder"
    )


def test_package_uri_resolves(tmp_path):
    pkg = tmp_path / "my_hand_description"
    (pkg / "meshes").mkdir(parents=True)
    (pkg / "urdf").mkdir()
    trimesh.creation.icosphere(radius=0.009).export(pkg / "meshes" / "tip.stl")
    text = GOOD.replace(
        '<geometry><sphere radius="0.009"/></geometry>',
        '<geometry><mesh filename="package://my_hand_description/meshes/tip.stl"/></geometry>',
    )
    (pkg / "urdf" / "h.urdf").write_text(text)
    hand = load_hand(pkg / "urdf" / "h.urdf")
    assert hand.link("dist").collisions[0].mesh_path == (pkg / "meshes" / "tip.stl").resolve()


# --- fuzzing: nothing but MachaGraspError escapes ---------------------------------------------------
_TOKENS = [
    "nan",
    "inf",
    "-1",
    "0",
    "1e9",
    "",
    '"',
    "<",
    ">",
    "/>",
    "</link>",
    "<joint",
    "xyz",
    "=",
    " ",
    "abc",
    "revolute",
    "fixed",
    "continuous",
    "prismatic",
    "palm",
    "prox",
    "mimic",
    "0 0",
    "1 0 0 0",
]


@st.composite
def mutated(draw):
    text = GOOD
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["delete", "insert", "replace_number", "swap_attr"]))
        if kind == "delete":
            i = draw(st.integers(0, len(text) - 1))
            n = draw(st.integers(1, 20))
            text = text[:i] + text[i + n :]
        elif kind == "insert":
            i = draw(st.integers(0, len(text)))
            text = text[:i] + draw(st.sampled_from(_TOKENS)) + text[i:]
        elif kind == "replace_number":
            nums = list(re.finditer(r"-?\d+(\.\d+)?", text))
            if nums:
                m = nums[draw(st.integers(0, len(nums) - 1))]
                text = text[: m.start()] + draw(st.sampled_from(_TOKENS)) + text[m.end() :]
        else:
            names = list(re.finditer(r'"(palm|prox|dist|tip|j1|j2|jt)"', text))
            if names:
                m = names[draw(st.integers(0, len(names) - 1))]
                text = (
                    text[: m.start()]
                    + '"'
                    + draw(st.sampled_from(["palm", "prox", "dist", "tip", "j1", "x"]))
                    + '"'
                    + text[m.end() :]
                )
    return text


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated())
def test_fuzz_only_typed_errors_escape(text):
    try:
        hand = load_hand_from_string(text, source="fuzz.urdf")
    except MachaGraspError:
        return
    # whatever loads is usable
    assert hand.dof >= 1
    assert np.all(np.isfinite(hand.tokens().tokens))
    hand.kal_weights(hand.mid_q)


# --- odd kinematic trees through predict and synthesis: nothing but MachaGraspError escapes ---------
@pytest.fixture(scope="module")
def untrained():
    from machagrasp.predict import MachaGrasp

    return MachaGrasp.untrained()


@pytest.fixture(scope="module")
def cylinder():
    from machagrasp.objects import object_from_id

    return object_from_id("procedural:cylinder:12")


def _predict_and_synthesise(text: str, model, obj) -> None:
    """Load, propose, predict and run one closing-oracle grasp and one hold test of the prediction."""
    from machagrasp.sim import HoldTester, oracle_grasp
    from machagrasp.sim._proposals import propose_at_least

    hand = load_hand_from_string(text, source="odd.urdf")
    tester = HoldTester(hand, obj)
    points, normals = obj.sample_surface(512, 0)
    props = propose_at_least(tester.scene, points, normals, 2, np.random.default_rng(0))
    pred = model.predict(hand, obj, props.T_object_wrist)
    assert pred.q.shape == (len(props.T_object_wrist), hand.dof) and np.all(np.isfinite(pred.q))
    oracle_grasp(tester, props.T_object_wrist[0], props.q_open[0])
    tester.run(props.T_object_wrist[0], np.clip(pred.q[0], hand.lower, hand.upper))


@settings(
    max_examples=20,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(st.sampled_from([*ODD_KINDS, "procedural"]), st.integers(0, 100_000))
def test_fuzz_odd_trees_through_predict_and_synthesis(untrained, cylinder, kind, seed):
    """Fingers hanging off the thumb, a single finger, one jaw against a fixed one, a 1 m post, a world link,
    and procedural hands (prismatic jaws, mounts, posts on wrist joints): predict and a synthesis step either
    work or raise a MachaGraspError."""
    ph = generate_hand(seed) if kind == "procedural" else generate_odd_hand(seed, kind)
    with contextlib.suppress(MachaGraspError):  # anything else fails the test
        _predict_and_synthesise(ph.urdf, untrained, cylinder)


@pytest.mark.parametrize("kind", ODD_KINDS)
def test_every_odd_tree_loads_and_predicts(untrained, cylinder, kind):
    """Each odd tree (seed 0) is a usable hand: it loads, proposes, predicts and synthesises. One jaw against
    a fixed one is the exception: the fixed jaw is part of the palm's rigid body and sticks out in front of
    the palm surface, which the error says."""
    from machagrasp.errors import NoProposalError

    if kind != "one_jaw":
        _predict_and_synthesise(generate_odd_hand(0, kind).urdf, untrained, cylinder)
        return
    with pytest.raises(NoProposalError, match="palm's own body reaches into the object"):
        _predict_and_synthesise(generate_odd_hand(0, kind).urdf, untrained, cylinder)


BLOCK = GOOD.replace('<sphere radius="0.009"/>', '<sphere radius="0.4"/>')
"""A hand whose fingertip is a 0.8 m ball: every pose touches the object."""


def test_no_proposal_is_a_typed_error_naming_the_cause(cylinder):
    from machagrasp.errors import NoProposalError, SimulationError
    from machagrasp.sim import HoldTester
    from machagrasp.sim._proposals import propose_at_least

    hand = load_hand_from_string(BLOCK, source="block.urdf")
    tester = HoldTester(hand, cylinder)
    points, normals = cylinder.sample_surface(512, 0)
    with pytest.raises(NoProposalError) as info:
        propose_at_least(tester.scene, points, normals, 3, np.random.default_rng(0))
    msg = str(info.value)
    assert isinstance(info.value, SimulationError)
    assert "block.urdf" in msg and "0 collision-free wrist proposals" in msg and "150 candidates" in msg
    assert "the fingers touch it" in msg and "->" in msg


def test_predict_cli_without_proposals_is_one_line(tmp_path, capsys):
    from machagrasp.cli import main as cli_main

    (tmp_path / "block.urdf").write_text(BLOCK)
    code = cli_main(
        ["predict", "--hand", str(tmp_path / "block.urdf"), "--object", "mug", "--proposals", "2"]
    )
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err and "collision-free wrist proposals" in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(
    ("config", "cause"),
    [
        (
            {"closing": {f"{f}_q1": -1 for f in ("index", "middle", "ring", "pinky")} | {"thumb_q2": -1}},
            "reversed",
        ),
        ({"palm_link": "thumb_base"}, "palm's own body"),
    ],
)
def test_no_proposal_names_the_likely_cause(cylinder, config, cause):
    """A reversed closing config makes the 'open' pre-shape the narrow one; the mount as palm puts the palm
    box in front of the palm surface: the diagnosis tells them apart."""
    from pathlib import Path

    from machagrasp.hand import HandConfig
    from machagrasp.sim import HoldTester, ProposalConfig, Proposals
    from machagrasp.sim._proposals import proposal_failure

    urdf = Path(__file__).parent / "fixtures" / "thumb_mount_hand.urdf"
    hand = load_hand(urdf, config=HandConfig(**config))
    tester = HoldTester(hand, cylinder)
    points, normals = cylinder.sample_surface(512, 0)
    none = Proposals(np.zeros((0, 4, 4)), np.zeros((0, hand.dof)), np.zeros(0, dtype=np.int64), 400)
    assert cause in str(proposal_failure(tester.scene, points, normals, none, ProposalConfig()))


def test_a_finger_without_a_closing_direction_is_a_warning():
    """A finger that only twists about its own axis has no closing direction: it is held, and the warnings
    say so and name the [closing] key."""
    twist = GOOD.replace('<axis xyz="1 0 0"/>', '<axis xyz="0 0 1"/>')
    hand = load_hand_from_string(twist, source="twist.urdf")
    assert hand.roles == ("spread",) and hand.closing_direction.tolist() == [0.0]
    messages = [w.message for w in hand.warnings]
    assert any("no clear closing direction" in m for m in messages)
    assert any("has no DoF that closes it" in m for m in messages)
    assert {w.key for w in hand.warnings} == {"closing.j1"}


def test_a_real_hand_loads_by_its_shared_name_and_an_unknown_name_says_what_there_is():
    from _support import hand_path

    from machagrasp.errors import UnknownHandError
    from machagrasp.hand import resolve_hand_path

    path = hand_path("more:panda_gripper")  # skips where ../shared is absent
    assert resolve_hand_path("more:panda_gripper") == path
    assert load_hand("more:panda_gripper").urdf_hash == load_hand(path).urdf_hash
    with pytest.raises(UnknownHandError, match=r"more:no_such_hand.*panda_gripper"):
        resolve_hand_path("more:no_such_hand")
