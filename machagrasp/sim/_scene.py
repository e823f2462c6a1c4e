"""(HandModel, ObjectModel) -> a MuJoCo scene, built programmatically through MjSpec.

We build the model from our own parsed hand rather than through MuJoCo's URDF importer, which fuses
static bodies, drops visuals, needs mesh paths rewritten and sometimes ``balanceinertia``. The layout:

* ``wrist_mocap``: a mocap body at the wrist pose, welded (explicit ``data``) to
* the hand's wrist link, a free body, and below it one body per link, joints at the body origins (the URDF's
  joint frame is the child link frame); collision primitives and meshes (MuJoCo collides a mesh's convex
  hull); position actuators on the independent DoF; mimic followers as joint equalities;
* ``object``: a free body whose geoms are the object's convex parts, mass ``Physics.object_mass``.

The world frame is the object frame, so a wrist pose ``T_object_wrist`` is the hand root's world pose.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from ..errors import SimulationError
from ..geometry import matrix_to_quat_wxyz
from ..hand import Geometry, HandModel, Joint, Link
from ..objects import ObjectModel
from ._config import Physics, StrictConfig

if TYPE_CHECKING:
    import trimesh


def _balanced_inertia(mass: float, inertia: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Diagonal inertia (3,) and its frame quaternion (4,), made physical (positive, triangle inequality)."""
    I_link = R @ inertia @ R.T
    evals, evecs = np.linalg.eigh((I_link + I_link.T) / 2)
    evals = np.maximum(evals, max(1e-9, 1e-6 * mass * 1e-4))
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        evals[i] = min(evals[i], evals[j] + evals[k])
    if np.linalg.det(evecs) < 0:
        evecs[:, 0] *= -1
    return evals, matrix_to_quat_wxyz(evecs)


def _box_inertia(mass: float, size: np.ndarray) -> np.ndarray:
    x, y, z = np.maximum(size, 1e-3)
    return mass / 12.0 * np.diag([y * y + z * z, x * x + z * z, x * x + y * y])


@dataclass(eq=False)
class Scene:
    """A compiled MuJoCo model of one hand and one object, with the indices the protocols need."""

    hand: HandModel
    obj: ObjectModel
    config: Physics
    """The settings the scene was compiled with."""
    model: mujoco.MjModel
    data: mujoco.MjData
    dof_qpos: np.ndarray
    """(D,) qpos address of each independent DoF."""
    movable_qpos: np.ndarray
    """(n_movable,) qpos address of every movable joint (mimic followers too), rows of ``hand.mimic_A``."""
    dof_qvel: np.ndarray
    """(D,) dof address of each independent DoF."""
    root_qpos: int
    """Address of the hand root's free joint (7 numbers: xyz, wxyz)."""
    object_qpos: int
    object_dof: int
    object_body: int
    palm_body: int
    mocap_id: int
    object_hold_eq: int
    """Equality id of the (normally inactive) weld that holds the object still."""
    hand_geom: np.ndarray
    """(ngeom,) bool: collision geoms of the hand."""
    object_geom: np.ndarray
    """(ngeom,) bool: collision geoms of the object."""
    geom_body: np.ndarray
    """(ngeom,) int body of each geom."""

    # ------------------------------------------------------------------------------------------------
    def reset(self) -> None:
        mujoco.mj_resetData(self.model, self.data)  # also deactivates the object hold

    def hold_object(self, on: bool) -> None:
        self.data.eq_active[self.object_hold_eq] = on

    def set_wrist(self, T_object_wrist: np.ndarray) -> None:
        """Put the mocap target and the hand root at the wrist pose (world = object frame)."""
        pos = T_object_wrist[:3, 3]
        quat = matrix_to_quat_wxyz(T_object_wrist[:3, :3])
        self.data.mocap_pos[self.mocap_id] = pos
        self.data.mocap_quat[self.mocap_id] = quat
        self.data.qpos[self.root_qpos : self.root_qpos + 3] = pos
        self.data.qpos[self.root_qpos + 3 : self.root_qpos + 7] = quat

    def set_hand_q(self, q: np.ndarray) -> None:
        """Place every movable joint kinematically at ``q`` (D,) (mimic followers derived)."""
        self.data.qpos[self.movable_qpos] = self.hand.movable_q(q)

    def hand_q(self) -> np.ndarray:
        """(D,) the independent joints' current values."""
        return self.data.qpos[self.dof_qpos].copy()

    def set_targets(self, q: np.ndarray) -> None:
        self.data.ctrl[:] = np.clip(q, self.hand.lower, self.hand.upper)

    def contacts(self) -> tuple[np.ndarray, np.ndarray]:
        """Current contacts: (n, 2) geom ids and (n,) signed distances (negative = penetration)."""
        n = self.data.ncon
        if n == 0:
            return np.zeros((0, 2), dtype=np.int64), np.zeros(0)
        return self.data.contact.geom[:n].copy(), self.data.contact.dist[:n].copy()

    def self_collision_check(self) -> float:
        """Max hand self-penetration (m) at the current (kinematic) configuration, whatever the dynamics'
        collision mask; structural overlaps are excluded."""
        m, d = self.model, self.data
        saved = m.geom_conaffinity.copy()
        m.geom_conaffinity[self.hand_geom] |= HAND_TYPE
        try:
            mujoco.mj_collision(m, d)
            _, pen_self, _ = self.penetrations()
        finally:
            m.geom_conaffinity[:] = saved
            mujoco.mj_collision(m, d)
        return pen_self

    def penetrations(self) -> tuple[float, float, int]:
        """(max hand-object penetration (m), max hand self-penetration (m), hand-object contact count)."""
        geoms, dist = self.contacts()
        if len(dist) == 0:
            return 0.0, 0.0, 0
        h = self.hand_geom[geoms]
        o = self.object_geom[geoms]
        ho = (h[:, 0] & o[:, 1]) | (h[:, 1] & o[:, 0])
        hh = h[:, 0] & h[:, 1]
        pen_obj = float(np.max(-dist[ho], initial=0.0))
        pen_self = float(np.max(-dist[hh], initial=0.0))
        return max(pen_obj, 0.0), max(pen_self, 0.0), int(np.count_nonzero(ho))

    def wrist_in_object(self) -> np.ndarray:
        """(4, 4) the hand root's current pose in the object's current frame (the grasp as simulated)."""

        def pose(body: int) -> np.ndarray:
            T = np.eye(4)
            T[:3, :3] = self.data.xmat[body].reshape(3, 3)
            T[:3, 3] = self.data.xpos[body]
            return T

        root = self.model.jnt_bodyid[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, "hand_root")]
        To = pose(self.object_body)
        Tr = pose(int(root))
        out = np.eye(4)
        out[:3, :3] = To[:3, :3].T @ Tr[:3, :3]
        out[:3, 3] = To[:3, :3].T @ (Tr[:3, 3] - To[:3, 3])
        return out

    def object_pose_in_palm(self) -> tuple[np.ndarray, np.ndarray]:
        """The object's position (3,) and rotation (3, 3) in the palm body's frame."""
        Rp = self.data.xmat[self.palm_body].reshape(3, 3)
        pp = self.data.xpos[self.palm_body]
        Ro = self.data.xmat[self.object_body].reshape(3, 3)
        po = self.data.xpos[self.object_body]
        return Rp.T @ (po - pp), Rp.T @ Ro


# Collision bits: hand geoms collide with the object only (contype 1 / conaffinity 2 against the object's
# 2 / 1). Self-collision is checked kinematically at placement, where Scene.self_contacts() widens the mask.
HAND_TYPE, HAND_AFFINITY, OBJECT_TYPE, OBJECT_AFFINITY = 1, 2, 2, 1


def _add_geom(body: mujoco.MjsBody, spec: mujoco.MjSpec, g: Geometry, name: str, cfg: Physics) -> None:
    T = g.T_link_geom
    kw = dict(
        pos=T[:3, 3],
        quat=matrix_to_quat_wxyz(T[:3, :3]),
        condim=cfg.condim,
        friction=list(cfg.friction),
        solimp=cfg.solimp5,
        solref=list(cfg.solref),
        contype=HAND_TYPE,
        conaffinity=HAND_AFFINITY | (HAND_TYPE if cfg.self_collision else 0),
    )
    if g.kind == "box":
        body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX, size=g.size / 2, **kw)
    elif g.kind == "cylinder":
        body.add_geom(
            name=name, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[g.size[0], g.size[1] / 2, 0], **kw
        )
    elif g.kind == "sphere":
        body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[g.size[0], 0, 0], **kw)
    else:
        assert g.vertices is not None and g.faces is not None
        mesh = spec.add_mesh(
            name=f"{name}_mesh",
            uservert=g.vertices.astype(np.float32).ravel(),
            userface=g.faces.astype(np.int32).ravel(),
        )
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_CONVEX
        mesh.maxhullvert = cfg.max_hull_vertices
        body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"{name}_mesh", **kw)


def has_prismatic(hand: HandModel) -> bool:
    """Whether ``hand`` has a prismatic joint (which the strict versions drive differently)."""
    return any(j.type == "prismatic" for j in hand.joints)


def build_scene(hand: HandModel, obj: ObjectModel, config: Physics | None = None) -> Scene:
    """Compile the MuJoCo model of ``hand`` around ``obj`` (:func:`scene_and_spec` without the spec)."""
    return scene_and_spec(hand, obj, config)[0]


def scene_and_spec(
    hand: HandModel, obj: ObjectModel, config: Physics | None = None
) -> tuple[Scene, mujoco.MjSpec]:
    """The compiled :class:`Scene` of ``hand`` around ``obj`` and the MjSpec it was compiled from (for an
    MJCF export).

    The steps, in the order that fixes MuJoCo's ids: the options, the wrist mocap body and the hand's bodies,
    the equalities, the actuators, the object; then the compile, the indices of :class:`Scene`, and the
    exclusion of the hand's structural self-contacts (which compiles once more).
    """
    cfg = config or StrictConfig()
    spec = _new_spec(hand, obj, cfg)
    spec.worldbody.add_body(name="wrist_mocap", mocap=True)
    _add_hand_bodies(spec, hand, cfg)
    _add_equalities(spec, hand, cfg)
    _add_actuators(spec, hand, cfg)
    _add_object(spec, obj, cfg)
    model = _compile(spec, hand, obj)
    scene = _make_scene(hand, obj, cfg, model)
    _exclude_structural_contacts(scene, spec)
    return scene, spec


def _new_spec(hand: HandModel, obj: ObjectModel, cfg: Physics) -> mujoco.MjSpec:
    """An empty spec with the compiler settings and physics options of the scene (gravity only where a
    protocol asks for it: the hold tests apply their pulls as forces)."""
    spec = mujoco.MjSpec()
    spec.compiler.degree = False
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.modelname = f"{hand.name}__{obj.name}"
    opt = spec.option
    opt.timestep = cfg.timestep
    opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    opt.impratio = cfg.impratio
    opt.noslip_iterations = cfg.noslip_iterations
    opt.gravity = list(cfg.gravity)
    return spec


def _add_hand_bodies(spec: mujoco.MjSpec, hand: HandModel, cfg: Physics) -> None:
    """The wrist link as a free body (joint ``hand_root``) and, depth first, one body per link below it with
    its joint."""
    links = {lk.name: lk for lk in hand.links}
    bodies: dict[str, mujoco.MjsBody] = {}
    bodies[hand.wrist_link] = _add_link_body(spec, spec.worldbody, links[hand.wrist_link], np.eye(4), cfg)
    bodies[hand.wrist_link].add_freejoint(name="hand_root")
    children: dict[str, list[Joint]] = {}
    for j in hand.joints:
        children.setdefault(j.parent, []).append(j)
    stack = [hand.wrist_link]
    while stack:
        parent = stack.pop()
        for j in children.get(parent, []):
            body = _add_link_body(spec, bodies[parent], links[j.child], j.T_parent_joint, cfg)
            bodies[j.child] = body
            if j.movable:
                _add_joint(body, j, cfg)
            stack.append(j.child)


def _add_link_body(
    spec: mujoco.MjSpec, parent: mujoco.MjsBody, lk: Link, T: np.ndarray, cfg: Physics
) -> mujoco.MjsBody:
    """The body ``h_<link>`` at pose ``T`` (4, 4) in ``parent``, with its inertia and collision geoms."""
    body = parent.add_body(name=f"h_{lk.name}", pos=T[:3, 3], quat=matrix_to_quat_wxyz(T[:3, :3]))
    mass, ipos, iquat, diag = _link_inertia(lk)
    body.explicitinertial = True
    body.mass = mass
    body.ipos = ipos
    body.iquat = iquat
    body.inertia = diag
    for k, g in enumerate(lk.collisions):
        _add_geom(body, spec, g, f"h_{lk.name}_c{k}", cfg)
    return body


def _link_inertia(lk: Link) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
    """``(mass, ipos (3,), iquat (4,), diagonal inertia (3,))`` of a link: its URDF inertial (at least 1 g),
    or, without one, a 20 g box the size of the link's primitive."""
    if lk.inertial is not None and lk.inertial.mass > 0:
        mass = max(lk.inertial.mass, 1e-3)
        diag, iquat = _balanced_inertia(mass, lk.inertial.inertia, lk.inertial.T_link_com[:3, :3])
        ipos = lk.inertial.T_link_com[:3, 3]
    else:
        mass = 0.02
        diag, iquat = _balanced_inertia(
            mass, _box_inertia(mass, lk.primitive.size), lk.primitive.T_link_prim[:3, :3]
        )
        ipos = lk.primitive.T_link_prim[:3, 3]
    return mass, ipos, iquat, diag


def _add_joint(body: mujoco.MjsBody, j: Joint, cfg: Physics) -> None:
    """The hinge or slide joint of the movable URDF joint ``j`` at ``body``'s origin (limited unless
    continuous)."""
    jt = mujoco.mjtJoint.mjJNT_SLIDE if j.type == "prismatic" else mujoco.mjtJoint.mjJNT_HINGE
    drive = cfg.drive(j.type == "prismatic")
    joint = body.add_joint(
        name=j.name,
        type=jt,
        axis=j.axis,
        damping=[drive.damping, 0, 0],
        armature=drive.armature,
    )
    if j.type != "continuous":
        joint.range = [j.lower, j.upper]
        joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE


def _add_equalities(spec: mujoco.MjSpec, hand: HandModel, cfg: Physics) -> None:
    """The weld of the hand to the wrist mocap, one joint equality per mimic follower, and the (inactive)
    weld ``object_hold`` that holds the object in place while the closing oracle closes the hand."""
    spec.add_equality(
        type=mujoco.mjtEq.mjEQ_WELD,
        objtype=mujoco.mjtObj.mjOBJ_BODY,
        name1="wrist_mocap",
        name2=f"h_{hand.wrist_link}",
        data=[0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0],
        solref=list(cfg.solref),
        solimp=cfg.solimp5,
    )
    for j in hand.joints:
        if j.mimic is not None:
            spec.add_equality(
                type=mujoco.mjtEq.mjEQ_JOINT,
                objtype=mujoco.mjtObj.mjOBJ_JOINT,
                name1=j.name,
                name2=j.mimic.joint,
                data=[j.mimic.offset, j.mimic.multiplier, *[0.0] * 10],
            )
    hold = spec.add_equality(
        type=mujoco.mjtEq.mjEQ_WELD,
        objtype=mujoco.mjtObj.mjOBJ_BODY,
        name1="object",
        name2="world",
        data=[0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0],
        solref=list(cfg.solref),
        solimp=cfg.solimp5,
    )
    hold.name = "object_hold"
    hold.active = False


def _add_actuators(spec: mujoco.MjSpec, hand: HandModel, cfg: Physics) -> None:
    """One force-limited position actuator ``act_<dof>`` per independent DoF, its control range the limits;
    its force ``kp (target - q) - kv q'`` is clamped as a whole, as an Isaac Gym PD drive's is. The gains and
    the limit are the joint's :meth:`~machagrasp.sim.Physics.drive` (a prismatic joint's through the lever
    arm), or its URDF ``effort`` where the settings take it."""
    for d, name in enumerate(hand.dof_names):
        drive = cfg.drive(hand.joint(name).type == "prismatic")
        act = spec.add_actuator(name=f"act_{name}", target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_position(kp=drive.kp, kv=drive.kv)
        act.ctrlrange = [hand.lower[d], hand.upper[d]]
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        limit = drive.force_limit
        if cfg.urdf_effort and hand.joint(name).effort > 0:
            limit = hand.joint(name).effort
        act.forcerange = [-limit, limit]
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE


def _add_object(spec: mujoco.MjSpec, obj: ObjectModel, cfg: Physics) -> None:
    """The free body ``object`` (joint ``object_root``): one mesh geom per convex part, mass
    ``cfg.object_mass``."""
    ob = spec.worldbody.add_body(name="object")
    ob.add_freejoint(name="object_root")
    parts = obj.convex_parts()
    com, diag, iquat = _object_inertia(parts, cfg.object_mass)
    ob.explicitinertial = True
    ob.mass = cfg.object_mass
    ob.ipos = com
    ob.iquat = iquat
    ob.inertia = diag
    for k, p in enumerate(parts):
        mesh = spec.add_mesh(
            name=f"obj_part{k}",
            uservert=np.asarray(p.vertices, np.float32).ravel(),
            userface=np.asarray(p.faces, np.int32).ravel(),
        )
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_CONVEX
        mesh.maxhullvert = cfg.max_hull_vertices
        ob.add_geom(
            name=f"obj_g{k}",
            type=mujoco.mjtGeom.mjGEOM_MESH,
            meshname=f"obj_part{k}",
            condim=cfg.condim,
            friction=list(cfg.friction),
            solimp=cfg.solimp5,
            solref=list(cfg.solref),
            contype=OBJECT_TYPE,
            conaffinity=OBJECT_AFFINITY,
        )


def _object_inertia(
    parts: Sequence[trimesh.Trimesh], mass: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(centre of mass (3,), diagonal inertia (3,), its frame quaternion (4,))`` of convex parts sharing
    ``mass`` by volume (a part that is no volume counts as a box of its extents)."""
    vols = np.array([max(abs(float(p.volume)), 1e-9) for p in parts])
    masses = mass * vols / vols.sum()
    com = (
        sum(m * np.asarray(p.center_mass if p.is_volume else p.centroid) for m, p in zip(masses, parts))
        / mass
    )
    inertia = np.zeros((3, 3))
    for m, p in zip(masses, parts):
        c = np.asarray(p.center_mass if p.is_volume else p.centroid)
        if p.is_volume and p.volume > 1e-12:
            I_p = np.asarray(p.moment_inertia) * (m / p.mass if p.mass > 0 else 0.0)
        else:
            I_p = _box_inertia(m, np.asarray(p.extents))
        d = c - com
        inertia += I_p + m * (d @ d * np.eye(3) - np.outer(d, d))
    diag, iquat = _balanced_inertia(mass, inertia, np.eye(3))
    return com, diag, iquat


def _compile(spec: mujoco.MjSpec, hand: HandModel, obj: ObjectModel) -> mujoco.MjModel:
    """The compiled model; MuJoCo's refusal becomes a :class:`SimulationError`."""
    try:
        return spec.compile()
    except Exception as e:
        raise SimulationError(
            f"MuJoCo could not compile the scene ({e})",
            source=hand.source,
            element=obj.object_id,
            fix="check the hand's geometry and inertials",
        ) from None


def _make_scene(hand: HandModel, obj: ObjectModel, cfg: Physics, model: mujoco.MjModel) -> Scene:
    """The :class:`Scene` of a compiled model: fresh data and the addresses of its joints, bodies and geoms."""

    def jid(name: str) -> int:
        return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)

    def bid(name: str) -> int:
        return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)

    geom_body = model.geom_bodyid.copy()
    object_body = bid("object")
    hand_bodies = {bid(f"h_{lk.name}") for lk in hand.links}
    return Scene(
        hand=hand,
        obj=obj,
        config=cfg,
        model=model,
        data=mujoco.MjData(model),
        dof_qpos=np.array([model.jnt_qposadr[jid(n)] for n in hand.dof_names]),
        movable_qpos=np.array([model.jnt_qposadr[jid(n)] for n in hand.movable_names]),
        dof_qvel=np.array([model.jnt_dofadr[jid(n)] for n in hand.dof_names]),
        root_qpos=int(model.jnt_qposadr[jid("hand_root")]),
        object_qpos=int(model.jnt_qposadr[jid("object_root")]),
        object_dof=int(model.jnt_dofadr[jid("object_root")]),
        object_body=object_body,
        palm_body=bid(f"h_{hand.palm_link}"),
        mocap_id=int(model.body_mocapid[bid("wrist_mocap")]),
        object_hold_eq=mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_EQUALITY, "object_hold"),
        hand_geom=np.array([b in hand_bodies for b in geom_body]),
        object_geom=geom_body == object_body,
        geom_body=geom_body,
    )


def _exclude_structural_contacts(scene: Scene, spec: mujoco.MjSpec) -> None:
    """Hand body pairs that touch at the open and the mid-range pose are built that way (overlapping
    knuckles): exclude them from collision, so that only real finger-finger contact counts."""
    hand, model, data = scene.hand, scene.model, scene.data
    pairs: set[tuple[int, int]] = set()
    far = np.eye(4)
    far[:3, 3] = [10.0, 10.0, 10.0]  # the object is far from a hand placed 10 m away
    saved = model.geom_conaffinity.copy()
    model.geom_conaffinity[scene.hand_geom] |= HAND_TYPE
    for q in (hand.open_q(1.0), hand.mid_q):
        mujoco.mj_resetData(model, data)
        scene.set_wrist(far)
        scene.set_hand_q(q)
        mujoco.mj_forward(model, data)
        geoms, _ = scene.contacts()
        for g1, g2 in geoms:
            if scene.hand_geom[g1] and scene.hand_geom[g2]:
                b1, b2 = sorted((int(scene.geom_body[g1]), int(scene.geom_body[g2])))
                pairs.add((b1, b2))
    model.geom_conaffinity[:] = saved
    if not pairs:
        mujoco.mj_resetData(model, data)
        return
    for b1, b2 in sorted(pairs):
        spec.add_exclude(bodyname1=model.body(b1).name, bodyname2=model.body(b2).name)
    scene.model = spec.compile()
    scene.data = mujoco.MjData(scene.model)
