"""machagrasp._io and machagrasp.procs: the one atomic writer, JSON conversion, even subsampling, the pool."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from machagrasp._io import atomic_write, atomic_write_json, even_subsample, jsonable
from machagrasp.procs import map_unordered, peak_rss_mb


def test_atomic_write_keeps_the_old_file_when_writing_fails(tmp_path: Path) -> None:
    target = tmp_path / "deep" / "file.bin"
    atomic_write(target, lambda f: f.write(b"old"))
    assert target.read_bytes() == b"old"

    def broken(f):
        f.write(b"half")
        raise RuntimeError("disk full")

    with pytest.raises(RuntimeError):
        atomic_write(target, broken)
    assert target.read_bytes() == b"old"
    assert [p.name for p in target.parent.iterdir()] == ["file.bin"]  # no temporary left behind


@dataclasses.dataclass(frozen=True)
class _Cfg:
    path: Path = Path("/x/y")
    hands: tuple[str, ...] = ("a", "b")
    value: float = float("nan")


def test_jsonable_turns_dataclasses_paths_numpy_and_nan_into_plain_json(tmp_path: Path) -> None:
    obj = {"cfg": _Cfg(), 3: np.float32(1.5), "arr": np.arange(3), "inf": math.inf}
    plain = jsonable(obj)
    assert plain == {
        "cfg": {"path": "/x/y", "hands": ["a", "b"], "value": None},
        "3": 1.5,
        "arr": [0, 1, 2],
        "inf": None,
    }
    atomic_write_json(tmp_path / "o.json", obj)
    assert json.loads((tmp_path / "o.json").read_text()) == plain


def test_even_subsample_spreads_over_the_whole_range() -> None:
    idx = np.arange(100, 200)
    assert np.array_equal(even_subsample(idx, None), idx)
    assert np.array_equal(even_subsample(idx, 500), idx)
    picked = even_subsample(idx, 5)
    assert list(picked) == [100, 125, 150, 174, 199]
    assert picked[0] == 100 and picked[-1] == 199 and len(set(picked)) == 5
    assert len(even_subsample(idx, 0)) == 0


def _square(x: int) -> int:
    return x * x


@pytest.mark.parametrize("workers", [1, 2])
def test_map_unordered_runs_every_task_here_or_in_a_pool(workers: int) -> None:
    got = sorted(map_unordered(_square, range(7), workers, initializer=None))
    assert got == [x * x for x in range(7)]
    assert peak_rss_mb() > 10


def test_peak_rss_of_a_command_is_its_own_not_its_parents() -> None:
    """A command started from a large process reports its own peak (``ru_maxrss`` alone would carry the
    parent's across ``exec``: the viewer benchmark read 1.5 GB when run from the test suite)."""
    import subprocess
    import sys

    ballast = bytearray(300 * 1024 * 1024)  # 300 MB, touched so that it is resident
    ballast[::4096] = b"x" * len(ballast[::4096])
    code = "from machagrasp.procs import peak_rss_mb; print(peak_rss_mb())"
    child = float(
        subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    )
    assert peak_rss_mb() > 300
    assert 0 < child < peak_rss_mb() - 250, (child, peak_rss_mb())
    del ballast
