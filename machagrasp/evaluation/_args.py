"""The options of ``machagrasp evaluate``."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from ._names import BASELINES


@dataclass(frozen=True)
class EvaluateArgs:
    """``machagrasp evaluate``: reproduction and proposal success, joint errors and time per success."""

    checkpoint: Path
    """The model to evaluate (``.safetensors`` from ``machagrasp train``)."""
    data: tuple[Path, ...]
    """Test data set folders (stored stable grasps on held-out objects)."""
    out: Path | None = None
    """Where to write the results (JSON)."""
    report: Path | None = None
    """Where to write the Markdown report (printed as well, unless --json)."""
    json: bool = False
    """Print the results as one JSON object on stdout instead of the report."""
    compare: tuple[Path, ...] = ()
    """Further checkpoints measured side by side (e.g. the MSE ablation)."""
    hands: tuple[str, ...] = ("allegro", "barrett", "shadowhand")
    """Bundled hand names, URDF paths, ``shared:NAME`` for a real hand in ../shared/assets/hands (``shared``
    for all of them), or ``more:NAME`` / ``more`` for ../shared/assets/more_hands (skipped with a note where
    absent)."""
    objects: str | None = None
    """Objects for the proposal metric: a folder of meshes or ``procedural:N[,SEED]`` (default: the test
    data's objects)."""
    train_data: tuple[Path, ...] = ()
    """Training data for the PCA-mean and nearest-neighbour baselines (default: the checkpoint's own)."""
    train_split: Literal["train", "all"] = "train"
    """Which objects of --train-data the baselines may use."""
    split: Literal["all", "train", "val", "test"] = "all"
    """Use only the test data's objects in this object split (e.g. ``test`` for the seen-test split of a
    training data set)."""
    split_seed: int = 0
    protocol: Literal["strict", "paper", "dro", "all", "both"] = "strict"
    """Hold-test protocol: ``all`` runs strict, paper and dro (``both`` is an alias of ``all``)."""
    proposals_per_object: int = 50
    max_objects: int | None = None
    """Per hand and metric, use at most this many objects (the first ones)."""
    max_grasps_per_hand: int | None = None
    """Reproduce at most this many stored grasps per hand (evenly spread)."""
    baselines: tuple[str, ...] = BASELINES
    """Which baselines to run (oracle mid open pca_mean nn stored); mid, open, pca_mean and nn also run
    through the first checkpoint's decode (``+decode``)."""
    decode_budget: float = 1.0
    """Closing budget (fraction of each flex joint's range past its start) of the baselines' decode: large
    enough for a constant start to reach the object. Each checkpoint also runs with it (``<name> budget``)."""
    margin_sweep: str | None = None
    """Comma-separated decode opening margins, e.g. ``0,0.02,0.05,0.1``: reproduction success of --checkpoint
    for each (MachaGrasp.decode_margin)."""
    plot: Path | None = None
    """Bar chart of success per hand and method (PNG)."""
    workers: int = 1
    """Processes for the (hand, object) units."""
    ray: str | None = None
    """``auto`` or a Ray cluster's ADDRESS (host:6379): evaluate the units on that cluster (``--workers`` is
    then unused), with the checkpoints', hands' and objects' files sent along. Default: local processes."""
    threads: int = 1
    """Torch threads per process (1 keeps model timings comparable with the single-threaded simulator)."""
    seed: int = 0
    progress: bool = True
