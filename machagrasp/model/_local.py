"""The object as the wrist sees it: a few surface points in the wrist frame, encoded by a small PointNet.

The frozen PointNet++ feature ``f_obj`` describes the whole object, coarsely (its autoencoder reconstructs
to ~1.4 cm), and says nothing about where the surface lies relative to each finger; the strict hold test
asks for millimetres at the fingertips. The points ``p_wrist = R^T (p - t)`` of the object relative to the
wrist pose ``(t, R) = T_object_wrist`` do. They are also unchanged when object and wrist turn together, so
the rotation augmentation needs no new cache.
"""

from __future__ import annotations

from torch import Tensor, nn

from ._checks import check_tensor


def wrist_frame_points(points: Tensor, t: Tensor, R: Tensor) -> Tensor:
    """``points (B | 1, P, 3)`` in the object frame, wrist ``t (B, 3)``, ``R (B, 3, 3)`` -> ``(B, P, 3)``
    the same points in the wrist frame (``R^T (p - t)`` for each)."""
    check_tensor("points", points, (None, None, 3), spec="(B, P, 3)", kind="float")
    return (points - t[:, None, :]) @ R  # row vectors: (p - t)^T R = (R^T (p - t))^T


def nearest_points(points: Tensor, n: int) -> Tensor:
    """``(B, P, 3)`` wrist-frame points -> ``(B, n, 3)`` the ``n`` nearest to the wrist origin, nearest first."""
    check_tensor("points", points, (None, None, 3), spec="(B, P, 3)", kind="float")
    idx = points.square().sum(-1).topk(n, dim=-1, largest=False).indices  # (B, n)
    return points.gather(1, idx[..., None].expand(-1, -1, 3))


class LocalPointEncoder(nn.Module):
    """``(B, P, 3)`` wrist-frame points (metres) -> ``(B, d)``: a shared MLP 3 -> d -> d -> d, max-pooled.

    Coordinates enter in units of ``scale`` metres (10 cm), the size of a hand.
    """

    def __init__(self, d: int, scale: float = 0.1) -> None:
        super().__init__()
        self.scale = scale
        self.mlp = nn.Sequential(nn.Linear(3, d), nn.ReLU(), nn.Linear(d, d), nn.ReLU(), nn.Linear(d, d))

    def forward(self, points: Tensor) -> Tensor:
        check_tensor("points", points, (None, None, 3), spec="(B, P, 3)", kind="float")
        out: Tensor = self.mlp(points / self.scale).max(dim=1).values  # (B, d)
        return out
