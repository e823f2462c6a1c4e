"""Write the bundled demo objects (``static_assets/objects/*.obj``) from the procedural generator.

Run again after changing a procedural family: ``python -m machagrasp.objects._make_demo_objects``. The files
are in metres, in the object frame (centred on the surface centroid), with 6 decimals (1 micrometre).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from ._demo import demo_objects_dir
from .procedural import generate

DEMO_OBJECTS: dict[str, tuple[str, int]] = {
    "mug": ("mug", 0),
    "bottle": ("bottle", 0),
    "box": ("box", 1),
    "torus": ("torus", 0),
    "lshape": ("lshape", 0),
}
"""Demo name -> (procedural family, seed)."""


def write_obj(path: Path, vertices: np.ndarray, faces: np.ndarray, comment: str) -> None:
    """Plain Wavefront OBJ: ``v x y z`` lines with 6 decimals, then 1-based ``f a b c`` lines."""
    lines = [f"# {comment}", "# units: metres"]
    lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in np.asarray(vertices, dtype=np.float64)]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in np.asarray(faces, dtype=np.int64)]
    path.write_text("\n".join(lines) + "\n")


def main(out_dir: Path | None = None) -> list[Path]:
    """Write every demo object into ``out_dir`` (default ``static_assets/objects``); returns the paths."""
    folder = out_dir or demo_objects_dir()
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, (family, seed) in DEMO_OBJECTS.items():
        obj = generate(family, seed)
        path = folder / f"{name}.obj"
        write_obj(
            path,
            obj.mesh.vertices,
            obj.mesh.faces,
            f"MachaGrasp demo object '{name}': procedural:{family}:{seed} (made by the MachaGrasp project)",
        )
        written.append(path)
        print(f"{path}: {len(obj.mesh.faces)} faces, extent {np.round(obj.extent * 100, 1)} cm")
    return written


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else None)
