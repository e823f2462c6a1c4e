"""The panels' read-outs: status line, checkpoint info, slider values and enabled state, the joint-angle and
amplitude tables, the wrist pose, the success score's P(hold) and the hand colours (KAL weights, or P(hold)).
Formatting only: the numbers come from the viewer state and :mod:`machagrasp` (``HandModel.kal_weights``,
:func:`machagrasp.selection.score_hypotheses`)."""

from __future__ import annotations

import numpy as np
import viser.transforms as vtf

from machagrasp.hand import HandModel

from ._hand_drawing import NO_JOINT_COLOR, kal_color, success_color
from ._models import ModelSlots
from ._panels import MODE_MANUAL, Panels, set_value
from ._predictor import PredictedSuccess, has_score, n_eigengrasps
from ._scene import SceneView
from ._state import PRIMARY, Slot, ViewState


def joint_table(hand: HandModel, q: np.ndarray) -> str:
    """Markdown: each joint's angle (degrees, or mm for prismatic joints) and range."""
    rows = ["| joint | q | range |", "|---|---|---|"]
    for i, name in enumerate(hand.dof_names):
        prismatic = hand.joint(name).type == "prismatic"
        f, unit = (1000.0, "mm") if prismatic else (180.0 / np.pi, "°")
        rows.append(f"| {name} | {q[i] * f:.1f}{unit} | {hand.lower[i] * f:.0f} … {hand.upper[i] * f:.0f} |")
    return "\n".join(rows)


def amplitude_table(primary: Slot, compare: Slot) -> str:
    """Markdown: both hands' amplitudes side by side, and their mean joint-angle difference."""
    K = max(len(primary.amplitudes), len(compare.amplitudes))
    head = "| | " + " | ".join(f"a{k + 1}" for k in range(K)) + " |"
    sep = "|---" * (K + 1) + "|"

    def row(s: Slot) -> str:
        vals = [f"{s.amplitudes[k]:.2f}" if k < len(s.amplitudes) else "" for k in range(K)]
        return f"| {s.label} | " + " | ".join(vals) + " |"

    dq = np.degrees(np.abs(primary.q - compare.q)) if len(compare.q) == len(primary.q) else None
    tail = f"\n\nmean |Δq| = {float(dq.mean()):.1f}°" if dq is not None and dq.size else ""
    return "\n".join([head, sep, row(primary), row(compare)]) + tail


def wrist_text(T: np.ndarray) -> str:
    """Markdown: the wrist position (m) and roll-pitch-yaw (degrees)."""
    t = T[:3, 3]
    r = vtf.SO3.from_matrix(T[:3, :3]).as_rpy_radians()
    rpy = np.degrees([float(r[0]), float(r[1]), float(r[2])])
    return (
        f"xyz = ({t[0]:+.3f}, {t[1]:+.3f}, {t[2]:+.3f}) m  \n"
        f"rpy = ({rpy[0]:+.0f}, {rpy[1]:+.0f}, {rpy[2]:+.0f})°"
    )


def kal_legend(hand: HandModel, weights: np.ndarray) -> str:
    """Markdown: the colour key and each joint's KAL weight at the shown pose."""
    rows = ["| joint | KAL weight |", "|---|---|"]
    rows += [f"| {n} | {float(v):.2f} |" for n, v in zip(hand.dof_names, weights)]
    legend = "blue = low, red = high (weights at the shown pose, mean 1); grey: no joint\n\n"
    return legend + "\n".join(rows)


def success_text(success: PredictedSuccess | None, *, manual: bool, colour: bool) -> str:
    """Markdown: the success score's P(hold) of the main hand and which candidate it is (see
    :class:`~app._predictor.PredictedSuccess`); a dash for an articulation the score did not rate."""
    if success is None:
        why = "the sliders drive the hand" if manual else "move the wrist to score its hypotheses"
        return f"**P(hold):** — ({why})"
    key = " (the hand's colour: red 0 → yellow 0.5 → green 1)" if colour else ""
    return (
        f"**P(hold): {success.probability:.2f}**, predicted margin {success.margin:.2f}  \n"
        f"{success.source}{key}"
    )


def timing_text(
    slots: list[Slot],
    refines: list[bool | None],
    update_ms: float,
    recent: np.ndarray,
    scored: list[bool] | None = None,
) -> str:
    """Markdown: each model's time in the last update (and what it includes: ``scored``, every hypothesis
    decoded and rated by the success score), the update latency and its recent percentiles."""
    parts = []
    for i, (slot, refine) in enumerate(zip(slots, refines, strict=True)):
        if slot.predictor is None or not np.isfinite(slot.model_ms):
            continue
        what = {True: "network + contact refinement", False: "network, no refinement", None: "model"}[refine]
        if scored is not None and scored[i]:
            what = "network, every hypothesis decoded and scored"
        parts.append(f"{slot.label} {slot.model_ms:.1f} ms ({what})")
    if not parts:
        return ""
    text = "**Last update:** " + ", ".join(parts)
    if np.isfinite(update_ms):
        text += f"; main hand sent {update_ms:.1f} ms after the move"
    if len(recent) >= 5:
        p50, p95 = np.percentile(recent, [50, 95])
        text += f"  \nlast {len(recent)} updates: p50 {p50:.1f} ms, p95 {p95:.1f} ms"
    return text


class Readouts:
    """Writes the panels from the state; call under ``state.lock``."""

    def __init__(self, panels: Panels, state: ViewState, models: ModelSlots, scene: SceneView) -> None:
        self._panels = panels
        self._state = state
        self._models = models
        self._scene = scene

    def timing(self, recent: np.ndarray) -> None:
        """The model panel's timing line (``recent``: the last update latencies, ms)."""
        st = self._state
        slots = st.visible_slots()
        refines = [self._models.refines(s) for s in slots]
        scored = [self._models.scored(s) for s in slots]
        self._panels.model.timing.content = timing_text(slots, refines, st.update_ms, recent, scored)

    def status(self, text: str) -> None:
        """The status line under the hand and object choices."""
        self._panels.hand_object.status.content = text

    def models_info(self) -> None:
        """Which checkpoints are in use (and why one is missing), and which sliders the main model drives."""
        primary, hand, models = self._state.primary, self._state.hand, self._models
        K = n_eigengrasps(primary.predictor, hand)
        for k, s in enumerate(self._panels.eigengrasps.sliders):
            s.disabled = primary.predictor is None or k >= min(K, hand.dof)
        lines = []
        for slot in self._state.slots.values():
            role = "main hand" if slot.name == PRIMARY else "compare hand (orange)"
            where = f"`{slot.checkpoint.name}`" if slot.checkpoint else "(given in code)"
            lines.append(f"- {role}: **{slot.label}** {where}" if slot.predictor else f"- {role}: no model")
        info = f"**Checkpoints: {models.checkpoint_label or '—'}**\n\n" + "\n".join(lines)
        errors = models.model_errors + models.hand_errors
        if errors:
            info += "\n\n" + "\n\n".join(f"**Warning:** {e}" for e in errors)
        self._panels.model.info.content = info
        self._panels.model.predict.disabled = primary.predictor is None

    def compare_controls(self) -> None:
        """The compare checkbox and layout are usable only with a compare model."""
        missing = self._state.compare.predictor is None
        self._panels.compare.show.disabled = missing
        self._panels.compare.layout.disabled = missing

    def refresh(self) -> None:
        """Sliders (programmatic: the slider callbacks ignore it), joint angles, compare table, wrist, KAL."""
        st, p = self._state, self._panels
        for k, s in enumerate(p.eigengrasps.sliders):
            v = float(st.primary.amplitudes[k]) if k < len(st.primary.amplitudes) else 0.0
            set_value(s, round(float(np.clip(v, s.min, s.max)), 2))
        p.eigengrasps.joints.content = joint_table(st.hand, st.primary.q)
        if st.compare.predictor is not None:
            p.compare.amplitudes.content = amplitude_table(st.primary, st.compare)
        else:
            p.compare.amplitudes.content = "no compare checkpoint loaded"
        p.wrist.readout.content = wrist_text(st.T)
        self.success()
        self.colours()

    def success(self) -> None:
        """The main hand's P(hold) in the Model panel, for a main model with a success score (else empty)."""
        st, p = self._state, self._panels.model
        shown = has_score(st.primary.predictor) or st.primary.success is not None
        p.success_colour.visible = shown
        if not shown:
            p.success.content = ""
            return
        colour = self.success_colour() is not None
        p.success.content = success_text(st.primary.success, manual=st.mode == MODE_MANUAL, colour=colour)

    def success_colour(self) -> tuple[int, int, int] | None:
        """The main hand's P(hold) colour, when it is coloured by it (switched on, no KAL colours, a score)."""
        success = self._state.primary.success
        if success is None or self._panels.kal.enabled.value or not self._panels.model.success_colour.value:
            return None
        return success_color(success.probability)

    def colours(self) -> None:
        """Colour the hands: each link by KAL weight when switched on (and fill the legend), else the main
        hand by its P(hold) where it has one, else their own materials."""
        if not self._panels.kal.enabled.value:
            colour = self.success_colour()
            for slot in self._state.slots.values():
                if slot.drawing is not None:
                    tint = colour if slot.name == PRIMARY else None
                    slot.drawing.set_link_colors(None if tint is None else [tint] * len(slot.drawing.visuals))
            self._panels.kal.legend.content = ""
            return
        hand = self._state.hand
        legend = ""
        for slot in self._state.slots.values():
            if slot.drawing is None or len(slot.q) != hand.dof:
                continue
            w = hand.kal_weights(slot.q)
            wmax = float(np.max(w))
            colors = [NO_JOINT_COLOR if d < 0 else kal_color(float(w[d]), wmax) for d in self._scene.link_dof]
            slot.drawing.set_link_colors(colors)
            if slot.name == PRIMARY:
                legend = kal_legend(hand, w)
        self._panels.kal.legend.content = legend
