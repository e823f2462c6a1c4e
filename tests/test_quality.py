"""The Ferrari–Canny ε on textbook cases: opposed soft fingers on a box are in force closure, one finger or
two frictionless ones are not, three fingers around a circle hold, and ε grows with friction and is
invariant to turning the whole grasp."""

from __future__ import annotations

import numpy as np
import pytest

from machagrasp.quality import _separated, contact_wrenches, ferrari_canny, ferrari_canny_batch


def _opposed(a: float = 0.03) -> tuple[np.ndarray, np.ndarray]:
    """Two fingers pressing a box's opposite faces along x (normals point into the box)."""
    return np.array([[a, 0, 0], [-a, 0, 0]]), np.array([[-1.0, 0, 0], [1.0, 0, 0]])


def test_two_opposed_frictional_soft_fingers_on_a_box_are_in_force_closure() -> None:
    p, n = _opposed()
    assert ferrari_canny(p, n, friction=1.0, torsion=0.02) > 0.05


def test_one_finger_is_not_and_neither_are_frictionless_or_hard_opposed_fingers() -> None:
    p, n = _opposed()
    assert ferrari_canny(p[:1], n[:1], friction=1.0, torsion=0.02) == 0.0
    assert ferrari_canny(p, n, friction=0.0, torsion=0.02) == 0.0  # no tangential resistance
    # hard point contacts on one line cannot resist a twist about that line
    assert ferrari_canny(p, n, friction=1.0, torsion=0.0) == 0.0
    # two fingers pushing the same way from the same side: never closure
    assert ferrari_canny(p, np.array([[-1.0, 0, 0], [-1.0, 0, 0]]), friction=1.0, torsion=0.02) == 0.0


def test_three_fingers_around_a_cylinder_hold_and_epsilon_follows_friction() -> None:
    ang = 2 * np.pi * np.arange(3) / 3
    p = 0.04 * np.stack([np.cos(ang), np.sin(ang), np.zeros(3)], axis=1)
    n = -p / 0.04
    eps = [ferrari_canny(p, n, friction=mu, torsion=0.01) for mu in (0.3, 0.6, 1.0)]
    assert 0 < eps[0] < eps[1] < eps[2]


def test_epsilon_is_invariant_to_a_rotation_of_the_whole_grasp() -> None:
    rng = np.random.default_rng(0)
    ang = 2 * np.pi * np.arange(4) / 4 + 0.3
    p = 0.05 * np.stack([np.cos(ang), np.sin(ang), 0.3 * np.cos(2 * ang)], axis=1)
    n = -p / np.linalg.norm(p, axis=1, keepdims=True)
    R = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    R *= np.sign(np.linalg.det(R))
    e0 = ferrari_canny(p, n, friction=0.8, torsion=0.01, n_edges=16)
    e1 = ferrari_canny(p @ R.T, n @ R.T, friction=0.8, torsion=0.01, n_edges=16)
    assert e0 > 0 and e1 == pytest.approx(e0, rel=0.03)  # the linearised cones turn with their tangents


def test_wrenches_are_unit_normal_forces_inside_the_cone() -> None:
    p, n = _opposed()
    w = contact_wrenches(p, n, friction=0.5, torsion=0.02, radius=0.03, n_edges=6)
    assert w.shape == (2 * 6 + 4, 6)
    f = w[:12, :3]
    normal = np.repeat(n, 6, axis=0)
    assert np.allclose(np.sum(f * normal, axis=1), 1.0)
    assert np.allclose(np.linalg.norm(f - normal, axis=1), 0.5)


def _contact_sets(seed: int, count: int = 400) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Random contact sets of 0-5 fingers on a sphere of 4 cm: normals into it, some turned away (open
    grasps), some sets sharing one point (degenerate), padded to 5 with garbage rows marked invalid."""
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(count, 5, 3))
    p = 0.04 * p / np.linalg.norm(p, axis=2, keepdims=True)
    n = -p / 0.04 + 0.4 * rng.normal(size=p.shape)
    flip = rng.random((count, 5)) < 0.3
    n = np.where(flip[..., None], -n, n)
    p[: count // 10] = p[: count // 10, :1]  # every finger at one point
    valid = rng.random((count, 5)) < rng.uniform(0.2, 1.0, size=(count, 1))
    p[~valid], n[~valid] = 7.0, 0.0  # what an invalid row holds must not matter
    return p, n, valid


@pytest.mark.parametrize("torsion, n_edges", [(0.02, 4), (0.0, 8), (0.01, 6)])
def test_the_batch_epsilon_equals_the_epsilon_of_each_set(torsion: float, n_edges: int) -> None:
    p, n, valid = _contact_sets(int(100 * torsion) + n_edges)
    got = ferrari_canny_batch(p, n, valid, friction=0.8, torsion=torsion, radius=0.04, n_edges=n_edges)
    want = [
        ferrari_canny(
            p[b][valid[b]], n[b][valid[b]], friction=0.8, torsion=torsion, radius=0.04, n_edges=n_edges
        )
        for b in range(len(p))
    ]
    assert np.array_equal(got, want)  # bit for bit: the shipped score reads these values
    assert 0.2 < np.mean(got > 0) < 0.8  # the cases mix closed and open grasps


def test_a_separating_plane_is_claimed_only_for_open_grasps_and_found_for_clearly_open_ones() -> None:
    p, n, valid = _contact_sets(3)
    n = np.where(valid[..., None], n, -p)  # every row a real contact here
    w = np.stack(
        [
            contact_wrenches(p[b], n[b], friction=0.8, torsion=0.02, radius=0.04, n_edges=4)
            for b in range(len(p))
        ]
    )
    eps = np.array(
        [ferrari_canny(p[b], n[b], friction=0.8, torsion=0.02, radius=0.04, n_edges=4) for b in range(len(p))]
    )
    open_ = _separated(w)
    assert not (open_ & (eps > 0)).any()
    # two fingers pushing the same way are clearly open: found in the first steps
    same = np.stack([contact_wrenches(*_opposed(), friction=0.5, torsion=0.02, radius=0.03, n_edges=4)])
    same_way = contact_wrenches(
        _opposed()[0],
        np.array([[-1.0, 0, 0], [-1.0, 0, 0]]),
        friction=0.5,
        torsion=0.02,
        radius=0.03,
        n_edges=4,
    )
    assert _separated(same_way[None], steps=4).all()
    assert not _separated(same, steps=200).any()  # opposed soft fingers are in closure


def test_nearly_open_wrench_sets_are_proven_open_by_the_longer_walk() -> None:
    """Sets whose wrenches all lie 0.005 to one side of a plane through the origin: the
    full walk (which drops settled sets as it goes and stops once it stops proving) proves every set a short
    walk proves and more, and never claims a set with the origin inside."""
    g = np.random.default_rng(0)
    o = g.normal(size=(64, 30, 6))
    o[..., 0] = 0.0
    o /= np.linalg.norm(o, axis=-1, keepdims=True)
    near = o + 0.005 * np.eye(6)[0]
    inside = np.concatenate([o[:, :15], -o[:, :15]], axis=1)  # symmetric: the origin is their centroid
    order = g.permutation(128)
    mixed = np.concatenate([near, inside])[order]
    short, full = _separated(mixed, steps=48), _separated(mixed)
    assert not (full & (order >= 64)).any()
    assert (full >= short).all() and full.sum() >= short.sum() + 4
    assert full.sum() >= 0.9 * 64


def test_analytic_quality_of_oracle_grasps_tells_holds_from_drops() -> None:
    """On closing-oracle grasps of a box, ε is 0 wherever fewer than two fingers touch, and the grasps that
    hold have the larger ε on average."""
    from machagrasp.hand import load_hand
    from machagrasp.objects import procedural
    from machagrasp.quality import analytic_quality
    from machagrasp.sim import HoldTester, oracle_grasp, propose_wrist_poses

    hand, obj = load_hand("allegro"), procedural.generate("box", 3)
    tester = HoldTester(hand, obj)
    pts, nrm = obj.sample_surface(2048, 0)
    props = propose_wrist_poses(tester.scene, pts, nrm, 12, np.random.default_rng(0))
    grasps = [oracle_grasp(tester, T, q) for T, q in zip(props.T_object_wrist, props.q_open, strict=True)]
    T = np.stack([g.T_object_wrist for g in grasps])
    q = np.stack([g.q for g in grasps])
    a = analytic_quality(hand, q, T, pts, nrm)
    ok = np.array([g.hold.success for g in grasps])
    assert a.epsilon.shape == (len(grasps),) and (a.epsilon >= 0).all()
    assert (a.epsilon[a.fingers < 2] == 0).all()
    assert ok.any() and (~ok).any() and a.epsilon[ok].mean() > a.epsilon[~ok].mean()
    assert (a.heuristic() >= 0).all() and (a.contacts >= a.fingers).all()
