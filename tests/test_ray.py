"""The Ray backend (``--ray auto|ADDRESS``) on a local two-node cluster started here: a synthesis that matches
the local one bit for bit, survives a worker killed mid-task and a driver killed mid-run, and records both
nodes at work; hold tests, an evaluation and the selection metric with the local figures; an unreachable
address. (No Ray without the flag, and the packed files, are tested in test_shared_helpers.py.)"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from machagrasp.cli import main
from machagrasp.data import cached_object, list_shards, read_manifest, read_shard, summarise
from machagrasp.errors import ObjectError
from machagrasp.procs import map_unordered

REPO = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
SYNTH = [
    *("--hands", "barrett", "allegro"),
    *("--objects", "procedural:4,7"),
    *("--proposals-per-object", "3"),
    *("--objects-per-shard", "1"),
    *("--points", "256"),
]


def test_an_unreachable_cluster_is_a_clear_error_and_makes_no_folder(tmp_path: Path, capsys) -> None:
    pytest.importorskip("ray")
    port = _free_port()  # nothing listens there
    out = tmp_path / "x"
    assert main(["synth", "--out", str(out), *SYNTH, "--ray", f"127.0.0.1:{port}"]) == 2
    err = capsys.readouterr().err
    assert "cannot reach a Ray cluster" in err and "ray start --head" in err
    assert not out.exists()
    assert main(["synth", "--out", str(out), *SYNTH, "--ray", "no-port"]) == 2
    assert "bad --ray address" in capsys.readouterr().err


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture(scope="module")
def cluster(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """``ray start --head`` and a second ``ray start --address`` here, one CPU each with a resource of its
    own; the second starts in a folder of its own with empty bundled and shared assets. Stopped afterwards,
    also on failure."""
    pytest.importorskip("ray")
    ray_bin = BIN / "ray"
    if not ray_bin.is_file():
        pytest.skip("the ray command is not installed beside this Python")
    root = tmp_path_factory.mktemp("cluster")
    (root / "node2").mkdir()
    (root / "empty").mkdir()
    address = f"127.0.0.1:{_free_port()}"
    common = ["--num-cpus", "1", "--disable-usage-stats"]
    env = {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}"}
    try:
        head = [str(ray_bin), "start", "--head", "--port", address.split(":")[1], "--include-dashboard=false"]
        subprocess.run(
            [*head, *common, "--resources", '{"head": 1}'],
            check=True,
            capture_output=True,
            env=env,
            timeout=120,
        )
        node_env = {
            **env,
            "MACHAGRASP_SHARED_ASSETS": str(root / "empty"),
            "MACHAGRASP_ASSETS": str(root / "empty"),
        }
        subprocess.run(
            [str(ray_bin), "start", "--address", address, *common, "--resources", '{"second": 1}'],
            check=True,
            capture_output=True,
            env=node_env,
            cwd=root / "node2",
            timeout=120,
        )
        yield address
    finally:
        import ray

        ray.shutdown()  # this process's job, where a test joined the cluster from here
        subprocess.run([str(ray_bin), "stop", "--force"], capture_output=True, env=env, timeout=120)


@pytest.fixture(scope="module")
def local_set(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The reference: the same synthesis in local processes."""
    out = tmp_path_factory.mktemp("local") / "set"
    assert main(["synth", "--out", str(out), *SYNTH, "--workers", "1"]) == 0
    return out


def _synth_process(out: Path, address: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [str(BIN / "machagrasp"), "synth", "--out", str(out), *SYNTH, "--ray", address],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=REPO,
    )


def _task_pids() -> list[int]:
    """Pids of the Ray worker processes running a task of this backend (their title names the task)."""
    ps = subprocess.run(["ps", "-eo", "pid=,args="], capture_output=True, text=True, check=True).stdout
    rows = [line.strip().split(None, 1) for line in ps.splitlines()]
    return [int(r[0]) for r in rows if len(r) == 2 and r[1].startswith("ray::_run_task")]


def _wait_for(what, timeout: float, proc: subprocess.Popen[str]):
    t = time.monotonic()
    while time.monotonic() - t < timeout:
        if (got := what()) or proc.poll() is not None:
            return got
        time.sleep(0.02)
    return what()


def _assert_same_set(ray_set: Path, local: Path) -> None:
    """Shard for shard the same arrays, byte for byte (all but the timings), each written once, and no
    (hand, object, proposal) key twice."""
    names = [p.name for p in list_shards(ray_set)]
    assert names == [p.name for p in list_shards(local)]
    assert len(names) == read_manifest(ray_set)["n_shards"] == len(set(names))
    # A driver killed while writing leaves its hidden temporary file, never a visible half shard.
    assert all(p.suffix == ".npz" or p.name.startswith(".shard-") for p in (ray_set / "shards").iterdir())
    keys = []
    for name in names:
        a, b = read_shard(ray_set / "shards" / name), read_shard(local / "shards" / name)
        assert sorted(a) == sorted(b)
        for k in a:
            if k != "seconds":
                assert a[k].dtype == b[k].dtype and a[k].shape == b[k].shape, (name, k)
                assert a[k].tobytes() == b[k].tobytes(), (name, k)
        pair = a["hand_index"].astype(np.int64) * 1000 + a["object_index"]
        nth = [int((pair[:i] == p).sum()) for i, p in enumerate(pair)]  # the proposal's number in its pair
        keys += [
            (int(h), str(a["object_ids"][o]), n) for h, o, n in zip(a["hand_index"], a["object_index"], nth)
        ]
    assert len(keys) == len(set(keys)) == summarise(local)["attempts"]


@pytest.mark.slow
def test_a_worker_killed_mid_task_is_retried_and_the_set_matches_the_local_one(
    cluster: str, local_set: Path, tmp_path: Path
) -> None:
    out = tmp_path / "ray"
    proc = _synth_process(out, cluster)
    try:
        pids = _wait_for(_task_pids, 90, proc)
        assert pids, "no task ran on the cluster"
        os.kill(pids[0], signal.SIGKILL)
        _, err = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 0, err[-3000:]
    _assert_same_set(out, local_set)
    manifest = read_manifest(out)
    nodes = manifest["nodes"]
    assert sorted(nodes) == [p.name for p in list_shards(out)]
    assert len(set(nodes.values())) == 2, f"both nodes should have made shards: {nodes}"
    per_node = summarise(out)["per_node"]
    assert sum(c["shards"] for c in per_node.values()) == manifest["n_shards"]
    assert sum(c["stable"] for c in per_node.values()) == summarise(local_set)["stable"]


@pytest.mark.slow
def test_a_driver_killed_mid_run_resumes(cluster: str, local_set: Path, tmp_path: Path, capsys) -> None:
    out = tmp_path / "ray"
    proc = _synth_process(out, cluster)
    try:
        first = _wait_for(lambda: list_shards(out) if (out / "shards").is_dir() else [], 90, proc)
        assert first and proc.poll() is None, "the run should still be going after its first shard"
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        proc.kill()
    written = len(list_shards(out))
    assert 0 < written < read_manifest(out)["n_shards"]
    assert main(["synth", "--out", str(out), *SYNTH, "--ray", cluster]) == 0  # here: the next test's job too
    assert f"({written} done, {4 - written} to run here)" in capsys.readouterr().out
    _assert_same_set(out, local_set)
    assert sorted(read_manifest(out)["nodes"]) == [p.name for p in list_shards(out)], (
        "a shard without its node"
    )
    assert main(["stats", str(out)]) == 0
    assert capsys.readouterr().out.count("stable per worker-hour") == len(
        set(read_manifest(out)["nodes"].values())
    )
    assert read_manifest(out)["counts"]["shards_done"] == 4


@pytest.mark.slow
def test_holdtest_and_evaluate_on_the_cluster_give_the_local_figures(
    cluster: str, local_set: Path, tmp_path: Path, capsys
) -> None:
    """Both in this process, so that they share one Ray job (and its warm workers) with the resumed
    synthesis before."""
    from machagrasp.checkpoint import save_checkpoint
    from machagrasp.predict import MachaGrasp

    ckpt = tmp_path / "untrained.safetensors"
    save_checkpoint(ckpt, MachaGrasp.untrained().net, {"name": "U", "n_points": 1024})
    holdtest = ["holdtest", "--data", str(local_set), "--perturb", "--json"]
    evaluate = [
        *("evaluate", "--checkpoint", str(ckpt), "--data", str(local_set), "--hands", "barrett", "allegro"),
        *("--proposals-per-object", "1", "--baselines", "stored", "--max-grasps-per-hand", "3"),
        *("--no-progress", "--json"),
    ]
    results = {}
    for where in ("local", "ray"):
        flag = ["--ray", cluster] if where == "ray" else []
        assert main([*holdtest, *flag]) == 0
        replayed = json.loads(capsys.readouterr().out)
        assert main([*evaluate, *flag]) == 0
        evaluated = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
        results[where] = (replayed, evaluated)
    with pytest.raises(ObjectError, match="nosuchfamily"):  # a task's own error comes back as itself
        list(map_unordered(cached_object, ["procedural:nosuchfamily:1"], 1, ray=cluster))
    (hl, el), (hr, er) = (_untimed(r) for r in results["local"]), (_untimed(r) for r in results["ray"])
    assert hl == hr and hl["replayed"] > 0
    assert el["per_hand"] == er["per_hand"] and el["per_hand"]["allegro"]["reproduction"]


def _untimed(x):
    """``x`` without its timings (every key that names seconds)."""
    if isinstance(x, dict):
        return {k: _untimed(v) for k, v in x.items() if "seconds" not in k}
    return [_untimed(v) for v in x] if isinstance(x, list) else x


@pytest.mark.slow
def test_the_selection_metric_on_the_cluster_gives_the_local_figures(
    cluster: str, local_set: Path, scored_checkpoint: Path, tmp_path: Path
) -> None:
    """``evaluate-selection --ray``: the same candidates, verdicts, rankings and reproduction with K as in
    local processes (an untrained network with two hypotheses and an untrained score)."""
    ckpt = scored_checkpoint
    args = [
        *("evaluate-selection", "--checkpoint", str(ckpt), "--data", str(local_set), "--hands", "barrett"),
        *("--max-objects", "1", "--proposals", "2", "--prior", "1", "--reproduction", "2", "--workers", "1"),
    ]
    out = {}
    for where in ("local", "ray"):
        flag = ["--ray", cluster] if where == "ray" else []
        assert main([*args, "--out", str(tmp_path / f"{where}.json"), *flag]) == 0
        out[where] = _untimed(json.loads((tmp_path / f"{where}.json").read_text()))
    for key in ("per_hand", "reproduction"):
        assert out["local"][key] == out["ray"][key], key
    assert out["local"]["reproduction"]["barrett"]["network"]["n"] == 2
