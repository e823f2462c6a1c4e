"""Canonical joint signs: a joint written the other way (axis and limits negated) is the same joint to a model
built with ``canonical_signs``, so its articulation does not depend on how a URDF writes its joints."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch

from machagrasp.hand import joint_signs, load_hand, load_hand_from_string
from machagrasp.hand.procedural import generate_hand
from machagrasp.model import ModelConfig, canonical_tokens
from machagrasp.objects import load_object
from machagrasp.predict import DecodeMode, MachaGrasp


def _pair(seed: int):
    """(plain hand, the same hand with about half its joints written reversed, sign per DoF between them)."""
    p, r = generate_hand(seed), generate_hand(seed, reverse_share=0.5)
    a, b = (
        load_hand_from_string(p.urdf, source="plain.urdf"),
        load_hand_from_string(r.urdf, source="rev.urdf"),
    )
    sign = np.array([-1.0 if n in r.reversed_joints else 1.0 for n in a.dof_names])
    return a, b, sign


def _canonical(hand) -> np.ndarray:
    t = hand.tokens()
    return canonical_tokens(torch.from_numpy(t.tokens)[None], torch.from_numpy(t.signs)[None])[0].numpy()


def test_canonical_tokens_are_the_same_whichever_way_the_joints_are_written() -> None:
    flipped_hands = 0
    for seed in range(80):
        a, b, sign = _pair(seed)
        flipped_hands += bool((sign < 0).any())
        np.testing.assert_allclose(_canonical(a), _canonical(b), atol=1e-5)
        assert not np.allclose(a.tokens().tokens, b.tokens().tokens) or (sign > 0).all()
    assert flipped_hands > 60


@pytest.mark.parametrize("name", ["shadowhand", "allegro", "barrett", "robotiq3f"])
def test_a_flex_joints_canonical_writing_closes_towards_its_upper_limit(name: str) -> None:
    hand = load_hand(name)
    t = hand.tokens()
    assert set(np.unique(t.signs)) <= {-1.0, 1.0}
    canon = _canonical(hand)
    for d, n in enumerate(hand.dof_names):
        k = t.joint_names.index(n)
        assert canon[k, 0] <= canon[k, 1]
        if hand.closing_direction[d] != 0:
            assert t.signs[k] == hand.closing_direction[d]
    assert np.array_equal(joint_signs(hand), t.signs)


def _model(canonical: bool) -> MachaGrasp:
    cfg = ModelConfig.cpu()
    cfg = replace(cfg, morphology=replace(cfg.morphology, canonical_signs=canonical))
    model = MachaGrasp.untrained(cfg, "KAL", seed=0)
    model.use_decode(DecodeMode())  # the network alone: what the flag changes
    return model


def test_a_canonical_model_predicts_the_same_articulation_for_either_writing() -> None:
    obj = load_object("box")
    T = np.tile(np.eye(4), (3, 1, 1))
    T[:, :3, 3] = [[0.0, 0.0, 0.12], [0.1, 0.0, 0.05], [0.0, -0.1, 0.08]]
    canonical, plain_model = _model(True), _model(False)
    moved = 0
    for seed in (1, 2, 3, 5, 8):
        a, b, sign = _pair(seed)
        if (sign > 0).all():
            continue
        np.testing.assert_allclose(
            canonical.predict(b, obj, T).q * sign, canonical.predict(a, obj, T).q, atol=1e-5
        )
        moved += not np.allclose(
            plain_model.predict(b, obj, T).q * sign, plain_model.predict(a, obj, T).q, atol=1e-3
        )
    assert moved >= 3  # as written, the tokens differ and so does the articulation


def test_a_canonical_model_needs_the_signs() -> None:
    from machagrasp.errors import ConfigError
    from machagrasp.hand import hand_batch

    b = hand_batch([load_hand("allegro")])
    net = _model(True).net
    with pytest.raises(ConfigError, match="canonical joint signs"):
        net.encode_hand(b.tokens, b.pad_mask, b.spd, b.anc, b.dof_index, b.dof)
    assert net.encode_hand(b.tokens, b.pad_mask, b.spd, b.anc, b.dof_index, b.dof, b.signs).E.shape[0] == 1


def test_shipped_checkpoints_read_the_joints_as_written() -> None:
    from machagrasp.checkpoint import read_meta
    from machagrasp.paths import static_assets

    meta = read_meta(static_assets() / "checkpoints" / "kal.safetensors")
    assert "canonical_signs" not in meta["model_config"]["morphology"]
    assert (
        MachaGrasp.from_checkpoint(
            static_assets() / "checkpoints" / "kal.safetensors"
        ).net.cfg.morphology.canonical_signs
        is False
    )
