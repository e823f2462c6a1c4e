"""Every setting of the MuJoCo scene and the hold tests, in one frozen dataclass, and the three protocols.

``strict`` is the project's own test (the label of every data set); ``paper`` and ``dro`` reproduce the
anchors' Isaac Gym validators as closely as MuJoCo allows, so that our figures can stand beside theirs
(``docs/design.md``, "Hold-test protocols", has the mapping). :func:`protocol_config` turns the strict
defaults into a protocol's settings for one hand.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

from ..errors import ConfigError

Protocol = Literal["strict", "paper", "dro"]
PROTOCOLS: tuple[Protocol, ...] = ("strict", "paper", "dro")
PROTOCOL_VERSIONS: dict[str, int] = {"strict": 2, "paper": 3, "dro": 2}
"""Bumped whenever a protocol's procedure changes; every result and manifest records it.

strict 1: the object free while the hand closes from the 20 % pre-shape. strict 2: a table holds the object
while the hand closes, then releases it (:attr:`SimConfig.hold_while_closing`). paper 1: our first, rough
version (friction 1, 0.1 kg, kp 8); paper 2: the authors' settings; paper 3: and MuJoCo's noslip solver, so that
friction sticks as PhysX's does instead of letting the object creep out under gravity. dro 1: first version
(fixed closing directions, each push from the closed state, the largest motion); dro 2: DRO's controller
(each joint closes toward the object's origin at the grasp), its six pushes in its order without a reset,
its verdict (the object's distance at the end), and noslip."""
Closing = Literal["held", "free"]


def protocol_label(protocol: str) -> str:
    """``strict/2``: the protocol with its version."""
    return f"{protocol}/{PROTOCOL_VERSIONS[protocol]}"


@dataclass(frozen=True)
class SimConfig:
    """Physics and protocol settings. The defaults are the project's ``strict`` hold test."""

    protocol: Protocol = "strict"
    """``strict``: penetration check, pre-shape + squeeze, six 1 g pulls. ``paper`` / ``dro``: the anchors'
    checks (:func:`protocol_config` sets their physics)."""

    # --- physics ------------------------------------------------------------------------------------
    timestep: float = 0.004
    """Seconds per step; 0.004 agreed with 0.002 on 94-99 % of verdicts in probes at half the cost."""
    impratio: float = 10.0
    noslip_iterations: int = 0
    """MuJoCo's noslip post-solver iterations (0: off; strict). MuJoCo's friction is soft: under a steady
    load a held object creeps at a speed set by solref / impratio; noslip projects that slip out, as PhysX's
    rigid Coulomb friction would not let it start."""
    anchor_noslip_iterations: int = 10
    """``noslip_iterations`` of the anchors' protocols (paper 3, dro 2); on 320 stored grasps 5 and 20 moved
    the pass rate by at most one grasp per 80 against 10, and 0 (off) by 6-15 points."""
    condim: int = 4
    friction: tuple[float, float, float] = (1.0, 0.02, 0.0001)
    """Sliding, torsional, rolling (MuJoCo takes the larger of two touching geoms')."""
    solimp: tuple[float, float, float] = (0.95, 0.99, 0.001)
    """Stiffer than MuJoCo's default; cut penetration failures on mesh-heavy hands in a probe."""
    solref: tuple[float, float] = (0.008, 1.0)
    """Contact time constant and damping ratio; 2 x timestep is the stiffest stable choice (MuJoCo's default
    0.02 let force-limited fingers sink 5-20 mm into a held object)."""
    max_hull_vertices: int = 64
    """Cap on the vertices of every collision hull (MuJoCo's maxhullvert): a 642-vertex sphere costs ~3x more
    per step than its 64-vertex hull, which deviates by ~3 % of the radius."""
    object_mass: float = 0.1
    """kg; the inertia follows from the object's geometry."""
    object_density: float | None = None
    """kg/m^3; when set, the object's mass is this times its volume (the anchors' protocols)."""
    joint_damping: float = 0.15
    """N·m·s/rad; overrides the URDF's damping (e.g. barrett's 100)."""
    joint_armature: float = 0.01
    self_collision: bool = False
    """Simulate finger-finger contact. Off by default: the hold test checks self-penetration kinematically at
    the placed pose, and hand-object contact alone decides holding; off halves the cost per step."""
    kp: float = 8.0
    """Position actuator gain (N·m/rad)."""
    kv: float = 0.0
    """Position actuator damping (N·m·s/rad), inside the force limit (unlike ``joint_damping``)."""
    force_limit: float = 1.0
    """Actuator force limit (N·m; N for prismatic joints)."""
    urdf_effort: bool = False
    """Take each actuator's force limit from its joint's URDF ``effort`` where one is given (else
    ``force_limit``), as Isaac Gym does unless told otherwise."""
    hand_gravity: bool = False
    """Whether gravity (when a protocol turns it on) acts on the hand's links; off = MuJoCo gravcomp."""

    # --- strict protocol ----------------------------------------------------------------------------
    penetration_limit: float = 0.005
    """m; hand-object penetration at the placed pose beyond this fails (``penetration``)."""
    self_penetration_limit: float = 0.005
    """m; hand self-penetration at the placed pose beyond this fails (``self_collision``)."""
    preshape_open: float = 0.2
    """Fraction of each flex joint's range the pre-shape opens along its opening direction."""
    squeeze: float = 0.1
    """Fraction of the range the targets go past q along the closing direction."""
    hold_while_closing: bool = True
    """strict 2: hold the object still while the fingers close (as a table would), then release it and let
    it settle for ``release_time`` before the pulls. Free (strict 1), the first finger to arrive pushes the
    weightless object out of a grasp that holds once closed."""
    close_time: float = 0.3
    """s over which the targets ramp from the pre-shape to q + squeeze."""
    settle_time: float = 0.2
    """s held at the final targets before the pulls (with the object still held, if it is)."""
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
    """Degrees the object may turn relative to the hand during a pull; None: not checked (dro)."""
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

    # --- paper protocol -----------------------------------------------------------------------------
    paper_steps: int = 200
    """The authors' steps of 1/60 s (each two physics substeps)."""
    paper_gravity: tuple[float, float, float] = (0.0, -9.8, 0.0)
    """m/s^2 in the object frame: the authors' validator pulls along the world's -y with the object at the
    origin; our world is the object frame."""

    # --- dro protocol -------------------------------------------------------------------------------
    dro_open: float = 0.25
    """The start lies this far from q toward the opening limits."""
    dro_close: float = 0.15
    """The target lies this far from q toward the closing limits."""
    dro_close_steps: int = 100
    """DRO steps of 0.01 s to close."""
    dro_step: float = 0.01

    @property
    def solimp5(self) -> list[float]:
        """MuJoCo's five-number solimp (the last two, midpoint and power, at their defaults)."""
        return [*self.solimp, 0.5, 2.0]


def protocol_config(base: SimConfig, protocol: str, hand_name: str = "") -> SimConfig:
    """The settings of ``protocol`` for the hand named ``hand_name``, derived from ``base`` (the strict ones).

    The mapping from the anchors' Isaac Gym settings (``docs/design.md``):

    * Isaac's drive is a PD torque ``k (q* - q) - c q'`` clamped to the effort limit as a whole: MuJoCo's
      position actuator with ``kp = k`` and ``kv = c`` and that force range (no passive joint damping). The
      limit is 100 where the authors set it, and the URDF's ``effort`` for DRO (Isaac's default; 100 where
      a URDF gives none).
    * PhysX steps are implicit and rigid; MuJoCo's soft contacts need ``solref >= 2 dt`` and its explicit
      actuator stiffness ``dt sqrt(kp / I) < 2``. So the authors' 1/60 s with 2 substeps runs at 1/120 s,
      and DRO's 0.01 s at 0.002 s (5 substeps), with the anchors' step counts in their own time.
    * PhysX has no torsional or rolling friction: condim 3, friction (mu, 0, 0); MuJoCo takes the larger of
      two geoms' coefficients, so one number for hand and object is theirs. PhysX's friction sticks below
      its cone; MuJoCo's soft friction lets a loaded object creep, so both run the noslip solver (10
      iterations; 5 or 20 change a hand's pass rate by at most one grasp in 80 on a probe).
    * Density times the object's volume gives its mass; the hand's base is fixed (mocap weld), and for
      ``paper`` gravity leaves the hand (gravcomp), as in their validator.
    """
    if protocol == "strict":
        return replace(base, protocol="strict")
    if protocol == "paper":
        dt = 1.0 / 120.0
        return replace(
            base,
            protocol="paper",
            timestep=dt,
            solref=(max(base.solref[0], 2 * dt), 1.0),
            condim=3,
            friction=(7.0, 0.0, 0.0),
            noslip_iterations=base.anchor_noslip_iterations,
            object_density=15.0,
            kp=10.0 if "shadow" in hand_name.lower() else 20.0,
            kv=0.1,
            joint_damping=0.0,
            force_limit=100.0,
            hand_gravity=False,
        )
    if protocol == "dro":
        dt = 0.002
        return replace(
            base,
            protocol="dro",
            timestep=dt,
            solref=(max(base.solref[0], 2 * dt), 1.0),
            condim=3,
            friction=(3.0, 0.0, 0.0),
            noslip_iterations=base.anchor_noslip_iterations,
            object_density=500.0,
            kp=1000.0,
            kv=200.0,
            joint_damping=0.0,
            force_limit=100.0,
            urdf_effort=True,
            pull_accel=0.5,
            pull_time=1.0,
            max_translation=0.02,
            max_rotation_deg=None,
        )
    raise ConfigError(f"unknown hold-test protocol {protocol!r}", fix=f"choose one of {', '.join(PROTOCOLS)}")
