"""``machagrasp adapt``: the checks before any work, the five stages in order (each skipped when its output
is in the run folder), and what the command prints."""

from __future__ import annotations

import hashlib
import json
import shutil
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import tyro

from .._io import atomic_write_json
from ..errors import ConfigError
from ._args import STAGES, AdaptArgs, base_checkpoint, stage_options
from ._folder import AdaptFolder, cpu_seconds, timed
from ._progress import report_done, report_progress


@dataclass(frozen=True)
class Plan:
    """What the checks before any work found: the hand, the base model and the objects."""

    hand_spec: str
    """The hand as the data set stores it: a bundled name, or the URDF's absolute path."""
    hand_name: str
    hand_hash: str
    hand_dof: int
    base: Path
    base_name: str
    base_sha: str
    base_knows_hand: bool
    """The base checkpoint was trained on this URDF (so "before" is not zero-shot)."""
    n_points: int
    objects: tuple[str, ...]
    choice_objects: tuple[str, ...]
    eval_objects: tuple[str, ...]


POSITIVE = (
    "grasps_per_object",
    "proposals_per_object",
    "objects_per_shard",
    "epochs",
    "batch_size",
    "preshapes",
    "calibration_grasps",
    "eval_proposals",
    "workers",
    "threads",
)
"""Options that must be at least 1."""


def _check_sizes(args: AdaptArgs) -> None:
    """Counts that must be positive, and the calibration's modes (checked as ``calibrate`` checks them)."""
    from ..calibrate import CalibrateArgs, candidate_modes

    for name in POSITIVE:
        if getattr(args, name) < 1:
            raise ConfigError(f"--{name.replace('_', '-')} must be at least 1, got {getattr(args, name)}")
    candidate_modes(
        CalibrateArgs(checkpoint=Path(), data=(), margins=args.margins, refine_bands=args.refine_bands)
    )


def _check_objects(args: AdaptArgs) -> tuple[list[str], list[str], list[str]]:
    """(few-shot, choice, report) object ids: the few-shot ones must give training and validation objects,
    and the three sets must not share an object."""
    from ..data import object_ids_for, object_split

    ids = object_ids_for(args.objects, args.families)
    held_out_families = args.eval_families or args.families
    choice = object_ids_for(args.choice_objects, held_out_families)
    report = object_ids_for(args.eval_objects, held_out_families)
    splits = {object_split(o) for o in ids}
    if not {"train", "val"} <= splits:
        missing = "validation" if "train" in splits else "training"
        raise ConfigError(
            f"the {len(ids)} objects of --objects {args.objects} give no {missing} object (objects are split "
            "8:1:1 by id)",
            fix="use more objects, e.g. --objects procedural:100,1",
        )
    sets = {"--objects": ids, "--choice-objects": choice, "--eval-objects": report}
    names = list(sets)
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            shared = sorted(set(sets[a]) & set(sets[b]))
            if shared:
                raise ConfigError(
                    f"{len(shared)} objects of {b} are also objects of {a} (e.g. {shared[0]}): the few-shot, "
                    "choice and report objects must be disjoint",
                    fix=f"give {b} another seed or folder",
                )
    return ids, choice, report


def make_plan(args: AdaptArgs) -> Plan:
    """Every check that needs no simulation: sizes, the hand, the base checkpoint (and that it takes the
    hand's DoF), the objects."""
    from ..checkpoint import read_meta
    from ..hand import load_hand
    from ..predict import MachaGrasp

    _check_sizes(args)
    hand = load_hand(args.hand)
    # a URDF file is stored by its absolute path, so that the later stages find it from any directory
    spec = str(Path(args.hand).resolve()) if Path(args.hand).is_file() else args.hand
    base = base_checkpoint(args)
    meta = read_meta(base)
    MachaGrasp.from_checkpoint(base).encode_hand(hand)  # a ConfigError if the hand has too many DoF
    ids, choice, report = _check_objects(args)
    return Plan(
        hand_spec=spec,
        hand_name=hand.name,
        hand_hash=hand.urdf_hash,
        hand_dof=hand.dof,
        base=base,
        base_name=str(meta.get("name", base.stem)),
        base_sha=hashlib.sha256(base.read_bytes()).hexdigest(),
        base_knows_hand=hand.urdf_hash in meta.get("hand_hashes", []),
        n_points=int(meta.get("n_points", 1024)),
        objects=tuple(ids),
        choice_objects=tuple(choice),
        eval_objects=tuple(report),
    )


# ---------------------------------------------------------------------------------------------------
# The stages
# ---------------------------------------------------------------------------------------------------
def _say(args: AdaptArgs, text: str) -> None:
    if not args.json:
        print(text, flush=True)


def _done(ran: bool) -> str:
    return "" if ran else " (done before)"


def _skipped(args: AdaptArgs, stage: str) -> None:
    """A stage found done: its share of ``--progress-file`` is complete."""
    report_progress(args.progress_file, stage, 1, 1, "step")


def _drop_later(folder: AdaptFolder, stage: str) -> None:
    """A stage that ran makes every later stage's output stale: remove it (and its record)."""
    later = STAGES[STAGES.index(stage) + 1 :]
    for s in later:
        folder.record["stages"].pop(s, None)
    if "finetune" in later and folder.run.exists():
        shutil.rmtree(folder.run)
    outputs = {
        "calibration": [folder.calibration, folder.finetuned],
        "choice": [folder.choice, folder.checkpoint],
        "evaluation": [folder.evaluation],
    }
    for path in (p for s in later for p in outputs.get(s, [])):
        path.unlink(missing_ok=True)
    folder.save()


def _synthesis(args: AdaptArgs, folder: AdaptFolder, plan: Plan, fresh: bool) -> bool:
    """Stage 1; whether it ran."""
    from ._stages import check_yield, run_synthesis, synth_config, synthesis_counts, synthesis_pending

    cfg = synth_config(args, plan.hand_spec, plan.n_points)
    oracle = (
        "single-pre-shape oracle" if args.preshapes == 1 else f"best-of-{args.preshapes}-pre-shapes oracle"
    )
    _say(
        args,
        f"[1/5] synthesis: {len(plan.objects)} objects x up to {args.grasps_per_object} stable grasps "
        f"({args.proposals_per_object} wrist proposals each, {oracle}) -> {folder.data}",
    )
    ran = fresh or bool(synthesis_pending(folder, cfg)) or "synthesis" not in folder.record["stages"]
    if ran:
        with timed() as t:
            run_synthesis(args, folder, cfg, "synthesis")
        folder.finish("synthesis", {**t, **synthesis_counts(folder), "generator": oracle})
        _drop_later(folder, "synthesis")
    else:
        _skipped(args, "synthesis")
    counts = folder.record["stages"]["synthesis"]
    _say(
        args,
        f"      {counts['stable']} stable grasps of {counts['attempts']} attempts" + _done(ran),
    )
    check_yield(counts, args, plan.hand_name, plan.hand_spec, plan.objects[0])
    return ran


def _finetune(args: AdaptArgs, folder: AdaptFolder, plan: Plan, fresh: bool) -> bool:
    """Stage 2; whether it ran."""
    from ._stages import finetune_args, finetune_done, run_finetune

    _say(args, f"[2/5] fine-tuning {plan.base} on them: {args.epochs} epochs -> {folder.run}")
    ran = fresh or not finetune_done(folder, args.epochs) or "finetune" not in folder.record["stages"]
    if ran:
        with timed() as t:
            summary = run_finetune(
                finetune_args(args, folder, plan.base, plan.hand_name),
                "fine-tuning",
                args.progress,
                on_epoch=lambda n: report_progress(args.progress_file, "finetune", n, args.epochs, "epoch"),
            )
        keep = ("epochs", "best_val_loss", "train_grasps", "val_grasps")
        folder.finish("finetune", {**t, **{k: summary[k] for k in keep}, "val_mae": summary["val"]["mae"]})
        _drop_later(folder, "finetune")
    else:
        _skipped(args, "finetune")
    s = folder.record["stages"]["finetune"]
    _say(
        args,
        f"      {s['train_grasps']} training / {s['val_grasps']} validation grasps, "
        f"val joint MAE {s['val_mae']:.3f} rad" + _done(ran),
    )
    return ran


def _calibration(args: AdaptArgs, folder: AdaptFolder, plan: Plan, fresh: bool) -> bool:
    """Stage 3; whether it ran."""
    from ._stages import calibrate_args, run_calibration

    n_modes = len(args.margins) + len(args.refine_bands) // 2
    _say(
        args,
        f"[3/5] calibration: up to {args.calibration_grasps} validation grasps x {n_modes} decode modes "
        f"-> {folder.finetuned}",
    )
    ran = fresh or not folder.finetuned.is_file() or "calibration" not in folder.record["stages"]
    if ran:
        report_progress(args.progress_file, "calibration", 0, 1, "sweep")
        with timed() as t:
            res = run_calibration(calibrate_args(args, folder, plan.hand_name), folder, args.progress)
        rates = res["per_hand"][plan.hand_name]
        n = min(args.calibration_grasps, folder.record["stages"]["finetune"]["val_grasps"])
        folder.finish("calibration", {**t, "best": res["best_label"], "rates": rates, "grasps": n})
        _drop_later(folder, "calibration")
    _skipped(args, "calibration")
    s = folder.record["stages"]["calibration"]
    _say(
        args,
        f"      decode mode {s['best']} ({s['rates'][s['best']]:.0%} of {s['grasps']} validation grasps "
        "hold)" + _done(ran),
    )
    return ran


def _held_out(
    args: AdaptArgs,
    plan: Plan,
    stage: str,
    objects: tuple[str, ...],
    checkpoints: dict[str, Path],
    oracle: bool,
) -> list[dict[str, Any]]:
    """Every checkpoint (and the oracle) hold-tested on ``objects`` at the evaluation proposals."""
    from ._heldout import ObjectTask, run_heldout

    named = tuple((name, str(path)) for name, path in checkpoints.items())
    tasks = [ObjectTask(plan.hand_spec, o, named, args.eval_proposals, args.seed, oracle) for o in objects]
    return run_heldout(
        tasks,
        args.workers,
        stage,
        args.progress,
        ray=args.ray,
        on_object=lambda n: report_progress(args.progress_file, stage, n, len(tasks), "object"),
    )


def _choice(args: AdaptArgs, folder: AdaptFolder, plan: Plan, fresh: bool) -> bool:
    """Stage 4; whether it ran: the fine-tuned and the base checkpoint on the choice objects, and the run's
    result, the one kept, written with the decision in its metadata."""
    from ..checkpoint import load_checkpoint, save_checkpoint
    from ._choice import BASE, FINETUNED, choose
    from ._heldout import successes

    _say(
        args,
        f"[4/5] choice: {len(plan.choice_objects)} objects ({args.choice_objects}) x {args.eval_proposals} "
        f"wrist proposals, fine-tuned vs base -> {folder.checkpoint}",
    )
    ran = fresh or not folder.checkpoint.is_file() or "choice" not in folder.record["stages"]
    if ran:
        with timed() as t:
            per_object = _held_out(
                args,
                plan,
                "choice",
                plan.choice_objects,
                {BASE: plan.base, FINETUNED: folder.finetuned},
                False,
            )
            choice = choose(successes(per_object, BASE), successes(per_object, FINETUNED), len(per_object))
            record = choice.record()
            atomic_write_json(folder.choice, {"choice": record, "per_object": per_object})
            net, meta = load_checkpoint(folder.finetuned if choice.kept == FINETUNED else plan.base)
            meta = {
                **meta,
                "adapt_choice": {**record, "base_sha256": plan.base_sha, "hand_hash": plan.hand_hash},
            }
            save_checkpoint(folder.checkpoint, net, meta)
        folder.finish("choice", {**t, **record})
        _drop_later(folder, "choice")
    else:
        _skipped(args, "choice")
    _say(args, f"      {folder.record['stages']['choice']['reason']}" + _done(ran))
    return ran


def _evaluation(args: AdaptArgs, folder: AdaptFolder, plan: Plan, fresh: bool) -> bool:
    """Stage 5; whether it ran: the base, the fine-tuned checkpoint and the oracle on the report objects;
    "after" is the kept checkpoint's verdicts."""
    from ._choice import BASE, FINETUNED
    from ._heldout import summarise

    _say(
        args,
        f"[5/5] held-out evaluation: {len(plan.eval_objects)} objects ({args.eval_objects}) x "
        f"{args.eval_proposals} wrist proposals, before vs after",
    )
    ran = fresh or not folder.evaluation.is_file() or "evaluation" not in folder.record["stages"]
    if ran:
        kept = folder.record["stages"]["choice"]["kept"]
        with timed() as t:
            per_object = _held_out(
                args,
                plan,
                "evaluation",
                plan.eval_objects,
                {"before": plan.base, FINETUNED: folder.finetuned},
                args.oracle,
            )
        for r in per_object:
            if "before" in r:
                r["after"] = r["before"] if kept == BASE else r[FINETUNED]
        summary = summarise(per_object, pair=("after", "before"))
        summary["kept"] = kept
        atomic_write_json(folder.evaluation, {"summary": summary, "per_object": per_object})
        folder.finish("evaluation", {**t, "objects": summary["objects"], "poses": summary["poses"]})
    s = folder.record["stages"]["evaluation"]
    _say(args, f"      {s['poses']} wrist poses on {s['objects']} objects" + _done(ran))
    return ran


# ---------------------------------------------------------------------------------------------------
# The command
# ---------------------------------------------------------------------------------------------------
def adapt(args: AdaptArgs) -> dict[str, Any]:
    """Run (or resume) every stage; the run's summary (also in ``adapt.json`` and ``evaluation.json``)."""
    t_wall, t_cpu = time.perf_counter(), cpu_seconds()
    plan = make_plan(args)
    folder = AdaptFolder(args.out)
    folder.open(stage_options(args, plan.hand_hash, plan.base_sha))
    ran: list[str] = []
    fresh = False
    for stage, step in zip(STAGES, (_synthesis, _finetune, _calibration, _choice, _evaluation)):
        fresh = step(args, folder, plan, fresh)  # a stage that ran makes every later one run too
        if fresh:
            ran.append(stage)
    from ..sim import PROTOCOL_VERSIONS

    evaluation = json.loads(folder.evaluation.read_text())["summary"]
    report_done(args.progress_file, folder.checkpoint)
    return {
        "protocol": "strict",
        "protocol_version": PROTOCOL_VERSIONS["strict"],
        "checkpoint": str(folder.checkpoint),
        "hand": plan.hand_name,
        "hand_dof": plan.hand_dof,
        "base": str(plan.base),
        "base_name": plan.base_name,
        "base_trained_on_hand": plan.base_knows_hand,
        "adapted_name": _adapted_name(folder),
        "kept": folder.record["stages"]["choice"]["kept"],
        "choice": folder.record["stages"]["choice"]["reason"],
        "choice_objects": args.choice_objects,
        "eval_objects": args.eval_objects,
        "stages": folder.record["stages"],
        "ran": ran,
        "skipped": [s for s in STAGES if s not in ran],
        "evaluation": evaluation,
        "this_run": {
            "wall_s": round(time.perf_counter() - t_wall, 1),
            "cpu_s": round(cpu_seconds() - t_cpu, 1),
        },
    }


def _adapted_name(folder: AdaptFolder) -> str:
    """The kept checkpoint's model name (the base's own name where the base was kept)."""
    from ..checkpoint import read_meta

    return str(read_meta(folder.checkpoint).get("name", "adapted"))


def render(result: dict[str, Any], args: AdaptArgs) -> str:
    """The command's report: the new checkpoint, the before/after table, the stage times."""
    ev, ckpt = result["evaluation"], result["checkpoint"]
    lines = [
        f"adapted checkpoint: {ckpt}",
        f"  machagrasp predict --hand {args.hand} --object mug --checkpoint {ckpt}",
        f"  machagrasp-viewer --hand {args.hand} --checkpoint {ckpt}",
        "",
        f"choice ({result['choice_objects']}): {result['choice']}",
        "",
        f"held-out objects ({result['eval_objects']}, none used by the synthesis or the choice): "
        f"{ev['objects']} objects, {ev['poses']} wrist proposals, the same for every row; strict hold test",
    ]
    labels = method_labels(result)
    rows = [(label, ev["methods"][m]) for m, label in labels.items() if m in ev["methods"]]
    width = max((len(label) for label, _ in rows), default=0)
    lines.append(f"  {'':<{width}}  {'success':>14}  95 % CI")
    for label, e in rows:
        lo, hi = e["ci95"]
        count = f"{e['successes']}/{e['n']}"
        lines.append(f"  {label:<{width}}  {count:>7} {e['rate']:>6.1%}  [{lo:.0%}-{hi:.0%}]")
    if ev["paired"]:
        lines.append(
            f"  after vs before, pose by pose: {ev['paired']['gained']} gained, {ev['paired']['lost']} lost"
        )
    lines += ["", f"  {'stage':<12} {'wall':>8} {'CPU':>8}"]
    for s in STAGES:
        e = result["stages"][s]
        note = "" if s in result["ran"] else "  (done before this run)"
        lines.append(f"  {s:<12} {e['wall_s']:>7.0f}s {e['cpu_s']:>7.0f}s{note}")
    total_w = sum(result["stages"][s]["wall_s"] for s in STAGES)
    total_c = sum(result["stages"][s]["cpu_s"] for s in STAGES)
    this_run = result["this_run"]["wall_s"]
    lines.append(f"  {'total':<12} {total_w:>7.0f}s {total_c:>7.0f}s  (this run: {this_run:.0f} s wall)")
    return "\n".join(lines)


def method_labels(result: dict[str, Any]) -> dict[str, str]:
    """The report's rows (method -> label) of an adapt summary: before, after (the kept checkpoint), the
    fine-tuned one where it was discarded, the oracle."""
    from ._choice import FINETUNED

    base_kind = "trained on this hand" if result.get("base_trained_on_hand") else "zero-shot on this hand"
    kept_finetuned = result.get("kept") == FINETUNED
    labels = {
        "before": f"before: {result.get('base_name', 'base')} (base, {base_kind})",
        "after": f"after: {result.get('adapted_name', 'adapted')} "
        + ("(kept: fine-tuned)" if kept_finetuned else "(kept: the base)"),
    }
    if not kept_finetuned:
        labels[FINETUNED] = "fine-tuned (discarded)"
    labels["oracle"] = "closing oracle (reference)"
    return labels


def adapt_main(argv: list[str]) -> int:
    """``machagrasp adapt --hand HAND --out DIR [options]``."""
    args = tyro.cli(AdaptArgs, args=argv, prog="machagrasp adapt")
    result = adapt(args)
    print(json.dumps(result) if args.json else "\n" + render(result, args))
    return 0
