"""Distributed training helpers: ``torchrun`` sets ``RANK`` / ``WORLD_SIZE``; the processes talk over NCCL on
GPUs and gloo on CPUs (:func:`~machagrasp.training.device.process_group_backend`)."""

from __future__ import annotations

import os

import torch


def init_distributed(device: torch.device | None = None) -> tuple[int, int]:
    """(rank, world size), joining the process group when ``torchrun`` started more than one process, over
    the backend that suits ``device`` (default: the CPU)."""
    from .device import process_group_backend

    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world > 1 and not torch.distributed.is_initialized():
        torch.distributed.init_process_group(process_group_backend(device or torch.device("cpu")))
    rank = torch.distributed.get_rank() if world > 1 else 0
    return rank, world


def barrier(world: int) -> None:
    """Wait for every process (nothing to wait for in a single process)."""
    if world > 1:
        torch.distributed.barrier()
