"""``machagrasp evaluate``: run the evaluation, then print the report (or, with ``--json``, the results) and
write the files asked for (``--out`` results JSON, ``--report`` Markdown, ``--plot`` PNG)."""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass
from pathlib import Path

import tyro

from .._io import atomic_write_json, atomic_write_text, jsonable
from ..errors import ConfigError
from ..paths import PROJECT_ROOT
from ._args import EvaluateArgs
from ._plot import render_plot
from ._report import render_report
from ._run import run_evaluation


def evaluate_main(argv: list[str]) -> int:
    """The ``machagrasp evaluate`` command."""
    args = tyro.cli(EvaluateArgs, args=argv, prog="machagrasp evaluate")
    if args.workers < 1 or args.threads < 1:
        raise ConfigError("--workers and --threads must be at least 1")
    out = run_evaluation(args)
    out["command"] = "machagrasp evaluate " + " ".join(argv)
    report = render_report(out)
    written = []
    if args.out is not None:
        atomic_write_json(args.out, out, indent=1)
        written.append(args.out)
    if args.report is not None:
        atomic_write_text(args.report, report)
        written.append(args.report)
    if args.plot is not None:
        render_plot(out, args.plot)
        written.append(args.plot)
    if args.json:
        print(json.dumps(jsonable(out)))
    else:
        print(report)
    if written:  # with --json, stdout holds the JSON alone
        print("wrote " + ", ".join(map(str, written)), file=sys.stderr if args.json else sys.stdout)
    return 0


@dataclass(frozen=True)
class CardArgs:
    """``machagrasp card``: remake the model card's and the README's tables from the shipped results."""

    files: tuple[Path, ...] = (
        PROJECT_ROOT / "static_assets" / "checkpoints" / "MODEL_CARD.md",
        PROJECT_ROOT / "README.md",
    )
    """Markdown files whose ``<!-- table: ... -->`` blocks are remade."""
    results: Path = PROJECT_ROOT / "static_assets" / "checkpoints" / "eval"
    """The folder of ``machagrasp evaluate`` results the tables name."""
    check: bool = False
    """Change nothing; exit 1 if a table differs from its results."""


def card_main(argv: list[str]) -> int:
    """The ``machagrasp card`` command."""
    from ._card import update_cards

    args = tyro.cli(CardArgs, args=argv, prog="machagrasp card")
    stale = 0
    for u in update_cards(list(args.files), args.results, check=args.check):
        state = ("differs" if args.check else "rewritten") if u.changed else "up to date"
        print(f"{u.path}: {u.tables} tables, {state}")
        stale += u.changed
    return 1 if args.check and stale else 0
