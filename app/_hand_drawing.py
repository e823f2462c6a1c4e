"""One hand in the viser scene: a root frame at the wrist, one frame per link posed by forward kinematics.

Scene tree (``prefix`` e.g. ``/hands/primary``)::

    prefix                      root frame = T_world_wrist
      prefix/l<i>               link i, pose from HandModel.kinematics().link_poses(q)
        prefix/l<i>/v<j>        visual geometry j (box / cylinder / sphere / mesh)
        prefix/l<i>/prim        the link's fitted primitive (what the model sees), hidden by default

Moving the hand only sets poses on existing nodes (one message per link), so an articulation update is
cheap. Nothing here computes anything but forward kinematics and colours.
"""

from __future__ import annotations

import re
import warnings
from collections.abc import Sequence

import numpy as np
import torch
import viser
import viser.transforms as vtf

from machagrasp.errors import MachaGraspError
from machagrasp.hand import Geometry, HandModel, Primitive, load_mesh_arrays

RGB = tuple[int, int, int]

DEFAULT_LINK_COLOR: RGB = (170, 176, 186)
PRIMITIVE_COLOR: RGB = (60, 200, 110)
NO_JOINT_COLOR: RGB = (150, 150, 150)

_PrimitiveHandle = viser.BoxHandle | viser.CylinderHandle | viser.IcosphereHandle | viser.MeshHandle


def pose_wxyz(T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(4, 4) -> (wxyz (4,), position (3,)) for viser."""
    return vtf.SO3.from_matrix(T[:3, :3]).wxyz, np.asarray(T[:3, 3], dtype=np.float64)


def kal_color(weight: float, max_weight: float) -> RGB:
    """A blue (low) -> yellow -> red (high) ramp for a KAL weight, scaled by the hand's largest weight."""
    x = float(np.clip(weight / max(max_weight, 1e-12), 0.0, 1.0))
    stops = np.array([[40, 70, 200], [60, 190, 220], [240, 220, 60], [220, 50, 40]], dtype=np.float64)
    pos = x * (len(stops) - 1)
    i = min(int(pos), len(stops) - 2)
    c = stops[i] + (pos - i) * (stops[i + 1] - stops[i])
    return int(c[0]), int(c[1]), int(c[2])


SUCCESS_STOPS = np.array([[215, 48, 39], [240, 200, 50], [40, 170, 70]], dtype=np.float64)
"""The P(hold) ramp: red at 0, yellow at 0.5, green at 1."""


def success_color(probability: float) -> RGB:
    """The colour of a predicted success ``probability`` (clipped to [0, 1]) on :data:`SUCCESS_STOPS`."""
    pos = float(np.clip(probability, 0.0, 1.0)) * (len(SUCCESS_STOPS) - 1)
    i = min(int(pos), len(SUCCESS_STOPS) - 2)
    c = SUCCESS_STOPS[i] + (pos - i) * (SUCCESS_STOPS[i + 1] - SUCCESS_STOPS[i])
    r, g, b = np.rint(c).astype(int)
    return int(r), int(g), int(b)


def link_dof_index(hand: HandModel) -> np.ndarray:
    """(n_links,) the DoF whose KAL weight colours each link: the nearest movable joint above the link
    (a mimic follower maps to its leader); -1 for links moved by no joint (the palm)."""
    parent = {j.child: j for j in hand.joints}
    dof_of = {n: i for i, n in enumerate(hand.dof_names)}
    out = np.full(len(hand.links), -1, dtype=np.int64)
    for i, link in enumerate(hand.links):
        node = link.name
        while node in parent:
            j = parent[node]
            if j.movable:
                name = j.mimic.joint if j.mimic is not None else j.name
                out[i] = dof_of.get(name, -1)
                break
            node = j.parent
    return out


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_]", "_", name)


def _geometry_color(g: Geometry, tint: RGB | None) -> RGB:
    if tint is not None:
        return tint
    if g.rgba is not None:
        c = np.clip(np.asarray(g.rgba[:3]) * 255.0, 0, 255)
        return int(c[0]), int(c[1]), int(c[2])
    return DEFAULT_LINK_COLOR


class HandDrawing:
    """Draws ``hand`` under ``prefix``; :meth:`set_pose` moves it.

    Args:
        scene: the server's scene (shared by all tabs).
        hand: the hand to draw.
        prefix: scene-tree name of the root frame.
        tint: one colour for every link (the compare hand), or ``None`` for the URDF's materials.
        opacity: ``None`` for opaque.
    """

    def __init__(
        self,
        scene: viser.SceneApi,
        hand: HandModel,
        prefix: str,
        *,
        tint: RGB | None = None,
        opacity: float | None = None,
        show_primitives: bool = False,
    ) -> None:
        self.hand = hand
        self.prefix = prefix
        self.tint = tint
        self._scene = scene
        self._kin = hand.kinematics(torch.float32)
        self.root = scene.add_frame(prefix, show_axes=False)
        self.link_frames: list[viser.FrameHandle] = []
        self.visuals: list[list[_PrimitiveHandle]] = []
        self.visual_colors: list[list[RGB]] = []
        self.primitives: list[_PrimitiveHandle | None] = []
        self.warnings: list[str] = []
        for i, link in enumerate(hand.links):
            name = f"{prefix}/l{i}_{_safe(link.name)}"
            self.link_frames.append(scene.add_frame(name, show_axes=False))
            geoms = link.visuals or link.collisions  # a link with collision geometry only still shows
            handles: list[_PrimitiveHandle] = []
            colors: list[RGB] = []
            for j, g in enumerate(geoms):
                color = _geometry_color(g, tint)
                h = self._add_geometry(f"{name}/v{j}", g, color, opacity)
                if h is not None:
                    handles.append(h)
                    colors.append(color)
            self.visuals.append(handles)
            self.visual_colors.append(colors)
            self.primitives.append(
                self._add_primitive(f"{name}/prim", link.primitive, visible=show_primitives)
            )
        self._drawn = [i for i in range(len(hand.links)) if self.visuals[i] or self.primitives[i] is not None]
        """Links with something drawn (geometry-less tip links are never moved)."""
        self._last_q: np.ndarray | None = None

    # ------------------------------------------------------------------------------------------------
    def _add_geometry(
        self, name: str, g: Geometry, color: RGB, opacity: float | None
    ) -> _PrimitiveHandle | None:
        wxyz, pos = pose_wxyz(g.T_link_geom)
        if g.kind == "box":
            return self._scene.add_box(
                name, color=color, dimensions=tuple(g.size), wxyz=wxyz, position=pos, opacity=opacity
            )
        if g.kind == "cylinder":
            return self._scene.add_cylinder(
                name,
                radius=float(g.size[0]),
                height=float(g.size[1]),
                color=color,
                wxyz=wxyz,
                position=pos,
                opacity=opacity,
            )
        if g.kind == "sphere":
            return self._scene.add_icosphere(
                name, radius=float(g.size[0]), color=color, wxyz=wxyz, position=pos, opacity=opacity
            )
        if g.vertices is not None and g.faces is not None:
            vertices, faces = g.vertices, g.faces
        elif g.mesh_path is not None:
            try:
                v, faces = load_mesh_arrays(g.mesh_path)
            except MachaGraspError as e:
                self.warnings.append(str(e))
                return None
            vertices = v * np.asarray(g.size)
        else:
            return None
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return self._scene.add_mesh_simple(
                name, vertices, faces, color=color, wxyz=wxyz, position=pos, opacity=opacity
            )

    def _add_primitive(self, name: str, prim: Primitive, *, visible: bool) -> _PrimitiveHandle | None:
        wxyz, pos = pose_wxyz(prim.T_link_prim)
        common = {
            "color": PRIMITIVE_COLOR,
            "opacity": 0.45,
            "wxyz": wxyz,
            "position": pos,
            "visible": visible,
        }
        if prim.code == 0:
            return self._scene.add_box(name, dimensions=tuple(float(s) for s in prim.size), **common)  # type: ignore[arg-type]
        if prim.code == 1:
            return self._scene.add_cylinder(
                name,
                radius=float(prim.size[1]),
                height=float(prim.size[0]),
                **common,  # type: ignore[arg-type]
            )
        if prim.code == 2:
            return self._scene.add_icosphere(name, radius=float(prim.size[0]), **common)  # type: ignore[arg-type]
        return None

    # ------------------------------------------------------------------------------------------------
    def link_poses(self, q: np.ndarray) -> np.ndarray:
        """(D,) -> (n_links, 4, 4) link poses in the wrist frame (forward kinematics)."""
        with torch.no_grad():
            return self._kin.link_poses(torch.as_tensor(np.asarray(q), dtype=torch.float32))[0].numpy()

    def set_pose(self, T_world_wrist: np.ndarray, q: np.ndarray) -> None:
        """Place the root at ``T_world_wrist`` (4, 4) and the links at ``q`` (D,) (links only if q changed)."""
        q = np.asarray(q, dtype=np.float64)
        if self._last_q is not None and self._last_q.shape == q.shape and np.array_equal(self._last_q, q):
            self.set_root(T_world_wrist)
            return
        self.set_link_poses(T_world_wrist, self.link_poses(q))
        self._last_q = q.copy()

    def set_root(self, T_world_wrist: np.ndarray) -> None:
        self.root.wxyz, self.root.position = pose_wxyz(T_world_wrist)

    def set_link_poses(self, T_world_wrist: np.ndarray, poses: np.ndarray) -> None:
        """Root at ``T_world_wrist``; links at ``poses`` (n_links, 4, 4) in the wrist frame."""
        self.set_root(T_world_wrist)
        self._last_q = None
        wxyz = vtf.SO3.from_matrix(poses[:, :3, :3]).wxyz
        for i in self._drawn:
            frame = self.link_frames[i]
            frame.wxyz = wxyz[i]
            frame.position = poses[i, :3, 3]

    def set_visible(self, visible: bool) -> None:
        self.root.visible = visible

    def show_primitives(self, visible: bool) -> None:
        for h in self.primitives:
            if h is not None:
                h.visible = visible

    def set_link_colors(self, colors: Sequence[RGB] | None) -> None:
        """One colour per link (``None``: back to the drawing's own colours)."""
        for i, handles in enumerate(self.visuals):
            for j, h in enumerate(handles):
                h.color = self.visual_colors[i][j] if colors is None else colors[i]

    def remove(self) -> None:
        self.root.remove()
