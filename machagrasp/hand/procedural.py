"""Procedural hands: seeded random hand URDFs with their ground truth, to test the hand analysis on kinematic
trees it has never seen.

:func:`generate_hand` draws one hand from a seed (a ``numpy`` generator seeded with ``(crc32("hand"), seed)``,
so a seed gives the same URDF text on every run): 2-5 fingers of 1-4 phalanges, or a parallel-jaw gripper
with prismatic jaws. What varies:

* **layout**: ``row`` (an anthropomorphic palm, box or round: fingers on its top edge curling over its front,
  an optional thumb on the front side curling up towards them), ``circle`` (a claw: fingers on a circle of
  the palm's front face curling inwards), ``opposed`` (two rows facing each other), ``jaw`` (two box jaws
  sliding together on prismatic joints);
* **joints**: spread (abduction) joints, a thumb opposition joint, mimic couplings (the distal joint following
  the one before, every joint of a finger following its first, a finger on one joint whose follower has a
  large offset so that it is deeply curled at mid-range, several fingers on one actuator, mirrored jaws),
  the sign convention of every joint (an axis may point either way, so a finger may close towards its lower
  limit), its limits, and the orientation of every link frame;
* **structure**: palm size and shape, finger placement, splay and length, geometry-less ``*_tip`` frames or
  sphere fingertip pads, a geometry-less ``world`` root, a mounting post (fixed, or on one or two wrist
  joints), a small mount fixed to the palm that all fingers hang off (so the palm is not their lowest common
  ancestor), a plate fixed behind the palm; box, cylinder and sphere links only.

The ground truth (:class:`HandTruth`) is what the construction means: the palm link, the distal link (with
geometry) of every finger, each independent DoF's role, and its closing sign: which way curls the finger over
the palm's front (a positive turn about a finger frame's x axis), or slides the jaws together.
:func:`generate_odd_hand` draws trees that have no meaningful truth (fingers hanging off the thumb, a single
finger, one jaw against a fixed one, a 1 m post, a world link) for robustness tests.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Literal

import numpy as np

from ..geometry import axis_angle_to_matrix, make_transform, matrix_to_rpy, quat_wxyz_to_matrix
from ._analysis import Role

if TYPE_CHECKING:
    from ._model import HandModel

Layout = Literal["row", "circle", "opposed", "jaw"]
LAYOUTS: tuple[Layout, ...] = ("row", "circle", "opposed", "jaw")
LAYOUT_P = (0.35, 0.3, 0.2, 0.15)
"""How often :func:`generate_hand` draws each layout."""
MOUNTS = ("root", "world", "post", "post_wrist")
ODD_KINDS = ("fingers_off_thumb", "single_finger", "one_jaw", "long_post", "world_link")
"""The trees :func:`generate_odd_hand` draws from."""
COUPLINGS = ("none", "distal", "all", "offset")
COUPLING_P = (0.5, 0.25, 0.15, 0.1)


@dataclass(frozen=True, eq=False)
class HandTruth:
    """What a procedural hand is, by construction."""

    palm_link: str
    fingertips: tuple[str, ...]
    """The distal link (with geometry) of every finger."""
    roles: dict[str, Role]
    """Independent DoF name -> its role."""
    closing: dict[str, int]
    """Independent DoF name -> +1 closes towards the upper limit, -1 towards the lower, 0 held."""
    palm_normal: np.ndarray
    """(3,) unit vector out of the palm's grasping side, in the wrist frame (the URDF root; a geometry-less
    ``world`` root skipped)."""


@dataclass(frozen=True, eq=False)
class ProceduralHand:
    """One generated hand."""

    name: str
    """``proc_<layout>_<seed>`` (``odd_<kind>_<seed>`` from :func:`generate_odd_hand`)."""
    seed: int
    layout: Layout
    urdf: str
    """The URDF text (primitives only, no meshes)."""
    truth: HandTruth | None
    """The ground truth; ``None`` for an odd tree."""
    reversed_joints: frozenset[str] = frozenset()
    """The movable joints written with the opposite sign convention (``reverse_share``)."""


# -----------------------------------------------------------------------------------------------------
# URDF text
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Geom:
    """One primitive and its pose in the design frame."""

    kind: Literal["box", "cylinder", "sphere"]
    size: tuple[float, ...]
    """box (x, y, z); cylinder (radius, length) along its z; sphere (radius,)."""
    T: np.ndarray
    """(4, 4) pose in the design frame (the frame the hand is laid out in; only relative poses reach the
    URDF)."""


@dataclass
class _Builder:
    """Collects links and joints; every pose is given in the design frame and made relative on output."""

    name: str
    frames: dict[str, np.ndarray] = field(default_factory=dict)
    """Link name -> (4, 4) its frame in the design frame (at q = 0)."""
    links: list[str] = field(default_factory=list)
    joints: dict[str, str] = field(default_factory=dict)
    """Joint name -> its XML (insertion order)."""
    dofs: dict[str, tuple[Role, int]] = field(default_factory=dict)
    """Independent DoF -> (role, closing sign)."""
    leaders: set[str] = field(default_factory=set)
    """Joints some mimic follows."""
    reverse: np.random.Generator | None = None
    """Draws which movable joints are written with the opposite sign convention (None: none are)."""
    reverse_share: float = 0.0
    """The chance that a movable joint is."""
    reversed: dict[str, bool] = field(default_factory=dict)
    """Movable joint -> written reversed: axis negated, limits [lo, hi] as [-hi, -lo], so that the joint
    value is negated and the motion is the same."""

    def is_reversed(self, joint: str) -> bool:
        """Whether ``joint`` is written reversed (drawn on first asking, so a leader's draw comes first)."""
        if joint not in self.reversed:
            self.reversed[joint] = self.reverse is not None and bool(
                self.reverse.random() < self.reverse_share
            )
        return self.reversed[joint]

    def link(self, name: str, frame: np.ndarray, geoms: tuple[_Geom, ...] = (), mass: float = 0.0) -> str:
        """Add link ``name`` whose frame is ``frame`` (4, 4, design frame), with ``geoms``."""
        self.frames[name] = frame
        if not geoms:
            self.links.append(f'  <link name="{name}"/>')
            return name
        inv = np.linalg.inv(frame)
        body = []
        for g in geoms:
            for tag in ("visual", "collision"):
                body.append(f"    <{tag}>{_origin(inv @ g.T)}<geometry>{_shape(g)}</geometry></{tag}>")
        body.append(_inertial(inv @ geoms[0].T, geoms, mass))
        self.links.append(f'  <link name="{name}">\n' + "\n".join(body) + "\n  </link>")
        return name

    def joint(self, name: str, kind: str, parent: str, child: str, motion: _Motion | None = None) -> None:
        """Add joint ``name`` from ``parent`` to ``child`` (both already added), movable along ``motion``."""
        T = np.linalg.inv(self.frames[parent]) @ self.frames[child]
        lines = [
            f'  <joint name="{name}" type="{kind}">',
            f'    <parent link="{parent}"/><child link="{child}"/>',
            f"    {_origin(T)}",
        ]
        if motion is not None:
            motion = self._written(name, motion)
            lo, hi = motion.limits
            lines.append(f'    <axis xyz="{_num(self.frames[child][:3, :3].T @ motion.axis)}"/>')
            lines.append(f'    <limit lower="{lo:.5f}" upper="{hi:.5f}" effort="2" velocity="4"/>')
            if motion.mimic is not None:
                lead, mult, off = motion.mimic
                lines.append(f'    <mimic joint="{lead}" multiplier="{mult:.5f}" offset="{off:.5f}"/>')
                self.leaders.add(lead)
            elif motion.role is not None:
                self.dofs[name] = (motion.role, motion.closing)
        self.joints[name] = "\n".join(lines) + "\n  </joint>"

    def _written(self, name: str, motion: _Motion) -> _Motion:
        """``motion`` as the URDF writes it: with the joint's sign convention reversed where drawn so. A
        reversed joint's value is the negative of the design's; a mimic ``q_f = m q_l + c`` becomes
        ``q_f' = (s_f s_l m) q_l' + s_f c`` (s = -1 for a reversed joint)."""
        s_f = -1.0 if self.is_reversed(name) else 1.0
        mimic = motion.mimic
        if mimic is not None:
            lead, mult, off = mimic
            s_l = -1.0 if self.is_reversed(lead) else 1.0
            mimic = (lead, s_f * s_l * mult, s_f * off)
        if s_f > 0:
            return replace(motion, mimic=mimic)
        lo, hi = motion.limits
        return replace(motion, axis=-motion.axis, limits=(-hi, -lo), mimic=mimic, closing=-motion.closing)

    def text(self) -> str:
        body = "\n".join(self.links + list(self.joints.values()))
        return f'<?xml version="1.0"?>\n<robot name="{self.name}">\n{body}\n</robot>\n'


@dataclass(frozen=True)
class _Motion:
    """How a movable joint moves: axis (design frame), limits, mimic, and its truth when independent."""

    axis: np.ndarray
    limits: tuple[float, float]
    mimic: tuple[str, float, float] | None = None
    """(leader, multiplier, offset)."""
    role: Role | None = None
    closing: int = 0


def _num(v: np.ndarray) -> str:
    return " ".join(f"{float(x):.6f}" for x in np.asarray(v).ravel())


def _origin(T: np.ndarray) -> str:
    return f'<origin xyz="{_num(T[:3, 3])}" rpy="{_num(matrix_to_rpy(T[:3, :3]))}"/>'


def _shape(g: _Geom) -> str:
    if g.kind == "box":
        return f'<box size="{_num(np.array(g.size))}"/>'
    if g.kind == "cylinder":
        return f'<cylinder radius="{g.size[0]:.6f}" length="{g.size[1]:.6f}"/>'
    return f'<sphere radius="{g.size[0]:.6f}"/>'


def _inertial(T_link_com: np.ndarray, geoms: tuple[_Geom, ...], mass: float) -> str:
    """An isotropic inertia (a solid sphere as wide as the largest geometry) at the first geometry."""
    extent = max(max(g.size) * (1 if g.kind == "box" else 2) for g in geoms)
    inertia = mass * extent**2 / 10
    return (
        f'    <inertial><origin xyz="{_num(T_link_com[:3, 3])}"/><mass value="{mass:.5f}"/>'
        f'<inertia ixx="{inertia:.4e}" ixy="0" ixz="0" iyy="{inertia:.4e}" iyz="0" izz="{inertia:.4e}"/>'
        "</inertial>"
    )


# -----------------------------------------------------------------------------------------------------
# Geometry helpers
# -----------------------------------------------------------------------------------------------------
def _frame(origin: np.ndarray, z: np.ndarray, inward: np.ndarray) -> np.ndarray:
    """(4, 4) a finger frame at ``origin``: z along the finger, y = -inward, x = y x z (so that a positive
    turn about x curls z towards ``inward``)."""
    zz = z / np.linalg.norm(z)
    yy = -(inward - (inward @ zz) * zz)
    yy /= np.linalg.norm(yy)
    return make_transform(np.stack([np.cross(yy, zz), yy, zz], axis=1), origin)


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    """(3, 3) a uniformly random rotation (from a normally drawn quaternion)."""
    return quat_wxyz_to_matrix(rng.normal(size=4))


def _link_frame(rng: np.random.Generator, T: np.ndarray, p: float = 0.4) -> np.ndarray:
    """``T`` (4, 4), its rotation randomised with probability ``p`` (URDFs put link frames any way round)."""
    if rng.random() < p:
        return make_transform(T[:3, :3] @ _random_rotation(rng), T[:3, 3])
    return T


def _at(T: np.ndarray, z: float) -> np.ndarray:
    """``T`` moved by ``z`` along its own z axis."""
    return T @ make_transform(t=np.array([0.0, 0.0, z]))


# -----------------------------------------------------------------------------------------------------
# Fingers
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class _FingerSpec:
    """Where a finger leaves the palm and how it is built."""

    name: str
    frame: np.ndarray
    """(4, 4) design frame at the root: z along the open finger; a positive turn about x curls it inwards."""
    spread_axis: np.ndarray | None
    """(3,) design-frame axis of a spread joint at the root (None: none)."""
    length: float
    phalanges: int
    radius: float
    opposition_axis: np.ndarray | None = None
    """(3,) design-frame axis of an opposition joint at the root, before any spread joint (a thumb's)."""
    opens_out: bool = False
    """The first joint opens the finger outwards past straight (a claw's)."""


def _limits(sign: int, lo: float, hi: float) -> tuple[float, float]:
    """Joint limits of the natural curl range [lo, hi] (rad) under axis sign ``sign``."""
    a, b = sign * lo, sign * hi
    return (min(a, b), max(a, b))


def _flex_ranges(
    rng: np.random.Generator, n: int, coupling: str, opens_out: bool
) -> list[tuple[float, float]]:
    """Natural curl ranges of the ``n`` flexion joints of a finger, their upper ends within a curl budget of
    2.2-3.4 rad; ``opens_out``: the first joint opens 0.15-0.5 rad outwards (a claw's). ``offset``: one joint
    over [0, 2.09] whose follower adds 0.72 rad (curled deep at mid-range)."""
    if coupling == "offset":
        return [(0.0, 2.0944), (0.0, 2.95)]
    hi = rng.uniform(1.0, 1.7, size=n)
    hi = hi * min(1.0, rng.uniform(2.2, 3.4) / hi.sum())
    lo = rng.uniform(-0.2, 0.1, size=n)
    if opens_out:
        lo[0] = rng.uniform(-0.5, -0.15)
    return [(float(a), float(max(b, a + 0.6))) for a, b in zip(lo, hi)]


def _root_joints(
    b: _Builder, rng: np.random.Generator, spec: _FingerSpec, parent: str
) -> tuple[str, str | None]:
    """The opposition and spread joints at a finger's root (each moving a small knuckle); returns the link
    the phalanges hang off and the spread joint's name."""
    node, spread = parent, None
    for kind, axis in (("opp", spec.opposition_axis), ("spread", spec.spread_axis)):
        if axis is None:
            continue
        knuckle = b.link(
            f"{spec.name}_{kind}",
            _link_frame(rng, spec.frame),
            (_Geom("sphere", (spec.radius,), spec.frame),),
            0.005,
        )
        width = rng.uniform(0.2, 0.5) if kind == "spread" else rng.uniform(0.6, 1.3)
        limits = (-width, width) if rng.random() < 0.6 else (0.0, width)
        sign = int(rng.choice([-1, 1]))
        name = f"{spec.name}_{kind}_joint"
        b.joint(name, "revolute", node, knuckle, _Motion(sign * axis, limits, role="spread"))
        spread = name if kind == "spread" else spread
        node = knuckle
    return node, spread


def _phalanx_geom(
    rng: np.random.Generator, spec: _FingerSpec, start: float, length: float, k: int, last: bool
) -> _Geom:
    """The primitive of phalanx ``k`` along the finger from ``start`` over ``length``: a cylinder, a box or
    (a short distal phalanx) a sphere."""
    radius = spec.radius * (1 - 0.08 * k)
    kinds = ["cylinder", "box", "sphere"] if last and length < 4 * radius else ["cylinder", "box"]
    kind = str(rng.choice(kinds))
    centre = _at(spec.frame, start + length / 2)
    if kind == "box":
        return _Geom("box", (2 * radius, 2 * radius, length), centre)
    if kind == "sphere":
        return _Geom("sphere", (max(radius, length / 2),), centre)
    return _Geom("cylinder", (radius, length), centre)


def _build_finger(
    b: _Builder, rng: np.random.Generator, spec: _FingerSpec, parent: str, coupling: str
) -> tuple[str, str, str | None]:
    """Add one finger below ``parent``: root joints, one flexion joint per phalanx (coupled as ``coupling``
    says: ``none``, ``distal``: the last follows the one before, ``all``: every one follows the first,
    ``offset``: two phalanges on one joint), then a tip frame or pad. Returns (distal link with geometry,
    first flexion joint, spread joint)."""
    node, spread = _root_joints(b, rng, spec, parent)
    n = 2 if coupling == "offset" else spec.phalanges
    ranges = _flex_ranges(rng, n, coupling, spec.opens_out)
    lengths = np.sort(rng.dirichlet(np.full(n, 4.0)) * spec.length)[::-1]
    start = 0.0
    joints: list[
        tuple[str, tuple[float, float], int]
    ] = []  # (name, natural range, sign) of each flexion joint
    for k in range(n):
        sign = int(rng.choice([-1, 1]))
        link = b.link(
            f"{spec.name}_l{k + 1}",
            _link_frame(rng, _at(spec.frame, start)),
            (_phalanx_geom(rng, spec, start, float(lengths[k]), k, k == n - 1),),
            0.01,
        )
        follows = k > 0 and (coupling in ("all", "offset") or (coupling == "distal" and k == n - 1))
        source = (joints[0] if coupling in ("all", "offset") else joints[-1]) if joints else None
        axis = sign * spec.frame[:3, 0]
        motion = _follower(rng, axis, sign, source, coupling) if follows else None
        b.joint(
            f"{spec.name}_j{k + 1}",
            "revolute",
            node,
            link,
            motion or _Motion(axis, _limits(sign, *ranges[k]), role="flex", closing=sign),
        )
        joints.append((f"{spec.name}_j{k + 1}", ranges[k], sign))
        node, start = link, start + float(lengths[k])
    return _finish_tip(b, rng, spec, node, start), joints[0][0], spread


def _follower(
    rng: np.random.Generator,
    axis: np.ndarray,
    sign: int,
    source: tuple[str, tuple[float, float], int] | None,
    coupling: str,
) -> _Motion:
    """The motion of a flexion joint that follows ``source`` (name, natural range, sign): natural curl
    ``theta = m theta_source + c``, so ``q = sign (m sign_source q_source + c)``."""
    assert source is not None
    name, (lo, hi), lead_sign = source
    m = 1.0585 if coupling == "offset" else float(rng.uniform(0.6, 1.3))
    c = 0.7235 if coupling == "offset" else float(rng.uniform(-0.1, 0.4))
    span = (m * lo + c - 0.05, m * hi + c + 0.05)
    return _Motion(axis, _limits(sign, *span), mimic=(name, sign * lead_sign * m, sign * c))


def _finish_tip(b: _Builder, rng: np.random.Generator, spec: _FingerSpec, distal: str, end: float) -> str:
    """A geometry-less ``*_tip`` frame (55 %), a sphere pad on a fixed joint (15 %) or nothing at the end of
    the finger; returns the finger's distal link with geometry."""
    frame = _at(spec.frame, end)
    roll = rng.random()
    if roll < 0.55:
        b.joint(
            f"{spec.name}_tip_joint", "fixed", distal, b.link(f"{spec.name}_tip", _link_frame(rng, frame))
        )
        return distal
    if roll < 0.7:
        r = spec.radius * 0.85
        pad = b.link(
            f"{spec.name}_pad", _link_frame(rng, frame), (_Geom("sphere", (r,), _at(frame, 0.5 * r)),), 0.004
        )
        b.joint(f"{spec.name}_pad_joint", "fixed", distal, pad)
        return pad
    return distal


# -----------------------------------------------------------------------------------------------------
# Layouts: the palm and where the fingers leave it, in the design frame (the palm's back at z = 0)
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Palm:
    geom: _Geom
    normal: np.ndarray
    """(3,) out of the grasping side."""
    back: np.ndarray
    """(4, 4) a frame on the palm's far side from the fingers, z pointing away from the palm (mounts and
    plates go there)."""
    fingers: tuple[_FingerSpec, ...]


def _row_palm(rng: np.random.Generator, n: int) -> _Palm:
    """An anthropomorphic palm (front -y, fingers along +z) with an optional thumb on the front side."""
    W, H = rng.uniform(0.06, 0.1), rng.uniform(0.06, 0.11)
    round_palm = rng.random() < 0.25
    T = W if round_palm else rng.uniform(0.015, 0.035)
    centre = make_transform(t=np.array([0.0, 0.0, H / 2]))
    geom = _Geom("cylinder", (W / 2, H), centre) if round_palm else _Geom("box", (W, T, H), centre)
    thumb = True  # an anthropomorphic palm without an opposing thumb can only hook
    n_f = n - int(thumb)
    spread = rng.random() < 0.5
    radius = float(rng.uniform(0.006, 0.01))
    half = (W / 2 - radius - 0.004) * (0.7 if round_palm else 0.9)
    xs = np.linspace(-half, half, n_f) if n_f > 1 else np.zeros(1)
    specs = []
    for k, x in enumerate(xs):
        splay = axis_angle_to_matrix(np.array([0.0, 1.0, 0.0]), float(rng.uniform(-0.12, 0.12)))
        origin = np.array([x, rng.uniform(-0.3, 0.1) * T * (0.3 if round_palm else 1.0), H + radius + 0.002])
        fr = _frame(origin, splay @ np.array([0.0, 0.0, 1.0]), np.array([0.0, -1.0, 0.0]))
        specs.append(_spec(rng, f"f{k}", fr, fr[:3, 1] if spread else None, radius))
    if thumb:
        specs.insert(0, _thumb(rng, W, T, H, radius * 1.1))
    back = _frame(np.array([0.0, T / 2, 0.3 * H]), np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    return _Palm(geom, np.array([0.0, -1.0, 0.0]), back, tuple(specs))


def _spec(
    rng: np.random.Generator,
    name: str,
    frame: np.ndarray,
    spread: np.ndarray | None,
    radius: float,
    opens_out: bool = False,
) -> _FingerSpec:
    """A finger of 1-4 phalanges and 6-11 cm at ``frame``."""
    return _FingerSpec(
        name,
        frame,
        None if spread is None else spread.copy(),
        float(rng.uniform(0.06, 0.11)),
        int(rng.integers(1, 5)),
        radius,
        opens_out=opens_out,
    )


def _thumb(rng: np.random.Generator, W: float, T: float, H: float, radius: float) -> _FingerSpec:
    """A thumb on the front (-y) side of a row palm, pointing out and forwards, curling up (+z) towards the
    fingers; an opposition joint (about +z) in 60 % of the hands."""
    alpha = rng.uniform(0.3, 1.2)
    z = np.array([-math.cos(alpha), -math.sin(alpha), 0.0])
    origin = np.array([-W / 2 + 0.012, -T / 2 - radius - 0.002, rng.uniform(0.15, 0.4) * H]) + 0.01 * z
    fr = _frame(origin, z, np.array([0.0, 0.0, 1.0]))
    opposition = np.array([0.0, 0.0, 1.0]) if rng.random() < 0.6 else None
    return _FingerSpec(
        "th", fr, None, float(rng.uniform(0.06, 0.09)), int(rng.integers(2, 4)), radius, opposition
    )


def _circle_palm(rng: np.random.Generator, n: int) -> _Palm:
    """A claw: fingers on a circle of the front face (+z) curling inwards, each splayed out by up to 0.3 rad;
    spread joints turn a finger about its own axis (as the Barrett hand's do)."""
    R, H = rng.uniform(0.04, 0.065), rng.uniform(0.02, 0.06)
    centre = make_transform(t=np.array([0.0, 0.0, H / 2]))
    geom = (
        _Geom("cylinder", (R, H), centre) if rng.random() < 0.6 else _Geom("box", (2 * R, 2 * R, H), centre)
    )
    spread = rng.random() < 0.5
    radius = float(rng.uniform(0.007, 0.011))
    phi0 = rng.uniform(0, 2 * math.pi)
    specs = []
    for k in range(n):
        phi = phi0 + 2 * math.pi * k / n + rng.uniform(-0.2, 0.2)
        u = np.array([math.cos(phi), math.sin(phi), 0.0])
        beta = rng.uniform(0.0, 0.3)
        z = math.cos(beta) * np.array([0.0, 0.0, 1.0]) + math.sin(beta) * u
        inward = math.sin(beta) * np.array([0.0, 0.0, 1.0]) - math.cos(beta) * u
        origin = (R - radius - 0.006) * u + np.array([0.0, 0.0, H + radius + 0.002])
        fr = _frame(origin, z, inward)
        specs.append(_spec(rng, f"f{k}", fr, fr[:3, 2] if spread else None, radius, opens_out=True))
    back = _frame(np.zeros(3), np.array([0.0, 0.0, -1.0]), np.array([1.0, 0.0, 0.0]))
    return _Palm(geom, np.array([0.0, 0.0, 1.0]), back, tuple(specs))


def _opposed_palm(rng: np.random.Generator, n: int) -> _Palm:
    """Two rows of fingers on the front face (+z) facing each other across y."""
    W, D, H = rng.uniform(0.04, 0.09), rng.uniform(0.07, 0.11), rng.uniform(0.02, 0.05)
    geom = _Geom("box", (W, D, H), make_transform(t=np.array([0.0, 0.0, H / 2])))
    spread = rng.random() < 0.4
    radius = float(rng.uniform(0.007, 0.011))
    n_a = (n + 1) // 2
    specs: list[_FingerSpec] = []
    for side, count in ((1.0, n_a), (-1.0, n - n_a)):
        half = W / 2 - radius - 0.004
        for x in np.linspace(-half, half, count) if count > 1 else np.zeros(count):
            beta = rng.uniform(0.0, 0.25)
            z = np.array([0.0, side * math.sin(beta), math.cos(beta)])
            inward = np.array([0.0, -side * math.cos(beta), math.sin(beta)])
            origin = np.array([x, side * (D / 2 - radius - 0.004), H + radius + 0.002])
            fr = _frame(origin, z, inward)
            specs.append(
                _spec(rng, f"f{len(specs)}", fr, fr[:3, 2] if spread else None, radius, opens_out=True)
            )
    back = _frame(np.zeros(3), np.array([0.0, 0.0, -1.0]), np.array([1.0, 0.0, 0.0]))
    return _Palm(geom, np.array([0.0, 0.0, 1.0]), back, tuple(specs))


def _jaw_palm(rng: np.random.Generator) -> tuple[_Palm, tuple[float, float, float, float]]:
    """A gripper body (front +z) and its jaws' (half-width, thickness, depth, length)."""
    W, D, H = rng.uniform(0.1, 0.16), rng.uniform(0.03, 0.06), rng.uniform(0.02, 0.05)
    geom = _Geom("box", (W, D, H), make_transform(t=np.array([0.0, 0.0, H / 2])))
    back = _frame(np.zeros(3), np.array([0.0, 0.0, -1.0]), np.array([1.0, 0.0, 0.0]))
    jaws = (W / 2, rng.uniform(0.008, 0.016), rng.uniform(0.015, 0.03), rng.uniform(0.04, 0.08))
    return _Palm(geom, np.array([0.0, 0.0, 1.0]), back, ()), (*jaws[:3], jaws[3])


def _jaws(
    b: _Builder, rng: np.random.Generator, parent: str, H: float, dims: tuple[float, ...], fixed_second: bool
) -> list[str]:
    """Two box jaws on the front face sliding along x towards each other (a prismatic joint each; the second
    mirrors the first in 60 %). A jaw whose axis points outwards closes towards its lower limit (the Panda
    gripper's convention); ``fixed_second``: the second jaw is fixed (one moving jaw)."""
    half, t, w, L = dims
    stroke = float(rng.uniform(0.025, half - t - 0.005))
    mirrored = rng.random() < 0.6
    tips: list[str] = []
    lead: tuple[str, int] | None = None
    for side in (1.0, -1.0):
        inward = np.array([-side, 0.0, 0.0])
        sign = int(rng.choice([-1, 1]))
        x0 = stroke + t / 2 + 0.002 if sign > 0 else t / 2 + 0.002  # where q = 0 puts the jaw
        frame = _frame(np.array([side * x0, 0.0, H + 0.001]), np.array([0.0, 0.0, 1.0]), inward)
        name = f"jaw_{'a' if side > 0 else 'b'}"
        jaw = b.link(name, _link_frame(rng, frame), (_Geom("box", (w, t, L), _at(frame, L / 2)),), 0.03)
        if fixed_second and side < 0:
            b.joint(f"{name}_joint", "fixed", parent, jaw)
            continue
        if lead is not None and mirrored:
            same = sign == lead[1]
            motion = _Motion(
                inward * sign, (0.0, stroke), mimic=(lead[0], 1.0 if same else -1.0, 0.0 if same else stroke)
            )
        else:
            motion = _Motion(inward * sign, (0.0, stroke), role="flex", closing=sign)
            lead = lead or (f"{name}_joint", sign)
        b.joint(f"{name}_joint", "prismatic", parent, jaw, motion)
        tips.append(jaw)
    return tips


# -----------------------------------------------------------------------------------------------------
# Assembly: how the palm hangs off the URDF root, what is fixed to it, the fingers
# -----------------------------------------------------------------------------------------------------
def _mount(b: _Builder, rng: np.random.Generator, palm: _Palm, kind: str) -> tuple[str, str]:
    """Add the root structure and the palm link (``kind``: ``root``, ``world``, ``post``, ``post_wrist`` or
    ``long_post``); returns (palm link, wrist link: the root, a geometry-less ``world`` skipped)."""
    palm_frame = _link_frame(rng, np.eye(4), p=0.6)
    if kind == "world":
        world = b.link("world", make_transform(_random_rotation(rng), rng.uniform(-0.1, 0.1, size=3)))
        palm_link = b.link("palm", palm_frame, (palm.geom,), 0.3)
        b.joint("world_joint", "fixed", world, palm_link)
        return palm_link, palm_link
    if kind == "root":
        return b.link("palm", palm_frame, (palm.geom,), 0.3), "palm"
    length = rng.uniform(0.6, 1.0) if kind == "long_post" else rng.uniform(0.05, 0.25)
    radius = rng.uniform(0.012, 0.025)
    top = _at(palm.back, 0.002)
    post_geom = _Geom("cylinder", (radius, length), _at(top, length / 2))
    parent = b.link("post", _link_frame(rng, top, p=0.6), (post_geom,), 0.5)
    if kind == "post_wrist":
        for k in range(int(rng.integers(1, 3))):
            wrist = b.link(f"wrist{k}", _link_frame(rng, top))
            axis = top[:3, 0] if k == 0 else top[:3, 1]
            b.joint(f"wrist{k}_joint", "revolute", parent, wrist, _Motion(axis, (-0.5, 0.5), role="wrist"))
            parent = wrist
    palm_link = b.link("palm", palm_frame, (palm.geom,), 0.3)
    b.joint("palm_joint", "fixed", parent, palm_link)
    return palm_link, "post"


def _extras(b: _Builder, rng: np.random.Generator, palm_link: str, palm: _Palm) -> str:
    """A plate fixed behind the palm (20 %) and a small mount fixed there that all fingers hang off (25 %);
    returns the link the fingers hang off."""
    if rng.random() < 0.2:
        plate = _Geom("box", (0.03, 0.03, 0.004), _at(palm.back, 0.004))
        b.joint(
            "back_plate_joint",
            "fixed",
            palm_link,
            b.link("back_plate", _link_frame(rng, palm.back), (plate,), 0.02),
        )
    if rng.random() < 0.25:
        box = _Geom("box", (0.012, 0.012, 0.012), _at(palm.back, 0.007))
        mount = b.link("finger_mount", _link_frame(rng, palm.back), (box,), 0.01)
        b.joint("finger_mount_joint", "fixed", palm_link, mount)
        return mount
    return palm_link


def _fingers(b: _Builder, rng: np.random.Generator, palm: _Palm, parent: str, off_first: bool) -> list[str]:
    """Build every finger of ``palm`` below ``parent`` (``off_first``: the others below the first finger's
    first link); one actuator for every finger in 20 % of the circle and opposed hands. Returns the tips."""
    share = len(palm.fingers) >= 2 and rng.random() < 0.2 and not palm.normal[1]
    tips: list[str] = []
    first: tuple[str, str | None] | None = None
    for spec in palm.fingers:
        coupling = str(rng.choice(COUPLINGS, p=COUPLING_P))
        host = parent
        if off_first and tips:
            host = f"{palm.fingers[0].name}_l1"
        tip, flex, spread = _build_finger(b, rng, spec, host, coupling)
        if first is None:
            first = (flex, spread)
        elif share:
            _share(b, flex, first[0])
            if spread is not None and first[1] is not None:
                _share(b, spread, first[1])
        tips.append(tip)
    return tips


def _share(b: _Builder, joint: str, leader: str) -> None:
    """Make ``joint`` follow ``leader`` (both independent, of the same role), unless a mimic follows it."""
    if joint in b.leaders or joint not in b.dofs or leader not in b.dofs:
        return
    role, sign = b.dofs.pop(joint)
    # flex: the closing signs are as written, so the product makes both close together under any writing;
    # spread: mirrored in the design, so a reversed joint flips the written multiplier
    reversal = (-1.0 if b.is_reversed(joint) else 1.0) * (-1.0 if b.is_reversed(leader) else 1.0)
    mult = float(sign * b.dofs[leader][1]) if role == "flex" else -1.0 * reversal
    xml = b.joints[joint]
    lead_xml = b.joints[leader]
    limits = lead_xml[lead_xml.index("<limit") : lead_xml.index("/>", lead_xml.index("<limit")) + 2]
    lo, hi = (
        float(v) for v in (limits.split('lower="')[1].split('"')[0], limits.split('upper="')[1].split('"')[0])
    )
    span = sorted((mult * lo, mult * hi))
    own = xml[xml.index("<limit") : xml.index("/>", xml.index("<limit")) + 2]
    xml = xml.replace(own, f'<limit lower="{span[0]:.5f}" upper="{span[1]:.5f}" effort="2" velocity="4"/>')
    b.joints[joint] = xml.replace(
        "\n  </joint>", f'\n    <mimic joint="{leader}" multiplier="{mult:.1f}" offset="0"/>\n  </joint>'
    )
    b.leaders.add(leader)


def _rng(seed: int, salt: str) -> np.random.Generator:
    return np.random.default_rng([zlib.crc32(salt.encode()), int(seed)])


def _assemble(
    rng: np.random.Generator,
    name: str,
    layout: Layout,
    mount: str,
    odd: str | None,
    reverse: tuple[np.random.Generator, float] | None = None,
) -> tuple[_Builder, list[str], str, str, np.ndarray]:
    """Build a hand; returns (builder, tips, palm link, wrist link, palm normal in the design frame).
    ``reverse``: (generator, share) of the joints written with the opposite sign convention."""
    b = _Builder(name) if reverse is None else _Builder(name, reverse=reverse[0], reverse_share=reverse[1])
    n = 1 if odd == "single_finger" else int(rng.integers(2, 6))
    if layout == "jaw":
        palm, dims = _jaw_palm(rng)
        palm_link, wrist = _mount(b, rng, palm, mount)
        tips = _jaws(b, rng, palm_link, palm.geom.size[2], dims, fixed_second=odd == "one_jaw")
        return b, tips, palm_link, wrist, palm.normal
    palm = {"row": _row_palm, "circle": _circle_palm, "opposed": _opposed_palm}[layout](rng, n)
    palm_link, wrist = _mount(b, rng, palm, mount)
    parent = _extras(b, rng, palm_link, palm)
    tips = _fingers(b, rng, palm, parent, off_first=odd == "fingers_off_thumb")
    return b, tips, palm_link, wrist, palm.normal


def generate_hand(seed: int, layout: Layout | None = None, *, reverse_share: float = 0.0) -> ProceduralHand:
    """The procedural hand of ``seed`` (deterministic); ``layout`` forces a layout (default: drawn with
    :data:`LAYOUT_P`).

    ``reverse_share``: the chance that each movable joint is written with the opposite sign convention (axis
    negated, limits ``[lo, hi]`` as ``[-hi, -lo]``, mimic couplings rewritten to match): the same hand and
    the same motions, each such joint's value negated. The draws come from their own generator, so the hand
    of a seed is the same at every share; at 0 its URDF text is too."""
    rng = _rng(seed, "hand")
    drawn = LAYOUTS[int(rng.choice(len(LAYOUTS), p=LAYOUT_P))]
    lay = layout or drawn
    mount = MOUNTS[int(rng.choice(len(MOUNTS), p=(0.4, 0.2, 0.2, 0.2)))]
    reverse = (_rng(seed, "reverse"), reverse_share) if reverse_share > 0 else None
    b, tips, palm_link, wrist, normal = _assemble(rng, f"proc_{lay}_{seed}", lay, mount, None, reverse)
    truth = HandTruth(
        palm_link,
        tuple(tips),
        {k: v[0] for k, v in b.dofs.items()},
        {k: v[1] for k, v in b.dofs.items()},
        b.frames[wrist][:3, :3].T @ normal,
    )
    reversed_joints = frozenset(j for j, r in b.reversed.items() if r)
    return ProceduralHand(b.name, seed, lay, b.text(), truth, reversed_joints)


def generate_hands(n: int, seed: int = 0, *, reverse_share: float = 0.0) -> list[ProceduralHand]:
    """``n`` procedural hands: hand ``i`` is ``generate_hand(seed * 1_000_000 + i, reverse_share=...)``."""
    return [generate_hand(seed * 1_000_000 + i, reverse_share=reverse_share) for i in range(n)]


def generate_odd_hand(seed: int, kind: str | None = None) -> ProceduralHand:
    """An odd kinematic tree without ground truth (``kind`` from :data:`ODD_KINDS`, default drawn)."""
    rng = _rng(seed, "odd-hand")
    odd = kind or ODD_KINDS[int(rng.integers(len(ODD_KINDS)))]
    layouts: tuple[Layout, ...] = ("jaw",) if odd == "one_jaw" else ("row", "circle", "opposed")
    lay = layouts[int(rng.integers(len(layouts)))]
    mount = {"long_post": "long_post", "world_link": "world"}.get(odd, "root")
    b, *_ = _assemble(rng, f"odd_{odd}_{seed}", lay, mount, odd)
    return ProceduralHand(b.name, seed, lay, b.text(), None)


def truth_mismatches(hand: HandModel, truth: HandTruth) -> tuple[str, ...]:
    """Where the analysis of ``hand`` differs from ``truth``, in words (empty when it recovers it): the palm
    link, the fingertips, each DoF's role and closing sign, and whether the approach axis leaves the palm's
    grasping side."""
    out = []
    if hand.palm_link != truth.palm_link:
        out.append(f"palm {hand.palm_link!r}, truth {truth.palm_link!r}")
    if set(hand.fingertips) != set(truth.fingertips):
        out.append(f"fingertips {sorted(hand.fingertips)}, truth {sorted(truth.fingertips)}")
    if set(hand.dof_names) != set(truth.roles):
        out.append(f"DoF {sorted(hand.dof_names)}, truth {sorted(truth.roles)}")
    for d, name in enumerate(hand.dof_names):
        role, sign = truth.roles.get(name), truth.closing.get(name)
        if hand.roles[d] != role:
            out.append(f"{name}: role {hand.roles[d]}, truth {role}")
        elif int(hand.closing_direction[d]) != sign:
            out.append(f"{name}: closes {int(hand.closing_direction[d]):+d}, truth {sign:+d}")
    if float(hand.approach_axis @ truth.palm_normal) <= 0.0:
        out.append(f"approach axis {np.round(hand.approach_axis, 3).tolist()} points into the palm")
    return tuple(out)
