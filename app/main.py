"""``machagrasp-viewer [--hand HAND] [--object MESH] [--checkpoint CKPT] [--compare CKPT] [--host H] [--port P]``
serves the grasp explorer; ``machagrasp-viewer --bench [--n N] [--json] ...`` times its wrist updates instead
(:mod:`app.bench`)."""

from __future__ import annotations

import signal
import sys
import time

import tyro

from machagrasp.errors import MachaGraspError

from ._config import ViewerConfig

BENCH_FLAG = "--bench"
DESCRIPTION = (
    "MachaGrasp grasp explorer (a viser web app). "
    f"`machagrasp-viewer {BENCH_FLAG} [--n N] [--json]` measures its update latency and peak RSS instead "
    f"(options: `machagrasp-viewer {BENCH_FLAG} --help`)."
)


def main(argv: list[str] | None = None) -> int:
    """Start the grasp explorer and serve until Ctrl-C; with ``--bench``, run the latency benchmark."""
    args = list(sys.argv[1:] if argv is None else argv)
    if BENCH_FLAG in args:
        args.remove(BENCH_FLAG)
        return _bench(args)
    config = tyro.cli(ViewerConfig, args=args, description=DESCRIPTION)
    print(f"MachaGrasp viewer: loading {config.hand} and {config.object} …", flush=True)
    from ._viewer import GraspViewer  # torch and viser load here, after --help

    try:
        viewer = GraspViewer(config)
    except MachaGraspError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except OSError as e:  # e.g. the port is taken
        print(f"error: cannot serve on {config.host}:{config.port} ({e})", file=sys.stderr)
        return 2
    print(f"MachaGrasp viewer: open {viewer.url}", flush=True)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))  # `kill` stops it as cleanly as Ctrl-C
    try:
        while True:
            time.sleep(3600.0)
    except (KeyboardInterrupt, SystemExit):
        pass
    finally:
        viewer.stop()
    return 0


def _bench(args: list[str]) -> int:
    """``machagrasp-viewer --bench``: exit code 2 and a one-line error on bad input, like the server."""
    from . import bench  # torch and viser load here, not for the server's --help

    try:
        return bench.main(args)
    except MachaGraspError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
