"""Generate and select: the scored-decode data set (candidates of every generator, one decode, strict
labels, training objects only, resumable)."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
import torch

from machagrasp._selection_cli import load_generator
from machagrasp.checkpoint import save_checkpoint
from machagrasp.data import object_split, read_manifest
from machagrasp.errors import DataError
from machagrasp.model import MachaGraspNet, ModelConfig
from machagrasp.selection import GENERATORS, ScoredConfig, load_scored, synthesise_scored
from machagrasp.selection._scored import training_objects

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "static_assets" / "data"


@pytest.fixture(scope="module")
def generator(tmp_path_factory) -> Path:
    """An untrained cpu-preset network with two hypotheses, as a checkpoint."""
    torch.manual_seed(0)
    cfg = ModelConfig.cpu()
    cfg = dataclasses.replace(cfg, amplitude=dataclasses.replace(cfg.amplitude, n_hypotheses=2))
    path = tmp_path_factory.mktemp("gen") / "k2.safetensors"
    save_checkpoint(path, MachaGraspNet(cfg), {"name": "K2", "loss": "kal", "n_points": 1024})
    return path


def _cfg(generator: Path, **kw) -> ScoredConfig:
    base = dict(checkpoint=generator, hands=("barrett",), n_objects=2, proposals_per_object=2, prior=3)
    return ScoredConfig(**{**base, "objects_per_shard": 1, **kw})


def test_the_score_trains_on_training_objects_only_never_on_evaluation_ones() -> None:
    ids = training_objects(ScoredConfig(checkpoint=Path("unused"), n_objects=10_000))
    assert ids and all(object_split(o) == "train" for o in ids)
    unseen = set()
    for name in ("unseen_real", "unseen_proc"):
        unseen |= set(read_manifest(DATA / name, check_versions=False)["object_ids"])
    assert unseen and not unseen & set(ids)


def test_scored_decodes_hold_every_generator_through_one_decode(generator, tmp_path) -> None:
    out = tmp_path / "scored"
    summary = synthesise_scored(_cfg(generator), out, load_generator, workers=1, progress=False)
    s = load_scored(out)
    n = len(s["success"])
    per_proposal = 2 + 3 + 2  # hypotheses, prior draws, mid and open
    assert n == summary["candidates"] and n % per_proposal == 0 and n >= per_proposal
    counts = np.bincount(s["generator"], minlength=3)
    assert (counts * per_proposal == n * np.array([2, 3, 2])).all()
    assert set(s["object_id"]) <= set(training_objects(_cfg(generator)))
    assert s["q"].shape == (n, 24) and np.all(s["q"][:, 8:] == 0)  # barrett has 8 DoF
    ok = s["success"]
    assert np.isfinite(s["margin"][ok].astype(float)).all() and np.isnan(s["margin"][~ok].astype(float)).all()
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["generators"] == list(GENERATORS) and len(manifest["checkpoint_sha1"]) == 40
    # a rerun resumes (nothing to do) and another option is refused
    before = sorted(p.stat().st_mtime_ns for p in (out / "shards").iterdir())
    synthesise_scored(_cfg(generator), out, load_generator, workers=1, progress=False)
    assert sorted(p.stat().st_mtime_ns for p in (out / "shards").iterdir()) == before
    with pytest.raises(DataError, match="other options"):
        synthesise_scored(_cfg(generator, prior=4), out, load_generator, workers=1, progress=False)


def test_a_lost_shard_is_made_again_exactly(generator, tmp_path) -> None:
    out = tmp_path / "scored"
    synthesise_scored(_cfg(generator), out, load_generator, workers=1, progress=False)
    first = load_scored(out)
    (out / "shards" / "shard-00001.npz").unlink()
    synthesise_scored(_cfg(generator), out, load_generator, workers=1, progress=False)
    again = load_scored(out)
    for key in ("q", "success", "generator", "member", "wrist_pos"):
        assert np.array_equal(first[key], again[key]), key
