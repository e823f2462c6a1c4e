"""The network a run trains: fresh (with the pretrained object encoder) or a checkpoint's, and the input
statistics a fresh one takes from the training data."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import Tensor

from ..checkpoint import load_checkpoint
from ..data import GraspSet
from ..errors import ConfigError
from ..model import MachaGraspNet, canonical_tokens
from ..paths import static_assets
from .config import DEFAULT_AE, TrainConfig, preset_config
from .data import HandTable
from .pretrain import load_autoencoder


def build_network(cfg: TrainConfig) -> tuple[MachaGraspNet, dict[str, Any]]:
    """(network with a frozen object encoder, the initial checkpoint's metadata or ``{}``).

    With ``init_checkpoint`` the network is that checkpoint's; otherwise it is a fresh ``preset`` network
    whose object encoder comes from ``pretrained_objects`` (default: the bundled autoencoder, when present).
    """
    if cfg.init_checkpoint:
        net, meta = load_checkpoint(cfg.init_checkpoint)
    else:
        model_cfg = preset_config(
            cfg.preset, cfg.local_points, cfg.local_select, cfg.hypotheses, cfg.canonical_signs
        )
        net, meta = MachaGraspNet(model_cfg), {}
        ae_path = cfg.pretrained_objects or static_assets() / "checkpoints" / DEFAULT_AE
        if Path(ae_path).is_file():
            net.object_encoder.load_state_dict(load_autoencoder(Path(ae_path), net.cfg).state_dict())
        elif cfg.pretrained_objects:
            raise ConfigError(
                "pretrained object autoencoder not found",
                source=ae_path,
                fix="run `machagrasp pretrain-objects` first",
            )
    net.freeze_object_encoder()
    return net, meta


def freeze_morphology(net: MachaGraspNet) -> None:
    """Keep the morphology encoder's weights fixed."""
    for p in net.morphology_encoder.parameters():
        p.requires_grad_(False)


def normalise_tokens(net: MachaGraspNet, hands: HandTable) -> None:
    """Set the morphology encoder's token normalisation to the statistics of the training hands."""
    b = hands.batch
    tokens = (
        canonical_tokens(b.tokens, b.signs) if net.morphology_encoder.cfg.canonical_signs else b.tokens
    )  # the statistics of what the encoder reads
    toks = torch.cat([tokens[i, ~b.pad_mask[i]] for i in range(len(hands.models))])
    net.morphology_encoder.set_token_normalization(toks.mean(0), toks.std(0).clamp_min(0.05))


def normalise_object_features(net: MachaGraspNet, feats: Tensor, train: GraspSet) -> None:
    """Set the amplitude predictor's object-feature normalisation to the training objects' clean clouds
    (``feats[:, 0]``, the identity rotation)."""
    f0 = feats[torch.from_numpy(np.unique(train.object_index)), 0]
    net.amplitude_predictor.set_object_normalization(f0.mean(0), f0.std(0).clamp_min(1e-3))
