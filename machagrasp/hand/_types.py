"""Immutable pieces of a parsed hand: geometry, links, joints.

All poses are (4, 4) float64 homogeneous transforms named by frames (``T_link_geom`` is the geometry's pose
in its link frame). Arrays are made read-only so that a :class:`~machagrasp.hand.HandModel` really is
immutable.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

GeometryKind = Literal["box", "cylinder", "sphere", "mesh"]
JointType = Literal["revolute", "continuous", "prismatic", "fixed"]

# Primitive codes of the paper's link encoding.
BOX, CYLINDER, SPHERE, DUMMY = 0, 1, 2, 3
PRIMITIVE_NAMES = {BOX: "box", CYLINDER: "cylinder", SPHERE: "sphere", DUMMY: "dummy"}


def frozen_array(a: np.ndarray | list | tuple, dtype: type = np.float64) -> np.ndarray:
    out: np.ndarray = np.array(a, dtype=dtype)
    out.setflags(write=False)
    return out


@dataclass(frozen=True, eq=False)
class Geometry:
    """One ``<collision>`` or ``<visual>`` element of a link."""

    kind: GeometryKind
    T_link_geom: np.ndarray
    """(4, 4) pose of the geometry in its link frame."""
    size: np.ndarray
    """box: (3,) full edge lengths; cylinder: (2,) = (radius, length) along the geometry's z; sphere: (1,)
    radius; mesh: (3,) the URDF ``scale``."""
    mesh_path: Path | None = None
    """Resolved absolute path of a mesh, ``None`` for primitives."""
    vertices: np.ndarray | None = None
    """(V, 3) mesh vertices in the geometry frame, scale applied (collision meshes only; ``None`` else)."""
    faces: np.ndarray | None = None
    """(F, 3) int mesh faces (collision meshes only)."""
    rgba: np.ndarray | None = None
    """(4,) colour from a visual's material, if any."""

    def sample_points(self) -> np.ndarray:
        """(P, 3) points on/inside the geometry, in the *link* frame, spanning its extent (for fitting)."""
        if self.kind == "box":
            hx, hy, hz = self.size / 2
            local = np.array(
                [[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
            )
        elif self.kind == "cylinder":
            r, length = self.size
            ang = np.linspace(0, 2 * np.pi, 24, endpoint=False)
            ring = np.stack([r * np.cos(ang), r * np.sin(ang), np.zeros_like(ang)], axis=1)
            local = np.concatenate(
                [ring + np.array([0, 0, -length / 2]), ring + np.array([0, 0, length / 2])]
            )
        elif self.kind == "sphere":
            (r,) = self.size
            golden = np.pi * (3.0 - np.sqrt(5.0))
            i = np.arange(64)
            z = 1 - 2 * (i + 0.5) / 64
            rad = np.sqrt(1 - z * z)
            local = r * np.stack([rad * np.cos(golden * i), rad * np.sin(golden * i), z], axis=1)
        else:
            assert self.vertices is not None
            local = self.vertices
        return local @ self.T_link_geom[:3, :3].T + self.T_link_geom[:3, 3]


@dataclass(frozen=True, eq=False)
class Primitive:
    """The single primitive that stands for a link in the paper's token (box / cylinder / sphere / dummy)."""

    code: int
    """0 box, 1 cylinder, 2 sphere, 3 dummy (no geometry)."""
    T_link_prim: np.ndarray
    """(4, 4) pose in the link frame (cylinder axis = the primitive's z)."""
    size: np.ndarray
    """(3,) box: (length, width, height) along x, y, z; cylinder: (length, radius, 0); sphere: (radius, 0, 0);
    dummy: zeros."""

    @property
    def volume(self) -> float:
        if self.code == BOX:
            return float(np.prod(self.size))
        if self.code == CYLINDER:
            return float(np.pi * self.size[1] ** 2 * self.size[0])
        if self.code == SPHERE:
            return float(4.0 / 3.0 * np.pi * self.size[0] ** 3)
        return 0.0

    @property
    def name(self) -> str:
        return PRIMITIVE_NAMES[self.code]


@dataclass(frozen=True, eq=False)
class Inertial:
    mass: float
    T_link_com: np.ndarray
    """(4, 4) pose of the inertial frame in the link frame."""
    inertia: np.ndarray
    """(3, 3) inertia tensor about the inertial frame."""


@dataclass(frozen=True, eq=False)
class Link:
    name: str
    collisions: tuple[Geometry, ...]
    visuals: tuple[Geometry, ...]
    inertial: Inertial | None
    primitive: Primitive
    """Best-fitting primitive of the collision geometry (dummy when there is none)."""

    @property
    def has_geometry(self) -> bool:
        return bool(self.collisions)


@dataclass(frozen=True)
class Mimic:
    joint: str
    """Name of the leader joint."""
    multiplier: float = 1.0
    offset: float = 0.0


@dataclass(frozen=True, eq=False)
class Joint:
    name: str
    type: JointType
    parent: str
    child: str
    origin_xyz: np.ndarray
    """(3,) translation of the joint frame in the parent link frame."""
    origin_rpy: np.ndarray
    """(3,) roll, pitch, yaw of the joint frame in the parent link frame."""
    axis: np.ndarray
    """(3,) unit axis in the joint frame; zeros for a fixed joint."""
    lower: float
    """Lower limit (rad or m); -pi for continuous, 0 for fixed."""
    upper: float
    effort: float = 0.0
    velocity: float = 0.0
    damping: float = 0.0
    friction: float = 0.0
    mimic: Mimic | None = None
    T_parent_joint: np.ndarray = field(default_factory=lambda: frozen_array(np.eye(4)))

    @property
    def movable(self) -> bool:
        return self.type != "fixed"

    @property
    def independent(self) -> bool:
        """A movable joint that is not a mimic follower: one entry of the hand's DoF vector q."""
        return self.movable and self.mimic is None
