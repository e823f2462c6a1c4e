"""``machagrasp evaluate`` end to end on a tiny data set, with an untrained checkpoint; its statistics and
baselines."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from machagrasp.checkpoint import save_checkpoint
from machagrasp.cli import main
from machagrasp.data import load_grasps
from machagrasp.errors import ConfigError
from machagrasp.evaluation import (
    HandBaselines,
    object_descriptor,
    pose_features,
    resolve_hands,
    wilson_interval,
)
from machagrasp.predict import MachaGrasp
from machagrasp.sim import PROTOCOL_VERSIONS


def _synth(out: Path, objects: str) -> None:
    args = ["synth", "--out", str(out), "--hands", "barrett", "--objects", objects]
    args += ["--proposals-per-object", "3", "--objects-per-shard", "2", "--points", "512", "--workers", "1"]
    assert main(args) == 0


@pytest.fixture(scope="module")
def setup(tmp_path_factory) -> dict[str, Path]:
    root = tmp_path_factory.mktemp("evaluate")
    _synth(root / "test", "procedural:2,101")
    _synth(root / "train", "procedural:3,202")
    ckpt = root / "untrained.safetensors"
    save_checkpoint(ckpt, MachaGrasp.untrained().net, {"name": "U", "n_points": 1024})
    return {"root": root, "test": root / "test", "train": root / "train", "ckpt": ckpt}


def _evaluate(setup, name: str, *extra: str) -> tuple[int, Path]:
    root = setup["root"] / name
    code = main(
        [
            *("evaluate", "--checkpoint", str(setup["ckpt"]), "--data", str(setup["test"])),
            *("--train-data", str(setup["train"]), "--train-split", "all", "--no-progress"),
            *("--out", str(root / "out.json"), "--report", str(root / "out.md")),
            *extra,
        ]
    )
    return code, root


@pytest.fixture(scope="module")
def strict_run(setup) -> tuple[dict, Path]:
    code, root = _evaluate(
        setup,
        "strict",
        *(
            "--hands",
            "barrett",
            "robotiq3f",
            "--proposals-per-object",
            "2",
            "--plot",
            str(setup["root"] / "s.png"),
        ),
    )
    assert code == 0
    return json.loads((root / "out.json").read_text()), root


def test_outputs_are_written(strict_run, setup):
    out, root = strict_run
    png = setup["root"] / "s.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = (root / "out.md").read_text()
    assert "# MachaGrasp evaluation" in md
    v = PROTOCOL_VERSIONS["strict"]
    assert f"## Reproduction success (strict/{v})" in md and f"## Proposal success (strict/{v})" in md
    assert f"- hold-test protocols: strict/{v}" in md
    assert all(r["protocol"] == "strict" and r["protocol_version"] == v for r in out["results"])
    assert "Time per successful grasp" in md and "Joint errors" in md
    assert "Oracle (closing)" in md and "PCA mean" in md and "NN retrieval" in md
    assert out["protocols"] == ["strict"]
    assert out["methods"][0] == "U"
    starts = {"mid", "open", "pca_mean", "nn"}
    assert {"U", "U alone", "oracle", "stored"} | starts | {f"{m}+decode" for m in starts} == set(
        out["methods"]
    )
    assert "Constant mid-range + decode" in md
    # the report states every decode's closing budget, the baselines' from --decode-budget
    assert "Closing budgets:" in md and "with a budget of 1," in md
    assert "fingertip error" in md
    assert out["checkpoints"][0]["name"] == "U"


def test_rates_intervals_and_timings(strict_run):
    out, _ = strict_run
    assert out["results"], "no result rows"
    for r in out["results"]:
        assert r["protocol"] == "strict"
        assert r["metric"] in ("reproduction", "proposal")
        assert r["n"] > 0 and 0 <= r["successes"] <= r["n"]
        assert 0.0 <= r["rate"] <= 1.0 and math.isclose(r["rate"], r["successes"] / r["n"])
        lo, hi = r["ci95"]
        assert 0.0 <= lo <= r["rate"] <= hi <= 1.0
        assert r["method_seconds"] >= 0 and r["hold_seconds"] > 0
        if r["successes"]:
            assert r["seconds_per_success"] == pytest.approx(
                (r["method_seconds"] + r["proposal_seconds"]) / r["successes"], rel=1e-3, abs=2e-6
            )
        else:
            assert r["seconds_per_success"] is None
        assert sum(r["reasons"].values()) == r["n"]
        assert out["per_hand"][r["hand"]][r["metric"]][r["method"]][r["protocol"]] == r


def test_stored_grasps_reproduce_and_the_oracle_recloses_them(strict_run, setup):
    out, _ = strict_run
    n_test = len(load_grasps(setup["test"]))
    rep = out["per_hand"]["barrett"]["reproduction"]
    # the stored grasps were hold-tested exactly as stored: replaying them passes every time
    stored = rep["stored"]["strict"]
    assert stored["n"] == n_test and stored["rate"] == 1.0
    assert stored["mean_abs_error"] == 0.0 and stored["over_closing_rate"] == 0.0
    assert stored["mean_tip_error_mm"] == 0.0  # the same q puts every fingertip in the same place
    # the oracle closes again from the open pre-shape at the stored (already closed-on) wrist pose: it lands
    # on nearly the same q, but the run does not replay the original proposal, so it is not 1.0 by construction
    oracle = rep["oracle"]["strict"]
    assert oracle["n"] == n_test and oracle["rate"] >= 0.5
    assert oracle["mean_abs_error"] < 0.1
    starts = ("mid", "open", "pca_mean", "nn")
    decoded = tuple(f"{m}+decode" for m in starts)
    for method in ("U", "U alone", *starts, *decoded):
        r = rep[method]["strict"]
        assert r["n"] == n_test
        assert r["mean_abs_error"] >= 0 and 0 <= r["over_closing_rate"] <= 1
        assert len(r["mean_abs_error_per_joint"]) == 8  # barrett's DoF
        assert r["mean_tip_error_mm"] > 0.5  # every start differs from the stored q somewhere
    # a constant start far from the stored grasps puts the fingertips centimetres off; the oracle's re-closing,
    # near the stored q (MAE < 0.1 rad), much less
    assert rep["open"]["strict"]["mean_tip_error_mm"] > 10.0
    assert oracle["mean_tip_error_mm"] < rep["open"]["strict"]["mean_tip_error_mm"]
    assert (
        rep["mid"]["strict"]["mean_abs_error_per_joint"]
        != rep["mid+decode"]["strict"]["mean_abs_error_per_joint"]
    )
    assert "U budget" not in rep  # the untrained checkpoint's decode does not refine
    # proposals: the same poses for every method
    prop = out["per_hand"]["barrett"]["proposal"]
    assert len({prop[m]["strict"]["n"] for m in ("U", "oracle", *starts, *decoded)}) == 1
    assert "stored" not in prop
    assert out["decode_budget"] == 1.0 and out["protocol_versions"]["strict"] == PROTOCOL_VERSIONS["strict"]
    assert out["methods"][:2] == ["U", "U alone"] and out["methods"][-1] == "stored"


def test_hand_without_test_or_training_grasps(strict_run):
    """robotiq3f is in neither data set, and the untrained checkpoint was trained on no hand: zero-shot,
    proposal rows only, no baselines that need training grasps."""
    out, _ = strict_run
    info = out["hands"]["robotiq3f"]
    assert info["zero_shot"] and info["test_grasps"] == 0 and info["train_grasps"] == 0
    rows = out["per_hand"]["robotiq3f"]
    assert set(rows) == {"proposal"}
    assert set(rows["proposal"]) == {"U", "U alone", "oracle", "mid", "mid+decode", "open", "open+decode"}
    assert any("robotiq3f" in n and "reproduction" in n for n in out["notes"])
    assert 0 <= info["proposal_rejection_rate"] <= 1


def test_both_protocols_and_margin_sweep(setup):
    code, root = _evaluate(
        setup,
        "both",
        *("--hands", "barrett", "--protocol", "both", "--proposals-per-object", "0"),  # both = all
        *("--baselines", "stored", "pca_mean", "--margin-sweep", "0,0.05", "--max-grasps-per-hand", "4"),
    )
    assert code == 0
    out = json.loads((root / "out.json").read_text())
    assert out["protocols"] == ["strict", "paper", "dro"]
    assert {r["protocol"] for r in out["results"]} == {"strict", "paper", "dro"}
    assert {r["method"] for r in out["results"]} == {"U", "U alone", "pca_mean", "pca_mean+decode", "stored"}
    assert {r["metric"] for r in out["results"]} == {"reproduction"}
    n = min(4, len(load_grasps(setup["test"])))
    assert all(r["n"] == n for r in out["results"])
    assert out["per_hand"]["barrett"]["reproduction"]["stored"]["strict"]["rate"] == 1.0
    sweep = out["margin_sweep"]
    assert sweep["model"] == "U" and sweep["margins"] == [0.0, 0.05]
    assert {(r["protocol"], r["margin"]) for r in sweep["rows"]} == {
        (p, m) for p in ("strict", "paper", "dro") for m in (0.0, 0.05)
    }
    assert all(r["n"] == n and 0 <= r["rate"] <= 1 for r in sweep["rows"])
    md = (root / "out.md").read_text()
    assert (
        f"(paper/{PROTOCOL_VERSIONS['paper']})" in md
        and f"(dro/{PROTOCOL_VERSIONS['dro']})" in md
        and "Decode-margin sweep" in md
    )


def test_json_flag_prints_the_results_alone_on_stdout(setup, strict_run, capsys):
    """``--json`` is a flag, as in every other command: the results go to stdout as one JSON object (the
    report is not printed), and no file is written unless asked for."""
    capsys.readouterr()
    root = setup["root"] / "json"
    argv = [
        *("evaluate", "--checkpoint", str(setup["ckpt"]), "--data", str(setup["test"]), "--hands", "barrett"),
        *(
            "--proposals-per-object",
            "0",
            "--baselines",
            "stored",
            "--max-grasps-per-hand",
            "2",
            "--no-progress",
        ),
        *("--json", "--report", str(root / "r.md")),
    ]
    assert main(argv) == 0
    captured = capsys.readouterr()
    lines = captured.out.strip().splitlines()
    assert len(lines) == 1, "stdout holds the JSON object alone"
    out = json.loads(lines[0])
    assert out["per_hand"]["barrett"]["reproduction"]["stored"]["strict"]["n"] == 2
    assert set(out) >= set(strict_run[0]) - {"command"}
    assert "# MachaGrasp evaluation" not in captured.out and "wrote" in captured.err
    assert (root / "r.md").read_text().startswith("# MachaGrasp evaluation")
    assert sorted(p.name for p in root.iterdir()) == ["r.md"]


def test_bad_checkpoints_give_exit_code_2(setup, tmp_path, capsys):
    base = [
        *("evaluate", "--hands", "barrett", "--data", str(setup["test"])),
        *("--out", str(tmp_path / "x.json"), "--report", str(tmp_path / "x.md")),
    ]
    assert main([*base, "--checkpoint", str(tmp_path / "missing.safetensors")]) == 2
    err = capsys.readouterr().err
    assert "checkpoint not found" in err and "Traceback" not in err
    corrupt = tmp_path / "corrupt.safetensors"
    corrupt.write_bytes(np.random.default_rng(0).bytes(500))
    assert main([*base, "--checkpoint", str(corrupt)]) == 2
    err = capsys.readouterr().err
    assert "error:" in err and "Traceback" not in err
    assert main([*base, "--checkpoint", str(setup["ckpt"]), "--margin-sweep", "0,abc"]) == 2
    assert main([*base, "--checkpoint", str(setup["ckpt"]), "--baselines", "graspit"]) == 2
    assert not (tmp_path / "x.json").exists()


# ---------------------------------------------------------------------------------------------------
# Pieces
# ---------------------------------------------------------------------------------------------------
def test_wilson_interval():
    lo, hi = wilson_interval(0, 10)
    assert lo == 0.0 and hi == pytest.approx(0.2775, abs=1e-4)
    lo, hi = wilson_interval(10, 10)
    assert hi == 1.0 and lo == pytest.approx(0.7225, abs=1e-4)
    lo, hi = wilson_interval(45, 50)
    assert lo == pytest.approx(0.7864, abs=1e-3) and hi == pytest.approx(0.9565, abs=1e-3)
    for k in range(0, 21):  # symmetric in successes <-> failures, contains the rate
        lo, hi = wilson_interval(k, 20)
        lo2, hi2 = wilson_interval(20 - k, 20)
        assert lo <= k / 20 <= hi
        assert math.isclose(lo, 1 - hi2, abs_tol=1e-12) and math.isclose(hi, 1 - lo2, abs_tol=1e-12)
    assert wilson_interval(0, 0) == (0.0, 1.0)


def test_nearest_neighbour_finds_a_training_grasp_itself(setup):
    train = load_grasps(setup["train"])
    base = HandBaselines.from_grasps(train, 0, 8)
    assert base.q.shape == (len(train), 8)
    assert np.allclose(base.mean_q, train.q[:, :8].mean(axis=0))
    desc = np.stack([object_descriptor(p) for p in train.points])
    for i in range(len(train)):
        q = base.nearest(train.T_object_wrist[i : i + 1], desc[train.object_index[i]])
        assert np.allclose(q[0], train.q[i, :8])


def test_descriptor_and_pose_features():
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(2000, 3)) * [0.05, 0.02, 0.01]
    d = object_descriptor(pts)
    assert d.shape == (6,) and np.all(np.diff(d[:3]) <= 0)
    R = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    assert np.allclose(object_descriptor(pts @ R.T), d)  # rotation invariant
    T = np.eye(4)[None].repeat(2, 0)
    T[1, :3, 3] = [0.1, 0.2, 0.3]
    f = pose_features(T)
    assert (
        f.shape == (2, 9)
        and np.allclose(f[1, :3], [0.1, 0.2, 0.3])
        and np.allclose(f[0, 3:], [1, 0, 0, 0, 1, 0])
    )


def test_resolve_hands_notes_missing_real_hands():
    notes: list[str] = []
    hands = resolve_hands(("barrett", "shared:no_such_hand"), notes)
    assert list(hands) == ["barrett"]
    assert notes and "no_such_hand" in notes[0]
    with pytest.raises(ConfigError):
        resolve_hands(("shared:no_such_hand",), [])


def test_resolve_hands_finds_the_more_hands_by_name(monkeypatch, tmp_path):
    """``more:NAME`` is a hand of ../shared/assets/more_hands and ``more`` all of them; where the folder is
    absent each is skipped with a note naming it."""
    from machagrasp.hand import more_hands

    table = more_hands()
    if table:
        name = sorted(table)[0]
        notes: list[str] = []
        assert resolve_hands((f"more:{name}",), notes) == {f"more:{name}": table[name]} and not notes
        assert list(resolve_hands(("more",), [])) == [f"more:{n}" for n in sorted(table)]
    monkeypatch.setenv("MACHAGRASP_SHARED_ASSETS", str(tmp_path))  # an empty folder: no real hands
    notes = []
    assert list(resolve_hands(("barrett", "more:panda_gripper"), notes)) == ["barrett"]
    assert notes == ["skipped more:panda_gripper: the real hands in ../shared/assets/more_hands are absent"]
