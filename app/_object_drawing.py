"""The object in the viser scene: its mesh and its sampled point cloud, in the object (= world) frame."""

from __future__ import annotations

import numpy as np
import viser

from machagrasp.objects import ObjectModel

from ._hand_drawing import RGB, pose_wxyz

OBJECT_COLOR: RGB = (235, 200, 120)
GHOST_COLOR: RGB = (200, 185, 150)
POINT_COLOR: RGB = (40, 90, 200)


class ObjectDrawing:
    """``obj`` under ``prefix``: ``prefix/mesh`` and ``prefix/points`` (``n_points`` surface samples).

    The root frame is the object pose (identity in the live view; the hold-test playback moves it).
    """

    def __init__(
        self,
        scene: viser.SceneApi,
        obj: ObjectModel,
        prefix: str,
        *,
        n_points: int = 2048,
        color: RGB = OBJECT_COLOR,
        opacity: float | None = None,
        with_points: bool = True,
        offset: np.ndarray | None = None,
    ) -> None:
        self.obj = obj
        self.offset = np.zeros(3) if offset is None else np.asarray(offset, dtype=np.float64)
        self.root = scene.add_frame(prefix, show_axes=False, position=self.offset)
        vertices = np.asarray(obj.mesh.vertices, dtype=np.float32)
        faces = np.asarray(obj.mesh.faces, dtype=np.uint32)
        self.mesh = scene.add_mesh_simple(f"{prefix}/mesh", vertices, faces, color=color, opacity=opacity)
        self.points: viser.PointCloudHandle | None = None
        if with_points:
            points, _ = obj.sample_surface(n_points, seed=0)
            self.points = scene.add_point_cloud(
                f"{prefix}/points",
                points=points,
                colors=POINT_COLOR,
                point_size=max(float(np.max(obj.extent)) / 150.0, 0.0008),
                point_shape="circle",
            )

    def set_pose(self, T_world_object: np.ndarray) -> None:
        """Place the object (playback); ``np.eye(4)`` is the resting pose."""
        wxyz, pos = pose_wxyz(T_world_object)
        self.root.wxyz = wxyz
        self.root.position = pos + self.offset

    def rest(self) -> None:
        self.set_pose(np.eye(4))

    def show_mesh(self, visible: bool) -> None:
        self.mesh.visible = visible

    def show_points(self, visible: bool) -> None:
        if self.points is not None:
            self.points.visible = visible

    def set_visible(self, visible: bool) -> None:
        self.root.visible = visible

    def remove(self) -> None:
        self.root.remove()
