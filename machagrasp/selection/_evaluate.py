"""The selection metric (docs/design.md, "Metrics"): per unseen object, N naive wrist proposals, the same for
every method; every candidate of every generator hold-tested once, and every ranker judged offline on those
verdicts.

A *unit* is one (hand, object): its proposals (seeded by the hand and object, as ``evaluate`` seeds them), the
candidates of each generator through one decode (the network's hypotheses, prior pre-shapes, the constant
poses) and the closing oracle from each proposal's open pre-shape (tested at the wrist pose as simulated),
each with its strict verdict and margin, the learned score's probability, the analytic qualities (ε of the
contacts, the contact-count heuristic) and the compute time of each. :func:`judge` then ranks them.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._candidates import GENERATORS, decode_mode, generate_candidates
from ._features import contact_features
from ._rank import EPSILON_POINTS, FEATURE_POINTS, placement_ok, rank, score_candidates
from ._scored import cluster_files

ORACLE = len(GENERATORS)
"""The oracle's generator code in a candidates table (after :data:`GENERATORS`)."""
SOURCES = (*GENERATORS, "oracle")


@dataclass(frozen=True)
class SelectionJob:
    checkpoint: str
    """The network (with its success score)."""
    proposals: int = 32
    prior: int = 8
    seed: int = 0
    protocols: tuple[str, ...] = ("strict",)
    beside: tuple[str, ...] = ()
    """Protocols every candidate is also hold-tested under (``paper``, ``dro``): the rankers are judged on
    those verdicts too; the score still predicts the first protocol's."""
    """Every candidate is tested under the first; the others test each ranker's picks (see :func:`judge`)."""


@dataclass(frozen=True)
class SelectionTask:
    job: SelectionJob
    hand: str
    object_id: str


_MODELS: dict[str, Any] = {}


def selection_unit(task: SelectionTask, loader: Callable[[str], Any]) -> dict[str, np.ndarray]:
    """One (hand, object)'s candidates with their verdicts, scores and times (see the module)."""
    from ..data import cached_object
    from ..hand import cached_hand
    from ..quality import analytic_quality
    from ..refine import ContactRefiner
    from ..sim import HoldTester, close_hand, evaluation_proposals, hold_margin

    job = task.job
    if job.checkpoint not in _MODELS:
        _MODELS.clear()
        _MODELS[job.checkpoint] = loader(job.checkpoint)
    model = _MODELS[job.checkpoint]
    hand, obj = cached_hand(task.hand), cached_object(task.object_id)
    tester = HoldTester(hand, obj)
    t = time.perf_counter()
    props, rng = evaluation_proposals(tester.scene, obj, task.object_id, job.proposals, job.seed)
    t_prop = time.perf_counter() - t
    P = len(props.T_object_wrist)
    if P == 0:
        return {"n_proposals": np.array(0)}
    t = time.perf_counter()
    c = generate_candidates(
        model,
        hand,
        obj,
        props.T_object_wrist,
        props.q_open,
        rng,
        prior=job.prior,
        mode=decode_mode(model, hand, 1.0, True),
    )
    t_cand = time.perf_counter() - t
    t = time.perf_counter()
    oracle = [close_hand(tester, props.T_object_wrist[i], props.q_open[i]) for i in range(P)]
    t_oracle = time.perf_counter() - t
    T = np.concatenate([c.T_object_wrist, np.stack([o[1] for o in oracle])])
    q = np.concatenate([c.q, np.stack([o[0] for o in oracle])])
    source = np.concatenate([c.generator, np.full(P, ORACLE)])
    proposal = np.concatenate([c.proposal, np.arange(P)])
    member = np.concatenate([c.member, np.zeros(P, dtype=np.int64)])
    t = time.perf_counter()
    ok = placement_ok(tester.scene, T, q)
    t_cand += time.perf_counter() - t
    scored, t_feat, t_score = {}, 0.0, 0.0
    if model.net.score is not None:  # without one, the rankers are the analytic ones (see RANKERS)
        t = time.perf_counter()
        fp, fn = obj.sample_surface(FEATURE_POINTS, seed=2)
        feats = contact_features(ContactRefiner(hand), T, q, fp, fn)
        t_feat = time.perf_counter() - t
        t = time.perf_counter()
        p, margin_pred = score_candidates(model, hand, obj, T, q, feats)
        t_score = time.perf_counter() - t
        scored = {"probability": p, "predicted_margin": margin_pred}
    pts, nrm = obj.sample_surface(EPSILON_POINTS, seed=0)
    a = analytic_quality(hand, q, T, pts, nrm)
    cfg = tester.config_for(job.protocols[0])
    results = [tester.run(T[i], q[i], protocol=job.protocols[0]) for i in range(len(q))]  # type: ignore[arg-type]
    beside = {f"success_{b}": _verdicts(tester, T, q, b) for b in job.beside}
    return {
        **beside,
        **_versions((job.protocols[0], *job.beside)),
        "n_proposals": np.array(P),
        "source": source.astype(np.int8),
        "proposal": proposal.astype(np.int16),
        "member": member.astype(np.int8),
        "T_object_wrist": T,
        "q": q,
        "success": np.array([r.success for r in results]),
        "reason": np.array([r.reason for r in results]),
        "margin": np.array([hold_margin(r, cfg) for r in results]),
        **scored,
        "placement_ok": ok,
        "epsilon": a.epsilon,
        "heuristic": a.heuristic(),
        # compute per object, no physics: proposals; candidates with the decode; the oracle's closing (physics,
        # its own cost); the features; the score
        "seconds": np.array([t_prop, t_cand, t_oracle, t_feat, t_score]),
    }


RANKERS = ("learned", "epsilon", "heuristic", "random", "learned, no placement check")
"""The rankers judged. All but random order and the last skip candidates that fail the strict test's
placement (penetration) check, which needs collision detection only."""
SCORED_RANKERS = ("learned", "learned, no placement check")
"""The rankers that read the success score: units made with a checkpoint that has none (a network judged on
hands it was not trained on, as :meth:`MachaGrasp.best` ranks them by ε) are judged without them."""


def unit_rankers(units: Sequence[dict[str, np.ndarray]]) -> tuple[str, ...]:
    """The rankers every one of ``units`` can be judged by: all of :data:`RANKERS` where each holds the
    score's probabilities, the analytic ones and random order otherwise."""
    if all("probability" in u for u in units):
        return RANKERS
    return tuple(r for r in RANKERS if r not in SCORED_RANKERS)


def _pool(u: dict[str, np.ndarray], sources: Sequence[int], k: int | None) -> np.ndarray:
    """Candidate indices of the given sources (each generator's first ``k`` members)."""
    sel = np.isin(u["source"], sources)
    if k is not None:
        sel &= u["member"] < k
    return np.flatnonzero(sel)


def _coverage(u: dict[str, np.ndarray], idx: np.ndarray, verdict: str = "success") -> float:
    """The share of the unit's wrist poses where one of candidates ``idx`` holds."""
    ok = np.zeros(int(u["n_proposals"]), dtype=bool)
    np.logical_or.at(ok, u["proposal"][idx], u[verdict][idx])
    return float(ok.mean())


def _ranked(u: dict[str, np.ndarray], idx: np.ndarray, ranker: str, top: int, seed: int) -> np.ndarray:
    """The ``top`` of candidates ``idx`` under ``ranker`` (random: a seeded shuffle), at most two per pose."""
    ok = u["placement_ok"][idx] if "placement_ok" in u else np.ones(len(idx), dtype=bool)
    if ranker == "learned, no placement check":
        return idx[rank(u["probability"][idx], u["predicted_margin"][idx], u["proposal"][idx], top, 2)]
    if ranker == "learned":
        key, tie = u["probability"][idx], u["predicted_margin"][idx]
    elif ranker == "epsilon":
        key, tie = u["epsilon"][idx], u["heuristic"][idx]
    elif ranker == "heuristic":
        key, tie = u["heuristic"][idx], u["epsilon"][idx]
    else:
        rng = np.random.default_rng(seed)
        key, tie = rng.random(len(idx)), np.zeros(len(idx))
        return idx[rank(key, tie, u["proposal"][idx], top, 2)]
    key = np.where(ok, key, -np.inf)
    return idx[rank(key, tie, u["proposal"][idx], top, 2)]


def judge(
    units: list[dict[str, np.ndarray]],
    methods: Mapping[str, tuple[Sequence[int], int | None]],
    verdict: str = "success",
) -> dict[str, Any]:
    """Top-1 success, top-5 precision and per-object time of every (candidate pool, ranker), the coverage of
    every pool, and the ceiling, over the units (objects) of one hand, on the candidates' ``verdict`` (the
    strict test's ``success``, or ``success_<protocol>`` of a protocol beside it).

    ``methods``: name -> (sources of the pool, members per source or None). Random order's figures are the
    expectation over 20 shuffles."""
    units = [u for u in units if int(u["n_proposals"]) > 0]
    out: dict[str, Any] = {"objects": len(units)}
    rows = {}
    rankers = unit_rankers(units)
    for name, (sources, k) in methods.items():
        cov = [_coverage(u, _pool(u, sources, k), verdict) for u in units]
        for ranker in rankers:
            top1, top5 = [], []
            for u in units:
                idx = _pool(u, sources, k)
                shuffles = range(20) if ranker == "random" else range(1)
                t1 = [bool(u[verdict][_ranked(u, idx, ranker, 1, s)].all()) for s in shuffles]
                t5 = [float(u[verdict][_ranked(u, idx, ranker, 5, s)].mean()) for s in shuffles]
                top1.append(np.mean(t1))
                top5.append(np.mean(t5))
            rows[f"{name} / {ranker}"] = {
                "top1": float(np.mean(top1)) if top1 else None,
                "top1_successes": float(np.sum(top1)),
                "top5_precision": float(np.mean(top5)) if top5 else None,
                "coverage": float(np.mean(cov)) if cov else None,
            }
    out["methods"] = rows
    out["ceiling_top1"] = float(np.mean([u[verdict].any() for u in units])) if units else None
    return out


METHODS: dict[str, tuple[tuple[int, ...], int | None]] = {
    "all candidates": ((0, 1, 2), None),
    "network hypotheses": ((0,), None),
    "prior pre-shapes": ((1,), None),
    "constant poses": ((2,), None),
    "closing oracle": ((ORACLE,), None),
}
"""The candidate pools every ranker is judged on (sources by code, members per source)."""


def _verdicts(tester: Any, T: np.ndarray, q: np.ndarray, protocol: str) -> np.ndarray:
    return np.array([bool(tester.run(T[i], q[i], protocol=protocol).success) for i in range(len(q))])


def _beside_task(
    item: tuple[str, dict[str, np.ndarray], tuple[str, ...]],
) -> tuple[str, str, dict[str, np.ndarray]]:
    from ..data import cached_object
    from ..hand import cached_hand
    from ..sim import HoldTester

    hand_spec, u, protocols = item
    tester = HoldTester(cached_hand(hand_spec), cached_object(str(u["object_id"])))
    verdicts = {f"success_{b}": _verdicts(tester, u["T_object_wrist"], u["q"], b) for b in protocols}
    return hand_spec, str(u["object_id"]), {**verdicts, **_versions(protocols)}


def _versions(protocols: Sequence[str]) -> dict[str, np.ndarray]:
    """A unit's record of the version of each protocol its verdicts were made under (``version_<protocol>``)."""
    from ..sim import PROTOCOL_VERSIONS

    return {f"version_{p}": np.array(PROTOCOL_VERSIONS[p]) for p in protocols}


def candidate_versions(
    units: dict[str, list[dict[str, np.ndarray]]], protocols: Sequence[str]
) -> dict[str, int]:
    """protocol -> the version every unit's verdicts under it were made with; a DataError where a unit does
    not say (a candidates file written before units recorded it) or the units disagree."""
    from ..errors import DataError

    out: dict[str, int] = {}
    for p in protocols:
        seen = {int(u[f"version_{p}"]) if f"version_{p}" in u else None for us in units.values() for u in us}
        if None in seen or len(seen) != 1:
            raise DataError(
                f"the candidates do not all say which version of {p} judged them (found {sorted(seen, key=str)})",
                fix="record it: machagrasp evaluate-selection --candidates writes it; "
                "an older file needs version_<protocol> added to each unit",
            )
        out[p] = seen.pop()  # type: ignore[assignment]
    return out


def add_beside(
    units: dict[str, list[dict[str, np.ndarray]]],
    protocols: Sequence[str],
    *,
    workers: int = 2,
    progress: bool = True,
    ray: str | None = None,
    save: Callable[[dict[str, list[dict[str, np.ndarray]]]], None] | None = None,
    save_every_s: float = 120.0,
) -> dict[str, list[dict[str, np.ndarray]]]:
    """The units with every candidate's verdict under each of ``protocols`` too (``success_<protocol>``),
    hold-testing only the ones a unit does not hold yet (an earlier run's candidates file keeps its own);
    in ``workers`` processes, or on the Ray cluster at ``ray``. ``save``, where given, is called with the
    units as they stand at most every ``save_every_s`` seconds and once at the end, so that a long run
    that stops loses only its last minutes (:func:`merge_verdicts` resumes from what it saved)."""
    import time

    from tqdm import tqdm

    from ..procs import map_unordered, single_thread_worker

    tasks = []
    for h, us in units.items():
        for u in us:
            missing = tuple(b for b in protocols if f"success_{b}" not in u)
            if missing and int(u["n_proposals"]) > 0:
                tasks.append((h, u, missing))
    new: dict[tuple[str, str], dict[str, np.ndarray]] = {}
    bar = tqdm(total=len(tasks), desc="protocols beside", unit="object", disable=not progress or not tasks)
    files = (
        cluster_files(None, (t[0] for t in tasks), (str(t[1]["object_id"]) for t in tasks)) if ray else None
    )

    def merged() -> dict[str, list[dict[str, np.ndarray]]]:
        return {h: [{**u, **new.get((h, str(u["object_id"])), {})} for u in us] for h, us in units.items()}

    saved = time.monotonic()
    for h, oid, v in map_unordered(
        _beside_task, tasks, workers, initializer=single_thread_worker, ray=ray, files=files
    ):
        new[(h, oid)] = v
        bar.update(1)
        if save is not None and time.monotonic() - saved >= save_every_s:
            save(merged())
            saved = time.monotonic()
    bar.close()
    out = merged()
    if save is not None and tasks:
        save(out)
    return out


def merge_verdicts(
    units: dict[str, list[dict[str, np.ndarray]]], earlier: dict[str, list[dict[str, np.ndarray]]]
) -> tuple[dict[str, list[dict[str, np.ndarray]]], int]:
    """``units`` with the verdicts (``success_<protocol>``, ``version_<protocol>``) that ``earlier`` units of
    the same (hand, object) hold and they lack, and how many units gained some: an interrupted
    :func:`add_beside` run resumes from the candidates file it saved. A DataError where the same (hand,
    object) has other candidates there (another run's file)."""
    from ..errors import DataError

    old = {(h, str(u["object_id"])): u for h, us in earlier.items() for u in us}
    out: dict[str, list[dict[str, np.ndarray]]] = {}
    gained = 0
    for h, us in units.items():
        out[h] = []
        for u in us:
            e = old.get((h, str(u["object_id"])))
            if e is not None and not all(
                k in e and np.array_equal(e[k], u[k]) for k in ("T_object_wrist", "q")
            ):
                raise DataError(
                    f"the earlier candidates of {h} on {u['object_id']} are not these candidates",
                    fix="resume from the file this run wrote, or write its candidates to a new path",
                )
            add = {
                k: v for k, v in (e or {}).items() if k.startswith(("success_", "version_")) and k not in u
            }
            gained += bool(add)
            out[h].append({**u, **add})
    return out, gained


def _unit_task(
    item: tuple[SelectionTask, Callable[[str], Any]],
) -> tuple[SelectionTask, dict[str, np.ndarray]]:
    task, loader = item
    return task, selection_unit(task, loader)


def run_selection(
    job: SelectionJob,
    objects: dict[str, list[str]],
    loader: Callable[[str], Any],
    *,
    workers: int = 2,
    progress: bool = True,
    ray: str | None = None,
) -> dict[str, list[dict[str, np.ndarray]]]:
    """Every (hand, object) unit of ``objects`` (hand spec -> object ids), in ``workers`` processes or on the
    Ray cluster at ``ray``."""
    from tqdm import tqdm

    from ..procs import map_unordered, single_thread_worker

    tasks = [(SelectionTask(job, h, o), loader) for h, ids in objects.items() for o in ids]
    out: dict[str, list[dict[str, np.ndarray]]] = {h: [] for h in objects}
    bar = tqdm(total=len(tasks), desc="selection", unit="object", disable=not progress)
    files = None
    if ray is not None:
        files = cluster_files(job.checkpoint, objects, (o for ids in objects.values() for o in ids))
    for task, unit in map_unordered(
        _unit_task, tasks, workers, initializer=single_thread_worker, ray=ray, files=files
    ):
        unit["object_id"] = np.array(task.object_id)
        out[task.hand].append(unit)
        bar.update(1)
    bar.close()
    for h in out:  # completion order varies with the workers; the report must not
        out[h].sort(key=lambda u: str(u["object_id"]))
    return out


def matched_coverage(units: Sequence[dict[str, np.ndarray]]) -> dict[str, Any] | None:
    """The share of wrist poses where some candidate holds, among the network's K hypotheses and among the
    first K prior pre-shapes (K, the network's hypotheses per pose): the two generators at the same number
    of candidates. None without both."""
    nets = [u["member"][u["source"] == 0] for u in units]
    if not units or not all(len(n) for n in nets) or not all((u["source"] == 1).any() for u in units):
        return None
    k = int(max(n.max() for n in nets)) + 1
    if any(int(u["member"][u["source"] == 1].max()) + 1 < k for u in units):
        return None  # fewer prior draws than hypotheses: no matched pool
    pools = {"network": ((0,), None), "prior": ((1,), k)}
    cov = {g: float(np.mean([_coverage(u, _pool(u, *pool)) for u in units])) for g, pool in pools.items()}
    return {"k": k, **cov}


def summarise_selection(units: dict[str, list[dict[str, np.ndarray]]]) -> dict[str, Any]:
    """Per hand: :func:`judge` of every method, the score's AUC and calibration on all candidates, and the
    median compute per object (no physics) beside the oracle's closing time."""
    from ._metrics import auc, expected_calibration_error, reliability

    out: dict[str, Any] = {}
    for hand, us in units.items():
        us = [u for u in us if int(u["n_proposals"]) > 0]
        res = judge(us, METHODS)
        beside = sorted({k[len("success_") :] for u in us for k in u if k.startswith("success_")})
        res["beside"] = {
            b: judge(us, {"all candidates": METHODS["all candidates"]}, verdict=f"success_{b}")
            for b in beside
        }
        y = np.concatenate([u["success"] for u in us]) if us else np.zeros(0, bool)
        src = np.concatenate([u["source"] for u in us]) if us else np.zeros(0, int)
        placed = np.concatenate([u["placement_ok"] for u in us]) if us else np.zeros(0, bool)
        res["placed_share"] = float(placed.mean()) if len(placed) else None
        if "learned" in unit_rankers(us):
            p = np.concatenate([u["probability"] for u in us]) if us else np.zeros(0)
            res["score_auc"] = auc(p, y)
            res["score_ece"] = expected_calibration_error(p, y)
            res["score_auc_placed"] = auc(p[placed], y[placed])
            res["score_ece_placed"] = expected_calibration_error(p[placed], y[placed])
            res["score_reliability"] = reliability(p[placed], y[placed])
            res["score_auc_per_source"] = {
                s: auc(p[src == i], y[src == i]) for i, s in enumerate(SOURCES) if (src == i).any()
            }
        eps = np.concatenate([u["epsilon"] for u in us]) if us else np.zeros(0)
        res["epsilon_auc"] = auc(eps, y)
        res["candidate_success"] = {
            s: float(y[src == i].mean()) for i, s in enumerate(SOURCES) if (src == i).any()
        }
        res["matched_coverage"] = matched_coverage(us)
        sec = np.stack([u["seconds"] for u in us]) if us else np.zeros((0, 5))
        res["seconds_per_object"] = {
            "proposals": float(np.median(sec[:, 0])),
            "candidates_and_decode": float(np.median(sec[:, 1])),
            "features": float(np.median(sec[:, 3])),
            "score": float(np.median(sec[:, 4])),
            "ranking_total": float(np.median(sec[:, [0, 1, 3, 4]].sum(axis=1))),
            "oracle_closing": float(np.median(sec[:, 2])),
        }
        out[hand] = res
    return out


def save_candidates(path: Any, units: dict[str, list[dict[str, np.ndarray]]]) -> None:
    """Every unit's candidates as one .npz (``<hand>/<i>/<key>`` arrays), so that rankers can be judged
    again offline."""
    from .._io import atomic_write

    arrays = {
        f"{h}/{i}/{k}": np.asarray(v)
        for h, us in units.items()
        for i, u in enumerate(us)
        for k, v in u.items()
    }
    atomic_write(path, lambda f: np.savez_compressed(f, allow_pickle=False, **arrays))


def load_candidates(path: Any) -> dict[str, list[dict[str, np.ndarray]]]:
    out: dict[str, dict[int, dict[str, np.ndarray]]] = {}
    with np.load(path, allow_pickle=False) as z:
        for key in z.files:
            h, i, k = key.split("/", 2)
            out.setdefault(h, {}).setdefault(int(i), {})[k] = z[key]
    return {h: [us[i] for i in sorted(us)] for h, us in out.items()}


def reproduction_unit(
    item: tuple[SelectionJob, str, str, np.ndarray, Callable[[str], Any]],
) -> dict[str, np.ndarray]:
    """At the stored wrist poses T (n, 4, 4) of one (hand, object): the score's top candidate of each pool
    (the network's hypotheses, the same number of prior pre-shapes, both together), hold-tested."""
    from ..data import cached_object
    from ..hand import cached_hand
    from ..refine import ContactRefiner
    from ..sim import HoldTester, evaluation_rng

    job, hand_spec, object_id, T, loader = item
    if job.checkpoint not in _MODELS:
        _MODELS.clear()
        _MODELS[job.checkpoint] = loader(job.checkpoint)
    model = _MODELS[job.checkpoint]
    hand, obj = cached_hand(hand_spec), cached_object(object_id)
    tester = HoldTester(hand, obj)
    rng = evaluation_rng(job.seed, hand, object_id)
    q_open = np.tile(hand.flex_opened(hand.mid_q), (len(T), 1))
    k = model.n_hypotheses
    c = generate_candidates(
        model, hand, obj, T, q_open, rng, prior=k, mode=decode_mode(model, hand, 1.0, True), constants=False
    )
    fp, fn = obj.sample_surface(FEATURE_POINTS, seed=2)
    p, margin = score_candidates(
        model,
        hand,
        obj,
        c.T_object_wrist,
        c.q,
        contact_features(ContactRefiner(hand), c.T_object_wrist, c.q, fp, fn),
    )
    p = np.where(placement_ok(tester.scene, c.T_object_wrist, c.q), p, p - 2.0)  # placement failures last
    out: dict[str, list[bool]] = {"network": [], "prior": [], "both": []}
    for i in range(len(T)):
        here = c.proposal == i
        for name, sel in (
            ("network", here & (c.generator == 0)),
            ("prior", here & (c.generator == 1)),
            ("both", here),
        ):
            idx = np.flatnonzero(sel)
            j = idx[rank(p[idx], margin[idx], c.proposal[idx], 1, 1)[0]]
            out[name].append(bool(tester.run(c.T_object_wrist[j], c.q[j]).success))
    return {name: np.array(v) for name, v in out.items()}


def _keyed_reproduction(item: tuple[int, Any]) -> tuple[int, dict[str, np.ndarray]]:
    i, task = item
    return i, reproduction_unit(task)


def run_reproduction(
    job: SelectionJob,
    data: Sequence[Any],
    hands: Sequence[str],
    per_hand: int,
    loader: Callable[[str], Any],
    *,
    workers: int = 2,
    progress: bool = True,
    ray: str | None = None,
) -> dict[str, Any]:
    """Reproduction with K (in ``workers`` processes, or on the Ray cluster at ``ray``): at ``per_hand`` stored wrist poses per hand of the test ``data`` (spread evenly,
    as ``evaluate`` picks them), the success of the score's top candidate of each pool
    (:func:`reproduction_unit`), with Wilson intervals (:mod:`machagrasp.stats`)."""
    from tqdm import tqdm

    from .._io import even_subsample
    from ..data import load_grasps
    from ..hand import load_hand
    from ..procs import map_unordered, single_thread_worker
    from ..stats import wilson_interval

    if per_hand <= 0:
        return {}
    g = load_grasps(list(data))
    tasks: list[Any] = []
    for spec in hands:
        h = g.hand_id(load_hand(spec).name)
        idx = even_subsample(np.flatnonzero(g.hand_index == h), per_hand)
        for o in dict.fromkeys(int(x) for x in g.object_index[idx]):
            sel = idx[g.object_index[idx] == o]
            tasks.append((job, spec, str(g.object_ids[o]), g.T_object_wrist[sel], loader))
    results: dict[int, dict[str, np.ndarray]] = {}
    bar = tqdm(total=len(tasks), desc="reproduction with K", unit="object", disable=not progress)
    files = cluster_files(job.checkpoint, hands, (t[2] for t in tasks)) if ray is not None else None
    for i, res in map_unordered(
        _keyed_reproduction,
        list(enumerate(tasks)),
        workers,
        initializer=single_thread_worker,
        ray=ray,
        files=files,
    ):
        results[i] = res
        bar.update(1)
    bar.close()
    out: dict[str, Any] = {}
    for spec in hands:
        mine = [results[i] for i, t in enumerate(tasks) if t[1] == spec]
        row = {}
        for pool in ("network", "prior", "both"):
            ok = np.concatenate([r[pool] for r in mine]) if mine else np.zeros(0, bool)
            lo, hi = wilson_interval(int(ok.sum()), len(ok))
            row[pool] = {
                "n": len(ok),
                "successes": int(ok.sum()),
                "rate": float(ok.mean()) if len(ok) else None,
                "ci95": [lo, hi],
            }
        out[spec] = row
    return out


def _rescore_task(
    item: tuple[str, dict[str, np.ndarray], str, Callable[[str], Any]],
) -> tuple[str, str, np.ndarray, np.ndarray, np.ndarray]:
    from ..data import cached_object
    from ..hand import cached_hand
    from ..refine import ContactRefiner
    from ..sim import build_scene

    hand_spec, unit, checkpoint, loader = item
    if checkpoint not in _MODELS:
        _MODELS.clear()
        _MODELS[checkpoint] = loader(checkpoint)
    model = _MODELS[checkpoint]
    hand, obj = cached_hand(hand_spec), cached_object(str(unit["object_id"]))
    fp, fn = obj.sample_surface(FEATURE_POINTS, seed=2)
    T, q = unit["T_object_wrist"], unit["q"]
    p, m = score_candidates(model, hand, obj, T, q, contact_features(ContactRefiner(hand), T, q, fp, fn))
    ok = unit["placement_ok"] if "placement_ok" in unit else placement_ok(build_scene(hand, obj), T, q)
    return hand_spec, str(unit["object_id"]), p, m, ok


def rescore(
    units: dict[str, list[dict[str, np.ndarray]]],
    checkpoint: str,
    loader: Callable[[str], Any],
    *,
    workers: int = 2,
    progress: bool = True,
    ray: str | None = None,
) -> dict[str, list[dict[str, np.ndarray]]]:
    """The same candidates and verdicts with the probabilities of another scored checkpoint: judge a new
    score on stored verdicts, without a hold test (in ``workers`` processes, or on the Ray cluster at
    ``ray``)."""
    from tqdm import tqdm

    from ..procs import map_unordered, single_thread_worker

    tasks = [(h, u, checkpoint, loader) for h, us in units.items() for u in us if int(u["n_proposals"]) > 0]
    scores: dict[tuple[str, str], tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
    bar = tqdm(total=len(tasks), desc="rescoring", unit="object", disable=not progress)
    files = None
    if ray is not None:
        files = cluster_files(checkpoint, (t[0] for t in tasks), (str(t[1]["object_id"]) for t in tasks))
    for h, oid, p, m, ok in map_unordered(
        _rescore_task, tasks, workers, initializer=single_thread_worker, ray=ray, files=files
    ):
        scores[(h, oid)] = (p, m, ok)
        bar.update(1)
    bar.close()
    out: dict[str, list[dict[str, np.ndarray]]] = {}
    for h, us in units.items():
        out[h] = []
        for u in us:
            key = (h, str(u["object_id"]))
            if key in scores:
                p, m, ok = scores[key]
                u = {**u, "probability": p, "predicted_margin": m, "placement_ok": ok}
            out[h].append(u)
    return out
