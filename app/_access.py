"""Which server-side files a visitor may make the viewer read.

On loopback the viewer is its user's own tool: typed paths work as on the command line. Beyond loopback
(``--host`` anything but ``127.0.0.1`` / ``localhost`` / ``::1``) every visitor on the network could name any
file the server can read, so typed paths are off unless ``--allow-paths DIR`` names the folder they must lie
in. With a folder (on loopback too) a path is resolved (symlinks followed) and must stay inside it, and so
must every mesh the URDF names, before anything is read. An uploaded hand is confined the same way to its
own private folder, whatever the host.

Refusals are :class:`~machagrasp.errors.PathNotAllowedError` and never say whether a file outside exists.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from machagrasp.errors import ConfigError, ObjectLoadError, PathNotAllowedError
from machagrasp.hand import (
    HandModel,
    bundled_hands,
    resolve_mesh_path,  # the parser's own rule, so the check cannot drift from it
)
from machagrasp.objects import MeshId, ProceduralId, is_object_id, list_demo_objects, parse_object_id
from machagrasp.objects import resolve_mesh_path as resolve_object_mesh_path

LOOPBACK_HOSTS = ("127.0.0.1", "localhost", "::1")
BLOCKED_FIX = "upload the file instead, or restart the viewer with --allow-paths DIR"


def is_loopback(host: str) -> bool:
    return host in LOOPBACK_HOSTS


def inside(path: Path, root: Path) -> bool:
    """Whether ``path``, resolved (symlinks followed), lies in the already resolved folder ``root``."""
    return path.resolve().is_relative_to(root)


@dataclass(frozen=True)
class PathPolicy:
    """Whether typed paths are allowed, and the folder they are confined to.

    Args:
        host: the interface the viewer serves on.
        root: the ``--allow-paths`` folder, resolved; ``None`` for none.
    """

    host: str
    root: Path | None

    @staticmethod
    def make(host: str, allow_paths: Path | None) -> PathPolicy:
        """The policy of ``--host`` and ``--allow-paths``. Raises :class:`ConfigError` for a folder that is not
        one."""
        if allow_paths is None:
            return PathPolicy(host, None)
        root = Path(allow_paths).expanduser().resolve()
        if not root.is_dir():
            raise ConfigError(f"--allow-paths {allow_paths} is not a folder", fix="name an existing folder")
        return PathPolicy(host, root)

    @property
    def enabled(self) -> bool:
        """Typed paths work: on loopback, or confined to ``root``."""
        return is_loopback(self.host) or self.root is not None

    def describe(self) -> str:
        """One line for the panels: where typed paths may point."""
        if self.root is not None:
            return f"paths inside {self.root}"
        if self.enabled:
            return "any path on the server (loopback only)"
        return "server-side paths are off (served beyond loopback): upload instead"

    def file(self, text: str, what: str) -> Path:
        """The file a typed ``text`` names, relative paths inside ``root``.

        Raises:
            PathNotAllowedError: paths are off, or the resolved path lies outside ``root``.
        """
        if not self.enabled:
            raise PathNotAllowedError(
                f"server-side paths are off: this viewer serves beyond loopback ({self.host})",
                fix=BLOCKED_FIX,
            )
        path = Path(text)
        if self.root is None:
            return path
        path = path if path.is_absolute() else self.root / path
        if not inside(path, self.root):
            raise PathNotAllowedError(
                f"{what} {text!r} is outside the folder the viewer may read",
                fix=f"give a path inside {self.root} (--allow-paths)",
            )
        return path.resolve()

    # Hands -------------------------------------------------------------------------------------------
    def hand_urdf(self, text: str) -> Path:
        """The URDF a bundled name or a typed path names, checked before anything is read (its meshes too).

        Raises:
            PathNotAllowedError: as :meth:`file`, or a mesh the URDF names lies outside ``root``.
        """
        bundled = bundled_hands()
        key = text[: -len(".urdf")] if text.endswith(".urdf") else text
        if "/" not in text and key in bundled:
            return bundled[key]
        path = self.file(text, "the URDF")
        if self.root is not None and path.is_file():
            confine_urdf_meshes(path, self.root)
        return path

    def check_hand(self, hand: HandModel) -> None:
        """After loading: every mesh of ``hand`` (collision and visual) lies inside ``root``."""
        if self.root is not None and not _is_bundled(hand):
            confine_hand_meshes(hand, self.root)

    # Objects -----------------------------------------------------------------------------------------
    def object_spec(self, text: str) -> str:
        """``text`` if it may be loaded: a demo name or a procedural id always; a mesh path or ``mesh:`` id
        only as :meth:`file` allows. Raises :class:`PathNotAllowedError`."""
        if is_object_id(text):
            parsed = parse_object_id(text)  # a malformed id is an ObjectError, as when loading it
            if isinstance(parsed, ProceduralId):
                return text
            if isinstance(parsed, MeshId):
                if "/" not in parsed.path and parsed.path in list_demo_objects():
                    return text
                self.file(str(self._mesh_id_path(parsed.path)), "the mesh")
            return text
        if "/" not in text and text in list_demo_objects():
            return text
        return str(self.file(text, "the mesh"))

    def _mesh_id_path(self, path: str) -> Path:
        """The file a ``mesh:`` id's path names. A ``$SHARED/`` path while the shared test data is absent
        names nothing: on loopback without ``root`` that is the loader's own error, otherwise it is refused as
        outside the folder (a confined viewer never reads it, whether or not the data is there)."""
        try:
            return resolve_object_mesh_path(path, self.root)
        except ObjectLoadError:
            if self.root is None:
                if self.enabled:
                    raise
                self.file(path, "the mesh")  # paths are off: that refusal
            raise PathNotAllowedError(
                f"the mesh {path!r} is outside the folder the viewer may read",
                fix=f"give a path inside {self.root} (--allow-paths)",
            ) from None


def _is_bundled(hand: HandModel) -> bool:
    return Path(hand.source).resolve() in {p.resolve() for p in bundled_hands().values()}


def confine_urdf_meshes(urdf: Path, root: Path) -> None:
    """Before loading: every ``<mesh filename>`` of ``urdf`` resolves (as the parser resolves it: the first
    existing candidate) to a file inside ``root``; a reference with no such file is refused like one outside.

    Raises:
        PathNotAllowedError: naming the reference, never what exists outside ``root``.
    """
    try:
        tree = ET.parse(urdf)
    except (ET.ParseError, OSError):
        return  # the parser reports it with its own typed error; nothing is read through it
    for mesh in tree.getroot().iter("mesh"):
        filename = mesh.get("filename")
        if not filename:
            continue
        found = next((c for c in resolve_mesh_path(filename, urdf.parent) if c.is_file()), None)
        if found is None or not inside(found, root):
            raise PathNotAllowedError(
                f"mesh {filename!r} must be a file inside the hand's folder",
                source=urdf.name,
                element="mesh",
                fix="ship every mesh inside the archive (or the --allow-paths folder), with relative paths",
            )


def confine_hand_meshes(hand: HandModel, root: Path) -> None:
    """After loading: every mesh path of ``hand``'s links lies inside ``root`` (the drawing reads visual
    meshes later). Raises :class:`PathNotAllowedError`."""
    for link in hand.links:
        for g in (*link.collisions, *link.visuals):
            if g.mesh_path is not None and not inside(g.mesh_path, root):
                raise PathNotAllowedError(
                    f"a mesh of link {link.name!r} lies outside the hand's folder",
                    source=Path(hand.source).name,
                    fix="ship every mesh inside the archive, with relative paths",
                )
