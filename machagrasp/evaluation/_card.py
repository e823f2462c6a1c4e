"""The model card's and the README's tables, made from the shipped ``machagrasp evaluate`` results, so that
no figure is copied by hand: ``machagrasp card`` rewrites every table between a ``<!-- table: KIND ARGS -->``
line and a ``<!-- /table -->`` line from the JSON it names; ``--check`` only reports what would change.

Kinds (ARGS are result names in the evaluation folder, then options):

* ``headline RESULT [proposal]``: the network + decode against the best cheap start + decode, per hand;
* ``anchors RESULT [proposal]``: method x protocol x hand beside the published figures;
* ``fewshot RESULT``: the few-shot hand under every protocol;
* ``summary RESULT FEWSHOT``: the README's few-line table of the strict reproduction;
* ``seeds RESULT``: KAL against MSE over seeds (mean ± std);
* ``selection RESULT``: top-1 and top-5 precision of the learned ranker against the analytic ones, random
  order and the ceiling, over every candidate (``machagrasp evaluate-selection``);
* ``selection_pools RESULT``: the learned ranker's top-1 within each generator's candidates, with coverage;
* ``selection_reproduction RESULT``: the score's top candidate at each stored wrist pose, per candidate set;
* ``selection_beside RESULT``: each ranker's top-1 judged on strict's verdicts and on those of the protocols
  beside it (``--beside``);
* ``adapt RUN...``: one row per ``machagrasp adapt`` summary;
* ``loo RESULT...``: leave one out on the real hands (``make loo``), a row per hand.
* ``loo_selection EVERYTHING LEFT_OUT...``: leave one out through the selection (``make loo-select``), ranked
  by ε, a row per real hand of the selection of the checkpoint trained on everything.
* ``zeroshot RESULT``: proposal success zero-shot, a row per real hand and one per pooled group of procedural
  hands (fresh, written reversed, jaws), for each checkpoint, the constant start and the oracle.

Every protocol is named with the version the result ran (``strict/2``), so a result made before a protocol's
version changed still says what it measured.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ConfigError
from ._names import protocol_tag

DECODED_BASELINES = ("mid+decode", "open+decode", "pca_mean+decode", "nn+decode")
PUBLISHED = {  # MachaGrasp paper, Table I (their Isaac Gym check, 28 unseen objects, predicted wrist poses)
    "MachaGrasp (KAL), paper": {"shadowhand": 90.7, "allegro": 91.8, "barrett": 93.1},
    "MachaGrasp (MSE), paper": {"shadowhand": 88.4, "allegro": 90.6, "barrett": 91.6},
    "DRO-Grasp, in the paper's Table I": {"shadowhand": 80.0, "allegro": 90.7, "barrett": 96.5},
    "GraspIt!, in the paper's Table I": {"allegro": 92.0, "barrett": 87.7},
    "DexGraspNet, in the paper's Table I": {"shadowhand": 86.1, "allegro": 45.4, "barrett": 60.9},
}
PUBLISHED_AVERAGE = {  # the table's own "Avg." column (GraspIt!'s has no Shadow figure)
    "MachaGrasp (KAL), paper": 91.9,
    "MachaGrasp (MSE), paper": 90.2,
    "DRO-Grasp, in the paper's Table I": 89.1,
    "GraspIt!, in the paper's Table I": 89.9,
    "DexGraspNet, in the paper's Table I": 64.1,
}
PUBLISHED_SECONDS = {  # the table's average time per successful grasp (RTX 2080 Ti; DexGraspNet's optimiser)
    "MachaGrasp (KAL), paper": "0.353 s",
    "MachaGrasp (MSE), paper": "0.357 s",
    "DRO-Grasp, in the paper's Table I": "0.564 s",
    "GraspIt!, in the paper's Table I": "–",
    "DexGraspNet, in the paper's Table I": "> 480 s",
}
PUBLISHED_FEWSHOT = 85.6  # the paper's few-shot Robotiq 3F success on unseen objects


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


def _seconds(rs: list[dict[str, Any] | None]) -> str:
    """Mean time per successful grasp (the method's compute over its successes, as the paper's Table I)."""
    xs = [r["seconds_per_success"] for r in rs if r and r.get("seconds_per_success")]
    return f"{1000 * sum(xs) / len(xs):.1f} ms" if xs else "–"


def anchors(out: dict[str, Any], metric: str = "reproduction") -> str:
    """Method x protocol x hand for our checkpoint, its network alone, the constant-pose baseline, the closing
    oracle and the stored grasps (those the result has), with the average over hands and the time per
    successful grasp; then the published rows, marked as theirs."""
    first = out["methods"][0]
    hands = list(out["per_hand"])
    methods = [
        m
        for m in (first, f"{first} alone", "mid+decode", "oracle", "stored")
        if any(m in rows(out, metric, p)[h] for p in out["protocols"] for h in hands)
    ]
    lines = [
        "| method | protocol | " + " | ".join(hands) + " | average | time per successful grasp |",
        "|---|---|" + "---|" * len(hands) + "---|---|",
    ]
    for m in methods:
        for p in out["protocols"]:
            rs = [rows(out, metric, p)[h].get(m) for h in hands]
            avg = [r["rate"] for r in rs if r]
            mean = f"{100 * sum(avg) / len(avg):.1f} %" if len(avg) == len(hands) else "–"
            time = _seconds(rs) if m != "stored" else "–"
            tag = protocol_tag(out, p)
            lines.append(
                f"| {m} (ours) | {tag} | " + " | ".join(cell(r) for r in rs) + f" | {mean} | {time} |"
            )
    for name, by in PUBLISHED.items():
        lines.append(
            f"| {name} | theirs | "
            + " | ".join(f"{by[h]:.1f} %" if h in by else "–" for h in hands)
            + f" | {PUBLISHED_AVERAGE[name]:.1f} % | {PUBLISHED_SECONDS[name]} |"
        )
    return "\n".join(lines)


def fewshot(out: dict[str, Any]) -> str:
    """The few-shot hand's table: every protocol for the fine-tuned pair, the base model zero-shot, the best
    cheap start + decode, the oracle and the stored grasps; then the published figure."""
    (hand,) = out["per_hand"]
    by_p = {p: rows(out, "reproduction", p)[hand] for p in out["protocols"]}
    strict = by_p["strict"]
    best = max((m for m in DECODED_BASELINES if m in strict), key=lambda m: strict[m]["rate"])
    names = [c["name"] for c in out["checkpoints"]]  # fine-tuned KAL, fine-tuned MSE, base KAL
    label = {names[0]: names[0], f"{names[0]} alone": f"{names[0]} alone", names[1]: names[1]}
    if len(names) > 2:
        label[names[2]] = f"base {names[2]}, zero-shot"
    label[best] = f"best baseline + decode ({best.removesuffix('+decode')}, by strict)"
    label["oracle"] = "closing oracle"
    label["stored"] = "stored"
    lines = [
        "| method | "
        + " | ".join(protocol_tag(out, p) for p in out["protocols"])
        + " | time per successful grasp (strict) |",
        "|---|" + "---|" * len(out["protocols"]) + "---|",
    ]
    for m, text in label.items():
        cells = [cell(by_p[p].get(m)) for p in out["protocols"]]
        time = _seconds([strict.get(m)]) if m != "stored" else "–"
        lines.append(f"| {text} | " + " | ".join(cells) + f" | {time} |")
    theirs = [f"{PUBLISHED_FEWSHOT:.1f} % (their check)" if p == "paper" else "–" for p in out["protocols"]]
    lines.append("| MachaGrasp few-shot Robotiq 3F (theirs) | " + " | ".join(theirs) + " | – |")
    return "\n".join(lines)


def summary(out: dict[str, Any], few: dict[str, Any]) -> str:
    """The README's few-line table: reproduction under strict for the first checkpoint + decode, the best
    cheap start + the same decode, the network alone and the closing oracle, per base hand and for the
    few-shot hand."""
    first, ffirst = out["methods"][0], few["methods"][0]
    (fhand,) = few["per_hand"]
    tag = protocol_tag(out, "strict")
    hands = list(out["per_hand"])
    by = {h: rows(out, "reproduction")[h] for h in hands}
    by[fhand] = rows(few, "reproduction")[fhand]

    def best(h: str) -> dict[str, Any] | None:
        base = [by[h][m] for m in DECODED_BASELINES if m in by[h]]
        return max(base, key=lambda r: r["rate"]) if base else None

    lines = [
        f"| reproduction, {tag} | " + " | ".join(hands) + f" | {fhand} (few-shot) |",
        "|---|" + "---|" * (len(hands) + 1),
    ]
    for label, pick in (
        (f"{first} network + decode", lambda h: by[h].get(first if h != fhand else ffirst)),
        ("best cheap start + the same decode", best),
        (f"{first} network alone", lambda h: by[h].get((first if h != fhand else ffirst) + " alone")),
        ("closing oracle", lambda h: by[h].get("oracle")),
    ):
        lines.append(f"| {label} | " + " | ".join(cell(pick(h)) for h in [*hands, fhand]) + " |")
    return "\n".join(lines)


def mean_std(xs: list[float], k: float = 100.0) -> str:
    """``mean ± std`` (sample std) of ``xs`` scaled by ``k``."""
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


def _top1(m: dict[str, Any], n: int) -> str:
    """Top-1 with its 95 % Wilson interval over ``n`` objects (a random order's expected share has none)."""
    from ..stats import wilson_interval

    k = m["top1_successes"]
    if abs(k - round(k)) > 1e-9:
        return f"{100 * m['top1']:.1f} %"
    lo, hi = wilson_interval(round(k), n)
    return f"{100 * m['top1']:.1f} % [{100 * lo:.0f}–{100 * hi:.0f}]"


SELECTION_RANKERS = (
    ("learned", "learned score"),
    ("epsilon", "Ferrari–Canny ε"),
    ("heuristic", "contact-count / penetration heuristic"),
    ("learned, no placement check", "learned score, no placement check"),
    ("random", "random order (mean proposal success)"),
)


def _judged(out: dict[str, Any], rankers: Sequence[tuple[str, str]]) -> list[tuple[str, str]]:
    """The (key, label) of ``rankers`` that some hand of a selection result was judged by (the learned
    score's only where the checkpoint had one)."""
    from ..selection import judged_rankers

    seen = {k for r in out["per_hand"].values() for k in judged_rankers(r)}
    return [(key, label) for key, label in rankers if key in seen]


def selection(out: dict[str, Any]) -> str:
    hands = list(out["per_hand"])
    tag = protocol_tag(out, "strict")
    lines = [
        f"| all candidates, {tag}: ranker | " + " | ".join(f"{h} top-1 | {h} top-5" for h in hands) + " |",
        "|---|" + "---|---|" * len(hands),
    ]
    for key, label in _judged(out, SELECTION_RANKERS):
        judged = [out["per_hand"][h]["methods"].get(f"all candidates / {key}") for h in hands]
        cells = [
            f"{_top1(m, out['per_hand'][h]['objects'])} | {100 * m['top5_precision']:.1f} %" if m else "– | –"
            for h, m in zip(hands, judged)
        ]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    ceiling = [f"{100 * out['per_hand'][h]['ceiling_top1']:.1f} % | –" for h in hands]
    lines.append("| ceiling (some candidate holds) | " + " | ".join(ceiling) + " |")
    return "\n".join(lines)


SELECTION_POOLS = ("network hypotheses", "prior pre-shapes", "constant poses", "closing oracle")


def selection_pools(out: dict[str, Any]) -> str:
    """Each pool's top-1 and coverage, ranked by the learned score (by ε where the checkpoint had none)."""
    from ..selection import judged_rankers

    hands = list(out["per_hand"])
    scored = all("learned" in judged_rankers(out["per_hand"][h]) for h in hands)
    key, label = ("learned", "learned score") if scored else ("epsilon", "ε")
    lines = [
        f"| candidates ({label}) | " + " | ".join(f"{h} top-1 | {h} coverage" for h in hands) + " |",
        "|---|" + "---|---|" * len(hands),
    ]
    for pool in SELECTION_POOLS:
        cells = []
        for h in hands:
            r = out["per_hand"][h]
            m = r["methods"][f"{pool} / {key}"]
            cells.append(f"{_top1(m, r['objects'])} | {100 * m['coverage']:.1f} %")
        lines.append(f"| {pool} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def selection_reproduction(out: dict[str, Any]) -> str:
    hands = list(out["reproduction"])
    lines = [
        f"| reproduction with K, {protocol_tag(out, 'strict')} | " + " | ".join(hands) + " |",
        "|---|" + "---|" * len(hands),
    ]
    for key, label in (
        ("network", "top-scored of the network's hypotheses"),
        ("prior", "top-scored of as many prior pre-shapes"),
        ("both", "top-scored of both"),
    ):
        lines.append(
            f"| {label} | " + " | ".join(cell(out["reproduction"][h].get(key)) for h in hands) + " |"
        )
    return "\n".join(lines)


def selection_beside(out: dict[str, Any]) -> str:
    """Each ranker's top-1 over every candidate judged on strict's verdicts and on each protocol's beside it
    (the ranking is the same; only the verdicts change)."""
    hands = list(out["per_hand"])
    beside = sorted({b for h in hands for b in out["per_hand"][h].get("beside", {})})
    if not beside:
        raise ConfigError("this selection result has no protocol beside strict", fix="run it with --beside")
    rankers = _judged(out, SELECTION_RANKERS[:3])
    lines = [
        "| hand | protocol | " + " | ".join(label for _, label in rankers) + " | ceiling |",
        "|---|---|" + "---|" * (len(rankers) + 1),
    ]
    for h in hands:
        r = out["per_hand"][h]
        for protocol, judged in (("strict", r), *((b, r["beside"][b]) for b in beside if b in r["beside"])):
            cells = [_top1(judged["methods"][f"all candidates / {key}"], r["objects"]) for key, _ in rankers]
            lines.append(
                f"| {h} | {protocol_tag(out, protocol)} | "
                + " | ".join(cells)
                + f" | {100 * judged['ceiling_top1']:.1f} % |"
            )
    return "\n".join(lines)


def _pct_ci(m: dict[str, Any]) -> str:
    lo, hi = m["ci95"]
    return f"{100 * m['rate']:.1f} % [{100 * lo:.0f}–{100 * hi:.0f}]"


def adapt(*runs: dict[str, Any]) -> str:
    """One row per ``machagrasp adapt`` summary (``--json``): the choice's counts and decision, then before,
    fine-tuned, after (the kept one) and the oracle on the report objects, and the run's wall time."""
    lines = [
        "| hand | base on it | choice: fine-tuned vs base | kept | before | fine-tuned | after (kept) "
        "| closing oracle | wall |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in runs:
        c, m = r["stages"]["choice"], r["evaluation"]["methods"]
        known = "trained on it" if r["base_trained_on_hand"] else "zero-shot"
        p = f"; p = {c['p_value']:.2g}" if c["gained"] > c["lost"] else ""
        counts = (
            f"{c['finetuned']} vs {c['base']} of {c['poses']} ({c['gained']} gained, {c['lost']} lost{p})"
        )
        wall = sum(s["wall_s"] for s in r["stages"].values())
        lines.append(
            f"| {r['hand']} ({r['hand_dof']} DoF) | {known} | {counts} | {c['kept']} | {_pct_ci(m['before'])} "
            f"| {_pct_ci(m['finetuned'])} | {_pct_ci(m['after'])} | {_pct_ci(m['oracle'])} | {wall:.0f} s |"
        )
    return "\n".join(lines)


def _loo_cells(out: dict[str, Any], hand: str, left_out: bool) -> list[str]:
    """A hand's proposal success (strict) under the report's first checkpoint (+ decode), the checkpoint
    trained on everything, the constant mid-range start + decode and the closing oracle."""
    ph = out["per_hand"][hand]["proposal"]
    names = [c["name"] for c in out["checkpoints"]]
    first = cell(ph[names[0]].get("strict"))
    everything = cell(ph[names[1]].get("strict")) if left_out else "(the same)"
    return [first, everything, cell(ph["mid+decode"].get("strict")), cell(ph["oracle"].get("strict"))]


def loo(*reports: dict[str, Any]) -> str:
    """Leave one out: a row per real hand (and its bundled twin) of ``make loo``'s reports. A report of two
    checkpoints is a left-out one (trained without the hand and its twin) beside the one trained on
    everything; a report of one checkpoint is the one trained on everything, on real hands with no twin in any
    training set (so it is the one left without them)."""
    lines = [
        "| hand | DoF | checkpoint without it (+ decode) | trained on everything (+ decode) "
        "| constant mid + decode | closing oracle |",
        "|---|---|---|---|---|---|",
    ]
    for out in reports:
        left_out = len(out["checkpoints"]) > 1
        for hand, info in out["hands"].items():
            if "proposal" not in out["per_hand"].get(hand, {}):
                continue
            real = hand.split(":", 1)[1] if ":" in hand else None
            name = f"{real} (real)" if real else f"{hand} (bundled twin)"
            cells = _loo_cells(out, hand, left_out)
            lines.append(f"| {name} | {info['dof']} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def loo_selection(everything: dict[str, Any], *left_out: dict[str, Any]) -> str:
    """Leave one out through the selection (``make loo-select``), a row per real hand of ``everything`` (the
    selection of the checkpoint trained on everything): from the left-out report that holds the hand where
    there is one (trained without its bundled twin), else from ``everything``, which no training set with the
    hand went into. Every figure is ranked by ε, as ``best()`` ranks a hand its checkpoint was not trained on:
    top-1 over every candidate with its interval, and within each generator's candidates; the network's
    coverage beside that of as many prior draws; the ceiling."""
    own = {h: out for out in left_out for h in out["per_hand"]}
    lines = [
        "| hand | objects | without it: top-1 | trained on everything: top-1 | its hypotheses: top-1 "
        f"| coverage at K: its K hypotheses · K prior draws | {everything['prior']} prior pre-shapes: top-1 "
        "| constant poses: top-1 | closing oracle: top-1 | ceiling |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for hand, base in everything["per_hand"].items():
        r = own[hand]["per_hand"][hand] if hand in own else base
        n, m = r["objects"], r["methods"]
        pool = {p: m[f"{p} / epsilon"] for p in SELECTION_POOLS}
        mc = r.get("matched_coverage")
        cells = [
            str(n),
            _top1(m["all candidates / epsilon"], n),
            _top1(base["methods"]["all candidates / epsilon"], base["objects"])
            if hand in own
            else "(the same)",
            _top1(pool["network hypotheses"], n),
            f"K = {mc['k']}: {100 * mc['network']:.1f} · {100 * mc['prior']:.1f} %" if mc else "–",
            _top1(pool["prior pre-shapes"], n),
            _top1(pool["constant poses"], n),
            _top1(pool["closing oracle"], n),
            f"{100 * r['ceiling_top1']:.1f} %",
        ]
        lines.append(f"| {hand} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


ZERO_SHOT_GROUPS = (
    ("rev_proc_", "fresh procedural hands, joints written reversed"),
    ("proc_jaw_", "fresh parallel jaws"),
    ("proc_", "fresh procedural hands"),
)
"""Pooled rows of the zero-shot table: hand labels by prefix (the first that matches), and their name."""


def _pooled(results: list[dict[str, Any]]) -> dict[str, Any] | None:
    """One result of several hands' proposals: their successes over their poses, with its Wilson interval."""
    from ..stats import wilson_interval

    if not results:
        return None
    k, n = sum(r["successes"] for r in results), sum(r["n"] for r in results)
    return {"rate": k / max(n, 1), "ci95": wilson_interval(k, n), "n": n}


def zeroshot(out: dict[str, Any]) -> str:
    """Proposal success (strict) zero-shot: a row per real hand, then each group of
    :data:`ZERO_SHOT_GROUPS` pooled, under each checkpoint (+ its decode), the constant mid-range start +
    decode and the closing oracle."""
    names = [c["name"] for c in out["checkpoints"]]
    methods = [*names, "mid+decode", "oracle"]
    per = {h: out["per_hand"][h].get("proposal", {}) for h in out["per_hand"]}
    tag = protocol_tag(out, "strict")
    lines = [
        f"| hands ({tag}) | poses | "
        + " | ".join(f"{n} + decode" for n in names)
        + " | constant mid + decode | closing oracle |",
        "|---|---|" + "---|" * len(methods),
    ]
    groups: dict[str, list[str]] = {label: [] for _, label in ZERO_SHOT_GROUPS}
    for hand in per:
        if ":" in hand:
            info = out["hands"][hand]
            n = per[hand][names[0]]["strict"]["n"] if names[0] in per[hand] else 0
            cells = [cell(per[hand].get(m, {}).get("strict")) for m in methods]
            lines.append(
                f"| {hand.split(':', 1)[1]} (real, {info['dof']} DoF) | {n} | " + " | ".join(cells) + " |"
            )
            continue
        label = next((lb for prefix, lb in ZERO_SHOT_GROUPS if hand.startswith(prefix)), None)
        if label is not None:
            groups[label].append(hand)
    for label, hands in groups.items():
        if not hands:
            continue
        pooled = [_pooled([per[h][m]["strict"] for h in hands if m in per[h]]) for m in methods]
        n = pooled[0]["n"] if pooled[0] else 0
        lines.append(f"| {len(hands)} {label}, pooled | {n} | " + " | ".join(cell(r) for r in pooled) + " |")
    return "\n".join(lines)


Table = Callable[..., str]
TABLES: dict[str, Table] = {
    "headline": headline,
    "anchors": anchors,
    "fewshot": fewshot,
    "summary": summary,
    "seeds": seeds,
    "selection": selection,
    "selection_pools": selection_pools,
    "selection_reproduction": selection_reproduction,
    "selection_beside": selection_beside,
    "adapt": adapt,
    "loo": loo,
    "loo_selection": loo_selection,
    "zeroshot": zeroshot,
}
MARKER = re.compile(r"^<!-- table: (?P<spec>[^>]+?) -->\n(?P<body>.*?)^<!-- /table -->$", re.M | re.S)


def render_table(spec: str, results: Path) -> str:
    """The table ``spec`` (``KIND ARGS``, see the module) made from the results in the folder ``results``."""
    kind, *args = spec.split()
    if kind not in TABLES:
        raise ConfigError(f"unknown card table {kind!r}", fix=f"use one of {', '.join(TABLES)}")
    loaded: list[Any] = []
    for a in args:
        path = results / f"{a}.json"
        loaded.append(json.loads(path.read_text()) if path.is_file() else a)
    if not args or isinstance(loaded[0], str):
        raise ConfigError(
            f"card table {spec!r} names no result in {results}", fix="name a result JSON's stem"
        )
    return TABLES[kind](*loaded)


def render_tables(text: str, results: Path) -> str:
    """``text`` with every marked table remade from ``results``."""

    def remake(m: re.Match[str]) -> str:
        return f"<!-- table: {m['spec']} -->\n{render_table(m['spec'], results)}\n<!-- /table -->"

    return MARKER.sub(remake, text)


@dataclass(frozen=True)
class CardUpdate:
    path: Path
    tables: int
    """Marked tables in the file."""
    changed: bool


def update_cards(paths: list[Path], results: Path, *, check: bool = False) -> list[CardUpdate]:
    """Remake the marked tables of each file from ``results`` (with ``check``, write nothing)."""
    from .._io import atomic_write_text

    out = []
    for path in paths:
        if not path.is_file():
            raise ConfigError(f"no file {path}", fix="name a Markdown file with <!-- table: ... --> blocks")
        text = path.read_text()
        new = render_tables(text, results)
        if new != text and not check:
            atomic_write_text(path, new)
        out.append(CardUpdate(path, len(MARKER.findall(text)), new != text))
    return out
