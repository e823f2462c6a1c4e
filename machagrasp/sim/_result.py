"""What a hold test returns: :class:`HoldResult`, and the recorded :class:`Frame` s for playback."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._config import PROTOCOL_VERSIONS, PaperConfig, Protocol, ProtocolConfig

DIRECTIONS = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.float64)
"""(6, 3) the pull directions, in the object frame."""
DIRECTION_NAMES = ("+x", "-x", "+y", "-y", "+z", "-z")
DRO_PUSH_ORDER = (0, 2, 4, 1, 3, 5)
"""DRO's push sequence +x, +y, +z, -x, -y, -z, as indices into :data:`DIRECTIONS`."""


@dataclass(frozen=True)
class Frame:
    """One recorded instant, for playback."""

    phase: str
    """``close``, ``release``, a pull direction such as ``+x``, or ``gravity`` (paper)."""
    time: float
    object_pos: np.ndarray
    """(3,) object position in the object (world) frame."""
    object_quat: np.ndarray
    """(4,) wxyz."""
    wrist_pos: np.ndarray
    wrist_quat: np.ndarray
    q: np.ndarray
    """(D,) the hand's independent joints."""


@dataclass(frozen=True)
class HoldResult:
    success: bool
    reason: str
    """``ok``, ``penetration``, ``self_collision``, ``no_contact``, ``slip`` (moved while touching), ``dropped``
    (moved and lost contact), ``unstable`` (the simulation diverged)."""
    protocol: Protocol
    translation: np.ndarray
    """(6,) per direction (+x -x +y -y +z -z): strict, the max object translation (m) relative to the palm
    during that pull, NaN where it did not run; dro, the object's distance (m) from where the pushes began
    at the end of that push (they run in :data:`DRO_PUSH_ORDER`; the last one is the verdict); paper, one
    entry, the object's displacement."""
    rotation_deg: np.ndarray
    """(6,) max object rotation (degrees) per direction (NaN where not run or not measured)."""
    penetration: float
    """m, max hand-object penetration at the placed pose."""
    self_penetration: float
    contact_count: int
    """Hand-object contacts after closing (strict, dro) or at the end (paper)."""
    settled_q: np.ndarray | None = None
    """(D,) the joints after closing and settling."""
    steps: int = 0
    """Physics steps simulated."""
    failed_direction: str | None = None
    """The pull (or ``release``) in which a limit was crossed."""
    trajectory: tuple[Frame, ...] = field(default=(), repr=False)
    protocol_version: int = -1
    """:data:`~machagrasp.sim.PROTOCOL_VERSIONS` of ``protocol`` when the test ran (set automatically)."""

    def __post_init__(self) -> None:
        if self.protocol_version < 0:
            object.__setattr__(self, "protocol_version", PROTOCOL_VERSIONS[self.protocol])


@dataclass(frozen=True)
class Placement:
    """The kinematic placement every protocol starts from."""

    penetration: float
    """m, max hand-object penetration."""
    self_penetration: float
    """m, max hand self-penetration."""

    def failed(
        self, protocol: Protocol, reason: str, n: int = 6, *, contacts: int = 0, steps: int = 0, **kw
    ) -> HoldResult:
        """A failure before (or without) any pull: NaN motions."""
        return HoldResult(
            False,
            reason,
            protocol,
            np.full(n, np.nan),
            np.full(n, np.nan),
            self.penetration,
            self.self_penetration,
            contacts,
            steps=steps,
            **kw,
        )


def hold_margin(result: HoldResult, config: ProtocolConfig) -> float:
    """How much of the motion limits a passed test left: ``1 - max over the pulls of max(translation /
    max_translation, rotation / max_rotation_deg)`` (1: the object did not move, 0: at the limits); NaN for a
    failed test, and under ``paper``, which has no motion limits. ``config``: the settings the test ran with
    (:meth:`~machagrasp.sim.HoldTester.config_for`)."""
    if not result.success or isinstance(config, PaperConfig):
        return float("nan")
    worst = float(np.nanmax(result.translation)) / config.max_translation
    if config.max_rotation_deg is not None:
        worst = max(worst, float(np.nanmax(result.rotation_deg)) / config.max_rotation_deg)
    return 1.0 - worst
