"""Aggregation: per-unit records -> per (protocol, hand, metric, method) rates, timings and joint errors."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..sim import PROTOCOL_VERSIONS
from ..stats import rate_entry
from ._names import METRICS, method_order

GroupKey = tuple[str, str, str, str]
"""(protocol, hand, metric, method)."""


@dataclass
class _Collected:
    """The units' records grouped, and their per-hand totals."""

    notes: list[str] = field(default_factory=list)
    groups: dict[GroupKey, list[dict[str, Any]]] = field(default_factory=dict)
    proposal_seconds: dict[str, float] = field(default_factory=dict)
    setup_seconds: dict[str, float] = field(default_factory=dict)
    proposals: dict[str, list[int]] = field(default_factory=dict)
    """hand -> [accepted proposals, candidates]."""
    sweep: dict[tuple[str, str, float], list[dict[str, Any]]] = field(default_factory=dict)
    """(protocol, hand, margin) -> sweep records."""


def _collect(units: list[dict[str, Any]]) -> _Collected:
    c = _Collected()
    for u in units:
        h = u["hand"]
        if u["error"]:
            c.notes.append(f"{h} on {u['object']}: skipped ({u['error']})")
            continue
        for name, err in u.get("model_errors", {}).items():
            msg = f"{h}: {name} cannot predict ({err})"
            if msg not in c.notes:
                c.notes.append(msg)
        c.setup_seconds[h] = c.setup_seconds.get(h, 0.0) + u["setup_seconds"]
        if "proposal_seconds" in u:
            c.proposal_seconds[h] = c.proposal_seconds.get(h, 0.0) + u["proposal_seconds"]
            p = c.proposals.setdefault(h, [0, 0])
            p[0] += u["n_proposals"]
            p[1] += u["proposal_attempts"]
        for r in u["records"]:
            c.groups.setdefault((r["protocol"], h, r["metric"], r["method"]), []).append(r)
        for s in u["sweep"]:
            c.sweep.setdefault((s["protocol"], h, s["margin"]), []).append(s)
    return c


def _row(key: GroupKey, recs: list[dict[str, Any]], proposal_seconds: float) -> dict[str, Any]:
    """One result row: rate, interval, timings, failure reasons and (reproduction) joint errors."""
    protocol, h, metric, method = key
    ok = np.concatenate([r["success"] for r in recs])
    method_s = sum(r["method_seconds"] for r in recs)
    prop_s = proposal_seconds if metric == "proposal" else 0.0
    hold_s = sum(r["hold_seconds"] for r in recs)
    row: dict[str, Any] = {
        "protocol": protocol,
        "protocol_version": PROTOCOL_VERSIONS[protocol],
        "hand": h,
        "metric": metric,
        "method": method,
        **rate_entry(ok),
        "method_seconds": round(method_s, 6),
        "proposal_seconds": round(prop_s, 6),
        "seconds_per_success": round((method_s + prop_s) / ok.sum(), 7) if ok.sum() else None,
        "hold_seconds": round(hold_s, 3),
        "hold_seconds_per_test": round(hold_s / len(ok), 5) if len(ok) else None,
        "reasons": dict(Counter(x for r in recs for x in r["reasons"])),
    }
    errs = [r["abs_error"] for r in recs if r["abs_error"] is not None]
    if errs:
        e = np.concatenate(errs)
        c = np.concatenate([r["closing_error"] for r in recs if r["closing_error"] is not None])
        over = np.concatenate([r["over_closed"] for r in recs if r["over_closed"] is not None])
        row["mean_abs_error"] = round(float(e.mean()), 5)
        row["mean_abs_error_per_joint"] = [round(float(x), 5) for x in e.mean(axis=0)]
        row["mean_closing_error"] = round(float(c.mean()), 5)
        row["over_closing_rate"] = round(float(over.mean()), 4)
        tips = [r["tip_error"] for r in recs if r.get("tip_error") is not None]
        if tips:
            row["mean_tip_error_mm"] = round(1000 * float(np.concatenate(tips).mean()), 3)
    return row


def _add_hand_totals(hand_info: dict[str, dict[str, Any]], c: _Collected) -> None:
    """Scene-compilation seconds and proposal counts into each hand's entry."""
    for h, info in hand_info.items():
        info["setup_seconds"] = round(c.setup_seconds.get(h, 0.0), 3)
        if h in c.proposals:
            n, att = c.proposals[h]
            info["proposals"] = n
            info["proposal_attempts"] = att
            info["proposal_rejection_rate"] = round(1 - n / att, 4) if att else None


def summarise(
    units: list[dict[str, Any]],
    hand_info: dict[str, dict[str, Any]],
    checkpoints: list[tuple[str, str]],
    protocols: tuple[str, ...],
    margins: tuple[float, ...],
) -> dict[str, Any]:
    """Per-unit records -> per (protocol, hand, metric, method) rates, intervals, timings and joint errors."""
    c = _collect(units)
    hand_order = {h: i for i, h in enumerate(hand_info)}
    all_methods = method_order([n for n, _ in checkpoints])
    order_of = {m: i for i, m in enumerate(all_methods)}

    def order(key: GroupKey) -> tuple[int, int, int, int]:
        p, h, metric, method = key
        return protocols.index(p), hand_order.get(h, 99), METRICS.index(metric), order_of.get(method, 999)

    rows = [
        _row(k, recs, c.proposal_seconds.get(k[1], 0.0))
        for k, recs in sorted(c.groups.items(), key=lambda kv: order(kv[0]))
    ]
    per_hand: dict[str, Any] = {}
    for r in rows:
        per_hand.setdefault(r["hand"], {}).setdefault(r["metric"], {}).setdefault(r["method"], {})[
            r["protocol"]
        ] = r
    _add_hand_totals(hand_info, c)
    sweep_rows = [
        {
            "protocol": protocol,
            "hand": h,
            "margin": margin,
            **rate_entry(np.concatenate([r["success"] for r in recs])),
        }
        for (protocol, h, margin), recs in sorted(
            c.sweep.items(),
            key=lambda kv: (hand_order.get(kv[0][1], 99), protocols.index(kv[0][0]), kv[0][2]),
        )
    ]
    return {
        "protocols": list(protocols),
        "methods": [m for m in all_methods if any(r["method"] == m for r in rows)],
        "hands": hand_info,
        "results": rows,
        "per_hand": per_hand,
        "margin_sweep": {
            "model": checkpoints[0][0] if margins else None,
            "margins": list(margins),
            "rows": sweep_rows,
        },
        "notes": c.notes,
    }
