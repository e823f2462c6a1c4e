"""``machagrasp-viewer [--hand HAND] [--object MESH] [--checkpoint CKPT] [--compare CKPT] [--host H] [--port P]``."""

from __future__ import annotations

import signal
import sys
import time

import tyro

from machagrasp.errors import MachaGraspError

from ._config import ViewerConfig


def main(argv: list[str] | None = None) -> int:
    """Start the grasp explorer and serve until Ctrl-C."""
    config = tyro.cli(ViewerConfig, args=argv, description="MachaGrasp grasp explorer (a viser web app).")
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


if __name__ == "__main__":
    sys.exit(main())
