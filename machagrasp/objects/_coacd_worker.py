"""Run CoACD in a child process: ``python _coacd_worker.py IN.npz OUT.npz PARAMS_JSON``.

A separate process lets the caller enforce a wall-clock limit and survive a crash inside CoACD's C++ code.
This file imports only numpy and coacd (not the machagrasp package), so the child starts in a fraction of a
second.

IN.npz holds ``vertices`` (V, 3) float64 and ``faces`` (F, 3) int32; OUT.npz receives the parts concatenated:
``vertices`` (sum V_i, 3) float64, ``faces`` (sum F_i, 3) int64 with per-part indices, ``vertex_counts`` (P,)
and ``face_counts`` (P,) int64.
"""

from __future__ import annotations

import json
import sys

import numpy as np


def run(in_path: str, out_path: str, params: dict[str, object]) -> int:
    """Decompose the mesh in ``in_path``, write the parts to ``out_path``; returns the number of parts."""
    import coacd

    coacd.set_log_level("error")
    with np.load(in_path) as data:
        mesh = coacd.Mesh(
            np.asarray(data["vertices"], dtype=np.float64), np.asarray(data["faces"], dtype=np.int32)
        )
    parts = coacd.run_coacd(mesh, **params)  # list of [vertices (n, 3), faces (m, 3)]
    vertices = [np.asarray(v, dtype=np.float64).reshape(-1, 3) for v, _ in parts]
    faces = [np.asarray(f, dtype=np.int64).reshape(-1, 3) for _, f in parts]
    np.savez(
        out_path,
        vertices=np.concatenate(vertices) if vertices else np.zeros((0, 3)),
        faces=np.concatenate(faces) if faces else np.zeros((0, 3), dtype=np.int64),
        vertex_counts=np.array([len(v) for v in vertices], dtype=np.int64),
        face_counts=np.array([len(f) for f in faces], dtype=np.int64),
    )
    return len(parts)


if __name__ == "__main__":
    run(sys.argv[1], sys.argv[2], json.loads(sys.argv[3]))
