"""Every setting of the MuJoCo scene and the hold test, in one frozen dataclass (DESIGN.md, hold test)."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

Protocol = Literal["strict", "paper"]


@dataclass(frozen=True)
class SimConfig:
    """Physics and protocol settings. The defaults are the project's ``strict`` hold test."""

    protocol: Protocol = "strict"
    """``strict``: penetration check, pre-shape + squeeze, six 1 g pulls. ``paper``: the seed paper's lenient
    check (one gravity direction, 200 steps of 1/60 s, success = contact remains)."""

    # --- physics ------------------------------------------------------------------------------------
    timestep: float = 0.004
    """Seconds per step; 0.004 agreed with 0.002 on 97-99 % of verdicts in a probe at half the cost."""
    impratio: float = 10.0
    condim: int = 4
    friction: tuple[float, float, float] = (1.0, 0.02, 0.0001)
    """Sliding, torsional, rolling."""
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
    joint_damping: float = 0.15
    """Overrides the URDF's damping (e.g. barrett's 100)."""
    joint_armature: float = 0.01
    self_collision: bool = False
    """Simulate finger-finger contact. Off by default: the hold test checks self-penetration kinematically at
    the placed pose, and hand-object contact alone decides holding; off halves the cost per step."""
    kp: float = 8.0
    """Position actuator gain (N·m/rad)."""
    force_limit: float = 1.0
    """Actuator force limit (N·m; N for prismatic joints)."""

    # --- strict protocol ----------------------------------------------------------------------------
    penetration_limit: float = 0.005
    """m; hand-object penetration at the placed pose beyond this fails (``penetration``)."""
    self_penetration_limit: float = 0.005
    """m; hand self-penetration at the placed pose beyond this fails (``self_collision``)."""
    preshape_open: float = 0.2
    """Fraction of each flex joint's range the pre-shape opens along its opening direction."""
    squeeze: float = 0.1
    """Fraction of the range the targets go past q along the closing direction."""
    close_time: float = 0.3
    """s over which the targets ramp from the pre-shape to q + squeeze."""
    settle_time: float = 0.2
    """s held at the final targets before the pulls."""
    pull_time: float = 1.0
    """s each of the six 1 g pulls lasts."""
    pull_accel: float = 9.81
    """m/s^2: the pull is object_mass times this."""
    max_translation: float = 0.02
    """m the object may move relative to the hand during a pull."""
    max_rotation_deg: float = 15.0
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
    paper_dt: float = 1.0 / 60.0

    @property
    def solimp5(self) -> list[float]:
        """MuJoCo's five-number solimp (the last two, midpoint and power, at their defaults)."""
        return [*self.solimp, 0.5, 2.0]

    def with_protocol(self, protocol: Protocol) -> SimConfig:
        return replace(self, protocol=protocol)
