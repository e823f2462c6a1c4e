"""Hand and object loading for the GUI: the dropdown choices, and what a choice, a typed path or an upload
means, all through :mod:`machagrasp.hand` and the one object resolver
(:func:`machagrasp.objects.resolve_object`)."""

from __future__ import annotations

from pathlib import Path

from machagrasp.hand import HandConfig, HandModel, bundled_hands, load_hand
from machagrasp.objects import (
    ObjectModel,
    list_demo_objects,
    load_object_bytes,
    procedural,
    procedural_id,
    resolve_object,
)

from ._access import PathPolicy, confine_hand_meshes, confine_urdf_meshes, inside
from ._archive import ArchiveLimits, unpack_hand_archive
from ._state import HandOrigin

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


def load_object_spec(spec: str | Path, seed: int = 0, *, policy: PathPolicy | None = None) -> ObjectModel:
    """The object ``spec`` names: a ``procedural/<family>`` entry (with ``seed``), or anything
    :func:`~machagrasp.objects.resolve_object` takes (a mesh path, a demo name, an object id). With a
    ``policy`` (a visitor's choice), paths are checked first.
    Raises :class:`~machagrasp.errors.ObjectError`, :class:`~machagrasp.errors.PathNotAllowedError`."""
    text = str(spec)
    if is_procedural_choice(text):
        return resolve_object(procedural_id(text[len(PROCEDURAL_CHOICE) :], int(seed)))
    if policy is None:
        return resolve_object(spec)
    return resolve_object(policy.object_spec(text), root=policy.root)


# Hands ----------------------------------------------------------------------------------------------
def origin_of(hand: HandModel, spec: str | Path) -> HandOrigin:
    """Where a hand loaded from ``spec`` (a bundled name or a URDF path) came from."""
    path = Path(hand.source)
    bundled = {p.resolve(): n for n, p in bundled_hands().items()}
    if path.resolve() in bundled:
        return HandOrigin("bundled", bundled[path.resolve()], path)
    return HandOrigin("path", str(spec), path)


def load_hand_spec(spec: str | Path, *, policy: PathPolicy | None = None) -> tuple[HandModel, HandOrigin]:
    """A bundled hand or a URDF path; with a ``policy`` (a visitor's choice or typed path) the path and every
    mesh its URDF names are checked before they are read.
    Raises :class:`~machagrasp.errors.HandError`, :class:`~machagrasp.errors.PathNotAllowedError`."""
    hand = load_hand(spec if policy is None else policy.hand_urdf(str(spec)))
    if policy is not None:
        policy.check_hand(hand)
    return hand, origin_of(hand, spec)


def load_hand_upload(data: bytes, filename: str, limits: ArchiveLimits) -> tuple[HandModel, HandOrigin]:
    """A zipped hand (URDF + meshes, and a ``.hand.toml`` beside the URDF if the archive has one), unpacked into
    a private folder that its meshes must not leave. The folder is removed again on any error.
    Raises :class:`~machagrasp.errors.HandArchiveError` (:class:`~machagrasp.errors.UnsafeArchiveError`),
    :class:`~machagrasp.errors.PathNotAllowedError` and the URDF's own :class:`~machagrasp.errors.HandError`."""
    unpacked = unpack_hand_archive(data, filename, limits)
    try:
        root = unpacked.folder.resolve()
        confine_urdf_meshes(unpacked.urdf, root)
        hand = load_hand(unpacked.urdf)
        confine_hand_meshes(hand, root)
    except BaseException:
        unpacked.remove()
        raise
    return hand, HandOrigin("upload", unpacked.urdf_in_archive, unpacked.urdf, unpacked)


def reload_hand(origin: HandOrigin, config: HandConfig) -> HandModel:
    """The hand of ``origin`` again, with the overrides ``config`` instead of its ``.hand.toml``."""
    return load_hand(origin.urdf, config=config)


def overrides_file(origin: HandOrigin, policy: PathPolicy) -> Path | None:
    """Where "Save .hand.toml" writes for this hand: beside a URDF loaded from a path (that the policy still
    allows); ``None`` for a bundled hand (part of the project) or an upload (offered as a download)."""
    if origin.kind != "path" or not policy.enabled:
        return None
    if policy.root is not None and not inside(origin.urdf, policy.root):
        return None
    return origin.urdf


def load_upload(data: bytes, filename: str, max_upload_mb: float) -> ObjectModel:
    """An uploaded mesh, parsed in memory and size-limited. Raises :class:`~machagrasp.errors.ObjectError`."""
    return load_object_bytes(
        data, Path(filename).suffix or ".obj", name=Path(filename).name, max_bytes=int(max_upload_mb * 1e6)
    )
