"""``run_evaluation``: plan the units, run them in the worker processes, and summarise the results."""

from __future__ import annotations

import os
import time
from typing import Any

from .._versions import package_versions
from ..sim import PROTOCOL_VERSIONS, PROTOCOLS
from ._args import EvaluateArgs
from ._job import Job, Unit
from ._names import BASELINES
from ._plan import Plan, make_plan, make_units, parse_margins
from ._summary import summarise
from ._workers import iter_units


def _run_units(job: Job, units: list[Unit], args: EvaluateArgs) -> list[dict[str, Any]]:
    """Every unit's results (in completion order), with a progress bar of the hold tests run."""
    from tqdm import tqdm

    results: list[dict[str, Any]] = []
    bar = tqdm(total=len(units), desc="evaluate", unit="pair", disable=not args.progress, dynamic_ncols=True)
    tests = 0
    try:
        for res in iter_units(job, units, args.workers, ray=args.ray):
            results.append(res)
            tests += sum(len(r["success"]) for r in res["records"]) + sum(
                len(r["success"]) for r in res["sweep"]
            )
            bar.set_postfix(hand=res["hand"], hold_tests=tests)
            bar.update(1)
    finally:
        bar.close()
    return results


def _provenance(args: EvaluateArgs, plan: Plan) -> dict[str, Any]:
    """What the results were measured with: versions, machine, checkpoints, data."""
    return {
        "created": time.strftime("%Y-%m-%dT%H:%M:%S"),
        "versions": package_versions(),
        "machine": {"cpus": os.cpu_count(), "torch_threads": args.threads, "workers": args.workers},
        "checkpoints": plan.ckpt_info,
        "test_data": [str(d) for d in args.data],
        "test_split": args.split,
        "train_data": [str(d) for d in plan.train_dirs],
        "train_split": args.train_split,
        "proposal_objects": args.objects or "test data objects",
        "proposals_per_object": args.proposals_per_object,
        "protocol_versions": {p: PROTOCOL_VERSIONS[p] for p in PROTOCOLS},
        "decode_budget": args.decode_budget,
        "seed": args.seed,
    }


def run_evaluation(args: EvaluateArgs) -> dict[str, Any]:
    """Run the whole evaluation; returns the results (``machagrasp evaluate`` writes and prints them)."""
    import torch

    t_start = time.perf_counter()
    torch.set_num_threads(max(1, args.threads))
    protocols = PROTOCOLS if args.protocol in ("all", "both") else (args.protocol,)
    margins = parse_margins(args.margin_sweep)
    plan = make_plan(args)
    units, hand_info = make_units(plan, args)
    job = Job(
        tuple(plan.checkpoints),
        {k: str(v) for k, v in plan.hand_paths.items()},
        plan.baselines,
        tuple(b for b in BASELINES if b in args.baselines),
        protocols,
        args.proposals_per_object,
        args.seed,
        margins,
        args.threads,
        args.decode_budget,
    )
    out = summarise(_run_units(job, units, args), hand_info, plan.checkpoints, protocols, margins)
    out.update(_provenance(args, plan))
    out["notes"] = plan.notes + out.pop("notes")
    out["wall_seconds"] = round(time.perf_counter() - t_start, 2)
    return out
