"""Helpers shared by the tests: the bundled hands and the real third-party hands (skipped where absent):
``shared:<name>`` from ``../shared/assets/hands``, ``more:<name>`` from ``../shared/assets/more_hands``."""

from __future__ import annotations

from pathlib import Path

import pytest

from machagrasp.hand import bundled_hands, load_hand, more_hands, shared_hands

BUNDLED = sorted(bundled_hands())
SHARED = sorted(shared_hands())
MORE = sorted(more_hands())
ALL_HANDS = [f"bundled:{n}" for n in BUNDLED] + [f"shared:{n}" for n in SHARED] + [f"more:{n}" for n in MORE]
FIXTURES = Path(__file__).resolve().parent / "fixtures"


def hand_path(spec: str) -> Path:
    kind, name = spec.split(":", 1)
    table = {"bundled": bundled_hands, "shared": shared_hands, "more": more_hands}[kind]()
    if name not in table:
        pytest.skip(f"{spec} is not available")
    return table[name]


_cache: dict[str, object] = {}


def get_hand(spec: str):
    if spec not in _cache:
        _cache[spec] = load_hand(hand_path(spec))
    return _cache[spec]
