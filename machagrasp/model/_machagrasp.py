"""``MachaGraspNet``: object encoder + morphology encoder + amplitude predictor, with cacheable stages.

    encode_hand(tokens, pad_mask, spd, anc, dof_index, dof) → MorphologyOutput(m, E, dof_mask)  per hand
    encode_object(points)                                   → f_obj (B, F)                        per object
    predict_amplitudes(morph, f_obj, t, R)                  → a (B, K)                        per wrist pose
    decode(a, morph.E)                                      → q (B, D_max)

While a user drags the wrist only ``predict_amplitudes`` needs to run; ``morph`` and ``f_obj`` may have
batch size 1 and are then shared by every wrist pose in the batch.
"""

from __future__ import annotations

from typing import NamedTuple

from torch import Tensor, nn

from ._amplitude import AmplitudePredictor, decode
from ._checks import check_tensor
from ._model_config import ModelConfig
from ._morphology import MorphologyEncoder, MorphologyOutput
from ._pointnet2 import PointNet2Encoder
from ._score import SuccessScore


class GraspPrediction(NamedTuple):
    """Output of :meth:`MachaGraspNet.forward`; unpacks as ``q, a, E = net(...)``."""

    q: Tensor
    """``(B, D_max)`` joint articulation in the hand's DoF order, zero beyond dof (not clamped to limits)."""
    a: Tensor
    """``(B, K)`` amplitudes, zero for ``k >= dof``."""
    E: Tensor
    """``(B, K, D_max)`` eigengrasps, zero beyond dof."""


class MachaGraspNet(nn.Module):
    """The full network (see the module docstring for the cacheable stages)."""

    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        self.cfg = cfg
        mc = cfg.morphology
        self.object_encoder = PointNet2Encoder(cfg.pointnet)
        self.morphology_encoder = MorphologyEncoder(mc)
        self.amplitude_predictor = AmplitudePredictor(
            cfg.amplitude,
            n_eigengrasps=mc.n_eigengrasps,
            d_max=mc.d_max,
            morph_dim=mc.morph_dim,
            obj_dim=cfg.pointnet.out_dim,
        )
        self.score = (
            SuccessScore(cfg.score, morph_dim=mc.morph_dim, obj_dim=cfg.pointnet.out_dim, d_max=mc.d_max)
            if cfg.score is not None
            else None
        )
        self._object_encoder_frozen = False

    def encode_hand(
        self,
        tokens: Tensor,
        pad_mask: Tensor,
        spd: Tensor,
        anc: Tensor,
        dof_index: Tensor,
        dof: Tensor,
        signs: Tensor | None = None,
    ) -> MorphologyOutput:
        """Hands → ``MorphologyOutput(m (B, dm), E (B, K, D_max), dof_mask (B, D_max))``.

        Shapes and sentinels as in :meth:`MorphologyEncoder.forward`: ``tokens (B, M, 31)``,
        ``pad_mask (B, M)`` True = padding, ``spd``/``anc (B, M, M)`` with −1 = unrelated/padding,
        ``dof_index (B, M)`` with −1 = not a DoF, ``dof (B,)``; ``signs (B, M)`` the tokens' canonical signs
        (``HandBatch.signs``), which a model with ``canonical_signs`` needs.
        """
        out: MorphologyOutput = self.morphology_encoder(tokens, pad_mask, spd, anc, dof_index, dof, signs)
        return out

    def encode_object(self, points: Tensor) -> Tensor:
        """``points (B, N, 3)`` (object frame, centroid at the origin, metres) → ``f_obj (B, F)``."""
        out: Tensor = self.object_encoder(points)
        return out

    def predict_amplitudes(
        self, morph: MorphologyOutput, f_obj: Tensor, t: Tensor, R: Tensor, points: Tensor | None = None
    ) -> Tensor:
        """Cached hand + object + wrist poses ``t (B, 3)``, ``R (B, 3, 3)`` (T_object_wrist) → ``a (B, K)``.

        ``morph``, ``f_obj`` and ``points`` (B, P, 3), the object's surface points, which a model with
        ``amplitude.local_points > 0`` needs, may have batch size 1 (shared across the batch).
        """
        out: Tensor = self.amplitude_predictor(morph.E_input, morph.m, morph.dof_mask, f_obj, t, R, points)
        return out

    def predict_hypotheses(
        self, morph: MorphologyOutput, f_obj: Tensor, t: Tensor, R: Tensor, points: Tensor | None = None
    ) -> Tensor:
        """:meth:`predict_amplitudes` for every hypothesis: ``a (B, H, K)`` (H = ``amplitude.n_hypotheses``)."""
        out: Tensor = self.amplitude_predictor.hypotheses(
            morph.E_input, morph.m, morph.dof_mask, f_obj, t, R, points
        )
        return out

    def normalized_object(self, f_obj: Tensor) -> Tensor:
        """``f_obj (B, F)`` standardised by the training objects' statistics (as the amplitude predictor and
        the success score read it)."""
        ap = self.amplitude_predictor
        out: Tensor = (f_obj - ap.obj_mean) / ap.obj_std
        return out

    @property
    def n_hypotheses(self) -> int:
        return self.cfg.amplitude.n_hypotheses

    @property
    def uses_local_points(self) -> bool:
        """Whether :meth:`predict_amplitudes` needs the object's points (``amplitude.local_points > 0``)."""
        return self.cfg.amplitude.local_points > 0

    def forward(
        self,
        tokens: Tensor,
        pad_mask: Tensor,
        spd: Tensor,
        anc: Tensor,
        dof_index: Tensor,
        dof: Tensor,
        points: Tensor,
        t: Tensor,
        R: Tensor,
        signs: Tensor | None = None,
    ) -> GraspPrediction:
        """All three stages and the decoding: returns ``GraspPrediction(q, a, E)``."""
        check_tensor("points", points, (tokens.shape[0], None, 3), spec="(B, N, 3)", kind="float")
        morph = self.encode_hand(tokens, pad_mask, spd, anc, dof_index, dof, signs)
        f_obj = self.encode_object(points)
        a = self.predict_amplitudes(morph, f_obj, t, R, points)
        return GraspPrediction(q=decode(a, morph.E), a=a, E=morph.E)

    def freeze_object_encoder(self, frozen: bool = True) -> None:
        """Stop training the (pretrained) object encoder: no gradients, and it stays in eval mode (its
        BatchNorm uses running statistics) even when ``train()`` is called on the whole net.
        """
        self._object_encoder_frozen = frozen
        for p in self.object_encoder.parameters():
            p.requires_grad_(not frozen)
        self.object_encoder.train(self.training and not frozen)

    def train(self, mode: bool = True) -> MachaGraspNet:
        super().train(mode)
        if self._object_encoder_frozen:
            self.object_encoder.eval()
        return self
