"""The export panel: which grasp is shown (with the hold result of exactly that pose), the names of the
downloaded files, and the "copy as Python" box; the files themselves are :mod:`machagrasp.export`'s."""

from __future__ import annotations

import html
import re
from typing import Protocol

import numpy as np

from machagrasp.errors import MachaGraspError
from machagrasp.export import Grasp, gallery_npz, grasp_json, mjcf_scene, python_snippet

from ._panels import MODE_LIVE, ExportPanel
from ._state import ViewState


class ShownGallery(Protocol):
    """What the exports read of the grasp gallery (:class:`app._gallery_panel.GraspGallery` is one)."""

    @property
    def selected(self) -> Grasp | None:
        """The gallery grasp the scene shows (``None``: the live view)."""
        ...

    def grasps(self) -> list[Grasp]:
        """The gallery's grasps, best first."""
        ...


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("._") or "grasp"


def file_stem(state: ViewState) -> str:
    return f"{_safe(state.hand.name)}__{_safe(state.obj.name)}"


def current_grasp(state: ViewState, selected: Grasp | None = None) -> Grasp:
    """The main hand as shown, with the hold result of exactly this wrist pose and articulation: the last hold
    test's, or the gallery's when the gallery row ``selected`` is shown; call under ``state.lock``."""
    st, slot = state, state.primary
    T, q = st.T.copy(), slot.q.copy()
    if q.shape != (st.hand.dof,):
        raise MachaGraspError("the hand has no articulation to export yet", fix="move the wrist or a slider")
    sel = selected
    if sel is not None and np.array_equal(sel.T_object_wrist, T) and np.array_equal(sel.q, q):
        return sel
    result = None
    o = slot.outcome
    if o is not None and o.result is not None:
        same = np.array_equal(o.task.T_object_wrist, T) and np.array_equal(o.task.q, q)
        result = o.result if same and o.task.hand is st.hand and o.task.obj is st.obj else None
    live = st.mode == MODE_LIVE and slot.predictor is not None
    return Grasp(
        st.hand,
        st.obj,
        T,
        q,
        result,
        amplitudes=slot.amplitudes.copy() if slot.predictor is not None else None,
        model=slot.label if live else None,
    )


def snippet(state: ViewState, selected: Grasp | None = None) -> str:
    """The "copy as Python" script of the grasp shown (see :func:`current_grasp`)."""
    g = current_grasp(state, selected)
    origin = state.origin
    hand_ref = origin.ref if origin is not None else state.hand.source
    return python_snippet(
        g,
        hand_ref=hand_ref,
        object_ref=state.object_ref or state.obj.object_id,
        checkpoint=state.primary.checkpoint,
    )


def snippet_html(code: str, note: str) -> str:
    """A read-only text box with the snippet and a button that copies it (works without a secure context)."""
    rows = min(28, code.count("\n") + 1)
    copy = (
        "const t=this.parentElement.querySelector('textarea');t.select();"
        "let ok=false;try{ok=document.execCommand('copy');}catch(e){}"
        "if(!ok&&navigator.clipboard){navigator.clipboard.writeText(t.value);ok=true;}"
        "this.textContent=ok?'Copied':'Select and copy (Ctrl+C)';"
    )
    return (
        '<div style="font-size:0.8em">'
        f'<button type="button" onclick="{html.escape(copy)}" style="margin-bottom:4px">Copy to clipboard</button>'
        f'<textarea readonly rows="{rows}" spellcheck="false" '
        'style="width:100%;font-family:monospace;font-size:0.95em;white-space:pre;overflow:auto">'
        f"{html.escape(code)}</textarea>"
        f"<div>{html.escape(note)}</div></div>"
    )


class Exports:
    """The export panel's files: ``(file name, bytes)`` for a download, and the snippet box.

    Args:
        state: the view exported (read under its lock).
        panel: the "Export" widgets.
        gallery: the grasp gallery (its grasps, and the row shown).
    """

    def __init__(self, state: ViewState, panel: ExportPanel, gallery: ShownGallery) -> None:
        self._state, self._panel, self._gallery = state, panel, gallery

    def current_grasp(self) -> Grasp:
        """The main hand as shown, with the hold result of exactly this pose and articulation if it was tested."""
        with self._state.lock:
            return current_grasp(self._state, self._gallery.selected)

    def json(self) -> tuple[str, bytes]:
        """``(file name, JSON)`` of the grasp shown."""
        st = self._state
        with st.lock:
            g, stem, ckpt = current_grasp(st, self._gallery.selected), file_stem(st), st.primary.checkpoint
        return f"{stem}_grasp.json", grasp_json(g, checkpoint=ckpt).encode()

    def mjcf(self) -> tuple[str, bytes]:
        """``(file name, MJCF)``: the hold test's MuJoCo scene with a keyframe at the grasp shown."""
        st = self._state
        with st.lock:
            g, stem = current_grasp(st, self._gallery.selected), file_stem(st)
        return f"{stem}_grasp.xml", mjcf_scene(g).encode()

    def gallery(self) -> tuple[str, bytes]:
        """``(file name, .npz)`` of the gallery, best first. Raises :class:`MachaGraspError` when it is empty."""
        with self._state.lock:
            grasps, stem = self._gallery.grasps(), file_stem(self._state)
        if not grasps:
            raise MachaGraspError("the gallery is empty", fix="fill it first (Grasp gallery → Fill gallery)")
        return f"{stem}_gallery.npz", gallery_npz(grasps)

    def snippet(self) -> str:
        """A Python script that rebuilds the grasp shown with the public API (and shows it in the panel)."""
        st = self._state
        with st.lock:
            code = snippet(st, self._gallery.selected)
            origin = st.origin
        note = (
            "unzip the uploaded hand beside the script first"
            if origin is not None and origin.kind == "upload"
            else ""
        )
        self._panel.snippet.content = snippet_html(code, note)
        return code
