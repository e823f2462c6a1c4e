"""Training: ``machagrasp pretrain-objects`` (PointNet++ autoencoder, Chamfer) and ``machagrasp train``
(L = L_eig + L_KAL, or L_eig + L_MSE as the ablation), single process or DDP under ``torchrun`` (gloo).

CPU efficiency without losing what the paper's recipe does:
* the object encoder is pretrained and frozen, so its features are computed once per (object, rotation)
  for a fixed bank of augmentation rotations (``TrainConfig.n_rotations``) and cached; the pose and
  articulation noise stay random every step;
* the morphology encoder runs once per distinct hand in a batch (three here), not once per sample;
* KAL weights are computed once per grasp at its ground-truth q.

A run folder holds ``config.json``, ``log.csv``, ``loss.png``, ``last.safetensors`` / ``best.safetensors``
(inference checkpoints) and ``state.pt`` (optimizer, scheduler, epoch, RNG; loaded with
``weights_only=True``), written atomically each epoch: an interrupted run resumes where it stopped.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import torch
import tyro
from torch import Tensor, nn

from ._paths import static_assets
from .checkpoint import load_checkpoint, save_checkpoint, torch_load_safe
from .data import (
    AugmentConfig,
    GraspSet,
    augment_points,
    augment_pose,
    eigengrasps,
    load_grasps,
    rotation_bank,
)
from .errors import ConfigError, DataError
from .hand import HandBatch, HandModel, hand_batch, load_hand
from .model import (
    MachaGraspNet,
    ModelConfig,
    PointAutoencoder,
    PointDecoderConfig,
    chamfer_distance,
    decode,
    eigengrasp_loss,
    kal_loss,
    mse_loss,
)

DEFAULT_AE = "pointnet_ae.safetensors"


# -----------------------------------------------------------------------------------------------------
# Configs
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class TrainConfig:
    data: tuple[Path, ...]
    """One or more data set folders (``machagrasp synth`` output)."""
    out: Path
    """Run folder (created; an existing one is resumed with ``--resume``)."""
    loss: Literal["kal", "mse"] = "kal"
    preset: Literal["cpu", "paper"] = "cpu"
    epochs: int = 40
    batch_size: int = 256
    lr: float = 1e-3
    """Peak learning rate (the paper's 1e-5 at batch 256 is for 1.69 M grasps; see MODEL_CARD.md)."""
    weight_decay: float = 1e-4
    warmup_epochs: int = 2
    n_rotations: int = 8
    """Fixed augmentation rotations per object whose frozen-encoder features are cached."""
    n_points: int = 1024
    pretrained_objects: Path | None = None
    """Autoencoder checkpoint for the object encoder (default: the bundled one, else train from scratch)."""
    robust_only: bool = False
    """Train on grasps that also survived a perturbed replay only."""
    hands: tuple[str, ...] | None = None
    """Restrict to these hands (default: every hand in the data)."""
    split_seed: int = 0
    seed: int = 0
    threads: int | None = None
    resume: bool = False
    name: str | None = None
    """Name stored in the checkpoint (default: the loss in capitals)."""
    init_checkpoint: Path | None = None
    """Start from this checkpoint's weights (fine-tuning)."""
    freeze_morphology: bool = False
    """Keep the morphology encoder fixed (fine-tuning ablation)."""
    log_every: int = 20


def preset_config(name: str) -> ModelConfig:
    return ModelConfig.cpu() if name == "cpu" else ModelConfig.paper()


# -----------------------------------------------------------------------------------------------------
# Distributed helpers (torchrun sets RANK / WORLD_SIZE; gloo on CPU)
# -----------------------------------------------------------------------------------------------------
def _dist() -> tuple[int, int]:
    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world > 1 and not torch.distributed.is_initialized():
        torch.distributed.init_process_group("gloo")
    rank = torch.distributed.get_rank() if world > 1 else 0
    return rank, world


def _barrier(world: int) -> None:
    if world > 1:
        torch.distributed.barrier()


# -----------------------------------------------------------------------------------------------------
# Data prepared for training
# -----------------------------------------------------------------------------------------------------
@dataclass(eq=False)
class HandTable:
    """Per-hand tensors, indexed by the data set's hand index."""

    models: list[HandModel]
    batch: HandBatch
    """(H, ...) tokens and graph, padded."""
    E_star: Tensor
    """(H, K, D_max) ground-truth eigengrasps (whitened, uncentred PCA of the training articulations)."""
    explained: list[list[float]]


def build_hand_table(grasps: GraspSet, train: GraspSet, k: int, d_max: int) -> HandTable:
    models = [load_hand(h["source"]) for h in grasps.hands]
    for m, h in zip(models, grasps.hands):
        if m.urdf_hash != h["urdf_hash"]:
            raise DataError(
                f"hand {h['name']} changed since the data was synthesised",
                source=h["source"],
                fix="retrain on data synthesised with this URDF",
            )
    E_star = torch.zeros(len(models), k, d_max)
    explained = []
    for i, m in enumerate(models):
        q = train.q[train.hand_index == i, : m.dof]
        if len(q) < 2:
            raise DataError(f"no training grasps for {m.name}", fix="check --hands and the data sets")
        E, ex = eigengrasps(q, k)
        E_star[i, :, : m.dof] = torch.from_numpy(E).float()
        explained.append([round(float(x), 4) for x in ex])
    return HandTable(models, hand_batch(models, d_max), E_star, explained)


def kal_weight_table(grasps: GraspSet, hands: HandTable, d_max: int) -> Tensor:
    """(G, D_max) KAL weights at each grasp's ground-truth q (zero beyond the DoF)."""
    w = torch.zeros(len(grasps), d_max)
    for i, hand in enumerate(hands.models):
        sel = np.nonzero(grasps.hand_index == i)[0]
        kin = hand.kinematics(torch.float64)
        for start in range(0, len(sel), 2048):
            idx = sel[start : start + 2048]
            w[idx, : hand.dof] = kin.kal_weights(torch.from_numpy(grasps.q[idx, : hand.dof])).float()
    return w


@torch.no_grad()
def object_feature_cache(
    net: MachaGraspNet,
    points: np.ndarray,
    bank: Tensor,
    aug: AugmentConfig,
    n_points: int,
    seed: int,
    batch: int = 32,
    progress: bool = True,
) -> Tensor:
    """(n_obj, A, F) features of the frozen object encoder for every object under every bank rotation."""
    from tqdm import tqdm

    n, A = len(points), len(bank)
    g = torch.Generator().manual_seed(seed)
    out = torch.zeros(n, A, net.cfg.pointnet.out_dim)
    pts = torch.from_numpy(points[:, :n_points].astype(np.float32))
    net.object_encoder.eval()
    jobs = [(o, a) for o in range(n) for a in range(A)]
    for s in tqdm(range(0, len(jobs), batch), desc="object features", disable=not progress, unit="batch"):
        chunk = jobs[s : s + batch]
        o_idx = torch.tensor([o for o, _ in chunk])
        a_idx = torch.tensor([a for _, a in chunk])
        clouds = augment_points(bank[a_idx], pts[o_idx], aug, g)
        # the identity entry is the clean cloud, as seen at validation and inference
        clouds = torch.where((a_idx == 0)[:, None, None], pts[o_idx], clouds)
        out[o_idx, a_idx] = net.encode_object(clouds)
    return out


# -----------------------------------------------------------------------------------------------------
# The training step as one module (so DDP can sync its gradients)
# -----------------------------------------------------------------------------------------------------
class TrainStep(nn.Module):
    def __init__(self, net: MachaGraspNet, loss: str) -> None:
        super().__init__()
        self.net = net
        self.loss = loss

    def forward(
        self,
        hands: HandBatch,
        hand_idx: Tensor,
        E_star: Tensor,
        f_obj: Tensor,
        t: Tensor,
        R: Tensor,
        q: Tensor,
        w: Tensor,
    ) -> tuple[Tensor, dict[str, Tensor]]:
        """``hands``: the H distinct hands of the batch; ``hand_idx`` (B,) into them; the rest per sample."""
        morph = self.net.encode_hand(
            hands.tokens, hands.pad_mask, hands.spd, hands.anc, hands.dof_index, hands.dof
        )
        l_eig = eigengrasp_loss(morph.E, E_star, morph.dof_mask)
        per = type(morph)(m=morph.m[hand_idx], E=morph.E[hand_idx], dof_mask=morph.dof_mask[hand_idx])
        a = self.net.predict_amplitudes(per, f_obj, t, R)
        q_pred = decode(a, per.E)
        l_kal = kal_loss(q_pred, q, w, per.dof_mask)
        l_mse = mse_loss(q_pred, q, per.dof_mask)
        l_art = l_kal if self.loss == "kal" else l_mse
        with torch.no_grad():
            err = ((q_pred - q).abs() * per.dof_mask).sum() / per.dof_mask.sum()
        return l_eig + l_art, {
            "eig": l_eig.detach(),
            "kal": l_kal.detach(),
            "mse": l_mse.detach(),
            "mae": err,
        }


def lr_factor(step: int, warmup: int, total: int) -> float:
    """Linear warm-up, then cosine decay to 1 % of the peak."""
    if step < warmup:
        return (step + 1) / warmup
    p = min(1.0, (step - warmup) / max(1, total - warmup))
    return 0.01 + 0.99 * 0.5 * (1 + math.cos(math.pi * p))


def _plot(log_path: Path, png: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = list(csv.DictReader(log_path.open()))
    if not rows:
        return
    ep = [float(r["epoch"]) for r in rows]
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    for key in ("train_loss", "val_loss"):
        ax[0].plot(ep, [float(r[key]) for r in rows], label=key)
    ax[0].set_yscale("log")
    ax[0].set_xlabel("epoch")
    ax[0].legend()
    for key in ("train_mae", "val_mae"):
        ax[1].plot(ep, [float(r[key]) for r in rows], label=f"{key} (rad)")
    ax[1].set_xlabel("epoch")
    ax[1].legend()
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def _rss_mb() -> float:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def train(cfg: TrainConfig, progress: bool = True) -> dict[str, Any]:
    """Train (or fine-tune, with ``init_checkpoint``) and return the summary written to ``summary.json``."""
    rank, world = _dist()
    torch.set_num_threads(cfg.threads or max(1, (os.cpu_count() or 2) // world))
    torch.manual_seed(cfg.seed)
    out = cfg.out
    if rank == 0:
        out.mkdir(parents=True, exist_ok=True)
    _barrier(world)
    state_path = out / "state.pt"
    if state_path.exists() and not cfg.resume:
        raise ConfigError(
            "the run folder already holds a run",
            source=out,
            fix="pass --resume to continue it, or choose a new --out",
        )

    # --- data ----------------------------------------------------------------------------------------
    grasps = load_grasps(list(cfg.data), robust_only=cfg.robust_only)
    if cfg.hands:
        grasps = grasps.only_hands(cfg.hands)
    train_set = grasps.split("train", cfg.split_seed)
    val_set = grasps.split("val", cfg.split_seed)
    if len(train_set) == 0 or len(val_set) == 0:
        raise DataError(
            f"{len(train_set)} training and {len(val_set)} validation grasps", fix="synthesise more"
        )

    # --- model ---------------------------------------------------------------------------------------
    meta_init: dict[str, Any] = {}
    if cfg.init_checkpoint:
        net, meta_init = load_checkpoint(cfg.init_checkpoint)
    else:
        net = MachaGraspNet(preset_config(cfg.preset))
        ae_path = cfg.pretrained_objects or static_assets() / "checkpoints" / DEFAULT_AE
        if Path(ae_path).is_file():
            ae_enc = load_autoencoder(Path(ae_path), net.cfg)
            net.object_encoder.load_state_dict(ae_enc.state_dict())
        elif cfg.pretrained_objects:
            raise ConfigError(
                "pretrained object autoencoder not found",
                source=ae_path,
                fix="run `machagrasp pretrain-objects` first",
            )
    net.freeze_object_encoder()
    mcfg = net.cfg.morphology
    K, d_max = mcfg.n_eigengrasps, mcfg.d_max
    hands = build_hand_table(grasps, train_set, K, d_max)
    if not cfg.init_checkpoint:  # token statistics of the training hands
        toks = torch.cat([hands.batch.tokens[i, ~hands.batch.pad_mask[i]] for i in range(len(hands.models))])
        net.morphology_encoder.set_token_normalization(toks.mean(0), toks.std(0).clamp_min(0.05))
    if cfg.freeze_morphology:
        for p in net.morphology_encoder.parameters():
            p.requires_grad_(False)

    aug = AugmentConfig()
    bank = rotation_bank(cfg.n_rotations, aug.max_rotation_deg, seed=cfg.seed)
    cache_path = out / "feature_cache.pt"
    if rank == 0 and not cache_path.exists():
        feats = object_feature_cache(net, grasps.points, bank, aug, cfg.n_points, cfg.seed, progress=progress)
        torch.save({"features": feats, "object_ids": [str(o) for o in grasps.object_ids]}, cache_path)
    _barrier(world)
    cached = torch_load_safe(cache_path)
    if cached["object_ids"] != [str(o) for o in grasps.object_ids]:
        raise DataError(
            "the feature cache is for other objects",
            source=cache_path,
            fix="delete feature_cache.pt (or the run folder) and start again",
        )
    feats = cached["features"]
    if not cfg.init_checkpoint:  # object-feature statistics of the training objects, clean clouds
        train_objs = torch.from_numpy(np.unique(train_set.object_index))
        f0 = feats[train_objs, 0]
        net.amplitude_predictor.set_object_normalization(f0.mean(0), f0.std(0).clamp_min(1e-3))

    def tensors(s: GraspSet) -> dict[str, Tensor]:
        return {
            "hand": torch.from_numpy(s.hand_index),
            "obj": torch.from_numpy(s.object_index),
            "t": torch.from_numpy(s.T_object_wrist[:, :3, 3]).float(),
            "R": torch.from_numpy(s.T_object_wrist[:, :3, :3]).float(),
            "q": torch.from_numpy(s.q[:, :d_max]).float(),
            "w": kal_weight_table(s, hands, d_max),
        }

    tr, va = tensors(train_set), tensors(val_set)
    step_mod = TrainStep(net, cfg.loss)
    model: nn.Module = step_mod
    if world > 1:
        model = nn.parallel.DistributedDataParallel(step_mod, find_unused_parameters=cfg.freeze_morphology)
    params = [p for p in net.parameters() if p.requires_grad]
    opt = torch.optim.AdamW(params, lr=cfg.lr, weight_decay=cfg.weight_decay)
    n_train = len(train_set)
    steps_per_epoch = max(1, n_train // (cfg.batch_size * world))
    total_steps = steps_per_epoch * cfg.epochs
    sched = torch.optim.lr_scheduler.LambdaLR(
        opt, lambda s: lr_factor(s, cfg.warmup_epochs * steps_per_epoch, total_steps)
    )
    start_epoch, best = 0, float("inf")
    gen = torch.Generator().manual_seed(cfg.seed * 1000 + rank)
    if cfg.resume and state_path.exists():
        st = torch_load_safe(state_path)
        net.load_state_dict(st["net"])
        opt.load_state_dict(st["opt"])
        sched.load_state_dict(st["sched"])
        start_epoch, best = int(st["epoch"]), float(st["best"])
        gen.set_state(st["gen"])
    log_path = out / "log.csv"
    if rank == 0 and (start_epoch == 0 or not log_path.exists()):
        with log_path.open("w", newline="") as f:
            csv.writer(f).writerow(
                [
                    "epoch",
                    "lr",
                    "train_loss",
                    "train_eig",
                    "train_art",
                    "train_mae",
                    "val_loss",
                    "val_eig",
                    "val_art",
                    "val_mae",
                    "seconds",
                    "rss_mb",
                ]
            )
        (out / "config.json").write_text(json.dumps(_jsonable(cfg), indent=2))

    meta = {
        "name": cfg.name or cfg.loss.upper(),
        "loss": cfg.loss,
        "preset": cfg.preset,
        "n_points": cfg.n_points,
        "hands": [h["name"] for h in grasps.hands],
        "hand_hashes": [h["urdf_hash"] for h in grasps.hands],
        "data": [str(d) for d in cfg.data],
        "train_grasps": n_train,
        "val_grasps": len(val_set),
        "eigengrasp_explained": dict(zip([h["name"] for h in grasps.hands], hands.explained)),
        "decode_margin": float(meta_init.get("decode_margin", 0.0)),
        "init_checkpoint": str(cfg.init_checkpoint) if cfg.init_checkpoint else None,
    }

    from tqdm import tqdm

    def batch_inputs(data: dict[str, Tensor], idx: Tensor, augment: bool) -> tuple:
        h_all = data["hand"][idx]
        uniq, inv = torch.unique(h_all, return_inverse=True)
        hb = hands.batch.index(uniq)
        if augment:
            a = torch.randint(0, len(bank), (len(idx),), generator=gen)
            t, R, q = augment_pose(bank[a], data["t"][idx], data["R"][idx], data["q"][idx], aug, gen)
            mask = torch.arange(d_max)[None] < hb.dof[inv][:, None]
            q = q * mask
        else:
            a = torch.zeros(len(idx), dtype=torch.long)
            t, R, q = data["t"][idx], data["R"][idx], data["q"][idx]
        f = feats[data["obj"][idx], a]
        return hb, inv, hands.E_star[uniq], f, t, R, q, data["w"][idx]

    @torch.no_grad()
    def evaluate_val() -> dict[str, float]:
        net.eval()
        sums: dict[str, float] = {}
        n = 0
        for s in range(0, len(val_set), 1024):
            idx = torch.arange(s, min(s + 1024, len(val_set)))
            loss, parts = step_mod(*batch_inputs(va, idx, False))
            k = len(idx)
            sums["loss"] = sums.get("loss", 0.0) + float(loss) * k
            for key, v in parts.items():
                sums[key] = sums.get(key, 0.0) + float(v) * k
            n += k
        net.train()
        return {k: v / n for k, v in sums.items()}

    t_start = time.perf_counter()
    net.train()
    summary: dict[str, Any] = {}
    for epoch in range(start_epoch, cfg.epochs):
        perm = torch.randperm(n_train, generator=torch.Generator().manual_seed(cfg.seed * 7919 + epoch))
        per_rank = perm[rank::world]
        agg = {"loss": 0.0, "eig": 0.0, "art": 0.0, "mae": 0.0}
        t0 = time.perf_counter()
        bar = tqdm(
            range(steps_per_epoch),
            desc=f"epoch {epoch + 1}/{cfg.epochs}",
            disable=not progress or rank,
            unit="step",
            leave=False,
        )
        for i in bar:
            idx = per_rank[i * cfg.batch_size : (i + 1) * cfg.batch_size]
            if len(idx) == 0:
                continue
            loss, parts = model(*batch_inputs(tr, idx, True))
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(params, 1.0)
            opt.step()
            sched.step()
            agg["loss"] += float(loss.detach())
            agg["eig"] += float(parts["eig"])
            agg["art"] += float(parts[cfg.loss])
            agg["mae"] += float(parts["mae"])
            if i % cfg.log_every == 0:
                bar.set_postfix(loss=f"{float(loss.detach()):.4f}", mae=f"{float(parts['mae']):.3f}")
        n_steps = max(1, steps_per_epoch)
        tr_stats = {k: v / n_steps for k, v in agg.items()}
        val = evaluate_val()
        dt = time.perf_counter() - t0
        if rank == 0:
            val_art = val[cfg.loss]
            with log_path.open("a", newline="") as f:
                csv.writer(f).writerow(
                    [
                        epoch + 1,
                        f"{sched.get_last_lr()[0]:.3g}",
                        f"{tr_stats['loss']:.6f}",
                        f"{tr_stats['eig']:.6f}",
                        f"{tr_stats['art']:.6f}",
                        f"{tr_stats['mae']:.5f}",
                        f"{val['loss']:.6f}",
                        f"{val['eig']:.6f}",
                        f"{val_art:.6f}",
                        f"{val['mae']:.5f}",
                        f"{dt:.1f}",
                        f"{_rss_mb():.0f}",
                    ]
                )
            save_checkpoint(out / "last.safetensors", net, {**meta, "epoch": epoch + 1, "val": val})
            if val["loss"] < best:
                best = val["loss"]
                save_checkpoint(out / "best.safetensors", net, {**meta, "epoch": epoch + 1, "val": val})
            tmp = out / ".state.pt.tmp"
            torch.save(
                {
                    "net": net.state_dict(),
                    "opt": opt.state_dict(),
                    "sched": sched.state_dict(),
                    "epoch": epoch + 1,
                    "best": best,
                    "gen": gen.get_state(),
                },
                tmp,
            )
            os.replace(tmp, state_path)
            _plot(log_path, out / "loss.png")
            if progress:
                print(
                    f"epoch {epoch + 1}/{cfg.epochs}  train {tr_stats['loss']:.4f} (mae {tr_stats['mae']:.3f} rad)  "
                    f"val {val['loss']:.4f} (mae {val['mae']:.3f} rad)  {dt:.0f} s  rss {_rss_mb():.0f} MB",
                    flush=True,
                )
        summary = {
            "epochs": epoch + 1,
            "best_val_loss": best,
            "val": val,
            "train_grasps": n_train,
            "val_grasps": len(val_set),
            "seconds": round(time.perf_counter() - t_start, 1),
            "peak_rss_mb": round(_rss_mb(), 1),
            "world_size": world,
        }
    if rank == 0:
        (out / "summary.json").write_text(json.dumps(summary, indent=2))
    _barrier(world)
    return summary


def _jsonable(cfg: Any) -> dict[str, Any]:
    d = dataclasses.asdict(cfg)
    return {
        k: (str(v) if isinstance(v, Path) else [str(x) for x in v] if isinstance(v, tuple) else v)
        for k, v in d.items()
    }


def train_main(argv: list[str]) -> int:
    cfg = tyro.cli(TrainConfig, args=argv, prog="machagrasp train")
    train(cfg)
    return 0


# -----------------------------------------------------------------------------------------------------
# Object autoencoder pretraining
# -----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class PretrainConfig:
    data: tuple[Path, ...] = ()
    """Data sets whose (training-split) objects are used."""
    objects: str | None = None
    """Or objects straight from a spec (``procedural:N[,SEED]`` or a mesh folder), as ``machagrasp synth``
    takes it; the training split is the same object-level split."""
    families: tuple[str, ...] | None = None
    out: Path = Path("static_assets/checkpoints") / DEFAULT_AE
    preset: Literal["cpu", "paper"] = "cpu"
    epochs: int = 60
    batch_size: int = 32
    lr: float = 1e-3
    """The paper: 100 epochs at 1e-4 (on ~6,000 objects); a higher rate suits our smaller set."""
    n_points: int = 1024
    split_seed: int = 0
    seed: int = 0
    threads: int | None = None


def _decoder_config(preset: str) -> PointDecoderConfig:
    return PointDecoderConfig.cpu() if preset == "cpu" else PointDecoderConfig.paper()


def load_autoencoder(path: Path, cfg: ModelConfig) -> nn.Module:
    """The encoder part of a pretrained autoencoder checkpoint (safetensors), checked against ``cfg``."""
    from safetensors import safe_open
    from safetensors.torch import load_file

    from .errors import CheckpointError

    try:
        with safe_open(str(path), framework="pt") as f:
            header = f.metadata() or {}
        tensors = load_file(str(path))
    except Exception as e:
        raise CheckpointError(
            f"unreadable autoencoder checkpoint ({e})", source=path, fix="rerun `machagrasp pretrain-objects`"
        ) from None
    if header.get("format") != "machagrasp-autoencoder":
        raise CheckpointError(
            "not a MachaGrasp object-autoencoder checkpoint",
            source=path,
            fix="rerun `machagrasp pretrain-objects`",
        )
    from .model import PointNet2Encoder

    enc = PointNet2Encoder(cfg.pointnet)
    state = {k[len("encoder.") :]: v for k, v in tensors.items() if k.startswith("encoder.")}
    try:
        enc.load_state_dict(state)
    except RuntimeError as e:
        raise CheckpointError(
            f"the autoencoder does not match the model's PointNet++ ({str(e)[:200]})",
            source=path,
            fix="pretrain with the same --preset",
        ) from None
    return enc


def pretrain(cfg: PretrainConfig, progress: bool = True) -> dict[str, Any]:
    from safetensors.torch import save_file
    from tqdm import tqdm

    torch.set_num_threads(cfg.threads or os.cpu_count() or 2)
    torch.manual_seed(cfg.seed)
    from .data import object_ids_for, object_split, resolve_object

    if cfg.objects:
        ids = object_ids_for(cfg.objects, cfg.families)
        clouds = np.stack(
            [
                resolve_object(o).sample_surface(cfg.n_points, seed=0)[0]
                for o in tqdm(ids, desc="objects", disable=not progress)
            ]
        )
    elif cfg.data:
        grasps = load_grasps(list(cfg.data), stable_only=False)
        ids, clouds = [str(o) for o in grasps.object_ids], grasps.points
    else:
        raise ConfigError(
            "pretrain-objects needs --data or --objects", fix="e.g. --objects procedural:1000,0"
        )
    split = np.array([object_split(o, cfg.split_seed) for o in ids])
    pts_all = torch.from_numpy(np.asarray(clouds)[:, : cfg.n_points].astype(np.float32))
    tr, va = pts_all[split == "train"], pts_all[split == "val"]
    mcfg = preset_config(cfg.preset)
    ae = PointAutoencoder(mcfg.pointnet, _decoder_config(cfg.preset))
    opt = torch.optim.AdamW(ae.parameters(), lr=cfg.lr, weight_decay=1e-5)
    steps = max(1, len(tr) // cfg.batch_size)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda s: lr_factor(s, steps, steps * cfg.epochs))
    aug = AugmentConfig()
    gen = torch.Generator().manual_seed(cfg.seed)
    t0 = time.perf_counter()
    history = []
    for epoch in range(cfg.epochs):
        ae.train()
        perm = torch.randperm(len(tr), generator=gen)
        total = 0.0
        for i in tqdm(
            range(steps), desc=f"ae epoch {epoch + 1}/{cfg.epochs}", disable=not progress, leave=False
        ):
            x = tr[perm[i * cfg.batch_size : (i + 1) * cfg.batch_size]]
            R = rotation_bank(len(x), 180.0, seed=int(torch.randint(0, 2**31, (1,), generator=gen)))
            x = augment_points(R, x, aug, gen)
            recon, _ = ae(x)
            loss = chamfer_distance(recon, x).mean()
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            sched.step()
            total += float(loss)
        ae.eval()
        with torch.no_grad():
            val = float(chamfer_distance(ae(va)[0], va).mean()) if len(va) else float("nan")
        history.append({"epoch": epoch + 1, "train_chamfer": total / steps, "val_chamfer": val})
        if progress:
            print(
                f"ae epoch {epoch + 1}/{cfg.epochs}  chamfer train {total / steps:.2e}  val {val:.2e}",
                flush=True,
            )
    cfg.out.parent.mkdir(parents=True, exist_ok=True)
    tensors = {k: v.contiguous() for k, v in ae.state_dict().items()}
    meta = {
        "format": "machagrasp-autoencoder",
        "preset": cfg.preset,
        "n_points": str(cfg.n_points),
        "history": json.dumps(history),
        "objects": str(len(tr)),
    }
    save_file(tensors, str(cfg.out), metadata=meta)
    summary = {
        "train_objects": len(tr),
        "val_objects": len(va),
        "final": history[-1],
        "seconds": round(time.perf_counter() - t0, 1),
        "peak_rss_mb": round(_rss_mb(), 1),
    }
    print(json.dumps(summary))
    return summary


def pretrain_main(argv: list[str]) -> int:
    pretrain(tyro.cli(PretrainConfig, args=argv, prog="machagrasp pretrain-objects"))
    return 0
