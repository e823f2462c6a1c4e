"""Training, resuming, DDP, fine-tuning, checkpoints and the inference API, on a tiny synthetic data set."""

from __future__ import annotations

import csv
import dataclasses
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from machagrasp.checkpoint import load_checkpoint, save_checkpoint
from machagrasp.cli import main as cli_main
from machagrasp.data import load_grasps
from machagrasp.errors import CheckpointError, ConfigError
from machagrasp.hand import load_hand
from machagrasp.objects import procedural
from machagrasp.predict import MachaGrasp
from machagrasp.training import TrainConfig, train
from machagrasp.training.train import local_point_table


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory) -> Path:
    """Two hands on 12 procedural objects (a few hundred grasps, ~1 min on 2 cores)."""
    out = tmp_path_factory.mktemp("data") / "tiny"
    assert (
        cli_main(
            [
                "synth",
                "--out",
                str(out),
                "--hands",
                "barrett",
                "robotiq3f",
                "--objects",
                "procedural:12,5",
                "--families",
                "box",
                "cylinder",
                "sphere",
                "--proposals-per-object",
                "6",
                "--workers",
                "2",
                "--objects-per-shard",
                "3",
            ]
        )
        == 0
    )
    return out


def _train(data: Path, out: Path, **kw) -> dict:
    cfg = TrainConfig(
        data=(data,),
        out=out,
        epochs=kw.pop("epochs", 3),
        batch_size=16,
        n_rotations=2,
        warmup_epochs=1,
        threads=1,
        **kw,
    )
    return train(cfg, progress=False)


def test_train_kal_writes_run_and_learns(tiny_data, tmp_path):
    summary = _train(tiny_data, tmp_path / "run", epochs=6)
    run = tmp_path / "run"
    for name in (
        "config.json",
        "log.csv",
        "loss.png",
        "last.safetensors",
        "best.safetensors",
        "state.pt",
        "summary.json",
    ):
        assert (run / name).is_file(), name
    rows = list(csv.DictReader((run / "log.csv").open()))
    assert len(rows) == 6
    assert float(rows[-1]["train_loss"]) < float(rows[0]["train_loss"])
    assert summary["peak_rss_mb"] < 8000
    net, meta = load_checkpoint(run / "best.safetensors")
    assert meta["loss"] == "kal" and set(meta["hands"]) == {"barrett", "robotiq3f"}
    assert meta["preset"] == "cpu"  # --preset auto, resolved for the CPU
    assert not net.training


def test_resume_continues_the_log(tiny_data, tmp_path):
    out = tmp_path / "run"
    _train(tiny_data, out, epochs=2)
    with pytest.raises(ConfigError):
        _train(tiny_data, out, epochs=3)  # not without --resume
    _train(tiny_data, out, epochs=3, resume=True)
    rows = list(csv.DictReader((out / "log.csv").open()))
    assert [int(r["epoch"]) for r in rows] == [1, 2, 3]


def test_resume_of_a_finished_run_keeps_its_summary(tiny_data, tmp_path):
    """Resuming a run that has no epoch left trains nothing and must not blank ``summary.json``; with the
    summary gone, it is rebuilt from the saved state."""
    out = tmp_path / "run"
    first = _train(tiny_data, out, epochs=1)
    written = json.loads((out / "summary.json").read_text())
    assert written == first and written["epochs"] == 1
    again = _train(tiny_data, out, epochs=1, resume=True)
    assert again == first and json.loads((out / "summary.json").read_text()) == first
    (out / "summary.json").unlink()
    rebuilt = _train(tiny_data, out, epochs=1, resume=True)
    assert set(rebuilt) == set(first) and rebuilt["epochs"] == 1
    assert rebuilt["best_val_loss"] == first["best_val_loss"]
    assert rebuilt["val"]["loss"] == pytest.approx(first["val"]["loss"], rel=1e-5)
    assert json.loads((out / "summary.json").read_text()) == rebuilt
    assert len(list(csv.DictReader((out / "log.csv").open()))) == 1


def test_feature_cache_is_written_atomically(tiny_data, tmp_path, monkeypatch):
    """A write that dies half way leaves no cache behind (not half of one that the next run trips on)."""
    real_save = torch.save

    def dies_half_way(obj, f, *args, **kwargs):
        buf = io.BytesIO()
        real_save(obj, buf)
        half = buf.getvalue()[: len(buf.getvalue()) // 2]
        if isinstance(f, str | os.PathLike):
            Path(f).write_bytes(half)
        else:
            f.write(half)
        raise OSError("no space left on device")

    monkeypatch.setattr(torch, "save", dies_half_way)
    with pytest.raises(OSError, match="no space"):
        _train(tiny_data, tmp_path / "run", epochs=1)
    assert not (tmp_path / "run" / "feature_cache.pt").exists()
    assert not [p.name for p in (tmp_path / "run").iterdir() if "feature_cache" in p.name]


def test_truncated_feature_cache_is_named_and_rebuilt(tiny_data, tmp_path):
    from machagrasp.training.features import read_feature_cache

    out = tmp_path / "run"
    _train(tiny_data, out, epochs=1)
    cache = out / "feature_cache.pt"
    ids = torch.load(cache, weights_only=True)["object_ids"]
    data = cache.read_bytes()
    cache.write_bytes(data[: len(data) // 2])
    with pytest.raises(CheckpointError, match="feature cache") as err:
        read_feature_cache(cache, ids)
    assert "feature_cache.pt" in str(err.value) and "training state" not in str(err.value)
    with pytest.warns(UserWarning, match="rebuilding the feature cache.*feature_cache.pt"):
        _train(tiny_data, out, epochs=2, resume=True)
    assert read_feature_cache(cache, ids).shape[:2] == (len(ids), 2)
    assert [int(r["epoch"]) for r in csv.DictReader((out / "log.csv").open())] == [1, 2]


def test_finetune_forwards_every_training_option(tmp_path):
    """``finetune`` takes every option a training run shares (weight decay, rotations, robust-only and the
    split seed among them) and passes each on; the network's own options come from the base checkpoint."""
    import tyro

    from machagrasp.model import MachaGraspNet, ModelConfig
    from machagrasp.training import RunOptions, TrainConfig
    from machagrasp.training.finetune import SET_FROM_CHECKPOINT, FinetuneArgs, finetune_config

    base = tmp_path / "base.safetensors"
    save_checkpoint(base, MachaGraspNet(ModelConfig.cpu()), {"name": "BASE", "loss": "mse", "n_points": 512})
    argv = ["--checkpoint", str(base), "--hand", "robotiq3f", "--data", "d1", "d2", "--out", "ft"]
    argv += ["--weight-decay", "0.5", "--n-rotations", "3", "--robust-only", "--split-seed", "7"]
    args = tyro.cli(FinetuneArgs, args=argv)
    cfg = finetune_config(args)
    assert (cfg.weight_decay, cfg.n_rotations, cfg.robust_only, cfg.split_seed) == (0.5, 3, True, 7)
    assert (cfg.epochs, cfg.batch_size, cfg.lr, cfg.warmup_epochs) == (60, 64, 3e-4, 3)  # few-shot defaults
    assert cfg.loss == "mse" and cfg.name == "BASE few-shot robotiq3f" and cfg.n_points == 512
    assert cfg.hands == ("robotiq3f",) and cfg.init_checkpoint == base
    assert cfg.data == (Path("d1"), Path("d2")) and cfg.out == Path("ft")
    # every training option is a fine-tuning option too, or one that fine-tuning sets from the checkpoint
    ft_fields = {f.name for f in dataclasses.fields(FinetuneArgs)}
    for f in dataclasses.fields(TrainConfig):
        assert f.name in ft_fields or f.name in SET_FROM_CHECKPOINT, f.name
    # and each shared one is passed on as given
    changed = {"threads": 3, "resume": True, "freeze_morphology": True, "log_every": 5, "seed": 4}
    cfg = finetune_config(dataclasses.replace(args, loss="kal", name="N", **changed))
    for f in dataclasses.fields(RunOptions):
        assert getattr(cfg, f.name) == getattr(args, f.name) or f.name in changed, f.name
    assert all(getattr(cfg, k) == v for k, v in changed.items()) and (cfg.loss, cfg.name) == ("kal", "N")


def test_mse_ablation_and_finetune(tiny_data, tmp_path):
    _train(tiny_data, tmp_path / "base", loss="mse", hands=("barrett",), epochs=2)
    assert (
        cli_main(
            [
                "finetune",
                "--checkpoint",
                str(tmp_path / "base" / "best.safetensors"),
                "--hand",
                "robotiq3f",
                "--data",
                str(tiny_data),
                "--out",
                str(tmp_path / "ft"),
                "--epochs",
                "2",
                "--batch-size",
                "16",
                "--threads",
                "1",
            ]
        )
        == 0
    )
    _, meta = load_checkpoint(tmp_path / "ft" / "best.safetensors")
    assert meta["loss"] == "mse" and meta["hands"] == ["robotiq3f"] and "few-shot" in meta["name"]


def test_ddp_two_processes(tiny_data, tmp_path):
    """torchrun --nproc_per_node 2 (gloo): both ranks train, rank 0 writes the run."""
    out = tmp_path / "ddp"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    cmd = [
        sys.executable,
        "-m",
        "torch.distributed.run",
        "--nproc_per_node",
        "2",
        "--master_port",
        "29533",
        "-m",
        "machagrasp.cli",
        "train",
        "--data",
        str(tiny_data),
        "--out",
        str(out),
        "--epochs",
        "2",
        "--batch-size",
        "8",
        "--n-rotations",
        "2",
        "--threads",
        "1",
        "--warmup-epochs",
        "1",
    ]
    res = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-2000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["world_size"] == 2 and summary["epochs"] == 2


def test_inference_api_caches_and_respects_limits(tiny_data, tmp_path):
    _train(tiny_data, tmp_path / "run", epochs=1)
    model = MachaGrasp.from_checkpoint(tmp_path / "run" / "best.safetensors")
    hand = load_hand("robotiq3f")
    obj = procedural.generate("mug", 3)
    T = np.tile(np.eye(4), (5, 1, 1))
    T[:, 2, 3] = np.linspace(0.1, 0.2, 5)
    pred = model.predict(hand, obj, T)
    assert pred.q.shape == (5, hand.dof) and pred.amplitudes.shape == (5, 9)
    assert np.all(pred.q >= hand.lower - 1e-9) and np.all(pred.q <= hand.upper + 1e-9)
    single = model.predict(hand, obj, T[2])
    assert np.allclose(single.q[0], pred.q[2], atol=1e-5)
    assert len(model._hands) == 1 and len(model._objects) == 1  # cached
    E = model.eigengrasps(hand)
    assert E.shape == (9, hand.dof)
    a = pred.amplitudes
    assert np.allclose(model.decode(hand, a), pred.q, atol=1e-5)


def test_a_model_seeing_the_object_in_the_wrist_frame_trains_saves_and_predicts(tiny_data, tmp_path):
    summary = _train(tiny_data, tmp_path / "run", epochs=1, local_points=64)
    assert summary["epochs"] == 1
    model = MachaGrasp.from_checkpoint(tmp_path / "run" / "best.safetensors")
    assert model.net.cfg.amplitude.local_points == 64
    hand, obj = load_hand("robotiq3f"), procedural.generate("mug", 3)
    T = np.tile(np.eye(4), (3, 1, 1))
    T[:, 2, 3] = np.linspace(0.1, 0.2, 3)
    pred = model.predict(hand, obj, T)
    assert pred.q.shape == (3, hand.dof) and np.all(np.isfinite(pred.q))
    single = model.predict(hand, obj, T[1])
    assert np.allclose(single.q[0], pred.q[1], atol=1e-5)


def test_a_model_with_canonical_signs_trains_and_ignores_how_the_joints_are_written(tiny_data, tmp_path):
    """``--canonical-signs``: trains, saves the flag, and predicts the same motion for barrett written with its
    spread joint's axis and limits negated (the token normalisation is of the canonical tokens)."""
    import re

    from machagrasp.hand import bundled_hands, load_hand_from_string
    from machagrasp.predict import DecodeMode

    _train(tiny_data, tmp_path / "run", epochs=1, canonical_signs=True)
    model = MachaGrasp.from_checkpoint(tmp_path / "run" / "best.safetensors")
    assert model.net.cfg.morphology.canonical_signs
    model.use_decode(DecodeMode())
    hand = load_hand("barrett")
    path = bundled_hands()["barrett"]
    text = path.read_text()
    name = hand.dof_names[0]  # barrett's spread joint
    block = re.search(rf'<joint name="{name}".*?</joint>', text, re.S)
    assert block is not None
    xml = block.group(0)
    ax = re.search(r'axis xyz="([^"]+)"', xml)
    lim = re.search(r'lower="([^"]+)" upper="([^"]+)"', xml)
    assert ax is not None and lim is not None
    flipped = " ".join(str(-float(v)) for v in ax.group(1).split())
    lo, hi = float(lim.group(1)), float(lim.group(2))
    new = xml.replace(ax.group(0), f'axis xyz="{flipped}"').replace(
        lim.group(0), f'lower="{-hi}" upper="{-lo}"'
    )
    reversed_hand = load_hand_from_string(text.replace(xml, new), source=str(path), urdf_dir=path.parent)
    assert reversed_hand.urdf_hash != hand.urdf_hash
    obj = procedural.generate("mug", 3)
    T = np.tile(np.eye(4), (3, 1, 1))
    T[:, 2, 3] = np.linspace(0.1, 0.2, 3)
    sign = np.where(np.array(hand.dof_names) == name, -1.0, 1.0)
    q, q_rev = model.predict(hand, obj, T).q, model.predict(reversed_hand, obj, T).q
    np.testing.assert_allclose(q_rev * sign, q, atol=1e-5)


def test_a_model_seeing_the_nearest_points_trains_on_the_whole_cloud(tiny_data, tmp_path):
    _train(tiny_data, tmp_path / "run", epochs=1, local_points=32, local_select="nearest")
    model = MachaGrasp.from_checkpoint(tmp_path / "run" / "best.safetensors")
    assert model.net.cfg.amplitude.local_select == "nearest"
    table = local_point_table(model.net, load_grasps(tiny_data))
    assert table is not None and table.shape[1] == load_grasps(tiny_data).points.shape[1]
    hand, obj = load_hand("robotiq3f"), procedural.generate("mug", 3)
    T = np.eye(4)
    T[2, 3] = 0.12
    assert np.all(np.isfinite(model.predict(hand, obj, T).q))


def test_bad_checkpoints(tmp_path):
    with pytest.raises(CheckpointError):
        load_checkpoint(tmp_path / "missing.safetensors")
    (tmp_path / "junk.safetensors").write_bytes(os.urandom(300))
    with pytest.raises(CheckpointError):
        load_checkpoint(tmp_path / "junk.safetensors")
    # a checkpoint of another architecture: weights of a different width under the same config keys
    from machagrasp.model import MachaGraspNet, ModelConfig

    net = MachaGraspNet(ModelConfig.cpu())
    save_checkpoint(tmp_path / "ok.safetensors", net, {"name": "x"})
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "junk.safetensors",
        "ok.safetensors",
    ]  # no temp file
    from safetensors.torch import load_file, save_file

    tensors = load_file(str(tmp_path / "ok.safetensors"))
    key = next(iter(tensors))
    tensors[key] = torch.zeros(3, 3)
    from safetensors import safe_open

    with safe_open(str(tmp_path / "ok.safetensors"), framework="pt") as f:
        header = f.metadata()
    save_file(tensors, str(tmp_path / "other.safetensors"), metadata=header)
    with pytest.raises(CheckpointError, match="do not match"):
        load_checkpoint(tmp_path / "other.safetensors")
    # a file with a different format tag
    save_file({"w": torch.zeros(2)}, str(tmp_path / "foreign.safetensors"), metadata={"format": "other"})
    with pytest.raises(CheckpointError, match="not a MachaGrasp checkpoint"):
        load_checkpoint(tmp_path / "foreign.safetensors")
    assert (
        cli_main(
            [
                "predict",
                "--hand",
                "barrett",
                "--object",
                "mug",
                "--checkpoint",
                str(tmp_path / "junk.safetensors"),
                "--json",
            ]
        )
        == 2
    )


def test_predict_cli_json(tiny_data, tmp_path, capsys):
    _train(tiny_data, tmp_path / "run", epochs=1)
    ckpt = tmp_path / "run" / "best.safetensors"
    assert (
        cli_main(
            [
                "predict",
                "--hand",
                "barrett",
                "--object",
                "mug",
                "--checkpoint",
                str(ckpt),
                "--wrist",
                "0",
                "0",
                "0.15",
                "1",
                "0",
                "0",
                "0",
                "--json",
            ]
        )
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    assert len(out["q"]) == 8 and len(out["amplitudes"]) == 9 and len(out["joint_names"]) == 8
    assert out["T_object_wrist"]["position"] == [0.0, 0.0, 0.15]


def test_calibrate_writes_the_best_margin(tiny_data, tmp_path):
    _train(tiny_data, tmp_path / "run", epochs=1)
    ckpt = tmp_path / "run" / "best.safetensors"
    from machagrasp.calibrate import CalibrateArgs, sweep

    res = sweep(
        CalibrateArgs(
            checkpoint=ckpt,
            data=(tiny_data,),
            margins=(0.0, 0.1),
            refine_bands=(0.0, 2.0),
            split="train",
            max_grasps_per_hand=3,
        ),
        progress=False,
    )
    assert set(res["rates"]) == {"margin 0", "margin 0.1", "refine 0-2 mm"}
    assert all(0.0 <= r <= 1.0 for r in res["rates"].values())
    with pytest.raises(ConfigError, match="min_depth < tolerance"):
        sweep(CalibrateArgs(checkpoint=ckpt, data=(tiny_data,), refine_bands=(3.0, 2.0)), progress=False)
    assert (
        cli_main(
            [
                "calibrate",
                "--checkpoint",
                str(ckpt),
                "--data",
                str(tiny_data),
                "--margins",
                "0",
                "0.1",
                "--split",
                "train",
                "--max-grasps-per-hand",
                "3",
            ]
        )
        == 0
    )
    _, meta = load_checkpoint(ckpt)
    assert (
        meta["decode_margin"] in (0.0, 0.1) and meta["calibration"]["best"]["margin"] == meta["decode_margin"]
    )
    loaded = MachaGrasp.from_checkpoint(ckpt)
    assert loaded.decode_margin == meta["decode_margin"] and loaded.refine == meta["refine"]
    # every calibrated hand gets its own mode, which predict() uses for that hand
    hand = load_hand(meta["calibration"]["best_per_hand"][next(iter(loaded.per_hand))]["hand"])
    assert hand.urdf_hash in loaded.per_hand
    chosen = loaded.decode_mode(hand)
    assert chosen.label in meta["calibration"]["rates"]


def test_wrist_joints_stay_at_mid_range(shared_dir):
    """A hand with joints above the palm (the real Shadow hand's WRJ1/2): the model never moves them, since
    the wrist pose is its input."""
    urdf = shared_dir / "hands" / "shadowhand" / "shadowhand.urdf"
    if not urdf.is_file():
        pytest.skip(f"{urdf} is absent")
    hand = load_hand(urdf)
    wrist = np.array([r == "wrist" for r in hand.roles])
    assert wrist.sum() == 2
    model = MachaGrasp.untrained()
    T = np.eye(4)
    T[:3, 3] = [0.0, -0.1, 0.0]
    q = model.predict(hand, procedural.generate("box", 0), np.stack([T, T])).q
    np.testing.assert_allclose(q[:, wrist], np.broadcast_to(((hand.lower + hand.upper) / 2)[wrist], (2, 2)))
    assert np.ptp(q[:, ~wrist]) > 0  # the other joints are the network's


def test_paper_heads_preset_keeps_the_cpu_object_encoder() -> None:
    """``paper-heads``: the authors' morphology encoder and amplitude predictor on the cpu PointNet++, so the
    bundled autoencoder loads into it; an unknown preset is a ConfigError."""
    from machagrasp.model import MachaGraspNet, ModelConfig
    from machagrasp.training import preset_config
    from machagrasp.training.pretrain import load_autoencoder

    cfg = preset_config("paper-heads", local_points=16)
    cpu, paper = ModelConfig.cpu(), ModelConfig.paper()
    assert cfg.pointnet == cpu.pointnet and cfg.morphology == paper.morphology
    assert cfg.amplitude == dataclasses.replace(paper.amplitude, local_points=16)
    ae = Path(__file__).parents[1] / "static_assets" / "checkpoints" / "pointnet_ae.safetensors"
    net = MachaGraspNet(cfg)
    net.object_encoder.load_state_dict(load_autoencoder(ae, cfg).state_dict())
    with pytest.raises(ConfigError, match="unknown model preset"):
        preset_config("tiny")


def test_the_penetration_term_cuts_into_the_object_less(tiny_data, tmp_path):
    """Hypotheses trained with the penetration term (and the contact term) log both (m); against the same
    run where the term barely counts, the validation penetration of the hypotheses is lower."""
    common = dict(epochs=4, hypotheses=2, local_points=64, contact_weight=0.5)
    weak = _train(tiny_data, tmp_path / "weak", penetration_weight=1e-4, **common)
    strong = _train(tiny_data, tmp_path / "strong", penetration_weight=20.0, **common)
    for run in (weak, strong):
        assert run["val"]["pen"] >= 0 and run["val"]["gap"] >= 0
    assert weak["val"]["pen"] > 0
    assert strong["val"]["pen"] < weak["val"]["pen"]
    plain = _train(tiny_data, tmp_path / "plain", epochs=1)
    assert plain["val"]["pen"] == 0.0  # the terms are off: nothing computed


def test_hand_geometry_penetrates_points_inside_its_links_and_has_gradients():
    from machagrasp.hand import load_hand
    from machagrasp.training.data import hand_geometry
    from machagrasp.training.step import _primitive_poses, penetration_depths

    hand = load_hand("barrett")
    (g,) = hand_geometry([hand])
    q = torch.tensor(hand.mid_q, dtype=torch.float32)[None].requires_grad_(True)
    T = _primitive_poses(g, q)  # (1, L, 4, 4)
    centres = T[:, :, :3, 3].detach()
    depth = penetration_depths(T, g.code, g.size, centres)
    assert bool((depth > 0).all())  # each primitive holds its own centre
    assert bool((penetration_depths(T, g.code, g.size, centres + 10.0) < -1.0).all())
    # points where the links lie at a slightly more closed pose: their depth changes with the joints
    shifted = _primitive_poses(
        g, q.detach() + 0.05 * torch.tensor(hand.closing_direction, dtype=torch.float32)
    )
    depth = penetration_depths(T, g.code, g.size, shifted[:, :, :3, 3])
    depth.clamp_min(0).sum().backward()
    assert q.grad is not None and float(q.grad.abs().sum()) > 0  # the depth moves with the joints
