"""Decode-time contact refinement: the pruned depth test against brute force, and what refine() does."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from machagrasp.hand import load_hand
from machagrasp.hand._types import BOX, CYLINDER, SPHERE
from machagrasp.objects import procedural
from machagrasp.refine import ContactRefiner, RefineConfig
from machagrasp.sim import HoldTester, propose_wrist_poses


def brute_force_depth(ref: ContactRefiner, q: torch.Tensor, pw: torch.Tensor) -> torch.Tensor:
    """Every point against every finger link, no pruning: the reference for ContactRefiner.depth."""
    poses = ref.kin.link_poses(q)[:, ref.link_index] @ ref.T_link_prim
    R, t = poses[..., :3, :3], poses[..., :3, 3]
    local = torch.einsum("blji,blnj->blni", R, pw[:, None] - t[:, :, None])  # (B, L, N, 3)
    depth = torch.full(local.shape[:3], -1.0)
    for li, (code, size) in enumerate(zip(ref.code.tolist(), ref.size)):
        x = local[:, li]
        if code == BOX:
            depth[:, li] = (size / 2 - x.abs()).min(dim=-1).values
        elif code == CYLINDER:
            depth[:, li] = torch.minimum(size[1] - x[..., :2].norm(dim=-1), size[0] / 2 - x[..., 2].abs())
        elif code == SPHERE:
            depth[:, li] = size[0] - x.norm(dim=-1)
    per_link = depth.max(dim=-1).values.clamp_min(0.0)
    out = torch.zeros(q.shape[0], ref.finger_dofs.shape[0])
    return out.scatter_reduce(1, ref.link_finger[None].expand(q.shape[0], -1), per_link, reduce="amax")


@pytest.mark.parametrize("clouds", ["rigid copies", "independent"])
@pytest.mark.parametrize("hand_name", ["shadowhand", "allegro", "barrett", "robotiq3f"])
def test_pruned_depth_equals_brute_force(hand_name, clouds):
    hand = load_hand(hand_name)
    ref = ContactRefiner(hand)
    g = torch.Generator().manual_seed(0)
    lo, hi = torch.tensor(hand.lower).float(), torch.tensor(hand.upper).float()
    q = lo + (hi - lo) * torch.rand(6, hand.dof, generator=g)
    # points spread over the hand's workspace so that many lie inside links
    centre = torch.tensor([0.0, 0.0, 0.08])
    if clouds == "independent":
        pw = (torch.rand(6, 3000, 3, generator=g) - 0.5) * 0.25 + centre
    else:  # one cloud seen from six wrist poses (what refine() passes): rotated about the centre
        base = (torch.rand(3000, 3, generator=g) - 0.5) * 0.25
        R = torch.linalg.qr(torch.randn(6, 3, 3, generator=g)).Q
        pw = torch.einsum("bij,nj->bni", R, base) + centre
    fast, slow = ref.depth(q, pw), brute_force_depth(ref, q, pw)
    assert (slow > 0).any(), "the test points should touch some fingers"
    torch.testing.assert_close(fast, slow, atol=1e-6, rtol=0)


@pytest.fixture(scope="module")
def allegro_on_sphere():
    hand, obj = load_hand("allegro"), procedural.generate("sphere", 3)
    tester = HoldTester(hand, obj)
    pts, nrm = obj.sample_surface(2048, seed=0)
    props = propose_wrist_poses(tester.scene, pts, nrm, 8, np.random.default_rng(0))
    return hand, obj, props


def _pw(T: np.ndarray, pts: np.ndarray) -> torch.Tensor:
    Tt = torch.as_tensor(T, dtype=torch.float32).reshape(-1, 4, 4)
    P = torch.as_tensor(pts, dtype=torch.float32)
    return torch.einsum("bji,bnj->bni", Tt[:, :3, :3], P[None] - Tt[:, None, :3, 3])


def test_refine_moves_fingers_into_the_depth_band(allegro_on_sphere):
    hand, obj, props = allegro_on_sphere
    pts = obj.sample_surface(4096, seed=1)[0]
    cfg = RefineConfig(min_depth=0.0, tolerance=0.002, max_close=1.0)
    ref = ContactRefiner(hand, cfg)
    T = props.T_object_wrist
    closed = np.clip(
        hand.upper * (hand.closing_direction > 0) + hand.lower * (hand.closing_direction < 0),
        hand.lower,
        hand.upper,
    )
    q_closed = np.where(hand.closing_direction != 0, closed, props.q_open)  # flex joints fully closed
    for start in (props.q_open, q_closed):
        q = ref.refine(start, T, pts)
        assert np.all(q >= hand.lower - 1e-9) and np.all(q <= hand.upper + 1e-9)
        spread = hand.closing_direction == 0
        np.testing.assert_allclose(q[:, spread], start[:, spread])  # spread and wrist joints never move
        depth = ref.depth(torch.as_tensor(q, dtype=torch.float32), _pw(T, pts)).numpy()
        before = ref.depth(torch.as_tensor(start, dtype=torch.float32), _pw(T, pts)).numpy()
        # no finger is left deeper than the tolerance (bisection resolution: a quarter-millimetre)
        assert depth.max() <= cfg.tolerance + 2.5e-4
        if start is q_closed:
            assert before.max() > 0.01  # the closed hand cut deep into the sphere ...
            assert np.all(((q - start) * hand.closing_direction)[:, ~spread] <= 1e-9)  # ... so it only opened
    # starting open, fingers close: the refined hand touches the object with more fingers than the open one
    q = ref.refine(props.q_open, T, pts)
    touching = (ref.depth(torch.as_tensor(q, dtype=torch.float32), _pw(T, pts)) > 0).sum()
    touching_open = (ref.depth(torch.as_tensor(props.q_open, dtype=torch.float32), _pw(T, pts)) > 0).sum()
    assert touching > touching_open


def test_refine_close_budget(allegro_on_sphere):
    hand, obj, props = allegro_on_sphere
    pts = obj.sample_surface(4096, seed=1)[0]
    far = props.T_object_wrist.copy()
    far[:, :3, 3] *= 10.0  # the object is out of reach: fingers close by exactly the budget, no further
    ref = ContactRefiner(hand, RefineConfig(max_close=0.25))
    q = ref.refine(props.q_open, far, pts)
    span = (hand.upper - hand.lower) * hand.closing_direction
    moved = (q - props.q_open) * np.sign(span)
    flex = hand.closing_direction != 0
    room = np.abs(np.clip(props.q_open + 0.25 * span, hand.lower, hand.upper) - props.q_open)
    np.testing.assert_allclose(moved[:, flex], room[:, flex], atol=1e-5)


def test_refine_is_per_grasp(allegro_on_sphere):
    """Batching (and its chunking) does not change any grasp's result: fingers and grasps are independent."""
    hand, obj, props = allegro_on_sphere
    pts = obj.sample_surface(4096, seed=1)[0]
    ref = ContactRefiner(hand)
    rng = np.random.default_rng(0)
    k = rng.integers(0, len(props.T_object_wrist), 40)  # more than one chunk
    span = (hand.upper - hand.lower) * hand.closing_direction
    q0 = np.clip(props.q_open[k] + rng.uniform(0.1, 0.6, (40, 1)) * span, hand.lower, hand.upper)
    batched = ref.refine(q0, props.T_object_wrist[k], pts)
    one_by_one = np.concatenate(
        [ref.refine(q0[i : i + 1], props.T_object_wrist[k[i]], pts) for i in range(40)]
    )
    np.testing.assert_allclose(batched, one_by_one, atol=1e-6)
    assert np.abs(batched - q0).max() > 0.01  # it did move fingers
