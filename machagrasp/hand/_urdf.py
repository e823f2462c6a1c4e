"""URDF text -> validated links and joints.

We parse the XML ourselves (ElementTree) instead of trusting a third-party parser, so that every kind of
bad input ends in a typed :class:`~machagrasp.errors.HandError` naming the file, the element and the fix.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import cast

import numpy as np

from ..errors import (
    DuplicateNameError,
    MeshUnitsError,
    MissingMeshError,
    MultipleRootsError,
    NonFiniteValueError,
    URDFParseError,
    URDFStructureError,
)
from ._meshes import load_mesh_arrays
from ._primitives import fit_primitive
from ._spatial import xyz_rpy_to_transform
from ._types import Geometry, Inertial, Joint, JointType, Link, Mimic, frozen_array

SUPPORTED_JOINTS = ("revolute", "continuous", "prismatic", "fixed")
MAX_MESH_EXTENT_M = 1.0  # a hand link mesh larger than this is almost surely in millimetres


@dataclass(frozen=True)
class ParsedURDF:
    name: str
    links: tuple[Link, ...]
    """In file order."""
    joints: tuple[Joint, ...]
    """In file order."""
    root: str
    """The link that no joint has as child."""


class _Ctx:
    """Where we are in the file, for error messages."""

    def __init__(self, source: str) -> None:
        self.source = source

    def floats(
        self, text: str | None, n: int, element: str, attr: str, default: tuple[float, ...] | None = None
    ) -> np.ndarray:
        if text is None:
            if default is None:
                raise URDFParseError(
                    f"missing attribute '{attr}'",
                    source=self.source,
                    element=element,
                    fix=f'add {attr}="{" ".join(["0"] * n)}"',
                )
            return np.array(default, dtype=np.float64)
        parts = text.split()
        if len(parts) != n:
            raise URDFParseError(
                f"attribute '{attr}' must hold {n} numbers, got {text!r}",
                source=self.source,
                element=element,
                fix=f"write {n} space-separated numbers",
            )
        try:
            values = np.array([float(p) for p in parts], dtype=np.float64)
        except ValueError:
            raise URDFParseError(
                f"attribute '{attr}' is not numeric: {text!r}",
                source=self.source,
                element=element,
                fix="write plain decimal numbers",
            ) from None
        if not np.all(np.isfinite(values)):
            raise NonFiniteValueError(
                f"attribute '{attr}' holds a NaN or infinite value: {text!r}",
                source=self.source,
                element=element,
                fix="replace it by a finite number",
            )
        return values

    def scalar(self, el: ET.Element, attr: str, element: str, default: float | None = None) -> float:
        text = el.get(attr)
        if text is None and default is not None:
            return default
        return float(self.floats(text, 1, element, attr)[0])


def _origin(ctx: _Ctx, el: ET.Element, element: str) -> tuple[np.ndarray, np.ndarray]:
    o = el.find("origin")
    if o is None:
        return np.zeros(3), np.zeros(3)
    xyz = ctx.floats(o.get("xyz"), 3, f"{element}/origin", "xyz", default=(0.0, 0.0, 0.0))
    rpy = ctx.floats(o.get("rpy"), 3, f"{element}/origin", "rpy", default=(0.0, 0.0, 0.0))
    return xyz, rpy


def resolve_mesh_path(filename: str, urdf_dir: Path | None) -> list[Path]:
    """Candidate paths for a URDF mesh reference (relative, ``file://`` or ``package://pkg/...``)."""
    if filename.startswith("file://"):
        filename = filename[len("file://") :]
    base = urdf_dir or Path.cwd()
    if filename.startswith("package://"):
        rest = filename[len("package://") :]
        pkg, _, rel = rest.partition("/")
        cands = []
        # A folder named like the package above the URDF (a ROS workspace layout) ...
        for anc in [base, *base.parents]:
            if anc.name == pkg:
                cands.append(anc / rel)
            cands.append(anc / pkg / rel)
        # ... or the path inside the package, relative to the URDF and its parents.
        cands += [anc / rel for anc in [base, *list(base.parents)[:3]]]
        return cands
    p = Path(filename)
    return [p] if p.is_absolute() else [base / p]


def _geometry(
    ctx: _Ctx, el: ET.Element, element: str, urdf_dir: Path | None, load_mesh: bool
) -> Geometry | None:
    g = el.find("geometry")
    if g is None or len(g) == 0:
        return None
    shape = g[0]
    xyz, rpy = _origin(ctx, el, element)
    T = frozen_array(xyz_rpy_to_transform(xyz, rpy))
    rgba = None
    mat = el.find("material")
    color = mat.find("color") if mat is not None else None
    if color is not None:
        rgba = frozen_array(
            ctx.floats(
                color.get("rgba"),
                4,
                f"{element}/material/color",
                "rgba",
                default=(0.6, 0.6, 0.6, 1.0),
            )
        )
    sub = f"{element}/geometry/{shape.tag}"
    if shape.tag == "box":
        size = ctx.floats(shape.get("size"), 3, sub, "size")
        if np.any(size <= 0):
            raise URDFParseError(
                f"box size must be positive, got {size.tolist()}",
                source=ctx.source,
                element=sub,
                fix="give three positive edge lengths in metres",
            )
        return Geometry("box", T, frozen_array(size), rgba=rgba)
    if shape.tag == "cylinder":
        r = ctx.scalar(shape, "radius", sub)
        length = ctx.scalar(shape, "length", sub)
        if r <= 0 or length <= 0:
            raise URDFParseError(
                "cylinder radius and length must be positive",
                source=ctx.source,
                element=sub,
                fix="give a positive radius and length in metres",
            )
        return Geometry("cylinder", T, frozen_array([r, length]), rgba=rgba)
    if shape.tag == "sphere":
        r = ctx.scalar(shape, "radius", sub)
        if r <= 0:
            raise URDFParseError(
                "sphere radius must be positive",
                source=ctx.source,
                element=sub,
                fix="give a positive radius in metres",
            )
        return Geometry("sphere", T, frozen_array([r]), rgba=rgba)
    if shape.tag == "mesh":
        filename = shape.get("filename")
        if not filename:
            raise URDFParseError(
                "mesh without a filename",
                source=ctx.source,
                element=sub,
                fix='add filename="meshes/part.stl" (relative to the URDF)',
            )
        scale_text = shape.get("scale")
        if scale_text is not None and len(scale_text.split()) == 1:
            scale_text = " ".join([scale_text] * 3)
        scale = ctx.floats(scale_text, 3, sub, "scale", default=(1.0, 1.0, 1.0))
        if np.any(scale == 0):
            raise URDFParseError(
                f"mesh scale has a zero component: {scale.tolist()}",
                source=ctx.source,
                element=sub,
                fix='use a non-zero scale, e.g. scale="0.001 0.001 0.001"',
            )
        cands = resolve_mesh_path(filename, urdf_dir)
        path = next((c for c in cands if c.is_file()), None)
        if path is None:
            raise MissingMeshError(
                f"mesh file {filename!r} not found (looked at {cands[0]})",
                source=ctx.source,
                element=sub,
                fix="put the mesh there or correct the filename (relative paths "
                "are resolved against the URDF's folder)",
            )
        verts = faces = None
        if load_mesh:
            v, f = load_mesh_arrays(path, ctx.source, sub)
            verts = v * scale
            extent = float(np.max(verts.max(axis=0) - verts.min(axis=0))) if len(verts) else 0.0
            if extent > MAX_MESH_EXTENT_M:
                raise MeshUnitsError(
                    f"mesh {path.name} is {extent:.1f} m across after scale {scale.tolist()}: "
                    "almost surely millimetres",
                    source=ctx.source,
                    element=sub,
                    fix='add scale="0.001 0.001 0.001" to the <mesh> element',
                )
            verts, faces = frozen_array(verts), frozen_array(f, dtype=np.int64)
        return Geometry(
            "mesh", T, frozen_array(scale), mesh_path=path.resolve(), vertices=verts, faces=faces, rgba=rgba
        )
    raise URDFParseError(
        f"unknown geometry <{shape.tag}>",
        source=ctx.source,
        element=sub,
        fix="use box, cylinder, sphere or mesh",
    )


def _inertial(ctx: _Ctx, el: ET.Element, element: str) -> Inertial | None:
    inn = el.find("inertial")
    if inn is None:
        return None
    xyz, rpy = _origin(ctx, inn, f"{element}/inertial")
    m_el = inn.find("mass")
    mass = ctx.scalar(m_el, "value", f"{element}/inertial/mass") if m_el is not None else 0.0
    if mass < 0:
        raise URDFParseError(
            f"negative mass {mass}",
            source=ctx.source,
            element=f"{element}/inertial/mass",
            fix="give a positive mass in kg",
        )
    i_el = inn.find("inertia")
    inertia = np.zeros((3, 3))
    if i_el is not None:
        sub = f"{element}/inertial/inertia"
        ixx, iyy, izz = (ctx.scalar(i_el, a, sub, 0.0) for a in ("ixx", "iyy", "izz"))
        ixy, ixz, iyz = (ctx.scalar(i_el, a, sub, 0.0) for a in ("ixy", "ixz", "iyz"))
        inertia = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    return Inertial(mass, frozen_array(xyz_rpy_to_transform(xyz, rpy)), frozen_array(inertia))


def _parse_xml(text: str | bytes, source: str) -> ET.Element:
    try:
        root = ET.fromstring(text)
    except ET.ParseError as e:
        raise URDFParseError(
            f"not well-formed XML ({e})",
            source=source,
            element="xml",
            fix="fix the XML syntax at the reported line and column",
        ) from None
    if root.tag != "robot":
        raise URDFParseError(
            f"root element is <{root.tag}>, not <robot>",
            source=source,
            element=root.tag,
            fix='a URDF must start with <robot name="...">',
        )
    return root


def parse_urdf(
    text: str | bytes, *, source: str = "<string>", urdf_dir: Path | None = None, load_meshes: bool = True
) -> ParsedURDF:
    """Parse and validate URDF text. ``urdf_dir`` resolves relative mesh paths."""
    ctx = _Ctx(source)
    root_el = _parse_xml(text, source)
    name = root_el.get("name") or (Path(source).stem if source != "<string>" else "hand")

    links: list[Link] = []
    seen: set[str] = set()
    for i, el in enumerate(root_el.findall("link")):
        lname = el.get("name")
        element = f"link[{i}]" if not lname else f"link '{lname}'"
        if not lname:
            raise URDFParseError("link without a name", source=source, element=element, fix='add name="..."')
        if lname in seen:
            raise DuplicateNameError(
                f"two links are named {lname!r}",
                source=source,
                element=element,
                fix="give every link a unique name",
            )
        seen.add(lname)
        collisions = tuple(
            g
            for k, c in enumerate(el.findall("collision"))
            if (g := _geometry(ctx, c, f"{element}/collision[{k}]", urdf_dir, True)) is not None
        )
        visuals = tuple(
            g
            for k, v in enumerate(el.findall("visual"))
            if (g := _geometry(ctx, v, f"{element}/visual[{k}]", urdf_dir, False)) is not None
        )
        links.append(Link(lname, collisions, visuals, _inertial(ctx, el, element), fit_primitive(collisions)))

    link_names = {lk.name for lk in links}
    joints: list[Joint] = []
    jseen: set[str] = set()
    child_of: dict[str, str] = {}
    for i, el in enumerate(root_el.findall("joint")):
        jname = el.get("name")
        element = f"joint[{i}]" if not jname else f"joint '{jname}'"
        if not jname:
            raise URDFParseError("joint without a name", source=source, element=element, fix='add name="..."')
        if jname in jseen:
            raise DuplicateNameError(
                f"two joints are named {jname!r}",
                source=source,
                element=element,
                fix="give every joint a unique name",
            )
        jseen.add(jname)
        jtype = el.get("type") or ""
        if jtype not in SUPPORTED_JOINTS:
            raise URDFParseError(
                f"joint type {jtype!r} is not supported",
                source=source,
                element=element,
                fix=f"use one of {', '.join(SUPPORTED_JOINTS)} (a hand has no floating joints)",
            )
        p_el, c_el = el.find("parent"), el.find("child")
        parent = p_el.get("link") if p_el is not None else None
        child = c_el.get("link") if c_el is not None else None
        if not parent or not child:
            raise URDFParseError(
                "joint needs <parent link=...> and <child link=...>",
                source=source,
                element=element,
                fix="add both elements",
            )
        for role, lk in (("parent", parent), ("child", child)):
            if lk not in link_names:
                raise URDFStructureError(
                    f"{role} link {lk!r} is not defined",
                    source=source,
                    element=element,
                    fix=f'add <link name="{lk}"/> or correct the name',
                )
        if parent == child:
            raise URDFStructureError(
                "joint connects a link to itself",
                source=source,
                element=element,
                fix="use two different links",
            )
        if child in child_of:
            raise URDFStructureError(
                f"link {child!r} is the child of two joints ({child_of[child]!r} and {jname!r})",
                source=source,
                element=element,
                fix="a URDF is a tree: every link has at most one parent joint",
            )
        child_of[child] = jname
        xyz, rpy = _origin(ctx, el, element)
        if jtype == "fixed":
            axis = np.zeros(3)
            lower = upper = 0.0
            effort = velocity = 0.0
        else:
            a_el = el.find("axis")
            axis = ctx.floats(
                a_el.get("xyz") if a_el is not None else None,
                3,
                f"{element}/axis",
                "xyz",
                default=(1.0, 0.0, 0.0),
            )
            norm = float(np.linalg.norm(axis))
            if norm < 1e-9:
                raise URDFParseError(
                    "joint axis is the zero vector",
                    source=source,
                    element=f"{element}/axis",
                    fix='give a unit axis such as xyz="0 0 1"',
                )
            axis = axis / norm
            l_el = el.find("limit")
            if jtype == "continuous":
                lower, upper = -math.pi, math.pi
            else:
                if l_el is None:
                    raise URDFParseError(
                        f"{jtype} joint without <limit>",
                        source=source,
                        element=element,
                        fix="add <limit lower=... upper=... effort=... velocity=...>",
                    )
                lower = ctx.scalar(l_el, "lower", f"{element}/limit", 0.0)
                upper = ctx.scalar(l_el, "upper", f"{element}/limit", 0.0)
                if upper < lower:
                    raise URDFParseError(
                        f"limit lower={lower} is above upper={upper}",
                        source=source,
                        element=f"{element}/limit",
                        fix="swap the limits",
                    )
            effort = ctx.scalar(l_el, "effort", f"{element}/limit", 0.0) if l_el is not None else 0.0
            velocity = ctx.scalar(l_el, "velocity", f"{element}/limit", 0.0) if l_el is not None else 0.0
        dyn = el.find("dynamics")
        damping = ctx.scalar(dyn, "damping", f"{element}/dynamics", 0.0) if dyn is not None else 0.0
        friction = ctx.scalar(dyn, "friction", f"{element}/dynamics", 0.0) if dyn is not None else 0.0
        mimic = None
        m_el = el.find("mimic")
        if m_el is not None and jtype != "fixed":
            leader = m_el.get("joint")
            if not leader:
                raise URDFParseError(
                    "<mimic> without joint=",
                    source=source,
                    element=f"{element}/mimic",
                    fix="name the leader joint",
                )
            mimic = Mimic(
                leader,
                ctx.scalar(m_el, "multiplier", f"{element}/mimic", 1.0),
                ctx.scalar(m_el, "offset", f"{element}/mimic", 0.0),
            )
        joints.append(
            Joint(
                jname,
                cast(JointType, jtype),
                parent,
                child,
                frozen_array(xyz),
                frozen_array(rpy),
                frozen_array(axis),
                float(lower),
                float(upper),
                effort,
                velocity,
                damping,
                friction,
                mimic,
                frozen_array(xyz_rpy_to_transform(xyz, rpy)),
            )
        )

    if not links:
        raise URDFStructureError(
            "the URDF has no links",
            source=source,
            element="robot",
            fix="describe the hand's links and joints",
        )
    roots = [lk.name for lk in links if lk.name not in child_of]
    if len(roots) > 1:
        raise MultipleRootsError(
            f"{len(roots)} links have no parent joint: {', '.join(roots[:6])}",
            source=source,
            element="robot",
            fix="connect them with joints so that exactly one root link remains",
        )
    if not roots:
        raise URDFStructureError(
            "the joints form a cycle (no root link)",
            source=source,
            element="robot",
            fix="a URDF is a tree: remove the joint that closes the loop",
        )
    # Every link must be reachable from the root (a cycle detached from the root has no root of its own).
    children: dict[str, list[str]] = {}
    for j in joints:
        children.setdefault(j.parent, []).append(j.child)
    reached, stack = set(), [roots[0]]
    while stack:
        n = stack.pop()
        reached.add(n)
        stack.extend(c for c in children.get(n, []) if c not in reached)
    if len(reached) != len(links):
        lost = sorted(link_names - reached)
        raise URDFStructureError(
            f"links not connected to the root {roots[0]!r}: {', '.join(lost[:6])}",
            source=source,
            element="robot",
            fix="remove the cycle or connect the links",
        )
    joint_names = {j.name for j in joints}
    by_name = {j.name: j for j in joints}
    for j in joints:
        if j.mimic is None:
            continue
        element = f"joint '{j.name}'/mimic"
        if j.mimic.joint not in joint_names:
            raise URDFStructureError(
                f"mimic leader {j.mimic.joint!r} does not exist",
                source=source,
                element=element,
                fix="name an existing movable joint",
            )
        lead = by_name[j.mimic.joint]
        if not lead.movable or lead.mimic is not None or lead.name == j.name:
            raise URDFStructureError(
                f"mimic leader {lead.name!r} must be an independent movable joint",
                source=source,
                element=element,
                fix="point the mimic at the joint that actually drives it",
            )
    return ParsedURDF(name, tuple(links), tuple(joints), roots[0])
