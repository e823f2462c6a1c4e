"""The viewer's "Adapt to this hand", without a browser: ``machagrasp adapt --progress-file``, the job that runs
adapt in a child process (:class:`app._adapt_jobs.AdaptJob`), and the viewer's panel around it.

A real adapt run takes minutes, so the child is a stand-in script (``FAKE_ADAPT``) that takes the viewer's real
``machagrasp adapt`` command line, writes its progress with adapt's own writer and prints a summary in the
``--json`` shape; that the command line is one ``machagrasp adapt`` accepts is checked by parsing it with the
command's own parser and running its checks before any work.
"""

from __future__ import annotations

import dataclasses
import json
import os
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

import pytest

from app import GraspViewer, ViewerConfig
from app._adapt_jobs import AdaptJob, AdaptOutcome, AdaptProgress, AdaptRequest, last_line, read_progress
from app._adapt_panel import QUICK, SIZES, adapt_command, eta_seconds, eta_text, hand_spec, kept_share
from app._archive import UnpackedHand
from app._state import HandOrigin
from app.bench import free_port
from machagrasp.adapt._progress import report_done, report_progress
from machagrasp.errors import MachaGraspError
from machagrasp.hand import HandConfig

FAKE_ADAPT = r'''
"""Stands in for `machagrasp adapt`: MODE, then the adapt options the viewer passes."""
import argparse, json, shutil, subprocess, sys, time
from pathlib import Path

from machagrasp.adapt._progress import report_done, report_progress

mode = sys.argv[1]
ap = argparse.ArgumentParser()
for name in ("--hand", "--out", "--checkpoint", "--progress-file"):
    ap.add_argument(name, required=True)
opts, _ = ap.parse_known_args(sys.argv[2:])
out, pf = Path(opts.out), Path(opts.progress_file)
(out / "argv.json").write_text(json.dumps(sys.argv[2:]))
if mode == "fail":
    print("synthesis:  40%|####      | 2/5 [00:03<00:04]\r", file=sys.stderr)
    print("error: the closing oracle found 3 stable grasps of hand in 40 attempts", file=sys.stderr)
    sys.exit(2)
if mode == "hang":  # a worker in the same process group, like adapt's synthesis pool
    child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    report_progress(pf, "synthesis", 1, 5, "shard")
    (out / "pids").write_text(f"{child.pid}")
    time.sleep(60)
report_progress(pf, "synthesis", 5, 5, "shard")
report_progress(pf, "finetune", 3, 10, "epoch")
while mode == "wait" and not (out / "release").exists():
    time.sleep(0.02)
report_progress(pf, "evaluation", 2, 2, "object")
shutil.copyfile(opts.checkpoint, out / "adapted.safetensors")
report_done(pf, out / "adapted.safetensors")
method = lambda k, n: {"n": n, "successes": k, "rate": k / n, "ci95": [0.1, 0.5]}
print(json.dumps({
    "checkpoint": str(out / "adapted.safetensors"), "hand": opts.hand, "base_name": "KAL",
    "base_trained_on_hand": False, "adapted_name": "KAL" if mode == "base" else "KAL-adapted",
    "kept": "base" if mode == "base" else "finetuned",
    "choice": "kept the base checkpoint" if mode == "base" else "kept the fine-tuned checkpoint",
    "choice_objects": "procedural:2,98", "eval_objects": "procedural:2,99",
    "stages": {"synthesis": {"wall_s": 1.0}, "finetune": {"wall_s": 2.0}},
    "ran": ["synthesis", "finetune"],
    "evaluation": {"objects": 2, "poses": 12, "paired": {"gained": 4, "lost": 1},
                   "methods": {"before": method(3, 12), "after": method(6, 12), "oracle": method(9, 12)}},
}))
'''


@pytest.fixture(scope="module")
def fake_adapt(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("fake") / "fake_adapt.py"
    path.write_text(FAKE_ADAPT)
    return path


def _fake_command(fake: Path, mode: str) -> Callable[[str, Path, Path, Path, Sequence[str]], list[str]]:
    """The viewer's real adapt command line, run by the stand-in instead of ``python -m machagrasp.cli``."""

    def make(hand: str, base: Path, out: Path, progress: Path, options: Sequence[str]) -> list[str]:
        real = adapt_command(hand, base, out, progress, options)
        assert real[1:4] == ["-m", "machagrasp.cli", "adapt"]
        return [sys.executable, str(fake), mode, *real[4:]]

    return make


class Recorder:
    """The job's callbacks, recorded."""

    def __init__(self) -> None:
        self.progress: list[AdaptProgress] = []
        self.done: list[AdaptOutcome] = []
        self.finished = threading.Event()

    def on_progress(self, p: AdaptProgress) -> None:
        self.progress.append(p)

    def on_done(self, outcome: AdaptOutcome) -> None:
        self.done.append(outcome)
        self.finished.set()


def _request(fake: Path, mode: str, out: Path, base: Path) -> AdaptRequest:
    cmd = _fake_command(fake, mode)("robotiq3f", base, out, out / "progress.json", QUICK)
    return AdaptRequest(cmd, out, out / "progress.json", out / "adapted.safetensors", label="robotiq3f")


def _wait_for(cond: Callable[[], bool], timeout: float = 15.0) -> None:
    deadline = time.monotonic() + timeout
    while not cond():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.02)


def _alive(pid: int) -> bool:
    """The process exists and is not a zombie."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] not in ("Z", "X")


@pytest.fixture
def base_ckpt(tmp_path: Path) -> Path:
    path = tmp_path / "base.safetensors"
    path.write_bytes(b"not a real checkpoint: the job only copies it")
    return path


# ---------------------------------------------------------------------------------------------------
# machagrasp adapt --progress-file
# ---------------------------------------------------------------------------------------------------
def test_the_progress_file_holds_the_stage_its_steps_and_the_runs_fraction(tmp_path):
    path = tmp_path / "progress.json"
    report_progress(path, "finetune", 3, 10, "epoch")
    p = read_progress(path)
    assert p == AdaptProgress("running", "finetune", 1, 5, 3, 10, "epoch", 0.466)  # 0.40 + 0.22 * 3 / 10
    assert p.text() == "[2/5] fine-tuning: 3/10 epochs"
    report_progress(path, "synthesis", 7, 5, "shard")  # clipped to the stage's steps
    assert read_progress(path) == AdaptProgress("running", "synthesis", 0, 5, 5, 5, "shard", 0.4)
    report_done(path, tmp_path / "adapted.safetensors")
    d = json.loads(path.read_text())
    assert (d["state"], d["fraction"]) == ("done", 1.0)
    assert d["checkpoint"] == str(tmp_path / "adapted.safetensors")
    report_progress(None, "finetune", 1, 2, "epoch")  # no path: nothing written anywhere
    assert sorted(p.name for p in tmp_path.iterdir()) == ["progress.json"]
    path.write_text('{"state": "running"')  # not a progress object
    assert read_progress(path) is None
    assert read_progress(tmp_path / "missing.json") is None


def test_the_epoch_bar_reports_each_finished_epoch(tmp_path):
    from machagrasp.adapt._stages import EpochBar
    from machagrasp.training.run_log import LOG_COLUMNS

    log = tmp_path / "log.csv"
    row = ",".join(["1"] * len(LOG_COLUMNS)) + "\n"
    log.write_text(",".join(LOG_COLUMNS) + "\n" + row)
    seen: list[int] = []
    with EpochBar(log, 5, "fine-tuning", False, every_s=0.01, on_epoch=seen.append):
        log.write_text(log.read_text() + row + "3,0.1,0.2")  # the third row is being appended
        time.sleep(0.3)
    assert seen == [1, 2]


@pytest.mark.parametrize("size", list(SIZES))
def test_the_viewer_command_is_one_machagrasp_adapt_accepts(size, tmp_path, base_ckpt):
    import tyro

    from machagrasp.adapt import AdaptArgs
    from machagrasp.adapt._run import _check_objects, _check_sizes

    progress = tmp_path / "run" / "progress.json"
    cmd = adapt_command("robotiq3f", base_ckpt, tmp_path / "run", progress, SIZES[size])
    assert cmd[:4] == [sys.executable, "-m", "machagrasp.cli", "adapt"]
    args = tyro.cli(AdaptArgs, args=cmd[4:])
    assert (args.hand, args.out, args.checkpoint, args.progress_file) == (
        "robotiq3f",
        tmp_path / "run",
        base_ckpt,
        progress,
    )
    assert args.json and not args.progress
    _check_sizes(args)
    few_shot, choice, held_out = _check_objects(args)  # training and validation objects, held-out ones new
    if size == "Quick":
        default = AdaptArgs(hand="x", out=Path())
        assert (
            args.epochs < default.epochs and len(few_shot) < 100 and len(held_out) < 40 and len(choice) < 40
        )
        assert args.grasps_per_object * len(few_shot) >= args.min_grasps


def test_the_eta_extrapolates_the_runs_rate_and_waits_for_enough_progress():
    # A steady run, 1 % every 2 s (200 s in all): the estimate is the time left, and falls as it goes.
    times = [10.0, 20.0, 60.0, 100.0, 190.0]
    etas = [eta_seconds(t, t / 200.0) for t in times]
    assert etas == pytest.approx([190.0, 180.0, 140.0, 100.0, 10.0])
    assert etas == sorted(etas, key=float, reverse=True)
    assert [eta_text(e) for e in etas] == ["~3 min left"] * 2 + ["~2 min left", "~2 min left", "~10 s left"]
    # Nothing done yet (or too little, or too soon after the first reading): no estimate.
    assert eta_seconds(30.0, 0.0) is None and eta_seconds(0.0, 0.0) is None
    assert eta_seconds(30.0, 0.01) is None and eta_seconds(1.0, 0.3) is None
    assert eta_seconds(30.0, 0.26, start_fraction=0.25) is None  # a resumed run's kept share is not its work
    assert eta_seconds(30.0, 0.5, start_fraction=0.25) == pytest.approx(60.0)
    assert eta_text(None) == "estimating…"
    # Done.
    assert eta_seconds(50.0, 1.0) == 0.0 and eta_seconds(0.0, 0.0, done=True) == 0.0
    assert eta_text(0.0) == "finishing…"  # every step reported, the summary being written
    assert eta_text(2.0) == "~5 s left" and eta_text(3725.0) == "~1 h 02 min left"


def test_a_stages_first_reading_counts_what_it_found_done_as_kept():
    skipped = AdaptProgress("running", "synthesis", 0, 4, 1, 1, "step", 0.25)  # synthesis found done
    resumed = AdaptProgress("running", "finetune", 1, 4, 5, 10, "epoch", 0.375)  # 5 epochs kept
    later = AdaptProgress("running", "finetune", 1, 4, 6, 10, "epoch", 0.4)
    assert kept_share(None, skipped) == 0.0  # the first reading is where the clock starts
    assert kept_share(skipped, resumed) == pytest.approx(0.125)
    assert kept_share(resumed, later) == 0.0  # an epoch trained


# ---------------------------------------------------------------------------------------------------
# The job
# ---------------------------------------------------------------------------------------------------
def test_the_job_reports_progress_refuses_a_second_run_and_returns_the_summary(
    fake_adapt, tmp_path, base_ckpt
):
    rec = Recorder()
    job = AdaptJob(rec.on_progress, rec.on_done, poll_s=0.02)
    req = _request(fake_adapt, "wait", tmp_path / "run", base_ckpt)
    assert job.start(req)
    _wait_for(lambda: any(p.stage == "finetune" for p in rec.progress))
    assert job.busy and job.state == "running"
    assert job.progress is not None and job.progress.text() == "[2/5] fine-tuning: 3/10 epochs"
    assert not job.start(_request(fake_adapt, "ok", tmp_path / "other", base_ckpt))  # one at a time
    assert not (tmp_path / "other").exists()
    (req.out / "release").touch()
    assert rec.finished.wait(15.0)
    (outcome,) = rec.done
    assert outcome.state == job.state == "succeeded" and outcome.error is None
    assert outcome.result is not None and outcome.result["checkpoint"] == str(req.checkpoint)
    assert req.checkpoint.read_bytes() == base_ckpt.read_bytes()
    assert rec.progress[-1].state == "done" and rec.progress[-1].fraction == 1.0
    assert [p.fraction for p in rec.progress] == sorted(p.fraction for p in rec.progress)


def test_a_failing_run_reports_the_last_line_of_its_stderr(fake_adapt, tmp_path, base_ckpt):
    rec = Recorder()
    job = AdaptJob(rec.on_progress, rec.on_done, poll_s=0.02)
    assert job.start(_request(fake_adapt, "fail", tmp_path / "run", base_ckpt))
    assert rec.finished.wait(15.0)
    (outcome,) = rec.done
    assert outcome.state == "failed" and outcome.returncode == 2 and outcome.result is None
    assert outcome.error == (
        "error: the closing oracle found 3 stable grasps of hand in 40 attempts (exit code 2)"
    )
    assert last_line("a\r b  \n\n") == "b" and last_line("") == ""


def test_cancel_kills_the_process_group_within_a_second_and_a_rerun_runs(fake_adapt, tmp_path, base_ckpt):
    rec = Recorder()
    job = AdaptJob(rec.on_progress, rec.on_done, poll_s=0.02)
    req = _request(fake_adapt, "hang", tmp_path / "run", base_ckpt)
    assert job.start(req)
    pids = req.out / "pids"
    _wait_for(lambda: pids.is_file() and pids.read_text() != "")
    leader, worker = job.pid, int(pids.read_text())
    assert leader is not None and _alive(leader) and _alive(worker)
    t0 = time.monotonic()
    assert job.cancel()
    assert time.monotonic() - t0 < 1.0
    _wait_for(lambda: not _alive(worker), timeout=1.0)  # the worker is reaped by init, maybe a moment later
    assert not _alive(leader)
    assert [o.state for o in rec.done] == ["cancelled"] and job.state == "cancelled" and not job.busy
    assert not job.cancel()  # nothing runs any more
    rec.finished.clear()
    assert job.start(_request(fake_adapt, "ok", tmp_path / "run", base_ckpt))  # the same folder again
    assert rec.finished.wait(15.0) and rec.done[-1].state == "succeeded"


def test_an_upload_is_adapted_from_a_copy_with_the_shown_overrides(tmp_path):
    folder = tmp_path / "upload"
    (folder / "hand").mkdir(parents=True)
    urdf = folder / "hand" / "gripper.urdf"
    urdf.write_text("<robot name='gripper'/>")
    origin = HandOrigin("upload", "hand/gripper.urdf", urdf, UnpackedHand("gripper.zip", folder, urdf))

    @dataclasses.dataclass
    class Shown:
        config: HandConfig

    spec = hand_spec(Shown(HandConfig(approach_axis=(0.0, 0.0, 1.0))), origin, tmp_path / "run")  # type: ignore[arg-type]
    copy = tmp_path / "run" / "hand" / "hand" / "gripper.urdf"
    assert spec == str(copy) and copy.read_text() == urdf.read_text()
    assert HandConfig.load(copy.with_name("gripper.hand.toml")).approach_axis == (0.0, 0.0, 1.0)


# ---------------------------------------------------------------------------------------------------
# The viewer
# ---------------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def viewer(checkpoints: tuple[Path, Path], tmp_path_factory: pytest.TempPathFactory) -> Iterator[GraspViewer]:
    kal, mse = checkpoints
    v = GraspViewer(
        ViewerConfig(
            hand="robotiq3f",
            object="box",
            checkpoint=kal,
            compare=mse,
            port=free_port(),
            adapt_dir=tmp_path_factory.mktemp("adapt"),
        )
    )
    yield v
    v.stop()


def test_the_viewer_loads_the_adapted_checkpoint_and_shows_the_figures(viewer, checkpoints, fake_adapt):
    kal, mse = checkpoints
    viewer.load_checkpoint(kal)
    viewer.load_checkpoint(mse, "compare")
    viewer.adaptation.command = _fake_command(fake_adapt, "ok")
    outcome = viewer.adapt_hand("Quick", wait=True, timeout=30.0)
    assert outcome is not None and outcome.state == "succeeded", outcome
    req = outcome.request
    argv = json.loads((req.out / "argv.json").read_text())
    assert argv[argv.index("--hand") + 1] == "robotiq3f" and argv[argv.index("--checkpoint") + 1] == str(kal)
    assert viewer.state.primary.checkpoint == req.checkpoint
    assert viewer.state.compare.checkpoint == kal  # the base, "before", beside the adapted hand
    assert viewer.panels.model.checkpoint.value == str(req.checkpoint)
    p = viewer.panels.adapt
    assert "| before: KAL (base, zero-shot on this hand) | 3/12 (25%)" in p.result.content
    assert "| after: KAL-adapted (kept: fine-tuned) | 6/12 (50%)" in p.result.content
    assert "**Choice** (procedural:2,98): kept the fine-tuned checkpoint" in p.result.content
    assert "4 gained, 1 lost" in p.result.content
    assert "adapted in" in p.status.content and "compare hand: the base" in p.status.content
    assert not p.start.disabled and p.cancel.disabled and not p.progress.visible
    again = viewer.adapt_hand("Quick", wait=True, timeout=30.0)  # from the adapted model's base again:
    assert again is not None and again.request.out == req.out  # the same folder, which adapt resumes
    argv = json.loads((req.out / "argv.json").read_text())
    assert argv[argv.index("--checkpoint") + 1] == str(kal)


def test_the_viewer_says_when_adapt_kept_the_base(viewer, checkpoints, fake_adapt):
    kal, _ = checkpoints
    viewer.load_checkpoint(kal)
    viewer.adaptation.command = _fake_command(fake_adapt, "base")
    outcome = viewer.adapt_hand("Quick", wait=True, timeout=30.0)
    assert outcome is not None and outcome.state == "succeeded", outcome
    p = viewer.panels.adapt
    assert "The base checkpoint was kept" in p.status.content
    assert "| after: KAL (kept: the base) | 6/12 (50%)" in p.result.content
    assert "| fine-tuned (discarded) |" not in p.result.content  # the summary has no such row


def test_the_viewer_refuses_a_second_adaptation_and_cancels(viewer, checkpoints, fake_adapt):
    viewer.load_checkpoint(checkpoints[0])
    viewer.adaptation.command = _fake_command(fake_adapt, "wait")
    viewer.adapt_hand("Standard")
    p = viewer.panels.adapt
    assert p.start.disabled and not p.cancel.disabled
    _wait_for(lambda: "fine-tuning: 3/10 epochs" in p.status.content)
    assert "estimating…" in p.status.content  # the stand-in's readings come at once: too soon for an ETA
    with pytest.raises(MachaGraspError, match=r"already running.*one runs at a time"):
        viewer.adapt_hand("Quick")
    assert viewer.cancel_adaptation()
    assert viewer.adaptation.job.state == "cancelled"
    assert "cancelled" in p.status.content and "resumes" in p.status.content
    assert not p.start.disabled and p.cancel.disabled
    assert not viewer.cancel_adaptation()


def test_a_failed_adaptation_shows_its_error_and_keeps_the_model(viewer, checkpoints, fake_adapt):
    kal = checkpoints[0]
    viewer.load_checkpoint(kal)
    viewer.adaptation.command = _fake_command(fake_adapt, "fail")
    outcome = viewer.adapt_hand("Quick", wait=True, timeout=30.0)
    assert outcome is not None and outcome.state == "failed"
    status = viewer.panels.adapt.status.content
    assert status.startswith("**Error:** adapting robotiq3f failed: error: the closing oracle found 3")
    assert "exit code 2" in status and "Traceback" not in status
    assert viewer.state.primary.checkpoint == kal


def test_unsaved_overrides_of_a_bundled_hand_are_refused(viewer, checkpoints, fake_adapt):
    viewer.load_checkpoint(checkpoints[0])
    viewer.adaptation.command = _fake_command(fake_adapt, "ok")
    shown = viewer.hand.config
    viewer.apply_overrides(dataclasses.replace(shown, approach_axis=(0.0, 0.0, 1.0)))
    try:
        with pytest.raises(MachaGraspError, match=r"overrides that are not in its \.hand\.toml"):
            viewer.adapt_hand("Quick")
        assert not viewer.adaptation.job.busy
    finally:
        viewer.apply_overrides(shown)


def test_a_model_without_a_checkpoint_file_is_refused(tmp_path):
    from app._adapt_panel import HandAdaptation

    class Panel:
        size = type("V", (), {"value": "Quick"})()

    class State:
        lock = threading.RLock()
        hand = origin = None
        primary = type("S", (), {"checkpoint": None})()

    adaptation = HandAdaptation(Panel(), State(), lambda: tmp_path, lambda o: "")  # type: ignore[arg-type]
    with pytest.raises(MachaGraspError, match="not a checkpoint file"):
        adaptation.start()
    with pytest.raises(MachaGraspError, match="unknown run size"):
        adaptation.start("Huge")
    assert os.listdir(tmp_path) == []


def test_a_result_for_a_hand_no_longer_shown_is_not_loaded(viewer, checkpoints, fake_adapt):
    kal = checkpoints[0]
    viewer.load_checkpoint(kal)
    viewer.adaptation.command = _fake_command(fake_adapt, "wait")
    req = viewer.adaptation.start("Quick")
    try:
        viewer.load_hand("barrett")
        (req.out / "release").touch()
        assert viewer.adaptation.job.wait(15.0)
        assert viewer.adaptation.job.state == "succeeded"
        assert viewer.state.primary.checkpoint == kal
        status = viewer.panels.adapt.status.content
        assert "The hand changed while it ran: show **robotiq3f** again" in status
        assert "| after: KAL-adapted" in viewer.panels.adapt.result.content  # the figures still show
    finally:
        viewer.cancel_adaptation()
        viewer.load_hand("robotiq3f")
