"""One epoch of training and one pass of validation."""

from __future__ import annotations

from dataclasses import dataclass, field

import torch
from torch import Tensor, nn

from .data import BatchMaker
from .device import to_device
from .step import TrainStep


@dataclass(eq=False)
class Trainer:
    """What the epochs of a run share: the step (and its DDP wrapper), the optimizer, the batches."""

    step: TrainStep
    model: nn.Module
    """``step``, or its ``DistributedDataParallel`` wrapper under ``torchrun``."""
    params: list[nn.Parameter]
    opt: torch.optim.Optimizer
    sched: torch.optim.lr_scheduler.LambdaLR
    batches: BatchMaker
    batch_size: int
    steps_per_epoch: int
    seed: int
    rank: int = 0
    world: int = 1
    log_every: int = 20
    device: torch.device = field(default_factory=lambda: torch.device("cpu"))
    """Where the step runs: each batch is moved there from the CPU tables."""

    def train_epoch(self, epoch: int, data: dict[str, Tensor], desc: str, progress: bool) -> dict[str, float]:
        """Train one epoch on this rank's share of a seeded permutation of ``data``; the mean ``loss``,
        ``eig``, ``art`` (the trained articulation loss) and ``mae`` (rad) per step."""
        from tqdm import tqdm

        n = len(data["hand"])
        perm = torch.randperm(n, generator=torch.Generator().manual_seed(self.seed * 7919 + epoch))
        per_rank = perm[self.rank :: self.world]
        agg = {"loss": 0.0, "eig": 0.0, "art": 0.0, "mae": 0.0}
        bar = tqdm(
            range(self.steps_per_epoch),
            desc=desc,
            disable=not progress or self.rank,
            unit="step",
            leave=False,
        )
        for i in bar:
            idx = per_rank[i * self.batch_size : (i + 1) * self.batch_size]
            if len(idx) == 0:
                continue
            loss, parts = self.model(*to_device(self.batches(data, idx, True), self.device))
            self.opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(self.params, 1.0)
            self.opt.step()
            self.sched.step()
            agg["loss"] += float(loss.detach())
            agg["eig"] += float(parts["eig"])
            agg["art"] += float(parts[self.step.loss])
            agg["mae"] += float(parts["mae"])
            if i % self.log_every == 0:
                bar.set_postfix(loss=f"{float(loss.detach()):.4f}", mae=f"{float(parts['mae']):.3f}")
        n_steps = max(1, self.steps_per_epoch)
        return {k: v / n_steps for k, v in agg.items()}

    @torch.no_grad()
    def validate(self, data: dict[str, Tensor]) -> dict[str, float]:
        """The mean ``loss``, ``eig``, ``kal``, ``mse`` and ``mae`` over every sample of ``data``, clean."""
        net = self.step.net
        net.eval()
        sums: dict[str, float] = {}
        n, total = 0, len(data["hand"])
        for s in range(0, total, 1024):
            idx = torch.arange(s, min(s + 1024, total))
            loss, parts = self.step(*to_device(self.batches(data, idx, False), self.device))
            k = len(idx)
            sums["loss"] = sums.get("loss", 0.0) + float(loss) * k
            for key, v in parts.items():
                sums[key] = sums.get(key, 0.0) + float(v) * k
            n += k
        net.train()
        return {k: v / n for k, v in sums.items()}
