"""Shared fixtures. Hands: ``bundled:<name>`` (static_assets) and ``shared:<name>`` (../shared/assets)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

os.environ.setdefault(
    "MACHAGRASP_CACHE", str(Path(__file__).resolve().parent.parent / ".pytest_cache" / "machagrasp")
)

from _support import ALL_HANDS, get_hand

from machagrasp.paths import shared_assets


@pytest.fixture(params=ALL_HANDS or ["none:none"])
def any_hand(request):
    if request.param == "none:none":
        pytest.skip("no hands available")
    return get_hand(request.param)


@pytest.fixture
def shared_dir() -> Path:
    root = shared_assets()
    if root is None:
        pytest.skip("../shared/assets is absent")
    return root


@pytest.fixture(scope="module")
def checkpoints(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """Two untrained cpu-preset grasp models saved as ``kal`` and ``mse`` checkpoints (the viewer's pair)."""
    import torch

    from machagrasp.checkpoint import save_checkpoint
    from machagrasp.model import MachaGraspNet, ModelConfig

    root = tmp_path_factory.mktemp("ckpt")
    out = []
    for seed, name in ((0, "KAL"), (1, "MSE")):
        torch.manual_seed(seed)
        path = root / f"{name.lower()}.safetensors"
        save_checkpoint(
            path, MachaGraspNet(ModelConfig.cpu()), {"name": name, "loss": name.lower(), "n_points": 1024}
        )
        out.append(path)
    return out[0], out[1]


@pytest.fixture(scope="session")
def scored_checkpoint(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """An untrained cpu-preset network with two hypotheses and an (untrained) success score, whose metadata
    says it was trained on the three bundled training hands and robotiq3f, as the shipped
    ``robotiq3f_kal_select`` was (so that ``best`` ranks by the score there, and by ε on any other hand)."""
    import dataclasses

    import torch

    from machagrasp.checkpoint import save_checkpoint
    from machagrasp.model import MachaGraspNet, ModelConfig, ScoreConfig, SuccessScore
    from machagrasp.selection import FEATURE_NAMES

    torch.manual_seed(0)
    cfg = ModelConfig.cpu()
    cfg = dataclasses.replace(cfg, amplitude=dataclasses.replace(cfg.amplitude, n_hypotheses=2))
    net = MachaGraspNet(cfg)
    net.cfg = dataclasses.replace(cfg, score=ScoreConfig(len(FEATURE_NAMES)))
    net.score = SuccessScore(
        net.cfg.score, morph_dim=cfg.morphology.morph_dim, obj_dim=cfg.pointnet.out_dim, d_max=24
    )
    from machagrasp.hand import load_hand

    path = tmp_path_factory.mktemp("scored") / "scored.safetensors"
    trained = [load_hand(h).urdf_hash for h in ("shadowhand", "allegro", "barrett", "robotiq3f")]
    save_checkpoint(path, net, {"name": "K2", "loss": "kal", "n_points": 1024, "hand_hashes": trained})
    return path
