"""Entry points of ``machagrasp pretrain-objects``, ``machagrasp train`` and ``machagrasp finetune``: each
parses its options with tyro and runs the command (see :data:`machagrasp.cli.COMMANDS`)."""

from __future__ import annotations

import json

import tyro

from .config import TrainConfig
from .finetune import FinetuneArgs, finetune
from .pretrain import PretrainConfig, pretrain
from .train import train


def train_main(argv: list[str]) -> int:
    train(tyro.cli(TrainConfig, args=argv, prog="machagrasp train"))
    return 0


def finetune_main(argv: list[str]) -> int:
    finetune(tyro.cli(FinetuneArgs, args=argv, prog="machagrasp finetune"))
    return 0


def pretrain_main(argv: list[str]) -> int:
    summary = pretrain(tyro.cli(PretrainConfig, args=argv, prog="machagrasp pretrain-objects"))
    print(json.dumps(summary))
    return 0
