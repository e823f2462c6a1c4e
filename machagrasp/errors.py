"""Typed errors. Every error MachaGrasp raises on bad input derives from :class:`MachaGraspError`.

Messages say *what* is wrong, *where* (file and element) and *what to do*; the CLI prints them without a
traceback. Catch ``MachaGraspError`` to handle all of them.
"""

from __future__ import annotations

from pathlib import Path


class MachaGraspError(Exception):
    """Base class of every error MachaGrasp raises on bad input or bad state."""

    def __init__(
        self,
        message: str,
        *,
        source: str | Path | None = None,
        element: str | None = None,
        fix: str | None = None,
    ) -> None:
        self.source = str(source) if source is not None else None
        self.element = element
        self.fix = fix
        parts = []
        if self.source:
            parts.append(f"{self.source}")
        if element:
            parts.append(f"[{element}]")
        head = " ".join(parts)
        text = f"{head}: {message}" if head else message
        if fix:
            text += f" -> {fix}"
        super().__init__(text)


# --- hands ------------------------------------------------------------------------------------------
class HandError(MachaGraspError):
    """A hand description (URDF or hand config) cannot be used."""


class URDFParseError(HandError):
    """The URDF is not well-formed XML, or an element misses a required attribute."""


class URDFStructureError(HandError):
    """The URDF's link/joint graph is not a single tree."""


class DuplicateNameError(URDFStructureError):
    """Two links or two joints share a name."""


class MultipleRootsError(URDFStructureError):
    """More than one link has no parent joint."""


class NoMovableJointError(HandError):
    """The hand has no independent movable joint, so there is nothing to predict."""


class NonFiniteValueError(HandError):
    """A number in the URDF is NaN or infinite."""


class MissingMeshError(HandError):
    """A mesh referenced by the URDF cannot be found or read."""


class MeshUnitsError(HandError):
    """A hand mesh is far too large for metres: almost surely millimetres without a scale."""


class HandConfigError(HandError):
    """A per-hand config file is malformed or names joints/links the hand does not have."""


class UnknownHandError(HandError):
    """A hand name is neither a file nor a bundled hand."""


class HandArchiveError(HandError):
    """An uploaded hand archive (a zip of URDF + meshes) is not usable: not a zip, no URDF or several, too
    many files, or larger than the limits."""


class UnsafeArchiveError(HandArchiveError):
    """A hand archive would write outside itself (an absolute path, ``..``, a link) or unpacks to far more
    than it weighs (a zip bomb)."""


# --- objects ----------------------------------------------------------------------------------------
class ObjectError(MachaGraspError):
    """An object mesh cannot be used."""


class ObjectLoadError(ObjectError):
    """The object file is missing, unreadable, empty or of an unknown format."""


class ObjectScaleError(ObjectError):
    """The object is larger than 1 m (probably millimetres) or degenerate in size."""


# --- simulation, data, models -----------------------------------------------------------------------
class SimulationError(MachaGraspError):
    """The MuJoCo scene cannot be built or simulated."""


class DataError(MachaGraspError):
    """A data set directory is missing, incomplete or of another schema version."""


class CheckpointError(MachaGraspError):
    """A checkpoint is missing, corrupt, or belongs to another model or architecture."""


class ConfigError(MachaGraspError):
    """A run configuration is inconsistent."""


class ClusterError(MachaGraspError):
    """A Ray cluster (``--ray auto|ADDRESS``) cannot be reached or used."""


class ArrayShapeError(MachaGraspError, ValueError):
    """An array handed to a public API has the wrong shape (e.g. a joint vector whose length is not the hand's
    DoF count). Also a ``ValueError``, what Python code expects for a bad argument."""


class PathNotAllowedError(MachaGraspError):
    """A server-side path is refused: the viewer serves beyond loopback without ``--allow-paths``, or the path
    (or a mesh a URDF names) lies outside the folder that ``--allow-paths`` confines them to."""


class UploadTooLargeError(MachaGraspError):
    """An upload is larger than the server accepts (refused before it is buffered)."""


class NoProposalError(SimulationError):
    """Too few collision-free wrist proposals for a hand and object; the message names the likely cause (the
    palm's body in front of the palm surface, reversed closing directions, an object wider than the hand
    opens) and the ``.hand.toml`` key or option that fixes it."""


class AdaptError(MachaGraspError):
    """``machagrasp adapt`` cannot go on with its run folder or its few-shot data."""


class AdaptFolderError(AdaptError):
    """The adapt run folder holds a run whose finished stages used other options (or an unreadable record)."""


class TooFewGraspsError(AdaptError):
    """The few-shot synthesis found too few stable grasps of the hand to fine-tune on."""


# --- warnings ---------------------------------------------------------------------------------------
class VersionDriftWarning(UserWarning):
    """Stored data (a data set, a checkpoint) was made with other versions of a mesh- or verdict-making package."""
