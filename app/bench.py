"""Viewer update latency: wrist update -> new articulation sent, measured on a headless server.

``measure_update_latency(n)`` starts a :class:`~app.GraspViewer` on a free port (no browser), moves the wrist
``n`` times through the same path the gizmo callback takes, and reports the time from each wrist update to
the primary hand's articulation being flushed to the websocket (p50 / p95 / max, ms) and the server
process's peak RSS. ``machagrasp-viewer --bench [--n 50] [--json]`` prints the figures (``python -m
app.bench`` is the same command).

``--clients N`` adds a bounded load test on loopback (:func:`measure_drag_load`): N websocket clients (no
browser: :class:`WsClient` speaks viser's protocol) each drag the wrist gizmo at ``--hz`` for ``--seconds``,
once with one client and once with N, and the same latency is reported for the updates the viewer applied
(the rest were coalesced: the newest pose wins). ``--no-compare`` hides the compare hand.
"""

from __future__ import annotations

import contextlib
import json
import socket
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import msgspec
import numpy as np
import tyro

from machagrasp.errors import ConfigError
from machagrasp.procs import peak_rss_mb

from ._config import ViewerConfig
from ._predictor import Predictor, default_checkpoints

if TYPE_CHECKING:
    from ._viewer import GraspViewer

PROG = "machagrasp-viewer --bench"


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port free on ``host`` right now (for a test or benchmark server)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


def _wrist_path(T0: np.ndarray, n: int) -> list[np.ndarray]:
    """``n`` poses circling ``T0``: 1 cm translations and a few degrees of roll, like a slow drag."""
    out = []
    for i in range(n):
        phase = 2 * np.pi * i / max(n, 1)
        T = T0.copy()
        T[:3, 3] += 0.01 * np.array([np.cos(phase), np.sin(phase), 0.3 * np.sin(2 * phase)])
        c, s = np.cos(0.05 * np.sin(phase)), np.sin(0.05 * np.sin(phase))
        T[:3, :3] = T0[:3, :3] @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        out.append(T)
    return out


def _percentiles(lat: np.ndarray) -> dict[str, float]:
    if len(lat) == 0:
        return {
            "p50_ms": float("nan"),
            "p95_ms": float("nan"),
            "max_ms": float("nan"),
            "mean_ms": float("nan"),
        }
    return {
        "p50_ms": round(float(np.percentile(lat, 50)), 2),
        "p95_ms": round(float(np.percentile(lat, 95)), 2),
        "max_ms": round(float(lat.max()), 2),
        "mean_ms": round(float(lat.mean()), 2),
    }


class WsClient:
    """A bare websocket client of a viser server: it sends viser messages and drains (discards) what the
    server sends, as a browser tab reads them. For the load test and the upload guard's tests.

    Args:
        url: ``http://host:port`` of the viewer.
    """

    def __init__(self, url: str) -> None:
        import viser
        from websockets.sync.client import connect

        protocol: Any = f"viser-v{viser.__version__}"
        self._ws = connect(url.replace("http://", "ws://"), subprotocols=[protocol], max_size=None)
        self.received = 0
        """Messages the server sent (each a batch of viser messages)."""
        self._reader = threading.Thread(target=self._drain, name="machagrasp-ws-client", daemon=True)
        self._reader.start()

    def _drain(self) -> None:
        try:
            for _ in self._ws:
                self.received += 1
        except Exception:  # the connection closed
            pass

    def send(self, message_type: str, **fields: Any) -> None:
        """Send one message, e.g. ``send("TransformControlsUpdateMessage", name="/wrist", ...)``."""
        self._ws.send(msgspec.msgpack.encode({"type": message_type, **fields}))

    def drag(self, T: np.ndarray, name: str = "/wrist") -> None:
        """What a browser sends while the wrist gizmo is dragged to ``T`` (4, 4)."""
        from machagrasp.sim import pose_to_wxyz

        position, wxyz = pose_to_wxyz(T)
        self.send(
            "TransformControlsUpdateMessage",
            name=name,
            wxyz=wxyz.tolist(),
            position=position.tolist(),
            owner="",
        )

    def close(self) -> None:
        self._ws.close()
        self._reader.join(timeout=5.0)


def _wait_for_backlog(conns: list[WsClient], timeout: float = 20.0) -> None:
    """Until every new client has received the scene (the server sends it on connection) and gone quiet."""
    deadline, last, quiet_since = time.monotonic() + timeout, -1, time.monotonic()
    while time.monotonic() < deadline:
        total = sum(c.received for c in conns)
        if total != last or any(c.received == 0 for c in conns):
            last, quiet_since = total, time.monotonic()
        elif time.monotonic() - quiet_since > 0.5:
            return
        time.sleep(0.05)


def measure_drag_load(
    viewer: GraspViewer, clients: int = 5, hz: float = 10.0, seconds: float = 5.0
) -> dict[str, Any]:
    """``clients`` websocket clients each drag the wrist gizmo of the running ``viewer`` at ``hz`` for
    ``seconds`` (their paths interleaved); returns the latency of the updates the viewer applied.

    Returns:
        ``{"clients", "hz", "seconds", "sent", "applied", "p50_ms", "p95_ms", "max_ms", "mean_ms",
        "last_pose_is_a_sent_one", "idle_after", "errors"}``: ``applied`` <= ``sent`` (bursts coalesce into the
        newest pose); ``last_pose_is_a_sent_one``: the wrist ended at one of the poses sent (no torn state).

    Raises:
        ConfigError: ``clients < 1``, ``hz <= 0`` or ``seconds <= 0``.
    """
    if clients < 1 or hz <= 0 or seconds <= 0:
        raise ConfigError(f"need clients >= 1, hz > 0, seconds > 0, got {clients}, {hz}, {seconds}")
    T0 = viewer.T_object_wrist
    n = max(1, round(hz * seconds))
    poses = _wrist_path(T0, n * clients)
    paths = [poses[c::clients] for c in range(clients)]
    conns = [WsClient(viewer.url) for _ in range(clients)]
    _wait_for_backlog(conns)
    errors: list[str] = []
    viewer.wait_idle(10.0)
    mark, t_start = len(viewer.latencies_ms), time.perf_counter()

    def run(c: int) -> None:
        try:
            for i, T in enumerate(paths[c]):
                time.sleep(max(0.0, t_start + (i + c / clients) / hz - time.perf_counter()))
                conns[c].drag(T)
        except Exception as e:
            errors.append(f"client {c}: {type(e).__name__}: {e}")

    threads = [threading.Thread(target=run, args=(c,), daemon=True) for c in range(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    time.sleep(0.3)  # the last messages reach the server
    idle = viewer.wait_idle(30.0)
    lat = np.array(list(viewer.latencies_ms)[mark:])
    final = viewer.T_object_wrist
    for conn in conns:
        conn.close()
    return {
        "clients": clients,
        "hz": hz,
        "seconds": seconds,
        "sent": len(poses),
        "applied": len(lat),
        **_percentiles(lat),
        "last_pose_is_a_sent_one": bool(any(np.allclose(final, T, atol=1e-6) for T in poses)),
        "idle_after": idle,
        "errors": errors,
    }


def _models_for(
    hand: str, checkpoint: Path | None, compare: Path | None
) -> tuple[Path | None, Path | None, Predictor | None, Predictor | None, str]:
    """The checkpoints (or untrained stand-ins) :func:`measure_update_latency` runs with, and what they are."""
    if checkpoint is not None:
        return checkpoint, compare, None, None, "checkpoints"
    from machagrasp.hand import load_hand

    kal, mse, label = default_checkpoints(load_hand(hand))
    if kal.is_file():
        return kal, compare or (mse if mse.is_file() else None), None, None, f"default checkpoints ({label})"
    from machagrasp.model import ModelConfig
    from machagrasp.predict import MachaGrasp

    predictor = MachaGrasp.untrained(ModelConfig.cpu(), "KAL", seed=0)
    cmp = MachaGrasp.untrained(ModelConfig.cpu(), "MSE", seed=1)
    return None, None, predictor, cmp, "untrained cpu-preset models (no shipped checkpoints found)"


def measure_update_latency(
    n: int = 50,
    *,
    hand: str = "robotiq3f",
    object: str = "mug",
    checkpoint: Path | None = None,
    compare: Path | None = None,
    warmup: int = 5,
    show_compare: bool = True,
    clients: int = 0,
    hz: float = 10.0,
    seconds: float = 5.0,
) -> dict[str, Any]:
    """Start the viewer headless, move the wrist ``n`` times, return latency percentiles and peak RSS; with
    ``clients`` > 0, also the drag load test (:func:`measure_drag_load`) with 1 and with ``clients`` clients.

    Models: ``checkpoint`` / ``compare`` when given, else the hand's default pair; when those files are not
    shipped yet, untrained models of the ``cpu`` preset (the same amount of computation per move), which
    the result says under ``models``. ``show_compare=False`` hides the compare hand.

    Returns:
        ``{"n", "p50_ms", "p95_ms", "max_ms", "mean_ms", "peak_rss_mb", "hand", "object", "models",
        "predictions", "compare_shown"}``, and with clients ``"load"``: ``[1 client, N clients]``.

    Raises:
        ConfigError: ``n < 1`` or ``warmup < 0``; the viewer's errors for a bad hand, object or checkpoint.
    """
    from ._viewer import GraspViewer

    if n < 1 or warmup < 0:
        raise ConfigError(
            f"need n >= 1 timed moves and warmup >= 0, got n={n}, warmup={warmup}", fix="pass --n 50"
        )
    checkpoint, compare, predictor, cmp, source = _models_for(hand, checkpoint, compare)
    config = ViewerConfig(
        hand=hand, object=object, checkpoint=checkpoint, compare=compare, host="127.0.0.1", port=free_port()
    )
    viewer = GraspViewer(config, predictor=predictor, compare=cmp)
    try:
        if not show_compare:
            viewer.set_compare(visible=False)
        T0 = viewer.T_object_wrist
        for T in _wrist_path(T0, warmup):
            viewer.set_wrist(T, wait=True)
        before, mark = viewer.n_predictions, len(viewer.latencies_ms)
        for T in _wrist_path(T0, n):
            viewer.set_wrist(T, wait=True)
        lat = np.array(list(viewer.latencies_ms)[mark:])
        predicted = viewer.n_predictions - before
        models = [
            f"{s.label} (best hypothesis by its success score)" if viewer.models.scored(s) else s.label
            for s in viewer.state.visible_slots()
        ]
        load = [measure_drag_load(viewer, c, hz, seconds) for c in (1, clients)] if clients > 0 else None
    finally:
        viewer.stop()
    out: dict[str, Any] = {
        "n": len(lat),
        **_percentiles(lat),
        "peak_rss_mb": peak_rss_mb(),
        "hand": hand,
        "object": object,
        "models": f"{' + '.join(models)} from {source}",
        "predictions": int(predicted),
        "compare_shown": len(models) > 1,
    }
    if load is not None:
        out["load"] = load
    return out


@dataclass(frozen=True)
class BenchArgs:
    """Options of ``machagrasp-viewer --bench``."""

    n: int = 50
    """Wrist moves to time."""
    hand: str = "robotiq3f"
    """A URDF path or a bundled hand name."""
    object: str = "mug"
    """An object mesh path, a demo object name or an object id (``procedural:<family>:<seed>``)."""
    checkpoint: Path | None = None
    """The main model (default: the hand's KAL checkpoint, or an untrained model where none is shipped)."""
    compare: Path | None = None
    """The compare model (default: the hand's MSE checkpoint, or an untrained model)."""
    warmup: int = 5
    """Untimed wrist moves first (model caches, websocket)."""
    show_compare: bool = True
    """Draw (and predict) the compare hand on every move (``--no-show-compare``: the main hand only)."""
    clients: int = 0
    """Also run the drag load test: 1, then this many websocket clients dragging the wrist at once (0: no)."""
    hz: float = 10.0
    """Drag messages per second and client in the load test."""
    seconds: float = 5.0
    """Length of each load test."""
    json: Annotated[bool, tyro.conf.arg(name="json")] = False
    """Print one JSON object instead of the text lines."""


def figure_lines(result: dict[str, Any]) -> list[str]:
    """The figures of :func:`measure_update_latency` as text: latency p50 / p95 / max and peak RSS."""
    r = result
    return [
        f"bench viewer: {r['hand']} / {r['object']}, {r['n']} wrist moves ({r['models']})",
        f"  update latency p50 {r['p50_ms']} ms, p95 {r['p95_ms']} ms, max {r['max_ms']} ms",
        f"  server peak RSS {r['peak_rss_mb']} MB",
    ] + [
        f"  {x['clients']} client(s) dragging at {x['hz']:g} Hz for {x['seconds']:g} s: {x['applied']} of {x['sent']} "
        f"poses applied (the rest coalesced), latency p50 {x['p50_ms']} ms, p95 {x['p95_ms']} ms, max {x['max_ms']} ms"
        for x in r.get("load") or []
    ]


def main(argv: list[str] | None = None) -> int:
    """``machagrasp-viewer --bench [options]``: time the viewer's wrist updates and print the figures."""
    args = tyro.cli(
        BenchArgs,
        args=argv,
        prog=PROG,
        description="Viewer update latency (wrist move -> articulation sent) and the server's peak RSS.",
    )
    with contextlib.redirect_stdout(sys.stderr):  # the server's banner must not mix with the figures
        result = measure_update_latency(
            args.n,
            hand=args.hand,
            object=args.object,
            checkpoint=args.checkpoint,
            compare=args.compare,
            warmup=args.warmup,
            show_compare=args.show_compare,
            clients=args.clients,
            hz=args.hz,
            seconds=args.seconds,
        )
    if args.json:
        print(json.dumps({"bench": "viewer", **result}))
    else:
        print("\n".join(figure_lines(result)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
