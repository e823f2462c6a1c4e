"""The ``machagrasp`` command line: ``machagrasp <command> [<subcommand>] [options]``.

Each command is a frozen dataclass of options parsed by tyro and a function that runs it; imports are lazy
so that ``machagrasp --help`` is instant. Bad input ends with a one-line error (exit code 2), never a
traceback.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable

from .errors import MachaGraspError

# command words -> (module, function, one-line help). The function takes the remaining argv.
COMMANDS: dict[tuple[str, ...], tuple[str, str, str]] = {
    ("hand", "inspect"): (
        "machagrasp.hand._cli",
        "inspect_main",
        "show a hand's joints, tokens, KAL weights",
    ),
    ("hand", "list"): ("machagrasp.hand._cli", "list_main", "list the bundled hands"),
    ("hand", "generate"): ("machagrasp.hand._cli", "generate_main", "write procedural hands as URDF files"),
    ("synth",): ("machagrasp.data._synth_cli", "synth_main", "synthesise grasps with the closing oracle"),
    ("synth-scored",): (
        "machagrasp._selection_cli",
        "synth_scored_main",
        "scored decodes: candidates hold-tested, for the success score",
    ),
    ("train-score",): (
        "machagrasp._selection_cli",
        "train_score_main",
        "train the success score on scored decodes",
    ),
    ("evaluate-selection",): (
        "machagrasp._selection_cli",
        "evaluate_selection_main",
        "top-1 / top-5 selection on unseen objects",
    ),
    ("holdtest",): ("machagrasp.data._replay_cli", "holdtest_main", "replay stored grasps in the hold test"),
    ("stats",): ("machagrasp.data._synth_cli", "stats_main", "counts and yields of a data set"),
    ("pretrain-objects",): (
        "machagrasp.training.cli",
        "pretrain_main",
        "pretrain the PointNet++ autoencoder",
    ),
    ("train",): ("machagrasp.training.cli", "train_main", "train MachaGrasp (KAL or MSE)"),
    ("finetune",): ("machagrasp.training.cli", "finetune_main", "few-shot adaptation to a new hand"),
    ("calibrate",): (
        "machagrasp.calibrate",
        "calibrate_main",
        "choose per-hand decode modes on val data",
    ),
    ("adapt",): (
        "machagrasp.adapt",
        "adapt_main",
        "synthesise, fine-tune, calibrate and evaluate a checkpoint for a new hand",
    ),
    ("predict",): ("machagrasp._predict_cli", "predict_main", "predict an articulation"),
    ("evaluate",): ("machagrasp.evaluation._cli", "evaluate_main", "success rates and timings"),
    ("card",): ("machagrasp.evaluation._cli", "card_main", "remake the model card's tables from the results"),
    ("bench", "hold"): ("machagrasp.bench", "bench_hold_main", "hold tests per second"),
    ("bench", "synth"): ("machagrasp.bench", "bench_synth_main", "stable grasps per CPU-hour"),
    ("bench", "proposals"): ("machagrasp.bench", "bench_proposals_main", "wrist proposals per second"),
    ("bench", "predict"): ("machagrasp.bench", "bench_predict_main", "prediction latency and throughput"),
    ("bench", "hands"): (
        "machagrasp.bench_hands",
        "bench_hands_main",
        "procedural hands: analysis and synthesis yield",
    ),
}


def _usage() -> str:
    lines = ["usage: machagrasp <command> [options]   (machagrasp <command> --help for its options)", ""]
    for words, (_, _, text) in COMMANDS.items():
        lines.append(f"  {' '.join(words):<22} {text}")
    return "\n".join(lines)


def _resolve(argv: list[str]) -> tuple[Callable[[list[str]], int | None], list[str]] | None:
    for n in (2, 1):
        key = tuple(argv[:n])
        if key in COMMANDS:
            module, func, _ = COMMANDS[key]
            return getattr(importlib.import_module(module), func), argv[n:]
    return None


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help"):
        print(_usage())
        return 0
    found = _resolve(argv)
    if found is None:
        print(f"error: unknown command {' '.join(argv[:2])!r}\n\n{_usage()}", file=sys.stderr)
        return 2
    func, rest = found
    try:
        return int(func(rest) or 0)
    except MachaGraspError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and the like
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())
