"""Switching the shown hand or object: bundled choices, typed paths (checked by the path policy), uploads,
the hand analysis' overrides, and everything a switch resets.

:class:`HandObjectLoader` loads through :mod:`app._loading` (calls into :mod:`machagrasp.hand` and
:mod:`machagrasp.objects`), one hand at a time, then installs the result under the view's lock: the hands and
the object are redrawn (:class:`~app._live.LiveView`), the results made for the previous ones are dropped
(``on_change``), and the analysis and status line show the new hand.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from pathlib import Path

from machagrasp.export import hand_config_toml, save_hand_config
from machagrasp.hand import HandConfig, HandModel
from machagrasp.objects import ObjectModel

from ._access import PathPolicy
from ._analysis import AnalysisView
from ._archive import ArchiveLimits
from ._live import LiveView
from ._loading import (
    is_procedural_choice,
    load_hand_spec,
    load_hand_upload,
    load_object_spec,
    load_upload,
    overrides_file,
    reload_hand,
)
from ._state import HandOrigin, ViewState

WARNINGS_SHOWN = 3
"""The drawing's warnings (e.g. missing meshes) listed in the status line."""


class HandObjectLoader:
    """Loads hands and objects and puts them into the view.

    Args:
        state: the view whose hand and object change.
        live: redraws the hands and the object, and puts the wrist back at the default pose.
        analysis: the hand analysis panel and drawing.
        status: writes the status line under the hand and object choices.
        policy: which server paths a visitor may name.
        limits: the upload and unpacked sizes a zipped hand may have.
        max_upload_mb: the largest uploaded mesh.
        on_change: called under the view's lock with why (``"the hand changed"``, ``"the object changed"``)
            when results made for the previous hand or object must go.
    """

    def __init__(
        self,
        state: ViewState,
        live: LiveView,
        analysis: AnalysisView,
        status: Callable[[str], None],
        *,
        policy: PathPolicy,
        limits: ArchiveLimits,
        max_upload_mb: float,
        on_change: Callable[[str], None],
    ) -> None:
        self._state, self._live, self._analysis, self._status = state, live, analysis, status
        self._policy, self._limits, self._max_upload_mb = policy, limits, max_upload_mb
        self._on_change = on_change
        self._hand_lock = threading.Lock()
        """One hand load at a time (an upload's folder is removed only when no load is using it)."""

    @property
    def hand(self) -> HandModel:
        return self._state.hand

    def install(self) -> None:
        """Draw the view's own hand and object (the first time)."""
        st = self._state
        with st.lock:
            assert st.origin is not None
            self._live.show_object(st.obj)
            self._show_hand(st.hand, st.origin, follow_defaults=False)
        self._live.reset_wrist()

    # Hands -----------------------------------------------------------------------------------------
    def load_hand(self, name_or_path: str | Path) -> HandModel:
        """Switch to another hand (URDF path or bundled name; trusted: no path policy). Raises
        :class:`MachaGraspError`."""
        with self._hand_lock:
            return self._set_hand(*load_hand_spec(name_or_path))

    def load_hand_choice(self, text: str) -> HandModel:
        """A visitor's hand: a bundled name, or a typed URDF path checked by the policy (the path and every
        mesh it names) before anything is read. Raises :class:`MachaGraspError`."""
        with self._hand_lock:
            return self._set_hand(*load_hand_spec(text, policy=self._policy))

    def load_hand_archive(self, data: bytes, filename: str) -> HandModel:
        """Switch to a zipped hand (URDF + meshes) from an upload, unpacked into a private folder (see
        :mod:`app._archive`). Raises :class:`~machagrasp.errors.HandArchiveError` and the URDF's errors."""
        with self._hand_lock:
            hand, origin = load_hand_upload(data, filename, self._limits)
            try:
                return self._set_hand(hand, origin)
            except BaseException:
                assert origin.upload is not None
                origin.upload.remove()
                raise

    def apply_overrides(self, config: HandConfig) -> HandModel:
        """Reload the current hand with ``config`` in place of its ``.hand.toml`` (nothing is written).
        Raises :class:`~machagrasp.errors.HandConfigError` when it names links or joints the hand lacks."""
        with self._hand_lock:
            origin = self._state.origin
            assert origin is not None
            return self._set_hand(reload_hand(origin, config), origin)

    def save_overrides(self) -> tuple[str, Path | bytes]:
        """The current hand's overrides as ``<stem>.hand.toml``: written beside a URDF loaded from a path (returns
        ``(name, path)``), else returned as bytes for a download (a bundled or uploaded hand)."""
        with self._state.lock:
            hand, origin = self._state.hand, self._state.origin
        assert origin is not None
        target = overrides_file(origin, self._policy)
        if target is None:
            return f"{origin.urdf.stem}.hand.toml", hand_config_toml(hand.config).encode()
        path = save_hand_config(target, hand.config)
        return path.name, path

    def show_analysis(self, visible: bool) -> None:
        """Draw (or hide) the hand analysis in the scene."""
        st = self._state
        with st.lock:
            self._analysis.show(visible, st.T, st.primary.q)

    def remove_upload(self) -> None:
        """Remove an uploaded hand's private folder (the viewer stops)."""
        origin = self._state.origin
        if origin is not None and origin.upload is not None:
            origin.upload.remove()

    def _set_hand(self, hand: HandModel, origin: HandOrigin) -> HandModel:
        with self._state.lock:
            self._show_hand(hand, origin, follow_defaults=True)
        self._live.reset_wrist()
        return hand

    def _show_hand(self, hand: HandModel, origin: HandOrigin, *, follow_defaults: bool) -> None:
        """(Re)draw both hands for ``hand``; amplitudes back to zero, results cleared, read-outs refreshed; the
        previous upload's folder removed (under the lock)."""
        st = self._state
        previous, st.origin = st.origin, origin
        warn = self._live.show_hand(hand, follow_defaults=follow_defaults)
        self._on_change("the hand changed")
        self._analysis.install(hand)
        where = {
            "bundled": "bundled",
            "path": "from a path",
            "upload": f"uploaded ({origin.upload and origin.upload.name})",
        }
        self._status(
            f"Hand **{hand.name}** ({hand.dof} DoF, {where[origin.kind]}), object **{st.obj.name}**"
            + "".join(f"\n\n**Warning:** {w}" for w in warn[:WARNINGS_SHOWN])
        )
        if previous is not None and previous.upload is not None and previous.upload is not origin.upload:
            previous.upload.remove()

    # Objects ---------------------------------------------------------------------------------------
    def load_object(self, spec: str | Path, seed: int = 0) -> ObjectModel:
        """Switch to an object: a mesh path, a demo name, an object id (``procedural:<family>:<seed>``,
        ``mesh:<path>[@<scale>]``) or ``procedural/<family>`` (with ``seed``); trusted: no path policy.
        Raises :class:`MachaGraspError`."""
        return self._set_object(load_object_spec(spec, seed), str(spec))

    def load_object_choice(self, spec: str, seed: int = 0) -> ObjectModel:
        """A visitor's object: as :meth:`load_object`, with paths checked by the policy."""
        return self._set_object(load_object_spec(spec, seed, policy=self._policy), spec)

    def load_object_bytes(self, data: bytes, filename: str) -> ObjectModel:
        """Switch to an uploaded mesh, parsed in memory (size-limited). Raises :class:`MachaGraspError`."""
        return self._set_object(load_upload(data, filename, self._max_upload_mb), Path(filename).name)

    def _set_object(self, obj: ObjectModel, ref: str) -> ObjectModel:
        with self._state.lock:
            self._state.object_ref = obj.object_id if is_procedural_choice(ref) else ref
            self._live.show_object(obj)
            self._on_change("the object changed")
        self._live.reset_wrist()
        return obj
