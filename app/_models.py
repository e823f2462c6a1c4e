"""Which model each drawn hand uses, and running them: checkpoints (loaded once each), the hand's default
(KAL, MSE) pair, models injected by scripts and tests, prediction at the wrist and decoding slider amplitudes.
A main model with a success score shows, at each wrist pose, the hypothesis its score rates best.

Every computation is a :mod:`app._predictor` call into :mod:`machagrasp.predict`; this module only decides
which model fills which :class:`~app._state.Slot` and records why one is missing.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from machagrasp.hand import HandModel

from ._config import ViewerConfig
from ._errors import error_text
from ._predictor import (
    N_EIGENGRASPS,
    Predictor,
    decode_one,
    default_checkpoints,
    has_score,
    load_predictor,
    n_eigengrasps,
    predict_one,
    score_one,
)
from ._state import COMPARE, PRIMARY, Slot, ViewState


class ModelSlots:
    """The models behind the two slots of ``state``.

    Args:
        state: the viewer state whose slots are filled.
        config: the checkpoint paths (``checkpoint``, ``compare``).
        predictor, compare: models to use instead of loading checkpoints (see :class:`app.GraspViewer`).
    """

    def __init__(
        self, state: ViewState, config: ViewerConfig, predictor: Predictor | None, compare: Predictor | None
    ) -> None:
        self._state = state
        self._config = config
        self._cache: dict[Path, Predictor] = {}
        self.use_default_checkpoints = predictor is None and compare is None and config.checkpoint is None
        """Follow the hand's default pair when the hand changes (nothing given by the user or a script)."""
        self.checkpoint_label = "custom" if predictor is not None else ""
        self.model_errors: list[str] = []
        """Why a checkpoint could not be loaded."""
        self.hand_errors: list[str] = []
        """Why a loaded model cannot handle the current hand."""
        self.n_predictions = 0
        """Model forward passes run because of a wrist move, "predict now" or a mode switch."""
        self.setup(predictor, compare, state.hand)

    def n_sliders(self, hand: HandModel) -> int:
        """Amplitude sliders to build: enough for either model on ``hand``."""
        return max(N_EIGENGRASPS, *(n_eigengrasps(s.predictor, hand) for s in self._state.slots.values()))

    def get(self, path: Path) -> Predictor:
        """The model in the checkpoint at ``path``, loaded once. Raises :class:`CheckpointError`."""
        if path not in self._cache:
            self._cache[path] = load_predictor(path)
        return self._cache[path]

    def forget(self, path: Path) -> None:
        """Drop the cached model of ``path`` (the file was rewritten); the next :meth:`get` reads it again."""
        self._cache.pop(path, None)

    def setup(self, predictor: Predictor | None, compare: Predictor | None, hand: HandModel) -> None:
        """Fill both slots: injected models (plus any checkpoint path in the config), or the config's
        checkpoint paths, falling back to ``hand``'s default (KAL, MSE) pair. Failures are recorded in
        :attr:`model_errors`, never raised: the viewer still draws the hand."""
        paths, errors = self._checkpoint_paths(predictor, compare, hand)
        injected = {PRIMARY: predictor, COMPARE: compare}
        for name in (PRIMARY, COMPARE):
            slot = self._state.slots[name]
            p, path = injected[name], paths[name]
            if p is None and path is not None:
                try:
                    p = self.get(path)
                except Exception as e:
                    errors.append(f"{name} checkpoint: {error_text(e)}")
                    path = None
            slot.predictor = slot.loaded = p
            slot.checkpoint = path if injected[name] is None else None
            slot.success = None
        self.model_errors = errors

    def _checkpoint_paths(
        self, predictor: Predictor | None, compare: Predictor | None, hand: HandModel
    ) -> tuple[dict[str, Path | None], list[str]]:
        """The checkpoint path of each slot, and why the default pair is unavailable; sets the label."""
        cfg = self._config
        paths: dict[str, Path | None] = {PRIMARY: cfg.checkpoint, COMPARE: cfg.compare}
        errors: list[str] = []
        if predictor is not None or compare is not None:
            self.checkpoint_label = "custom"
        elif cfg.checkpoint is None or cfg.compare is None:
            try:
                kal, mse, label = default_checkpoints(hand)
                paths = {PRIMARY: cfg.checkpoint or kal, COMPARE: cfg.compare or mse}
                self.checkpoint_label = label if cfg.checkpoint is None and cfg.compare is None else "custom"
            except Exception as e:  # a broken default pair must not take the viewer down
                errors.append(error_text(e))
                self.checkpoint_label = "none"
        else:
            self.checkpoint_label = "custom"
        return paths, errors

    def use(self, slot: str, predictor: Predictor, path: Path) -> None:
        """Put the checkpoint at ``path`` (already loaded as ``predictor``) into ``slot``."""
        s = self._state.slots[slot]
        self.use_default_checkpoints = False
        s.predictor = s.loaded = predictor
        s.checkpoint = path
        s.success = None
        self.checkpoint_label = "custom"
        self.model_errors = []

    def reset_for_hand(self, hand: HandModel) -> None:
        """Both slots at zero amplitudes on ``hand`` (the mid pose without a model); a model that cannot
        handle ``hand`` is set aside (kept as ``loaded``) and the reason recorded in :attr:`hand_errors`."""
        self.hand_errors = []
        for slot in self._state.slots.values():
            slot.amplitudes = np.zeros(N_EIGENGRASPS)
            slot.q = hand.mid_q.copy()
            slot.predictor = slot.loaded
            slot.success = None
            if slot.predictor is None:
                continue
            try:
                slot.amplitudes = np.zeros(n_eigengrasps(slot.predictor, hand))
                slot.q = decode_one(slot.predictor, hand, slot.amplitudes)
            except Exception as e:  # e.g. more DoF than the model handles: draw the hand, no model
                self.hand_errors.append(f"{slot.label} on {hand.name}: {error_text(e)}")
                slot.predictor = None

    def scored(self, slot: Slot) -> bool:
        """Whether ``slot`` shows its model's best-scored hypothesis (the main hand, with a success score)."""
        return slot.name == PRIMARY and has_score(slot.predictor)

    def predict(self, slot: Slot) -> None:
        """Run ``slot``'s model at the current wrist (nothing without a model): the main hand with a success
        score shows the hypothesis it rates best and that prediction; any other, the model's prediction."""
        if slot.predictor is None:
            return
        st = self._state
        t0 = time.perf_counter()
        if self.scored(slot):
            slot.amplitudes, slot.q, slot.success = score_one(slot.predictor, st.hand, st.obj, st.T)
        else:
            slot.amplitudes, slot.q = predict_one(slot.predictor, st.hand, st.obj, st.T)
            slot.success = None
        slot.model_ms = (time.perf_counter() - t0) * 1000.0
        self.n_predictions += 1

    def refines(self, slot: Slot) -> bool | None:
        """Whether ``slot``'s model runs the contact refinement on the current hand (``None``: unknown, a model
        without ``decode_mode``)."""
        mode = getattr(slot.predictor, "decode_mode", None)
        return bool(mode(self._state.hand).refine) if callable(mode) else None

    def drive_manual(self, amplitudes: np.ndarray) -> bool:
        """Decode ``amplitudes`` (K,) into the main hand (cut or zero-padded to the model's K, and to the
        hand's DoF); ``False`` when the main hand has no model."""
        slot, hand = self._state.primary, self._state.hand
        if slot.predictor is None:
            return False
        K = n_eigengrasps(slot.predictor, hand)
        a = np.zeros(K)
        n = min(K, len(amplitudes))
        a[:n] = amplitudes[:n]
        a[min(K, hand.dof) :] = 0.0
        slot.amplitudes = a
        slot.q = decode_one(slot.predictor, hand, a)
        slot.success = None
        return True
