"""Which shipped checkpoint a hand gets when none is given, chosen by its URDF hash: its own fine-tuned pair,
the base pair it was trained in, or the multi-hand checkpoint for a hand that no checkpoint was trained on;
``predict`` and the viewer say which. Every shipped checkpoint lists the URDF hashes it was trained on."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from _support import get_hand

from machagrasp.checkpoint import read_meta
from machagrasp.cli import main
from machagrasp.data import read_manifest
from machagrasp.hand import bundled_hands, load_hand, load_hand_from_string
from machagrasp.hand.procedural import generate_hand
from machagrasp.paths import static_assets
from machagrasp.predict import ZERO_SHOT, default_checkpoints, default_scored_checkpoints, trained_on

CKPT = static_assets() / "checkpoints"
MODELS = sorted(p for p in CKPT.glob("*.safetensors") if p.stem != "pointnet_ae")
"""The shipped grasp models (``pointnet_ae`` is the object autoencoder's weights)."""


def _stems(pair: tuple[Path, ...]) -> list[str]:
    return [p.stem for p in pair]


def test_a_hand_with_its_own_pair_gets_it_and_a_training_hand_the_base_pair() -> None:
    r3f, allegro = load_hand("robotiq3f"), load_hand("allegro")
    kal, mse, label = default_checkpoints(r3f)
    assert _stems((kal, mse)) == ["robotiq3f_kal", "robotiq3f_mse"] and label == "fine-tuned on robotiq3f"
    kal, mse, label = default_checkpoints(allegro)
    assert _stems((kal, mse)) == ["kal", "mse"] and label == "trained on this hand"
    assert _stems(default_scored_checkpoints(r3f)) == ["robotiq3f_kal_select", "robotiq3f_mse_select"]


def test_a_hand_no_checkpoint_was_trained_on_gets_the_multi_hand_checkpoint() -> None:
    hand = load_hand_from_string(generate_hand(424_242).urdf, source="fresh.urdf")
    main_ckpt, compare, label = default_checkpoints(hand)
    assert _stems((main_ckpt, compare)) == [ZERO_SHOT, "kal"]
    assert label.startswith("zero-shot (not trained on this hand)")
    assert not any(trained_on(p, hand) for p in MODELS)
    assert _stems(default_scored_checkpoints(hand)) == ["kal_select", "mse_select"]


def test_the_choice_is_by_urdf_not_by_name(tmp_path: Path) -> None:
    """A URDF that calls itself allegro but is not the bundled one is not "trained on this hand"."""
    text = bundled_hands()["allegro"].read_text()
    changed = re.sub(r'lower="([-0-9.]+)"', lambda m: f'lower="{float(m[1]) - 0.01:.4f}"', text, count=1)
    assert changed != text
    path = tmp_path / "allegro.urdf"
    path.write_text(changed)
    for mesh_dir in bundled_hands()["allegro"].parent.iterdir():
        if mesh_dir.is_dir():
            (tmp_path / mesh_dir.name).symlink_to(mesh_dir)
    hand = load_hand(path)
    assert hand.name == "allegro" and hand.urdf_hash != load_hand("allegro").urdf_hash
    assert _stems(default_checkpoints(hand)[:2]) == [ZERO_SHOT, "kal"]


def test_the_real_robotiq_gets_the_multi_hand_checkpoint() -> None:
    hand = get_hand("shared:robotiq_3finger")
    assert _stems(default_checkpoints(hand)[:2]) == [ZERO_SHOT, "kal"]


def test_predict_says_which_checkpoint_it_picked(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "fresh.urdf"
    path.write_text(generate_hand(424_242).urdf)
    argv = ["predict", "--hand", str(path), "--object", "box", "--proposals", "1"]
    assert main([*argv, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert Path(out["checkpoint"]).stem == ZERO_SHOT
    assert out["checkpoint_choice"] == "default for this hand: " + default_checkpoints(load_hand(path))[2]
    assert main(argv) == 0
    assert "zero-shot (not trained on this hand)" in capsys.readouterr().out
    assert main([*argv, "--checkpoint", str(CKPT / "kal.safetensors"), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["checkpoint_choice"] == "given"


def test_the_viewer_follows_the_hands_default_and_shows_why() -> None:
    from app._config import ViewerConfig
    from app._models import ModelSlots
    from app._state import ViewState
    from machagrasp.objects import load_object

    hand = load_hand_from_string(generate_hand(424_242).urdf, source="fresh.urdf")
    state = ViewState(hand, load_object("box"))
    slots = ModelSlots(state, ViewerConfig(hand="fresh.urdf"), None, None)
    assert slots.use_default_checkpoints and slots.model_errors == []
    assert state.primary.checkpoint is not None and state.primary.checkpoint.stem == ZERO_SHOT
    assert state.compare.checkpoint is not None and state.compare.checkpoint.stem == "kal"
    assert slots.checkpoint_label.startswith("zero-shot (not trained on this hand)")
    slots.setup(None, None, load_hand("allegro"))
    assert state.primary.checkpoint.stem == "kal" and slots.checkpoint_label == "trained on this hand"


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.stem)
def test_every_checkpoint_lists_the_urdf_of_every_hand_it_was_trained_on(path: Path) -> None:
    meta = read_meta(path)
    hashes, names = meta["hand_hashes"], meta["hands"]
    assert len(hashes) == len(set(hashes)) == len(names) >= 1
    assert all(re.fullmatch(r"[0-9a-f]{40}", h) for h in hashes)
    for name, h in zip(names, hashes):
        if name in bundled_hands():  # a bundled hand: the URDF shipped now
            assert load_hand(name).urdf_hash == h, (path.stem, name)


def test_the_base_pair_lists_exactly_its_training_sets_hands() -> None:
    manifest = read_manifest(static_assets() / "data" / "train")
    used = sorted(h["urdf_hash"] for h in manifest["hands"])
    for stem in ("kal", "mse", "kal_select", "mse_select"):
        assert sorted(read_meta(CKPT / f"{stem}.safetensors")["hand_hashes"]) == used, stem
    multi = set(read_meta(CKPT / "multihand_kal.safetensors")["hand_hashes"])
    assert set(used) <= multi and len(multi) > len(used)


def test_the_zero_shot_default_lists_the_training_hands_and_the_any_hand_sets() -> None:
    """The any-hand checkpoint was trained on the train set's three hands and 500+ of the any-hand set's
    procedural hands, nothing else; one of those procedural hands is "trained on", not zero-shot."""
    train = {h["urdf_hash"] for h in read_manifest(static_assets() / "data" / "train")["hands"]}
    anyhand_dir = static_assets() / "data" / "anyhand"
    procedural = {h["urdf_hash"] for h in read_manifest(anyhand_dir)["hands"]}
    used = set(read_meta(CKPT / f"{ZERO_SHOT}.safetensors")["hand_hashes"])
    assert train <= used <= train | procedural
    assert len(used & procedural) >= 500
    jaw = next(
        h for h in read_manifest(anyhand_dir)["hands"] if h["urdf_hash"] in used and "jaw" in h["name"]
    )
    hand = load_hand(anyhand_dir / "hands" / f"{jaw['name']}.urdf")
    assert hand.urdf_hash == jaw["urdf_hash"]
    main_ckpt, _, label = default_checkpoints(hand)
    assert main_ckpt.stem == ZERO_SHOT and label == "trained on this hand (the any-hand checkpoint)"
