"""URDF text -> validated links and joints.

We parse the XML ourselves (ElementTree) instead of trusting a third-party parser, so that every kind of
bad input ends in a typed :class:`~machagrasp.errors.HandError` naming the file, the element and the fix.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable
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
from ..geometry import xyz_rpy_to_transform
from ..paths import local_file
from ._meshes import load_mesh_arrays
from ._primitives import fit_primitive
from ._types import Geometry, GeometryKind, Inertial, Joint, JointType, Link, Mimic, frozen_array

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
    return [local_file(p)] if p.is_absolute() else [base / p]


def _geometry(
    ctx: _Ctx, el: ET.Element, element: str, urdf_dir: Path | None, load_mesh: bool
) -> Geometry | None:
    """The geometry of a ``<collision>`` or ``<visual>`` element ``el``, or ``None`` when it has none."""
    g = el.find("geometry")
    if g is None or len(g) == 0:
        return None
    shape = g[0]
    xyz, rpy = _origin(ctx, el, element)
    T = frozen_array(xyz_rpy_to_transform(xyz, rpy))
    rgba = _rgba(ctx, el, element)
    sub = f"{element}/geometry/{shape.tag}"
    primitive = _PRIMITIVE_SHAPES.get(shape.tag)
    if primitive is not None:
        return Geometry(cast(GeometryKind, shape.tag), T, frozen_array(primitive(ctx, shape, sub)), rgba=rgba)
    if shape.tag == "mesh":
        return _mesh_geometry(ctx, shape, sub, T, rgba, urdf_dir, load_mesh)
    raise URDFParseError(
        f"unknown geometry <{shape.tag}>",
        source=ctx.source,
        element=sub,
        fix="use box, cylinder, sphere or mesh",
    )


def _rgba(ctx: _Ctx, el: ET.Element, element: str) -> np.ndarray | None:
    """(4,) the ``<material><color rgba=...>`` of ``el``, or ``None`` when it names no colour."""
    mat = el.find("material")
    color = mat.find("color") if mat is not None else None
    if color is None:
        return None
    return frozen_array(
        ctx.floats(
            color.get("rgba"),
            4,
            f"{element}/material/color",
            "rgba",
            default=(0.6, 0.6, 0.6, 1.0),
        )
    )


def _box_size(ctx: _Ctx, shape: ET.Element, sub: str) -> np.ndarray:
    """(3,) the full edge lengths of a ``<box>``, all positive."""
    size = ctx.floats(shape.get("size"), 3, sub, "size")
    if np.any(size <= 0):
        raise URDFParseError(
            f"box size must be positive, got {size.tolist()}",
            source=ctx.source,
            element=sub,
            fix="give three positive edge lengths in metres",
        )
    return size


def _cylinder_size(ctx: _Ctx, shape: ET.Element, sub: str) -> list[float]:
    """(2,) the positive ``(radius, length)`` of a ``<cylinder>``."""
    r = ctx.scalar(shape, "radius", sub)
    length = ctx.scalar(shape, "length", sub)
    if r <= 0 or length <= 0:
        raise URDFParseError(
            "cylinder radius and length must be positive",
            source=ctx.source,
            element=sub,
            fix="give a positive radius and length in metres",
        )
    return [r, length]


def _sphere_size(ctx: _Ctx, shape: ET.Element, sub: str) -> list[float]:
    """(1,) the positive radius of a ``<sphere>``."""
    r = ctx.scalar(shape, "radius", sub)
    if r <= 0:
        raise URDFParseError(
            "sphere radius must be positive",
            source=ctx.source,
            element=sub,
            fix="give a positive radius in metres",
        )
    return [r]


_PRIMITIVE_SHAPES: dict[str, Callable[[_Ctx, ET.Element, str], np.ndarray | list[float]]] = {
    "box": _box_size,
    "cylinder": _cylinder_size,
    "sphere": _sphere_size,
}
"""URDF primitive tag -> the parser of its size (the ``Geometry.size`` of that kind)."""


def _mesh_geometry(
    ctx: _Ctx,
    shape: ET.Element,
    sub: str,
    T: np.ndarray,
    rgba: np.ndarray | None,
    urdf_dir: Path | None,
    load_mesh: bool,
) -> Geometry:
    """A ``<mesh>`` geometry: its file found on disk and, with ``load_mesh``, its scaled vertices and faces."""
    filename = shape.get("filename")
    if not filename:
        raise URDFParseError(
            "mesh without a filename",
            source=ctx.source,
            element=sub,
            fix='add filename="meshes/part.stl" (relative to the URDF)',
        )
    scale = _mesh_scale(ctx, shape, sub)
    path = _find_mesh_file(ctx, filename, sub, urdf_dir)
    verts = faces = None
    if load_mesh:
        verts, faces = _load_scaled_mesh(ctx, path, scale, sub)
    return Geometry(
        "mesh", T, frozen_array(scale), mesh_path=path.resolve(), vertices=verts, faces=faces, rgba=rgba
    )


def _mesh_scale(ctx: _Ctx, shape: ET.Element, sub: str) -> np.ndarray:
    """(3,) the ``<mesh scale=...>`` (one number scales all axes; default 1), without a zero component."""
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
    return scale


def _find_mesh_file(ctx: _Ctx, filename: str, sub: str, urdf_dir: Path | None) -> Path:
    """The first existing file among the candidate paths of a mesh reference."""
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
    return path


def _load_scaled_mesh(ctx: _Ctx, path: Path, scale: np.ndarray, sub: str) -> tuple[np.ndarray, np.ndarray]:
    """(V, 3) scaled vertices and (F, 3) faces of a mesh file, refusing one too large to be in metres."""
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
    return frozen_array(verts), frozen_array(f, dtype=np.int64)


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
    """Parse and validate URDF text. ``urdf_dir`` resolves relative mesh paths.

    Collision meshes are always loaded (the primitive fit needs their vertices); visual meshes never are, so
    ``load_meshes`` changes nothing today.
    """
    ctx = _Ctx(source)
    root_el = _parse_xml(text, source)
    name = root_el.get("name") or (Path(source).stem if source != "<string>" else "hand")
    links = _parse_links(ctx, root_el, urdf_dir)
    joints = _parse_joints(ctx, root_el, {lk.name for lk in links})
    root = _check_tree(source, links, joints)
    _check_mimics(source, joints)
    return ParsedURDF(name, tuple(links), tuple(joints), root)


def _unique_name(source: str, el: ET.Element, i: int, kind: str, seen: set[str]) -> tuple[str, str]:
    """The name of the ``i``-th ``<link>`` or ``<joint>`` (``kind``), added to ``seen``, and the element's
    label for error messages. Refuses a missing or repeated name."""
    name = el.get("name")
    element = f"{kind}[{i}]" if not name else f"{kind} '{name}'"
    if not name:
        raise URDFParseError(f"{kind} without a name", source=source, element=element, fix='add name="..."')
    if name in seen:
        raise DuplicateNameError(
            f"two {kind}s are named {name!r}",
            source=source,
            element=element,
            fix=f"give every {kind} a unique name",
        )
    seen.add(name)
    return name, element


# -----------------------------------------------------------------------------------------------------
# Links
# -----------------------------------------------------------------------------------------------------
def _parse_links(ctx: _Ctx, root_el: ET.Element, urdf_dir: Path | None) -> list[Link]:
    """Every ``<link>``, in file order, with its geometry, inertial and fitted primitive."""
    links: list[Link] = []
    seen: set[str] = set()
    for i, el in enumerate(root_el.findall("link")):
        lname, element = _unique_name(ctx.source, el, i, "link", seen)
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
    return links


# -----------------------------------------------------------------------------------------------------
# Joints
# -----------------------------------------------------------------------------------------------------
def _parse_joints(ctx: _Ctx, root_el: ET.Element, link_names: set[str]) -> list[Joint]:
    """Every ``<joint>``, in file order, each checked on its own and for a link with two parents."""
    joints: list[Joint] = []
    seen: set[str] = set()
    child_of: dict[str, str] = {}
    for i, el in enumerate(root_el.findall("joint")):
        jname, element = _unique_name(ctx.source, el, i, "joint", seen)
        jtype = _joint_type(ctx, el, element)
        parent, child = _joint_links(ctx, el, element, link_names)
        if child in child_of:
            raise URDFStructureError(
                f"link {child!r} is the child of two joints ({child_of[child]!r} and {jname!r})",
                source=ctx.source,
                element=element,
                fix="a URDF is a tree: every link has at most one parent joint",
            )
        child_of[child] = jname
        joints.append(_joint(ctx, el, element, jname, jtype, parent, child))
    return joints


def _joint_type(ctx: _Ctx, el: ET.Element, element: str) -> JointType:
    """The joint's ``type``, one of :data:`SUPPORTED_JOINTS`."""
    jtype = el.get("type") or ""
    if jtype not in SUPPORTED_JOINTS:
        raise URDFParseError(
            f"joint type {jtype!r} is not supported",
            source=ctx.source,
            element=element,
            fix=f"use one of {', '.join(SUPPORTED_JOINTS)} (a hand has no floating joints)",
        )
    return cast(JointType, jtype)


def _joint_links(ctx: _Ctx, el: ET.Element, element: str, link_names: set[str]) -> tuple[str, str]:
    """The joint's ``(parent, child)`` links: both given, both defined, and different."""
    p_el, c_el = el.find("parent"), el.find("child")
    parent = p_el.get("link") if p_el is not None else None
    child = c_el.get("link") if c_el is not None else None
    if not parent or not child:
        raise URDFParseError(
            "joint needs <parent link=...> and <child link=...>",
            source=ctx.source,
            element=element,
            fix="add both elements",
        )
    for role, lk in (("parent", parent), ("child", child)):
        if lk not in link_names:
            raise URDFStructureError(
                f"{role} link {lk!r} is not defined",
                source=ctx.source,
                element=element,
                fix=f'add <link name="{lk}"/> or correct the name',
            )
    if parent == child:
        raise URDFStructureError(
            "joint connects a link to itself",
            source=ctx.source,
            element=element,
            fix="use two different links",
        )
    return parent, child


def _joint(
    ctx: _Ctx, el: ET.Element, element: str, name: str, jtype: JointType, parent: str, child: str
) -> Joint:
    """The :class:`Joint` of a ``<joint>`` element whose name, type and links are already checked."""
    xyz, rpy = _origin(ctx, el, element)
    if jtype == "fixed":
        axis = np.zeros(3)
        lower = upper = effort = velocity = 0.0
    else:
        axis = _joint_axis(ctx, el, element)
        lower, upper, effort, velocity = _joint_limits(ctx, el, element, jtype)
    dyn = el.find("dynamics")
    damping = ctx.scalar(dyn, "damping", f"{element}/dynamics", 0.0) if dyn is not None else 0.0
    friction = ctx.scalar(dyn, "friction", f"{element}/dynamics", 0.0) if dyn is not None else 0.0
    return Joint(
        name,
        jtype,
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
        _mimic(ctx, el, element) if jtype != "fixed" else None,
        frozen_array(xyz_rpy_to_transform(xyz, rpy)),
    )


def _joint_axis(ctx: _Ctx, el: ET.Element, element: str) -> np.ndarray:
    """(3,) the movable joint's unit ``<axis xyz=...>`` (default x), refusing the zero vector."""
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
            source=ctx.source,
            element=f"{element}/axis",
            fix='give a unit axis such as xyz="0 0 1"',
        )
    return axis / norm


def _joint_limits(
    ctx: _Ctx, el: ET.Element, element: str, jtype: JointType
) -> tuple[float, float, float, float]:
    """``(lower, upper, effort, velocity)`` of a movable joint. A continuous joint spans [-pi, pi] and needs
    no ``<limit>``; a revolute or prismatic one needs it, with ``lower <= upper``."""
    l_el = el.find("limit")
    if jtype == "continuous":
        lower, upper = -math.pi, math.pi
    else:
        if l_el is None:
            raise URDFParseError(
                f"{jtype} joint without <limit>",
                source=ctx.source,
                element=element,
                fix="add <limit lower=... upper=... effort=... velocity=...>",
            )
        lower = ctx.scalar(l_el, "lower", f"{element}/limit", 0.0)
        upper = ctx.scalar(l_el, "upper", f"{element}/limit", 0.0)
        if upper < lower:
            raise URDFParseError(
                f"limit lower={lower} is above upper={upper}",
                source=ctx.source,
                element=f"{element}/limit",
                fix="swap the limits",
            )
    effort = ctx.scalar(l_el, "effort", f"{element}/limit", 0.0) if l_el is not None else 0.0
    velocity = ctx.scalar(l_el, "velocity", f"{element}/limit", 0.0) if l_el is not None else 0.0
    return lower, upper, effort, velocity


def _mimic(ctx: _Ctx, el: ET.Element, element: str) -> Mimic | None:
    """The movable joint's ``<mimic>`` (its leader is checked later, once every joint is known)."""
    m_el = el.find("mimic")
    if m_el is None:
        return None
    leader = m_el.get("joint")
    if not leader:
        raise URDFParseError(
            "<mimic> without joint=",
            source=ctx.source,
            element=f"{element}/mimic",
            fix="name the leader joint",
        )
    return Mimic(
        leader,
        ctx.scalar(m_el, "multiplier", f"{element}/mimic", 1.0),
        ctx.scalar(m_el, "offset", f"{element}/mimic", 0.0),
    )


# -----------------------------------------------------------------------------------------------------
# The whole tree
# -----------------------------------------------------------------------------------------------------
def _check_tree(source: str, links: list[Link], joints: list[Joint]) -> str:
    """The root link, after checking that the links form one tree (at least one link, one root, every link
    reachable from it)."""
    if not links:
        raise URDFStructureError(
            "the URDF has no links",
            source=source,
            element="robot",
            fix="describe the hand's links and joints",
        )
    has_parent = {j.child for j in joints}
    roots = [lk.name for lk in links if lk.name not in has_parent]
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
    _check_connected(source, links, joints, roots[0])
    return roots[0]


def _check_connected(source: str, links: list[Link], joints: list[Joint], root: str) -> None:
    """Every link must be reachable from the root (a cycle detached from the root has no root of its own)."""
    children: dict[str, list[str]] = {}
    for j in joints:
        children.setdefault(j.parent, []).append(j.child)
    reached, stack = set(), [root]
    while stack:
        n = stack.pop()
        reached.add(n)
        stack.extend(c for c in children.get(n, []) if c not in reached)
    if len(reached) != len(links):
        lost = sorted({lk.name for lk in links} - reached)
        raise URDFStructureError(
            f"links not connected to the root {root!r}: {', '.join(lost[:6])}",
            source=source,
            element="robot",
            fix="remove the cycle or connect the links",
        )


def _check_mimics(source: str, joints: list[Joint]) -> None:
    """Every mimic follower must name an existing, independent movable joint as its leader."""
    by_name = {j.name: j for j in joints}
    for j in joints:
        if j.mimic is None:
            continue
        element = f"joint '{j.name}'/mimic"
        if j.mimic.joint not in by_name:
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
