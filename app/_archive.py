"""An uploaded hand: a zip of URDF + meshes, unpacked into a private temporary folder.

The archive is read from memory (:mod:`zipfile` on the uploaded bytes) and checked before anything is
written: every member must land inside the folder (no absolute path, drive, ``..`` or link), the members and
their declared sizes must stay within the limits, and no member may be compressed so far that it looks like
a zip bomb. While unpacking, each member is streamed with a byte count, so a header that lies about its size
is caught too. The folder (``mkdtemp``: mode 0700) is removed when the hand is replaced or the viewer stops.

Errors: :class:`~machagrasp.errors.HandArchiveError` (not a zip, no URDF or several, too many files, too
large) and :class:`~machagrasp.errors.UnsafeArchiveError` (path traversal, links, zip bombs).
"""

from __future__ import annotations

import io
import shutil
import stat
import tempfile
import zipfile
import zlib
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from machagrasp.errors import HandArchiveError, UnsafeArchiveError

MAX_FILES = 2000
"""Members an archive may hold."""
BOMB_RATIO = 200.0
"""A member larger than :data:`BOMB_MIN_BYTES` compressed by more than this is refused as a zip bomb (a mesh
compresses far less; a run of zeros far more)."""
BOMB_MIN_BYTES = 2_000_000
CHUNK = 1 << 20
TEMP_PREFIX = "machagrasp-hand-"


@dataclass(frozen=True)
class ArchiveLimits:
    max_bytes: int
    """The archive itself (compressed)."""
    max_unpacked_bytes: int
    """All members together, unpacked."""
    max_files: int = MAX_FILES


@dataclass(frozen=True)
class UnpackedHand:
    """An archive unpacked into ``folder``; ``urdf`` is its one URDF."""

    name: str
    """The uploaded file's name."""
    folder: Path
    urdf: Path

    @property
    def urdf_in_archive(self) -> str:
        """The URDF's path inside the archive (for the exported snippet: where it lies once unzipped)."""
        return self.urdf.relative_to(self.folder).as_posix()

    def remove(self) -> None:
        shutil.rmtree(self.folder, ignore_errors=True)


def _member_path(info: zipfile.ZipInfo, source: str) -> PurePosixPath | None:
    """The member's safe relative path (``None`` for a directory entry). Raises :class:`UnsafeArchiveError`."""
    name = info.filename.replace("\\", "/")
    mode = info.external_attr >> 16
    if stat.S_ISLNK(mode):
        raise UnsafeArchiveError(
            f"member {info.filename!r} is a symbolic link", source=source, fix="zip the files themselves"
        )
    parts = PurePosixPath(name).parts
    if name.startswith("/") or (parts and ":" in parts[0]) or ".." in parts:
        raise UnsafeArchiveError(
            f"member {info.filename!r} would be written outside the archive's folder (path traversal)",
            source=source,
            fix="zip the hand's folder with relative paths only",
        )
    if info.is_dir() or name.endswith("/"):
        return None
    clean = [p for p in parts if p not in ("", ".")]
    return PurePosixPath(*clean) if clean else None


def _check_members(
    zf: zipfile.ZipFile, source: str, limits: ArchiveLimits
) -> list[tuple[zipfile.ZipInfo, PurePosixPath]]:
    """Every file member with its safe path, after the count, size, encryption and bomb checks."""
    infos = zf.infolist()
    if len(infos) > limits.max_files:
        raise HandArchiveError(
            f"the archive holds {len(infos)} members, more than {limits.max_files}", source=source
        )
    total = sum(i.file_size for i in infos)
    if total > limits.max_unpacked_bytes:
        raise UnsafeArchiveError(
            f"the archive unpacks to {total / 1e6:.0f} MB, more than the {limits.max_unpacked_bytes / 1e6:.0f} MB "
            "limit (a zip bomb?)",
            source=source,
            fix="simplify the meshes, or raise --max-unpacked-mb on the server",
        )
    out = []
    for info in infos:
        path = _member_path(info, source)
        if path is None:
            continue
        if info.flag_bits & 0x1:
            raise HandArchiveError(f"member {info.filename!r} is encrypted", source=source)
        ratio = info.file_size / max(info.compress_size, 1)
        if info.file_size > BOMB_MIN_BYTES and ratio > BOMB_RATIO:
            raise UnsafeArchiveError(
                f"member {info.filename!r} is compressed {ratio:.0f}x ({info.file_size / 1e6:.0f} MB): a zip bomb",
                source=source,
            )
        out.append((info, path))
    return out


def _find_urdf(paths: list[PurePosixPath], source: str) -> PurePosixPath:
    urdfs = [p for p in paths if p.suffix.lower() == ".urdf"]
    if not urdfs:
        raise HandArchiveError(
            "the archive holds no .urdf file", source=source, fix="zip the URDF with its meshes"
        )
    if len(urdfs) > 1:
        # A description package may hold several; the shallowest one is the hand when it alone is at its depth.
        depth = min(len(p.parts) for p in urdfs)
        top = [p for p in urdfs if len(p.parts) == depth]
        if len(top) > 1:
            names = ", ".join(sorted(str(p) for p in urdfs)[:5])
            raise HandArchiveError(
                f"the archive holds several URDF files ({names})",
                source=source,
                fix="zip one hand per archive",
            )
        return top[0]
    return urdfs[0]


def _extract(zf: zipfile.ZipFile, info: zipfile.ZipInfo, dest: Path, budget: list[int], source: str) -> None:
    """Stream one member to ``dest``, refusing more bytes than its header declares or the budget holds."""
    dest.parent.mkdir(parents=True, exist_ok=True)
    written = 0
    with zf.open(info) as src, open(dest, "xb") as out:
        while chunk := src.read(CHUNK):
            written += len(chunk)
            budget[0] -= len(chunk)
            if written > info.file_size or budget[0] < 0:
                raise UnsafeArchiveError(
                    f"member {info.filename!r} unpacks to more than its header says (a zip bomb?)",
                    source=source,
                )
            out.write(chunk)


def unpack_hand_archive(data: bytes, filename: str, limits: ArchiveLimits) -> UnpackedHand:
    """Check and unpack the zip ``data`` (uploaded as ``filename``) into a new private temporary folder.

    Raises:
        HandArchiveError: too large, not a zip, no URDF or several, too many members, encrypted.
        UnsafeArchiveError: path traversal, links, zip bombs.
    """
    if len(data) > limits.max_bytes:
        raise HandArchiveError(
            f"the archive is {len(data) / 1e6:.1f} MB, more than {limits.max_bytes / 1e6:g} MB",
            source=filename,
        )
    try:
        zf = zipfile.ZipFile(io.BytesIO(data))
    except (zipfile.BadZipFile, ValueError, OSError) as e:
        raise HandArchiveError(
            f"not a zip archive ({e})", source=filename, fix="zip the hand's folder (URDF + meshes)"
        ) from None
    with zf:
        members = _check_members(zf, filename, limits)
        rel_urdf = _find_urdf([p for _, p in members], filename)
        folder = Path(tempfile.mkdtemp(prefix=TEMP_PREFIX))
        budget = [limits.max_unpacked_bytes]
        try:
            for info, path in members:
                _extract(zf, info, folder.joinpath(*path.parts), budget, filename)
        except FileExistsError:
            shutil.rmtree(folder, ignore_errors=True)
            raise HandArchiveError("the archive names one file twice", source=filename) from None
        except (
            zipfile.BadZipFile,
            zipfile.LargeZipFile,
            zlib.error,
            NotImplementedError,
            OSError,
            EOFError,
            RuntimeError,
        ) as e:
            shutil.rmtree(folder, ignore_errors=True)
            raise HandArchiveError(f"cannot unpack the archive ({e})", source=filename) from None
        except BaseException:
            shutil.rmtree(folder, ignore_errors=True)
            raise
    return UnpackedHand(filename, folder, folder.joinpath(*rel_urdf.parts))
