"""``machagrasp train``: :func:`train` puts the pieces of a run together, then runs its epochs."""

from __future__ import annotations

import dataclasses
import math
import os
import time
from typing import Any

import numpy as np
import torch
from torch import nn

from ..data import AugmentConfig, GraspSet, rotation_bank
from ..model import MachaGraspNet
from ..procs import peak_rss_mb
from .config import TrainConfig
from .data import BatchMaker, HandTable, build_hand_table, hand_geometry, load_splits, split_tensors
from .device import Preset, resolve_device, resolve_preset
from .distributed import barrier, init_distributed
from .features import CACHE_NAME, ensure_feature_cache
from .loop import Trainer
from .network import build_network, freeze_morphology, normalise_object_features, normalise_tokens
from .run_state import RunFolder, make_summary, run_meta
from .step import TrainStep, make_optimizer


def train(cfg: TrainConfig, progress: bool = True) -> dict[str, Any]:
    """Train (or fine-tune, with ``init_checkpoint``) and return the summary written to ``summary.json``.

    A run resumed (``resume``) after its last epoch trains nothing and keeps the summary it wrote, or
    rebuilds it from the saved state when that file is gone.
    """
    device = resolve_device(cfg.device)
    if device.type == "cuda":
        torch.cuda.set_device(device)
    rank, world = init_distributed(device)
    cfg = dataclasses.replace(cfg, preset=_run_preset(cfg, device))
    torch.set_num_threads(cfg.threads or max(1, (os.cpu_count() or 2) // world))
    torch.manual_seed(cfg.seed)
    run = RunFolder(cfg.out)
    run.prepare(cfg.resume, rank, world)
    grasps, train_set, val_set = load_splits(cfg)
    net, meta_init = build_network(cfg)
    net.to(device)
    trainer, hands = _trainer(cfg, net, grasps, train_set, rank, world, progress)
    start_epoch, best = 0, math.inf
    if cfg.resume and run.state.exists():
        start_epoch, best = run.load_state(trainer)
    d_max = net.cfg.morphology.d_max
    tr, va = split_tensors(train_set, hands, d_max), split_tensors(val_set, hands, d_max)
    if rank == 0:
        run.start(cfg, start_epoch)
    meta = run_meta(cfg, grasps, hands, len(train_set), len(val_set), meta_init)

    t_start = time.perf_counter()
    summary: dict[str, Any] | None = None
    for epoch in range(start_epoch, cfg.epochs):
        t0 = time.perf_counter()
        tr_stats = trainer.train_epoch(epoch, tr, f"epoch {epoch + 1}/{cfg.epochs}", progress)
        val = trainer.validate(va)
        improved, best = val["loss"] < best, min(best, val["loss"])
        if rank == 0:
            _record_epoch(run, trainer, cfg, meta, epoch + 1, tr_stats, val, improved, best, t0, progress)
        summary = make_summary(
            epoch + 1, best, val, len(train_set), len(val_set), time.perf_counter() - t_start, world
        )
    if summary is None:  # nothing left to train: the run was finished already
        summary = run.read_summary(start_epoch) or make_summary(
            start_epoch,
            best,
            trainer.validate(va),
            len(train_set),
            len(val_set),
            time.perf_counter() - t_start,
            world,
        )
    if rank == 0:
        run.write_summary(summary)
    barrier(world)
    return summary


def _run_preset(cfg: TrainConfig, device: torch.device) -> Preset:
    """The preset the run records: ``--preset`` as given, ``auto`` resolved for ``device`` (for a fine-tuning
    run, the base checkpoint's)."""
    if cfg.preset != "auto":
        return cfg.preset
    if cfg.init_checkpoint:
        from ..checkpoint import read_meta

        preset: Preset = read_meta(cfg.init_checkpoint).get("preset", "cpu")
        return preset
    return resolve_preset(cfg.preset, device, cfg.pretrained_objects)


def _trainer(
    cfg: TrainConfig,
    net: MachaGraspNet,
    grasps: GraspSet,
    train_set: GraspSet,
    rank: int,
    world: int,
    progress: bool,
) -> tuple[Trainer, HandTable]:
    """The hand table, the (cached) object features and the optimizer of a run, as a :class:`Trainer`;
    a fresh network takes its input statistics from the training data first."""
    mcfg = net.cfg.morphology
    hands = build_hand_table(grasps, train_set, mcfg.n_eigengrasps, mcfg.d_max)
    if not cfg.init_checkpoint:
        normalise_tokens(net, hands)
    if cfg.freeze_morphology:
        freeze_morphology(net)
    aug = AugmentConfig()
    bank = rotation_bank(cfg.n_rotations, aug.max_rotation_deg, seed=cfg.seed)
    ids = [str(o) for o in grasps.object_ids]
    feats = ensure_feature_cache(
        cfg.out / CACHE_NAME,
        net,
        grasps.points,
        ids,
        bank,
        aug,
        cfg.n_points,
        cfg.seed,
        rank,
        world,
        progress,
    )
    if not cfg.init_checkpoint:
        normalise_object_features(net, feats, train_set)
    geometric = cfg.penetration_weight > 0 or cfg.contact_weight > 0
    step = TrainStep(
        net,
        cfg.loss,
        cfg.wta_relax,
        hand_geometry(hands.models) if geometric else None,
        cfg.penetration_weight,
        cfg.contact_weight,
        cfg.geometry_samples,
    )
    device = next(net.parameters()).device
    model = _data_parallel(step, device, world, cfg.freeze_morphology)
    steps_per_epoch = max(1, len(train_set) // (cfg.batch_size * world))
    params, opt, sched = make_optimizer(
        net, cfg.lr, cfg.weight_decay, cfg.warmup_epochs * steps_per_epoch, steps_per_epoch * cfg.epochs
    )
    gen = torch.Generator().manual_seed(cfg.seed * 1000 + rank)
    trainer = Trainer(
        step=step,
        model=model,
        params=params,
        opt=opt,
        sched=sched,
        batches=BatchMaker(
            hands,
            feats,
            bank,
            aug,
            gen,
            local_point_table(net, grasps),
            _geometry_points(grasps, cfg.geometry_points) if geometric else None,
        ),
        batch_size=cfg.batch_size,
        steps_per_epoch=steps_per_epoch,
        seed=cfg.seed,
        rank=rank,
        world=world,
        log_every=cfg.log_every,
        device=device,
    )
    return trainer, hands


def _data_parallel(step: TrainStep, device: torch.device, world: int, frozen_parts: bool) -> nn.Module:
    """``step`` itself in a single process, else its DDP wrapper (on this process's GPU, on a GPU)."""
    if world == 1:
        return step
    return nn.parallel.DistributedDataParallel(
        step,
        device_ids=[device.index] if device.type == "cuda" else None,
        find_unused_parameters=frozen_parts,
    )


def _geometry_points(grasps: GraspSet, n: int) -> torch.Tensor:
    """(n_obj, n, 3) the first ``n`` points of each object's stored cloud (a uniform sample of its surface)."""
    return torch.from_numpy(np.ascontiguousarray(grasps.points[:, :n])).float()


def local_point_table(net: MachaGraspNet, grasps: GraspSet) -> torch.Tensor | None:
    """(n_obj, P, 3) each object's stored cloud for a model that sees the object in the wrist frame (only the
    first ``local_points`` where it uses those, the whole cloud where it picks the nearest); else None."""
    amp = net.cfg.amplitude
    if amp.local_points <= 0:
        return None
    n = amp.local_points if amp.local_select == "first" else grasps.points.shape[1]
    return torch.from_numpy(np.ascontiguousarray(grasps.points[:, :n])).float()


def _record_epoch(
    run: RunFolder,
    trainer: Trainer,
    cfg: TrainConfig,
    meta: dict[str, Any],
    epoch: int,
    tr_stats: dict[str, float],
    val: dict[str, float],
    improved: bool,
    best: float,
    t0: float,
    progress: bool,
) -> None:
    """Rank 0, after ``epoch`` (from 1): the log row, the checkpoints, the resume state, the plot."""
    from .run_log import append_log, plot_log

    dt = time.perf_counter() - t0
    lr = float(trainer.sched.get_last_lr()[0])
    append_log(run.log, epoch, lr, tr_stats, val, val[cfg.loss], dt, peak_rss_mb())
    run.save_checkpoints(trainer.step.net, {**meta, "epoch": epoch, "val": val}, improved)
    run.save_state(trainer, epoch, best)
    plot_log(run.log, run.out / "loss.png")
    if progress:
        print(
            f"epoch {epoch}/{cfg.epochs}  train {tr_stats['loss']:.4f} (mae {tr_stats['mae']:.3f} rad)  "
            f"val {val['loss']:.4f} (mae {val['mae']:.3f} rad)  {dt:.0f} s  rss {peak_rss_mb():.0f} MB",
            flush=True,
        )
