"""Any hand URDF -> an immutable :class:`HandModel`.

Loading parses and validates the URDF, fits a primitive to every link, finds the wrist frame, the
fingertips, the palm, each DoF's closing direction and role, and the approach axis (frames and the
DoF vector ``q``: see :class:`HandModel`). Everything the model, the simulator and the viewer need about a
hand lives here.
"""

from __future__ import annotations

import functools
import hashlib
import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import torch

from ..errors import HandConfigError, HandError, NoMovableJointError, UnknownHandError
from ..geometry import axis_angle_to_matrix, make_transform, matrix_to_rpy
from ._analysis import Analysis, HandFrame, Role, analyse, sample_configurations
from ._checks import HandWarning
from ._config import HandConfig, config_path_for
from ._kinematics import HandKinematics
from ._palm import Palm, find_palm, palm_of
from ._tree import LinkTree
from ._types import BOX, CYLINDER, Joint, Link, frozen_array
from ._urdf import ParsedURDF, parse_urdf


@dataclass(frozen=True, eq=False)
class HandModel:
    """A hand, parsed from its URDF. Immutable; arrays are read-only.

    Frames: every pose is in the **wrist frame**, the URDF's root link (a geometry-less ``world``-style root
    on a fixed joint is skipped). ``q`` is the (D,) vector of independent movable joints in URDF order.
    """

    name: str
    """The URDF file's stem (``robot_name`` when loaded from a string)."""
    robot_name: str
    """The ``<robot name=...>`` attribute."""
    source: str
    """The URDF's path, or ``<string>``."""
    urdf_hash: str
    """sha1 of the URDF text: data sets record it so that a grasp is never replayed on another hand."""
    links: tuple[Link, ...]
    """Every link below (and including) the wrist link, in file order."""
    joints: tuple[Joint, ...]
    """Every joint below the wrist link, in file order (locked joints appear as fixed)."""
    wrist_link: str
    T_base_wrist: np.ndarray
    """(4, 4) the wrist frame in the URDF root's frame (identity unless a world-style root was skipped)."""
    dof_names: tuple[str, ...]
    """(D,) the independent movable joints, in URDF order."""
    lower: np.ndarray
    """(D,) lower limits (continuous joints: -pi)."""
    upper: np.ndarray
    """(D,) upper limits."""
    movable_names: tuple[str, ...]
    """(n_movable,) every movable joint (mimic followers included), URDF order."""
    mimic_A: np.ndarray
    """(n_movable, D) with ``b``: ``q_movable = mimic_A @ q + mimic_b``."""
    mimic_b: np.ndarray
    fingertips: tuple[str, ...]
    """(n_tips,) the distal link of each finger."""
    tip_points: np.ndarray
    """(n_tips, 3) the contact-end point of each fingertip, in its tip link frame."""
    palm_link: str
    """The link that stands for the palm: the link, with geometry, of the fingers' rigid base body nearest to
    where the fingers attach (see ``hand/_palm.py``)."""
    palm_links: tuple[str, ...]
    """Every link of the palm's rigid body (joined to ``palm_link`` by fixed joints), file order."""
    finger_dofs: tuple[tuple[int, ...], ...]
    """For each fingertip, the DoF indices on the chain palm -> tip, in chain order (a mimic leader where its
    first follower or itself first appears)."""
    closing_direction: np.ndarray
    """(D,) +1 closes towards the upper limit, -1 towards the lower, 0 for spread and wrist joints."""
    roles: tuple[Role, ...]
    """(D,) ``flex`` (closes along ``closing_direction``), ``spread`` (abduction, held) or ``wrist``."""
    closing_auto: np.ndarray
    """(D,) the automatic closing rule's result before any config override (the check)."""
    sign_stability: np.ndarray
    """(D,) share of random poses at which the closing gradient agrees with the mid-range sign."""
    closing_check: np.ndarray
    """(D,) the pose-range closing check in [-1, 1]: + where the upper end of the range brings the
    fingertips nearer the grasp centre, the palm and each other (``hand/_checks.py``); 0 off the fingers."""
    palm_centre: np.ndarray
    """(3,) centre of the palm primitive at the mid-range pose (wrist frame)."""
    palm_surface: np.ndarray
    """(3,) where the approach axis leaves the palm primitive."""
    grasp_centre: np.ndarray
    """(3,) centre of the fingertips' bounding box at the mid-range pose."""
    approach_axis: np.ndarray
    """(3,) unit vector palm centre -> grasp centre (wrist frame), or the config's ``approach_axis``."""
    standoff_scale: float
    """D: distance palm surface -> grasp centre (m). Proposals place the palm surface k·D off the object."""
    warnings: tuple[HandWarning, ...]
    """Where the automatic analysis is unsure and the config does not settle it, each naming the
    ``.hand.toml`` key that would (``machagrasp hand inspect`` lists them)."""
    config: HandConfig

    # ------------------------------------------------------------------------------------------------
    @property
    def dof(self) -> int:
        return len(self.dof_names)

    @property
    def link_names(self) -> tuple[str, ...]:
        return tuple(lk.name for lk in self.links)

    @property
    def mid_q(self) -> np.ndarray:
        """(D,) the mid-range pose."""
        return (self.lower + self.upper) / 2

    @property
    def opening_limit(self) -> np.ndarray:
        """(D,) each joint's limit on its opening side: the lower one where it closes toward the upper (the
        upper one for joints without a closing direction, whose value :meth:`flex_opened` keeps)."""
        return np.where(self.closing_direction > 0, self.lower, self.upper)

    @property
    def closing_limit(self) -> np.ndarray:
        """(D,) each joint's limit on its closing side (the lower one for joints without a closing
        direction)."""
        return np.where(self.closing_direction > 0, self.upper, self.lower)

    def flex_opened(self, q: np.ndarray) -> np.ndarray:
        """(..., D) ``q`` with every flex joint at its opening limit; spread and wrist joints keep their value."""
        out = np.array(q, dtype=np.float64, copy=True)
        flex = self.closing_direction != 0
        out[..., flex] = self.opening_limit[flex]
        return out

    @property
    def wrist_mask(self) -> np.ndarray:
        """(D,) bool: DoF above the palm (role ``wrist``)."""
        return np.array([r == "wrist" for r in self.roles], dtype=bool)

    def link(self, name: str) -> Link:
        return self._link_map[name]

    def joint(self, name: str) -> Joint:
        return self._joint_map[name]

    @functools.cached_property
    def _link_map(self) -> dict[str, Link]:
        return {lk.name: lk for lk in self.links}

    @functools.cached_property
    def _joint_map(self) -> dict[str, Joint]:
        return {j.name: j for j in self.joints}

    def open_q(self, fraction: float = 1.0, q: np.ndarray | None = None) -> np.ndarray:
        """(D,) ``q`` (default mid-range) moved by ``fraction`` of each flex joint's range along its opening
        direction, clipped to the limits; spread and wrist joints keep their value."""
        base = self.mid_q if q is None else np.asarray(q, dtype=np.float64)
        out = base - fraction * (self.upper - self.lower) * self.closing_direction
        return np.clip(out, self.lower, self.upper)

    def clip(self, q: np.ndarray) -> np.ndarray:
        return np.clip(q, self.lower, self.upper)

    def movable_q(self, q: np.ndarray) -> np.ndarray:
        """(..., D) -> (..., n_movable) values of every movable joint (mimic followers derived)."""
        return np.asarray(q) @ self.mimic_A.T + self.mimic_b

    def kinematics(self, dtype: torch.dtype = torch.float32) -> HandKinematics:
        """Batched FK/Jacobians (cached per dtype)."""
        return self._kinematics_cache(dtype)

    @functools.lru_cache(maxsize=4)  # noqa: B019 - a HandModel is immutable and kept alive by its users
    def _kinematics_cache(self, dtype: torch.dtype) -> HandKinematics:
        return HandKinematics(
            self.joints,
            self.wrist_link,
            self.link_names,
            self.dof_names,
            self.mimic_A,
            self.mimic_b,
            self.movable_names,
            self.fingertips,
            self.tip_points,
            dtype,
        )

    def kal_weights(self, q: np.ndarray | None = None) -> np.ndarray:
        """(D,) KAL weights at ``q`` (default: the mid-range pose)."""
        q0 = self.mid_q if q is None else q
        return self.kinematics(torch.float64).kal_weights(torch.as_tensor(q0))[0].numpy()

    def tokens(self):  # -> HandTokens (import cycle avoided)
        from ._tokens import hand_tokens

        return hand_tokens(self)


# -----------------------------------------------------------------------------------------------------
# Loading
# -----------------------------------------------------------------------------------------------------
def load_hand(hand: str | Path, *, config: HandConfig | Path | None = None) -> HandModel:
    """Load a hand by URDF path or bundled name (``"allegro"``, ``"robotiq3f.urdf"`` ...).

    A config file ``<stem>.hand.toml`` next to the URDF is read when present; ``config`` overrides it.
    """
    path = resolve_hand_path(hand)
    try:
        text = path.read_bytes()
    except OSError as e:
        raise UnknownHandError(f"cannot read the URDF ({e})", source=path) from None
    if config is None and config_path_for(path).is_file():
        config = config_path_for(path)
    cfg = HandConfig.load(config) if isinstance(config, Path) else config
    return load_hand_from_string(text, source=str(path), urdf_dir=path.parent, config=cfg)


@functools.lru_cache(maxsize=8)
def cached_hand(spec: str) -> HandModel:
    """:func:`load_hand` of ``spec`` (a bundled name or URDF path), parsed once per process: for worker
    processes that meet the same hand in many tasks (a file edited meanwhile is not re-read)."""
    return load_hand(spec)


def resolve_hand_path(hand: str | Path) -> Path:
    """The URDF of ``hand``: a file, ``shared:NAME`` / ``more:NAME`` (a real hand of ../shared/assets), or a
    bundled hand's name."""
    from ..paths import packed_path
    from ._bundled import bundled_hands

    if (packed := packed_path(str(hand))) is not None:  # a cluster worker's copy of the driver's URDF
        return packed
    p = Path(hand)
    if p.is_file():
        return p
    kind, _, name = str(hand).partition(":")
    if name and kind in ("shared", "more"):  # a real hand of ../shared/assets by name (see resolve_real_hand)
        return resolve_real_hand(kind, name)
    bundled = bundled_hands()
    key = p.name[: -len(".urdf")] if p.name.endswith(".urdf") else p.name
    if str(hand) == p.name and key in bundled:
        return bundled[key]
    raise UnknownHandError(
        f"{hand!r} is neither a URDF file nor a bundled hand",
        fix=f"give a path to a .urdf file or one of: {', '.join(sorted(bundled))}",
    )


def resolve_real_hand(kind: str, name: str) -> Path:
    """The URDF of the real hand ``shared:NAME`` (``../shared/assets/hands``) or ``more:NAME``
    (``../shared/assets/more_hands``), or an UnknownHandError naming what there is."""
    from ._bundled import more_hands, shared_hands

    folder = "hands" if kind == "shared" else "more_hands"
    table = shared_hands() if kind == "shared" else more_hands()
    if name not in table:
        have = ", ".join(sorted(table)) if table else "none: the folder is absent"
        raise UnknownHandError(
            f"{kind}:{name} is not a real hand in ../shared/assets/{folder}",
            fix=f"name one of them ({have}), or give the URDF's path",
        )
    return table[name]


def load_hand_from_string(
    text: str | bytes,
    *,
    source: str = "<string>",
    urdf_dir: Path | None = None,
    config: HandConfig | None = None,
) -> HandModel:
    """Load a hand from URDF text; ``source`` names it in errors, ``urdf_dir`` resolves relative mesh paths.

    The steps: parse, find the wrist, apply the config's locks, keep the links below the wrist, map the DoF,
    find the fingertips and the palm, analyse the hand at its mid-range pose, apply the config's closing
    overrides.
    """
    cfg = config or HandConfig()
    parsed = parse_urdf(text, source=source, urdf_dir=urdf_dir)
    wrist, T_base_wrist, joints = _find_wrist(parsed)
    joints = _apply_locks(joints, cfg)
    tree = LinkTree.of(joints)
    below = tree.below(wrist)
    links = tuple(lk for lk in parsed.links if lk.name in below)
    link_by = {lk.name: lk for lk in links}
    dofs = _map_dofs(joints, source)
    tips = _fingertips(cfg, tree, links, link_by, wrist, source)
    tip_points = np.array([_tip_point(link_by[t], _tip_marker(tree, link_by, t)) for t in tips])
    kin = _kinematics(joints, wrist, links, dofs, tips, tip_points)
    sample_poses = kin.link_poses(torch.as_tensor(sample_configurations(dofs.lower, dofs.upper))).numpy()
    palm, finger_paths = _palm_and_fingers(cfg, tree, tips, links, sample_poses[0])
    finger_dofs = _finger_dofs(finger_paths, dofs)
    frame = HandFrame(
        kin,
        links,
        joints,
        palm.link,
        dofs.names,
        dofs.lower,
        dofs.upper,
        finger_dofs,
        [[j for j in path if j.movable] for path in finger_paths],
        [j.name for j in dofs.movable],
        dofs.A,
        sample_poses,
        tips,
        tip_points,
    )
    analysis = analyse(frame, None if cfg.approach_axis is None else np.array(cfg.approach_axis))
    closing, roles = _apply_closing_config(cfg, analysis, dofs)
    approach = analysis.approach
    return HandModel(  # the fields in their order
        name=Path(source).stem if source != "<string>" else parsed.name,
        robot_name=parsed.name,
        source=source,
        urdf_hash=physics_hash(text),
        links=links,
        joints=tuple(joints),
        wrist_link=wrist,
        T_base_wrist=frozen_array(T_base_wrist),
        dof_names=dofs.names,
        lower=frozen_array(dofs.lower),
        upper=frozen_array(dofs.upper),
        movable_names=tuple(j.name for j in dofs.movable),
        mimic_A=frozen_array(dofs.A),
        mimic_b=frozen_array(dofs.b),
        fingertips=tuple(tips),
        tip_points=frozen_array(tip_points),
        palm_link=palm.link,
        palm_links=tuple(lk.name for lk in links if lk.name in palm.body),
        finger_dofs=tuple(finger_dofs),
        closing_direction=frozen_array(closing),
        roles=tuple(roles),
        closing_auto=frozen_array(analysis.closing),
        sign_stability=frozen_array(analysis.stability),
        closing_check=frozen_array(analysis.check.score),
        palm_centre=frozen_array(approach.palm_centre),
        palm_surface=frozen_array(approach.palm_surface),
        grasp_centre=frozen_array(approach.grasp_centre),
        approach_axis=frozen_array(approach.axis),
        standoff_scale=float(approach.standoff),
        warnings=_unsettled(analysis, cfg, link_by[palm.link]),
        config=cfg,
    )


def _kinematics(
    joints: Sequence[Joint],
    wrist: str,
    links: Sequence[Link],
    dofs: _Dofs,
    tips: Sequence[str],
    tip_points: np.ndarray,
) -> HandKinematics:
    """float64 kinematics of the hand being loaded, for its analysis (``tip_points``: (n_tips, 3))."""
    return HandKinematics(
        joints,
        wrist,
        [lk.name for lk in links],
        dofs.names,
        dofs.A,
        dofs.b,
        [j.name for j in dofs.movable],
        tips,
        tip_points,
        torch.float64,
    )


def physics_hash(text: str | bytes) -> str:
    """Hex sha1 of the URDF with its ``<visual>`` elements removed, in canonical XML (C14N): the identity of
    what the model and the simulator see (kinematics, collision geometry, inertia). Data sets, checkpoints
    and calibrations are keyed by it, so re-styling a hand's visuals (or reformatting its file) keeps them."""
    raw = text if isinstance(text, bytes) else text.encode()
    try:
        root = ET.fromstring(raw)
    except ET.ParseError:  # parse_urdf has already reported malformed XML; hash the bytes as they are
        return hashlib.sha1(raw).hexdigest()
    for parent in list(root.iter()):
        for child in [c for c in parent if c.tag == "visual"]:
            parent.remove(child)
    canonical = ET.canonicalize(ET.tostring(root, encoding="unicode"), strip_text=True)
    return hashlib.sha1(canonical.encode()).hexdigest()


def _find_wrist(parsed: ParsedURDF) -> tuple[str, np.ndarray, list[Joint]]:
    """The wrist link, its (4, 4) pose in the URDF root's frame, and the joints below it.

    Geometry-less roots that hang on a single fixed joint (``world`` -> forearm) are skipped.
    """
    joints = list(parsed.joints)
    link_by = {lk.name: lk for lk in parsed.links}
    wrist = parsed.root
    T_base_wrist = np.eye(4)
    while True:
        out = [j for j in joints if j.parent == wrist]
        if link_by[wrist].has_geometry or len(out) != 1 or out[0].movable:
            break
        T_base_wrist = T_base_wrist @ out[0].T_parent_joint
        joints.remove(out[0])
        wrist = out[0].child
    return wrist, T_base_wrist, joints


def _apply_locks(joints: list[Joint], cfg: HandConfig) -> list[Joint]:
    """The joints with the config's locked joints (and the mimic followers of locked leaders) made fixed."""
    jnames = {j.name for j in joints}
    for name in cfg.lock:
        if name not in jnames:
            raise HandConfigError(f"lock names unknown joint {name!r}", source=cfg.source, element="lock")
    if not cfg.lock:
        return joints
    return [
        _lock_joint(j, cfg.lock[j.name])
        if j.name in cfg.lock
        else (
            _lock_joint(j, cfg.lock[j.mimic.joint] * j.mimic.multiplier + j.mimic.offset)
            if j.mimic and j.mimic.joint in cfg.lock
            else j
        )
        for j in joints
    ]


def _lock_joint(j: Joint, value: float) -> Joint:
    """A movable joint held at ``value`` becomes a fixed joint with the motion folded into its origin."""
    if j.type == "prismatic":
        motion = make_transform(t=j.axis * value)
    else:
        motion = make_transform(axis_angle_to_matrix(j.axis, value))
    T = j.T_parent_joint @ motion
    return replace(
        j,
        type="fixed",
        axis=frozen_array(np.zeros(3)),
        lower=0.0,
        upper=0.0,
        mimic=None,
        origin_xyz=frozen_array(T[:3, 3]),
        origin_rpy=frozen_array(matrix_to_rpy(T[:3, :3])),
        T_parent_joint=frozen_array(T),
    )


@dataclass(frozen=True)
class _Dofs:
    """The hand's degrees of freedom: the independent movable joints and the mimic map onto all movable ones."""

    movable: tuple[Joint, ...]
    """(n_movable,) every movable joint (mimic followers included), URDF order."""
    names: tuple[str, ...]
    """(D,) the independent movable joints, URDF order."""
    A: np.ndarray
    """(n_movable, D) with ``b``: ``q_movable = A @ q + b``."""
    b: np.ndarray
    """(n_movable,)"""
    lower: np.ndarray
    """(D,) lower limits."""
    upper: np.ndarray
    """(D,) upper limits."""

    @functools.cached_property
    def index(self) -> dict[str, int]:
        """DoF name -> its index in ``q``."""
        return {n: i for i, n in enumerate(self.names)}


def _map_dofs(joints: Sequence[Joint], source: str) -> _Dofs:
    """The :class:`_Dofs` of ``joints``; a hand needs at least one independent movable joint."""
    movable = [j for j in joints if j.movable]
    independent = [j for j in movable if j.mimic is None]
    if not independent:
        raise NoMovableJointError(
            "the hand has no independent movable joint",
            source=source,
            element="robot",
            fix="a hand needs at least one revolute, continuous or prismatic joint",
        )
    dof_names = tuple(j.name for j in independent)
    dof_idx = {n: i for i, n in enumerate(dof_names)}
    A = np.zeros((len(movable), len(dof_names)))
    b = np.zeros(len(movable))
    for r, j in enumerate(movable):
        if j.mimic is None:
            A[r, dof_idx[j.name]] = 1.0
        else:
            A[r, dof_idx[j.mimic.joint]] = j.mimic.multiplier
            b[r] = j.mimic.offset
    lower = np.array([j.lower for j in independent])
    upper = np.array([j.upper for j in independent])
    return _Dofs(tuple(movable), dof_names, A, b, lower, upper)


def _fingertips(
    cfg: HandConfig,
    tree: LinkTree,
    links: Sequence[Link],
    link_by: dict[str, Link],
    wrist: str,
    source: str,
) -> list[str]:
    """The config's fingertips (each a link of the hand), or else the automatic ones."""
    if not cfg.fingertips:
        return _auto_fingertips(tree, links, link_by, wrist, source)
    for t in cfg.fingertips:
        if t not in link_by:
            raise HandConfigError(
                f"fingertip {t!r} is not a link of the hand", source=cfg.source, element="fingertips"
            )
    return list(cfg.fingertips)


def _auto_fingertips(
    tree: LinkTree, links: Sequence[Link], link_by: dict[str, Link], wrist: str, source: str
) -> list[str]:
    """From every leaf, walk up past geometry-less links; keep the moving candidates that are no other
    candidate's ancestor and are not rigidly fixed to one (a plate fixed to a palm that wrist joints move is
    part of the palm, not a finger)."""
    cands: list[str] = []
    for lk in links:
        if tree.children.get(lk.name):
            continue
        node = lk.name
        while not link_by[node].has_geometry and node in tree.parent_joint and node != wrist:
            node = tree.parent_joint[node].parent
        if link_by[node].has_geometry and node != wrist and tree.moves(node) and node not in cands:
            cands.append(node)
    anc_sets = {c: set(tree.ancestors(c)) for c in cands}
    tips = [c for c in cands if not any(c in anc_sets[o] for o in cands if o != c)]
    tips = [c for c in tips if not any(tree.rigid_body(c) & anc_sets[o] for o in tips if o != c)]
    if not tips:
        raise HandError(
            "no fingertip found: no link with geometry is moved by a joint",
            source=source,
            element="robot",
            fix="give the finger links collision geometry, or list fingertips in a .hand.toml config",
        )
    return tips


def _tip_marker(tree: LinkTree, link_by: dict[str, Link], tip: str) -> np.ndarray | None:
    """(3,) the origin of the one empty child link on a fixed joint that marks the tip point (shadowhand's
    ``*tip`` links), or ``None``."""
    empty = [
        j
        for j in tree.children.get(tip, [])
        if not j.movable and not link_by[j.child].has_geometry and not tree.children.get(j.child)
    ]
    return empty[0].origin_xyz.copy() if len(empty) == 1 else None


def _tip_point(link: Link, has_empty_child: np.ndarray | None) -> np.ndarray:
    """The contact end of a fingertip link, in its frame."""
    if has_empty_child is not None:
        return has_empty_child
    prim = link.primitive
    c = prim.T_link_prim[:3, 3]
    n = float(np.linalg.norm(c))
    if prim.code == 3 or n < 1e-6:
        return c.copy()
    d = c / n
    R = prim.T_link_prim[:3, :3]
    if prim.code == BOX:
        half = np.abs(R.T @ d) @ (prim.size / 2)
    elif prim.code == CYLINDER:
        dl = R.T @ d
        half = abs(dl[2]) * prim.size[0] / 2 + math.hypot(dl[0], dl[1]) * prim.size[1]
    else:
        half = prim.size[0]
    return c + d * half


def _palm_and_fingers(
    cfg: HandConfig, tree: LinkTree, tips: Sequence[str], links: Sequence[Link], mid_poses: np.ndarray
) -> tuple[Palm, list[list[Joint]]]:
    """The palm, and each finger's joints from the palm body down to its tip; ``mid_poses`` (n_links, 4, 4)
    the links' poses at the mid-range pose."""
    link_by = {lk.name: lk for lk in links}
    palm = _palm(cfg, tree, tips, link_by, {lk.name: mid_poses[i] for i, lk in enumerate(links)})
    return palm, [tree.path_to_body(t, palm.body) for t in tips]


def _palm(
    cfg: HandConfig,
    tree: LinkTree,
    tips: Sequence[str],
    link_by: dict[str, Link],
    poses: dict[str, np.ndarray],
) -> Palm:
    """The config's palm link (with its rigid body), or else the automatic palm (``hand/_palm.py``)."""
    if cfg.palm_link:
        if cfg.palm_link not in link_by:
            raise HandConfigError(
                f"palm_link {cfg.palm_link!r} is not a link of the hand",
                source=cfg.source,
                element="palm_link",
            )
        return palm_of(tree, cfg.palm_link)
    return find_palm(tree, tips, link_by, poses)


def _finger_dofs(finger_paths: Sequence[list[Joint]], dofs: _Dofs) -> list[tuple[int, ...]]:
    """For each finger (its joints palm -> tip), the DoF indices that move a joint on it, in chain order."""
    mov_row = {j.name: r for r, j in enumerate(dofs.movable)}
    return [
        tuple(
            dict.fromkeys(int(d) for j in path if j.movable for d in np.nonzero(dofs.A[mov_row[j.name]])[0])
        )
        for path in finger_paths
    ]


def _apply_closing_config(cfg: HandConfig, analysis: Analysis, dofs: _Dofs) -> tuple[np.ndarray, list[Role]]:
    """(D,) closing directions and (D,) roles after the config's ``closing`` overrides: a non-zero sign makes
    a DoF ``flex``, a zero one turns a ``flex`` DoF into ``spread``."""
    closing = analysis.closing.copy()
    roles = list(analysis.roles)
    for name, sign in cfg.closing.items():
        if name not in dofs.index:
            raise HandConfigError(
                f"closing names {name!r}, which is not an independent DoF",
                source=cfg.source,
                element="closing",
                fix=f"use one of {', '.join(dofs.names)}",
            )
        d = dofs.index[name]
        closing[d] = sign
        roles[d] = "flex" if sign != 0 else ("spread" if roles[d] == "flex" else roles[d])
    return closing, roles


def _unsettled(analysis: Analysis, cfg: HandConfig, palm: Link) -> tuple[HandWarning, ...]:
    """The analysis' warnings that the config does not settle, and one for a palm link without geometry."""
    settled = {f"closing.{name}" for name in cfg.closing} | (
        {"approach_axis"} if cfg.approach_axis else set()
    )
    out = [w for w in analysis.warnings if w.key not in settled]
    if not palm.has_geometry and not cfg.palm_link:
        out.append(
            HandWarning(
                "palm_link",
                f"the palm link {palm.name!r} has no collision geometry, so the palm centre is its origin",
                "palm_link",
                'palm_link = "<the link with the palm\'s geometry>"',
            )
        )
    return tuple(out)
