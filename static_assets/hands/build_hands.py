"""Write the four bundled hand URDFs (``<hand>/<hand>.urdf``) from the numbers below.

Run ``python static_assets/hands/build_hands.py`` to regenerate them. The files are committed; this
script is the record of where every number came from (see ``README.md`` beside it).

Conventions shared by all four hands:

* The root link is ``palm``: a real link with box collision geometry, whose frame is the wrist
  (mounting) frame. There is no geometry-less ``world`` root, no wrist joint and no ``<mimic>``.
* Fingers point roughly along +z of the root frame. shadowhand and allegro (right hands) have their
  palm facing +x with the thumb on the +y side; barrett and robotiq3f (grippers) have their palm
  surface facing +z (the approach direction).
* Flexion joints close (curl towards the palm / the opposing fingers) as the joint value increases.
* Collision geometry: URDF primitives only (``box``, ``cylinder``, ``sphere``). The inertia of each link is
  that of its primitives as solid bodies of uniform density.
* Visual geometry: one small mesh per collision primitive, at the same origin, generated here
  (:func:`visual_mesh`): boxes with rounded edges, cylinders with rounded ends, finer spheres, written as
  ``<hand>/meshes/*.obj``. ``HandModel.urdf_hash`` ignores ``<visual>`` elements, so they never change a
  hand's identity, its tokens or its physics.
* Every fingertip has an empty ``*_tip`` link on a fixed joint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh

HERE = Path(__file__).resolve().parent
PI = math.pi

Vec3 = tuple[float, float, float]

MATERIALS: dict[str, tuple[float, float, float, float]] = {
    "palm_grey": (0.30, 0.30, 0.32, 1.0),
    "link_dark": (0.16, 0.16, 0.17, 1.0),
    "tip_light": (0.85, 0.85, 0.82, 1.0),
}


@dataclass(frozen=True)
class Prim:
    """One primitive in its link's frame.

    ``size``: box (x, y, z) edge lengths; cylinder (radius, length) with its axis along its local z;
    sphere (radius,).
    """

    kind: str
    size: tuple[float, ...]
    xyz: Vec3 = (0.0, 0.0, 0.0)
    rpy: Vec3 = (0.0, 0.0, 0.0)

    def volume(self) -> float:
        if self.kind == "box":
            return self.size[0] * self.size[1] * self.size[2]
        if self.kind == "cylinder":
            r, h = self.size
            return PI * r * r * h
        (r,) = self.size
        return 4.0 / 3.0 * PI * r**3

    def unit_inertia(self) -> np.ndarray:
        """(3, 3) inertia per kilogram about the primitive's centre, in its own frame."""
        if self.kind == "box":
            a, b, c = self.size
            return np.diag([b * b + c * c, a * a + c * c, a * a + b * b]) / 12.0
        if self.kind == "cylinder":
            r, h = self.size
            side = (3.0 * r * r + h * h) / 12.0
            return np.diag([side, side, r * r / 2.0])
        (r,) = self.size
        return np.eye(3) * 0.4 * r * r


@dataclass
class Link:
    name: str
    prims: list[Prim] = field(default_factory=list)
    mass: float = 0.0
    material: str = "link_dark"


@dataclass
class Joint:
    name: str
    parent: str
    child: str
    xyz: Vec3 = (0.0, 0.0, 0.0)
    rpy: Vec3 = (0.0, 0.0, 0.0)
    axis: Vec3 | None = None  # None: fixed joint
    lower: float = 0.0
    upper: float = 0.0
    effort: float = 1.0
    velocity: float = 1.0
    damping: float = 0.1


def rot_rpy(rpy: Vec3) -> np.ndarray:
    """URDF convention: R = Rz(yaw) @ Ry(pitch) @ Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def rpy_of(rot: np.ndarray) -> Vec3:
    """Inverse of :func:`rot_rpy` (away from pitch = ±90°)."""
    pitch = math.asin(-max(-1.0, min(1.0, rot[2, 0])))
    roll = math.atan2(rot[2, 1], rot[2, 2])
    yaw = math.atan2(rot[1, 0], rot[0, 0])
    return (roll, pitch, yaw)


def link_inertial(link: Link) -> tuple[np.ndarray, np.ndarray]:
    """(com (3,), inertia (3, 3) about the com) of the link's primitives, mass split by volume."""
    vols = np.array([p.volume() for p in link.prims])
    masses = link.mass * vols / vols.sum()
    centres = np.array([p.xyz for p in link.prims], dtype=float)
    com = (masses[:, None] * centres).sum(axis=0) / link.mass
    inertia = np.zeros((3, 3))
    for p, m, c in zip(link.prims, masses, centres):
        rot = rot_rpy(p.rpy)
        d = c - com
        inertia += m * (rot @ p.unit_inertia() @ rot.T) + m * (d @ d * np.eye(3) - np.outer(d, d))
    return com, inertia


def fmt(x: float) -> str:
    if abs(x) < 5e-13:
        return "0"
    return f"{x:.7g}"


def fvec(v: tuple[float, ...] | np.ndarray) -> str:
    return " ".join(fmt(float(x)) for x in v)


def geometry_xml(p: Prim) -> str:
    if p.kind == "box":
        return f'<box size="{fvec(p.size)}"/>'
    if p.kind == "cylinder":
        return f'<cylinder radius="{fmt(p.size[0])}" length="{fmt(p.size[1])}"/>'
    return f'<sphere radius="{fmt(p.size[0])}"/>'


def _rounded_hull(centres: np.ndarray, radius: float) -> trimesh.Trimesh:
    """The convex hull of spheres of ``radius`` at ``centres`` (N, 3): a Minkowski-rounded shape."""
    ball = trimesh.creation.icosphere(subdivisions=1, radius=radius)
    points = (centres[:, None, :] + ball.vertices[None, :, :]).reshape(-1, 3)
    return trimesh.convex.convex_hull(points)


def visual_mesh(p: Prim) -> trimesh.Trimesh:
    """The visual mesh of a collision primitive, in the primitive's frame: a box with edges rounded by up to
    4 mm, a cylinder whose ends are rounded (a capsule for a long phalanx), a sphere as a finer icosphere.
    Each stays inside its primitive, so the drawn hand never looks bigger than what collides."""
    if p.kind == "box":
        half = np.asarray(p.size) / 2
        r = min(0.004, 0.3 * float(np.min(p.size)))
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * (half - r)
        return _rounded_hull(corners, r)
    if p.kind == "cylinder":
        radius, length = p.size
        e = 0.8 * min(radius, length / 2)
        ang = np.linspace(0.0, 2 * PI, 16, endpoint=False)
        ring = np.stack([(radius - e) * np.cos(ang), (radius - e) * np.sin(ang), np.zeros_like(ang)], axis=1)
        ends = [ring + np.array([0.0, 0.0, z]) for z in (-(length / 2 - e), length / 2 - e)]
        return _rounded_hull(np.concatenate(ends), e)
    return trimesh.creation.icosphere(subdivisions=2, radius=p.size[0])


def visual_mesh_name(p: Prim) -> str:
    """A file name that says the shape and its size in tenths of a millimetre (equal primitives share it)."""
    dims = "x".join(str(round(x * 1e4)) for x in p.size)
    return f"meshes/{p.kind}_{dims}.obj"


def obj_text(mesh: trimesh.Trimesh) -> str:
    """A Wavefront OBJ with 10 µm vertex precision (deterministic, no header, no normals)."""
    lines = [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in np.asarray(mesh.vertices)]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in np.asarray(mesh.faces)]
    return "\n".join(lines) + "\n"


def link_xml(link: Link) -> str:
    if not link.prims:
        return f'  <link name="{link.name}"/>\n'
    com, inertia = link_inertial(link)
    out = [f'  <link name="{link.name}">']
    out.append("    <inertial>")
    out.append(f'      <origin xyz="{fvec(com)}" rpy="0 0 0"/>')
    out.append(f'      <mass value="{fmt(link.mass)}"/>')
    i = inertia
    out.append(
        f'      <inertia ixx="{i[0, 0]:.6e}" ixy="{i[0, 1]:.6e}" ixz="{i[0, 2]:.6e}" '
        f'iyy="{i[1, 1]:.6e}" iyz="{i[1, 2]:.6e}" izz="{i[2, 2]:.6e}"/>'
    )
    out.append("    </inertial>")
    for tag in ("visual", "collision"):
        for p in link.prims:
            out.append(f"    <{tag}>")
            out.append(f'      <origin xyz="{fvec(p.xyz)}" rpy="{fvec(p.rpy)}"/>')
            if tag == "visual":
                out.append(f'      <geometry><mesh filename="{visual_mesh_name(p)}"/></geometry>')
                rgba = fvec(MATERIALS[link.material])  # inline too: a parser need not resolve named materials
                out.append(f'      <material name="{link.material}"><color rgba="{rgba}"/></material>')
            else:
                out.append(f"      <geometry>{geometry_xml(p)}</geometry>")
            out.append(f"    </{tag}>")
    out.append("  </link>")
    return "\n".join(out) + "\n"


def joint_xml(j: Joint) -> str:
    kind = "fixed" if j.axis is None else "revolute"
    out = [f'  <joint name="{j.name}" type="{kind}">']
    out.append(f'    <parent link="{j.parent}"/>')
    out.append(f'    <child link="{j.child}"/>')
    out.append(f'    <origin xyz="{fvec(j.xyz)}" rpy="{fvec(j.rpy)}"/>')
    if j.axis is not None:
        axis = np.asarray(j.axis, dtype=float)
        axis = axis / np.linalg.norm(axis)
        out.append(f'    <axis xyz="{fvec(axis)}"/>')
        out.append(
            f'    <limit lower="{fmt(j.lower)}" upper="{fmt(j.upper)}" '
            f'effort="{fmt(j.effort)}" velocity="{fmt(j.velocity)}"/>'
        )
        out.append(f'    <dynamics damping="{fmt(j.damping)}" friction="0"/>')
    out.append("  </joint>")
    return "\n".join(out) + "\n"


@dataclass
class Hand:
    name: str
    comment: str
    links: list[Link] = field(default_factory=list)
    joints: list[Joint] = field(default_factory=list)

    def add(self, link: Link, joint: Joint | None = None) -> None:
        self.links.append(link)
        if joint is not None:
            self.joints.append(joint)

    def tip(self, parent: str, name: str, xyz: Vec3) -> None:
        self.add(Link(name), Joint(f"{name}_joint", parent, name, xyz=xyz))

    def visual_meshes(self) -> dict[str, str]:
        """Every visual mesh file of the hand: path relative to the URDF -> OBJ text."""
        return {visual_mesh_name(p): obj_text(visual_mesh(p)) for link in self.links for p in link.prims}

    def to_xml(self) -> str:
        parts = ['<?xml version="1.0"?>\n', f"<!-- {self.comment} -->\n", f'<robot name="{self.name}">\n']
        for mat, rgba in MATERIALS.items():
            parts.append(f'  <material name="{mat}"><color rgba="{fvec(rgba)}"/></material>\n')
        # Parent-before-child order: each link, then the joint that attaches its first child, keeps the
        # file readable; URDF itself does not care about the order.
        by_child = {j.child: j for j in self.joints}
        for link in self.links:
            if link.name in by_child:
                parts.append(joint_xml(by_child[link.name]))
            parts.append(link_xml(link))
        parts.append("</robot>\n")
        return "".join(parts)


def box_between(z0: float, z1: float, sx: float, sy: float, x: float = 0.0, y: float = 0.0) -> Prim:
    """A box spanning z0..z1 along its link's z, sx by sy across, centred at (x, y)."""
    return Prim("box", (sx, sy, z1 - z0), (x, y, 0.5 * (z0 + z1)))


def cyl_between(z0: float, z1: float, r: float) -> Prim:
    return Prim("cylinder", (r, z1 - z0), (0.0, 0.0, 0.5 * (z0 + z1)))


# --------------------------------------------------------------------------------------------------
# Shadow Dexterous Hand (E-series, right), 22 DoF as in DexGraspNet: no wrist joints.
# Kinematics: Shadow's published hand dimensions (knuckle positions on the palm, phalanx lengths
# 45 / 25 / 26 mm, thumb 38 / 32 / 27.5 mm) and joint ranges, as in sr_description and the
# DexGraspNet MJCF. Those models have fingers along +z and the palm facing -y; here the same hand is
# turned by +90° about z so that the palm faces +x and the thumb is on +y.
# --------------------------------------------------------------------------------------------------
def shadowhand() -> Hand:
    h = Hand(
        "shadowhand", "Shadow Dexterous Hand, right, 22 DoF, no wrist joints. Generated by build_hands.py"
    )
    h.add(
        Link(
            "palm",
            [
                # Main palm block (24 mm thick, 46 mm wide, up to 85 mm), and the block under the first
                # finger's knuckle, above the thumb base (the thenar region stays free for the thumb).
                Prim("box", (0.024, 0.046, 0.085), (0.0, 0.001, 0.0425)),
                Prim("box", (0.024, 0.018, 0.029), (0.0, 0.033, 0.0705)),
            ],
            mass=0.300,
            material="palm_grey",
        )
    )
    finger_effort, finger_vel = 2.0, 2.0

    def finger(prefix: str, parent: str, knuckle_xyz: Vec3, j4_axis: Vec3) -> None:
        p = prefix.lower()
        h.add(
            Link(f"{p}knuckle", [Prim("sphere", (0.009,))], mass=0.008),
            Joint(f"{prefix}J4", parent, f"{p}knuckle", xyz=knuckle_xyz, axis=j4_axis,
                  lower=-0.349066, upper=0.349066, effort=finger_effort, velocity=finger_vel),
        )  # fmt: skip
        h.add(
            Link(f"{p}proximal", [cyl_between(0.0, 0.045, 0.0095)], mass=0.030),
            Joint(f"{prefix}J3", f"{p}knuckle", f"{p}proximal", axis=(0, 1, 0),
                  lower=-0.261799, upper=1.570796, effort=finger_effort, velocity=finger_vel),
        )  # fmt: skip
        h.add(
            Link(f"{p}middle", [cyl_between(0.0, 0.025, 0.0085)], mass=0.017),
            Joint(f"{prefix}J2", f"{p}proximal", f"{p}middle", xyz=(0, 0, 0.045), axis=(0, 1, 0),
                  lower=0.0, upper=1.570796, effort=finger_effort, velocity=finger_vel),
        )  # fmt: skip
        h.add(
            Link(f"{p}distal", [cyl_between(0.0, 0.026, 0.008)], mass=0.012, material="tip_light"),
            Joint(f"{prefix}J1", f"{p}middle", f"{p}distal", xyz=(0, 0, 0.025), axis=(0, 1, 0),
                  lower=0.0, upper=1.570796, effort=finger_effort, velocity=finger_vel),
        )  # fmt: skip
        h.tip(f"{p}distal", f"{p}tip", (0, 0, 0.026))

    finger("FF", "palm", (0.0, 0.033, 0.095), (1, 0, 0))
    finger("MF", "palm", (0.0, 0.011, 0.099), (1, 0, 0))
    finger("RF", "palm", (0.0, -0.011, 0.095), (-1, 0, 0))
    # Little finger: the metacarpal joint LFJ5 (0..45°) cups the palm; its axis is tilted 55° from
    # the finger direction towards the palm's width, and the knuckle sits 65.79 mm above it.
    h.add(
        Link("lfmetacarpal", [box_between(-0.015, 0.056, 0.024, 0.022)], mass=0.030),
        Joint("LFJ5", "palm", "lfmetacarpal", xyz=(0.0, -0.033, 0.02071),
              axis=(0.0, math.sin(0.9599), math.cos(0.9599)),
              lower=0.0, upper=0.785398, effort=finger_effort, velocity=finger_vel),
    )  # fmt: skip
    finger("LF", "lfmetacarpal", (0.0, 0.0, 0.06579), (-1, 0, 0))

    # Thumb: base on the palm side of the thenar region, pointing 45° up and out (towards +y).
    # THJ5 rotates about the thumb's own axis, THJ4 swings it over the palm (opposition), THJ3 / THJ2
    # are the two-axis middle joint, THJ1 the distal flexion.
    h.add(
        Link("thbase", [Prim("sphere", (0.011,))], mass=0.010),
        Joint("THJ5", "palm", "thbase", xyz=(0.00858, 0.034, 0.029), rpy=(-PI / 4, 0.0, 0.0),
              axis=(0, 0, -1), lower=-1.047198, upper=1.047198, effort=5.0, velocity=4.0),
    )  # fmt: skip
    h.add(
        Link("thproximal", [cyl_between(0.0, 0.038, 0.011)], mass=0.040),
        Joint("THJ4", "thbase", "thproximal", axis=(0, 1, 0),
              lower=0.0, upper=1.221730, effort=3.0, velocity=4.0),
    )  # fmt: skip
    h.add(
        Link("thhub", [Prim("sphere", (0.010,))], mass=0.005),
        Joint("THJ3", "thproximal", "thhub", xyz=(0, 0, 0.038), axis=(0, 1, 0),
              lower=-0.209440, upper=0.209440, effort=2.0, velocity=4.0),
    )  # fmt: skip
    h.add(
        Link("thmiddle", [cyl_between(0.0, 0.032, 0.0095)], mass=0.020),
        Joint("THJ2", "thhub", "thmiddle", axis=(1, 0, 0),
              lower=-0.698132, upper=0.698132, effort=2.0, velocity=2.0),
    )  # fmt: skip
    h.add(
        Link("thdistal", [cyl_between(0.0, 0.0275, 0.009)], mass=0.016, material="tip_light"),
        Joint("THJ1", "thmiddle", "thdistal", xyz=(0, 0, 0.032), axis=(1, 0, 0),
              lower=-0.261799, upper=1.570796, effort=1.0, velocity=4.0),
    )  # fmt: skip
    h.tip("thdistal", "thtip", (0, 0, 0.0275))
    return h


# --------------------------------------------------------------------------------------------------
# Allegro Hand v4, right, 16 DoF (Wonik Robotics / SimLab). Dimensions, joint ranges and masses
# from SimLab's published v4 description: finger links 16.4 / 54 / 38.4 mm + a 26.7 mm distal with
# a 12 mm-radius fingertip, fingers 43.5 mm apart, index and ring splayed 5°; thumb links
# 17.7 / 51.4 mm + distal 42.3 mm with the fingertip. Palm 41.4 x 112 x 95 mm. The hand's own frame
# sits at the knuckles; here it is moved down by 95 mm to the wrist at the bottom of the palm.
# Palm faces +x, thumb on +y.
# --------------------------------------------------------------------------------------------------
def allegro() -> Hand:
    h = Hand("allegro", "Allegro Hand v4, right, 16 DoF. Generated by build_hands.py")
    h.add(
        Link(
            "palm",
            [
                # Upper palm (full width under the knuckles) and lower palm (beside the thumb base).
                Prim("box", (0.0414, 0.112, 0.0448), (-0.009, 0.0, 0.0722)),
                Prim("box", (0.0414, 0.0538, 0.0498), (-0.009, -0.0253, 0.0249)),
            ],
            mass=0.540,
            material="palm_grey",
        )
    )
    eff, vel = 0.7, 3.14
    w, t = 0.0275, 0.0196  # finger width (y) and thickness (x)
    splay = math.radians(5.0)

    def finger(i0: int, xyz: Vec3, roll: float) -> None:
        names = [f"link_{i0 + k}" for k in range(4)]
        h.add(
            Link(names[0], [box_between(0.0, 0.0164, t, w)], mass=0.0119),
            Joint(f"joint_{i0}", "palm", names[0], xyz=xyz, rpy=(roll, 0, 0), axis=(0, 0, 1),
                  lower=-0.47, upper=0.47, effort=eff, velocity=vel),
        )  # fmt: skip
        h.add(
            Link(names[1], [box_between(0.0, 0.054, t, w)], mass=0.065),
            Joint(f"joint_{i0 + 1}", names[0], names[1], xyz=(0, 0, 0.0164), axis=(0, 1, 0),
                  lower=-0.196, upper=1.61, effort=eff, velocity=vel),
        )  # fmt: skip
        h.add(
            Link(names[2], [box_between(0.0, 0.0384, t, w)], mass=0.0355),
            Joint(f"joint_{i0 + 2}", names[1], names[2], xyz=(0, 0, 0.054), axis=(0, 1, 0),
                  lower=-0.174, upper=1.709, effort=eff, velocity=vel),
        )  # fmt: skip
        h.add(
            Link(names[3], [box_between(0.0, 0.0267, t, 0.0269), Prim("sphere", (0.012,), (0, 0, 0.0267))],
                 mass=0.0264, material="tip_light"),
            Joint(f"joint_{i0 + 3}", names[2], names[3], xyz=(0, 0, 0.0384), axis=(0, 1, 0),
                  lower=-0.227, upper=1.618, effort=eff, velocity=vel),
        )  # fmt: skip
        h.tip(names[3], f"{names[3]}_tip", (0, 0, 0.0387))

    finger(0, (0.0, 0.0435, 0.093458), -splay)  # index
    finger(4, (0.0, 0.0, 0.0957), 0.0)  # middle
    finger(8, (0.0, -0.0435, 0.093458), splay)  # ring

    # Thumb base frame: z along the thumb (out to +y, 5° down), y along the palm normal (+x).
    s, c = math.sin(splay), math.cos(splay)
    z_l = np.array([0.0, c, -s])
    y_l = np.array([1.0, 0.0, 0.0])
    x_l = np.cross(y_l, z_l)
    thumb_rpy = rpy_of(np.column_stack([x_l, y_l, z_l]))
    h.add(
        # Joint 12 turns the thumb about the palm's long axis, from beside the palm to in front of it.
        Link("link_12", [Prim("box", (0.0358, 0.034, 0.0455), (-0.0179, 0.009, 0.0145))], mass=0.0176),
        Joint("joint_12", "palm", "link_12", xyz=(-0.0182, 0.019333, 0.049013), rpy=thumb_rpy,
              axis=(-1, 0, 0), lower=0.263, upper=1.396, effort=eff, velocity=vel),
    )  # fmt: skip
    h.add(
        Link("link_13", [box_between(0.0, 0.0177, t, w)], mass=0.0119),
        Joint("joint_13", "link_12", "link_13", xyz=(-0.027, 0.005, 0.0399), axis=(0, 0, 1),
              lower=-0.105, upper=1.163, effort=eff, velocity=vel),
    )  # fmt: skip
    h.add(
        Link("link_14", [box_between(0.0, 0.0514, t, w)], mass=0.038),
        Joint("joint_14", "link_13", "link_14", xyz=(0, 0, 0.0177), axis=(0, 1, 0),
              lower=-0.189, upper=1.644, effort=eff, velocity=vel),
    )  # fmt: skip
    h.add(
        Link("link_15", [box_between(0.0, 0.0423, t, 0.0269), Prim("sphere", (0.012,), (0, 0, 0.0423))],
             mass=0.0556, material="tip_light"),
        Joint("joint_15", "link_14", "link_15", xyz=(0, 0, 0.0514), axis=(0, 1, 0),
              lower=-0.162, upper=1.719, effort=eff, velocity=vel),
    )  # fmt: skip
    h.tip("link_15", "link_15_tip", (0, 0, 0.0543))
    return h


# --------------------------------------------------------------------------------------------------
# Barrett BH8-282, 8 independent DoF (the real hand couples them: one spread motor, and each flexion
# motor drives its distal joint through a 1:3 clutch; here all eight are free, no mimic).
# Barrett's published kinematics: finger bases 25 mm from the palm centre (fingers 1 and 2) on the
# spread axes, proximal joints 50 mm out from the spread axis and 59.1 mm above the mounting face,
# proximal link 70 mm, distal 56 mm with a fixed 42° inward bend at zero; ranges spread 0..180°,
# proximal 0..140° (0 = finger lying flat, pointing outward), distal 0..48°. Palm 89 x 89 x 60 mm.
# Palm surface faces +z; finger 3 (fixed to the palm) is on +y, fingers 1 and 2 on -y.
# --------------------------------------------------------------------------------------------------
def barrett() -> Hand:
    h = Hand("barrett", "Barrett BH8-282, 8 independent DoF (no mimic). Generated by build_hands.py")
    h.add(
        Link(
            "palm",
            [
                Prim("box", (0.089, 0.089, 0.060), (0.0, 0.0, 0.030)),
                # Finger 3's fixed knuckle housing at the palm edge.
                Prim("box", (0.024, 0.026, 0.043), (0.0, 0.0482, 0.0467)),
            ],
            mass=0.530,
            material="palm_grey",
        )
    )
    flex_eff, flex_vel = 2.5, 2.5
    bend = math.radians(42.0)

    def flexing(n: int, parent: str, xyz: Vec3, rpy: Vec3) -> None:
        h.add(
            Link(f"finger_{n}_proximal", [box_between(-0.004, 0.074, 0.022, 0.025)], mass=0.070),
            Joint(f"j{n}2", parent, f"finger_{n}_proximal", xyz=xyz, rpy=rpy, axis=(-1, 0, 0),
                  lower=0.0, upper=2.44, effort=flex_eff, velocity=flex_vel),
        )  # fmt: skip
        h.add(
            Link(f"finger_{n}_distal", [box_between(-0.004, 0.056, 0.020, 0.018)], mass=0.040,
                 material="tip_light"),
            Joint(f"j{n}3", f"finger_{n}_proximal", f"finger_{n}_distal", xyz=(0, 0.003, 0.070),
                  rpy=(-bend, 0, 0), axis=(-1, 0, 0), lower=0.0, upper=0.84, effort=flex_eff,
                  velocity=flex_vel),
        )  # fmt: skip
        h.tip(f"finger_{n}_distal", f"finger_{n}_tip", (0, 0, 0.056))

    for n, x, axis_z in ((1, -0.025, -1.0), (2, 0.025, 1.0)):
        # Spread link: its frame has the palm's orientation; the finger points out along -y.
        h.add(
            Link(f"finger_{n}_knuckle", [Prim("box", (0.0246, 0.074, 0.037), (0.0, -0.025, 0.0285))],
                 mass=0.060),
            Joint(f"j{n}1", "palm", f"finger_{n}_knuckle", xyz=(x, 0.0, 0.0252), axis=(0, 0, axis_z),
                  lower=0.0, upper=PI, effort=1.0, velocity=3.0),
        )  # fmt: skip
        # Proximal frame: z outward (-y), y up (+z): rpy (90°, 0, 0).
        flexing(n, f"finger_{n}_knuckle", (0.0, -0.050, 0.0339), (PI / 2, 0.0, 0.0))
    # Finger 3: outward is +y; rpy (90°, 0, 180°) again gives z outward and y up.
    flexing(3, "palm", (0.0, 0.050, 0.0591), (PI / 2, 0.0, PI))
    return h


# --------------------------------------------------------------------------------------------------
# Robotiq 3-Finger Adaptive Robot Gripper, 11 DoF. Robotiq's published finger geometry: proximal
# phalanx 57.15 mm, medial 38.1 mm, distal 40 mm to the pad's end, fingers 31 mm wide; finger A on
# +x, fingers B and C on -x at y = ±36.5 mm; the proximal joints 44.5 mm from the centre line, 82.6 mm
# above the mounting face, and (at joint_1 = 0) leaning 35° outward; palm 134 x 130 x 92 mm.
# B and C turn about axes normal to the palm (the scissor axis), 22.3 mm inboard of their proximal
# joints. Ranges: scissor -16°..+10° (+ turns B and C towards each other, the pinch direction),
# joint_1 0..70° (from the 35° outward lean to 35° inward), joint_2 and joint_3 ±1 rad about a straight
# middle phalanx and a distal pre-bent 25° inwards, as in UM ARM Lab's Robotiq 3-finger description;
# the mid-range pose is then a half-open hand. The real gripper is underactuated (4 motors); here every
# joint is free.
# --------------------------------------------------------------------------------------------------
def robotiq3f() -> Hand:
    h = Hand("robotiq3f", "Robotiq 3-Finger Adaptive Gripper, 11 DoF (no mimic). Generated by build_hands.py")
    h.add(
        Link(
            "palm",
            [
                # Housing up to the finger slots, then the raised pad between the fingers (surface at
                # 92.1 mm), narrow enough for the proximal phalanges to swing past it.
                Prim("box", (0.1344, 0.1302, 0.070), (0.0042, 0.0, 0.035)),
                Prim("box", (0.036, 0.1302, 0.0221), (0.0, 0.0, 0.08105)),
            ],
            mass=1.32,
            material="palm_grey",
        )
    )
    eff, vel = 5.0, 1.5
    lean = math.radians(35.0)
    pre_bend = math.radians(25.0)
    width = 0.031

    def phalanges(f: str, parent: str, xyz: Vec3, rpy: Vec3) -> None:
        # Finger frames: z along the phalanx, -x towards the inside (the pad), axis -y closes.
        h.add(
            Link(f"finger_{f}_proximal", [box_between(0.0, 0.062, 0.026, width, x=0.002)], mass=0.120),
            Joint(f"finger_{f}_joint_1", parent, f"finger_{f}_proximal", xyz=xyz, rpy=rpy, axis=(0, -1, 0),
                  lower=0.0, upper=1.2217, effort=eff, velocity=vel),
        )  # fmt: skip
        h.add(
            Link(f"finger_{f}_middle", [box_between(-0.006, 0.043, 0.026, width, x=0.002)], mass=0.080),
            Joint(f"finger_{f}_joint_2", f"finger_{f}_proximal", f"finger_{f}_middle", xyz=(0, 0, 0.05715),
                  axis=(0, -1, 0), lower=-1.0, upper=1.0, effort=eff, velocity=vel),
        )  # fmt: skip
        h.add(
            Link(f"finger_{f}_distal", [box_between(-0.006, 0.040, 0.022, width, x=0.003)], mass=0.060,
                 material="tip_light"),
            Joint(f"finger_{f}_joint_3", f"finger_{f}_middle", f"finger_{f}_distal", xyz=(0, 0, 0.0381),
                  rpy=(0, -pre_bend, 0), axis=(0, -1, 0), lower=-1.0, upper=1.0, effort=eff, velocity=vel),
        )  # fmt: skip
        h.tip(f"finger_{f}_distal", f"finger_{f}_tip", (0, 0, 0.040))

    # Finger A (+x): frame x outward, leaning 35° outward about y.
    phalanges("A", "palm", (0.0445, 0.0, 0.0826), (0.0, lean, 0.0))
    # Fingers B (+y) and C (-y) on -x: the base frames are turned 180° about z so that their x points
    # outward (-x); the scissor joint turns them about the palm normal, + towards each other (pinch).
    for f, y, axis_z in (("B", 0.03651, -1.0), ("C", -0.03651, 1.0)):
        h.add(
            Link(f"finger_{f}_base", [Prim("box", (0.036, 0.031, 0.026), (0.008, 0.0, 0.008))], mass=0.100),
            Joint(f"palm_finger_{f}_joint", "palm", f"finger_{f}_base", xyz=(-0.0223, y, 0.0611),
                  rpy=(0, 0, PI), axis=(0, 0, axis_z), lower=-0.2793, upper=0.1745, effort=eff,
                  velocity=1.0),
        )  # fmt: skip
        phalanges(f, f"finger_{f}_base", (0.02225, 0.0, 0.0215), (0.0, lean, 0.0))
    return h


def main() -> None:
    for hand in (shadowhand(), allegro(), barrett(), robotiq3f()):
        out = HERE / hand.name / f"{hand.name}.urdf"
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(hand.to_xml())
        meshes = hand.visual_meshes()
        mesh_dir = out.parent / "meshes"
        mesh_dir.mkdir(exist_ok=True)
        for stale in sorted(mesh_dir.glob("*.obj")):
            if f"meshes/{stale.name}" not in meshes:
                stale.unlink()
        for rel, text in meshes.items():
            (out.parent / rel).write_text(text)
        print(f"wrote {out.relative_to(HERE)}: {sum(j.axis is not None for j in hand.joints)} DoF")


if __name__ == "__main__":
    main()
