"""``machagrasp hand inspect HAND [--json]``, ``machagrasp hand list`` and ``machagrasp hand generate OUT N``."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import numpy as np
import tyro

from .._io import jsonable
from ..errors import ConfigError
from ._bundled import bundled_hands
from ._model import HandModel, load_hand


@dataclass(frozen=True)
class InspectArgs:
    hand: tyro.conf.Positional[str]
    """A URDF path or a bundled hand name (see ``machagrasp hand list``)."""
    json: Annotated[bool, tyro.conf.arg(name="json")] = False
    """Print one JSON object instead of the table."""


def hand_summary(hand: HandModel, load_seconds: float | None = None) -> dict:
    """The JSON object of ``hand inspect --json``."""
    toks = hand.tokens()
    kal = hand.kal_weights()
    out = {
        "name": hand.name,
        "source": hand.source,
        "urdf_hash": hand.urdf_hash,
        "dof": hand.dof,
        "joint_names": list(hand.dof_names),
        "lower": hand.lower.tolist(),
        "upper": hand.upper.tolist(),
        "mimic": {
            j.name: {"leader": j.mimic.joint, "multiplier": j.mimic.multiplier, "offset": j.mimic.offset}
            for j in hand.joints
            if j.mimic is not None
        },
        "wrist_link": hand.wrist_link,
        "palm_link": hand.palm_link,
        "palm_links": list(hand.palm_links),
        "fingertips": list(hand.fingertips),
        "token_joints": list(toks.joint_names),
        "tokens_shape": list(toks.tokens.shape),
        "movable_mask": toks.movable_mask.astype(int).tolist(),
        "kal_weights": [round(float(w), 6) for w in kal],
        "closing_direction": hand.closing_direction.astype(int).tolist(),
        "closing_auto": hand.closing_auto.astype(int).tolist(),
        "roles": list(hand.roles),
        "sign_stability": [round(float(s), 3) for s in hand.sign_stability],
        "closing_check": [round(float(c), 3) for c in hand.closing_check],
        "approach_axis": hand.approach_axis.round(6).tolist(),
        "standoff_scale": round(hand.standoff_scale, 6),
        "config": hand.config.source,
        "warnings": jsonable(list(hand.warnings)),
    }
    if load_seconds is not None:
        out["load_seconds"] = round(load_seconds, 4)
    return out


def _table(hand: HandModel, s: dict) -> str:
    lines = [
        f"{hand.name}  ({hand.source})",
        f"  DoF {hand.dof}   tokens {tuple(s['tokens_shape'])}   wrist {hand.wrist_link}   palm {hand.palm_link}",
        f"  fingertips: {', '.join(hand.fingertips)}",
        f"  approach axis {np.round(hand.approach_axis, 3).tolist()}   standoff scale D = "
        f"{hand.standoff_scale * 100:.1f} cm   loaded in {s.get('load_seconds', 0):.2f} s",
        "",
    ]
    head = (
        f"  {'#':>2}  {'joint':<28} {'type':<10} {'lower':>7} {'upper':>7}  {'role':<6} {'close':>5} "
        f"{'check':>6} {'KAL w':>6}"
    )
    lines += [head, "  " + "-" * (len(head) - 2)]
    types = {j.name: j.type for j in hand.joints}
    for i, n in enumerate(hand.dof_names):
        c = int(hand.closing_direction[i])
        mark = "*" if c != int(hand.closing_auto[i]) else " "
        close = {1: "+", -1: "-", 0: "."}[c] + mark
        lines.append(
            f"  {i:>2}  {n:<28} {types[n]:<10} {hand.lower[i]:>7.3f} {hand.upper[i]:>7.3f}  "
            f"{hand.roles[i]:<6} {close:>5} {hand.closing_check[i]:>+6.2f} {s['kal_weights'][i]:>6.2f}"
        )
    if s["mimic"]:
        lines.append("")
        lines += [
            f"  mimic: {k} = {v['multiplier']:g} * {v['leader']} + {v['offset']:g}"
            for k, v in s["mimic"].items()
        ]
    lines.append("")
    lines.append(
        "  close: + towards the upper limit, - towards the lower, . held (spread/wrist); "
        "* = set by the hand config (automatic rule differs); check: the independent closing check "
        "(+ / - the upper / lower end closes)"
    )
    lines += _warning_lines(hand)
    return "\n".join(lines)


def _warning_lines(hand: HandModel) -> list[str]:
    """The table's closing section: where the analysis is unsure, and the config key that settles it."""
    if not hand.warnings:
        return ["", "  analysis: sure of every closing direction and the approach axis"]
    cfg = (
        f"{Path(hand.source).stem}.hand.toml next to the URDF"
        if hand.source != "<string>"
        else "a .hand.toml"
    )
    out = ["", f"  analysis unsure ({len(hand.warnings)}); settle each in {cfg}:"]
    for w in hand.warnings:
        out.append(f"    {w.subject}: {w.message}")
        out.append(f"      -> {w.fix}")
    return out


def inspect_main(argv: list[str]) -> int:
    args = tyro.cli(InspectArgs, args=argv, prog="machagrasp hand inspect")
    t0 = time.perf_counter()
    hand = load_hand(args.hand)
    dt = time.perf_counter() - t0
    s = hand_summary(hand, dt)
    print(json.dumps(s) if args.json else _table(hand, s))
    return 0


@dataclass(frozen=True)
class ListArgs:
    json: Annotated[bool, tyro.conf.arg(name="json")] = False


def list_main(argv: list[str]) -> int:
    args = tyro.cli(ListArgs, args=argv, prog="machagrasp hand list")
    hands = bundled_hands()
    if args.json:
        print(json.dumps({k: str(v) for k, v in hands.items()}))
        return 0
    for name, path in hands.items():
        hand = load_hand(path)
        print(f"{name:<12} {hand.dof:>3} DoF  {len(hand.fingertips)} fingers  {path}")
    return 0


@dataclass(frozen=True)
class GenerateArgs:
    """``machagrasp hand generate OUT N``: write N procedural hands (``machagrasp.hand.procedural``) as URDF
    files, each checked to load, and print their paths."""

    out: tyro.conf.Positional[Path]
    """Folder for the URDF files (created)."""
    n: tyro.conf.Positional[int]
    """How many hands."""
    seed: int = 7
    """Hand ``i`` is ``generate_hand(seed * 1_000_000 + i)``, so a seed names one sequence of hands."""
    jaws: bool = False
    """Keep parallel-jaw grippers (skipped by default)."""
    reverse_share: float = 0.0
    """The chance that each movable joint is written with the opposite sign convention (the same motion, its
    value negated: ``generate_hand(..., reverse_share=...)``), so that a data set does not fix one."""


def generate_main(argv: list[str]) -> int:
    from ._model import load_hand_from_string
    from .procedural import generate_hand

    args = tyro.cli(GenerateArgs, args=argv, prog="machagrasp hand generate")
    if args.n < 1:
        raise ConfigError(f"asked for {args.n} hands", fix="give N >= 1")
    if not 0.0 <= args.reverse_share <= 1.0:
        raise ConfigError(f"--reverse-share {args.reverse_share} is not a share", fix="give 0 to 1")
    args.out.mkdir(parents=True, exist_ok=True)
    written = 0
    i = 0
    while written < args.n:
        ph = generate_hand(args.seed * 1_000_000 + i, reverse_share=args.reverse_share)
        i += 1
        if ph.layout == "jaw" and not args.jaws:
            continue
        load_hand_from_string(ph.urdf, source=f"{ph.name}.urdf")  # loads, or raises a typed error
        path = args.out / f"{ph.name}.urdf"
        path.write_text(ph.urdf)
        print(path)
        written += 1
    return 0
