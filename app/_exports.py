"""The export panel: which grasp is shown (with the hold result of exactly that pose), the names of the
downloaded files, and the "copy as Python" box; the files themselves are :mod:`machagrasp.export`'s."""

from __future__ import annotations

import html
import re

import numpy as np

from machagrasp.errors import MachaGraspError
from machagrasp.export import Grasp, python_snippet

from ._panels import MODE_LIVE
from ._state import ViewState


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("._") or "grasp"


def file_stem(state: ViewState) -> str:
    return f"{_safe(state.hand.name)}__{_safe(state.obj.name)}"


def current_grasp(state: ViewState) -> Grasp:
    """The main hand as shown, with the hold result of exactly this wrist pose and articulation: the last hold
    test's, or the gallery's when a gallery row is shown; call under ``state.lock``."""
    st, slot = state, state.primary
    T, q = st.T.copy(), slot.q.copy()
    if q.shape != (st.hand.dof,):
        raise MachaGraspError("the hand has no articulation to export yet", fix="move the wrist or a slider")
    sel = st.gallery.selected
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


def snippet(state: ViewState) -> str:
    """The "copy as Python" script of the grasp shown."""
    g = current_grasp(state)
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
