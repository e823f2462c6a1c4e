"""Helpers shared by the tests: the bundled hands and the real third-party hands (skipped where absent)."""

from __future__ import annotations

from pathlib import Path

import pytest

from machagrasp.hand import bundled_hands, load_hand, shared_hands

BUNDLED = sorted(bundled_hands())
SHARED = sorted(shared_hands())
ALL_HANDS = [f"bundled:{n}" for n in BUNDLED] + [f"shared:{n}" for n in SHARED]


def hand_path(spec: str) -> Path:
    kind, name = spec.split(":", 1)
    table = bundled_hands() if kind == "bundled" else shared_hands()
    if name not in table:
        pytest.skip(f"{spec} is not available")
    return table[name]


_cache: dict[str, object] = {}


def get_hand(spec: str):
    if spec not in _cache:
        _cache[spec] = load_hand(hand_path(spec))
    return _cache[spec]
