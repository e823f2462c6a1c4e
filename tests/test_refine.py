"""Decode-time contact refinement: the fast implementation against the plain algorithm (kept here as a
reference), the pruned depth against brute force, empty inputs, and what refine() does."""

from __future__ import annotations

import functools

import numpy as np
import pytest
import torch

from machagrasp.hand import HandConfig, HandModel, load_hand, load_hand_from_string
from machagrasp.hand._types import BOX, CYLINDER, SPHERE
from machagrasp.hand.procedural import generate_hand
from machagrasp.objects import procedural
from machagrasp.refine import ContactRefiner, ObjectCloud, RefineConfig, object_cloud
from machagrasp.sim import HoldTester, propose_wrist_poses


@pytest.fixture(autouse=True, scope="module")
def one_thread():
    """The references' all-pairs distances run many times faster on one thread than on two busy cores."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


HANDS = ("shadowhand", "allegro", "barrett", "robotiq3f")
OBJECTS = {  # two procedural objects per hand, (family, seed)
    "shadowhand": (("sphere", 3), ("mug", 2)),
    "allegro": (("box", 5), ("cylinder", 1)),
    "barrett": (("bottle", 4), ("ellipsoid", 2)),
    "robotiq3f": (("capsule", 6), ("torus", 1)),
}


# -----------------------------------------------------------------------------------------------------
# the reference: the refinement's plain algorithm, as first written (torch, pytorch-kinematics, float64)
# -----------------------------------------------------------------------------------------------------
class ReferenceRefiner:
    """The slow reference for :class:`ContactRefiner`: the same walk, written plainly and sharing no code
    with it. Every iteration moves the whole cloud into each grasp's wrist frame, runs pytorch-kinematics
    FK, picks the points inside each primitive's bounding sphere (all-pairs distances) and tests them in
    the primitive's frame; all in float64."""

    def __init__(self, hand: HandModel, cfg: RefineConfig) -> None:
        self.hand, self.cfg = hand, cfg
        self.kin = hand.kinematics(torch.float64)
        parent = {j.child: j for j in hand.joints}
        finger_of_link = {}
        for f, tip in enumerate(hand.fingertips):
            node = tip
            while node != hand.palm_link and node in parent:
                finger_of_link[node] = f
                node = parent[node].parent
        rows = [
            (i, finger_of_link[lk.name], lk.primitive)
            for i, lk in enumerate(hand.links)
            if lk.primitive.code in (BOX, CYLINDER, SPHERE) and lk.name in finger_of_link
        ]
        self.link_index = torch.tensor([r[0] for r in rows], dtype=torch.long)
        self.link_finger = torch.tensor([r[1] for r in rows], dtype=torch.long)
        self.T_link_prim = torch.tensor(np.stack([r[2].T_link_prim for r in rows]), dtype=torch.float64)
        self.code = [r[2].code for r in rows]
        self.size = torch.tensor(np.stack([r[2].size for r in rows]), dtype=torch.float64)
        radius = [_bounding_radius(r[2].code, np.asarray(r[2].size)) for r in rows]
        self.radius = torch.tensor(radius, dtype=torch.float64)
        self.finger_dofs = torch.zeros(len(hand.fingertips), hand.dof, dtype=torch.float64)
        for f, dofs in enumerate(hand.finger_dofs):
            for d in dofs:
                if hand.closing_direction[d] != 0:
                    self.finger_dofs[f, d] = 1.0
        self.span = torch.tensor((hand.upper - hand.lower) * hand.closing_direction)
        self.lower, self.upper = torch.tensor(hand.lower), torch.tensor(hand.upper)

    def depth(self, q: torch.Tensor, pw: torch.Tensor) -> torch.Tensor:
        """(B, D) q, (B, N, 3) points in the wrist frames -> (B, n_fingers) deepest penetration (m)."""
        B, L = q.shape[0], len(self.code)
        T = self.kin.link_poses(q)[:, self.link_index] @ self.T_link_prim  # (B, L, 4, 4)
        R, t = T[..., :3, :3], T[..., :3, 3]
        near = torch.cdist(t, pw) < self.radius[None, :, None] + 1e-6  # (B, L, N)
        b, lk, n = near.nonzero(as_tuple=True)
        local = torch.einsum("kji,kj->ki", R[b, lk], pw[b, n] - t[b, lk])  # R^T (p - t)
        d = torch.stack([self._inside(c, s, local) for c, s in zip(self.code, self.size)], 1)
        d = d.gather(1, lk[:, None])[:, 0].clamp_min(0.0)
        per_link = torch.zeros(B * L, dtype=torch.float64).scatter_reduce(0, b * L + lk, d, reduce="amax")
        out = torch.zeros(B, len(self.finger_dofs), dtype=torch.float64)
        index = self.link_finger[None].expand(B, -1)
        return out.scatter_reduce(1, index, per_link.view(B, L), reduce="amax")

    def link_depth(self, q: torch.Tensor, pw: torch.Tensor) -> torch.Tensor:
        """(B, D) q, (B, N, 3) points in the wrist frames -> (B, L) deepest penetration (m) per tested link."""
        B, L = q.shape[0], len(self.code)
        T = self.kin.link_poses(q)[:, self.link_index] @ self.T_link_prim
        R, t = T[..., :3, :3], T[..., :3, 3]
        near = torch.cdist(t, pw) < self.radius[None, :, None] + 1e-6
        b, lk, n = near.nonzero(as_tuple=True)
        local = torch.einsum("kji,kj->ki", R[b, lk], pw[b, n] - t[b, lk])
        d = torch.stack([self._inside(c, s, local) for c, s in zip(self.code, self.size)], 1)
        d = d.gather(1, lk[:, None])[:, 0].clamp_min(0.0)
        return (
            torch.zeros(B * L, dtype=torch.float64).scatter_reduce(0, b * L + lk, d, reduce="amax").view(B, L)
        )

    def moved_by(self) -> torch.Tensor:
        """(L, D) 1 where a flex DoF moves a tested link, found by turning each DoF (finite differences)."""
        q = torch.as_tensor(self.hand.mid_q, dtype=torch.float64)[None]
        base = self.kin.link_poses(q)[0, self.link_index]
        out = torch.zeros(len(self.code), self.hand.dof, dtype=torch.float64)
        for d in np.flatnonzero(self.hand.closing_direction != 0):
            dq = q.clone()
            dq[0, d] += 1e-3
            moved = (self.kin.link_poses(dq)[0, self.link_index] - base).abs().amax(dim=(-1, -2)) > 1e-9
            out[moved, d] = 1.0
        return out

    @torch.no_grad()
    def curl(self, q: np.ndarray, T_object_wrist: np.ndarray, points: np.ndarray) -> np.ndarray:
        """The per-joint refinement: each flex joint decides on the deepest of the links it moves."""
        cfg = self.cfg
        qt = torch.as_tensor(q, dtype=torch.float64).clone()
        q0 = qt.clone()
        T = torch.as_tensor(T_object_wrist, dtype=torch.float64)
        P = torch.as_tensor(points, dtype=torch.float64)
        pw = torch.einsum("bji,bnj->bni", T[:, :3, :3], P[None] - T[:, None, :3, 3])
        moved_by = self.moved_by()
        flex = moved_by.any(dim=0)
        B, D = qt.shape
        step = torch.full((B, D), cfg.step, dtype=torch.float64)
        last = torch.zeros(B, D, dtype=torch.float64)
        budget = torch.where(flex, cfg.max_close, 0.0).expand(B, D).clone()
        for _ in range(cfg.max_iters):
            link = self.link_depth(qt, pw)  # every link, every iteration
            depth = (link[:, :, None] * moved_by[None]).amax(dim=1)
            move = torch.zeros(B, D, dtype=torch.float64)
            move[depth > cfg.tolerance] = -1.0
            move[(depth <= cfg.min_depth) & (budget > 1e-6)] = 1.0
            move[:, ~flex] = 0.0
            if not move.any():
                break
            turned = (move != 0) & (last != 0) & (move != last)
            step = torch.where(turned, step / 2, step)
            amount = move * step
            budget = budget - amount.clamp_min(0.0)
            qt = torch.maximum(torch.minimum(qt + amount * self.span, self.upper), self.lower)
            last = torch.where(move != 0, move, last)
        limit = q0 + cfg.max_close * self.span.abs() * torch.sign(self.span)
        qt = torch.where((qt - limit) * torch.sign(self.span) > 0, limit, qt)
        return np.clip(qt.numpy(), self.hand.lower, self.hand.upper)

    @staticmethod
    def _inside(code: int, size: torch.Tensor, x: torch.Tensor) -> torch.Tensor:
        """(K, 3) points in a primitive's frame -> (K,) signed depth inside it."""
        if code == BOX:
            return (size / 2 - x.abs()).min(dim=-1).values
        if code == CYLINDER:
            return torch.minimum(size[1] - x[:, :2].norm(dim=-1), size[0] / 2 - x[:, 2].abs())
        return size[0] - x.norm(dim=-1)

    @torch.no_grad()
    def refine(self, q: np.ndarray, T_object_wrist: np.ndarray, points: np.ndarray) -> np.ndarray:
        """(B, D) q, (B, 4, 4) wrist poses, (N, 3) points (object frame) -> refined (B, D) q."""
        cfg = self.cfg
        qt = torch.as_tensor(q, dtype=torch.float64).clone()
        q0 = qt.clone()
        T = torch.as_tensor(T_object_wrist, dtype=torch.float64)
        P = torch.as_tensor(points, dtype=torch.float64)
        pw = torch.einsum("bji,bnj->bni", T[:, :3, :3], P[None] - T[:, None, :3, 3])  # (B, N, 3)
        B, n_f = qt.shape[0], len(self.finger_dofs)
        step = torch.full((B, n_f), cfg.step, dtype=torch.float64)
        last = torch.zeros(B, n_f, dtype=torch.float64)
        budget = torch.full((B, n_f), cfg.max_close, dtype=torch.float64)
        depth = self.depth(qt, pw)
        amount = torch.zeros(B, n_f, dtype=torch.float64)
        for it in range(cfg.max_iters):
            if it:  # only fingers whose joints just moved are re-tested
                changed = ((amount @ self.finger_dofs) != 0).double() @ self.finger_dofs.T > 0
                rows = changed.any(dim=1)
                depth[rows] = torch.where(changed[rows], self.depth(qt[rows], pw[rows]), depth[rows])
            move = torch.zeros(B, n_f, dtype=torch.float64)
            move[depth > cfg.tolerance] = -1.0
            if cfg.close:
                move[(depth <= cfg.min_depth) & (budget > 1e-6)] = 1.0
            if not move.any():
                break
            turned = (move != 0) & (last != 0) & (move != last)
            step = torch.where(turned, step / 2, step)
            amount = move * step
            budget = budget - amount.clamp_min(0.0)
            qt = torch.maximum(
                torch.minimum(qt + (amount @ self.finger_dofs) * self.span, self.upper), self.lower
            )
            last = torch.where(move != 0, move, last)
        limit = q0 + cfg.max_close * self.span.abs() * torch.sign(self.span)
        qt = torch.where((qt - limit) * torch.sign(self.span) > 0, limit, qt)
        return np.clip(qt.numpy(), self.hand.lower, self.hand.upper)


def _bounding_radius(code: int, size: np.ndarray) -> float:
    if code == BOX:
        return float(np.linalg.norm(size / 2))
    if code == CYLINDER:
        return float(np.hypot(size[0] / 2, size[1]))
    return float(size[0])


# -----------------------------------------------------------------------------------------------------
# the fixed set
# -----------------------------------------------------------------------------------------------------
@functools.cache
def _scene(hand_name: str, family: str, seed: int) -> tuple[HandModel, np.ndarray, np.ndarray, np.ndarray]:
    """(hand, (4096, 3) refinement cloud, (P, 4, 4) collision-free wrist proposals, (P, D) their open
    pre-shapes) for one hand and procedural object."""
    hand, obj = load_hand(hand_name), procedural.generate(family, seed)
    pts, nrm = obj.sample_surface(2048, seed=0)
    props = propose_wrist_poses(HoldTester(hand, obj).scene, pts, nrm, 12, np.random.default_rng(seed))
    assert len(props.T_object_wrist) >= 4
    return hand, obj.sample_surface(4096, seed=1)[0], props.T_object_wrist, props.q_open


def _grasps(hand: HandModel, T: np.ndarray, q_open: np.ndarray, batch: int, seed: int):
    """(batch, D) q and (batch, 4, 4) wrist poses: mid-range plus noise (a network's typical error, so
    fingers both cut into and miss the object), the proposals' open pre-shape for every third grasp, and
    every fourth wrist pushed 1-2 cm along its approach into the object."""
    rng = np.random.default_rng(seed)
    k = rng.integers(0, len(T), batch)
    q = hand.mid_q + rng.normal(0.0, 0.15, (batch, hand.dof)) * (hand.upper - hand.lower)
    q[::3] = q_open[k[::3]]
    Tb = T[k].copy()
    Tb[::4, :3, 3] += (Tb[::4, :3, :3] @ hand.approach_axis) * rng.uniform(0.01, 0.02, (len(Tb[::4]), 1))
    return np.clip(q, hand.lower, hand.upper), Tb


CASES = [
    pytest.param(h, obj, batch, id=f"{h}-{obj[0]}{obj[1]}-B{batch}")
    for h in HANDS
    for obj in OBJECTS[h]
    for batch in (1, 7, 64)
]


@pytest.mark.parametrize("hand_name,obj,batch", CASES)
def test_fast_refinement_equals_the_reference(hand_name, obj, batch):
    """The shipped refinement returns the plain algorithm's q (float64) on realistic grasps."""
    hand, pts, T, q_open = _scene(hand_name, *obj)
    q, Tb = _grasps(hand, T, q_open, batch, seed=batch)
    cfg = RefineConfig(min_depth=0.001, tolerance=0.003)  # a calibrated band (1-3 mm)
    fast = ContactRefiner(hand, cfg).refine(q, Tb, pts)
    slow = ReferenceRefiner(hand, cfg).refine(q, Tb, pts)
    np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-9)
    assert np.abs(fast - q).max() > 0.01, "the set should move fingers"


@pytest.mark.parametrize("seed,layout", [(1, "jaw"), (2, "jaw"), (3, None), (4, None), (5, "opposed")])
def test_fast_refinement_equals_the_reference_on_procedural_hands(seed, layout):
    """Kinematics the bundled hands lack: prismatic jaws, mimic couplings with offsets, wrist mounts.
    The object: a 4 cm sphere's surface at the hand's grasp centre, seen from random wrist rotations."""
    ph = generate_hand(seed, layout=layout)
    hand = load_hand_from_string(ph.urdf, source=f"{ph.name}.urdf")
    g = np.random.default_rng(seed)
    pts = g.normal(size=(2048, 3))
    pts *= 0.04 / np.linalg.norm(pts, axis=1, keepdims=True)
    T = np.tile(np.eye(4), (16, 1, 1))
    R = np.linalg.qr(g.normal(size=(16, 3, 3)))[0]
    T[:, :3, :3] = R * np.sign(np.linalg.det(R))[:, None, None]  # proper rotations (det(-R) = -det(R))
    T[:, :3, 3] = -np.einsum("bij,j->bi", T[:, :3, :3], hand.grasp_centre)  # grasp centre at the origin
    q = np.clip(
        hand.mid_q + g.normal(0.0, 0.2, (16, hand.dof)) * (hand.upper - hand.lower), hand.lower, hand.upper
    )
    cfg = RefineConfig(min_depth=0.001, tolerance=0.003)
    fast = ContactRefiner(hand, cfg).refine(q, T, pts)
    np.testing.assert_allclose(fast, ReferenceRefiner(hand, cfg).refine(q, T, pts), rtol=0, atol=1e-9)
    assert np.abs(fast - q).max() > 0.001
    np.testing.assert_allclose(
        ContactRefiner(hand).depth(q, T, pts), brute_force_depth(hand, q, T, pts), rtol=0, atol=1e-12
    )


@pytest.mark.parametrize("hand_name", ["allegro", "shadowhand"])
def test_fast_refinement_equals_the_reference_for_other_configs(hand_name):
    """The default config (close until touching, 2 mm), a wide closing budget and opening only."""
    hand, pts, T, q_open = _scene(hand_name, *OBJECTS[hand_name][0])
    q, Tb = _grasps(hand, T, q_open, 20, seed=7)
    for cfg in (RefineConfig(), RefineConfig(max_close=1.0, min_depth=0.0005), RefineConfig(close=False)):
        fast = ContactRefiner(hand, cfg).refine(q, Tb, pts)
        np.testing.assert_allclose(fast, ReferenceRefiner(hand, cfg).refine(q, Tb, pts), rtol=0, atol=1e-9)


@pytest.mark.parametrize("hand_name", HANDS)
@pytest.mark.parametrize("batch", [1, 24])
def test_curl_decode_equals_the_per_joint_reference(hand_name, batch):
    """The curl decode (every flex joint decided on the links it moves) returns the plain per-joint
    algorithm's q, whose link-to-joint map comes from turning each joint rather than walking the tree."""
    hand, pts, T, q_open = _scene(hand_name, *OBJECTS[hand_name][0])
    q, Tb = _grasps(hand, T, q_open, batch, seed=batch + 3)
    cfg = RefineConfig(min_depth=0.001, tolerance=0.003, max_close=1.0, per_joint=True)
    fast = ContactRefiner(hand, cfg).refine(q, Tb, pts)
    np.testing.assert_allclose(fast, ReferenceRefiner(hand, cfg).curl(q, Tb, pts), rtol=0, atol=1e-9)
    finger_cfg = RefineConfig(min_depth=0.001, tolerance=0.003, max_close=1.0)
    finger = ContactRefiner(hand, finger_cfg).refine(q, Tb, pts)
    assert np.abs(fast - q).max() > 0.01 and (batch == 1 or np.abs(fast - finger).max() > 1e-3)


@pytest.mark.parametrize("hand_name", HANDS)
def test_which_joints_move_a_link_matches_turning_each_joint(hand_name):
    """The curl decode's link-to-joint map (a walk up the tree, mimic followers as their leader) is the set
    of flex joints whose turn moves the link; every proximal finger link is moved by fewer joints than the
    fingertip, so a proximal touch leaves distal joints free."""
    hand = load_hand(hand_name)
    moved = ContactRefiner(hand).link_moved_by
    np.testing.assert_array_equal(moved, ReferenceRefiner(hand, RefineConfig()).moved_by().numpy())
    for f in range(len(hand.fingertips)):
        rows = moved[ContactRefiner(hand).link_finger == f]
        if len(rows) > 1:
            assert rows.sum(axis=1).min() < rows.sum(axis=1).max()


def test_a_depth_next_to_a_threshold_is_decided_in_float64():
    """Thresholds 1e-12 m either side of a finger's starting depth: far beyond float64's disagreements
    (~1e-17 m), far within float32's error (~1e-8 m), so float32 guesses the side wrong about half the
    time and the float64 recheck must decide. Every result stays the reference's."""
    hand, pts, T, q_open = _scene("allegro", *OBJECTS["allegro"][0])
    q, Tb = _grasps(hand, T, q_open, 32, seed=3)
    depth = ContactRefiner(hand).depth(q, Tb, pts)
    grasp, finger = np.nonzero((depth > 0.001) & (depth < 0.01))
    assert len(grasp) >= 4, "fingers should start inside the object"
    for i, f in zip(grasp[:4], finger[:4]):
        args = (q[i][None], Tb[i][None], pts)
        for side in (-1e-12, 1e-12):
            d = float(depth[i, f]) + side
            for cfg in (
                RefineConfig(min_depth=0.0005, tolerance=d),
                RefineConfig(min_depth=d, tolerance=d + 0.002),
            ):
                fast, slow = (
                    ContactRefiner(hand, cfg).refine(*args),
                    ReferenceRefiner(hand, cfg).refine(*args),
                )
                np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-9)


# -----------------------------------------------------------------------------------------------------
# the depth test
# -----------------------------------------------------------------------------------------------------
def brute_force_depth(hand: HandModel, q: np.ndarray, T: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Every point against every finger link, no pruning (float64): the reference for
    ContactRefiner.depth."""
    ref = ReferenceRefiner(hand, RefineConfig())
    poses = ref.kin.link_poses(torch.as_tensor(q))[:, ref.link_index] @ ref.T_link_prim
    Tt, P = torch.as_tensor(T), torch.as_tensor(points, dtype=torch.float64)
    pw = torch.einsum("bji,bnj->bni", Tt[:, :3, :3], P[None] - Tt[:, None, :3, 3])
    R, t = poses[..., :3, :3], poses[..., :3, 3]
    local = torch.einsum("blji,blnj->blni", R, pw[:, None] - t[:, :, None])  # (B, L, N, 3)
    per_link = torch.stack(
        [
            ref._inside(c, s, local[:, i].reshape(-1, 3)).view(len(q), -1).amax(dim=1)
            for i, (c, s) in enumerate(zip(ref.code, ref.size))
        ],
        dim=1,
    ).clamp_min(0.0)  # (B, L)
    out = torch.zeros(len(q), len(ref.finger_dofs), dtype=torch.float64)
    return out.scatter_reduce(1, ref.link_finger[None].expand(len(q), -1), per_link, reduce="amax").numpy()


@pytest.mark.parametrize("clouds", ["object", "random points"])
@pytest.mark.parametrize("hand_name", HANDS)
def test_pruned_depth_equals_brute_force(hand_name, clouds):
    g = np.random.default_rng(0)
    hand = load_hand(hand_name)
    q = hand.lower + (hand.upper - hand.lower) * g.random((6, hand.dof))
    R = np.linalg.qr(g.normal(size=(6, 3, 3)))[0]
    T = np.tile(np.eye(4), (6, 1, 1))
    T[:, :3, :3] = R
    if clouds == "random points":  # spread over the hand's workspace, so that many lie inside links
        pts = (g.random((3000, 3)) - 0.5) * 0.25
        T[:, :3, 3] = -np.einsum("bij,j->bi", R, [0.0, 0.0, 0.08])  # the workspace centre at the origin
    else:
        hand, pts, Tp, q_open = _scene(hand_name, *OBJECTS[hand_name][0])
        q, T = _grasps(hand, Tp, q_open, 6, seed=1)
    fast, slow = ContactRefiner(hand).depth(q, T, pts), brute_force_depth(hand, q, T, pts)
    assert (slow > 0.001).any(), "the test points should cut into some fingers"
    np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-12)


def test_object_cloud_holds_every_point_and_is_cached():
    pts = procedural.generate("mug", 1).sample_surface(1000, seed=1)[0]  # not a multiple of a node
    cloud = object_cloud(pts)
    stored = cloud.exact.points[:, :3].transpose(0, 2, 1).reshape(-1, 3)
    assert {tuple(p) for p in stored} == {tuple(p) for p in pts.astype(np.float64)}
    for level in (cloud.exact.levels[-1], cloud.exact.shortcut):  # each leaf's sphere holds its points
        centres = level.centres[:, :3].transpose(0, 2, 1).reshape(-1, 3)
        radius = np.sqrt(level.reach2.reshape(-1)) - cloud.exact.slack
        leaves = cloud.exact.points[:, :3].transpose(0, 2, 1)  # (C, LEAF, 3)
        assert np.all(np.linalg.norm(leaves - centres[:, None], axis=-1) <= radius[:, None] + 1e-12)
    assert object_cloud(pts.copy()) is cloud and object_cloud(cloud) is cloud
    assert object_cloud(pts[::-1].copy()) is not cloud


# -----------------------------------------------------------------------------------------------------
# empty inputs
# -----------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("hand_name", HANDS)
def test_empty_inputs_return_q_unchanged(hand_name):
    hand, pts, T, q_open = _scene(hand_name, *OBJECTS[hand_name][0])
    ref = ContactRefiner(hand)
    empty = ref.refine(np.zeros((0, hand.dof)), np.zeros((0, 4, 4)), pts)  # an empty batch
    assert empty.shape == (0, hand.dof)
    np.testing.assert_array_equal(ref.refine(q_open, T, np.zeros((0, 3))), q_open)  # an empty cloud
    assert np.all(ref.depth(q_open, T, np.zeros((0, 3))) == 0)
    rigid = load_hand(hand_name, config=HandConfig(closing={n: 0 for n in hand.dof_names}))
    q = np.clip(q_open + 0.1, rigid.lower, rigid.upper)
    np.testing.assert_array_equal(ContactRefiner(rigid).refine(q, T, pts), q)  # no finger has flex joints


# -----------------------------------------------------------------------------------------------------
# what refine() does
# -----------------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def allegro_on_sphere():
    hand, obj = load_hand("allegro"), procedural.generate("sphere", 3)
    tester = HoldTester(hand, obj)
    pts, nrm = obj.sample_surface(2048, seed=0)
    props = propose_wrist_poses(tester.scene, pts, nrm, 8, np.random.default_rng(0))
    return hand, obj, props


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
        depth, before = ref.depth(q, T, pts), ref.depth(start, T, pts)
        # no finger is left deeper than the tolerance (bisection resolution: a quarter-millimetre)
        assert depth.max() <= cfg.tolerance + 2.5e-4
        if start is q_closed:
            assert before.max() > 0.01  # the closed hand cut deep into the sphere ...
            assert np.all(((q - start) * hand.closing_direction)[:, ~spread] <= 1e-9)  # ... so it only opened
    # starting open, fingers close: the refined hand touches the object with more fingers than the open one
    q = ref.refine(props.q_open, T, pts)
    assert (ref.depth(q, T, pts) > 0).sum() > (ref.depth(props.q_open, T, pts) > 0).sum()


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
    np.testing.assert_allclose(moved[:, flex], room[:, flex], atol=1e-9)


def test_refine_is_per_grasp(allegro_on_sphere):
    """Batching (and its chunking) does not change any grasp's result: fingers and grasps are independent."""
    hand, obj, props = allegro_on_sphere
    pts = obj.sample_surface(4096, seed=1)[0]
    ref = ContactRefiner(hand)
    rng = np.random.default_rng(0)
    k = rng.integers(0, len(props.T_object_wrist), 300)  # more than one chunk
    span = (hand.upper - hand.lower) * hand.closing_direction
    q0 = np.clip(props.q_open[k] + rng.uniform(0.1, 0.6, (300, 1)) * span, hand.lower, hand.upper)
    batched = ref.refine(q0, props.T_object_wrist[k], pts)
    one_by_one = np.concatenate(
        [ref.refine(q0[i : i + 1], props.T_object_wrist[k[i]], pts) for i in range(0, 300, 7)]
    )
    np.testing.assert_allclose(batched[::7], one_by_one, rtol=0, atol=1e-12)
    assert np.abs(batched - q0).max() > 0.01  # it did move fingers


def test_refine_accepts_a_prebuilt_cloud(allegro_on_sphere):
    hand, obj, props = allegro_on_sphere
    pts = obj.sample_surface(4096, seed=1)[0]
    ref = ContactRefiner(hand)
    cloud = ObjectCloud.build(pts)
    np.testing.assert_array_equal(
        ref.refine(props.q_open, props.T_object_wrist, cloud),
        ref.refine(props.q_open, props.T_object_wrist, pts),
    )


def test_predict_refines_with_the_cached_cloud(allegro_on_sphere):
    """MachaGrasp.predict's refinement is ContactRefiner.refine on the object's dense cloud, indexed once
    per object: a second call and contact_refine reuse it."""
    from machagrasp.predict import REFINE_POINTS, DecodeMode, MachaGrasp

    hand, obj, props = allegro_on_sphere
    T = props.T_object_wrist
    model = MachaGrasp.untrained()
    mode = DecodeMode(refine=True, min_depth=0.001, tolerance=0.003)
    model.use_decode(DecodeMode())
    q_net = model.predict(hand, obj, T).q
    model.use_decode(mode)
    q = model.predict(hand, obj, T).q
    cfg = RefineConfig(min_depth=mode.min_depth, tolerance=mode.tolerance, max_close=mode.max_close)
    expected = ContactRefiner(hand, cfg).refine(q_net, T, obj.sample_surface(REFINE_POINTS, seed=1)[0])
    np.testing.assert_array_equal(q, expected)
    assert np.abs(q - q_net).max() > 0.01
    (cloud,) = model._clouds.values()
    np.testing.assert_array_equal(model.predict(hand, obj, T).q, q)
    assert model._clouds[obj.object_id] is cloud
    np.testing.assert_array_equal(model.contact_refine(hand, obj, T, q_net), expected)
    assert len(model._clouds) == 1


@pytest.mark.parametrize("hand_name", ["allegro", "shadowhand"])
def test_contacts_agree_with_the_refinements_depth(hand_name):
    """Each finger's deepest contact is the refinement's depth of that finger; a contact's point is an
    object point, with its own normal, and lies within the reach of the link."""
    hand, pts, T, q_open = _scene(hand_name, *OBJECTS[hand_name][0])
    q, Tb = _grasps(hand, T, q_open, 12, seed=5)
    normals = pts / np.linalg.norm(pts, axis=1, keepdims=True)  # any unit vectors: they are only carried
    ref = ContactRefiner(hand)
    c = ref.contacts(q, Tb, pts, normals, reach=0.003)
    per_finger = np.zeros((len(q), len(hand.fingertips)))
    np.maximum.at(per_finger, (slice(None), c.link_finger), np.where(c.touching, np.maximum(c.depth, 0), 0))
    np.testing.assert_allclose(per_finger, ref.depth(q, Tb, pts), rtol=0, atol=1e-12)
    assert c.touching.any() and (~c.touching).any()
    hit = np.argwhere(c.touching)
    idx = [int(np.argmin(np.linalg.norm(pts - c.point[b, k], axis=1))) for b, k in hit]
    assert np.allclose(pts[idx], c.point[c.touching]) and np.allclose(normals[idx], c.normal[c.touching])
    assert (c.depth[c.touching] >= -0.003).all()


def dense_contacts(ref, q, T, pts, normals, reach):
    """Every point measured against every link (float64, as the tree's leaves are): per grasp and link the
    deepest point's depth, the first in ``pts`` order among equally deep ones, or -inf beyond ``reach``."""
    from machagrasp.refine import _inverse

    W = ref._chain.inverse_poses(q, _inverse(T))
    M = ref._prim_link[None] @ W[:, ref._chain.frame_of]  # (B, L, 3, 4)
    local = np.einsum("blij,nj->blin", M[..., :3], pts) + M[..., 3][..., None]
    L = len(ref.link_finger)
    depth = np.stack([ref._exact.inside_depth(np.full(len(q), k), local[:, k]) for k in range(L)], axis=1)
    best = depth.argmax(axis=2)
    d = np.take_along_axis(depth, best[..., None], axis=2)[..., 0]
    return np.where(d >= -reach, d, -np.inf), pts[best], normals[best]


@pytest.mark.parametrize("clouds", ["object", "random points with repeats"])
@pytest.mark.parametrize("hand_name", ["allegro", "barrett", "shadowhand"])
def test_contacts_equal_measuring_every_point(hand_name, clouds):
    """The tree-pruned contacts are bit for bit those of measuring every point against every link: the
    same depth, and the same point (the first of equally deep ones) wherever a link touches."""
    g = np.random.default_rng(3)
    if clouds == "object":
        hand, pts, T, q_open = _scene(hand_name, *OBJECTS[hand_name][0])
        q, Tb = _grasps(hand, T, q_open, 24, seed=2)
    else:  # the hand's workspace full of points, each of a third of them twice (ties)
        hand = load_hand(hand_name)
        base = (g.random((900, 3)) - 0.5) * 0.25
        pts = np.concatenate([base, base[::3]])[g.permutation(1200)]
        q = hand.lower + (hand.upper - hand.lower) * g.random((24, hand.dof))
        Tb = np.tile(np.eye(4), (24, 1, 1))
        Tb[:, :3, :3] = np.linalg.qr(g.normal(size=(24, 3, 3)))[0]
        Tb[:, :3, 3] = -np.einsum("bij,j->bi", Tb[:, :3, :3], [0.0, 0.0, 0.08])
    normals = g.normal(size=pts.shape)
    ref = ContactRefiner(hand)
    for reach in (0.0, 0.003, 0.02):
        c = ref.contacts(q, Tb, pts, normals, reach=reach)
        d, p, n = dense_contacts(ref, q, Tb, pts, normals, reach)
        np.testing.assert_array_equal(c.depth, d)
        assert c.touching.any() and (reach > 0 or (~c.touching).any())
        np.testing.assert_array_equal(c.point[c.touching], p[c.touching])
        np.testing.assert_array_equal(c.normal[c.touching], n[c.touching])
        assert not c.point[~c.touching].any() and not c.normal[~c.touching].any()


@pytest.mark.parametrize("n_hyp", [1, 3])
def test_hypotheses_are_each_decoded_as_predict_decodes_the_first(allegro_on_sphere, n_hyp):
    """MachaGrasp.hypotheses decodes every hypothesis with the calibrated decode; the first is predict's q,
    and each one is what the decode makes of that hypothesis's amplitudes."""
    import dataclasses

    from machagrasp.model import ModelConfig
    from machagrasp.predict import DecodeMode, MachaGrasp

    hand, obj, props = allegro_on_sphere
    T = props.T_object_wrist[:4]
    cfg = ModelConfig.cpu()
    cfg = dataclasses.replace(cfg, amplitude=dataclasses.replace(cfg.amplitude, n_hypotheses=n_hyp))
    model = MachaGrasp.untrained(cfg)
    model.use_decode(DecodeMode(refine=True, min_depth=0.001, tolerance=0.003, per_joint=True))
    h = model.hypotheses(hand, obj, T)
    assert (
        h.q.shape == (4, n_hyp, hand.dof)
        and h.amplitudes.shape == (4, n_hyp, 9)
        and model.n_hypotheses == n_hyp
    )
    np.testing.assert_array_equal(h.q[:, 0], model.predict(hand, obj, T).q)
    for k in range(n_hyp):
        q = model.decode(hand, h.amplitudes[:, k])
        np.testing.assert_array_equal(h.q[:, k], model.contact_refine(hand, obj, T, q))
    assert (h.q >= hand.lower - 1e-12).all() and (h.q <= hand.upper + 1e-12).all()
