"""Viewer update latency: wrist update -> new articulation sent, measured on a headless server.

``measure_update_latency(n)`` starts a :class:`~app.GraspViewer` on a free port (no browser), moves the wrist
``n`` times through the same path the gizmo callback takes, and reports the time from each wrist update to
the primary hand's articulation being flushed to the websocket (p50 / p95 / max, ms) and the server
process's peak RSS. ``machagrasp-viewer --bench [--n 50] [--json]`` prints the figures (``python -m
app.bench`` is the same command).
"""

from __future__ import annotations

import contextlib
import json
import socket
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import tyro

from machagrasp._procs import peak_rss_mb
from machagrasp.errors import ConfigError

from ._config import ViewerConfig
from ._predictor import Predictor, default_checkpoints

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


def measure_update_latency(
    n: int = 50,
    *,
    hand: str = "robotiq3f",
    object: str = "mug",
    checkpoint: Path | None = None,
    compare: Path | None = None,
    warmup: int = 5,
) -> dict[str, Any]:
    """Start the viewer headless, move the wrist ``n`` times, return latency percentiles and peak RSS.

    Models: ``checkpoint`` / ``compare`` when given, else the hand's default pair; when those files are not
    shipped yet, untrained models of the ``cpu`` preset (the same amount of computation per move), which
    the result says under ``models``.

    Returns:
        ``{"n", "p50_ms", "p95_ms", "max_ms", "mean_ms", "peak_rss_mb", "hand", "object", "models",
        "predictions", "compare_shown"}``.

    Raises:
        ConfigError: ``n < 1`` or ``warmup < 0``; the viewer's errors for a bad hand, object or checkpoint.
    """
    from ._viewer import GraspViewer

    if n < 1 or warmup < 0:
        raise ConfigError(
            f"need n >= 1 timed moves and warmup >= 0, got n={n}, warmup={warmup}", fix="pass --n 50"
        )
    predictor: Predictor | None = None
    cmp: Predictor | None = None
    source = "checkpoints"
    if checkpoint is None:
        kal, mse, label = default_checkpoints(Path(hand).stem)
        if kal.is_file():
            checkpoint, compare = kal, compare or (mse if mse.is_file() else None)
            source = f"default checkpoints ({label})"
        else:
            from machagrasp.model import ModelConfig
            from machagrasp.predict import MachaGrasp

            predictor = MachaGrasp.untrained(ModelConfig.cpu(), "KAL", seed=0)
            cmp = MachaGrasp.untrained(ModelConfig.cpu(), "MSE", seed=1)
            source = "untrained cpu-preset models (no shipped checkpoints found)"
    config = ViewerConfig(
        hand=hand, object=object, checkpoint=checkpoint, compare=compare, host="127.0.0.1", port=free_port()
    )
    viewer = GraspViewer(config, predictor=predictor, compare=cmp)
    try:
        T0 = viewer.T_object_wrist
        for T in _wrist_path(T0, warmup):
            viewer.set_wrist(T, wait=True)
        before = viewer.n_predictions
        mark = len(viewer.latencies_ms)
        for T in _wrist_path(T0, n):
            viewer.set_wrist(T, wait=True)
        lat = np.array(list(viewer.latencies_ms)[mark:])
        predicted = viewer.n_predictions - before
        models = [f"{s.label}" for s in viewer.slots.values() if s.predictor is not None]
    finally:
        viewer.stop()
    return {
        "n": len(lat),
        "p50_ms": round(float(np.percentile(lat, 50)), 2),
        "p95_ms": round(float(np.percentile(lat, 95)), 2),
        "max_ms": round(float(lat.max()), 2),
        "mean_ms": round(float(lat.mean()), 2),
        "peak_rss_mb": peak_rss_mb(),
        "hand": hand,
        "object": object,
        "models": f"{' + '.join(models)} from {source}",
        "predictions": int(predicted),
        "compare_shown": len(models) > 1,
    }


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
    json: Annotated[bool, tyro.conf.arg(name="json")] = False
    """Print one JSON object instead of the text lines."""


def figure_lines(result: dict[str, Any]) -> list[str]:
    """The figures of :func:`measure_update_latency` as text: latency p50 / p95 / max and peak RSS."""
    r = result
    return [
        f"bench viewer: {r['hand']} / {r['object']}, {r['n']} wrist moves ({r['models']})",
        f"  update latency p50 {r['p50_ms']} ms, p95 {r['p95_ms']} ms, max {r['max_ms']} ms",
        f"  server peak RSS {r['peak_rss_mb']} MB",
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
        )
    if args.json:
        print(json.dumps({"bench": "viewer", **result}))
    else:
        print("\n".join(figure_lines(result)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
