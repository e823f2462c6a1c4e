"""Distributed training helpers: ``torchrun`` sets ``RANK`` / ``WORLD_SIZE``; the backend is gloo (CPU)."""

from __future__ import annotations

import os

import torch


def init_distributed() -> tuple[int, int]:
    """(rank, world size), joining the process group when ``torchrun`` started more than one process."""
    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world > 1 and not torch.distributed.is_initialized():
        torch.distributed.init_process_group("gloo")
    rank = torch.distributed.get_rank() if world > 1 else 0
    return rank, world


def barrier(world: int) -> None:
    """Wait for every process (nothing to wait for in a single process)."""
    if world > 1:
        torch.distributed.barrier()
