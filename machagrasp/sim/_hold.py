"""The hold test: the metric every success rate in MachaGrasp uses, under three protocols.

``strict`` (the default; :mod:`machagrasp.sim._strict`) is the label of every data set; ``paper`` and
``dro`` (:mod:`machagrasp.sim._anchors`) reproduce the anchors' validators. Every result records its
protocol and that protocol's version.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import mujoco
import numpy as np

from ..errors import ArrayShapeError
from ..geometry import matrix_to_quat_wxyz, quat_wxyz_to_matrix
from ..hand import HandModel
from ..objects import ObjectModel
from ._anchors import run_dro, run_paper
from ._config import Protocol, ProtocolConfig, SimConfig
from ._result import DIRECTION_NAMES as DIRECTION_NAMES
from ._result import Frame, HoldResult, Placement
from ._scene import Scene, build_scene
from ._strict import run_strict

_RUNNERS: dict[str, Callable[..., HoldResult]] = {"strict": run_strict, "paper": run_paper, "dro": run_dro}


def object_volume(obj: ObjectModel) -> float:
    """m^3: the mesh's volume if it is closed, else its convex hull's."""
    mesh = obj.mesh
    return float(mesh.volume if mesh.is_volume else mesh.convex_hull.volume)


class HoldTester:
    """Hold tests of one (hand, object) pair; each protocol's scene is compiled once, on first use (reuse the
    tester: compiling a scene is the costly part).

    ``config`` holds every protocol's settings and the protocol :meth:`run` uses by default. ``scene``
    (optional) is an already compiled strict scene of ``config.strict``.
    """

    def __init__(
        self, hand: HandModel, obj: ObjectModel, config: SimConfig | None = None, scene: Scene | None = None
    ) -> None:
        self.config = config or SimConfig()
        self.hand, self.obj = hand, obj
        self._configs: dict[str, ProtocolConfig] = {}
        self._scenes: dict[str, Scene] = {}
        self.scene = scene or self.scene_for("strict")
        """The strict scene, which proposals and the closing oracle use too."""
        self._scenes.setdefault("strict", self.scene)

    def config_for(self, protocol: str) -> ProtocolConfig:
        """The settings ``protocol`` runs with on this pair (the hand's own gains and a density-based mass
        resolved)."""
        if protocol not in self._configs:
            cfg = self.config.of(protocol).for_hand(self.hand.name)
            if cfg.object_density is not None:
                cfg = cfg.for_object(object_volume(self.obj))
            self._configs[protocol] = cfg
        return self._configs[protocol]

    def scene_for(self, protocol: str) -> Scene:
        """The compiled scene of ``protocol`` (built on first use)."""
        if protocol not in self._scenes:
            self._scenes[protocol] = build_scene(self.hand, self.obj, self.config_for(protocol))
        return self._scenes[protocol]

    # ------------------------------------------------------------------------------------------------
    def run(
        self,
        T_object_wrist: np.ndarray,
        q: np.ndarray,
        *,
        protocol: Protocol | None = None,
        record: bool = False,
        limits: float = 1.0,
    ) -> HoldResult:
        """Hold-test the articulation ``q`` (D,) at the wrist pose ``T_object_wrist`` (4, 4).

        ``limits`` scales the motion limits (translation and rotation): below 1, a test stops as soon as the
        grasp moves more than that share of them, e.g. once it can no longer beat a better grasp's margin.
        """
        q = np.asarray(q, dtype=np.float64)
        if q.shape != (self.hand.dof,):
            raise ArrayShapeError(
                f"q has shape {q.shape}, the hand {self.hand.name!r} has {self.hand.dof} DoF",
                fix=f"pass one value per independent joint, in URDF order: {', '.join(self.hand.dof_names)}",
            )
        T = np.asarray(T_object_wrist, dtype=np.float64)
        if T.shape != (4, 4) or not np.all(np.isfinite(T)):
            raise ArrayShapeError(f"T_object_wrist must be a finite (4, 4) transform, got shape {T.shape}")
        proto = protocol or self.config.protocol
        scene, cfg = self.scene_for(proto), self.config_for(proto).with_limits(limits)
        placement = self._place(scene, T, q)
        frames: list[Frame] = []
        recorder = (lambda phase, t: frames.append(_frame(scene, phase, t))) if record else None
        result = _RUNNERS[proto](scene, T, q, placement, cfg, recorder)
        return replace(result, trajectory=tuple(frames)) if record else result

    def place(self, T_object_wrist: np.ndarray, q: np.ndarray) -> tuple[float, float, int]:
        """Kinematic placement in the strict scene: (hand-object penetration, self-penetration, contacts)."""
        p = self._place(self.scene, T_object_wrist, q)
        return p.penetration, p.self_penetration, self.scene.penetrations()[2]

    @staticmethod
    def _place(scene: Scene, T: np.ndarray, q: np.ndarray) -> Placement:
        return placement(scene, T, q)


def placement(scene: Scene, T_object_wrist: np.ndarray, q: np.ndarray) -> Placement:
    """The kinematic placement every protocol starts from (no simulation step): the hand at ``q`` (D,) and the
    wrist at ``T_object_wrist`` (4, 4) in ``scene``, with its hand-object and self-penetration (m). The strict
    test fails a grasp whose penetration exceeds its limits here, before any physics."""
    scene.reset()
    scene.set_wrist(T_object_wrist)
    scene.set_hand_q(q)
    scene.set_targets(q)
    mujoco.mj_forward(scene.model, scene.data)
    pen = scene.penetrations()[0]
    return Placement(pen, scene.self_collision_check())


def _frame(scene: Scene, phase: str, t: float) -> Frame:
    d = scene.data
    return Frame(
        phase,
        t,
        d.qpos[scene.object_qpos : scene.object_qpos + 3].copy(),
        d.qpos[scene.object_qpos + 3 : scene.object_qpos + 7].copy(),
        d.qpos[scene.root_qpos : scene.root_qpos + 3].copy(),
        d.qpos[scene.root_qpos + 3 : scene.root_qpos + 7].copy(),
        scene.hand_q(),
    )


def hold_test(
    hand: HandModel,
    obj: ObjectModel,
    T_object_wrist: np.ndarray,
    q: np.ndarray,
    config: SimConfig | None = None,
    *,
    protocol: Protocol | None = None,
    record: bool = False,
) -> HoldResult:
    """One hold test (builds the scene; use :class:`HoldTester` for many tests on one pair)."""
    return HoldTester(hand, obj, config).run(T_object_wrist, q, protocol=protocol, record=record)


def wrist_pose(position: np.ndarray, quat_wxyz: np.ndarray) -> np.ndarray:
    """(4, 4) ``T_object_wrist`` from a position (3,) and a wxyz quaternion (4,)."""
    T = np.eye(4)
    T[:3, :3] = quat_wxyz_to_matrix(np.asarray(quat_wxyz, dtype=np.float64))
    T[:3, 3] = position
    return T


def pose_to_wxyz(T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(position (3,), wxyz quaternion (4,)) of a (4, 4) transform."""
    return T[:3, 3].copy(), matrix_to_quat_wxyz(T[:3, :3])
