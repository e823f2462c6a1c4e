"""Optional per-hand config file (TOML), next to the URDF as ``<urdf stem>.hand.toml``.

Every key is optional::

    palm_link = "palm"                       # override the automatic palm (the link of the fingers'
                                             # rigid base body nearest where they attach)
    fingertips = ["ffdistal", "thdistal"]    # override the automatic fingertips (distal links)
    lock = { WRJ1 = 0.0, WRJ2 = 0.0 }        # joints held at a value: they become fixed, not DoF
    approach_axis = [0.0, -0.5, 0.87]        # override the approach axis (wrist frame, any length):
                                             # the direction from the palm towards a grasped object
    [closing]                                # override a closing sign: +1 closes towards the upper
    LFJ1 = 1                                 # limit, -1 towards the lower, 0 = spread (held)

The automatic rules stay the check: ``machagrasp hand inspect`` shows where a config overrides them, and
lists the warnings of the analysis (each names the key above that settles it).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import HandConfigError


@dataclass(frozen=True)
class HandConfig:
    palm_link: str | None = None
    fingertips: tuple[str, ...] | None = None
    lock: dict[str, float] = field(default_factory=dict)
    closing: dict[str, int] = field(default_factory=dict)
    source: str | None = None
    approach_axis: tuple[float, float, float] | None = None
    """The approach direction in the wrist frame (not necessarily unit length)."""

    @staticmethod
    def from_dict(data: dict[str, Any], source: str = "<dict>") -> HandConfig:
        known = {"palm_link", "fingertips", "lock", "closing", "approach_axis"}
        unknown = set(data) - known
        if unknown:
            raise HandConfigError(
                f"unknown keys {sorted(unknown)}", source=source, fix=f"use only {sorted(known)}"
            )
        palm = data.get("palm_link")
        if palm is not None and not isinstance(palm, str):
            raise HandConfigError("palm_link must be a link name", source=source, element="palm_link")
        tips = data.get("fingertips")
        if tips is not None and (
            not isinstance(tips, list) or not all(isinstance(t, str) for t in tips) or not tips
        ):
            raise HandConfigError(
                "fingertips must be a non-empty list of link names", source=source, element="fingertips"
            )
        lock = data.get("lock", {})
        if not isinstance(lock, dict) or not all(isinstance(v, int | float) for v in lock.values()):
            raise HandConfigError("lock must map joint names to numbers", source=source, element="lock")
        closing = data.get("closing", {})
        if not isinstance(closing, dict) or not all(v in (-1, 0, 1) for v in closing.values()):
            raise HandConfigError(
                "closing must map joint names to -1, 0 or +1", source=source, element="closing"
            )
        return HandConfig(
            palm,
            tuple(tips) if tips else None,
            {k: float(v) for k, v in lock.items()},
            {k: int(v) for k, v in closing.items()},
            source,
            _approach_axis(data.get("approach_axis"), source),
        )

    @staticmethod
    def load(path: Path) -> HandConfig:
        try:
            data = tomllib.loads(path.read_text())
        except (OSError, UnicodeDecodeError) as e:
            raise HandConfigError(f"cannot read hand config ({e})", source=path) from None
        except tomllib.TOMLDecodeError as e:
            raise HandConfigError(f"not valid TOML ({e})", source=path, fix="fix the TOML syntax") from None
        return HandConfig.from_dict(data, str(path))


def _approach_axis(value: Any, source: str) -> tuple[float, float, float] | None:
    """The ``approach_axis`` entry: three finite numbers, not all zero (or absent)."""
    if value is None:
        return None
    ok = (
        isinstance(value, list)
        and len(value) == 3
        and all(isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) for v in value)
    )
    if not ok or math.hypot(*value) < 1e-9:
        raise HandConfigError(
            f"approach_axis must be three finite numbers, not all zero, got {value!r}",
            source=source,
            element="approach_axis",
            fix="write the direction from the palm towards a grasped object in the wrist frame, e.g. "
            "approach_axis = [0.0, 0.0, 1.0]",
        )
    x, y, z = (float(v) for v in value)
    return (x, y, z)


def config_path_for(urdf_path: Path) -> Path:
    return urdf_path.with_name(urdf_path.stem + ".hand.toml")
