"""The Markdown report of an evaluation's results (the dictionary :func:`run_evaluation` returns)."""

from __future__ import annotations

from typing import Any

from ..refine import RefineConfig
from ._names import METRICS, STORED, label, protocol_tag


def _pct(r: dict[str, Any] | None) -> str:
    if r is None or r["rate"] is None:
        return "–"
    lo, hi = r["ci95"]
    return f"{100 * r['rate']:.1f} % ({r['successes']}/{r['n']}) [{100 * lo:.0f}–{100 * hi:.0f}]"


def _duration(seconds: float) -> str:
    if seconds >= 1.0:
        return f"{seconds:.2f} s"
    if seconds >= 1e-3:
        return f"{seconds * 1e3:.1f} ms"
    return f"{seconds * 1e6:.0f} µs"


def _row(out: dict[str, Any], hand: str, metric: str, method: str, protocol: str) -> dict[str, Any] | None:
    """The result row of (hand, metric, method, protocol), if measured."""
    return out["per_hand"].get(hand, {}).get(metric, {}).get(method, {}).get(protocol)


def _table_head(first: str, columns: list[str]) -> list[str]:
    return [f"| {first} | " + " | ".join(columns) + " |", "|---" * (len(columns) + 1) + "|"]


def _header(out: dict[str, Any]) -> list[str]:
    m = out["machine"]
    lines = [
        "# MachaGrasp evaluation",
        "",
        f"- created {out['created']}, {out['wall_seconds']} s wall; {m['cpus']} CPUs, "
        f"{m['workers']} worker(s), {m['torch_threads']} torch thread(s)",
        f"- test data: {', '.join(out['test_data'])} (object split: {out['test_split']}); "
        f"proposal objects: {out['proposal_objects']}, {out['proposals_per_object']} proposals per object, "
        f"seed {out['seed']}",
        f"- training data of the baselines: {', '.join(out['train_data']) or 'none'} ({out['train_split']})",
        f"- hold-test protocols: {', '.join(protocol_tag(out, p) for p in out['protocols'])}",
    ]
    for c in out["checkpoints"]:
        lines.append(
            f"- **{c['name']}**: `{c['path']}` (loss {c['loss']}, preset {c['preset']}, trained on "
            f"{', '.join(c['hands'] or []) or '?'}; decode: "
            + ", ".join(f"{h} {mode}" for h, mode in c.get("decode", {}).items())
            + ")"
        )
    return [
        *lines,
        "",
        "Rates: share passing the hold test (successes/n) [95 % Wilson interval, %]. Every row records its "
        "protocol. `Stored GT` replays the stored articulations (1.0 by construction).",
        "",
        *_budgets(out),
    ]


def _budgets(out: dict[str, Any]) -> list[str]:
    """The closing budgets of every decode in the run (``max_close``: the share of each flex joint's range a
    finger may close past its start)."""
    if not out["checkpoints"]:
        return []
    first = out["checkpoints"][0]["name"]
    return [
        f"Closing budgets: each checkpoint's own rows decode with its calibrated depth band and the default "
        f"budget ({RefineConfig.max_close:g} of each flex joint's range past the prediction); `<name> budget` "
        f"rows and every `+ decode` baseline use {first}'s calibrated band per hand with a budget of "
        f"{out['decode_budget']:g}, enough for a constant start to reach the object.",
        "",
    ]


def _success_tables(out: dict[str, Any]) -> list[str]:
    """One table per (protocol, metric): success of each method per hand."""
    ph, hands, lines = out["per_hand"], list(out["hands"]), []
    for protocol in out["protocols"]:
        for metric in METRICS:
            present = [
                m
                for m in out["methods"]
                if any(metric in ph.get(h, {}) and m in ph[h][metric] for h in hands)
            ]
            if not present:
                continue
            lines += [f"## {metric.capitalize()} success ({protocol_tag(out, protocol)})", ""]
            lines += _table_head("hand", [label(m) for m in present])
            for h in hands:
                cells = [_pct(_row(out, h, metric, m, protocol)) for m in present]
                zs = " (zero-shot)" if out["hands"][h]["zero_shot"] else ""
                lines.append(f"| {h}{zs} | " + " | ".join(cells) + " |")
            lines.append("")
    return lines


def _time_tables(out: dict[str, Any], protocol: str) -> list[str]:
    """Time per successful grasp, per metric, method and hand."""
    ph, hands = out["per_hand"], list(out["hands"])
    lines = [
        f"## Time per successful grasp ({protocol_tag(out, protocol)})",
        "",
        "Proposal + prediction (+ the oracle's closing simulation) time per success; the hold test itself "
        "is not included (its time per test is in brackets). Scene compilation, shared by all methods, is "
        "under Hands.",
        "",
    ]
    for metric in METRICS:
        present = [m for m in out["methods"] if any(m in ph.get(h, {}).get(metric, {}) for h in hands)]
        if not present:
            continue
        lines += _table_head(metric, [label(m) for m in present])
        for h in hands:
            cells = []
            for m in present:
                r = _row(out, h, metric, m, protocol)
                if r is None:
                    cells.append("–")
                    continue
                sps = "∞" if r["seconds_per_success"] is None else _duration(r["seconds_per_success"])
                cells.append(f"{sps} [{_duration(r['hold_seconds_per_test'] or 0.0)}]")
            lines.append(f"| {h} | " + " | ".join(cells) + " |")
        lines.append("")
    return lines


def _joint_errors(out: dict[str, Any], protocol: str) -> list[str]:
    """Joint errors of each method against the stored grasps (reproduction)."""
    lines = [
        "## Joint errors against the stored grasps (reproduction)",
        "",
        "Mean absolute error (rad, m for prismatic joints); over-closing: share of grasps where a joint closes "
        "past the stored q by more than the hold test's squeeze (10 % of its range); closing error: mean "
        "signed error along the closing direction (> 0: more closed); fingertip error: mean distance (mm) "
        "between each fingertip at the predicted and at the stored q, in the wrist frame.",
        "",
        "| hand | method | MAE | over-closing | closing error | fingertip error |",
        "|---|---|---|---|---|---|",
    ]
    for h in out["hands"]:
        for m in out["methods"]:
            r = _row(out, h, "reproduction", m, protocol)
            if r is None or "mean_abs_error" not in r or m == STORED:
                continue
            lines.append(
                f"| {h} | {label(m)} | {r['mean_abs_error']:.4f} | {100 * r['over_closing_rate']:.1f} % | "
                f"{r['mean_closing_error']:+.4f} | {_mm(r.get('mean_tip_error_mm'))} |"
            )
    return [*lines, ""]


def _mm(x: float | None) -> str:
    """A fingertip error in mm, or a dash where it was not measured (older results)."""
    return "–" if x is None else f"{x:.1f} mm"


def _margin_sweep(out: dict[str, Any]) -> list[str]:
    """Reproduction success per decode margin (empty without a sweep)."""
    sw = out["margin_sweep"]
    if not sw["rows"]:
        return []
    lines = [f"## Decode-margin sweep ({sw['model']}, reproduction)", ""]
    lines.append("| hand | protocol | " + " | ".join(f"margin {m:g}" for m in sw["margins"]) + " |")
    lines.append("|---" * (len(sw["margins"]) + 2) + "|")
    for h, p in dict.fromkeys((r["hand"], r["protocol"]) for r in sw["rows"]):
        by_m = {r["margin"]: r for r in sw["rows"] if r["hand"] == h and r["protocol"] == p}
        lines.append(f"| {h} | {p} | " + " | ".join(_pct(by_m.get(m)) for m in sw["margins"]) + " |")
    return [*lines, ""]


def _hands(out: dict[str, Any]) -> list[str]:
    """Per hand: DoF, zero-shot, test grasps and objects, proposals, scene compilation."""
    lines = [
        "## Hands",
        "",
        "| hand | DoF | zero-shot | test grasps | test objects | proposals (rejected) | setup s |",
        "|---|---|---|---|---|---|---|",
    ]
    for h, info in out["hands"].items():
        rej = info.get("proposal_rejection_rate")
        props = f"{info.get('proposals', 0)} ({'–' if rej is None else f'{100 * rej:.0f} %'})"
        lines.append(
            f"| {h} | {info['dof']} | {'yes' if info['zero_shot'] else 'no'} | {info['test_grasps']} | "
            f"{info['test_objects']} | {props} | {info['setup_seconds']} |"
        )
    return [*lines, ""]


def render_report(out: dict[str, Any]) -> str:
    """The Markdown report of an evaluation's results."""
    protocol = out["protocols"][0]
    lines = [
        *_header(out),
        *_success_tables(out),
        *_time_tables(out, protocol),
        *_joint_errors(out, protocol),
        *_margin_sweep(out),
        *_hands(out),
    ]
    if out["notes"]:
        lines += ["## Notes", "", *[f"- {n}" for n in out["notes"]], ""]
    lines.append(
        "Timings were measured on a shared machine; compare methods within one run, not across runs."
    )
    return "\n".join(lines) + "\n"
