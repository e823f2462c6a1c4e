"""FK against yourdfpy, Jacobians against finite differences, batch vs loop, KAL weights."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import yourdfpy

from machagrasp.errors import ArrayShapeError, MachaGraspError
from machagrasp.hand import KAL_LAMBDA, KAL_LENGTH_UNIT


def _random_q(hand, n: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).uniform(hand.lower, hand.upper, size=(n, hand.dof))


def test_fk_matches_yourdfpy(any_hand):
    hand = any_hand
    urdf = yourdfpy.URDF.load(hand.source, load_meshes=False, load_collision_meshes=False)
    kin = hand.kinematics(torch.float64)
    for q in _random_q(hand, 3):
        poses = kin.link_poses(q)[0].numpy()
        urdf.update_cfg(dict(zip(hand.dof_names, q)))
        for i, link in enumerate(hand.link_names):
            ref = urdf.get_transform(link, hand.wrist_link)
            assert np.allclose(poses[i], ref, atol=1e-6), (hand.name, link)


def test_fk_float32_close_to_float64(any_hand):
    q = _random_q(any_hand, 4)
    p64 = any_hand.kinematics(torch.float64).link_poses(q).numpy()
    p32 = any_hand.kinematics(torch.float32).link_poses(q).numpy()
    assert p32.dtype == np.float32
    assert np.allclose(p32, p64, atol=1e-5)


def _rotation_log(R: np.ndarray) -> np.ndarray:
    cos = np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)
    angle = np.arccos(cos)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    return w if angle < 1e-8 else w * angle / np.sin(angle)


def test_tip_jacobians_match_finite_differences(any_hand):
    hand = any_hand
    kin = hand.kinematics(torch.float64)
    tip_frames = [hand.link_names.index(t) for t in hand.fingertips]
    eps = 1e-6
    for q in _random_q(hand, 2, seed=1):
        J = kin.tip_jacobians(q)[0].numpy()
        assert J.shape == (len(hand.fingertips), 6, hand.dof)
        for d in range(hand.dof):
            dq = np.zeros(hand.dof)
            dq[d] = eps
            dp = (kin.tip_positions(q + dq)[0].numpy() - kin.tip_positions(q - dq)[0].numpy()) / (2 * eps)
            Rp = kin.link_poses(q + dq)[0].numpy()[tip_frames, :3, :3]
            Rm = kin.link_poses(q - dq)[0].numpy()[tip_frames, :3, :3]
            dw = np.stack([_rotation_log(a @ b.T) for a, b in zip(Rp, Rm)]) / (2 * eps)
            assert np.allclose(J[:, :3, d], dp, atol=1e-6), (hand.name, hand.dof_names[d])
            assert np.allclose(J[:, 3:, d], dw, atol=1e-5), (hand.name, hand.dof_names[d])


@pytest.mark.parametrize("batch", [1, 5])
@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
def test_batched_equals_loop(any_hand, batch, dtype):
    kin = any_hand.kinematics(dtype)
    q = _random_q(any_hand, batch, seed=2)
    tol = 1e-5 if dtype == torch.float32 else 1e-10
    for fn in (kin.link_poses, kin.tip_positions, kin.tip_jacobians, kin.kal_weights):
        batched = fn(q)
        looped = torch.cat([fn(qi) for qi in q])
        assert batched.shape == looped.shape
        assert torch.allclose(batched, looped, atol=tol)


@pytest.mark.parametrize("shape", ["short", "long", "batch_short", "three_d", "scalar"])
def test_wrong_q_shape_is_a_typed_error(any_hand, shape):
    kin = any_hand.kinematics()
    D = any_hand.dof
    q = {
        "short": np.zeros(D - 1),
        "long": np.zeros(D + 1),
        "batch_short": np.zeros((3, D - 1)),
        "three_d": np.zeros((2, 3, D)),
        "scalar": np.zeros(()),
    }[shape]
    for fn in (kin.link_poses, kin.tip_positions, kin.tip_jacobians, kin.kal_weights):
        with pytest.raises(ArrayShapeError) as info:
            fn(q)
        assert isinstance(info.value, MachaGraspError) and isinstance(info.value, ValueError)
        message = str(info.value)
        assert f"q has shape {q.shape}, the hand has {D} DoF" in message
        assert "HandModel.dof_names" in message  # the fix names where the order of q comes from


def test_kal_weights_positive_mean_one(any_hand):
    q = _random_q(any_hand, 8, seed=3)
    w = any_hand.kinematics(torch.float64).kal_weights(q).numpy()
    assert w.shape == (8, any_hand.dof)
    assert np.all(w > 0)
    assert np.allclose(w.mean(axis=1), 1.0)


def test_kal_weights_formula(any_hand):
    """w_j = sum_tips sum_r lambda_r J_rj^2 (translation rows in cm), up to the per-hand normalisation."""
    hand = any_hand
    kin = hand.kinematics(torch.float64)
    q = hand.mid_q
    J = kin.tip_jacobians(q)[0].numpy().copy()
    J[:, :3] /= KAL_LENGTH_UNIT
    raw = np.einsum("trd,r->d", J**2, np.array(KAL_LAMBDA))
    raw = np.maximum(raw, 1e-3 * raw.mean())
    assert np.allclose(kin.kal_weights(q)[0].numpy(), raw / raw.mean())


def test_kal_weights_follow_lever_arms_on_allegro():
    """Displacement dominates (translation in cm): the index proximal flex joint weighs > 4x the distal."""
    from machagrasp.hand import load_hand

    hand = load_hand("allegro")
    w = dict(zip(hand.dof_names, hand.kal_weights(hand.mid_q), strict=True))
    assert w["joint_1"] > 4 * w["joint_3"], w
    assert w["joint_1"] > w["joint_2"] > w["joint_3"]


def test_kal_proximal_outweighs_distal(any_hand):
    """On every finger with two or more flex joints, the most proximal weighs more than the most distal."""
    hand = any_hand
    w = hand.kal_weights(hand.mid_q)
    checked = 0
    for dofs in hand.finger_dofs:
        flex = [d for d in dofs if hand.roles[d] == "flex"]
        # a mimic leader also moves its followers: it is "proximal" to them
        if len(flex) >= 2:
            assert w[flex[0]] > w[flex[-1]], (hand.name, hand.dof_names[flex[0]], hand.dof_names[flex[-1]])
            checked += 1
    assert checked >= 1 or hand.dof <= 4


def test_mimic_leader_accounts_for_followers(shared_dir):
    """Barrett's j12 drives j13 (x0.344): its Jacobian column equals the sum over both joints."""
    from machagrasp.hand import load_hand

    hand = load_hand(shared_dir / "hands" / "barrett" / "barrett.urdf")
    kin = hand.kinematics(torch.float64)
    q = hand.mid_q
    d = hand.dof_names.index("bh_j12_joint")
    eps = 1e-6
    dq = np.zeros(hand.dof)
    dq[d] = eps
    fd = (kin.tip_positions(q + dq) - kin.tip_positions(q - dq))[0].numpy() / (2 * eps)
    J = kin.tip_jacobians(q)[0].numpy()
    tip = hand.fingertips.index("bh_finger_13_link")
    assert np.allclose(J[tip, :3, d], fd[tip], atol=1e-7)
    assert np.linalg.norm(fd[tip]) > 1e-3
