"""Where a training run computes: the device (``--device cpu|cuda|auto``), the process-group backend that
goes with it under ``torchrun``, the mixed precision that is safe on it, and the model preset that suits it.

The data tables, the object-feature cache and the hand kinematics of the penetration and contact terms stay
on the CPU; each step's batch is moved to the device, and checkpoints and resume states are written from the
CPU, so a run started on a GPU resumes on a CPU and the other way round.
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
from collections.abc import Iterator
from typing import Any, Literal

import torch

from ..errors import ConfigError

DeviceChoice = Literal["auto", "cpu", "cuda"]
Preset = Literal["auto", "cpu", "paper", "paper-heads"]


def resolve_device(choice: DeviceChoice, local_rank: int | None = None) -> torch.device:
    """The device of this process: ``auto`` is CUDA where torch sees a GPU, else the CPU; under ``torchrun``
    each process takes the GPU of its ``LOCAL_RANK`` (``local_rank`` overrides the environment)."""
    if choice not in ("auto", "cpu", "cuda"):
        raise ConfigError(f"unknown device {choice!r}", fix="pass --device cpu, cuda or auto")
    if choice == "cpu" or (choice == "auto" and not torch.cuda.is_available()):
        return torch.device("cpu")
    if not torch.cuda.is_available():
        raise ConfigError(
            "--device cuda, but torch sees no CUDA GPU (a CPU-only torch build, or no driver)",
            fix="install a CUDA build of torch on a GPU machine, or pass --device cpu (or auto)",
        )
    rank = int(os.environ.get("LOCAL_RANK", "0")) if local_rank is None else local_rank
    if rank >= torch.cuda.device_count():
        raise ConfigError(
            f"process {rank} has no GPU of its own ({torch.cuda.device_count()} visible)",
            fix="start at most one torchrun process per GPU (--nproc-per-node)",
        )
    return torch.device("cuda", rank)


def process_group_backend(device: torch.device) -> str:
    """NCCL between GPUs, gloo between CPU processes."""
    return "nccl" if device.type == "cuda" else "gloo"


def amp_dtype(device: torch.device) -> torch.dtype | None:
    """The autocast dtype of the network's forward pass on ``device``: bfloat16 on a GPU that supports it
    (its float32 range needs no loss scaling), none elsewhere (float16 without a scaler underflows, and on
    the CPU autocast is slower than float32)."""
    if device.type == "cuda" and torch.cuda.is_bf16_supported():
        return torch.bfloat16
    return None


@contextlib.contextmanager
def autocast(device: torch.device) -> Iterator[None]:
    """Mixed precision for the network's forward pass where :func:`amp_dtype` allows it, else a no-op."""
    dtype = amp_dtype(device)
    if dtype is None:
        yield
        return
    with torch.autocast(device_type=device.type, dtype=dtype):
        yield


def resolve_preset(preset: Preset, device: torch.device, pretrained_objects: object | None) -> Preset:
    """``auto``: the ``cpu`` sizes on the CPU; on a GPU the paper's, ``paper`` when ``pretrained_objects``
    names an autoencoder (it must be paper-sized: ``machagrasp pretrain-objects --preset paper``), else
    ``paper-heads`` (the paper's morphology encoder and amplitude predictor on the bundled object encoder,
    which is ``cpu``-sized)."""
    if preset != "auto":
        return preset
    if device.type != "cuda":
        return "cpu"
    return "paper" if pretrained_objects is not None else "paper-heads"


def to_device(x: Any, device: torch.device) -> Any:
    """``x`` with every tensor in it moved to ``device``: tensors, tuples, lists, dicts and dataclasses
    (rebuilt, not changed in place); anything else as it is."""
    if isinstance(x, torch.Tensor):
        return x.to(device, non_blocking=True)
    if isinstance(x, tuple | list):
        return type(x)(to_device(v, device) for v in x)
    if isinstance(x, dict):
        return {k: to_device(v, device) for k, v in x.items()}
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        changes = {f.name: to_device(getattr(x, f.name), device) for f in dataclasses.fields(x) if f.init}
        return dataclasses.replace(x, **changes)
    return x
