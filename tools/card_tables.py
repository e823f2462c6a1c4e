"""Markdown tables for the model card from `machagrasp evaluate` JSON results (so no figure is copied by hand).

python tools/card_tables.py headline static_assets/checkpoints/eval/base_reproduction.json [proposal]
python tools/card_tables.py anchors static_assets/checkpoints/eval/base_reproduction.json
python tools/card_tables.py seeds static_assets/checkpoints/eval/seeds.json
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

DECODED_BASELINES = ("mid+decode", "open+decode", "pca_mean+decode", "nn+decode")
PUBLISHED = {  # MachaGrasp paper, Table I (their Isaac Gym check, 28 unseen objects, predicted wrist poses)
    "MachaGrasp (KAL), paper": {"shadowhand": 90.7, "allegro": 91.8, "barrett": 93.1},
    "MachaGrasp (MSE), paper": {"shadowhand": 88.4, "allegro": 90.6, "barrett": 91.6},
    "DRO-Grasp, in the paper's Table I": {"shadowhand": 80.0, "allegro": 90.7, "barrett": 96.5},
    "GraspIt!, in the paper's Table I": {"allegro": 92.0, "barrett": 87.7},
    "DexGraspNet, in the paper's Table I": {"shadowhand": 86.1, "allegro": 45.4, "barrett": 60.9},
}


def cell(r: dict[str, Any] | None) -> str:
    if r is None:
        return "–"
    lo, hi = r["ci95"]
    return f"{100 * r['rate']:.1f} % [{100 * lo:.0f}–{100 * hi:.0f}]"


def rows(out: dict[str, Any], metric: str, protocol: str = "strict") -> dict[str, dict[str, Any]]:
    return {
        h: {m: p[protocol] for m, p in out["per_hand"][h].get(metric, {}).items() if protocol in p}
        for h in out["per_hand"]
    }


def headline(out: dict[str, Any], metric: str = "reproduction") -> str:
    first = out["methods"][0]
    names = [c["name"] for c in out["checkpoints"]]
    second = names[1] if len(names) > 1 else None
    lines = [
        f"| hand | n | {first} (network + decode) | best baseline + decode | difference (points) | "
        f"{first} alone | {f'{second} (network + decode) | ' if second else ''}closing oracle | tip error {first} / best baseline |",
        "|---|---|---|---|---|---|" + ("---|" if second else "") + "---|---|",
    ]
    for h, by in rows(out, metric).items():
        if first not in by:
            continue
        base = {m: by[m] for m in DECODED_BASELINES if m in by}
        if not base:
            continue
        best_m = max(base, key=lambda m: base[m]["rate"])
        best = base[best_m]
        d = 100 * (by[first]["rate"] - best["rate"])
        tip = by[first].get("mean_tip_error_mm"), best.get("mean_tip_error_mm")
        tip_s = "–" if None in tip else f"{tip[0]:.1f} / {tip[1]:.1f} mm"
        lines.append(
            f"| {h} | {by[first]['n']} | {cell(by[first])} | {cell(best)} ({best_m}) | {d:+.1f} | "
            f"{cell(by.get(first + ' alone'))} | {cell(by.get(second)) + ' | ' if second else ''}"
            f"{cell(by.get('oracle'))} | {tip_s} |"
        )
    return "\n".join(lines)


def anchors(out: dict[str, Any]) -> str:
    first = out["methods"][0]
    methods = [first, f"{first} alone", "mid+decode", "oracle", "stored"]
    hands = list(out["per_hand"])
    lines = ["| method | protocol | " + " | ".join(hands) + " |", "|---|---|" + "---|" * len(hands)]
    for m in methods:
        for p in out["protocols"]:
            cells = [cell(rows(out, "reproduction", p)[h].get(m)) for h in hands]
            lines.append(f"| {m} (ours) | {p} | " + " | ".join(cells) + " |")
    for name, by in PUBLISHED.items():
        lines.append(
            f"| {name} | theirs | " + " | ".join(f"{by[h]:.1f} %" if h in by else "–" for h in hands) + " |"
        )
    return "\n".join(lines)


def mean_std(xs: list[float], k: float = 100.0) -> str:
    """``mean ± std`` (sample std) of ``xs`` scaled by ``k``."""
    import numpy as np

    return f"{k * np.mean(xs):.1f} ± {k * np.std(xs, ddof=1):.1f}" if len(xs) > 1 else "–"


def seeds(out: dict[str, Any]) -> str:
    names = [c["name"] for c in out["checkpoints"]]  # KAL, MSE, KAL#2, MSE#2, ... (one per seed)
    groups = {loss: [n for n in names if n.split("#")[0] == loss] for loss in ("KAL", "MSE")}
    lines = [
        "| hand | loss | seeds | reproduction | proposal success | network alone (reproduction) | fingertip error (mm) |",
        "|---|---|---|---|---|---|---|",
    ]
    for h, by in out["per_hand"].items():
        for loss, ms in groups.items():
            rep = [by["reproduction"][m]["strict"] for m in ms]
            alone = [by["reproduction"][m + " alone"]["strict"] for m in ms]
            prop = [by["proposal"][m]["strict"] for m in ms] if "proposal" in by else []
            lines.append(
                f"| {h} | {loss} | {len(ms)} | {mean_std([r['rate'] for r in rep])} % | "
                f"{mean_std([r['rate'] for r in prop])} % | {mean_std([r['rate'] for r in alone])} % | "
                f"{mean_std([r['mean_tip_error_mm'] for r in rep], 1.0)} |"
            )
    return "\n".join(lines)


if __name__ == "__main__":
    kind, path = sys.argv[1], Path(sys.argv[2])
    data = json.loads(path.read_text())
    if kind == "headline":
        print(headline(data, sys.argv[3] if len(sys.argv) > 3 else "reproduction"))
    elif kind == "anchors":
        print(anchors(data))
    else:
        print(seeds(data))
