"""Small helpers every layer shares: atomic file writes and plain-JSON conversion.

Each exists once, here; nothing in this module imports the rest of MachaGrasp.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

import numpy as np


def atomic_write(path: str | Path, write: Callable[[IO[bytes]], object]) -> None:
    """Write ``path`` through ``write(file)`` into a temporary file beside it, fsync, then rename it into
    place: readers (and a crash) see either the old file or the whole new one, never half of one."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_text(path: str | Path, text: str) -> None:
    """:func:`atomic_write` of a UTF-8 string."""
    atomic_write(path, lambda f: f.write(text.encode()))


def atomic_write_json(path: str | Path, obj: Any, *, indent: int | None = 2) -> None:
    """:func:`atomic_write` of ``jsonable(obj)`` as JSON."""
    atomic_write_text(path, json.dumps(jsonable(obj), indent=indent) + "\n")


def jsonable(x: Any) -> Any:
    """``x`` as plain JSON values: dataclasses and mappings become dicts (string keys), tuples lists, paths
    strings, numpy scalars and arrays Python numbers and lists, and NaN / inf ``None``."""
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        return {f.name: jsonable(getattr(x, f.name)) for f in dataclasses.fields(x)}
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [jsonable(v) for v in x]
    if isinstance(x, Path):
        return str(x)
    if isinstance(x, np.ndarray):
        return jsonable(x.tolist())
    if isinstance(x, np.generic):
        return jsonable(x.item())
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def even_subsample(idx: np.ndarray, limit: int | None) -> np.ndarray:
    """At most ``limit`` entries of ``idx`` spread evenly over it, first and last included (all if None)."""
    idx = np.asarray(idx)
    if limit is None or len(idx) <= limit:
        return idx
    if limit <= 0:
        return idx[:0]
    return idx[np.linspace(0, len(idx) - 1, limit).round().astype(int)]
