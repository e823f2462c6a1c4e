"""The settings of the MuJoCo scene and of the three hold-test protocols, as frozen dataclasses.

:class:`Physics` holds what a compiled scene needs (time step, contacts, drives, the object's mass); each
protocol's settings extend it with its own procedure: :class:`StrictConfig` (the project's own test, the
label of every data set), :class:`PaperConfig` and :class:`DroConfig` (the anchors' Isaac Gym validators as
closely as MuJoCo allows, so that our figures can stand beside theirs; ``docs/design.md``, "Hold-test
protocols", has the mapping). :class:`SimConfig` bundles the three with the protocol a tester runs by default.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import ClassVar, Literal, Self, TypeAlias, TypeVar, cast

from ..errors import ConfigError

Protocol = Literal["strict", "paper", "dro"]
PROTOCOLS: tuple[Protocol, ...] = ("strict", "paper", "dro")


@dataclass(frozen=True)
class Drive:
    """One joint's drive: the position actuator and the joint's own damping and armature, in the joint's
    units (N·m and rad for a revolute joint, N and m for a prismatic one)."""

    kp: float
    kv: float
    force_limit: float
    damping: float
    armature: float


@dataclass(frozen=True)
class Physics:
    """What a compiled scene needs. The defaults are the ``strict`` protocol's."""

    timestep: float = 0.004
    """Seconds per physics step."""
    impratio: float = 10.0
    noslip_iterations: int = 0
    """MuJoCo's noslip post-solver iterations (0: off). MuJoCo's friction is soft: under a steady load a held
    object creeps at a speed set by solref / impratio; noslip projects that slip out, as PhysX's rigid
    Coulomb friction would not let it start."""
    condim: int = 4
    friction: tuple[float, float, float] = (1.0, 0.02, 0.0001)
    """Sliding, torsional, rolling (MuJoCo takes the larger of two touching geoms')."""
    solimp: tuple[float, float, float] = (0.95, 0.99, 0.001)
    """Stiffer than MuJoCo's default, so force-limited fingers do not sink into mesh-heavy objects."""
    solref: tuple[float, float] = (0.008, 1.0)
    """Contact time constant and damping ratio; 2 x timestep is the stiffest stable choice."""
    max_hull_vertices: int = 64
    """Cap on the vertices of every collision hull (MuJoCo's maxhullvert): fewer vertices, cheaper steps."""
    object_mass: float = 0.1
    """kg; the inertia follows from the object's geometry."""
    object_density: float | None = None
    """kg/m^3; when set, the object's mass is this times its volume (:meth:`for_object`)."""
    joint_damping: float = 0.15
    """N·m·s/rad; overrides the URDF's damping (e.g. barrett's 100)."""
    joint_armature: float = 0.01
    self_collision: bool = False
    """Simulate finger-finger contact. Off: the hold test checks self-penetration kinematically at the
    placed pose, and hand-object contact alone decides holding (at half the cost per step)."""
    kp: float = 8.0
    """Position actuator gain (N·m/rad)."""
    kv: float = 0.0
    """Position actuator damping (N·m·s/rad), inside the force limit (unlike ``joint_damping``)."""
    force_limit: float = 1.0
    """Actuator force limit (N·m; for a prismatic joint see :attr:`slide_lever_arm`)."""
    urdf_effort: bool = False
    """Take each actuator's force limit from its joint's URDF ``effort`` where one is given (else
    ``force_limit``), as Isaac Gym does unless told otherwise."""
    gravity: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """m/s^2 in the object (world) frame. It acts on the hand's links too, which their drives hold."""
    slide_lever_arm: float | None = 0.05
    """m; a prismatic joint is driven as the fingertip of a revolute finger this long would be under the
    revolute numbers above (:meth:`drive`). A fixed reference rather than a length measured on the hand: a
    jaw has no revolute finger to measure, and a fixed length gives every hand's sliding joint one force
    budget, that of the tip of a human-scale finger (the distance from a knuckle to where the finger presses).
    None: a prismatic joint takes the revolute numbers as they are, read as N/m, N, N·s/m and kg."""

    def drive(self, prismatic: bool) -> Drive:
        """The drive of a revolute joint, or of a prismatic one (``prismatic``).

        A prismatic joint, with a lever arm ``r`` (:attr:`slide_lever_arm`), gets what a revolute finger's
        tip at distance ``r`` from its joint gets: a torque ``tau`` there is a force ``tau / r``, an angle
        ``theta`` a displacement ``r theta``, so the force limit is ``force_limit / r``, and the stiffness,
        both dampings and the armature are the revolute ones over ``r^2``. A squeeze then presses as the
        revolute finger's tip presses after the same displacement, and the closing keeps the revolute
        joint's time constant and damping ratio. Revolute joints take the numbers as they are."""
        r = self.slide_lever_arm
        if not prismatic or r is None:
            return Drive(self.kp, self.kv, self.force_limit, self.joint_damping, self.joint_armature)
        return Drive(
            self.kp / r**2,
            self.kv / r**2,
            self.force_limit / r,
            self.joint_damping / r**2,
            self.joint_armature / r**2,
        )

    @property
    def solimp5(self) -> list[float]:
        """MuJoCo's five-number solimp (the last two, midpoint and power, at their defaults)."""
        return [*self.solimp, 0.5, 2.0]

    def for_object(self, volume: float) -> Self:
        """These settings for an object of ``volume`` m^3: a density-based mass resolved."""
        if self.object_density is None:
            return self
        return replace(self, object_mass=max(self.object_density * volume, 1e-4))


@dataclass(frozen=True)
class StrictConfig(Physics):
    """``strict``: penetration check, pre-shape + squeeze with the object held, release, six 1 g pulls."""

    name: ClassVar[Protocol] = "strict"
    version: ClassVar[int] = 3
    """Bumped whenever the procedure changes; every result and manifest records it (CHANGELOG.md). Version 3
    drives prismatic joints through :attr:`~Physics.slide_lever_arm`; on a hand without one it compiles the
    same scene as version 2 (:func:`strict_label_holds`)."""

    penetration_limit: float = 0.005
    """m; hand-object penetration at the placed pose beyond this fails (``penetration``)."""
    self_penetration_limit: float = 0.005
    """m; hand self-penetration at the placed pose beyond this fails (``self_collision``)."""
    preshape_open: float = 0.2
    """Fraction of each flex joint's range the pre-shape opens along its opening direction."""
    squeeze: float = 0.1
    """Fraction of the range the targets go past q along the closing direction."""
    close_time: float = 0.3
    """s over which the targets ramp from the pre-shape to q + squeeze, the object held still (as a table
    would hold it: the first finger to arrive must not push a weightless object away)."""
    settle_time: float = 0.2
    """s held at the final targets before the release, the object still held."""
    release_time: float = 0.1
    """s the released object settles in the closed hand before the pulls start from where it came to rest."""
    release_tau: float | None = 0.01
    """s: the released object moves against a damping of mass / tau (and inertia / tau) that fades to zero
    over ``release_time``, so it slides into the balance of the finger forces instead of being thrown by
    them; None: released at once."""
    pull_time: float = 1.0
    """s each of the six 1 g pulls lasts."""
    pull_accel: float = 9.81
    """m/s^2: the pull is object_mass times this."""
    max_translation: float = 0.02
    """m the object may move relative to the hand during a pull."""
    max_rotation_deg: float | None = 15.0
    """Degrees the object may turn relative to the hand during a pull; None: not checked."""
    check_every: int = 5
    """Steps between motion checks (early exit); the verdict uses the maximum over these samples."""
    early_success: bool = True
    """End a pull early once the object's creep, measured over ``rest_window`` and extrapolated (x2) over
    the rest of the pull, keeps it under both limits: the verdict uses the maximum motion, which can then
    not cross a limit. ``machagrasp bench hold`` checks on a fixed set that this leaves verdicts unchanged."""
    rest_after: float = 0.15
    """s into a pull before the early end may happen."""
    rest_window: float = 0.06
    """s over which the creep rate is measured."""

    def for_hand(self, hand_name: str) -> StrictConfig:
        """The same settings for every hand."""
        return self

    def with_limits(self, scale: float) -> StrictConfig:
        """The motion limits scaled by ``scale`` (a test then stops once a grasp moves more than that)."""
        return _scaled_limits(self, scale)


PAPER_DT = 1.0 / 120.0
"""The authors' 1/60 s step with its 2 substeps."""


@dataclass(frozen=True)
class PaperConfig(Physics):
    """``paper``: the MachaGrasp authors' validator. Hand fixed, start = target = q, gravity on the object
    along the object frame's -y for 200 steps of 1/60 s; success = any hand-object contact at the end.

    The mapping from their Isaac Gym settings: a PhysX PD drive clamped to its effort is MuJoCo's position
    actuator with ``kp``, ``kv`` and that force range (no passive joint damping); PhysX's implicit rigid steps
    run as MuJoCo steps of their substep with ``solref >= 2 dt``; PhysX has no torsional or rolling friction
    (condim 3, one coefficient for hand and object), and its friction sticks below the cone, which MuJoCo's
    soft friction does only with the noslip solver; their object density times the object's volume gives its
    mass."""

    name: ClassVar[Protocol] = "paper"
    version: ClassVar[int] = 3

    timestep: float = PAPER_DT
    solref: tuple[float, float] = (2 * PAPER_DT, 1.0)
    condim: int = 3
    friction: tuple[float, float, float] = (7.0, 0.0, 0.0)
    noslip_iterations: int = 10
    object_density: float | None = 15.0
    kp: float = 20.0
    """The authors' drive stiffness, for hands :attr:`hand_kp` does not list."""
    hand_kp: tuple[tuple[str, float], ...] = (("shadowhand", 10.0),)
    """(hand name, stiffness) where the authors' configuration sets a hand its own."""
    kv: float = 0.1
    joint_damping: float = 0.0
    force_limit: float = 100.0
    gravity: tuple[float, float, float] = (0.0, -9.8, 0.0)
    """The authors' validator pulls along the world's -y with the object at the origin; our world is the
    object frame."""
    slide_lever_arm: float | None = None
    """Isaac Gym gives a prismatic joint's drive the same numbers, in N/m and N."""
    steps: int = 200
    """The authors' steps of :attr:`step` s (each two physics substeps)."""
    step: float = 1.0 / 60.0
    check_every: int = 5
    """Recorded playback: a frame every ``4 * check_every`` physics steps."""

    def for_hand(self, hand_name: str) -> PaperConfig:
        """The settings for the hand named ``hand_name``: its own stiffness where the authors set one."""
        kp = dict(self.hand_kp).get(hand_name, self.kp)
        return self if kp == self.kp else replace(self, kp=kp)

    def with_limits(self, scale: float) -> PaperConfig:
        """The same settings: the authors' check has no motion limits."""
        return self


DRO_DT = 0.002
"""MuJoCo's actuator stiffness is explicit: ``dt sqrt(kp / I)`` must stay well under 2 at kp 1000."""


@dataclass(frozen=True)
class DroConfig(Physics):
    """``dro``: DRO-Grasp's validator. Gravity off; each finger joint closes toward the object's origin from
    25 % of the way toward open to 15 % toward closed over 100 steps of 0.01 s; then, without a reset, six
    pushes of 0.5 x the object's mass along +x, +y, +z, -x, -y, -z, 1 s each; success = the object ends at
    most 2 cm from where the pushes began. The mapping is :class:`PaperConfig`'s, with the URDF's ``effort``
    as the force range (Isaac's default; 100 where none)."""

    name: ClassVar[Protocol] = "dro"
    version: ClassVar[int] = 2

    timestep: float = DRO_DT
    solref: tuple[float, float] = (0.008, 1.0)
    condim: int = 3
    friction: tuple[float, float, float] = (3.0, 0.0, 0.0)
    noslip_iterations: int = 10
    object_density: float | None = 500.0
    kp: float = 1000.0
    kv: float = 200.0
    joint_damping: float = 0.0
    force_limit: float = 100.0
    urdf_effort: bool = True
    slide_lever_arm: float | None = None
    """Isaac Gym gives a prismatic joint's drive the same numbers, in N/m and N."""
    open: float = 0.25
    """The start lies this far from q toward the opening limits."""
    close: float = 0.15
    """The target lies this far from q toward the closing limits."""
    close_steps: int = 100
    """DRO's steps of :attr:`step` s to close."""
    step: float = 0.01
    pull_time: float = 1.0
    """s each push lasts."""
    pull_accel: float = 0.5
    """m/s^2: the push is object_mass times this."""
    max_translation: float = 0.02
    """m the object may end from where the pushes began."""
    max_rotation_deg: float | None = None
    """DRO checks no rotation."""
    check_every: int = 5
    """Recorded playback: a frame every ``4 * check_every`` physics steps."""

    def for_hand(self, hand_name: str) -> DroConfig:
        """The same settings for every hand."""
        return self

    def with_limits(self, scale: float) -> DroConfig:
        """The distance limit scaled by ``scale``."""
        return _scaled_limits(self, scale)


def _scaled_limits(cfg: _Limited, scale: float) -> _Limited:
    if scale == 1.0:
        return cfg
    rot = None if cfg.max_rotation_deg is None else cfg.max_rotation_deg * scale
    return replace(cfg, max_translation=cfg.max_translation * scale, max_rotation_deg=rot)


ProtocolConfig: TypeAlias = StrictConfig | PaperConfig | DroConfig
_Limited = TypeVar("_Limited", StrictConfig, DroConfig)

PROTOCOL_VERSIONS: dict[str, int] = {c.name: c.version for c in (StrictConfig, PaperConfig, DroConfig)}
"""Each protocol's current version; every result and manifest records the one it ran."""


STRICT_SAME_WITHOUT_PRISMATIC: frozenset[int] = frozenset({2})
"""Earlier strict versions that differ from the current one only in how prismatic joints are driven."""


def strict_label_holds(version: int, prismatic: bool) -> bool:
    """Whether a strict label made by strict ``version`` is the one the current strict test gives, on hands
    with a prismatic joint (``prismatic``) or without: the same version, or one that differs from it only on
    prismatic joints when no hand has one (the compiled scene and so every result are the same)."""
    return version == StrictConfig.version or (not prismatic and version in STRICT_SAME_WITHOUT_PRISMATIC)


def protocol_label(protocol: str, version: int | None = None) -> str:
    """``strict/2``: the protocol with its version (default: the current one)."""
    return f"{protocol}/{PROTOCOL_VERSIONS[protocol] if version is None else version}"


@dataclass(frozen=True)
class SimConfig:
    """The settings of all three protocols, and the one a :class:`~machagrasp.sim.HoldTester` runs unless
    told otherwise."""

    protocol: Protocol = "strict"
    strict: StrictConfig = field(default_factory=StrictConfig)
    paper: PaperConfig = field(default_factory=PaperConfig)
    dro: DroConfig = field(default_factory=DroConfig)

    def __post_init__(self) -> None:
        check_protocol(self.protocol)

    def of(self, protocol: str) -> ProtocolConfig:
        """The settings of ``protocol``; an unknown name is a :class:`~machagrasp.errors.ConfigError`."""
        cfg: ProtocolConfig = getattr(self, check_protocol(protocol))
        return cfg


def check_protocol(protocol: str) -> Protocol:
    """``protocol`` if it names a hold-test protocol, else a :class:`~machagrasp.errors.ConfigError`."""
    if protocol not in PROTOCOLS:
        raise ConfigError(
            f"unknown hold-test protocol {protocol!r}", fix=f"choose one of {', '.join(PROTOCOLS)}"
        )
    return cast(Protocol, protocol)
