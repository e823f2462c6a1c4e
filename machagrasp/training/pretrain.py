"""The object autoencoder: ``machagrasp pretrain-objects`` trains a PointNet++ encoder with a point decoder
on Chamfer distance, and its checkpoint (safetensors, ``format: machagrasp-autoencoder``) is written and
read here."""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import torch
from torch import Tensor, nn

from .._io import atomic_write
from ..data import AugmentConfig, augment_points, load_grasps, rotation_bank
from ..errors import CheckpointError, ConfigError
from ..model import ModelConfig, PointAutoencoder, PointDecoderConfig, PointNet2Encoder, chamfer_distance
from ..procs import peak_rss_mb
from .config import DEFAULT_AE, preset_config
from .device import DeviceChoice, resolve_device
from .step import lr_factor

FORMAT = "machagrasp-autoencoder"
_REDO = "rerun `machagrasp pretrain-objects`"


@dataclass(frozen=True)
class PretrainConfig:
    """Pretrain the PointNet++ object autoencoder (Chamfer distance) on the training split's objects."""

    data: tuple[Path, ...] = ()
    """Data sets whose (training-split) objects are used."""
    objects: str | None = None
    """Or objects straight from a spec (``procedural:N[,SEED]`` or a mesh folder), as ``machagrasp synth``
    takes it; the training split is the same object-level split."""
    families: tuple[str, ...] | None = None
    out: Path = Path("static_assets/checkpoints") / DEFAULT_AE
    preset: Literal["auto", "cpu", "paper"] = "auto"
    """``auto``: ``cpu`` on the CPU, ``paper`` on a GPU."""
    device: DeviceChoice = "auto"
    """Where to train: ``auto`` is a CUDA GPU where torch sees one, else the CPU (in float32 either way: the
    Chamfer distance compares small differences of squared distances)."""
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


def save_autoencoder(path: Path, ae: PointAutoencoder, meta: dict[str, str]) -> None:
    """Write the autoencoder's weights with ``meta`` (string values) in the header, atomically."""
    from safetensors.torch import save

    tensors = {k: v.detach().contiguous().cpu() for k, v in ae.state_dict().items()}
    blob = save(tensors, metadata={"format": FORMAT, **meta})
    atomic_write(path, lambda f: f.write(blob))


def load_autoencoder(path: Path, cfg: ModelConfig) -> nn.Module:
    """The encoder part of a pretrained autoencoder checkpoint (safetensors), checked against ``cfg``."""
    from safetensors import safe_open
    from safetensors.torch import load_file

    try:
        with safe_open(str(path), framework="pt") as f:
            header = f.metadata() or {}
        tensors = load_file(str(path))
    except Exception as e:
        raise CheckpointError(f"unreadable autoencoder checkpoint ({e})", source=path, fix=_REDO) from None
    if header.get("format") != FORMAT:
        raise CheckpointError("not a MachaGrasp object-autoencoder checkpoint", source=path, fix=_REDO)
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


def _object_clouds(cfg: PretrainConfig, progress: bool) -> tuple[list[str], np.ndarray]:
    """(object ids, (n, P, 3) surface clouds) from ``cfg.objects`` or else ``cfg.data``."""
    from tqdm import tqdm

    from ..data import cached_object, object_ids_for

    if cfg.objects:
        ids = object_ids_for(cfg.objects, cfg.families)
        clouds = [
            cached_object(o).sample_surface(cfg.n_points, seed=0)[0]
            for o in tqdm(ids, desc="objects", disable=not progress)
        ]
        return list(ids), np.stack(clouds)
    if cfg.data:
        grasps = load_grasps(list(cfg.data), stable_only=False)
        return [str(o) for o in grasps.object_ids], np.asarray(grasps.points)
    raise ConfigError("pretrain-objects needs --data or --objects", fix="e.g. --objects procedural:1000,0")


def _train_epoch(
    ae: PointAutoencoder,
    clouds: Tensor,
    opt: torch.optim.Optimizer,
    sched: torch.optim.lr_scheduler.LambdaLR,
    gen: torch.Generator,
    cfg: PretrainConfig,
    desc: str,
    progress: bool,
) -> float:
    """One epoch on randomly rotated and augmented ``clouds``; the mean Chamfer distance per step."""
    from tqdm import tqdm

    ae.train()
    device = next(ae.parameters()).device
    aug = AugmentConfig()
    steps = max(1, len(clouds) // cfg.batch_size)
    perm = torch.randperm(len(clouds), generator=gen)
    total = 0.0
    for i in tqdm(range(steps), desc=desc, disable=not progress, leave=False):
        x = clouds[perm[i * cfg.batch_size : (i + 1) * cfg.batch_size]]
        R = rotation_bank(len(x), 180.0, seed=int(torch.randint(0, 2**31, (1,), generator=gen)))
        x = augment_points(R, x, aug, gen).to(device)
        recon, _ = ae(x)
        loss = chamfer_distance(recon, x).mean()
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
        total += float(loss)
    return total / steps


@torch.no_grad()
def _val_chamfer(ae: PointAutoencoder, clouds: Tensor) -> float:
    ae.eval()
    if not len(clouds):
        return float("nan")
    clouds = clouds.to(next(ae.parameters()).device)
    return float(chamfer_distance(ae(clouds)[0], clouds).mean())


def pretrain(cfg: PretrainConfig, progress: bool = True) -> dict[str, Any]:
    """Pretrain the object autoencoder on the training split's objects, write it to ``cfg.out`` and return
    a summary (objects, the last epoch's Chamfer distances, seconds, peak memory)."""
    from ..data import object_split

    device = resolve_device(cfg.device)
    preset = "cpu" if cfg.preset == "cpu" or (cfg.preset == "auto" and device.type != "cuda") else "paper"
    torch.set_num_threads(cfg.threads or os.cpu_count() or 2)
    torch.manual_seed(cfg.seed)
    ids, clouds = _object_clouds(cfg, progress)
    split = np.array([object_split(o, cfg.split_seed) for o in ids])
    pts_all = torch.from_numpy(clouds[:, : cfg.n_points].astype(np.float32))
    tr, va = pts_all[split == "train"], pts_all[split == "val"]
    ae = PointAutoencoder(preset_config(preset).pointnet, _decoder_config(preset)).to(device)
    opt = torch.optim.AdamW(ae.parameters(), lr=cfg.lr, weight_decay=1e-5)
    steps = max(1, len(tr) // cfg.batch_size)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda s: lr_factor(s, steps, steps * cfg.epochs))
    gen = torch.Generator().manual_seed(cfg.seed)
    t0 = time.perf_counter()
    history = []
    for epoch in range(cfg.epochs):
        desc = f"ae epoch {epoch + 1}/{cfg.epochs}"
        train_chamfer = _train_epoch(ae, tr, opt, sched, gen, cfg, desc, progress)
        val = _val_chamfer(ae, va)
        history.append({"epoch": epoch + 1, "train_chamfer": train_chamfer, "val_chamfer": val})
        if progress:
            print(f"{desc}  chamfer train {train_chamfer:.2e}  val {val:.2e}", flush=True)
    meta = {
        "preset": preset,
        "n_points": str(cfg.n_points),
        "history": json.dumps(history),
        "objects": str(len(tr)),
    }
    save_autoencoder(cfg.out, ae, meta)
    return {
        "train_objects": len(tr),
        "val_objects": len(va),
        "final": history[-1],
        "seconds": round(time.perf_counter() - t0, 1),
        "peak_rss_mb": peak_rss_mb(),
    }
