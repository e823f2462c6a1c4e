"""What the viewer needs from a grasp model, and loading checkpoints through :mod:`machagrasp.predict`.

The viewer only talks to a :class:`Predictor`: ``machagrasp.predict.MachaGrasp`` is one, and tests or
scripts may inject any object with the same three methods (e.g. a tiny untrained model).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Protocol

import numpy as np

from machagrasp import predict
from machagrasp.errors import CheckpointError
from machagrasp.hand import HandModel
from machagrasp.objects import ObjectModel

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


def decode_one(p: Predictor, hand: HandModel, amplitudes: np.ndarray) -> np.ndarray:
    """Amplitudes (K,) -> q (D,)."""
    return as_numpy(p.decode(hand, np.asarray(amplitudes, dtype=np.float64)[None])).reshape(-1, hand.dof)[0]


def n_eigengrasps(p: Predictor | None, hand: HandModel) -> int:
    if p is None:
        return N_EIGENGRASPS
    return int(as_numpy(p.eigengrasps(hand)).shape[0])


def default_checkpoints(hand_name: str) -> tuple[Path, Path, str]:
    """The hand's default (KAL, MSE) checkpoints and a label saying which pair (fine-tuned / zero-shot)."""
    kal, mse, label = predict.default_checkpoints(hand_name)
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
