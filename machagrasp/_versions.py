"""Package versions recorded with every data set, checkpoint and evaluation."""

from __future__ import annotations

import platform


def package_versions() -> dict[str, str]:
    import mujoco
    import numpy as np
    import torch
    import trimesh

    from . import __version__

    return {
        "machagrasp": __version__,
        "mujoco": mujoco.__version__,
        "torch": torch.__version__,
        "trimesh": trimesh.__version__,
        "numpy": np.__version__,
        "python": platform.python_version(),
    }
