"""The 3D scene: the grid, the wrist gizmo, the object (and its ghost copy for the side-by-side layout), both
hands and the camera. It draws what :class:`~app._state.ViewState` says and computes nothing but placement."""

from __future__ import annotations

import numpy as np
import viser

from machagrasp.hand import HandModel
from machagrasp.objects import ObjectModel

from ._hand_drawing import HandDrawing, link_dof_index, pose_wxyz
from ._object_drawing import GHOST_COLOR, ObjectDrawing
from ._panels import LAYOUT_SIDE
from ._state import COMPARE, PRIMARY, ViewState

COMPARE_TINT = (255, 140, 30)
COMPARE_OPACITY = 0.55


class SceneView:
    """What the viewer draws on ``server``'s (shared) scene; call under ``state.lock``.

    Args:
        server: the viser server.
        state: the state drawn.
        n_points: surface samples drawn as the object's point cloud.
    """

    def __init__(self, server: viser.ViserServer, state: ViewState, n_points: int) -> None:
        self._server = server
        self._state = state
        self._n_points = n_points
        self.grid = server.scene.add_grid(
            "/grid", width=1.2, height=1.2, cell_size=0.02, section_size=0.1, plane="xy"
        )
        self.gizmo = server.scene.add_transform_controls("/wrist", scale=0.1, depth_test=False)
        self.object_drawing: ObjectDrawing | None = None
        self.ghost: ObjectDrawing | None = None
        """The compare hand's copy of the object (side-by-side layout only)."""
        self.link_dof = np.zeros(0, dtype=np.int64)
        """(n_links,) the DoF whose KAL weight colours each link (see :func:`link_dof_index`)."""

    # Object ------------------------------------------------------------------------------------------
    def install_object(self, obj: ObjectModel, *, show_mesh: bool, show_points: bool) -> None:
        """(Re)draw the object, the grid under it, the ghost copy for side-by-side, and frame the camera."""
        if self.object_drawing is not None:
            self.object_drawing.remove()
        self.object_drawing = ObjectDrawing(self._server.scene, obj, "/object", n_points=self._n_points)
        self.object_drawing.show_mesh(show_mesh)
        self.object_drawing.show_points(show_points)
        self.install_ghost(show_mesh=show_mesh)
        self.grid.position = (0.0, 0.0, float(obj.mesh.bounds[0][2]))
        self.frame_camera()

    def install_ghost(self, *, show_mesh: bool) -> None:
        """The object's copy under the compare hand, drawn only in the side-by-side layout."""
        if self.ghost is not None:
            self.ghost.remove()
            self.ghost = None
        if self._state.side_by_side:
            self.ghost = ObjectDrawing(
                self._server.scene,
                self._state.obj,
                "/object_compare",
                color=GHOST_COLOR,
                with_points=False,
                offset=self.side_offset(),
            )
            self.ghost.show_mesh(show_mesh)

    def show_mesh(self, visible: bool) -> None:
        for d in (self.object_drawing, self.ghost):
            if d is not None:
                d.show_mesh(visible)

    def show_points(self, visible: bool) -> None:
        if self.object_drawing is not None:
            self.object_drawing.show_points(visible)

    def rest_objects(self) -> None:
        """Both object drawings back at their resting pose (after a playback frame)."""
        for d in (self.object_drawing, self.ghost):
            if d is not None:
                d.rest()

    # Placement ---------------------------------------------------------------------------------------
    def side_offset(self) -> np.ndarray:
        """(3,) where the compare hand and its object copy sit in the side-by-side layout."""
        return np.array([0.0, 2.0 * float(np.max(self._state.obj.extent)) + 0.3, 0.0])

    def compare_T_world(self) -> np.ndarray:
        """(4, 4) the compare hand's wrist in the scene: the wrist pose, moved aside in side-by-side."""
        if self._state.layout != LAYOUT_SIDE:
            return self._state.T
        T = self._state.T.copy()
        T[:3, 3] += self.side_offset()
        return T

    def frame_camera(self) -> None:
        """Point every tab's camera (and new tabs') at the object, or between both copies in side-by-side."""
        r = float(np.max(self._state.obj.extent))
        d = max(0.22, 2.6 * r)
        position = np.array([0.9 * d, -1.1 * d, 0.8 * d])
        look_at = np.zeros(3)
        if self._state.side_by_side:
            look_at = self.side_offset() / 2
            position = position * 1.6 + look_at
        self._server.initial_camera.position = position
        self._server.initial_camera.look_at = look_at
        for client in self._server.get_clients().values():
            client.camera.position = position
            client.camera.look_at = look_at

    def set_gizmo(self, T: np.ndarray) -> None:
        """Move the wrist gizmo to ``T`` (4, 4) (a pose set by code rather than by dragging)."""
        self.gizmo.wxyz, self.gizmo.position = pose_wxyz(T)

    # Hands -------------------------------------------------------------------------------------------
    def install_hands(self, hand: HandModel, *, show_primitives: bool) -> list[str]:
        """(Re)draw both slots' hands for ``hand``; returns the drawing's warnings (e.g. missing meshes)."""
        warnings: list[str] = []
        for slot in self._state.slots.values():
            if slot.drawing is not None:
                slot.drawing.remove()
            compare = slot.name == COMPARE
            slot.drawing = HandDrawing(
                self._server.scene,
                hand,
                f"/hands/{slot.name}",
                tint=COMPARE_TINT if compare else None,
                opacity=COMPARE_OPACITY if compare else None,
                show_primitives=show_primitives,
            )
            warnings += slot.drawing.warnings
        self.link_dof = link_dof_index(hand)
        return warnings

    def show_primitives(self, visible: bool) -> None:
        for slot in self._state.slots.values():
            if slot.drawing is not None:
                slot.drawing.show_primitives(visible)

    def apply_compare_visibility(self) -> None:
        """The compare hand is drawn when it is switched on and has a model."""
        cmp = self._state.compare
        if cmp.drawing is not None:
            cmp.drawing.set_visible(self._state.compare_visible and cmp.predictor is not None)

    def draw_hands(self, slots: tuple[str, ...] = (PRIMARY, COMPARE)) -> None:
        """Pose the ``slots``' hands at the wrist with their current articulations, in one message batch."""
        with self._server.atomic():
            for name in slots:
                slot = self._state.slots[name]
                if slot.drawing is None:
                    continue
                T = self._state.T if name == PRIMARY else self.compare_T_world()
                slot.drawing.set_pose(T, slot.q)
