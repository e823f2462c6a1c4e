"""Issue 11: write procedural hands (no jaws: their 1 N prismatic limit holds nothing) as URDF files for a
multi-embodiment training set.

    python tools/v2/multi_hands.py OUT_DIR N [SEED]     # prints the written paths
"""

from __future__ import annotations

import sys
from pathlib import Path

from machagrasp.hand import load_hand_from_string
from machagrasp.hand.procedural import generate_hand


def main(out: Path, n: int, seed: int) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    paths: list[Path] = []
    i = 0
    while len(paths) < n:
        ph = generate_hand(seed * 1_000_000 + i)
        i += 1
        if ph.layout == "jaw":
            continue
        load_hand_from_string(ph.urdf, source=f"{ph.name}.urdf")  # loads, or raises a typed error
        path = out / f"{ph.name}.urdf"
        path.write_text(ph.urdf)
        paths.append(path)
    return paths


if __name__ == "__main__":
    for p in main(Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) > 3 else 7):
        print(p)
