"""``machagrasp adapt``: a tiny end-to-end run on a bundled hand (its outputs, the printed table, the
resume that skips finished stages, the refusals), and ``predict`` on the checkpoint it writes."""

from __future__ import annotations

import contextlib
import io
import json
import shutil
import time
from pathlib import Path

import numpy as np
import pytest

from machagrasp.checkpoint import read_meta
from machagrasp.cli import main as cli_main
from machagrasp.hand import load_hand
from machagrasp.paths import static_assets

HAND = "robotiq3f"
"""A bundled hand the shipped base checkpoint was not trained on."""
BASE = static_assets() / "checkpoints" / "kal.safetensors"
"""adapt's default base checkpoint."""

TINY = [
    "--hand", HAND,
    "--objects", "procedural:6,2",  # 5 training objects and 1 validation object
    "--grasps-per-object", "3",
    "--proposals-per-object", "6",
    "--objects-per-shard", "3",
    "--min-grasps", "5",
    "--epochs", "2",
    "--batch-size", "16",
    "--n-rotations", "2",
    "--calibration-grasps", "4",
    "--margins", "0",
    "--refine-bands", "0", "2",
    "--choice-objects", "procedural:3,98",
    "--eval-objects", "procedural:2,99",
    "--eval-proposals", "3",
    "--workers", "1",
]  # fmt: skip


def _adapt(out: Path, *extra: str) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of ``machagrasp adapt`` on the tiny sizes."""
    stdout, stderr = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
        code = cli_main(["adapt", "--out", str(out), *TINY, *extra])
    return code, stdout.getvalue(), stderr.getvalue()


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory) -> tuple[Path, str]:
    """(run folder, what the command printed) of one tiny adapt run (about a minute on 2 cores)."""
    out = tmp_path_factory.mktemp("adapt") / "run"
    code, stdout, stderr = _adapt(out, "--progress-file", str(out.parent / "progress.json"))
    assert code == 0, stderr[-3000:]
    return out, stdout


@pytest.fixture
def run_copy(tiny_run, tmp_path) -> Path:
    """A copy of the tiny run to resume or change."""
    shutil.copytree(tiny_run[0], tmp_path / "run")
    return tmp_path / "run"


def _mtimes(out: Path) -> dict[str, float]:
    return {str(p.relative_to(out)): p.stat().st_mtime_ns for p in sorted(out.rglob("*")) if p.is_file()}


def test_every_stage_leaves_its_output(tiny_run):
    out, _ = tiny_run
    hand = load_hand(HAND)
    manifest = json.loads((out / "data" / "manifest.json").read_text())
    assert manifest["config"]["preshapes"] == 1 and manifest["hands"][0]["urdf_hash"] == hand.urdf_hash
    assert len(list((out / "data" / "shards").glob("*.npz"))) == manifest["n_shards"] == 2
    assert (out / "finetune" / "best.safetensors").is_file()
    meta = read_meta(out / "finetuned.safetensors")
    assert meta["hands"] == [HAND] and "few-shot" in meta["name"]
    calibration = json.loads((out / "calibration.json").read_text())
    assert meta["calibration"]["best_label"] == calibration["best_label"]
    assert set(meta["decode_per_hand"]) == {hand.urdf_hash}
    record = json.loads((out / "adapt.json").read_text())
    assert list(record["stages"]) == ["synthesis", "finetune", "calibration", "choice", "evaluation"]
    for entry in record["stages"].values():
        assert entry["wall_s"] > 0 and entry["cpu_s"] >= 0
    assert record["stages"]["synthesis"]["generator"] == "single-pre-shape oracle"


def test_the_progress_file_ends_done_with_the_checkpoint(tiny_run):
    out, _ = tiny_run
    d = json.loads((out.parent / "progress.json").read_text())
    assert (d["state"], d["stage"], d["fraction"]) == ("done", "evaluation", 1.0)
    assert d["checkpoint"] == str(out / "adapted.safetensors")


def test_before_and_after_are_tested_at_the_same_poses(tiny_run):
    out, _ = tiny_run
    ev = json.loads((out / "evaluation.json").read_text())
    assert [r["object"] for r in ev["per_object"]] == _held_out_ids()
    methods = ev["summary"]["methods"]
    assert set(methods) == {"before", "after", "finetuned", "oracle"}
    n = ev["summary"]["poses"]
    assert n == sum(r["poses"] for r in ev["per_object"]) > 0
    kept = {"base": "before", "finetuned": "finetuned"}[ev["summary"]["kept"]]
    for r in ev["per_object"]:
        assert len(r["before"]["success"]) == len(r["finetuned"]["success"]) == len(r["oracle"]["success"])
        assert r["after"] == r[kept]
    for m in methods.values():
        assert (
            m["n"] == n
            and m["successes"] == round(m["rate"] * n)
            and m["ci95"][0] <= m["rate"] <= m["ci95"][1]
        )
    gained = sum(
        a and not b for r in ev["per_object"] for a, b in zip(r["after"]["success"], r["before"]["success"])
    )
    assert ev["summary"]["paired"]["gained"] == gained


def _ids(spec: str) -> list[str]:
    from machagrasp.adapt import TRAIN_FAMILIES
    from machagrasp.data._objects import object_ids_for

    return object_ids_for(spec, TRAIN_FAMILIES)


def _held_out_ids() -> list[str]:
    return _ids("procedural:2,99")


def test_the_table_names_the_checkpoint_and_the_counts(tiny_run):
    out, stdout = tiny_run
    assert f"adapted checkpoint: {out / 'adapted.safetensors'}" in stdout
    assert f"--checkpoint {out / 'adapted.safetensors'}" in stdout
    methods = json.loads((out / "evaluation.json").read_text())["summary"]["methods"]
    lines = {line.split(":")[0].strip(): line for line in stdout.splitlines() if "/" in line and "%" in line}
    for key, label in (("before", "before"), ("after", "after"), ("oracle", "closing oracle (reference)")):
        line = next(v for k, v in lines.items() if k.startswith(label))
        assert f"{methods[key]['successes']}/{methods[key]['n']}" in line, line
    assert "zero-shot on this hand" in stdout and "single-pre-shape oracle" in stdout
    choice = json.loads((out / "choice.json").read_text())["choice"]
    assert f"choice (procedural:3,98): {choice['reason']}" in stdout
    for stage in ("synthesis", "finetune", "calibration", "choice", "evaluation", "total"):
        assert any(line.split()[:1] == [stage] for line in stdout.splitlines()), stage


def test_a_second_run_skips_every_finished_stage(run_copy):
    before = _mtimes(run_copy)
    code, stdout, stderr = _adapt(run_copy)
    assert code == 0, stderr[-2000:]
    assert stdout.count("(done before)") == 5 and stdout.count("(done before this run)") == 5
    after = _mtimes(run_copy)
    assert {k: v for k, v in after.items() if k != "adapt.json"} == {
        k: v for k, v in before.items() if k != "adapt.json"
    }


def test_a_missing_evaluation_is_rerun_alone_and_reproduced(run_copy):
    """Only the stage whose output is gone runs again, with the same poses and the same verdicts."""
    old = json.loads((run_copy / "evaluation.json").read_text())
    (run_copy / "evaluation.json").unlink()
    ckpt_mtime = (run_copy / "adapted.safetensors").stat().st_mtime_ns
    code, stdout, stderr = _adapt(run_copy)
    assert code == 0, stderr[-2000:]
    assert stdout.count("(done before)") == 4
    assert (run_copy / "adapted.safetensors").stat().st_mtime_ns == ckpt_mtime
    assert json.loads((run_copy / "evaluation.json").read_text())["per_object"] == old["per_object"]


def test_a_finished_stage_with_other_options_is_refused(run_copy):
    code, _, stderr = _adapt(run_copy, "--epochs", "3")
    lines = [line for line in stderr.splitlines() if line.strip()]
    assert code == 2 and len(lines) == 1 and "finetune" in lines[0] and "epochs" in lines[0], stderr


def test_too_few_stable_grasps_stop_before_fine_tuning(run_copy):
    code, _, stderr = _adapt(run_copy, "--min-grasps", "100000")
    lines = [line for line in stderr.splitlines() if line.strip()]
    assert code == 2 and len(lines) == 1 and "stable grasps" in lines[0] and "hand inspect" in lines[0]


@pytest.mark.parametrize(
    ("extra", "words"),
    [
        (["--eval-objects", "procedural:6,2"], "objects of --eval-objects are also objects of --objects"),
        (["--choice-objects", "procedural:2,99"], "of --eval-objects are also objects of --choice-objects"),
        (["--objects", "procedural:6,1"], "no validation object"),
        (["--epochs", "0"], "--epochs must be at least 1"),
        (["--refine-bands", "3", "2"], "min_depth < tolerance"),
        (["--checkpoint", "/nonexistent/base.safetensors"], "checkpoint not found"),
    ],
)
def test_bad_options_are_refused_before_any_work(tmp_path, extra, words):
    code, _, stderr = _adapt(tmp_path / "run", *extra)
    lines = [line for line in stderr.splitlines() if line.strip()]
    assert code == 2 and len(lines) == 1 and words in lines[0], stderr
    assert not (tmp_path / "run").exists()


def test_predict_loads_the_adapted_checkpoint(tiny_run, capsys):
    from machagrasp.predict import MachaGrasp

    out, _ = tiny_run
    ckpt = out / "adapted.safetensors"
    argv = ["predict", "--hand", HAND, "--object", "mug", "--checkpoint", str(ckpt), "--proposals", "2"]
    assert cli_main([*argv, "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    hand = load_hand(HAND)
    assert printed["checkpoint"] == str(ckpt) and printed["model"] == read_meta(ckpt)["name"]
    assert len(printed["predictions"]) == 2 and all(len(p["q"]) == hand.dof for p in printed["predictions"])
    finetuned = out / "finetuned.safetensors"
    model = MachaGrasp.from_checkpoint(finetuned)
    assert model.decode_mode(hand).label == read_meta(finetuned)["calibration"]["best_label"]


def _tensors(path: Path) -> dict:
    from safetensors.torch import load_file

    return load_file(str(path))


def _same_weights(a: Path, b: Path) -> bool:
    ta, tb = _tensors(a), _tensors(b)
    return ta.keys() == tb.keys() and all(bool((ta[k] == tb[k]).all()) for k in ta)


def test_the_result_is_the_checkpoint_the_choice_kept(tiny_run):
    """adapted.safetensors holds the kept checkpoint's weights and the decision; the decision follows from
    the choice objects' paired verdicts."""
    from machagrasp.adapt._choice import choose
    from machagrasp.adapt._heldout import successes

    out, _ = tiny_run
    recorded = json.loads((out / "choice.json").read_text())
    per_object = recorded["per_object"]
    assert [r["object"] for r in per_object] == _ids("procedural:3,98")
    assert not set(_ids("procedural:3,98")) & set(_held_out_ids())
    again = choose(successes(per_object, "base"), successes(per_object, "finetuned"), len(per_object))
    assert again.record() == recorded["choice"]
    kept = out / "finetuned.safetensors" if again.kept == "finetuned" else BASE
    assert _same_weights(out / "adapted.safetensors", kept)
    meta = read_meta(out / "adapted.safetensors")
    assert meta["adapt_choice"]["kept"] == again.kept and meta["adapt_choice"]["reason"] == again.reason
    assert meta["name"] == read_meta(kept)["name"]


def test_a_fine_tuned_checkpoint_that_holds_fewer_is_discarded(run_copy):
    """A fine-tuned checkpoint made worse (its calibrated decode replaced by none, so its articulations are the
    network's alone): the choice stage reruns, keeps the base, and says so; the report's "after" is the base."""
    from machagrasp.checkpoint import load_checkpoint, save_checkpoint

    hand = load_hand(HAND)
    net, meta = load_checkpoint(run_copy / "finetuned.safetensors")
    alone = {"margin": 0.0, "refine": False, "min_depth": 0.0, "tolerance": 0.002}
    meta = {**meta, "decode_margin": 0.0, "refine": False, "decode_per_hand": {hand.urdf_hash: alone}}
    save_checkpoint(run_copy / "finetuned.safetensors", net, meta)
    (run_copy / "adapted.safetensors").unlink()
    code, stdout, stderr = _adapt(run_copy)
    assert code == 0, stderr[-2000:]
    assert stdout.count("(done before)") == 3  # synthesis, fine-tuning, calibration
    choice = json.loads((run_copy / "choice.json").read_text())["choice"]
    assert choice["kept"] == "base" and choice["finetuned"] < choice["base"], choice
    assert "kept the base checkpoint, the fine-tuned one holds fewer" in stdout
    assert _same_weights(run_copy / "adapted.safetensors", BASE)
    ev = json.loads((run_copy / "evaluation.json").read_text())["summary"]
    assert ev["kept"] == "base" and ev["methods"]["after"] == ev["methods"]["before"]
    assert ev["paired"] == {"gained": 0, "lost": 0}
    assert "after: KAL (kept: the base)" in stdout and "fine-tuned (discarded)" in stdout


def test_the_choice_keeps_the_fine_tuned_checkpoint_only_where_it_holds_more_beyond_chance():
    from machagrasp.adapt._choice import choose, sign_test

    base = np.zeros(40, bool)
    base[:20] = True
    better = base.copy()
    better[20:26] = True  # 6 gained, 0 lost: p = 1/64
    c = choose(base, better, 5)
    assert (c.kept, c.gained, c.lost, c.base, c.finetuned, c.poses) == ("finetuned", 6, 0, 20, 26, 40)
    assert c.reason.startswith("kept the fine-tuned checkpoint") and "6 gained, 0 lost" in c.reason
    assert c.p_value == pytest.approx(1 / 64, abs=1e-4)
    slightly = base.copy()
    slightly[20:24] = True  # 4 gained, 0 lost: p = 1/16, within chance
    c = choose(base, slightly, 5)
    assert c.kept == "base" and "holds more, but within chance (p = 0.062" in c.reason
    swapped = base.copy()
    swapped[0], swapped[20] = False, True  # 1 gained, 1 lost
    assert choose(base, swapped, 5).kept == "base" and "holds no more" in choose(base, swapped, 5).reason
    worse = base.copy()
    worse[:5] = False
    assert choose(base, worse, 5).kept == "base" and "holds fewer" in choose(base, worse, 5).reason
    assert sign_test(5, 0) == pytest.approx(1 / 32) and sign_test(0, 0) == 1.0
    assert sign_test(3, 3) == pytest.approx(42 / 64)
    with pytest.raises(ValueError, match="unequal length"):
        choose(base, better[:3], 1)


def test_the_report_tests_the_poses_evaluate_tests(tiny_run):
    """``machagrasp evaluate`` with the same seed proposes the same wrist poses on each report object and
    gets the same verdicts for the base checkpoint as the report's "before" row."""
    from machagrasp.adapt._heldout import poses_digest
    from machagrasp.data import cached_object
    from machagrasp.evaluation._job import Job, Unit, Worker
    from machagrasp.evaluation._unit import evaluate_unit
    from machagrasp.predict import MachaGrasp
    from machagrasp.sim import HoldTester, evaluation_proposals

    out, _ = tiny_run
    base = BASE
    job = Job(
        checkpoints=(("kal", str(base)),),
        hands={HAND: HAND},
        baselines={},
        methods=(),
        protocols=("strict",),
        proposals_per_object=3,
        seed=0,
        margins=(),
        threads=1,
    )
    worker = Worker(job, models={"kal": MachaGrasp.from_checkpoint(base)})
    hand = load_hand(HAND)
    for r in json.loads((out / "evaluation.json").read_text())["per_object"]:
        unit = Unit(HAND, r["object"], np.zeros((0, 4, 4)), np.zeros((0, hand.dof)), proposals=True)
        res = evaluate_unit(worker, unit)
        assert res["n_proposals"] == r["poses"]
        row = next(x for x in res["records"] if x["method"] == "kal" and x["metric"] == "proposal")
        assert row["success"].tolist() == r["before"]["success"]
        obj = cached_object(r["object"])
        props, _ = evaluation_proposals(HoldTester(hand, obj).scene, obj, r["object"], 3, 0)
        assert poses_digest(props.T_object_wrist) == r["poses_sha1"]


def test_the_epoch_bar_counts_only_complete_log_rows(tmp_path):
    from machagrasp.adapt._stages import EpochBar
    from machagrasp.training.run_log import LOG_COLUMNS

    log = tmp_path / "log.csv"
    row = ",".join(["1"] * len(LOG_COLUMNS)) + "\n"
    log.write_text(",".join(LOG_COLUMNS) + "\n" + row)
    with EpochBar(log, 5, "fine-tuning", True, every_s=0.01) as bar:
        assert bar.bar.n == 1
        log.write_text(log.read_text() + row + "3,0.1,0.2")  # the third row is being appended
        time.sleep(0.3)
        assert bar.bar.n == 2
    assert bar.bar.n == 2
