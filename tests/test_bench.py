"""``machagrasp bench ...``: every benchmark runs with tiny sizes, prints its figures and a peak-RSS figure."""

from __future__ import annotations

import json

import pytest

from machagrasp.cli import main


def _run_json(capsys, *argv: str) -> dict:
    assert main(["bench", *argv, "--json"]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    result = json.loads(out[-1])
    assert result["peak_rss_mb"] > 0
    return result


def test_bench_hold(capsys):
    r = _run_json(capsys, "hold", "--hand", "barrett", "--n", "6", "--per-object", "3", "--workers", "1")
    assert r["n"] == 6 and r["protocol"] == "strict"
    assert set(r["runs"]) == {"default", "early_success=False", "timestep=0.002"}
    for run in r["runs"].values():
        assert run["tests_per_second"] > 0 and 0 <= run["successes"] <= 6
    for a in r["agreement"].values():
        assert a["n"] == 6 and a["agree"] + a["pass_only_default"] + a["pass_only_other"] == 6
    # early exit on success only shortens the pulls
    assert r["runs"]["default"]["mean_steps"] <= r["runs"]["early_success=False"]["mean_steps"]
    assert r["peak_rss_workers_mb"] > 0


def test_bench_hold_from_data_with_two_workers(capsys, tmp_path):
    data = tmp_path / "d"
    args = ["synth", "--out", str(data), "--hands", "barrett", "--objects", "procedural:2,3"]
    assert main([*args, "--proposals-per-object", "2", "--points", "128", "--workers", "1"]) == 0
    capsys.readouterr()
    assert (
        main(["bench", "hold", "--hand", "barrett", "--data", str(data), "--n", "4", "--workers", "2"]) == 0
    )
    text = capsys.readouterr().out
    assert "tests/s" in text and "agree" in text and "peak RSS:" in text and "MB" in text
    # the workers finish in any order: the figures must not depend on it
    here = _run_json(capsys, "hold", "--hand", "barrett", "--data", str(data), "--n", "4", "--workers", "1")
    pool = _run_json(capsys, "hold", "--hand", "barrett", "--data", str(data), "--n", "4", "--workers", "2")
    assert here["n"] == pool["n"] > 0
    assert pool["agreement"] == here["agreement"]
    for name, run in here["runs"].items():
        assert (pool["runs"][name]["successes"], pool["runs"][name]["mean_steps"]) == (
            run["successes"],
            run["mean_steps"],
        )
    assert pool["peak_rss_workers_mb"] > 0


def test_bench_viewer_is_not_a_library_command(capsys):
    """The viewer benchmark belongs to the app (``machagrasp-viewer --bench``): the library does not load it."""
    assert main(["bench", "viewer"]) == 2
    assert "unknown command" in capsys.readouterr().err
    import machagrasp.bench

    assert not hasattr(machagrasp.bench, "bench_viewer_main")


def test_bench_synth(capsys):
    r = _run_json(capsys, "synth", "--hands", "barrett", "--objects", "procedural:1,0", "--proposals", "2")
    h = r["per_hand"]["barrett"]
    assert h["attempts"] == 2 and 0 <= h["stable"] <= 2 and h["cpu_seconds"] > 0
    assert h["yield"] == pytest.approx(h["stable"] / 2)
    if h["stable"]:
        assert h["stable_per_cpu_hour"] == pytest.approx(h["stable"] / h["cpu_seconds"] * 3600, rel=0.01)
    best = r["per_generator"]["best_of_n"]["barrett"]
    assert r["per_generator"]["oracle"]["barrett"] == h and r["preshapes"] == 4
    assert best["attempts"] == 2 and 0 <= best["stable"] <= 2
    assert best["cpu_seconds"] > h["cpu_seconds"]  # up to four closings and tests per proposal


def test_bench_proposals(capsys):
    r = _run_json(capsys, "proposals", "--hand", "allegro", "--n", "40", "--objects", "procedural:2,0")
    assert r["proposals"] == 40 and r["candidates"] >= 40
    assert r["proposals_per_second"] > 0 and 0 <= r["rejection_rate"] < 1
    assert main(["bench", "proposals", "--n", "10", "--objects", "procedural:1,0"]) == 0
    text = capsys.readouterr().out
    assert "proposals/s" in text and "rejection rate" in text and "peak RSS:" in text


def test_bench_predict(capsys):
    r = _run_json(capsys, "predict", "--repeats", "5", "--batch", "32", "--oracle-proposals", "2")
    assert r["latency_batch1_ms"] > 0 and r["throughput_grasps_per_second"] > 0 and r["from_mesh_ms"] > 0
    assert r["torch_threads"] == 1 and r["torch_interop_threads"] >= 1
    assert "untrained" in r["model_source"] or "checkpoint" in r["model_source"]
    assert r["oracle"]["proposals"] == 2
    # each target's verdict is the reported figure against it, exactly (no rounding gap between them)
    meets = r["meets"]
    assert meets["latency"] == (r["latency_batch1_p90_ms"] <= r["target_latency_ms"])
    assert meets["network_only_latency"] == (
        r["network_only_latency_batch1_ms"] <= r["target_network_only_latency_ms"]
    )
    assert meets["throughput"] == (r["throughput_grasps_per_second"] >= r["target_throughput"])
    assert meets["from_mesh"] == (r["from_mesh_ms"] <= r["target_from_mesh_ms"])
    assert main(["bench", "predict", "--repeats", "3", "--batch", "8", "--oracle-proposals", "2"]) == 0
    text = capsys.readouterr().out
    assert "p90 (target <= 3 ms)" in text and "batch 1 (target <= 2 ms)" in text and "targets: " in text


def test_bench_predict_with_fewer_poses_than_the_sixteen_it_cycles(capsys):
    """With --batch under 16, the batch-1 latency over the proposals cycles over the poses there are."""
    r = _run_json(capsys, "predict", "--repeats", "20", "--batch", "4", "--oracle-proposals", "2")
    assert r["latency_batch1_ms"] > 0 and r["throughput_grasps_per_second"] > 0


def test_bench_predict_best_times_the_selection_per_stage(capsys):
    """--best N: from the mesh file to the score's top-1 over N proposals x K hypotheses, per stage."""
    r = _run_json(capsys, "predict", "--best", "4", "--k", "2", "--best-repeats", "1")
    assert r["bench"] == "predict --best" and r["hypotheses"] == 2 and r["prior"] == 0
    assert r["candidates"] == 2 * r["proposals"] and 0 < r["proposals"] <= 4
    assert set(r["stage_ms"]) == {"proposals", "candidates", "features", "score"}
    assert r["per_object_ms"] >= sum(r["stage_ms"].values()) - 0.5
    assert r["meets"]["per_object"] == (r["per_object_ms"] <= r["target_per_object_ms"])
    assert r["ranker"] == "score" and r["top1"].startswith("P(hold) 0.")


def test_bench_predict_best_ranks_by_epsilon_without_a_score(capsys):
    from machagrasp.predict import checkpoints_dir

    plain = checkpoints_dir() / "kal.safetensors"
    r = _run_json(capsys, "predict", "--best", "2", "--best-repeats", "1", "--checkpoint", str(plain))
    assert r["ranker"] == "epsilon" and r["top1"].startswith("ε ")
