"""Tests of machagrasp.model: fast ops vs naive references, invariances, masks, presets (tiny sizes)."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest
import torch

import machagrasp.model as mm
from machagrasp.errors import ConfigError, MachaGraspError, NoMovableJointError
from machagrasp.model._autoencoder import _chamfer_distance_naive
from machagrasp.model._heads import MultiHeadMLP, PerTokenMLP
from machagrasp.model._sampling import _ball_query_naive, _farthest_point_sample_naive

torch.set_num_threads(1)

# ---------------------------------------------------------------------------------------------------------
# helpers: tiny configs and random hands
# ---------------------------------------------------------------------------------------------------------


def tiny_config() -> mm.ModelConfig:
    """A network small enough that a forward+backward takes milliseconds."""
    pn = mm.PointNet2Config(
        sa1=mm.SetAbstractionConfig(n_centres=16, radius=0.4, n_neighbours=8, mlp=(8, 8)),
        sa2=mm.SetAbstractionConfig(n_centres=4, radius=0.8, n_neighbours=8, mlp=(16,)),
        sa3_mlp=(16, 24),
    )
    morph = mm.MorphologyConfig(
        transformer=mm.EmbodimentTransformerConfig(
            d_model=16, n_layers=2, n_heads=2, d_ff=32, max_distance=4
        ),
        morph_dim=12,
        eigengrasp_hidden=8,
    )
    amp = mm.AmplitudeConfig(d_model=16, n_layers=2, n_heads=2, d_ff=32, head_hidden=8)
    return mm.ModelConfig(pn, morph, amp)


def random_hand(n_joints: int, dof: int, seed: int) -> dict[str, torch.Tensor]:
    """One random kinematic tree of ``n_joints`` joints (joint 0 on the root link), ``dof`` of them DoF."""
    g = torch.Generator().manual_seed(seed)
    parent = [-1] + [int(torch.randint(-1, i, (1,), generator=g)) for i in range(1, n_joints)]
    root = n_joints  # virtual node for the root link
    adj: list[list[int]] = [[] for _ in range(n_joints + 1)]
    for i, p in enumerate(parent):
        pp = root if p < 0 else p
        adj[i].append(pp)
        adj[pp].append(i)
    spd = torch.full((n_joints, n_joints), -1, dtype=torch.long)
    for s in range(n_joints):
        dist = {s: 0}
        frontier = [s]
        while frontier:
            nxt = []
            for u in frontier:
                for v in adj[u]:
                    if v not in dist:
                        dist[v] = dist[u] + 1
                        nxt.append(v)
            frontier = nxt
        for t in range(n_joints):
            spd[s, t] = dist[t]
    anc = torch.full((n_joints, n_joints), -1, dtype=torch.long)
    for i in range(n_joints):
        anc[i, i] = 0
        j, h = parent[i], 1
        while j >= 0:
            anc[i, j] = h
            j, h = parent[j], h + 1
    movable = torch.randperm(n_joints, generator=g)[:dof].sort().values
    dof_index = torch.full((n_joints,), -1, dtype=torch.long)
    dof_index[movable] = torch.arange(dof)
    tokens = torch.randn(n_joints, 31, generator=g)
    return {"tokens": tokens, "spd": spd, "anc": anc, "dof_index": dof_index, "dof": torch.tensor(dof)}


def batch_hands(hands: list[dict[str, torch.Tensor]], M: int | None = None, garbage: bool = False):
    """Pad hands to ``M`` tokens: returns ``tokens, pad_mask, spd, anc, dof_index, dof``."""
    M = M or max(h["tokens"].shape[0] for h in hands)
    B = len(hands)
    tokens = torch.zeros(B, M, 31)
    if garbage:  # padded token values must not matter
        tokens = torch.randn(B, M, 31) * 100
    pad_mask = torch.ones(B, M, dtype=torch.bool)
    spd = torch.full((B, M, M), -1, dtype=torch.long)
    anc = torch.full((B, M, M), -1, dtype=torch.long)
    dof_index = torch.full((B, M), -1, dtype=torch.long)
    for b, h in enumerate(hands):
        n = h["tokens"].shape[0]
        tokens[b, :n] = h["tokens"]
        pad_mask[b, :n] = False
        spd[b, :n, :n] = h["spd"]
        anc[b, :n, :n] = h["anc"]
        dof_index[b, :n] = h["dof_index"]
    dof = torch.stack([h["dof"] for h in hands])
    return tokens, pad_mask, spd, anc, dof_index, dof


def random_rotations(n: int, seed: int = 0, dtype: torch.dtype = torch.float32) -> torch.Tensor:
    g = torch.Generator().manual_seed(seed)
    return mm.rot6d_to_matrix(torch.randn(n, 6, generator=g, dtype=dtype))


def n_params(module: torch.nn.Module) -> int:
    return sum(p.numel() for p in module.parameters())


# ---------------------------------------------------------------------------------------------------------
# rotation
# ---------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("batch", [(), (5,), (2, 3)])
@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
def test_rot6d_round_trip(batch: tuple[int, ...], dtype: torch.dtype) -> None:
    x = torch.randn(*batch, 6, dtype=dtype, generator=torch.Generator().manual_seed(len(batch)))
    x[..., 3:] += 0.999 * x[..., :3] * (x[..., :1] > 0)  # some nearly collinear columns
    R = mm.rot6d_to_matrix(x)
    assert R.shape == (*batch, 3, 3)
    eye = torch.eye(3, dtype=dtype).expand_as(R)
    tol = 1e-5 if dtype == torch.float32 else 1e-12
    assert torch.allclose(R.transpose(-1, -2) @ R, eye, atol=tol)
    assert torch.allclose(torch.linalg.det(R), torch.ones(batch, dtype=dtype), atol=tol)
    assert torch.allclose(mm.rot6d_to_matrix(mm.rot6d(R)), R, atol=tol)
    assert torch.equal(mm.rot6d(R)[..., :3], R[..., :, 0])


def test_rot6d_rejects_bad_shapes() -> None:
    with pytest.raises(ConfigError):
        mm.rot6d(torch.zeros(4, 3))
    with pytest.raises(ConfigError):
        mm.rot6d_to_matrix(torch.zeros(4, 9))


# ---------------------------------------------------------------------------------------------------------
# sampling
# ---------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("B,N,S", [(1, 8, 1), (1, 16, 16), (3, 40, 10)])
@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
@pytest.mark.parametrize("start", [0, 5])
def test_fps_matches_naive(B: int, N: int, S: int, dtype: torch.dtype, start: int) -> None:
    points = torch.randn(B, N, 3, dtype=dtype)
    fast = mm.farthest_point_sample(points, S, start_index=start)
    naive = _farthest_point_sample_naive(points, S, start_index=start)
    assert fast.shape == (B, S) and fast.dtype == torch.long
    assert torch.equal(fast, naive)
    assert bool((fast[:, 0] == start).all())
    assert all(len(set(row.tolist())) == S for row in fast)  # distinct points -> distinct picks


def test_fps_with_duplicate_points_matches_naive() -> None:
    base = torch.randn(2, 4, 3)
    points = torch.cat([base, base, base], dim=1)  # 12 points, 4 distinct
    assert torch.equal(mm.farthest_point_sample(points, 8), _farthest_point_sample_naive(points, 8))


@pytest.mark.parametrize("B,N,S,k", [(1, 10, 3, 4), (2, 30, 6, 8), (3, 12, 5, 20)])
@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
def test_ball_query_matches_naive(B: int, N: int, S: int, k: int, dtype: torch.dtype) -> None:
    points = torch.rand(B, N, 3, dtype=dtype)
    idx = mm.farthest_point_sample(points, S)
    centres = torch.gather(points, 1, idx[:, :, None].expand(B, S, 3))
    fast = mm.ball_query(points, centres, 0.35, k)
    naive = _ball_query_naive(points, centres, 0.35, k)
    assert fast.shape == (B, S, k) and fast.dtype == torch.long
    assert torch.equal(fast, naive)
    for b in range(B):  # every centre finds itself; every index is within the radius
        for s in range(S):
            assert int(idx[b, s]) in fast[b, s].tolist()
            assert bool(((points[b, fast[b, s]] - centres[b, s]).norm(dim=-1) < 0.35).all())


def test_ball_query_empty_ball_uses_nearest_point() -> None:
    points = torch.rand(2, 20, 3)
    centres = torch.full((2, 3, 3), 5.0)  # far from every point
    fast = mm.ball_query(points, centres, 0.1, 4)
    assert torch.equal(fast, _ball_query_naive(points, centres, 0.1, 4))
    nearest = torch.cdist(centres, points).argmin(-1)
    assert torch.equal(fast, nearest[:, :, None].expand(2, 3, 4))


def test_sampling_errors() -> None:
    pts = torch.rand(2, 10, 3)
    with pytest.raises(ConfigError, match="n_samples"):
        mm.farthest_point_sample(pts, 11)
    with pytest.raises(ConfigError, match=r"\(B, N, 3\)"):
        mm.farthest_point_sample(torch.rand(10, 3), 4)
    with pytest.raises(ConfigError, match="start_index"):
        mm.farthest_point_sample(pts, 4, start_index=10)
    with pytest.raises(ConfigError, match="centres"):
        mm.ball_query(pts, torch.rand(3, 4, 3), 0.1, 4)
    with pytest.raises(ConfigError, match="radius"):
        mm.ball_query(pts, pts, 0.0, 4)
    with pytest.raises(ConfigError, match="max_neighbours"):
        mm.ball_query(pts, pts, 0.1, 0)
    with pytest.raises(MachaGraspError):  # all typed errors share the base class
        mm.ball_query(pts.long(), pts, 0.1, 4)


# ---------------------------------------------------------------------------------------------------------
# PointNet++ and the autoencoder
# ---------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("norm", ["batch", "layer", "none"])
def test_pointnet_shapes(norm: str) -> None:
    cfg = dataclasses.replace(tiny_config().pointnet, norm=norm)  # type: ignore[arg-type]
    enc = mm.PointNet2Encoder(cfg)
    f = enc(torch.rand(3, 40, 3) - 0.5)
    assert f.shape == (3, cfg.out_dim) and bool(torch.isfinite(f).all())
    with pytest.raises(ConfigError, match="fewer than"):
        enc(torch.rand(3, 8, 3))


def test_chamfer_matches_naive_and_gradcheck() -> None:
    a, b = torch.randn(2, 7, 3), torch.randn(2, 5, 3)
    assert torch.allclose(mm.chamfer_distance(a, b), _chamfer_distance_naive(a, b), atol=1e-5)
    assert torch.allclose(mm.chamfer_distance(a, a), torch.zeros(2), atol=1e-5)
    assert torch.allclose(mm.chamfer_distance(a, b), mm.chamfer_distance(b, a), atol=1e-5)
    a64 = torch.randn(2, 5, 3, dtype=torch.float64, requires_grad=True)
    b64 = torch.randn(2, 4, 3, dtype=torch.float64, requires_grad=True)
    assert torch.autograd.gradcheck(mm.chamfer_distance, (a64, b64))


def test_autoencoder_shapes_and_gradients() -> None:
    cfg = tiny_config().pointnet
    ae = mm.PointAutoencoder(cfg, mm.PointDecoderConfig(hidden=(32,), n_points=50))
    pts = torch.rand(2, 40, 3) - 0.5
    recon, f = ae(pts)
    assert recon.shape == (2, 50, 3) and f.shape == (2, cfg.out_dim)
    mm.chamfer_distance(recon, pts).mean().backward()
    assert all(p.grad is not None and bool(torch.isfinite(p.grad).all()) for p in ae.parameters())


# ---------------------------------------------------------------------------------------------------------
# heads: batched vs a loop of separate MLPs
# ---------------------------------------------------------------------------------------------------------


def test_heads_match_loops() -> None:
    x = torch.randn(2, 5, 6)
    multi = MultiHeadMLP(6, 4, 3)
    out = multi(x)  # (B, H, T)
    W1 = multi.fc1.weight.reshape(3, 4, 6)
    b1 = multi.fc1.bias.reshape(3, 4)
    for h in range(3):
        ref = torch.nn.functional.gelu(x @ W1[h].T + b1[h]) @ multi.w2[h] + multi.b2[h]  # (B, T)
        assert torch.allclose(out[:, h], ref, atol=1e-6)
    per = PerTokenMLP(6, 4, 5)
    out2 = per(x)  # (B, T)
    for k in range(5):
        ref = torch.nn.functional.gelu(x[:, k] @ per.w1[k] + per.b1[k]) @ per.w2[k] + per.b2[k]
        assert torch.allclose(out2[:, k], ref, atol=1e-6)


# ---------------------------------------------------------------------------------------------------------
# EmbodimentTransformer and the morphology encoder
# ---------------------------------------------------------------------------------------------------------


def _morph_encoder(seed: int = 0) -> mm.MorphologyEncoder:
    torch.manual_seed(seed)
    return mm.MorphologyEncoder(tiny_config().morphology).eval()


def test_morphology_permutation_equivariance() -> None:
    enc = _morph_encoder()
    hand = random_hand(11, 6, seed=1)
    args = batch_hands([hand])
    perm = torch.randperm(11, generator=torch.Generator().manual_seed(3))
    permuted = {
        "tokens": hand["tokens"][perm],
        "spd": hand["spd"][perm][:, perm],
        "anc": hand["anc"][perm][:, perm],
        "dof_index": hand["dof_index"][perm],
        "dof": hand["dof"],
    }
    pargs = batch_hands([permuted])
    with torch.no_grad():
        x = enc.embed(args[0])
        h = enc.transformer(x, args[1], args[2], args[3])
        hp = enc.transformer(enc.embed(pargs[0]), pargs[1], pargs[2], pargs[3])
        out, pout = enc(*args), enc(*pargs)
    assert torch.allclose(hp, h[:, perm], atol=1e-5)
    assert torch.allclose(pout.m, out.m, atol=1e-5)
    assert torch.allclose(pout.E, out.E, atol=1e-5)
    assert torch.equal(pout.dof_mask, out.dof_mask)


def test_morphology_padding_invariance() -> None:
    enc = _morph_encoder()
    hand = random_hand(9, 5, seed=2)
    with torch.no_grad():
        ref = enc(*batch_hands([hand]))
        padded_args = batch_hands([hand], M=17, garbage=True)
        padded = enc(*padded_args)
        h_ref = enc.transformer(enc.embed(batch_hands([hand])[0]), *batch_hands([hand])[1:4])
        h_pad = enc.transformer(enc.embed(padded_args[0]), *padded_args[1:4])
    assert torch.allclose(padded.m, ref.m, atol=1e-5)
    assert torch.allclose(padded.E, ref.E, atol=1e-5)
    assert torch.allclose(h_pad[:, :9], h_ref, atol=1e-5)
    assert bool((h_pad[:, 9:] == 0).all())


def test_eigengrasps_zero_beyond_dof() -> None:
    enc = _morph_encoder()
    hands = [random_hand(8, 4, seed=4), random_hand(20, 14, seed=5)]
    with torch.no_grad():
        out = enc(*batch_hands(hands))
    K, D = 9, 24
    assert out.m.shape == (2, 12) and out.E.shape == (2, K, D) and out.dof_mask.shape == (2, D)
    assert out.dof.tolist() == [4, 14]
    assert bool((out.E[0, :, 4:] == 0).all()) and bool((out.E[0, 4:] == 0).all())  # dof 4 < K
    assert bool((out.E[1, :, 14:] == 0).all())
    assert bool((out.E[1, :, :14] != 0).all())
    assert out.eigengrasp_mask.tolist() == [[True] * 4 + [False] * 5, [True] * 9]


def test_transformer_all_padding_row_is_finite() -> None:
    cfg = tiny_config().morphology.transformer
    tr = mm.EmbodimentTransformer(cfg)
    x = torch.randn(2, 5, cfg.d_model, requires_grad=True)
    pad = torch.tensor([[False, False, True, True, True], [True] * 5])
    spd = torch.full((2, 5, 5), -1, dtype=torch.long)
    spd[0, :2, :2] = torch.tensor([[0, 1], [1, 0]])
    anc = spd.clone()
    out = tr(x, pad, spd, anc)
    assert bool(torch.isfinite(out).all()) and bool((out[1] == 0).all())
    out.sum().backward()
    assert x.grad is not None and bool(torch.isfinite(x.grad).all())


def test_morphology_input_errors() -> None:
    enc = _morph_encoder()
    tokens, pad, spd, anc, dof_index, dof = batch_hands([random_hand(6, 3, seed=6)])
    with pytest.raises(ConfigError, match="exactly once"):
        bad = dof_index.clone()
        bad[dof_index == 1] = 0  # DoF 0 twice, DoF 1 missing
        enc(tokens, pad, spd, anc, bad, dof)
    with pytest.raises(ConfigError, match="D_max"):
        enc(tokens, pad, spd, anc, dof_index, torch.tensor([30]))
    with pytest.raises(NoMovableJointError):
        enc(tokens, pad, spd, anc, torch.full_like(dof_index, -1), torch.tensor([0]))
    with pytest.raises(ConfigError, match=r"spd must have shape"):
        enc(tokens, pad, spd[:, :3], anc, dof_index, dof)
    with pytest.raises(ConfigError, match="bool"):
        enc(tokens, pad.long(), spd, anc, dof_index, dof)


def test_token_normalization_is_applied_and_saved() -> None:
    enc = _morph_encoder()
    args = batch_hands([random_hand(6, 3, seed=7)])
    mean, std = torch.randn(31), torch.rand(31) + 0.5
    with torch.no_grad():
        ref = enc(*args)
        enc.set_token_normalization(mean, std)
        shifted = enc(args[0] * std + mean, *args[1:])
    assert torch.allclose(shifted.m, ref.m, atol=1e-4)
    assert "token_mean" in enc.state_dict()
    with pytest.raises(ConfigError):
        enc.set_token_normalization(mean, torch.zeros(31))


# ---------------------------------------------------------------------------------------------------------
# amplitude predictor, decoding, whole net
# ---------------------------------------------------------------------------------------------------------


def _net_inputs(hands: list[dict[str, torch.Tensor]], n_points: int, seed: int = 0):
    g = torch.Generator().manual_seed(seed)
    B = len(hands)
    points = torch.rand(B, n_points, 3, generator=g) - 0.5
    t = torch.randn(B, 3, generator=g) * 0.1
    R = mm.rot6d_to_matrix(torch.randn(B, 6, generator=g))
    return (*batch_hands(hands), points, t, R)


def test_amplitudes_zero_beyond_dof_and_decode() -> None:
    torch.manual_seed(0)
    net = mm.MachaGraspNet(tiny_config()).eval()
    inputs = _net_inputs([random_hand(7, 3, seed=8), random_hand(12, 10, seed=9)], 40)
    with torch.no_grad():
        q, a, E = net(*inputs)
    assert bool((a[0, 3:] == 0).all()) and bool((a[0, :3] != 0).all()) and bool((a[1] != 0).all())
    assert bool((q[0, 3:] == 0).all()) and bool((q[1, 10:] == 0).all())
    assert torch.allclose(q, torch.einsum("bk,bkd->bd", a, E), atol=1e-6)


def test_batch_of_two_hands_equals_separate_runs() -> None:
    torch.manual_seed(0)
    net = mm.MachaGraspNet(tiny_config()).eval()
    hands = [random_hand(7, 3, seed=10), random_hand(13, 11, seed=11)]
    inputs = _net_inputs(hands, 40, seed=1)
    points, t, R = inputs[6:]
    with torch.no_grad():
        joint = net(*inputs)
        for b, hand in enumerate(hands):
            single = net(*batch_hands([hand]), points[b : b + 1], t[b : b + 1], R[b : b + 1])
            d = int(hand["dof"])
            assert torch.allclose(single.q[0], joint.q[b], atol=1e-5)
            assert torch.allclose(single.a[0], joint.a[b], atol=1e-5)
            assert torch.allclose(single.E[0], joint.E[b], atol=1e-5)
            assert bool((joint.q[b, d:] == 0).all())


def test_cached_stages_and_broadcasting() -> None:
    torch.manual_seed(0)
    net = mm.MachaGraspNet(tiny_config()).eval()
    inputs = _net_inputs([random_hand(9, 6, seed=12)], 40)
    t, R = torch.randn(5, 3) * 0.1, random_rotations(5)
    with torch.no_grad():
        morph = net.encode_hand(*inputs[:6])
        f_obj = net.encode_object(inputs[6])
        a = net.predict_amplitudes(morph, f_obj, t, R)  # hand and object shared by 5 wrist poses
        expanded = mm.MorphologyOutput(
            morph.m.expand(5, -1), morph.E.expand(5, -1, -1), morph.dof_mask.expand(5, -1)
        )
        a_ref = net.predict_amplitudes(expanded, f_obj.expand(5, -1), t, R)
        q = mm.decode(a, morph.E)
        full = net(*[x.expand(5, *x.shape[1:]) for x in inputs[:7]], t, R)
    assert a.shape == (5, 9) and q.shape == (5, 24)
    assert torch.allclose(a, a_ref, atol=1e-5)
    assert torch.allclose(q, full.q, atol=1e-5)
    with pytest.raises(ConfigError, match="batch size"):
        net.predict_amplitudes(morph, f_obj.expand(2, -1), t, R)


def _local_config(n: int = 16) -> mm.ModelConfig:
    cfg = tiny_config()
    return dataclasses.replace(cfg, amplitude=dataclasses.replace(cfg.amplitude, local_points=n, local_dim=8))


def test_wrist_frame_points_are_unchanged_when_object_and_wrist_turn_together() -> None:
    from machagrasp.model._local import wrist_frame_points

    torch.manual_seed(0)
    pts, t, R = torch.randn(1, 30, 3) * 0.05, torch.randn(4, 3) * 0.1, random_rotations(4)
    G = random_rotations(1)[0]
    local = wrist_frame_points(pts, t, R)
    turned = wrist_frame_points(pts @ G.T, t @ G.T, G @ R)
    assert torch.allclose(local, turned, atol=1e-5)
    # against the definition R^T (p - t), one pose at a time
    assert torch.allclose(local[2], (R[2].T @ (pts[0] - t[2]).T).T, atol=1e-6)


def test_a_model_that_sees_local_points_uses_them_and_asks_for_them() -> None:
    torch.manual_seed(0)
    net = mm.MachaGraspNet(_local_config()).eval()
    assert net.uses_local_points and not mm.MachaGraspNet(tiny_config()).uses_local_points
    inputs = _net_inputs([random_hand(9, 6, seed=12)], 40)
    t, R = torch.randn(5, 3) * 0.1, random_rotations(5)
    with torch.no_grad():
        morph = net.encode_hand(*inputs[:6])
        f_obj = net.encode_object(inputs[6])
        a = net.predict_amplitudes(morph, f_obj, t, R, inputs[6])  # one cloud shared by 5 poses
        moved = net.predict_amplitudes(morph, f_obj, t, R, inputs[6] + 0.05)  # same f_obj, surface moved
        per_pose = torch.stack(
            [net.predict_amplitudes(morph, f_obj, t[i : i + 1], R[i : i + 1], inputs[6])[0] for i in range(5)]
        )
    assert torch.allclose(a, per_pose, atol=1e-5)
    assert not torch.allclose(a, moved)  # the wrist-frame points reach the amplitudes
    with pytest.raises(ConfigError, match="wrist frame"):
        net.predict_amplitudes(morph, f_obj, t, R)


def test_the_nearest_local_points_are_the_surface_the_wrist_faces() -> None:
    from machagrasp.model._local import nearest_points

    torch.manual_seed(0)
    pts = torch.randn(2, 50, 3)
    near = nearest_points(pts, 5)
    d = pts.norm(dim=-1)
    for b in range(2):  # exactly the 5 smallest distances, nearest first
        assert torch.allclose(near[b].norm(dim=-1), d[b].sort().values[:5])
    # a model that picks the nearest points ignores the far side of the object and sees the near side
    cfg = _local_config(8)
    net = mm.MachaGraspNet(
        dataclasses.replace(cfg, amplitude=dataclasses.replace(cfg.amplitude, local_select="nearest"))
    ).eval()
    inputs = _net_inputs([random_hand(9, 6, seed=12)], 40)
    t, R = torch.zeros(1, 3), torch.eye(3)[None]
    cloud = torch.randn(1, 40, 3) * 0.05
    order = cloud.norm(dim=-1)[0].argsort()
    far, close = cloud.clone(), cloud.clone()
    far[0, order[-10:]] *= 1.5  # the 10 farthest points move farther: the 8 nearest are unchanged
    close[0, order[:4]] *= 0.5
    with torch.no_grad():
        morph, f_obj = net.encode_hand(*inputs[:6]), net.encode_object(inputs[6])
        a, a_far, a_close = (net.predict_amplitudes(morph, f_obj, t, R, c) for c in (cloud, far, close))
    assert torch.allclose(a, a_far) and not torch.allclose(a, a_close)
    with pytest.raises(ConfigError, match="local_select"):
        mm.AmplitudeConfig(local_select="random")  # type: ignore[arg-type]


def test_configs_from_before_the_local_points_load_as_they_were() -> None:
    data = mm.config_to_dict(tiny_config())
    for key in mm.AmplitudeConfig.NEW_FIELDS:
        del data["amplitude"][key]
    assert mm.config_from_dict(data) == tiny_config()
    data["amplitude"]["n_layers_typo"] = 3
    with pytest.raises(ConfigError, match="unknown keys"):
        mm.config_from_dict(data)


def test_clamp_to_limits() -> None:
    q = torch.tensor([[-2.0, 0.5, 3.0, 7.0]], requires_grad=True)
    lower, upper = torch.full((1, 4), -1.0), torch.full((1, 4), 1.0)
    mask = torch.tensor([[True, True, True, False]])
    out = mm.clamp_to_limits(q, lower, upper, mask)
    assert torch.equal(out, torch.tensor([[-1.0, 0.5, 1.0, 0.0]]))
    out.sum().backward()
    assert q.grad is not None and q.grad.tolist() == [[0.0, 1.0, 0.0, 0.0]]


def _forward_backward(cfg: mm.ModelConfig, hands, n_points: int) -> mm.MachaGraspNet:
    torch.manual_seed(0)
    net = mm.MachaGraspNet(cfg).train()
    inputs = _net_inputs(hands, n_points)
    q, a, E = net(*inputs)
    B, K, D = len(hands), cfg.morphology.n_eigengrasps, cfg.morphology.d_max
    assert q.shape == (B, D) and a.shape == (B, K) and E.shape == (B, K, D)
    dof_mask = mm.dof_mask_from_dof(inputs[5], D)
    loss = mm.eigengrasp_loss(E, torch.randn(B, K, D), dof_mask) + mm.kal_loss(
        q, torch.randn(B, D), torch.rand(B, D) + 0.5, dof_mask
    )
    loss.backward()
    assert bool(torch.isfinite(loss))
    grads = [p.grad for p in net.parameters()]
    assert all(g is None or bool(torch.isfinite(g).all()) for g in grads)
    assert sum(g is not None for g in grads) / len(grads) > 0.95
    return net


def test_cpu_preset_forward_backward() -> None:
    cfg = mm.ModelConfig.cpu()
    net = _forward_backward(cfg, [random_hand(10, 4, seed=13), random_hand(16, 12, seed=14)], 256)
    print(f"\ncpu preset: {n_params(net):,} parameters", {n: n_params(c) for n, c in net.named_children()})


def test_paper_preset_forward_backward() -> None:
    cfg = mm.ModelConfig.paper()
    assert cfg.pointnet.out_dim == 1024 and cfg.morphology.morph_dim == 512
    net = _forward_backward(cfg, [random_hand(22, 16, seed=15)], 128)
    print(f"\npaper preset: {n_params(net):,} parameters", {n: n_params(c) for n, c in net.named_children()})


def test_freeze_object_encoder() -> None:
    torch.manual_seed(0)
    net = mm.MachaGraspNet(tiny_config())
    net.freeze_object_encoder()
    net.train()
    assert not net.object_encoder.training and net.morphology_encoder.training
    q, _, _ = net(*_net_inputs([random_hand(6, 4, seed=16)], 40))
    q.sum().backward()
    assert all(p.grad is None for p in net.object_encoder.parameters())
    assert any(p.grad is not None for p in net.amplitude_predictor.parameters())
    net.freeze_object_encoder(False)
    net.train()
    assert net.object_encoder.training


# ---------------------------------------------------------------------------------------------------------
# configs
# ---------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("preset", ["paper", "cpu"])
def test_config_round_trip(preset: str) -> None:
    cfg = getattr(mm.ModelConfig, preset)()
    data = json.loads(json.dumps(mm.config_to_dict(cfg)))
    assert mm.config_from_dict(data) == cfg
    dec = mm.PointDecoderConfig.cpu()
    assert mm.config_from_dict(mm.config_to_dict(dec), mm.PointDecoderConfig) == dec


def test_config_errors() -> None:
    data = mm.config_to_dict(mm.ModelConfig.cpu())
    bad = json.loads(json.dumps(data))
    bad["morphology"]["extra"] = 1
    with pytest.raises(ConfigError, match="unknown keys"):
        mm.config_from_dict(bad)
    bad = json.loads(json.dumps(data))
    del bad["amplitude"]["d_model"]
    with pytest.raises(ConfigError, match="missing keys"):
        mm.config_from_dict(bad)
    bad = json.loads(json.dumps(data))
    bad["pointnet"]["sa1"]["n_centres"] = "128"
    with pytest.raises(ConfigError, match="must be int"):
        mm.config_from_dict(bad)
    with pytest.raises(ConfigError, match="divisible"):
        mm.EmbodimentTransformerConfig(d_model=10, n_heads=4)
    with pytest.raises(ConfigError):
        mm.SetAbstractionConfig(n_centres=4, radius=0.0, n_neighbours=2, mlp=(4,))


# ---------------------------------------------------------------------------------------------------------
# losses
# ---------------------------------------------------------------------------------------------------------


def test_losses_ignore_padding_and_kal_equals_mse() -> None:
    B, K, D = 3, 9, 24
    dof = torch.tensor([4, 12, 24])
    mask = mm.dof_mask_from_dof(dof, D)
    q_pred = torch.randn(B, D, requires_grad=True)
    q_true, w = torch.randn(B, D), torch.rand(B, D) + 0.5
    E_pred = torch.randn(B, K, D, requires_grad=True)
    E_true = torch.randn(B, K, D)
    kal = mm.kal_loss(q_pred, q_true, w, mask)
    eig = mm.eigengrasp_loss(E_pred, E_true, mask)
    # garbage (even NaN / inf) in padded entries changes nothing
    q_true2, w2, E_true2 = q_true.clone(), w.clone(), E_true.clone()
    q_true2[~mask] = float("nan")
    w2[~mask] = float("inf")
    E_true2[~(mask[:, None, :] & (torch.arange(K)[None, :, None] < dof[:, None, None]))] = float("nan")
    kal2 = mm.kal_loss(q_pred, q_true2, w2, mask)
    eig2 = mm.eigengrasp_loss(E_pred, E_true2, mask)
    assert torch.equal(kal, kal2) and torch.equal(eig, eig2)
    (kal2 + eig2).backward()
    assert q_pred.grad is not None and E_pred.grad is not None
    assert bool(torch.isfinite(q_pred.grad).all()) and bool(torch.isfinite(E_pred.grad).all())
    assert bool((q_pred.grad[~mask] == 0).all())
    # unit weights: KAL == MSE == explicit formula
    mse = mm.mse_loss(q_pred, q_true, mask)
    assert torch.allclose(mm.kal_loss(q_pred, q_true, torch.ones(B, D), mask), mse)
    ref = torch.stack(
        [((q_pred[b, :d] - q_true[b, :d]) ** 2).mean() for b, d in enumerate(dof.tolist())]
    ).mean()
    assert torch.allclose(mse, ref)
    ref_eig = torch.stack(
        [
            ((E_pred[b, : min(d, K), :d] - E_true[b, : min(d, K), :d]) ** 2).sum() / min(d, K)
            for b, d in enumerate(dof.tolist())
        ]
    ).mean()
    assert torch.allclose(eig, ref_eig)
    assert math.isfinite(float(eig.detach()))


def test_conditioned_token_projection_matches_reference() -> None:
    from machagrasp.model._amplitude import ConditionedTokenProjection

    torch.manual_seed(0)
    proj = ConditionedTokenProjection(6, 20, 8)
    with torch.no_grad():
        proj.norm.weight.uniform_(0.5, 1.5)
        proj.norm.bias.normal_()
    for Be, Bc in [(3, 3), (1, 4), (4, 1)]:
        e = torch.randn(Be, 5, 6)
        c = torch.randn(Bc, 20) * 3 + 10  # a large common offset
        assert torch.allclose(proj(e, c), proj.reference(e, c), atol=1e-4)
    e64 = torch.randn(2, 5, 6, dtype=torch.float64)
    c64 = torch.randn(2, 20, dtype=torch.float64)
    proj64 = proj.double()
    assert torch.allclose(proj64(e64, c64), proj64.reference(e64, c64), atol=1e-10)


def _hyp_config(h: int) -> mm.ModelConfig:
    cfg = tiny_config()
    return dataclasses.replace(cfg, amplitude=dataclasses.replace(cfg.amplitude, n_hypotheses=h))


def test_hypotheses_are_masked_per_hand_and_the_first_is_the_single_answer() -> None:
    torch.manual_seed(0)
    net = mm.MachaGraspNet(_hyp_config(4)).eval()
    inputs = _net_inputs([random_hand(7, 3, seed=8), random_hand(12, 10, seed=9)], 40)
    with torch.no_grad():
        morph = net.encode_hand(*inputs[:6])
        f_obj = net.encode_object(inputs[6])
        a = net.predict_hypotheses(morph, f_obj, inputs[7], inputs[8])
        first = net.predict_amplitudes(morph, f_obj, inputs[7], inputs[8])
    assert a.shape == (2, 4, 9) and net.n_hypotheses == 4
    assert torch.equal(a[:, 0], first)
    assert bool((a[0, :, 3:] == 0).all()) and bool((a[0, :, :3] != 0).all())
    assert not torch.allclose(a[:, 0], a[:, 1])  # distinct heads propose distinct amplitudes


def test_one_hypothesis_keeps_the_single_output_parameters() -> None:
    """A one-hypothesis network has exactly the parameter names and shapes of the paper's model, so every
    checkpoint made before hypotheses loads unchanged."""
    one = mm.MachaGraspNet(_hyp_config(1)).state_dict()
    many = mm.MachaGraspNet(_hyp_config(3)).state_dict()
    head = "amplitude_predictor.heads"
    assert one[f"{head}.w2"].shape == (9, 8) and one[f"{head}.b2"].shape == (9,)
    assert many[f"{head}.w2"].shape == (9, 8, 3) and many[f"{head}.b2"].shape == (9, 3)
    assert set(one) == set(many)


def test_winner_takes_all_is_zero_when_one_hypothesis_matches_the_label() -> None:
    q_true = torch.tensor([[0.3, -0.2, 0.0, 0.0]])
    mask = torch.tensor([[True, True, False, False]])
    hyps = torch.stack([q_true[0] + 0.5, q_true[0], q_true[0] - 0.3])[None].requires_grad_(True)  # (1, 3, 4)
    hyps.data[0, :, 2:] = 7.0  # padding changes nothing
    w = torch.ones(1, 4)
    errors = mm.articulation_errors(hyps, q_true, w, mask)
    assert errors.shape == (1, 3) and float(errors[0, 1].detach()) == 0.0
    loss = mm.winner_takes_all(errors, relax=0.0)
    assert float(loss.detach()) == 0.0
    loss.backward()
    assert hyps.grad is not None and float(hyps.grad.abs().sum()) == 0.0  # the winner is already exact
    wrong = mm.winner_takes_all(mm.articulation_errors(hyps.detach() + 0.1, q_true, w, mask), relax=0.0)
    assert float(wrong) == pytest.approx(0.01)  # the best is 0.1 off on both DoF
    relaxed = mm.winner_takes_all(errors.detach(), relax=0.5)
    assert float(relaxed) == pytest.approx(0.5 * float(errors.detach().mean()))
    # with one hypothesis it is KAL itself
    assert torch.allclose(
        mm.articulation_errors(hyps[:, :1], q_true, w, mask).mean(), mm.kal_loss(hyps[:, 0], q_true, w, mask)
    )
    with pytest.raises(ConfigError, match="relax"):
        mm.winner_takes_all(errors, relax=1.5)


def test_wta_moves_only_the_winner_toward_the_label() -> None:
    """One gradient step of pure winner-takes-all moves the nearest hypothesis toward the label and leaves
    the others where they are; relaxed, the others move a little too."""
    q_true = torch.tensor([[1.0, 1.0]])
    mask = torch.ones(1, 2, dtype=torch.bool)
    w = torch.ones(1, 2)
    for relax, others_move in ((0.0, False), (0.2, True)):
        hyps = torch.tensor([[[0.8, 0.9], [-1.0, 0.0], [3.0, 3.0]]], requires_grad=True)
        mm.winner_takes_all(mm.articulation_errors(hyps, q_true, w, mask), relax).backward()
        g = hyps.grad[0]
        assert float(g[0].abs().sum()) > 0 and bool((g[0] < 0).all())  # the winner moves up, toward 1
        assert (float(g[1:].abs().sum()) > 0) == others_move


def _naive_depth(code: int, size: np.ndarray, x: np.ndarray) -> float:
    """One point's signed depth inside one primitive, written plainly."""
    if code == 0:
        return float(min(size[i] / 2 - abs(x[i]) for i in range(3)))
    if code == 1:
        return float(min(size[1] - np.hypot(x[0], x[1]), size[0] / 2 - abs(x[2])))
    return float(size[0] - np.linalg.norm(x))


def test_primitive_depth_matches_a_naive_loop() -> None:
    rng = np.random.default_rng(0)
    code = torch.tensor([0, 1, 2, 1])
    size = torch.tensor(
        [[0.04, 0.02, 0.03], [0.05, 0.012, 0.0], [0.015, 0.0, 0.0], [0.03, 0.02, 0.0]], dtype=torch.float64
    )
    pts = torch.from_numpy(rng.normal(scale=0.02, size=(2, 4, 30, 3)))
    d = mm.primitive_depth(pts, code, size)
    assert d.shape == (2, 4, 30)
    for b in range(2):
        for k in range(4):
            for n in range(30):
                ref = _naive_depth(int(code[k]), size[k].numpy(), pts[b, k, n].numpy())
                assert abs(float(d[b, k, n]) - ref) < 1e-9


def _penetration_case(seed: int = 1):
    rng = np.random.default_rng(seed)
    B, L, N = 2, 3, 40
    code = torch.tensor([0, 1, 2])
    size = torch.tensor([[0.04, 0.03, 0.03], [0.05, 0.015, 0.0], [0.02, 0.0, 0.0]], dtype=torch.float64)
    T = torch.eye(4, dtype=torch.float64).repeat(B, L, 1, 1)
    T[..., :3, 3] = torch.from_numpy(rng.normal(scale=0.01, size=(B, L, 3)))
    pts = torch.from_numpy(rng.normal(scale=0.03, size=(B, N, 3)))
    contact = torch.tensor([[True, False, True], [False, True, True]])
    return T, code, size, pts, contact


def test_penetration_is_each_links_deepest_point_and_contact_its_gap() -> None:
    T, code, size, pts, contact = _penetration_case()
    pen, gap = mm.penetration_and_contact(T, code, size, pts, contact)
    for b in range(2):
        deepest = [
            max(
                _naive_depth(int(code[k]), size[k].numpy(), (pts[b, n] - T[b, k, :3, 3]).numpy())
                for n in range(40)
            )
            for k in range(3)
        ]
        assert float(pen[b]) == pytest.approx(sum(max(0.0, d) for d in deepest), abs=1e-8)  # sqrt smoothing
        assert float(gap[b]) == pytest.approx(
            sum(max(0.0, -d) for d, c in zip(deepest, contact[b]) if c), abs=1e-12
        )
    far = T.clone()
    far[..., :3, 3] += 10.0  # every link far from the object: no penetration
    assert float(mm.penetration_and_contact(far, code, size, pts)[0].abs().max()) == 0.0


def test_penetration_and_contact_gradients_pass_gradcheck() -> None:
    T, code, size, pts, contact = _penetration_case(2)
    t = T[..., :3, 3].clone().requires_grad_(True)

    def f(t: torch.Tensor) -> torch.Tensor:
        TT = T.clone()
        TT[..., :3, 3] = t
        pen, gap = mm.penetration_and_contact(TT, code, size, pts, contact)
        return pen + 0.5 * gap

    assert torch.autograd.gradcheck(f, (t,), eps=1e-7, atol=1e-5)
