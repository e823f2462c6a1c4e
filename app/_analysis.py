"""What the hand analysis decided, as text and in 3D, and the overrides that change it.

The numbers are :class:`~machagrasp.hand.HandModel`'s (palm, fingertips, approach axis, closing directions,
roles, sign stability) and its kinematics' (link poses, fingertip Jacobians); this module formats and draws
them. The overrides are the fields of :class:`~machagrasp.hand.HandConfig`, typed into the panel.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
import torch
import viser

from machagrasp.errors import HandConfigError
from machagrasp.hand import HandConfig, HandModel

from ._hand_drawing import RGB, pose_wxyz
from ._panels import AnalysisPanel, set_value

AUTO_PALM = "(automatic)"
PALM_COLOR: RGB = (150, 80, 200)
APPROACH_COLOR: RGB = (40, 110, 230)
TIP_COLOR: RGB = (225, 40, 40)
FLEX_COLOR: RGB = (30, 170, 70)
SPREAD_COLOR: RGB = (240, 140, 20)
ARROW_LENGTH = 0.025
"""m: the drawn length of a joint's closing arrow."""


# -----------------------------------------------------------------------------------------------------
# Text
# -----------------------------------------------------------------------------------------------------
def _vec(v: np.ndarray) -> str:
    return "(" + ", ".join(f"{float(x):+.2f}" for x in v) + ")"


def summary_markdown(hand: HandModel) -> str:
    """Palm, wrist, fingertips, approach axis and standoff, and which of them an override set."""
    cfg = hand.config
    star = lambda overridden: " *" if overridden else ""  # noqa: E731
    tips = ", ".join(f"`{t}`" for t in hand.fingertips)
    lines = [
        f"**{hand.name}**: {hand.dof} DoF, wrist link `{hand.wrist_link}`, palm `{hand.palm_link}`"
        f"{star(cfg.palm_link is not None)}",
        f"fingertips{star(cfg.fingertips is not None)}: {tips}",
        f"approach axis{star(getattr(cfg, 'approach_axis', None) is not None)} {_vec(hand.approach_axis)} (wrist "
        f"frame), standoff D = {hand.standoff_scale * 100:.1f} cm",
    ]
    if cfg.source:
        lines.append(f"overrides from `{cfg.source}` (* set by them; the automatic rule is in brackets)")
    return "  \n".join(lines)


def roles_markdown(hand: HandModel) -> str:
    """Each DoF: role, closing sign (the automatic one in brackets where overridden) and sign stability."""
    rows = ["| joint | role | closes | sign stable |", "|---|---|---|---|"]
    names = {1: "+ (to upper)", -1: "− (to lower)", 0: "held"}
    for i, name in enumerate(hand.dof_names):
        c, auto = int(hand.closing_direction[i]), int(hand.closing_auto[i])
        closes = names[c] if c == auto else f"{names[c]} * ({names[auto]})"
        rows.append(f"| {name} | {hand.roles[i]} | {closes} | {hand.sign_stability[i] * 100:.0f} % |")
    locked = ", ".join(f"`{k}` = {v:g}" for k, v in hand.config.lock.items())
    return "\n".join(rows) + (f"\n\nlocked (not DoF): {locked}" if locked else "")


def unsure_markdown(hand: HandModel) -> str:
    """What the analysis is unsure of: ``HandModel.warnings`` (each with its subject, message and the
    ``.hand.toml`` line that settles it) where this version of the library has them."""
    flags = getattr(hand, "warnings", None)
    if flags is None:
        return (
            "**Unsure:** nothing listed: this version of the hand analysis reports no uncertainty "
            "(`HandModel.warnings` does not exist yet). The *sign stable* column above is the share of random "
            "poses at which each closing sign holds."
        )
    if not flags:
        return "**Unsure:** nothing: the analysis' checks agree (or the overrides settle them)."
    lines = []
    for w in flags:
        subject, message, fix = (getattr(w, k, None) for k in ("subject", "message", "fix"))
        text = f"`{subject}`: {message}" if subject is not None and message is not None else str(w)
        lines.append(f"- {text}" + (f" — set `{fix}`" if fix else ""))
    return "**Unsure** (the analysis' own warnings; an override settles each):\n\n" + "\n".join(lines)


# -----------------------------------------------------------------------------------------------------
# Overrides
# -----------------------------------------------------------------------------------------------------
def _assignments(text: str, field: str) -> dict[str, float]:
    """``"a=1, b=-1"`` -> ``{"a": 1.0, "b": -1.0}``; a malformed entry is a :class:`HandConfigError`."""
    out: dict[str, float] = {}
    for item in (t.strip() for t in text.replace(";", ",").split(",")):
        if not item:
            continue
        name, sep, value = item.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = float("nan")
        if not sep or not name.strip() or not np.isfinite(number):
            raise HandConfigError(
                f"cannot read {item!r}",
                source="the overrides panel",
                element=field,
                fix="write joint=value, …",
            )
        out[name.strip()] = number
    return out


def overrides_dict(panel: AnalysisPanel) -> dict[str, Any]:
    """The panel's overrides as the dict :meth:`HandConfig.from_dict` checks."""
    out: dict[str, Any] = {}
    if panel.palm.value != AUTO_PALM:
        out["palm_link"] = panel.palm.value
    tips = [t.strip() for t in panel.fingertips.value.split(",") if t.strip()]
    if tips:
        out["fingertips"] = tips
    axis = [t.strip() for t in panel.approach.value.replace(";", ",").split(",") if t.strip()]
    if axis:
        try:
            out["approach_axis"] = [float(x) for x in axis]
        except ValueError:
            raise HandConfigError(
                f"cannot read {panel.approach.value!r}",
                source="the overrides panel",
                element="approach_axis",
                fix="write three numbers: x, y, z",
            ) from None
    lock = _assignments(panel.lock.value, "lock")
    if lock:
        out["lock"] = lock
    closing = _assignments(panel.closing.value, "closing")
    if closing:
        bad = [k for k, v in closing.items() if v not in (-1.0, 0.0, 1.0)]
        if bad:
            raise HandConfigError(
                f"closing signs must be -1, 0 or +1 ({', '.join(bad)})",
                source="the overrides panel",
                element="closing",
            )
        out["closing"] = {k: int(v) for k, v in closing.items()}
    return out


PANEL_FIELDS = ("palm_link", "fingertips", "approach_axis", "lock", "closing", "source")
"""The :class:`HandConfig` fields the panel edits; any other (a newer library's) is carried over unchanged."""


def overrides_config(panel: AnalysisPanel, current: HandConfig | None = None) -> HandConfig:
    """The panel's overrides, checked, keeping the fields of ``current`` that the panel does not edit.
    Raises :class:`HandConfigError`."""
    cfg = HandConfig.from_dict(overrides_dict(panel), source="the overrides panel")
    if current is None:
        return cfg
    keep = {
        f.name: getattr(current, f.name) for f in dataclasses.fields(current) if f.name not in PANEL_FIELDS
    }
    return dataclasses.replace(cfg, **keep)


def fill_overrides(panel: AnalysisPanel, hand: HandModel) -> None:
    """Show ``hand``'s links and its current overrides in the panel."""
    links = [lk.name for lk in hand.links if lk.collisions or lk.visuals]
    cfg = hand.config
    palm = cfg.palm_link if cfg.palm_link in links else AUTO_PALM
    panel.palm.options = (AUTO_PALM, *links)
    set_value(panel.palm, palm)
    set_value(panel.fingertips, ", ".join(cfg.fingertips or ()))
    axis = getattr(cfg, "approach_axis", None)
    set_value(panel.approach, "" if axis is None else ", ".join(f"{float(x):g}" for x in axis))
    set_value(panel.closing, ", ".join(f"{k}={v:+d}" if v else f"{k}=0" for k, v in cfg.closing.items()))
    set_value(panel.lock, ", ".join(f"{k}={v:g}" for k, v in cfg.lock.items()))


# -----------------------------------------------------------------------------------------------------
# 3D
# -----------------------------------------------------------------------------------------------------
def closing_arrows(
    hand: HandModel, q: np.ndarray, length: float = ARROW_LENGTH
) -> tuple[np.ndarray, np.ndarray]:
    """Arrows (N, 2, 3) in the wrist frame and their colours (N, 3): for a flex DoF, from its joint along the
    velocity its closing gives the fingertip of its finger (``closing_direction`` times the tip Jacobian's
    column); for a spread DoF, along its axis."""
    kin = hand.kinematics(torch.float64)
    qq = np.array(q, dtype=np.float64)
    poses = kin.link_poses(qq)[0].numpy()
    J = kin.tip_jacobians(qq)[0].numpy()  # (tips, 6, D)
    index = {n: i for i, n in enumerate(hand.link_names)}
    finger_of = {d: t for t, dofs in enumerate(hand.finger_dofs) for d in dofs}
    points, colors = [], []
    for d, name in enumerate(hand.dof_names):
        j = hand.joint(name)
        T = poses[index[j.child]]
        origin = T[:3, 3]
        if hand.roles[d] == "flex" and d in finger_of and hand.closing_direction[d] != 0:
            v, color = J[finger_of[d], :3, d] * hand.closing_direction[d], FLEX_COLOR
        elif hand.roles[d] == "spread":
            v, color = T[:3, :3] @ np.asarray(j.axis), SPREAD_COLOR
        else:
            continue
        n = float(np.linalg.norm(v))
        if n < 1e-9:
            continue
        points.append([origin, origin + v / n * length])
        colors.append(color)
    return np.array(points, dtype=np.float64).reshape(-1, 2, 3), np.array(colors, dtype=np.uint8).reshape(
        -1, 3
    )


class AnalysisDrawing:
    """The analysis of ``hand`` under ``prefix`` (its root at the wrist): palm centre, approach axis and grasp
    centre (fixed in the wrist frame), fingertips and closing arrows (at the shown ``q``)."""

    def __init__(
        self, scene: viser.SceneApi, hand: HandModel, prefix: str = "/analysis", *, visible: bool
    ) -> None:
        self.hand = hand
        self.prefix = prefix
        self._scene = scene
        self._q: np.ndarray | None = None
        self.root = scene.add_frame(prefix, show_axes=False, visible=visible)
        r = max(0.004, 0.08 * hand.standoff_scale)
        scene.add_icosphere(
            f"{prefix}/palm", radius=r, color=PALM_COLOR, opacity=0.6, position=hand.palm_centre
        )
        scene.add_label(f"{prefix}/palm_label", "palm", position=hand.palm_centre)
        axis = np.array([[hand.palm_surface, hand.grasp_centre]])
        scene.add_arrows(
            f"{prefix}/approach",
            axis,
            APPROACH_COLOR,
            shaft_radius=0.0015,
            head_radius=0.004,
            head_length=0.008,
        )
        scene.add_icosphere(
            f"{prefix}/grasp_centre", radius=0.003, color=APPROACH_COLOR, position=hand.grasp_centre
        )
        self.tips: viser.PointCloudHandle | None = None
        self.arrows: viser.ArrowsHandle | None = None

    @property
    def visible(self) -> bool:
        return bool(self.root.visible)

    def set_visible(self, visible: bool) -> None:
        if visible and not self.visible:
            self._q = None  # redraw at the next pose: q may have changed while hidden
        self.root.visible = visible

    def set_pose(self, T_world_wrist: np.ndarray, q: np.ndarray) -> None:
        """Root at the wrist; fingertips and arrows redrawn when ``q`` changed (only while visible)."""
        self.root.wxyz, self.root.position = pose_wxyz(T_world_wrist)
        if not self.visible or (self._q is not None and np.array_equal(self._q, q)):
            return
        self._q = np.array(q, dtype=np.float64)
        tips = self.hand.kinematics(torch.float64).tip_positions(self._q)[0].numpy()
        self.tips = self._scene.add_point_cloud(
            f"{self.prefix}/tips", points=tips, colors=TIP_COLOR, point_size=0.008, point_shape="circle"
        )
        points, colors = closing_arrows(self.hand, self._q)
        if len(points):
            self.arrows = self._scene.add_arrows(
                f"{self.prefix}/closing",
                points,
                colors,
                shaft_radius=0.001,
                head_radius=0.003,
                head_length=0.006,
            )

    def remove(self) -> None:
        self.root.remove()


class AnalysisView:
    """The shown hand's analysis: its drawing in the scene (one :class:`AnalysisDrawing` per hand), the
    panel's text and its override fields; call under the view's lock.

    Args:
        scene: the server's scene.
        panel: the "Hand analysis" widgets (``show`` says whether the drawing is visible).
    """

    def __init__(self, scene: viser.SceneApi, panel: AnalysisPanel) -> None:
        self._scene = scene
        self._panel = panel
        self.drawing: AnalysisDrawing | None = None

    def install(self, hand: HandModel) -> None:
        """A new hand: a new drawing, its analysis in the panel and its overrides in the fields."""
        if self.drawing is not None:
            self.drawing.remove()
        self.drawing = AnalysisDrawing(self._scene, hand, visible=bool(self._panel.show.value))
        fill_overrides(self._panel, hand)
        self._panel.summary.content = summary_markdown(hand)
        self._panel.roles.content = roles_markdown(hand)
        self._panel.unsure.content = unsure_markdown(hand)

    def show(self, visible: bool, T_world_wrist: np.ndarray, q: np.ndarray) -> None:
        """Draw (or hide) the analysis, at the wrist ``T_world_wrist`` (4, 4) and articulation ``q`` (D,)."""
        if self.drawing is not None:
            self.drawing.set_visible(visible)
            self.drawing.set_pose(T_world_wrist, q)

    def follow(self, T_world_wrist: np.ndarray, q: np.ndarray) -> None:
        """Move a visible drawing to the shown pose (``q`` (D,) of the drawing's hand; any other is skipped)."""
        d = self.drawing
        if d is not None and d.visible and len(q) == d.hand.dof:
            d.set_pose(T_world_wrist, q)
