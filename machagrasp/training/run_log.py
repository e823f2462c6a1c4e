"""The run's training log: ``log.csv`` (one row per epoch) and its plot, ``loss.png``."""

from __future__ import annotations

import csv
from pathlib import Path

LOG_COLUMNS = (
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
)
"""``*_art`` is the articulation loss the run trains (KAL or MSE); ``*_mae`` is in radians."""


def start_log(path: Path) -> None:
    """Start ``path`` afresh with the header row."""
    with path.open("w", newline="") as f:
        csv.writer(f).writerow(LOG_COLUMNS)


def append_log(
    path: Path,
    epoch: int,
    lr: float,
    train: dict[str, float],
    val: dict[str, float],
    val_art: float,
    seconds: float,
    rss_mb: float,
) -> None:
    """Append one epoch's row (``epoch`` counted from 1)."""
    row = [
        epoch,
        f"{lr:.3g}",
        f"{train['loss']:.6f}",
        f"{train['eig']:.6f}",
        f"{train['art']:.6f}",
        f"{train['mae']:.5f}",
        f"{val['loss']:.6f}",
        f"{val['eig']:.6f}",
        f"{val_art:.6f}",
        f"{val['mae']:.5f}",
        f"{seconds:.1f}",
        f"{rss_mb:.0f}",
    ]
    with path.open("a", newline="") as f:
        csv.writer(f).writerow(row)


def plot_log(log_path: Path, png: Path) -> None:
    """Plot the losses (log scale) and the mean absolute errors per epoch (nothing for an empty log)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with log_path.open() as f:
        rows = list(csv.DictReader(f))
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
