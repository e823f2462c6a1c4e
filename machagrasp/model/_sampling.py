"""Farthest-point sampling and ball query, the two grouping ops of PointNet++.

Each fast op is vectorised in plain torch (a loop over samples for FPS, none for the ball query) and is
paired with a naive Python-loop reference (``_farthest_point_sample_naive``, ``_ball_query_naive``) that the
tests compare against. Both return indices, carry no gradient and run under ``torch.no_grad``.
"""

from __future__ import annotations

import torch
from torch import Tensor

from ..errors import ConfigError
from ._checks import check_tensor


def _check_fps_args(points: Tensor, n_samples: int, start_index: int) -> None:
    check_tensor("points", points, (None, None, 3), spec="(B, N, 3)", kind="float")
    n = points.shape[1]
    if not 1 <= n_samples <= n:
        raise ConfigError(
            f"farthest_point_sample: n_samples={n_samples} must be in 1..N={n}",
            fix="sample fewer centres or give the cloud more points",
        )
    if not 0 <= start_index < n:
        raise ConfigError(f"farthest_point_sample: start_index={start_index} must be in 0..N-1={n - 1}")


@torch.no_grad()
def farthest_point_sample(points: Tensor, n_samples: int, start_index: int = 0) -> Tensor:
    """Indices of ``n_samples`` points chosen by iterative farthest-point sampling.

    Args:
        points: ``(B, N, 3)`` float point clouds.
        n_samples: ``S``, number of points to pick, ``1 <= S <= N``.
        start_index: index of the first pick in every cloud.

    Returns:
        ``(B, S)`` long indices into ``N``; the first column is ``start_index``. Each next pick maximises the
        squared distance to the already picked set; ties go to the lowest index. Indices repeat only when the
        cloud has fewer than ``S`` distinct points.
    """
    _check_fps_args(points, n_samples, start_index)
    B, N, _ = points.shape
    batch = torch.arange(B, device=points.device)
    out = torch.empty(B, n_samples, dtype=torch.long, device=points.device)
    px, py, pz = points.permute(2, 0, 1).contiguous()  # 3 × (B, N), contiguous coordinate planes
    min_d2 = torch.full((B, N), float("inf"), dtype=points.dtype, device=points.device)  # (B, N)
    far = torch.full((B,), start_index, dtype=torch.long, device=points.device)  # (B,)
    for s in range(n_samples):
        out[:, s] = far
        cx, cy, cz = points[batch, far].T[:, :, None]  # 3 × (B, 1)
        dx, dy, dz = px - cx, py - cy, pz - cz  # (B, N) each
        d2 = dx * dx + dy * dy + dz * dz  # (B, N); same operation order as the naive reference
        torch.minimum(min_d2, d2, out=min_d2)
        far = min_d2.argmax(dim=-1)  # first maximal index on ties
    return out


@torch.no_grad()
def _farthest_point_sample_naive(points: Tensor, n_samples: int, start_index: int = 0) -> Tensor:
    """Reference for :func:`farthest_point_sample`: one cloud and one point at a time."""
    _check_fps_args(points, n_samples, start_index)
    B, N, _ = points.shape
    out = torch.empty(B, n_samples, dtype=torch.long)
    for b in range(B):
        min_d2 = [float("inf")] * N
        far = start_index
        for s in range(n_samples):
            out[b, s] = far
            for i in range(N):
                dx, dy, dz = points[b, i] - points[b, far]  # 0-dim tensors: same dtype and rounding
                d2 = float(dx * dx + dy * dy + dz * dz)
                min_d2[i] = min(min_d2[i], d2)
            best = 0
            for i in range(1, N):
                if min_d2[i] > min_d2[best]:
                    best = i
            far = best
    return out.to(points.device)


def _check_ball_args(points: Tensor, centres: Tensor, radius: float, max_neighbours: int) -> None:
    check_tensor("points", points, (None, None, 3), spec="(B, N, 3)", kind="float")
    check_tensor("centres", centres, (points.shape[0], None, 3), spec="(B, S, 3)", kind="float")
    if not radius > 0:
        raise ConfigError(f"ball_query: radius must be > 0, got {radius}")
    if max_neighbours < 1:
        raise ConfigError(f"ball_query: max_neighbours must be >= 1, got {max_neighbours}")


@torch.no_grad()
def ball_query(points: Tensor, centres: Tensor, radius: float, max_neighbours: int) -> Tensor:
    """For each centre, the indices of up to ``k = max_neighbours`` points within ``radius``.

    Args:
        points: ``(B, N, 3)`` float point clouds.
        centres: ``(B, S, 3)`` float query centres (usually an FPS subset of ``points``).
        radius: ball radius (same units as the points); a point is inside when its distance is ``< radius``.
        max_neighbours: ``k``, the number of indices returned per centre.

    Returns:
        ``(B, S, k)`` long indices into ``N``. The found points come first, in increasing index order (the
        first ``k`` in index order, not the nearest ``k``, as in PointNet++); a row with fewer than ``k``
        hits is padded by repeating its first hit. A centre that is a point of the cloud always finds
        itself. A centre with no point inside the ball (possible only for centres off the cloud) gets the
        index of its nearest point in every slot.
    """
    _check_ball_args(points, centres, radius, max_neighbours)
    N = points.shape[1]
    k = max_neighbours
    # Exact (non-matmul) distances, so a centre taken from the cloud is at distance exactly 0 from itself.
    dist = torch.cdist(centres, points, compute_mode="donot_use_mm_for_euclid_dist")  # (B, S, N)
    inside = dist < radius  # (B, S, N)
    index = torch.arange(N, device=points.device).expand_as(inside)  # (B, S, N)
    key = torch.where(inside, index, N)  # sentinel N = not inside
    found = torch.topk(key, min(k, N), dim=-1, largest=False, sorted=True).values  # (B, S, min(k, N))
    if k > N:
        found = torch.cat([found, found.new_full((*found.shape[:2], k - N), N)], dim=-1)  # (B, S, k)
    first = found[..., :1]  # (B, S, 1)
    empty = first == N  # (B, S, 1): no point inside (never for centres taken from the cloud)
    if bool(empty.any()):
        first = torch.where(empty, dist.argmin(dim=-1, keepdim=True), first)
    return torch.where(found == N, first, found)  # (B, S, k)


@torch.no_grad()
def _ball_query_naive(points: Tensor, centres: Tensor, radius: float, max_neighbours: int) -> Tensor:
    """Reference for :func:`ball_query`: one centre and one point at a time."""
    _check_ball_args(points, centres, radius, max_neighbours)
    B, N, _ = points.shape
    S = centres.shape[1]
    out = torch.empty(B, S, max_neighbours, dtype=torch.long)
    for b in range(B):
        for s in range(S):
            d = [float(((points[b, i] - centres[b, s]) ** 2).sum().sqrt()) for i in range(N)]
            hits = [i for i in range(N) if d[i] < radius][:max_neighbours]
            if not hits:
                hits = [min(range(N), key=lambda i: d[i])]
            hits = hits + [hits[0]] * (max_neighbours - len(hits))
            out[b, s] = torch.tensor(hits)
    return out.to(points.device)
