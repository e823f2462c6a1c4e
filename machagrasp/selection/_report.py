"""The selection metric's Markdown report and the score's reliability diagram."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .._io import atomic_write
from ._evaluate import METHODS, RANKERS


def judged_rankers(r: dict[str, Any]) -> list[str]:
    """The rankers one hand's results were judged by (no learned score where the checkpoint had none)."""
    return [k for k in RANKERS if f"all candidates / {k}" in r["methods"]]


def _pct(x: float | None) -> str:
    return "–" if x is None else f"{100 * x:.1f} %"


def _beside_section(out: dict[str, Any]) -> list[str]:
    """Every ranker's top-1 judged on each anchor protocol's verdicts (empty without them)."""
    lines: list[str] = []
    beside = sorted({b for r in out["per_hand"].values() for b in r.get("beside", {})})
    if beside:
        versions = out.get("protocol_versions", {})
        tags = [f"{b}/{versions[b]}" if b in versions else b for b in ("strict", *beside)]
        lines += [
            "## Beside strict (every candidate, the same ranking)",
            "",
            "The rankers order the candidates as above (the score predicts strict); each top-1 is judged on "
            "each protocol's verdicts.",
            "",
            "| hand | ranker | " + " | ".join(f"top-1 {t}" for t in tags) + " |",
            "|---|---|" + "---|" * len(tags),
        ]
        for hand, r in out["per_hand"].items():
            for ranker in judged_rankers(r):
                key = f"all candidates / {ranker}"
                cells = [_pct(r["methods"][key]["top1"])]
                cells += [
                    _pct(r["beside"][b]["methods"][key]["top1"]) if b in r.get("beside", {}) else "–"
                    for b in beside
                ]
                lines.append(f"| {hand} | {ranker} | " + " | ".join(cells) + " |")
            ceil = [_pct(r["ceiling_top1"])] + [
                _pct(r["beside"][b]["ceiling_top1"]) if b in r.get("beside", {}) else "–" for b in beside
            ]
            lines.append(f"| {hand} | ceiling | " + " | ".join(ceil) + " |")
        lines.append("")
    return lines


def _reproduction_section(repro: dict[str, Any]) -> list[str]:
    """The score's top candidate at each stored wrist pose, per pool (empty without them)."""
    lines: list[str] = []
    if repro:
        lines += [
            "## Reproduction with K (stored wrist poses of the test sets)",
            "",
            "The score's top candidate at each stored wrist pose, hold-tested: among the network's hypotheses, "
            "among as many prior pre-shapes, and among both.",
            "",
            "| hand | n | network hypotheses | prior pre-shapes | both |",
            "|---|---|---|---|---|",
        ]
        for hand, r in repro.items():
            cells = [
                f"{_pct(r[p]['rate'])} [{100 * r[p]['ci95'][0]:.0f}–{100 * r[p]['ci95'][1]:.0f}]"
                for p in ("network", "prior", "both")
            ]
            lines.append(f"| {hand} | {r['network']['n']} | " + " | ".join(cells) + " |")
        lines.append("")
    return lines


def render_selection(out: dict[str, Any]) -> str:
    lines = [
        "# Selection (strict, unseen objects)",
        "",
        f"{out['objects_per_hand']} objects per hand × {out['proposals']} naive wrist proposals; candidates: the "
        f"network's hypotheses, {out['prior']} prior pre-shapes and the two constant poses per proposal, each "
        "through the same decode, and the closing oracle from each proposal's open pre-shape. Every candidate "
        "is hold-tested once; each ranker's top 1 and top 5 (at most two per wrist pose) are judged on those "
        "verdicts. Random order is the mean over 20 shuffles.",
        "",
    ]
    for hand, r in out["per_hand"].items():
        lines += [
            f"## {hand} ({r['objects']} objects)",
            "",
            "| pool | ranker | top-1 | top-5 precision | coverage |",
            "|---|---|---|---|---|",
        ]
        for pool in METHODS:
            for ranker in judged_rankers(r):
                m = r["methods"][f"{pool} / {ranker}"]
                lines.append(
                    f"| {pool} | {ranker} | {_pct(m['top1'])} | {_pct(m['top5_precision'])} | {_pct(m['coverage'])} |"
                )
        s = r["seconds_per_object"]
        score = (
            f"Learned score on the {_pct(r['placed_share'])} of candidates that pass the placement check: AUC "
            f"{r['score_auc_placed'] or 0:.3f}, ECE {r['score_ece_placed']:.3f} (on every candidate "
            f"{r['score_auc'] or 0:.3f}, {r['score_ece']:.3f})"
            if "score_auc" in r
            else f"No success score (the checkpoint has none); {_pct(r['placed_share'])} of candidates pass the "
            "placement check"
        )
        lines += [
            "",
            f"Ceiling (some candidate holds): {_pct(r['ceiling_top1'])}. {score}; "
            f"ε's AUC on every candidate {r['epsilon_auc'] or 0:.3f}. Candidate "
            "success: " + ", ".join(f"{k} {_pct(v)}" for k, v in r["candidate_success"].items()) + ".",
            f"Compute per object (median, no physics): {1000 * s['ranking_total']:.0f} ms (proposals "
            f"{1000 * s['proposals']:.0f}, candidates and decode {1000 * s['candidates_and_decode']:.0f}, features "
            f"{1000 * s['features']:.0f}, score {1000 * s['score']:.0f}); the oracle's closing {1000 * s['oracle_closing']:.0f} ms.",
            "",
        ]
    lines += _beside_section(out)
    lines += _reproduction_section(out.get("reproduction") or {})
    return "\n".join(lines)


def selection_rows(
    per_hand: dict[str, Any], reproduction: dict[str, Any], versions: dict[str, int]
) -> list[dict[str, Any]]:
    """The results as flat rows (one per hand, pool and ranker; one per hand and pool of reproduction with
    K), each with its protocol and the version in ``versions`` (protocol -> version) its verdicts were made
    under."""
    tag = {"protocol": "strict", "protocol_version": versions["strict"]}
    rows = [
        {**tag, "hand": hand, "metric": "selection", "method": name, **m}
        for hand, r in per_hand.items()
        for name, m in r["methods"].items()
    ]
    rows += [
        {
            "protocol": b,
            "protocol_version": versions[b],
            "hand": hand,
            "metric": "selection",
            "method": name,
            **m,
        }
        for hand, r in per_hand.items()
        for b, j in r.get("beside", {}).items()
        for name, m in j["methods"].items()
    ]
    rows += [
        {**tag, "hand": hand, "metric": "reproduction with K", "method": pool, **v}
        for hand, r in reproduction.items()
        for pool, v in r.items()
    ]
    return rows


def render_reliability(out: dict[str, Any], path: Path) -> None:
    """The learned score's reliability diagram, one panel per hand: for each probability bin of the candidates
    that pass the placement check, the observed strict success against the mean predicted probability (on the
    diagonal when calibrated), over a histogram of how many candidates fall in the bin. Written atomically as
    an image in the format ``path``'s suffix names (PNG by default)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    hands = [h for h, r in out["per_hand"].items() if r.get("score_reliability")]
    fig, axes = plt.subplots(1, max(1, len(hands)), figsize=(3.4 * max(1, len(hands)), 3.6), squeeze=False)
    for ax, hand in zip(axes[0], hands):
        r = out["per_hand"][hand]
        bins = r["score_reliability"]
        n = sum(b["n"] for b in bins)
        share = ax.twinx()
        share.bar([(b["bin"] + 0.5) / 10 for b in bins], [b["n"] / n for b in bins], width=0.09, color="0.85")
        share.set_ylim(0, 1)
        share.set_yticks([])
        ax.set_zorder(share.get_zorder() + 1)
        ax.patch.set_visible(False)
        ax.plot([0, 1], [0, 1], "--", color="0.5", lw=1)
        ax.plot([b["predicted"] for b in bins], [b["observed"] for b in bins], "o-", ms=4)
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.set_xlabel("predicted P(hold)")
        ax.set_ylabel("observed success")
        ax.set_title(
            f"{hand}: ECE {r['score_ece_placed']:.3f}, AUC {r['score_auc_placed'] or 0:.3f}", fontsize=9
        )
        ax.grid(alpha=0.3)
    version = out.get("protocol_versions", {}).get("strict", "?")
    fig.suptitle(
        f"learned score on placed candidates (strict/{version}); bars: share of candidates", fontsize=9
    )
    fig.tight_layout()
    fmt = Path(path).suffix.lstrip(".").lower() or "png"
    atomic_write(path, lambda f: fig.savefig(f, format=fmt, dpi=110))
    plt.close(fig)
