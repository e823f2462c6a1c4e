"""Hand and object loading for the GUI: the dropdown choices, and what a choice, a typed path or an upload
means, all through :mod:`machagrasp.hand` and the one object resolver
(:func:`machagrasp.objects.resolve_object`)."""

from __future__ import annotations

from pathlib import Path

from machagrasp.hand import HandModel, bundled_hands
from machagrasp.objects import (
    ObjectModel,
    list_demo_objects,
    load_object_bytes,
    procedural,
    procedural_id,
    resolve_object,
)

PROCEDURAL_CHOICE = "procedural/"
"""Dropdown entries ``procedural/<family>``: that family at the "Procedural seed" number."""


def hand_choices() -> list[str]:
    """The bundled hands, sorted."""
    return sorted(bundled_hands())


def hand_choice(hand: HandModel, spec: str) -> str:
    """The dropdown entry showing ``hand`` (loaded from ``spec``): its bundled name, else ``spec``."""
    return hand.name if hand.name in bundled_hands() else spec


def object_choices() -> list[str]:
    """The demo objects, then one ``procedural/<family>`` entry per procedural family."""
    return [*list_demo_objects(), *(PROCEDURAL_CHOICE + f for f in procedural.FAMILIES)]


def object_choice(obj: ObjectModel, spec: str) -> str:
    """The dropdown entry showing ``obj`` (loaded from ``spec``): its demo name, else ``spec``."""
    return obj.name if obj.name in list_demo_objects() else spec


def is_procedural_choice(spec: str) -> bool:
    """Whether ``spec`` is a ``procedural/<family>`` entry (the seed box then picks the object)."""
    return spec.startswith(PROCEDURAL_CHOICE)


def load_object_spec(spec: str | Path, seed: int = 0) -> ObjectModel:
    """The object ``spec`` names: a ``procedural/<family>`` entry (with ``seed``), or anything
    :func:`~machagrasp.objects.resolve_object` takes (a mesh path, a demo name, an object id).
    Raises :class:`~machagrasp.errors.ObjectError`."""
    text = str(spec)
    if is_procedural_choice(text):
        return resolve_object(procedural_id(text[len(PROCEDURAL_CHOICE) :], int(seed)))
    return resolve_object(spec)


def load_upload(data: bytes, filename: str, max_upload_mb: float) -> ObjectModel:
    """An uploaded mesh, parsed in memory and size-limited. Raises :class:`~machagrasp.errors.ObjectError`."""
    return load_object_bytes(
        data, Path(filename).suffix or ".obj", name=Path(filename).name, max_bytes=int(max_upload_mb * 1e6)
    )
