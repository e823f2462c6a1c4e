"""How a network's amplitudes become the returned articulation: :class:`DecodeMode`."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["DecodeMode"]


@dataclass(frozen=True)
class DecodeMode:
    """How amplitudes become the returned q: an opening margin, then optionally the contact refinement."""

    margin: float = 0.0
    """Fraction of each flex joint's range the decoded q is opened by."""
    refine: bool = False
    min_depth: float = 0.0
    """m, refinement only: a finger closes until an object point lies this deep in one of its links..."""
    tolerance: float = 0.002
    """m: ...and opens while one lies deeper than this."""
    max_close: float = 0.4
    """Fraction of its range a finger may close past its start (the closing budget)."""
    per_joint: bool = False
    """Refinement only: decide each flex joint on its own, so distal joints keep curling after a proximal
    link touches (the curl decode, :attr:`~machagrasp.refine.RefineConfig.per_joint`)."""

    @property
    def label(self) -> str:
        if self.refine:
            budget = "" if self.max_close == 0.4 else f", budget {self.max_close:g}"
            kind = "curl" if self.per_joint else "refine"
            return f"{kind} {self.min_depth * 1000:g}-{self.tolerance * 1000:g} mm{budget}"
        return f"margin {self.margin:g}"
