"""Generate and select: the scored-decode data set (candidates of every generator, one decode, strict
labels, training objects only, resumable)."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
import torch

from machagrasp._selection_cli import load_generator
from machagrasp.checkpoint import save_checkpoint
from machagrasp.data import object_split, read_manifest
from machagrasp.errors import DataError
from machagrasp.model import MachaGraspNet, ModelConfig
from machagrasp.selection import GENERATORS, ScoredConfig, load_scored, synthesise_scored
from machagrasp.selection._scored import training_objects

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "static_assets" / "data"


@pytest.fixture(scope="module")
def generator(tmp_path_factory) -> Path:
    """An untrained cpu-preset network with two hypotheses, as a checkpoint."""
    torch.manual_seed(0)
    cfg = ModelConfig.cpu()
    cfg = dataclasses.replace(cfg, amplitude=dataclasses.replace(cfg.amplitude, n_hypotheses=2))
    path = tmp_path_factory.mktemp("gen") / "k2.safetensors"
    save_checkpoint(path, MachaGraspNet(cfg), {"name": "K2", "loss": "kal", "n_points": 1024})
    return path


def _cfg(generator: Path, **kw) -> ScoredConfig:
    base = dict(checkpoint=generator, hands=("barrett",), n_objects=2, proposals_per_object=2, prior=3)
    return ScoredConfig(**{**base, "objects_per_shard": 1, **kw})


def test_the_score_trains_on_training_objects_only_never_on_evaluation_ones() -> None:
    ids = training_objects(ScoredConfig(checkpoint=Path("unused"), n_objects=10_000))
    assert ids and all(object_split(o) == "train" for o in ids)
    unseen = set()
    for name in ("unseen_real", "unseen_proc"):
        unseen |= set(read_manifest(DATA / name, check_versions=False)["object_ids"])
    assert unseen and not unseen & set(ids)


def test_scored_decodes_hold_every_generator_through_one_decode(generator, tmp_path) -> None:
    out = tmp_path / "scored"
    summary = synthesise_scored(_cfg(generator), out, load_generator, workers=1, progress=False)
    s = load_scored(out)
    n = len(s["success"])
    per_proposal = 2 + 3 + 2  # hypotheses, prior draws, mid and open
    assert n == summary["candidates"] and n % per_proposal == 0 and n >= per_proposal
    counts = np.bincount(s["generator"], minlength=3)
    assert (counts * per_proposal == n * np.array([2, 3, 2])).all()
    assert set(s["object_id"]) <= set(training_objects(_cfg(generator)))
    assert s["q"].shape == (n, 24) and np.all(s["q"][:, 8:] == 0)  # barrett has 8 DoF
    ok = s["success"]
    assert np.isfinite(s["margin"][ok].astype(float)).all() and np.isnan(s["margin"][~ok].astype(float)).all()
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["generators"] == list(GENERATORS) and len(manifest["checkpoint_sha1"]) == 40
    # a rerun resumes (nothing to do) and another option is refused
    before = sorted(p.stat().st_mtime_ns for p in (out / "shards").iterdir())
    synthesise_scored(_cfg(generator), out, load_generator, workers=1, progress=False)
    assert sorted(p.stat().st_mtime_ns for p in (out / "shards").iterdir()) == before
    with pytest.raises(DataError, match="other options"):
        synthesise_scored(_cfg(generator, prior=4), out, load_generator, workers=1, progress=False)


def test_a_lost_shard_is_made_again_exactly(generator, tmp_path) -> None:
    out = tmp_path / "scored"
    synthesise_scored(_cfg(generator), out, load_generator, workers=1, progress=False)
    first = load_scored(out)
    (out / "shards" / "shard-00001.npz").unlink()
    synthesise_scored(_cfg(generator), out, load_generator, workers=1, progress=False)
    again = load_scored(out)
    for key in ("q", "success", "generator", "member", "wrist_pos"):
        assert np.array_equal(first[key], again[key]), key


# ---------------------------------------------------------------------------------------------------
# ranking and the selection metric
# ---------------------------------------------------------------------------------------------------
def test_rank_orders_by_probability_then_margin_with_at_most_two_per_pose() -> None:
    from machagrasp.selection import rank

    p = np.array([0.9, 0.9, 0.9, 0.5, 0.8, 0.95])
    margin = np.array([0.1, 0.3, 0.2, 0.9, 0.5, 0.0])
    pose = np.array([0, 0, 0, 1, 2, 3])
    assert rank(p, margin, pose, 5, 2).tolist() == [5, 1, 2, 4, 3]  # pose 0's third is left out
    assert rank(p, margin, pose, 2, 2).tolist() == [5, 1]
    assert len(set(pose[rank(p, margin, pose, 5, 2)])) >= 3


def _unit(success: list[bool], probability: list[float], source: list[int], proposal: list[int]) -> dict:
    n = len(success)
    return {
        "n_proposals": np.array(max(proposal) + 1),
        "success": np.array(success),
        "probability": np.array(probability),
        "predicted_margin": np.zeros(n),
        "epsilon": np.array(probability[::-1]),
        "heuristic": np.zeros(n),
        "source": np.array(source),
        "member": np.zeros(n, dtype=int),
        "proposal": np.array(proposal),
    }


def test_judge_scores_rankers_on_the_same_verdicts() -> None:
    from machagrasp.selection import judge

    units = [
        _unit([False, True, False, False], [0.9, 0.8, 0.1, 0.2], [0, 0, 1, 1], [0, 1, 0, 1]),
        _unit([True, False, False, True], [0.7, 0.2, 0.1, 0.6], [0, 0, 1, 1], [0, 1, 0, 1]),
    ]
    r = judge(units, {"all": ((0, 1), None), "network": ((0,), None), "prior": ((1,), None)})
    m = r["methods"]
    assert r["objects"] == 2 and r["ceiling_top1"] == 1.0
    assert m["all / learned"]["top1"] == 0.5  # the first object's best-scored candidate drops
    assert m["network / learned"]["coverage"] == pytest.approx((0.5 + 0.5) / 2)
    assert m["prior / learned"]["coverage"] == pytest.approx((0.0 + 0.5) / 2)
    assert m["all / epsilon"]["top1"] == 0.5  # ε reverses the order: object 1 picks a drop, object 2 a hold
    assert 0.0 <= m["all / random"]["top1"] <= 1.0


def test_best_ranks_without_running_physics(monkeypatch, scored_checkpoint) -> None:
    """best() proposes, generates, decodes and scores without stepping the simulator; each grasp carries
    its calibrated probability, and the top five come from at least three wrist poses."""
    import mujoco

    from machagrasp.hand import load_hand
    from machagrasp.objects import procedural
    from machagrasp.predict import MachaGrasp

    model = MachaGrasp.from_checkpoint(scored_checkpoint)
    hand, obj = load_hand("barrett"), procedural.generate("box", 3)

    def no_physics(*a, **k):
        raise AssertionError("best() stepped the simulator")

    monkeypatch.setattr(mujoco, "mj_step", no_physics)
    ranking = model.best(hand, obj, n_wrist=6, prior=2, top=5)
    assert ranking.proposals >= 3 and ranking.candidates == ranking.proposals * (2 + 2 + 2)
    g = ranking.grasps
    assert len(g) == 5 and len({x.proposal for x in g}) >= 3
    assert all(0.0 <= x.probability <= 1.0 for x in g)
    assert [x.probability for x in g] == sorted((x.probability for x in g), reverse=True)
    assert all(x.q.shape == (hand.dof,) and x.T_object_wrist.shape == (4, 4) for x in g)
    assert set(ranking.seconds) == {"proposals", "candidates", "features", "score"}
    from machagrasp.sim import build_scene, placement

    scene = build_scene(hand, obj)
    for x in g:  # a grasp that the strict test fails at placement is never rated above zero
        pen = placement(scene, x.T_object_wrist, x.q)
        assert x.probability == 0.0 or (pen.penetration <= 0.005 and pen.self_penetration <= 0.005)


def test_evaluate_selection_judges_every_ranker_on_stored_verdicts(
    scored_checkpoint, tmp_path, capsys
) -> None:
    """The command hold-tests every candidate once, writes the candidates file, and its summary is what
    judging the stored candidates again gives; reproduction with K tests one pick per pool and pose."""
    from machagrasp.cli import main
    from machagrasp.selection import METHODS, RANKERS, load_candidates, summarise_selection

    out, cand = tmp_path / "sel.json", tmp_path / "sel.npz"
    argv = ["evaluate-selection", "--checkpoint", str(scored_checkpoint), "--data", str(DATA / "unseen_proc")]
    argv += [
        "--hands",
        "barrett",
        "--max-objects",
        "2",
        "--proposals",
        "3",
        "--prior",
        "2",
        "--reproduction",
        "3",
    ]
    plot = tmp_path / "reliability.png"
    assert (
        main([*argv, "--workers", "1", "--out", str(out), "--candidates", str(cand), "--plot", str(plot)])
        == 0
    )
    assert "Selection (strict, unseen objects)" in capsys.readouterr().out
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    res = json.loads(out.read_text())
    r = res["per_hand"]["barrett"]
    assert r["objects"] == 2 and set(r["methods"]) == {f"{p} / {k}" for p in METHODS for k in RANKERS}
    units = load_candidates(cand)
    again = summarise_selection(units)["barrett"]
    assert again["methods"] == r["methods"] and again["ceiling_top1"] == r["ceiling_top1"]
    u = units["barrett"][0]
    n_prop = int(u["n_proposals"])
    assert len(u["success"]) == n_prop * (2 + 2 + 2 + 1)  # hypotheses, prior, constants, oracle
    rep = res["reproduction"]["barrett"]
    assert rep["network"]["n"] == rep["prior"]["n"] == rep["both"]["n"] == 3

    # protocols beside strict, on the stored candidates: only the missing verdicts are hold-tested
    again_out = tmp_path / "beside.json"
    assert (
        main(
            [
                *argv,
                "--workers",
                "1",
                "--from-candidates",
                str(cand),
                "--beside",
                "paper",
                "--out",
                str(again_out),
            ]
        )
        == 0
    )
    assert "Beside strict" in capsys.readouterr().out
    b = json.loads(again_out.read_text())
    assert b["protocols"] == ["strict", "paper"] and "paper" in b["protocol_versions"]
    rb = b["per_hand"]["barrett"]
    assert rb["methods"] == r["methods"]  # strict's verdicts are the stored ones
    judged = rb["beside"]["paper"]["methods"]
    assert set(judged) == {f"all candidates / {k}" for k in RANKERS}
    from machagrasp.data import cached_object
    from machagrasp.hand import cached_hand
    from machagrasp.sim import HoldTester

    tester = HoldTester(cached_hand("barrett"), cached_object(str(u["object_id"])))
    paper = [tester.run(u["T_object_wrist"][i], u["q"][i], protocol="paper").success for i in range(3)]
    from machagrasp.selection import add_beside

    with_paper = add_beside({"barrett": units["barrett"][:1]}, ["paper"], workers=1, progress=False)
    assert list(with_paper["barrett"][0]["success_paper"][:3]) == paper
    assert any(row["protocol"] == "paper" for row in b["results"])

    # a subset of the stored objects: the same units, judged alone
    sub = tmp_path / "sub.json"
    argv_sub = [*argv[:7], "--max-objects", "1", *argv[9:], "--workers", "1", "--from-candidates", str(cand)]
    assert main([*argv_sub, "--out", str(sub)]) == 0
    rs = json.loads(sub.read_text())["per_hand"]["barrett"]
    assert rs["objects"] == 1
    alone = summarise_selection({"barrett": units["barrett"][:1]})["barrett"]
    assert rs["methods"]["all candidates / heuristic"] == alone["methods"]["all candidates / heuristic"]

    # the report names the version that made the stored verdicts, not the running one; a file that does not
    # say is refused
    from machagrasp.selection import save_candidates
    from machagrasp.sim import PROTOCOL_VERSIONS

    assert b["protocol_versions"] == {p: PROTOCOL_VERSIONS[p] for p in ("strict", "paper")}
    older = tmp_path / "older.npz"
    save_candidates(older, {"barrett": [{**u, "version_strict": np.array(1)} for u in units["barrett"]]})
    assert main([*argv_sub[:-1], str(older), "--reproduction", "0", "--out", str(sub)]) == 0
    judged = json.loads(sub.read_text())
    assert judged["protocol_versions"] == {"strict": 1}
    assert {r["protocol_version"] for r in judged["results"]} == {1}
    # ... and reproduction with K, which runs now, cannot share a report with verdicts of another version
    assert main([*argv_sub[:-1], str(older), "--out", str(sub)]) != 0
    assert "one report cannot hold both" in capsys.readouterr().err
    unsaid = {k: v for k, v in units["barrett"][0].items() if k != "version_strict"}
    save_candidates(older, {"barrett": [unsaid]})
    assert main([*argv_sub[:-1], str(older), "--out", str(sub)]) != 0
    assert "which version of strict" in capsys.readouterr().err


def test_best_ranks_by_epsilon_on_a_hand_the_score_has_not_seen(monkeypatch, scored_checkpoint) -> None:
    """On a hand its checkpoint was not trained on, best() ranks by the Ferrari–Canny ε of each decoded grasp
    (the candidates that fail placement last), without physics: each grasp carries its ε, which is
    analytic_quality's on the ε ranker's points, and no probability. On a trained hand it ranks by the
    score; a ranker can also be asked for, and an unknown one is a ConfigError."""
    import mujoco

    from machagrasp.errors import ConfigError
    from machagrasp.hand import load_hand, load_hand_from_string
    from machagrasp.hand.procedural import generate_hand
    from machagrasp.objects import procedural
    from machagrasp.predict import MachaGrasp
    from machagrasp.quality import analytic_quality
    from machagrasp.selection import EPSILON_POINTS

    model = MachaGrasp.from_checkpoint(scored_checkpoint)
    unseen = load_hand_from_string(generate_hand(424_242).urdf, source="fresh.urdf")
    obj = procedural.generate("box", 3)
    assert model.best_ranker(load_hand("barrett")) == "score"
    assert model.best_ranker(unseen) == "epsilon"
    assert MachaGrasp.untrained().best_ranker(load_hand("barrett")) == "epsilon"  # no score at all

    def no_physics(*a, **k):
        raise AssertionError("best() stepped the simulator")

    monkeypatch.setattr(mujoco, "mj_step", no_physics)
    r = model.best(unseen, obj, n_wrist=6, prior=2, top=6)
    assert r.ranker == "epsilon" and len(r.grasps) >= 3
    assert all(g.probability is None and g.margin is None and g.epsilon is not None for g in r.grasps)
    eps = [g.epsilon for g in r.grasps]
    assert eps == sorted(eps, reverse=True)
    pts, nrm = obj.sample_surface(EPSILON_POINTS, seed=0)
    for g in r.grasps:
        a = analytic_quality(unseen, g.q[None], g.T_object_wrist[None], pts, nrm)
        assert a.epsilon[0] == g.epsilon or g.epsilon == 0.0  # one that fails placement reads 0
    assert r.grasps[0].quality_text().startswith("ε ")
    by_score = model.best(unseen, obj, n_wrist=6, prior=2, top=3, ranker="score")
    assert by_score.ranker == "score" and all(g.probability is not None for g in by_score.grasps)
    with pytest.raises(ConfigError, match="unknown ranker"):
        model.best(unseen, obj, n_wrist=2, ranker="luck")


def test_predict_best_on_an_unseen_hand_uses_the_any_hand_checkpoint_ranked_by_epsilon(
    tmp_path, capsys
) -> None:
    from machagrasp.cli import main
    from machagrasp.hand import load_hand
    from machagrasp.hand.procedural import generate_hand
    from machagrasp.predict import ZERO_SHOT, default_best_checkpoint

    urdf = tmp_path / "fresh.urdf"
    urdf.write_text(generate_hand(424_242).urdf)
    ckpt, why = default_best_checkpoint(load_hand(str(urdf)))
    assert ckpt.stem == ZERO_SHOT and "ranked by ε" in why
    assert default_best_checkpoint(load_hand("allegro"))[0].stem == "kal_select"
    argv = ["predict", "--hand", str(urdf), "--object", "procedural:box:3", "--best", "2"]
    assert main([*argv, "--wrist-proposals", "3", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["ranker"] == "epsilon" and Path(res["checkpoint"]).stem == ZERO_SHOT
    assert all(r["probability"] is None and r["epsilon"] is not None for r in res["best"])
    assert main([*argv, "--wrist-proposals", "3"]) == 0
    assert "ranked by Ferrari–Canny ε" in capsys.readouterr().out


def test_best_by_the_score_needs_a_score() -> None:
    from machagrasp.errors import ConfigError
    from machagrasp.hand import load_hand
    from machagrasp.objects import procedural
    from machagrasp.predict import MachaGrasp

    with pytest.raises(ConfigError, match="no success score"):
        MachaGrasp.untrained().best(load_hand("barrett"), procedural.generate("box", 3), ranker="score")


def test_predict_best_exports_only_its_grasps_in_the_scores_order(
    scored_checkpoint, tmp_path, capsys, monkeypatch
):
    from machagrasp.cli import main
    from machagrasp.sim import HoldTester

    calls = []
    original = HoldTester.run

    def counting(self, *a, **k):
        calls.append(1)
        return original(self, *a, **k)

    monkeypatch.setattr(HoldTester, "run", counting)
    out = tmp_path / "export"
    argv = [
        "predict",
        "--hand",
        "barrett",
        "--object",
        "procedural:box:3",
        "--checkpoint",
        str(scored_checkpoint),
    ]
    assert main([*argv, "--best", "3", "--wrist-proposals", "4", "--export", str(out), "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    best = res["best"]
    assert [r["rank"] for r in best] == [1, 2, 3] and len(calls) == 3  # only the three returned are tested
    assert [r["probability"] for r in best] == sorted((r["probability"] for r in best), reverse=True)
    z = np.load(out / "gallery.npz")
    np.testing.assert_allclose(z["q"], np.array([r["q"] for r in best]), atol=1e-6)  # the score's order kept
    assert res["export"]["grasps"] == 3 and len(res["export"]["hold"]) == 3
    assert main([*argv, "--best", "0"]) == 2


def test_scored_hypotheses_pick_each_poses_most_probable(scored_checkpoint) -> None:
    from machagrasp.hand import load_hand
    from machagrasp.objects import procedural
    from machagrasp.predict import MachaGrasp
    from machagrasp.selection import score_hypotheses
    from machagrasp.sim import build_scene, propose_wrist_poses

    model = MachaGrasp.from_checkpoint(scored_checkpoint)
    hand, obj = load_hand("barrett"), procedural.generate("box", 3)
    pts, nrm = obj.sample_surface(2048, 0)
    T = propose_wrist_poses(build_scene(hand, obj), pts, nrm, 3, np.random.default_rng(0)).T_object_wrist
    s = score_hypotheses(model, hand, obj, T)
    assert s.q.shape == (len(T), 2, hand.dof) and s.probability.shape == (len(T), 2)
    assert (s.probability[np.arange(len(T)), s.best] == s.probability.max(axis=1)).all()
    one = score_hypotheses(model, hand, obj, T[0])
    np.testing.assert_allclose(one.probability[0], s.probability[0], atol=1e-6)


def test_the_placement_check_sets_aside_grasps_that_cut_into_the_object() -> None:
    from machagrasp.hand import load_hand
    from machagrasp.objects import procedural
    from machagrasp.selection._rank import placement_ok
    from machagrasp.sim import HoldTester, build_scene, propose_wrist_poses

    hand, obj = load_hand("barrett"), procedural.generate("box", 3)
    scene = build_scene(hand, obj)
    pts, nrm = obj.sample_surface(2048, 0)
    props = propose_wrist_poses(scene, pts, nrm, 4, np.random.default_rng(0))
    T = props.T_object_wrist
    deep = T.copy()
    deep[:, :3, 3] += (T[:, :3, :3] @ hand.approach_axis) * 0.04  # 4 cm along the approach: into the box
    Ts, qs = np.concatenate([T, deep]), np.concatenate([props.q_open, props.q_open])
    ok = placement_ok(scene, Ts, qs)
    assert ok[: len(T)].all() and not ok[len(T) :].all()  # collision-free proposals pass, pushed-in ones fail
    tester = HoldTester(hand, obj)  # the strict test agrees, grasp by grasp
    verdict = [
        tester.run(Ts[i], qs[i]).reason not in ("penetration", "self_collision") for i in range(len(qs))
    ]
    assert ok.tolist() == verdict


@pytest.mark.parametrize(
    ("hand", "stem"),
    [
        ("robotiq3f", "robotiq3f_{}_select"),
        ("allegro", "{}_select"),
        ("unknown_hand", "{}_select"),
    ],
)
def test_the_bundled_scored_pair_for_a_hand(hand: str, stem: str) -> None:
    """``predict --best`` and ``bench predict --best`` default to the hand's own fine-tuned scored pair where
    one ships, else the base pair; each is KAL or MSE as named, with K > 1 hypotheses and a success score."""
    from machagrasp.hand import load_hand, load_hand_from_string
    from machagrasp.hand.procedural import generate_hand
    from machagrasp.predict import MachaGrasp, default_scored_checkpoints

    model = (
        load_hand_from_string(generate_hand(424_242).urdf, source="fresh.urdf")
        if hand == "unknown_hand"
        else load_hand(hand)
    )
    pair = default_scored_checkpoints(model)
    assert [p.stem for p in pair] == [stem.format(x) for x in ("kal", "mse")]
    for path, name in zip(pair, ("KAL", "MSE")):
        m = MachaGrasp.from_checkpoint(path)
        assert m.net.score is not None and m.net.cfg.amplitude.n_hypotheses == 8
        assert m.name.startswith(f"{name}-K8")


def test_the_reliability_diagram_has_a_panel_per_hand(tmp_path) -> None:
    """One panel per hand with reliability bins: the shipped three-hand report's diagram is about three times
    as wide as the one-hand report's, at the same height."""
    import imageio.v3 as iio

    from machagrasp.selection import render_reliability

    eval_dir = Path(__file__).resolve().parent.parent / "static_assets/checkpoints/eval"
    sizes = {}
    for name in ("selection", "selection_robotiq3f"):
        out = json.loads((eval_dir / f"{name}.json").read_text())
        render_reliability(out, tmp_path / f"{name}.png")
        sizes[name] = iio.imread(tmp_path / f"{name}.png").shape[:2]
    (h3, w3), (h1, w1) = sizes["selection"], sizes["selection_robotiq3f"]
    assert h3 == h1 and 2.5 < w3 / w1 < 3.5


@pytest.mark.parametrize("name", ["train", "fewshot_robotiq3f", "scored_train", "anyhand"])
def test_no_shipped_training_set_holds_an_evaluation_object(name: str) -> None:
    """Every set a shipped checkpoint or score trains on (or will) is disjoint from the unseen test sets."""
    unseen = set()
    for test in ("unseen_real", "unseen_proc"):
        unseen |= set(read_manifest(DATA / test, check_versions=False)["object_ids"])
    ids = set(read_manifest(DATA / name, check_versions=False)["object_ids"])
    assert ids and unseen and not ids & unseen


def test_an_interrupted_run_beside_strict_resumes_from_the_file_it_saved(tmp_path, monkeypatch) -> None:
    """``add_beside`` saves the units as verdicts come in; ``merge_verdicts`` takes back what a stopped run
    saved, so only the objects it had not reached are hold-tested again, and refuses another run's file."""
    from machagrasp.errors import DataError
    from machagrasp.selection import _evaluate, add_beside, load_candidates, merge_verdicts, save_candidates

    rng = np.random.default_rng(0)
    units = {
        "barrett": [
            {
                "object_id": np.array(f"obj{i}"),
                "n_proposals": np.array(2),
                "T_object_wrist": rng.normal(size=(3, 4, 4)),
                "q": rng.normal(size=(3, 7)),
                "success": np.array([True, False, True]),
            }
            for i in range(3)
        ]
    }
    tested: list[str] = []
    stop_at = [2]

    def fake(item):  # the hold test: a verdict per candidate from its first joint
        h, u, protocols = item
        tested.append(str(u["object_id"]))
        if len(tested) == stop_at[0]:
            raise RuntimeError("stopped")  # the run stops during its second object
        v = {f"success_{p}": u["q"][:, 0] > 0 for p in protocols}
        return h, str(u["object_id"]), {**v, **_evaluate._versions(protocols)}

    monkeypatch.setattr(_evaluate, "_beside_task", fake)
    path = tmp_path / "beside.npz"
    save = lambda us: save_candidates(path, us)  # noqa: E731
    with pytest.raises(RuntimeError, match="stopped"):
        add_beside(units, ["paper"], workers=1, progress=False, save=save, save_every_s=0.0)
    saved = load_candidates(path)["barrett"]
    assert "success_paper" in saved[0] and "success_paper" not in saved[1]

    resumed, n = merge_verdicts(units, load_candidates(path))
    assert n == 1 and np.array_equal(
        resumed["barrett"][0]["success_paper"], units["barrett"][0]["q"][:, 0] > 0
    )
    tested.clear()
    stop_at[0] = 0  # no further interruption
    done = add_beside(resumed, ["paper"], workers=1, progress=False, save=save)
    assert tested == ["obj1", "obj2"]  # the saved object is not hold-tested again
    assert all("success_paper" in u and int(u["version_paper"]) >= 1 for u in done["barrett"])
    assert all("success_paper" in u for u in load_candidates(path)["barrett"])

    other = {"barrett": [{**units["barrett"][0], "q": units["barrett"][0]["q"] + 1.0}]}
    with pytest.raises(DataError, match="not these candidates"):
        merge_verdicts(other, load_candidates(path))


def test_the_live_score_says_when_it_is_not_calibrated_on_the_hand(scored_checkpoint) -> None:
    """The viewer's live best-of-K: on a hand the checkpoint was trained on, the score's pick and its P(hold);
    on another, the same pick with the caveat that the probability is not calibrated there."""
    from app._predictor import score_one
    from machagrasp.hand import load_hand, load_hand_from_string
    from machagrasp.hand.procedural import generate_hand
    from machagrasp.objects import procedural
    from machagrasp.predict import MachaGrasp
    from machagrasp.sim import build_scene, propose_wrist_poses

    model = MachaGrasp.from_checkpoint(scored_checkpoint)
    obj = procedural.generate("box", 3)
    pts, nrm = obj.sample_surface(2048, 0)
    for hand, caveat in (
        (load_hand("barrett"), False),
        (load_hand_from_string(generate_hand(424_242).urdf, source="fresh.urdf"), True),
    ):
        sc = build_scene(hand, obj)
        T = propose_wrist_poses(sc, pts, nrm, 1, np.random.default_rng(0)).T_object_wrist[0]
        _, q, success = score_one(model, hand, obj, T)
        assert q.shape == (hand.dof,) and 0.0 <= success.probability <= 1.0
        assert ("not calibrated on this hand" in success.source) == caveat


def test_a_gallery_row_shows_what_ranked_it() -> None:
    """A row the score picked shows its P(hold); one ε picked shows its ε and carries no probability."""
    from app._gallery import GalleryTask, ranked_row
    from app._gallery_panel import predicted_success, row_label
    from machagrasp.hand import load_hand
    from machagrasp.objects import procedural
    from machagrasp.selection import RankedGrasp

    hand = load_hand("barrett")
    task = GalleryTask(hand, procedural.generate("box", 3), 3, "strict", 0, model="K2")
    by_eps = ranked_row(task, 1, RankedGrasp(np.eye(4), hand.mid_q, None, None, 0.1234, "prior", 0, 2))
    assert predicted_success(by_eps) is None and "probability" not in by_eps.extra
    assert row_label(1, by_eps, False) == "1. ε 0.123 · not tested"
    by_score = ranked_row(task, 2, RankedGrasp(np.eye(4), hand.mid_q, 0.5, 0.2, None, "network", 1, 0))
    assert predicted_success(by_score).probability == 0.5  # type: ignore[union-attr]
    assert row_label(2, by_score, False) == "2. P(hold) 0.50 · not tested"


def test_a_checkpoint_without_a_score_is_judged_by_the_analytic_rankers_on_the_same_candidates(
    scored_checkpoint, tmp_path, capsys
) -> None:
    """The left-out checkpoints have no success score (the product ranks a hand they were not trained on by
    ε): the selection then judges ε, the heuristic and random order on exactly the candidates and verdicts
    the same network with a score makes, says so, and refuses the options that read a score."""
    from machagrasp.checkpoint import load_checkpoint, read_meta
    from machagrasp.cli import main
    from machagrasp.evaluation._card import selection, selection_pools
    from machagrasp.selection import METHODS, load_candidates

    net, _ = load_checkpoint(scored_checkpoint)
    net.score = None
    net.cfg = dataclasses.replace(net.cfg, score=None)
    bare = tmp_path / "bare.safetensors"
    save_checkpoint(bare, net, {k: v for k, v in read_meta(scored_checkpoint).items() if k != "model_config"})
    common = ["--data", str(DATA / "unseen_proc"), "--hands", "barrett", "--max-objects", "1"]
    common += ["--proposals", "2", "--prior", "1", "--reproduction", "0", "--workers", "1"]
    runs = {}
    for name, ckpt in (("scored", scored_checkpoint), ("bare", bare)):
        out, cand, report = (tmp_path / f"{name}.{ext}" for ext in ("json", "npz", "md"))
        argv = ["evaluate-selection", "--checkpoint", str(ckpt), *common, "--out", str(out)]
        assert main([*argv, "--candidates", str(cand), "--report", str(report)]) == 0
        runs[name] = (json.loads(out.read_text()), load_candidates(cand)["barrett"][0], report.read_text())
    assert "has no success score" in capsys.readouterr().err

    (scored, us, _), (bare_out, ub, text) = runs["scored"], runs["bare"]
    for key in ("T_object_wrist", "q", "source", "success", "epsilon", "heuristic", "placement_ok"):
        assert np.array_equal(us[key], ub[key]), key
    assert "probability" in us and "probability" not in ub
    r = bare_out["per_hand"]["barrett"]
    analytic = ("epsilon", "heuristic", "random")
    assert set(r["methods"]) == {f"{p} / {k}" for p in METHODS for k in analytic}
    assert all(r["methods"][k] == scored["per_hand"]["barrett"]["methods"][k] for k in r["methods"])
    assert "score_auc" not in r and "No success score" in text and "| learned |" not in text
    assert bare_out["checkpoint_hand_hashes"] == read_meta(bare)["hand_hashes"]
    table = selection(bare_out)
    assert "learned" not in table and "Ferrari–Canny ε" in table
    assert selection_pools(bare_out).startswith("| candidates (ε) |")
    assert "learned score" in selection(scored) and selection_pools(scored).startswith(
        "| candidates (learned"
    )

    # the options that read a score are refused before any work, saying which
    for extra in (["--reproduction", "3"], ["--plot", str(tmp_path / "r.png")]):
        assert main(["evaluate-selection", "--checkpoint", str(bare), *common, *extra]) == 2
        err = capsys.readouterr().err
        assert "has no success score" in err and extra[0] in err and "train-score" in err


def test_matched_coverage_compares_the_network_with_as_many_prior_draws() -> None:
    """Two wrist poses, two hypotheses and three prior draws each: the prior's third draw, which holds at
    pose 1, is not counted against the network's two."""
    from machagrasp.selection._evaluate import matched_coverage

    source = np.array([0, 0, 1, 1, 1] * 2, dtype=np.int8)
    member = np.array([0, 1, 0, 1, 2] * 2, dtype=np.int8)
    proposal = np.repeat([0, 1], 5).astype(np.int16)
    success = np.array([0, 1, 0, 0, 0, 0, 0, 0, 0, 1], dtype=bool)
    unit = {"n_proposals": np.array(2), "source": source, "member": member, "proposal": proposal}
    assert matched_coverage([{**unit, "success": success}]) == {"k": 2, "network": 0.5, "prior": 0.0}
    assert (
        matched_coverage([{**unit, "success": success, "member": np.where(source == 1, 0, member)}]) is None
    )
