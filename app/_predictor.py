"""What the viewer needs from a grasp model, and loading checkpoints through :mod:`machagrasp.predict`.

The viewer only talks to a :class:`Predictor`: ``machagrasp.predict.MachaGrasp`` is one, and tests or
scripts may inject any object with the same three methods (e.g. a tiny untrained model). A checkpoint with a
learned success score (:func:`has_score`) is also asked which of its hypotheses to show
(:func:`score_one`, through :func:`machagrasp.selection.score_hypotheses`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from machagrasp import predict
from machagrasp.errors import CheckpointError
from machagrasp.hand import HandModel
from machagrasp.objects import ObjectModel
from machagrasp.selection import score_hypotheses

N_EIGENGRASPS = 9
"""K: amplitude sliders shown when no model tells otherwise."""


class Predictor(Protocol):
    """A grasp model as the viewer uses it (``machagrasp.predict.MachaGrasp`` satisfies it)."""

    @property
    def name(self) -> str:
        """Short label, e.g. ``"KAL"``."""
        ...

    def predict(self, hand: HandModel, obj: ObjectModel, T_object_wrist: np.ndarray) -> Any:
        """``T_object_wrist`` (4, 4) or (B, 4, 4) -> an object with ``q`` (B, D) and ``amplitudes`` (B, K)."""
        ...

    def eigengrasps(self, hand: HandModel) -> Any:
        """(K, D) the hand's eigengrasps."""
        ...

    def decode(self, hand: HandModel, amplitudes: np.ndarray) -> Any:
        """``amplitudes`` (B, K) -> ``q`` (B, D), clipped to the joint limits."""
        ...


def as_numpy(x: Any) -> np.ndarray:
    """A numpy array (float64) from numpy or a torch tensor."""
    if hasattr(x, "detach"):
        x = x.detach().cpu().numpy()
    return np.asarray(x, dtype=np.float64)


def predict_one(
    p: Predictor, hand: HandModel, obj: ObjectModel, T_object_wrist: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """One wrist pose (4, 4) -> (amplitudes (K,), q (D,))."""
    pred = p.predict(hand, obj, np.asarray(T_object_wrist, dtype=np.float64))
    a = as_numpy(pred.amplitudes).reshape(-1, as_numpy(pred.amplitudes).shape[-1])[0]
    q = as_numpy(pred.q).reshape(-1, hand.dof)[0]
    return a, q


@dataclass(frozen=True)
class PredictedSuccess:
    """What a success score predicts for the articulation a hand shows."""

    probability: float
    """Calibrated P(the strict hold test passes), in [0, 1]."""
    margin: float
    """Predicted hold margin if it holds (1: the object does not move, 0: at the limits)."""
    source: str
    """Which candidate it is, e.g. ``hypothesis 2 of 4, the score's best at this pose``."""


def has_score(p: Predictor | None) -> bool:
    """Whether ``p`` is a checkpoint with a learned success score (a ``MachaGrasp`` whose ``net.score`` is set)."""
    return getattr(getattr(p, "net", None), "score", None) is not None


def score_one(
    p: Predictor, hand: HandModel, obj: ObjectModel, T_object_wrist: np.ndarray
) -> tuple[np.ndarray, np.ndarray, PredictedSuccess]:
    """One wrist pose (4, 4) -> (amplitudes (K,), q (D,), its predicted success) of the hypothesis the score
    rates best there (``p`` must have a score: see :func:`has_score`)."""
    model: Any = p
    T = np.asarray(T_object_wrist, dtype=np.float64)
    s = score_hypotheses(model, hand, obj, T)
    b, n = int(s.best[0]), int(s.q.shape[1])
    a = as_numpy(model.amplitude_hypotheses(hand, obj, T))[0, b]
    calibrated = model.best_ranker(hand) == "score"  # it has a score: trained on this URDF
    caveat = "" if calibrated else "; not calibrated on this hand (the checkpoint was not trained on it)"
    success = PredictedSuccess(
        float(s.probability[0, b]),
        float(s.margin[0, b]),
        f"hypothesis {b + 1} of {n}, the score's best at this pose{caveat}",
    )
    return a, np.asarray(s.q[0, b], dtype=np.float64), success


def decode_one(p: Predictor, hand: HandModel, amplitudes: np.ndarray) -> np.ndarray:
    """Amplitudes (K,) -> q (D,)."""
    return as_numpy(p.decode(hand, np.asarray(amplitudes, dtype=np.float64)[None])).reshape(-1, hand.dof)[0]


def n_eigengrasps(p: Predictor | None, hand: HandModel) -> int:
    if p is None:
        return N_EIGENGRASPS
    return int(as_numpy(p.eigengrasps(hand)).shape[0])


def default_checkpoints(hand: HandModel) -> tuple[Path, Path, str]:
    """The hand's default (main, compare) checkpoints and a label saying which pair (fine-tuned, trained on
    the hand, or zero-shot with the multi-hand checkpoint)."""
    kal, mse, label = predict.default_checkpoints(hand)
    return Path(kal), Path(mse), str(label)


def load_predictor(path: str | Path) -> Predictor:
    """A :class:`Predictor` from a checkpoint file (raises :class:`CheckpointError` on a bad file)."""
    p = Path(path)
    if not p.is_file():
        raise CheckpointError(
            "checkpoint file not found", source=p, fix="give the path of a MachaGrasp .safetensors checkpoint"
        )
    mg: Predictor = predict.MachaGrasp.from_checkpoint(p)
    return mg
