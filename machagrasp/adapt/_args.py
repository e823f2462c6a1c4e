"""The options of ``machagrasp adapt`` and the share of them each stage's output depends on."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import tyro

from ..paths import static_assets

TRAIN_FAMILIES: tuple[str, ...] = (
    "box",
    "cylinder",
    "sphere",
    "ellipsoid",
    "superquadric",
    "convex_hull",
    "torus",
    "mug",
    "lshape",
)
"""The procedural families the shipped checkpoints were trained on (the Makefile's ``TRAIN_FAMILIES``)."""

STAGES: tuple[str, ...] = ("synthesis", "finetune", "calibration", "choice", "evaluation")
"""The stages in the order they run; each one's output lies in the run folder (see :class:`AdaptFolder`)."""


@dataclass(frozen=True)
class AdaptArgs:
    """Adapt a checkpoint to a new hand in one command: few-shot synthesis with the closing oracle,
    fine-tuning, calibration of the decode, the choice between the fine-tuned and the base checkpoint on
    held-out objects (the fine-tuned one is kept only where it holds more), and a before/after hold test on
    other held-out objects.

    The defaults are sized for 5 minutes on 2 CPU cores for a hand of up to 16 DoF: 100 procedural objects x
    up to 10 stable grasps (20 wrist proposals each) from the single-pre-shape oracle (``--preshapes 1``: the
    proposal's own pre-shape, spread joints at mid-range; the best-of-N generator costs about N times as
    much), 40 fine-tuning epochs, 60 calibration grasps, then 40 choice objects and 40 report objects x 8
    wrist proposals (about 320 paired poses each). The synthesis and the held-out stages use both cores; the
    wall time grows with whatever else shares them.

    A rerun with the same options resumes: finished stages are skipped, a half-done synthesis keeps its
    shards, a half-done fine-tuning continues from its last epoch.
    """

    hand: str
    """URDF path or bundled hand name."""
    out: Path
    """Run folder (created; an existing one is resumed)."""
    checkpoint: Path | None = None
    """The base model (default: the bundled ``static_assets/checkpoints/kal.safetensors``)."""
    objects: str = "procedural:100,1"
    """Few-shot objects: ``procedural:N[,SEED]`` or a folder of meshes."""
    families: tuple[str, ...] = TRAIN_FAMILIES
    """Procedural families of ``--objects`` (and of ``--eval-objects`` unless ``--eval-families``)."""
    grasps_per_object: int = 10
    """Stable grasps kept per object (proposing stops once this many are found)."""
    proposals_per_object: int = 20
    """Wrist proposals tried per object at most."""
    preshapes: int = 1
    """Pre-shapes closed per wrist proposal: 1 is today's single-pre-shape oracle; N > 1 keeps the
    widest-margin stable grasp of N (about N times the synthesis time)."""
    tilt_deg: float = 0.0
    """Wrist proposals lean up to this far off the surface normal."""
    objects_per_shard: int = 5
    min_grasps: int = 50
    """Fewer stable grasps than this stop the run before fine-tuning (a typed error naming the likely
    cause)."""
    epochs: int = 40
    batch_size: int = 64
    lr: float = 3e-4
    n_rotations: int = 8
    """Augmentation rotations per object whose object features are cached."""
    calibration_grasps: int = 60
    """Validation grasps the decode calibration tries every mode on."""
    margins: tuple[float, ...] = (0.0, 0.05)
    """Calibration: decode opening margins to try."""
    refine_bands: tuple[float, ...] = (0.0, 2.0, 1.0, 3.0, 2.0, 4.0)
    """Calibration: contact-refinement depth bands to try, as flat (min_depth, tolerance) pairs in mm."""
    choice_objects: str = "procedural:40,98"
    """Held-out objects on which the fine-tuned and the base checkpoint are compared to choose the one kept
    (none of ``--objects`` or ``--eval-objects``): ``procedural:N[,SEED]`` or a folder of meshes."""
    eval_objects: str = "procedural:40,99"
    """Held-out objects of the reported before/after (none of ``--objects`` or ``--choice-objects``):
    ``procedural:N[,SEED]`` or a folder of meshes."""
    eval_families: tuple[str, ...] | None = None
    """Procedural families of ``--choice-objects`` and ``--eval-objects`` (default: ``--families``)."""
    eval_proposals: int = 8
    """Wrist proposals per held-out object (``machagrasp evaluate``'s proposals for ``--seed``); every
    checkpoint is hold-tested at the same ones."""
    oracle: bool = True
    """Also run the closing oracle at the report's poses (a reference row in the table)."""
    seed: int = 0
    workers: int = 2
    """Processes for the synthesis and the held-out evaluation."""
    ray: str | None = None
    """``auto`` or a Ray cluster's ADDRESS (host:6379): run the synthesis's shards and the held-out objects on
    that cluster (``--workers`` is then unused for them). Default: local processes."""
    threads: int = 1
    """Torch threads of the fine-tuning (1: the cores are shared with the synthesis's workers or other jobs,
    and oversubscribed torch threads slow an epoch down severalfold)."""
    json: Annotated[bool, tyro.conf.arg(name="json")] = False
    """Print the run's summary as one JSON object instead of the tables."""
    progress: bool = True
    """Progress bars with an ETA (on stderr)."""
    progress_file: Path | None = None
    """Also keep the progress in this JSON file, rewritten as each stage advances (stage, steps done, the
    run's fraction; ``state`` ``done`` at the end): for a program that watches the run, e.g. the viewer."""


def base_checkpoint(args: AdaptArgs) -> Path:
    """The base model's path: ``--checkpoint`` or the bundled KAL checkpoint."""
    return args.checkpoint or static_assets() / "checkpoints" / "kal.safetensors"


def stage_options(args: AdaptArgs, hand_hash: str, base_sha: str) -> dict[str, dict[str, Any]]:
    """stage -> the options its output depends on. A resumed run must match every stage already done; the
    options that only change speed or display (workers, ray, threads, json, progress, progress_file) are not
    among them."""
    return {
        "synthesis": {
            "urdf_hash": hand_hash,
            "objects": args.objects,
            "families": list(args.families),
            "grasps_per_object": args.grasps_per_object,
            "proposals_per_object": args.proposals_per_object,
            "preshapes": args.preshapes,
            "tilt_deg": args.tilt_deg,
            "objects_per_shard": args.objects_per_shard,
            "seed": args.seed,
        },
        "finetune": {
            "base_sha256": base_sha,
            "epochs": args.epochs,
            "batch_size": args.batch_size,
            "lr": args.lr,
            "n_rotations": args.n_rotations,
            "seed": args.seed,
        },
        "calibration": {
            "calibration_grasps": args.calibration_grasps,
            "margins": list(args.margins),
            "refine_bands": list(args.refine_bands),
        },
        "choice": {
            "choice_objects": args.choice_objects,
            "eval_families": list(args.eval_families or args.families),
            "eval_proposals": args.eval_proposals,
            "seed": args.seed,
        },
        "evaluation": {
            "eval_objects": args.eval_objects,
            "eval_families": list(args.eval_families or args.families),
            "eval_proposals": args.eval_proposals,
            "oracle": args.oracle,
            "seed": args.seed,
        },
    }
