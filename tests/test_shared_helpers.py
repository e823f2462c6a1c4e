"""machagrasp._io, machagrasp.procs and machagrasp.paths: the one atomic writer, JSON conversion, even
subsampling, the pool (and no Ray without ``--ray``), the files packed for cluster workers."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import pickle
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from machagrasp._io import atomic_write, atomic_write_json, even_subsample, jsonable
from machagrasp.procs import map_on_nodes, map_unordered, peak_rss_mb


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


@pytest.mark.parametrize("workers", [1, 2])
def test_map_on_nodes_names_this_host_for_local_work(workers: int) -> None:
    import socket

    got = sorted(map_on_nodes(_square, range(3), workers, initializer=None))
    assert got == [(socket.gethostname(), x * x) for x in range(3)]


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


REPO = Path(__file__).resolve().parent.parent


def _run_python(code: str, **env: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        cwd=REPO,
        env={**os.environ, **env},
        timeout=300,
    )


def test_help_predict_and_the_parallel_jobs_import_no_ray() -> None:
    """``machagrasp --help``, a prediction, and every module whose jobs have a Ray backend load no Ray."""
    code = (
        "import sys\n"
        "from machagrasp.cli import main\n"
        "assert main(['--help']) == 0\n"
        "import machagrasp.procs, machagrasp.data, machagrasp.evaluation, machagrasp.adapt\n"
        "import machagrasp.selection, machagrasp.bench, machagrasp._selection_cli\n"
        "assert main(['predict', '--hand', 'barrett', '--object', 'procedural:box:3', '--json']) == 0\n"
        "print('RAY', sorted(m for m in sys.modules if m == 'ray' or m.startswith('ray.')))\n"
    )
    res = _run_python(code)
    assert res.returncode == 0, res.stderr[-2000:]
    assert "RAY []" in res.stdout, res.stdout[-500:]


def test_packed_hands_and_objects_load_without_the_drivers_files(tmp_path: Path) -> None:
    """A worker that unpacks the pack rebuilds the same hand (by its spec) and the same object (by its id)
    with the bundled assets, the shared test data and the mesh's folder all out of reach."""
    from machagrasp.hand import load_hand, pack_hands
    from machagrasp.objects import mesh_id, pack_objects, procedural, resolve_object

    mesh = tmp_path / "meshes" / "cup.obj"
    mesh.parent.mkdir()
    procedural.generate("mug", 3).mesh.export(mesh)
    oid = mesh_id(str(mesh))
    packed = pack_hands(["barrett", "shadowhand"]).merged(pack_objects([oid, "procedural:box:3"]))
    assert oid.removeprefix("mesh:") in packed.files and "barrett" in packed.aliases
    want = {h: load_hand(h).urdf_hash for h in ("barrett", "shadowhand")}
    obj = resolve_object(oid)
    pack_file = tmp_path / "pack.pickle"
    pack_file.write_bytes(pickle.dumps(packed))
    shutil.rmtree(mesh.parent)
    empty = tmp_path / "empty"
    empty.mkdir()
    code = (
        "import pickle\n"
        "from machagrasp.paths import install_packed\n"
        "from machagrasp.hand import load_hand\n"
        "from machagrasp.objects import resolve_object\n"
        f"install_packed(pickle.loads(open({str(pack_file)!r}, 'rb').read()))\n"
        "h = {n: load_hand(n) for n in ('barrett', 'shadowhand')}\n"
        f"o = resolve_object({oid!r})\n"
        "print('HANDS', {n: x.urdf_hash for n, x in h.items()}, [x.name for x in h.values()])\n"
        "print('OBJECT', o.object_id, o.name, o.mesh.vertices.tobytes().hex()[:64], len(o.mesh.faces))\n"
    )
    res = _run_python(code, MACHAGRASP_ASSETS=str(empty), MACHAGRASP_SHARED_ASSETS=str(empty))
    assert res.returncode == 0, res.stderr[-2000:]
    assert f"HANDS {want} ['barrett', 'shadowhand']" in res.stdout
    assert (
        f"OBJECT {oid} {obj.name} {obj.mesh.vertices.tobytes().hex()[:64]} {len(obj.mesh.faces)}"
        in res.stdout
    )
    res = _run_python(
        "from machagrasp.hand import load_hand; load_hand('barrett')", MACHAGRASP_ASSETS=str(empty)
    )
    assert res.returncode != 0, "the check above proves nothing if the hand loads without the pack"
