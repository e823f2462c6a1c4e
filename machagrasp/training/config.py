"""The options of a training run: :class:`RunOptions` (what fine-tuning shares), :class:`TrainConfig`, and
the model presets."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Literal

from ..errors import ConfigError
from ..model import ModelConfig
from .device import DeviceChoice, Preset

DEFAULT_AE = "pointnet_ae.safetensors"
"""File name of the bundled object-autoencoder checkpoint (under ``static_assets/checkpoints``)."""


@dataclass(frozen=True)
class RunOptions:
    """The options every training run takes, fine-tuning included: :class:`TrainConfig` and
    :class:`~machagrasp.training.finetune.FinetuneArgs` both inherit them, so an option added here reaches
    both commands."""

    data: tuple[Path, ...]
    """One or more data set folders (``machagrasp synth`` output)."""
    out: Path
    """Run folder (created; an existing one is resumed with ``--resume``)."""
    epochs: int = 40
    batch_size: int = 256
    lr: float = 1e-3
    """Peak learning rate (the paper's 1e-5 at batch 256 is for 1.69 M grasps; see MODEL_CARD.md)."""
    weight_decay: float = 1e-4
    warmup_epochs: int = 2
    n_rotations: int = 8
    """Fixed augmentation rotations per object whose frozen-encoder features are cached."""
    robust_only: bool = False
    """Train on grasps that also survived a perturbed replay only."""
    split_seed: int = 0
    seed: int = 0
    threads: int | None = None
    resume: bool = False
    freeze_morphology: bool = False
    """Keep the morphology encoder fixed (fine-tuning ablation)."""
    log_every: int = 20
    penetration_weight: float = 0.0
    """Weight of the penetration term: the sum over the hand's link primitives of each one's deepest object
    point (m), for every hypothesis (0: off, the paper's loss)."""
    contact_weight: float = 0.0
    """Weight of the contact term: the best hypothesis's gap (m) at the links that touch at the label."""
    geometry_points: int = 256
    """Object surface points the two terms test."""
    geometry_samples: int | None = None
    """Samples of each batch the two terms see (the first ones of its random order; default: all), which
    bounds their cost."""
    device: DeviceChoice = "auto"
    """Where to train: ``auto`` is a CUDA GPU where torch sees one (one per process under ``torchrun``), else
    the CPU. On a GPU the network's forward pass runs in bfloat16 where the GPU supports it."""
    wta_relax: float = 0.05
    """For a network with several hypotheses: the share of the articulation loss spread over all of them
    (the rest is the best one's), so that none stops learning."""


@dataclass(frozen=True)
class TrainConfig(RunOptions):
    """Train MachaGrasp on synthesised grasps: L_eig + L_KAL, or L_eig + L_MSE as the ablation (--loss)."""

    # the options shared with fine-tuning are RunOptions'; these choose the model and the loss

    loss: Literal["kal", "mse"] = "kal"
    preset: Preset = "auto"
    """``cpu``: scaled for 2 cores; ``paper``: the authors' sizes (needs a paper-sized autoencoder);
    ``paper-heads``: the authors' morphology encoder and amplitude predictor on the ``cpu`` object encoder, so
    the bundled autoencoder and a ``cpu`` run's feature cache serve it; ``auto``: ``cpu`` on the CPU, the
    paper's sizes on a GPU (``paper`` with ``--pretrained-objects``, else ``paper-heads``)."""
    n_points: int = 1024
    pretrained_objects: Path | None = None
    """Autoencoder checkpoint for the object encoder (default: the bundled one, else train from scratch)."""
    hands: tuple[str, ...] | None = None
    """Restrict to these hands (default: every hand in the data)."""
    name: str | None = None
    """Name stored in the checkpoint (default: the loss in capitals)."""
    init_checkpoint: Path | None = None
    """Start from this checkpoint's weights (fine-tuning)."""
    local_points: int = 0
    """Object points the amplitude predictor sees in the wrist frame (0: none, the paper's model)."""
    local_select: Literal["first", "nearest"] = "first"
    """Which of the cloud's points: a uniform sample (``first``) or the ``nearest`` to the wrist."""
    hypotheses: int = 1
    """Articulations the amplitude predictor proposes per wrist pose, trained winner-takes-all (1: one, the
    paper's model)."""
    canonical_signs: bool = False
    """The morphology encoder reads every joint in its canonical writing (``MorphologyConfig.canonical_signs``),
    so that the articulation does not depend on which way a URDF writes a joint's axis and limits."""


def preset_config(
    name: str,
    local_points: int = 0,
    local_select: Literal["first", "nearest"] = "first",
    hypotheses: int = 1,
    canonical_signs: bool = False,
) -> ModelConfig:
    """The model configuration of a ``--preset``, optionally seeing ``local_points`` object points in the
    wrist frame (chosen by ``local_select``), proposing ``hypotheses`` articulations per wrist pose and
    reading the joints in their ``canonical_signs`` writing."""
    if name == "cpu":
        cfg = ModelConfig.cpu()
    elif name == "paper":
        cfg = ModelConfig.paper()
    elif name == "paper-heads":
        cfg = replace(ModelConfig.paper(), pointnet=ModelConfig.cpu().pointnet)
    else:
        raise ConfigError(f"unknown model preset {name!r}", fix="choose cpu, paper or paper-heads")
    if local_points:
        amp = replace(cfg.amplitude, local_points=local_points, local_select=local_select)
        cfg = replace(cfg, amplitude=amp)
    if hypotheses != 1:
        cfg = replace(cfg, amplitude=replace(cfg.amplitude, n_hypotheses=hypotheses))
    if canonical_signs:
        cfg = replace(cfg, morphology=replace(cfg.morphology, canonical_signs=True))
    return cfg
