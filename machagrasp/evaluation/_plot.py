"""The bar chart of an evaluation: success per hand and method, one panel per (metric, protocol)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from .._io import atomic_write
from ._names import METRICS, label, protocol_tag


def _bars(r: dict[str, Any] | None) -> tuple[float, float, float]:
    """(rate, distance down to the interval's low end, up to its high end); NaN where not measured."""
    if r is None or r["rate"] is None:
        return np.nan, 0.0, 0.0
    return r["rate"], r["rate"] - r["ci95"][0], r["ci95"][1] - r["rate"]


def render_plot(out: dict[str, Any], path: Path) -> None:
    """Bar chart: success per hand (groups) and method (bars), one panel per (metric, protocol)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ph, hands, methods = out["per_hand"], list(out["hands"]), out["methods"]
    panels = [(m, p) for p in out["protocols"] for m in METRICS if any(m in ph.get(h, {}) for h in hands)]
    if not panels:
        panels = [("reproduction", out["protocols"][0])]
    fig, axes = plt.subplots(
        len(panels),
        1,
        figsize=(max(6.0, 1.6 * len(hands) * max(1, len(methods)) / 3), 3.2 * len(panels)),
        squeeze=False,
    )
    width = 0.8 / max(1, len(methods))
    x = np.arange(len(hands))
    for ax, (metric, protocol) in zip(axes[:, 0], panels):
        for j, m in enumerate(methods):
            bars = [_bars(ph.get(h, {}).get(metric, {}).get(m, {}).get(protocol)) for h in hands]
            rates, lo, hi = (list(col) for col in zip(*bars))
            ax.bar(
                x + (j - (len(methods) - 1) / 2) * width,
                rates,
                width,
                yerr=[lo, hi],
                capsize=2,
                label=label(m),
            )
        ax.set_xticks(x, hands)
        ax.set_ylim(0, 1.05)
        ax.set_ylabel("success")
        ax.set_title(f"{metric} success ({protocol_tag(out, protocol)})")
        ax.grid(axis="y", alpha=0.3)
    axes[0, 0].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fmt = Path(path).suffix.lstrip(".").lower() or "png"  # as savefig infers it from a file name
    atomic_write(path, lambda f: fig.savefig(f, format=fmt, dpi=110))
    plt.close(fig)
