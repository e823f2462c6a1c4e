"""Package versions recorded with every data set, checkpoint and evaluation, and the check on load.

A stored grasp means something only with the exact software that made it: a procedural mesh is rebuilt from
its id by trimesh / manifold3d / numpy / scipy, a convex decomposition comes from coacd, and the verdict
from mujoco (torch, for the network's predictions). :data:`VERDICT_PACKAGES` are those packages; a data set
made with other versions still loads, with a :class:`~machagrasp.errors.VersionDriftWarning` naming them.
"""

from __future__ import annotations

import platform
import warnings
from collections.abc import Mapping
from importlib import metadata
from pathlib import Path

VERDICT_PACKAGES: tuple[str, ...] = ("trimesh", "numpy", "scipy", "manifold3d", "coacd", "mujoco", "torch")
"""Distributions that can change a rebuilt mesh or a hold-test verdict."""


def _installed(distribution: str) -> str:
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return "not installed"


def package_versions() -> dict[str, str]:
    """``{"machagrasp": ..., <each of VERDICT_PACKAGES>: ..., "python": ...}`` for this environment."""
    from . import __version__

    versions = {"machagrasp": __version__}
    versions.update({name: _installed(name) for name in VERDICT_PACKAGES})
    versions["python"] = platform.python_version()
    return versions


def version_drift(recorded: Mapping[str, str]) -> dict[str, tuple[str, str]]:
    """``{package: (recorded, installed)}`` for each verdict package recorded with other versions.

    Local build tags are ignored (``2.13.0+cpu`` equals ``2.13.0``); a package the record lacks is not
    drift (older data sets recorded fewer packages).
    """
    now = package_versions()
    drift = {}
    for name in VERDICT_PACKAGES:
        if name not in recorded:
            continue
        if str(recorded[name]).split("+")[0] != now[name].split("+")[0]:
            drift[name] = (str(recorded[name]), now[name])
    return drift


def warn_on_version_drift(recorded: Mapping[str, str], source: str | Path) -> dict[str, tuple[str, str]]:
    """Warn (:class:`VersionDriftWarning`) when ``recorded`` differs from this environment; returns the drift."""
    from .errors import VersionDriftWarning

    drift = version_drift(recorded)
    if drift:
        what = ", ".join(f"{name} {old} (installed {new})" for name, (old, new) in drift.items())
        warnings.warn(
            f"{source}: made with {what}; rebuilt meshes and hold-test verdicts may differ. "
            "Install the locked versions (`make install`) or regenerate the data",
            VersionDriftWarning,
            stacklevel=3,
        )
    return drift
