"""Compare two behaviour snapshots made by ``run.sh``: every hold-test field, every prediction, every
evaluation figure (timings aside) and every regenerated shard, array by array (all but the shard's own
wall and CPU seconds, bit for bit).

    python research/behaviour_check/compare.py OUT_A OUT_B      # exit 1 and a list of differences
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

TIMING = ("seconds", "created", "versions", "machine", "path", "source", "data", "test_data", "command")


def _strip(x, key: str = ""):
    """Drop timings and paths (which differ between checkouts and runs)."""
    if isinstance(x, dict):
        return {k: _strip(v, k) for k, v in x.items() if not any(t in k for t in TIMING)}
    if isinstance(x, list):
        return [_strip(v, key) for v in x]
    return x


def _diff(a, b, where: str, out: list[str]) -> None:
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                out.append(f"{where}.{k}: only in {'B' if k not in a else 'A'}")
            else:
                _diff(a[k], b[k], f"{where}.{k}", out)
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _diff(x, y, f"{where}[{i}]", out)
    elif a != b and not (a != a and b != b):  # NaN equals NaN here
        out.append(f"{where}: {str(a)[:80]} != {str(b)[:80]}")


def main(a: Path, b: Path) -> int:
    out: list[str] = []
    for name in sorted({p.name for p in a.glob("*.json")} | {p.name for p in b.glob("*.json")}):
        if not (a / name).exists() or not (b / name).exists():
            out.append(f"{name}: missing on one side")
            continue
        _diff(
            _strip(json.loads((a / name).read_text())), _strip(json.loads((b / name).read_text())), name, out
        )
    shards = sorted({p.relative_to(a) for p in a.glob("synth_*/shards/*.npz")})
    for rel in shards:
        if not (b / rel).exists():
            out.append(f"{rel}: missing in B")
            continue
        with np.load(a / rel) as x, np.load(b / rel) as y:
            keys = (set(x.files) | set(y.files)) - {"seconds"}
            bad = sorted(
                k
                for k in keys
                if k not in x.files
                or k not in y.files
                or not np.array_equal(x[k], y[k], equal_nan=x[k].dtype.kind == "f")
            )
        if bad:
            out.append(f"{rel}: {', '.join(bad)} differ")
    print(
        "\n".join(out[:200]) or f"identical: {len(list(a.glob('*.json')))} JSON files, {len(shards)} shards"
    )
    return 1 if out else 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]), Path(sys.argv[2])))
