"""machagrasp.data: synthesis through the CLI (manifest, shard schema, resume, --shard), replay of the stored
successes in a fresh process, stats, a corrupt mesh, the object-level split and the eigengrasps."""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from machagrasp._versions import VERDICT_PACKAGES, package_versions
from machagrasp.cli import main
from machagrasp.data import (
    REASONS,
    SynthConfig,
    eigengrasps,
    list_shards,
    load_grasps,
    object_split,
    prepare,
    project,
    read_manifest,
    read_shard,
    summarise,
)
from machagrasp.data._objects import cached_object
from machagrasp.data._replay_cli import replay
from machagrasp.errors import DataError, MachaGraspError, VersionDriftWarning
from machagrasp.geometry import quat_wxyz_to_matrix
from machagrasp.hand import load_hand
from machagrasp.objects import load_object
from machagrasp.sim import PROTOCOL_VERSIONS

HANDS = ("barrett", "allegro")
N_OBJECTS = 4
POINTS = 256
OPTIONS = [
    "--hands",
    *HANDS,
    "--objects",
    f"procedural:{N_OBJECTS},7",
    "--proposals-per-object",
    "3",
    "--objects-per-shard",
    "1",
    "--points",
    str(POINTS),
    "--workers",
    "1",
]
# documented in machagrasp/data/_schema.py: key -> (dtype kind/name, shape given n objects, G grasps)
SCHEMA = {
    "object_ids": ("U", lambda n, G: (n,)),
    "object_scales": ("float32", lambda n, G: (n,)),
    "points": ("float16", lambda n, G: (n, POINTS, 3)),
    "hand_index": ("int8", lambda n, G: (G,)),
    "object_index": ("int16", lambda n, G: (G,)),
    "wrist_pos": ("float32", lambda n, G: (G, 3)),
    "wrist_quat": ("float32", lambda n, G: (G, 4)),
    "q": ("float32", lambda n, G: (G, 24)),
    "success": ("bool", lambda n, G: (G,)),
    "reason": ("uint8", lambda n, G: (G,)),
    "translation": ("float16", lambda n, G: (G, 6)),
    "rotation": ("float16", lambda n, G: (G, 6)),
    "penetration": ("float16", lambda n, G: (G,)),
    "robust": ("int8", lambda n, G: (G,)),
    "margin": ("float16", lambda n, G: (G,)),
    "tried": ("int8", lambda n, G: (G,)),
    "anchors": ("int8", lambda n, G: (G,)),
}


def synth(out: Path, *extra: str) -> int:
    return main(["synth", "--out", str(out), *OPTIONS, *extra])


@pytest.fixture(scope="module")
def data_dir(tmp_path_factory) -> Path:
    """An uninterrupted tiny synthesis."""
    out = tmp_path_factory.mktemp("synth") / "full"
    assert synth(out) == 0
    return out


def _shard_arrays(data: Path) -> dict[str, dict[str, np.ndarray]]:
    """Every shard's arrays except its timings."""
    return {p.name: {k: v for k, v in read_shard(p).items() if k != "seconds"} for p in list_shards(data)}


def _assert_same_grasps(a: Path, b: Path) -> None:
    sa, sb = _shard_arrays(a), _shard_arrays(b)
    assert sorted(sa) == sorted(sb)
    for name in sa:
        assert sorted(sa[name]) == sorted(sb[name]), name
        for key in sa[name]:
            assert np.array_equal(sa[name][key], sb[name][key], equal_nan=key != "object_ids"), (name, key)
    ga, gb = load_grasps(a, stable_only=False), load_grasps(b, stable_only=False)
    assert len(ga) == len(gb)
    for field in ("hand_index", "object_index", "T_object_wrist", "q", "success", "reason", "robust"):
        assert np.array_equal(getattr(ga, field), getattr(gb, field)), field


# ---------------------------------------------------------------------------------------------------
# Manifest and shards
# ---------------------------------------------------------------------------------------------------
def test_manifest(data_dir):
    m = read_manifest(data_dir)
    assert m["schema_version"] == 1
    cfg = m["config"]
    assert cfg["hands"] == list(HANDS)
    assert cfg["objects"] == f"procedural:{N_OBJECTS},7"
    assert cfg["proposals_per_object"] == 3 and cfg["n_points"] == POINTS and cfg["protocol"] == "strict"
    assert (
        cfg
        == SynthConfig(
            hands=HANDS,
            objects=f"procedural:{N_OBJECTS},7",
            proposals_per_object=3,
            objects_per_shard=1,
            n_points=POINTS,
        ).to_json()
    )
    assert {"machagrasp", "python", *VERDICT_PACKAGES} <= set(m["versions"])
    assert {"trimesh", "numpy", "scipy", "manifold3d", "coacd", "mujoco", "torch"} <= set(VERDICT_PACKAGES)
    assert [h["name"] for h in m["hands"]] == list(HANDS)
    for h in m["hands"]:
        hand = load_hand(h["name"])
        assert h["urdf_hash"] == hand.urdf_hash
        assert h["dof"] == hand.dof
        assert h["joint_names"] == list(hand.dof_names)
    assert len(m["object_ids"]) == N_OBJECTS and len(set(m["object_ids"])) == N_OBJECTS
    assert all(o.startswith("procedural:") for o in m["object_ids"])
    assert m["n_shards"] == N_OBJECTS
    counts = m["counts"]
    assert counts["shards_done"] == counts["shards_total"] == N_OBJECTS
    shards = [read_shard(p) for p in list_shards(data_dir)]
    assert counts["attempts"] == sum(len(s["success"]) for s in shards)
    assert counts["stable"] == sum(int(s["success"].sum()) for s in shards)
    assert counts["stable"] > 0, "the oracle found no stable grasp at all"
    assert set(counts["per_hand"]) == set(HANDS)
    assert sum(v["stable"] for v in counts["per_hand"].values()) == counts["stable"]


def test_shard_schema(data_dir):
    manifest = read_manifest(data_dir)
    paths = list_shards(data_dir)
    assert [p.name for p in paths] == [f"shard-{i:05d}.npz" for i in range(N_OBJECTS)]
    dofs = [h["dof"] for h in manifest["hands"]]
    for p in paths:
        s = read_shard(p)
        assert set(s) == set(SCHEMA) | {"seconds"}, "a key is missing, or is not documented in _schema.py"
        n, G = len(s["object_ids"]), len(s["success"])
        assert n == 1
        assert len(HANDS) * 3 == G
        for key, (dtype, shape) in SCHEMA.items():
            arr = s[key]
            assert arr.shape == shape(n, G), (key, arr.shape)
            if dtype == "U":
                assert arr.dtype.kind == "U", key
            else:
                assert arr.dtype == np.dtype(dtype), (key, arr.dtype)
        assert s["seconds"].shape == (2,) and np.all(s["seconds"] >= 0)  # wall, cpu
        assert np.all(s["object_index"] < n) and np.all(s["hand_index"] < len(HANDS))
        assert np.all(s["reason"] < len(REASONS))
        assert np.all(s["reason"][s["success"]] == REASONS.index("ok"))
        assert np.allclose(np.linalg.norm(s["wrist_quat"], axis=1), 1.0, atol=1e-5)
        assert np.all(s["robust"] == -1)  # --robust not given
        assert np.all(s["anchors"] == -1)  # --anchor-checks not given
        assert np.all(np.isfinite(s["points"].astype(np.float32)))
        centroid = s["points"].astype(np.float32).mean(axis=1)
        assert np.all(np.linalg.norm(centroid, axis=1) < 0.01), "points are not in the object frame"
        for h, dof in enumerate(dofs):
            q = s["q"][s["hand_index"] == h]
            assert np.all(q[:, dof:] == 0), "q is not zero-padded beyond the hand's DoF"
            hand = load_hand(HANDS[h])
            assert np.all(q[:, :dof] >= hand.lower - 1e-5) and np.all(q[:, :dof] <= hand.upper + 1e-5)
        ran = ~np.isnan(s["translation"].astype(np.float32))
        assert np.all(ran[s["success"]]), "a success must have all six pulls"


def test_load_grasps_matches_shards(data_dir):
    g = load_grasps(data_dir)
    assert len(g) == read_manifest(data_dir)["counts"]["stable"] and np.all(g.success)
    s = read_shard(list_shards(data_dir)[0])
    first = g.select((g.object_index == 0) & (g.hand_index == 0))
    sel = s["success"] & (s["hand_index"] == 0)
    assert np.allclose(first.T_object_wrist[:, :3, 3], s["wrist_pos"][sel])
    R = np.stack([quat_wxyz_to_matrix(q.astype(np.float64)) for q in s["wrist_quat"][sel]])
    assert np.allclose(first.T_object_wrist[:, :3, :3], R)
    everything = load_grasps(data_dir, stable_only=False)
    assert len(everything) == read_manifest(data_dir)["counts"]["attempts"]


def test_a_data_set_without_a_stable_grasp_loads_as_an_empty_set(data_dir, tmp_path):
    """Every shard's grasps marked failed: the stable set is empty (no reshape error), the attempts all there."""
    from machagrasp.data._schema import write_shard

    copy = tmp_path / "none_stable"
    shutil.copytree(data_dir, copy)
    for path in list_shards(copy):
        s = read_shard(path)
        s["success"] = np.zeros_like(s["success"])
        write_shard(path, s)
    g = load_grasps(copy)
    assert len(g) == 0 and g.q.shape[0] == 0 and g.T_object_wrist.shape == (0, 4, 4)
    assert len(load_grasps(copy, stable_only=False)) == read_manifest(copy)["counts"]["attempts"]


# ---------------------------------------------------------------------------------------------------
# Interruption, resume, --shard
# ---------------------------------------------------------------------------------------------------
def test_interrupted_synthesis_resumes_without_duplicates_or_losses(data_dir, tmp_path):
    out = tmp_path / "interrupted"
    assert synth(out, "--shard", "0/2") == 0  # the "interrupted" run: half of the shards
    assert [p.name for p in list_shards(out)] == ["shard-00000.npz", "shard-00002.npz"]  # --shard partition
    m = read_manifest(out)
    assert m["counts"]["shards_done"] == 2 and m["counts"]["shards_total"] == N_OBJECTS
    # a crash mid-write leaves only a temporary file, which must neither count nor block the shard
    (out / "shards" / ".shard-00001.npz.abc.tmp").write_bytes(b"half a shard")
    assert synth(out) == 0  # resume: runs the rest
    _assert_same_grasps(data_dir, out)
    assert read_manifest(out)["counts"]["attempts"] == read_manifest(data_dir)["counts"]["attempts"]

    # lose one finished shard: resuming regenerates exactly it, and leaves the others untouched
    mtimes = {p.name: p.stat().st_mtime_ns for p in list_shards(out)}
    (out / "shards" / "shard-00003.npz").unlink()
    assert synth(out) == 0
    _assert_same_grasps(data_dir, out)
    for p in list_shards(out):
        if p.name != "shard-00003.npz":
            assert p.stat().st_mtime_ns == mtimes[p.name], f"{p.name} was rewritten"


def test_shard_partition(tmp_path):
    """``--shard I/N`` runs exactly the shards with index % N == I; the N parts together are the whole."""
    out = tmp_path / "parts"
    opts = ["--hands", "barrett", "--objects", "procedural:3,1", "--proposals-per-object", "1"]
    opts += ["--objects-per-shard", "1", "--points", "128", "--workers", "1"]
    assert main(["synth", "--out", str(out), *opts, "--shard", "1/3"]) == 0
    assert [p.name for p in list_shards(out)] == ["shard-00001.npz"]
    assert main(["synth", "--out", str(out), *opts, "--shard", "1/3"]) == 0  # nothing left for this part
    assert [p.name for p in list_shards(out)] == ["shard-00001.npz"]
    for part in ("0/3", "2/3"):
        assert main(["synth", "--out", str(out), *opts, "--shard", part]) == 0
    assert [p.name for p in list_shards(out)] == [f"shard-{i:05d}.npz" for i in range(3)]
    for bad in ("3/3", "x/2", "1"):
        assert main(["synth", "--out", str(out), *opts, "--shard", bad]) == 2


def test_resume_with_other_options_is_refused(data_dir, tmp_path, capsys):
    out = tmp_path / "copy"
    shutil.copytree(data_dir, out)
    before = _shard_arrays(out)
    args = ["synth", "--out", str(out), *OPTIONS]
    changed = [a if a != "3" else "5" for a in args]  # --proposals-per-object 5
    assert main(changed) == 2
    err = capsys.readouterr().err
    assert "other options" in err and "Traceback" not in err
    with pytest.raises(DataError, match="other options"):
        prepare(SynthConfig(hands=("barrett",), objects=f"procedural:{N_OBJECTS},7"), out)
    after = _shard_arrays(out)
    assert sorted(before) == sorted(after), "a refused resume must not touch the data set"


def test_the_synth_command_parses_the_one_config_with_its_defaults(tmp_path):
    """``machagrasp synth``'s options are :class:`SynthConfig`'s own fields and defaults; a manifest's
    options read back as the same config, and an option this version does not know is refused."""
    import tyro

    from machagrasp.data._synth_cli import SynthArgs

    args = tyro.cli(SynthArgs, args=["--out", str(tmp_path)])
    assert args.data == SynthConfig() and args.workers == 2 and args.shard is None
    cfg = tyro.cli(SynthArgs, args=["--out", str(tmp_path), "--points", "256", "--anchor-checks", "dro"]).data
    assert cfg.n_points == 256 and cfg.anchor_checks == ("dro",) and cfg.anchor_extra == 16
    assert SynthConfig.from_manifest({"config": cfg.to_json()}) == cfg
    assert SynthConfig.from_manifest({"config": {"hands": ["barrett"]}}) == SynthConfig(hands=("barrett",))
    with pytest.raises(DataError, match="not known"):
        SynthConfig.from_manifest({"config": {"hands": ["barrett"], "future_option": 1}})


def test_a_data_set_from_before_an_option_resumes_with_its_default(data_dir, tmp_path):
    """Options added later (``anchor_checks``) are absent from older manifests; such a set resumes with the
    default, which is the behaviour that made it, and other values are still refused."""
    out = tmp_path / "old"
    shutil.copytree(data_dir, out)
    m = read_manifest(out)
    for key in ("anchor_checks", "anchor_extra"):
        del m["config"][key]
    (out / "manifest.json").write_text(json.dumps(m))
    assert synth(out) == 0
    assert main(["synth", "--out", str(out), *OPTIONS, "--anchor-checks", "dro"]) == 2
    with pytest.raises(DataError, match="anchor checks"):
        prepare(
            SynthConfig(hands=("barrett",), objects="procedural:1,0", anchor_checks=("strict",)),
            tmp_path / "x",
        )
    assert not (tmp_path / "x").exists(), "a refused synthesis must not create its folder"


# ---------------------------------------------------------------------------------------------------
# Anchor checks: the kept candidate also passes the anchors' hold tests
# ---------------------------------------------------------------------------------------------------
CHOICE = [
    *("--hands", "barrett", "allegro", "--objects", "procedural:2,3", "--proposals-per-object", "4"),
    *("--objects-per-shard", "1", "--points", "128", "--workers", "1", "--preshapes", "2"),
]


@pytest.fixture(scope="module")
def choice_pair(tmp_path_factory) -> tuple[Path, Path]:
    """The same tiny best-of-2 synthesis, strict-only and with ``--anchor-checks paper dro``."""
    root = tmp_path_factory.mktemp("anchors")
    assert main(["synth", "--out", str(root / "strict"), *CHOICE]) == 0
    checks = ["--anchor-checks", "paper", "dro", "--anchor-extra", "3"]
    assert main(["synth", "--out", str(root / "anchored"), *CHOICE, *checks]) == 0
    return root / "strict", root / "anchored"


def test_anchor_checks_keep_the_strict_proposals_and_prefer_grasps_that_pass(choice_pair):
    """Which proposals are stable does not depend on the checks; where the plain winner (the strict-only
    set's grasp) passes them it is kept bit for bit, and one marked as failing is the plain winner; every
    grasp marked as passing does pass both checks on replay. The manifest records the checks and their
    protocol versions."""
    from machagrasp.sim import HoldTester

    plain, anchored = choice_pair
    m = read_manifest(anchored)
    assert m["config"]["anchor_checks"] == ["paper", "dro"]
    assert m["anchor_check_versions"] == {
        "paper": PROTOCOL_VERSIONS["paper"],
        "dro": PROTOCOL_VERSIONS["dro"],
    }
    assert "anchor_check_versions" not in read_manifest(plain)
    hands = [load_hand(h["name"]) for h in m["hands"]]
    outcomes = {0: 0, 1: 0}
    plain_passed = 0
    for pa, pb in zip(list_shards(plain), list_shards(anchored), strict=True):
        a, b = read_shard(pa), read_shard(pb)
        for key in ("hand_index", "object_index", "success"):
            assert np.array_equal(a[key], b[key]), key
        assert np.all(a["anchors"] == -1) and np.all(b["anchors"][~b["success"]] == -1)
        obj = cached_object(str(b["object_ids"][0]))
        for i in np.flatnonzero(b["success"]):
            hand = hands[b["hand_index"][i]]
            tester = HoldTester(hand, obj)
            T = np.eye(4)
            T[:3, :3] = quat_wxyz_to_matrix(b["wrist_quat"][i].astype(np.float64))
            T[:3, 3] = b["wrist_pos"][i]
            q = b["q"][i, : hand.dof].astype(np.float64)
            passes = all(tester.run(T, q, protocol=p).success for p in ("paper", "dro"))
            assert tester.run(T, q).success  # the label is strict-stable either way
            assert passes == (b["anchors"][i] == 1), i
            same = np.array_equal(a["q"][i], b["q"][i]) and np.array_equal(
                a["wrist_pos"][i], b["wrist_pos"][i]
            )
            Ta = np.eye(4)
            Ta[:3, :3] = quat_wxyz_to_matrix(a["wrist_quat"][i].astype(np.float64))
            Ta[:3, 3] = a["wrist_pos"][i]
            qa = a["q"][i, : hand.dof].astype(np.float64)
            if all(tester.run(Ta, qa, protocol=p).success for p in ("paper", "dro")):
                assert same, "a plain winner that passes the checks must be kept bit for bit"
                assert b["tried"][i] == a["tried"][i] and b["margin"][i] == a["margin"][i]
                plain_passed += 1
            if b["anchors"][i] == 0:
                assert same, "a proposal none of whose candidates passes keeps the strict winner"
            outcomes[int(b["anchors"][i])] += 1
            if same:
                assert b["tried"][i] >= a["tried"][i]
            else:
                assert b["anchors"][i] == 1
    assert outcomes[1] > plain_passed > 0, "no grasp was kept, or none was re-chosen: the test shows little"
    stats = summarise(anchored)
    checked = sum(h["anchor_checks"]["checked"] for h in stats["per_hand"].values())
    passed = sum(h["anchor_checks"]["passed"] for h in stats["per_hand"].values())
    assert (checked, passed) == (sum(outcomes.values()), outcomes[1])
    assert all("anchor_checks" not in h for h in summarise(plain)["per_hand"].values())


def test_stored_grasps_marked_as_passing_replay_at_the_rate_they_claim(choice_pair):
    """``holdtest --protocol dro`` on the anchored set: every grasp marked as passing passes, so its rate is
    at least the marked share."""
    _, anchored = choice_pair
    res = replay(anchored, protocol="dro", progress=False)
    stats = summarise(anchored)
    for name, r in res["per_hand"].items():
        a = stats["per_hand"][name]["anchor_checks"]
        assert r["replayed"] == a["checked"]
        assert r["success_rate"] * r["replayed"] >= a["passed"] - 1e-9, name


# ---------------------------------------------------------------------------------------------------
# Replay, stats
# ---------------------------------------------------------------------------------------------------
def test_stored_successes_pass_on_replay_in_a_fresh_process(data_dir):
    proc = subprocess.run(
        [sys.executable, "-m", "machagrasp.cli", "holdtest", "--data", str(data_dir), "--json"],
        capture_output=True,
        text=True,
        timeout=300,
        env=dict(os.environ),
    )
    assert proc.returncode == 0, proc.stderr
    res = json.loads(proc.stdout)
    counts = read_manifest(data_dir)["counts"]["per_hand"]
    assert res["protocol"] == "strict"
    for name in HANDS:
        r = res["per_hand"][name]
        assert r["replayed"] == counts[name]["stable"]
        if r["replayed"]:
            assert r["success_rate"] == 1.0, (name, r["reasons"])
    assert res["success_rate"] == 1.0


def test_replay_in_workers_gives_the_same_figures(data_dir):
    """``holdtest --workers 2`` replays the (hand, object) groups in two processes: the same rates, reasons
    and (seeded per object) perturbed rates as one process."""
    one = replay(data_dir, protocol="dro", perturb=True, progress=False)
    two = replay(data_dir, protocol="dro", perturb=True, progress=False, workers=2)
    assert one["replayed"] == two["replayed"] > 0 and one["success_rate"] == two["success_rate"]
    for name, r in one["per_hand"].items():
        t = two["per_hand"][name]
        assert (r["replayed"], r["success_rate"], r["reasons"]) == (
            t["replayed"],
            t["success_rate"],
            t["reasons"],
        )
        assert r.get("perturbed_success_rate") == t.get("perturbed_success_rate")
    assert one["protocol_version"] == PROTOCOL_VERSIONS["dro"]


def test_stats(data_dir, capsys):
    assert main(["stats", str(data_dir), "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert s == json.loads(json.dumps(summarise(data_dir)))
    assert s["shards_done"] == N_OBJECTS and s["objects"] == N_OBJECTS
    for name in HANDS:
        assert s["per_hand"][name]["attempts"] == N_OBJECTS * 3
        fam = s["per_family"][name]
        assert sum(f["attempts"] for f in fam.values()) == N_OBJECTS * 3
        assert sum(f["stable"] for f in fam.values()) == s["per_hand"][name]["stable"]
    held = {name: set() for name in HANDS}  # (shard, object) pairs with a stable grasp, from the shards
    names = [h["name"] for h in read_manifest(data_dir)["hands"]]
    for path in list_shards(data_dir):
        a = read_shard(path)
        for h, o in zip(a["hand_index"][a["success"]], a["object_index"][a["success"]]):
            held[names[h]].add((path.name, int(o)))
    for name in HANDS:
        assert s["per_hand"][name]["objects_with_stable"] == len(held[name]) <= N_OBJECTS
    assert any(held.values()), "the fixture set should hold a stable grasp"
    assert sum(s["reasons"].get(r, 0) for r in REASONS) == s["attempts"]
    assert s["stable_per_cpu_hour"] > 0
    assert main(["stats", str(data_dir)]) == 0
    text = capsys.readouterr().out
    assert f"{N_OBJECTS}/{N_OBJECTS} shards" in text
    for name in HANDS:
        assert name in text
        assert f"objects with one {len(held[name])} / {N_OBJECTS}" in text
    assert "yield" in text and "reasons:" in text


def test_stats_of_a_missing_data_set(tmp_path, capsys):
    assert main(["stats", str(tmp_path / "nothing")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error:") and "manifest" in err and "Traceback" not in err


# ---------------------------------------------------------------------------------------------------
# A corrupt mesh
# ---------------------------------------------------------------------------------------------------
def test_corrupt_mesh_gives_a_clear_error(tmp_path, capsys):
    folder = tmp_path / "meshes"
    folder.mkdir()
    bad = folder / "broken.stl"
    bad.write_bytes(np.random.default_rng(0).bytes(3000))
    with pytest.raises(MachaGraspError) as info:
        load_object(bad)
    assert "broken.stl" in str(info.value)
    out = tmp_path / "out"
    code = main(
        [
            *("synth", "--out", str(out), "--hands", "barrett", "--objects", str(folder)),
            *("--workers", "1", "--proposals-per-object", "1"),
        ]
    )
    assert code == 2
    err = capsys.readouterr().err
    assert "error:" in err and "broken.stl" in err
    assert "Traceback" not in err
    assert list_shards(out) == [], "no shard may be written for an unreadable object"


# ---------------------------------------------------------------------------------------------------
# The object-level split
# ---------------------------------------------------------------------------------------------------
def test_object_split_is_deterministic_and_near_8_1_1():
    ids = [f"procedural:box:{i}" for i in range(3000)]
    splits = [object_split(o) for o in ids]
    assert splits == [object_split(o) for o in ids]
    share = {s: splits.count(s) / len(ids) for s in ("train", "val", "test")}
    assert (
        abs(share["train"] - 0.8) < 0.03
        and abs(share["val"] - 0.1) < 0.02
        and abs(share["test"] - 0.1) < 0.02
    )
    assert [object_split(o, seed=1) for o in ids] != splits


def test_split_is_by_object(data_dir):
    g = load_grasps(data_dir, stable_only=False)
    # give the grasps many objects so that all three splits are populated
    rng = np.random.default_rng(0)
    n_obj = 60
    g = dataclasses.replace(
        g,
        object_ids=np.array([f"procedural:fake:{i}" for i in range(n_obj)]),
        points=np.zeros((n_obj, 8, 3), np.float32),
        object_index=rng.integers(0, n_obj, len(g)),
    )
    parts = {name: g.split(name) for name in ("train", "val", "test")}
    objs = {name: {str(p.object_ids[i]) for i in p.object_index} for name, p in parts.items()}
    assert sum(len(p) for p in parts.values()) == len(g)
    assert (
        not (objs["train"] & objs["val"])
        and not (objs["train"] & objs["test"])
        and not (objs["val"] & objs["test"])
    )
    for name, ids in objs.items():
        assert all(object_split(o) == name for o in ids)
    assert all(len(p) for p in parts.values())
    with pytest.raises(DataError):
        g.split("holdout")


# ---------------------------------------------------------------------------------------------------
# Eigengrasps
# ---------------------------------------------------------------------------------------------------
def _articulations(n: int = 400, d: int = 6, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    mean = rng.uniform(0.2, 1.0, d)
    mix = rng.normal(size=(d, d)) * np.linspace(0.5, 0.02, d)[:, None]
    return mean + rng.normal(size=(n, d)) @ mix


@pytest.mark.parametrize("d", [3, 6, 9, 12])
def test_eigengrasps_properties(d):
    q = _articulations(d=d, seed=d)
    K = 9
    E, explained = eigengrasps(q, k=K)
    assert E.shape == (K, d) and explained.shape == (K,)
    r = min(K, d)
    assert np.all(E[r:] == 0) and np.all(explained[r:] == 0), "components k >= D must be zero"
    # orthogonal up to scale, scaled by sqrt(eigenvalue) of the uncentred second moment
    G = E[:r] @ E[:r].T
    assert np.allclose(G - np.diag(np.diag(G)), 0, atol=1e-9)
    C = q.T @ q / len(q)
    evals = np.sort(np.linalg.eigvalsh(C))[::-1][:r]
    assert np.allclose(np.diag(G), evals)
    assert np.all(np.diff(explained[:r]) <= 1e-12) and np.all(explained >= 0)
    assert np.isclose(explained[:r].sum(), evals.sum() / np.trace(C))
    # whitened: the amplitudes have unit second moment
    a = project(q, E)
    assert np.allclose((a[:, :r] ** 2).mean(axis=0), 1.0)
    assert np.all(a[:, r:] == 0)
    # signs: e_0 along the mean grasp, the largest entry of every other basis positive
    assert E[0] @ q.mean(axis=0) > 0
    for k in range(1, r):
        assert E[k][np.argmax(np.abs(E[k]))] > 0
    if d <= K:  # the bases span the space: reconstruction is exact
        assert np.allclose(a @ E, q)
        assert np.isclose(explained.sum(), 1.0)
    else:  # otherwise the error is the discarded second moment
        resid = ((q - a @ E) ** 2).sum(axis=1).mean()
        assert np.isclose(resid, np.trace(C) - evals.sum())


def test_eigengrasps_do_not_depend_on_the_order_of_the_data():
    q = _articulations()
    E1, _ = eigengrasps(q)
    E2, _ = eigengrasps(q[::-1].copy())
    assert np.allclose(E1, E2)


def test_eigengrasps_need_two_articulations():
    with pytest.raises(DataError, match="at least two"):
        eigengrasps(np.zeros((1, 4)))
    with pytest.raises(DataError):
        eigengrasps(np.zeros(4))


def test_eigengrasps_of_stored_grasps(data_dir):
    g = load_grasps(data_dir)
    for h, entry in enumerate(g.hands):
        q = g.q[g.hand_index == h, : entry["dof"]]
        if len(q) < 2:
            continue
        E, explained = eigengrasps(q)
        assert E.shape == (9, entry["dof"])
        assert np.all(np.isfinite(E)) and explained.sum() <= 1.0 + 1e-9
        a = project(q, E)
        assert np.allclose(a @ E, q, atol=1e-6) == (np.linalg.matrix_rank(q) <= 9)


def test_data_made_with_other_mesh_making_versions_warns_and_names_them(data_dir, tmp_path):
    copy = tmp_path / "copy"
    shutil.copytree(data_dir, copy)
    with warnings.catch_warnings():
        warnings.simplefilter("error", VersionDriftWarning)
        read_manifest(copy)  # made here, with these versions: no warning
    manifest = json.loads((copy / "manifest.json").read_text())
    manifest["versions"].update(trimesh="4.0.0", manifold3d="2.5.1")
    manifest["versions"]["torch"] = package_versions()["torch"].split("+")[0]  # a local tag is no drift
    (copy / "manifest.json").write_text(json.dumps(manifest))
    with pytest.warns(
        VersionDriftWarning, match=r"trimesh 4\.0\.0 \(installed .*manifold3d 2\.5\.1"
    ) as caught:
        grasps = load_grasps(copy)
    assert len(grasps) > 0
    assert "torch" not in str(caught[0].message)


def test_a_set_of_more_than_128_hands_indexes_them_in_int16() -> None:
    """``hand_index`` stays int8 (the same bytes as ever) up to 128 hands and is int16 past that, so the
    129th hand of a set is not written as a negative index."""
    from machagrasp.data import hand_index_dtype
    from machagrasp.data._schema import CHOICE_KEYS, GRASP_KEYS
    from machagrasp.data._synth import _shard_arrays

    assert hand_index_dtype(1) is np.int8 and hand_index_dtype(128) is np.int8
    assert hand_index_dtype(129) is np.int16 and hand_index_dtype(540) is np.int16
    rows = {k: [] for k in (*GRASP_KEYS, *CHOICE_KEYS)}
    for h in (0, 127, 128, 539):
        for k, v in {
            "hand_index": h,
            "object_index": 0,
            "wrist_pos": [0.0] * 3,
            "wrist_quat": [1.0, 0, 0, 0],
            "q": [0.0] * 24,
            "success": True,
            "reason": 0,
            "translation": [0.0] * 6,
            "rotation": [0.0] * 6,
            "penetration": 0.0,
            "robust": -1,
            "margin": 1.0,
            "tried": 1,
            "anchors": -1,
        }.items():
            rows[k].append(v)
    pts = [np.zeros((8, 3), np.float16)]
    many = _shard_arrays(rows, ["procedural:box:1"], pts, 8, [0.0, 0.0], n_hands=540)
    assert many["hand_index"].dtype == np.int16 and many["hand_index"].tolist() == [0, 127, 128, 539]
    with pytest.raises(OverflowError):
        _shard_arrays(rows, ["procedural:box:1"], pts, 8, [0.0, 0.0], n_hands=128)  # 539 cannot be int8
