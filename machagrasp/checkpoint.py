"""Checkpoints: safetensors weights + JSON metadata, loaded without pickle.

A checkpoint is one ``.safetensors`` file. Its header metadata holds ``{"format": "machagrasp",
"format_version": "1", "meta": <json>}`` where ``meta`` has at least ``model_config`` (see
:func:`machagrasp.model.config_to_dict`), ``name``, ``loss`` and ``n_points``; tensors are the network's
``state_dict``. Loading checks the format, the config and every tensor's name and shape, so a file for
another architecture or a corrupt file gives a :class:`CheckpointError` that says what to do.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import torch

from ._io import atomic_write
from .errors import CheckpointError, ConfigError
from .model import MachaGraspNet, ModelConfig, config_from_dict, config_to_dict

FORMAT = "machagrasp"
FORMAT_VERSION = "1"


def save_checkpoint(path: Path | str, net: MachaGraspNet, meta: dict[str, Any]) -> None:
    """Write ``net``'s weights and ``meta`` (JSON-able; ``model_config`` is added) atomically."""
    from safetensors.torch import save

    meta = {**meta, "model_config": config_to_dict(net.cfg)}
    tensors = {k: v.detach().contiguous().cpu() for k, v in net.state_dict().items()}
    header = {"format": FORMAT, "format_version": FORMAT_VERSION, "meta": json.dumps(meta)}
    blob = save(tensors, metadata=header)
    atomic_write(path, lambda f: f.write(blob))


def read_meta(path: Path | str) -> dict[str, Any]:
    """The metadata of a checkpoint, without loading its tensors."""
    from safetensors import safe_open

    path = Path(path)
    if not path.is_file():
        raise CheckpointError(
            "checkpoint not found", source=path, fix="give a .safetensors file written by `machagrasp train`"
        )
    try:
        with safe_open(str(path), framework="pt") as f:
            header = f.metadata() or {}
    except Exception as e:
        raise CheckpointError(
            f"not a readable safetensors file ({type(e).__name__}: {e})",
            source=path,
            fix="the file is corrupt or not a MachaGrasp checkpoint; retrain or re-download it",
        ) from None
    if header.get("format") != FORMAT:
        raise CheckpointError(
            "not a MachaGrasp checkpoint (no 'format: machagrasp' header)",
            source=path,
            fix="use a checkpoint written by `machagrasp train` / `finetune`",
        )
    if header.get("format_version") != FORMAT_VERSION:
        raise CheckpointError(
            f"checkpoint format {header.get('format_version')}, this MachaGrasp reads {FORMAT_VERSION}",
            source=path,
            fix="retrain with this version",
        )
    try:
        meta: dict[str, Any] = json.loads(header["meta"])
    except (KeyError, json.JSONDecodeError):
        raise CheckpointError(
            "checkpoint metadata is corrupt", source=path, fix="retrain the model"
        ) from None
    return meta


def load_checkpoint(path: Path | str) -> tuple[MachaGraspNet, dict[str, Any]]:
    """(network in eval mode, metadata). Raises CheckpointError on any mismatch."""
    from safetensors.torch import load_file

    path = Path(path)
    meta = read_meta(path)
    try:
        cfg = config_from_dict(meta["model_config"], ModelConfig)
    except (KeyError, ConfigError) as e:
        raise CheckpointError(
            f"the checkpoint's model config does not fit this MachaGrasp ({e})",
            source=path,
            fix="it was written for another architecture; retrain or use a matching version",
        ) from None
    net = MachaGraspNet(cfg)
    try:
        tensors = load_file(str(path))
    except Exception as e:
        raise CheckpointError(
            f"cannot read the weights ({type(e).__name__}: {e})",
            source=path,
            fix="the file is corrupt; retrain or copy it again",
        ) from None
    expected = net.state_dict()
    missing = sorted(set(expected) - set(tensors))
    extra = sorted(set(tensors) - set(expected))
    wrong = sorted(k for k in set(expected) & set(tensors) if expected[k].shape != tensors[k].shape)
    if missing or extra or wrong:
        detail = "; ".join(
            p
            for p in (
                f"missing {missing[:3]}" if missing else "",
                f"unexpected {extra[:3]}" if extra else "",
                f"wrong shape {wrong[:3]}" if wrong else "",
            )
            if p
        )
        raise CheckpointError(
            f"weights do not match the architecture ({detail})",
            source=path,
            fix="the checkpoint belongs to another model; use one written for this config",
        )
    net.load_state_dict(tensors)
    net.eval()
    return net, meta


def torch_load_safe(
    path: Path | str,
    what: str = "the training state",
    fix: str = "delete it to restart training from the last good checkpoint",
) -> Any:
    """A file saved with ``torch.save`` (resume state, caches), loaded with ``weights_only=True``.

    ``what`` names the file in the :class:`CheckpointError` raised when it is unreadable (truncated, corrupt
    or holding pickled objects), and ``fix`` says what to do about it.
    """
    try:
        return torch.load(str(path), map_location="cpu", weights_only=True)
    except Exception as e:
        raise CheckpointError(f"cannot load {what} ({type(e).__name__}: {e})", source=path, fix=fix) from None
