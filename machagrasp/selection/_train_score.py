"""``machagrasp train-score``: fit the success score on scored decodes and attach it to the grasp network.

The score reads the generator network's own hand and object embeddings, so it is trained for one network and
saved inside a copy of its checkpoint (``OUT/scored.safetensors``, the network's weights unchanged plus the
score). Candidates are split by object (``val_share`` of the training objects held out); every generator gets
an equal share of the loss, so that none is outside the score's distribution; the temperature that
calibrates the probability is fitted on the held-out objects. ``OUT/score.json`` holds the metrics.
"""

from __future__ import annotations

import dataclasses
import hashlib
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from .._io import atomic_write_json
from ..data import REASON_CODE
from ..errors import DataError
from ._features import FEATURE_NAMES, N_FEATURES, contact_features
from ._scored import GENERATORS, cluster_files, load_scored

FEATURE_POINTS = 1024
"""Surface points (with normals) the contact features are computed on."""


@dataclass(frozen=True)
class ScoreTrainConfig:
    """Train the success score of a grasp network on scored decodes."""

    checkpoint: Path
    """The generator network the scored decodes were made with."""
    data: tuple[Path, ...]
    """Scored-decode sets (``machagrasp synth-scored``)."""
    out: Path
    """Run folder: the feature cache, ``score.json`` and ``scored.safetensors``."""
    epochs: int = 40
    batch_size: int = 512
    lr: float = 1e-3
    weight_decay: float = 1e-4
    val_share: float = 0.15
    """Share of the training objects held out to choose the epoch and fit the temperature."""
    seed: int = 0
    hidden: tuple[int, ...] = (256, 128)
    dropout: float = 0.1
    use_object: bool = True
    margin_weight: float = 0.5
    """Weight of the margin regression (successes only) beside the success loss."""
    placed_only: bool = True
    """Train on the candidates that pass the strict test's placement (penetration) check only: the ranking
    sets the others aside by that check, which needs no physics, so the score learns what decides the rest."""
    workers: int = 2
    """Processes computing the contact features."""
    ray: str | None = None
    """``auto`` or a Ray cluster's ADDRESS (host:6379): compute the contact features on that cluster
    (``workers`` is then unused), with the hands' and objects' files sent along. Default: local processes."""
    threads: int = 2


def _is_val(object_id: str, share: float, seed: int) -> bool:
    h = hashlib.sha1(f"score:{seed}:{object_id}".encode()).digest()
    return int.from_bytes(h[:8], "little") / 2**64 < share


def _features_task(args: tuple[str, str, np.ndarray, np.ndarray]) -> np.ndarray:
    from ..data import cached_object
    from ..hand import cached_hand
    from ..refine import ContactRefiner

    spec, oid, T, q = args
    hand, obj = cached_hand(spec), cached_object(oid)
    pts, nrm = obj.sample_surface(FEATURE_POINTS, seed=2)
    return contact_features(ContactRefiner(hand), T, q[:, : hand.dof], pts, nrm)


def _poses(pos: np.ndarray, quat: np.ndarray) -> np.ndarray:
    from ..geometry import quat_wxyz_to_matrix

    T = np.tile(np.eye(4), (len(pos), 1, 1))
    T[:, :3, 3] = pos
    T[:, :3, :3] = (
        np.stack([quat_wxyz_to_matrix(x) for x in quat.astype(np.float64)]) if len(pos) else T[:, :3, :3]
    )
    return T


def candidate_features(
    s: dict[str, Any], workers: int, progress: bool = True, *, ray: str | None = None
) -> np.ndarray:
    """(C, N_FEATURES) contact features of every candidate of a loaded scored set, by (hand, object); on the
    Ray cluster at ``ray`` when given."""
    from tqdm import tqdm

    from ..procs import map_unordered, single_thread_worker

    T = _poses(s["wrist_pos"], s["wrist_quat"])
    keys = s["hand_index"].astype(np.int64) * 1_000_003 + np.unique(s["object_id"], return_inverse=True)[1]
    groups = [np.flatnonzero(keys == k) for k in np.unique(keys)]
    tasks = [
        (s["hands"][int(s["hand_index"][g[0]])]["spec"], str(s["object_id"][g[0]]), T[g], s["q"][g])
        for g in groups
    ]
    out = np.zeros((len(T), N_FEATURES), dtype=np.float32)
    files = cluster_files(None, (t[0] for t in tasks), (t[1] for t in tasks)) if ray is not None else None
    results = list(
        tqdm(
            map_unordered(
                _indexed_features,
                list(enumerate(tasks)),
                workers,
                initializer=single_thread_worker,
                ray=ray,
                files=files,
            ),
            total=len(tasks),
            desc="contact features",
            unit="group",
            disable=not progress,
        )
    )
    for i, feats in results:
        out[groups[i]] = feats
    return out


def _indexed_features(item: tuple[int, tuple[str, str, np.ndarray, np.ndarray]]) -> tuple[int, np.ndarray]:
    i, task = item
    return i, _features_task(task)


def _embeddings(model: Any, s: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """(C, dm) the network's morphology embedding and (C, F) standardised object embedding per candidate."""
    from ..data import cached_object
    from ..hand import cached_hand

    m_rows = []
    for h in s["hands"]:
        morph, _, _ = model.encode_hand(cached_hand(h["spec"]))
        m_rows.append(morph.m[0].numpy())
    ids, inverse = np.unique(s["object_id"], return_inverse=True)
    f_rows = []
    with torch.no_grad():
        for oid in ids:
            f_rows.append(
                model.net.normalized_object(model.encode_object(cached_object(str(oid))))[0].numpy()
            )
    return np.stack(m_rows)[s["hand_index"]], np.stack(f_rows)[inverse]


def _weights(generator: np.ndarray) -> np.ndarray:
    """(C,) per-candidate loss weights giving every generator the same share (mean 1)."""
    counts = np.bincount(generator, minlength=len(GENERATORS)).astype(np.float64)
    present = counts > 0
    w = np.zeros(len(counts))
    w[present] = 1.0 / counts[present]
    w = w[generator]
    return w / w.mean()


def fit_temperature(logits: np.ndarray, labels: np.ndarray) -> float:
    """The temperature T > 0 minimising the negative log-likelihood of ``sigmoid(logit / T)``."""
    x = torch.as_tensor(logits, dtype=torch.float64)
    y = torch.as_tensor(labels, dtype=torch.float64)
    log_t = torch.zeros((), dtype=torch.float64, requires_grad=True)
    opt = torch.optim.LBFGS([log_t], lr=0.5, max_iter=100)

    def closure() -> torch.Tensor:
        opt.zero_grad()
        loss = nn.functional.binary_cross_entropy_with_logits(x / log_t.exp(), y)
        loss.backward()
        return loss

    opt.step(closure)
    return float(log_t.detach().exp().clamp(0.05, 20.0))


def train_score(cfg: ScoreTrainConfig, model: Any, progress: bool = True) -> dict[str, Any]:
    """Train, calibrate and save the score of ``model`` (the network of ``cfg.checkpoint``, a
    :class:`~machagrasp.predict.MachaGrasp`); returns the metrics written to ``OUT/score.json``."""
    from ..checkpoint import save_checkpoint
    from ..model import ScoreConfig, SuccessScore

    torch.manual_seed(cfg.seed)
    torch.set_num_threads(max(1, cfg.threads))
    cfg.out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    s = load_scored(list(cfg.data))
    if "success" not in s or not len(s["success"]):
        raise DataError("no scored decodes in the data", fix="make them with `machagrasp synth-scored`")
    cache = cfg.out / "features.npz"
    key = hashlib.sha1(
        np.ascontiguousarray(s["q"]).tobytes()
        + np.ascontiguousarray(s["wrist_pos"]).tobytes()
        + " ".join(FEATURE_NAMES).encode()
    ).hexdigest()  # the candidates and the features computed
    if cache.is_file() and str(np.load(cache)["key"]) == key:
        feats = np.load(cache)["features"]
    else:
        feats = candidate_features(s, cfg.workers, progress, ray=cfg.ray)
        np.savez(cache, features=feats, key=key)
    if cfg.placed_only:
        placed = ~np.isin(s["reason"], [REASON_CODE["penetration"], REASON_CODE["self_collision"]])
        s = {
            k: (v[placed] if isinstance(v, np.ndarray) and len(v) == len(placed) else v) for k, v in s.items()
        }
        feats = feats[placed]
    m, f_obj = _embeddings(model, s)
    val = np.array([_is_val(str(o), cfg.val_share, cfg.seed) for o in s["object_id"]])
    if val.all() or not val.any():
        raise DataError(
            "the held-out share leaves no training or no validation object", fix="change --val-share"
        )
    net = model.net
    d_max = net.cfg.morphology.d_max
    score = SuccessScore(
        ScoreConfig(N_FEATURES, cfg.hidden, cfg.dropout, cfg.use_object),
        morph_dim=net.cfg.morphology.morph_dim,
        obj_dim=net.cfg.pointnet.out_dim,
        d_max=d_max,
    )
    train = ~val
    fm = torch.from_numpy(feats[train]).float()
    score.set_feature_normalization(fm.mean(0), fm.std(0))
    tensors = _tensors(s, feats, m, f_obj, d_max)
    history, best = _fit(score, tensors, np.flatnonzero(train), np.flatnonzero(val), cfg, progress)
    score.load_state_dict(best["state"])
    logits = _logits(score, tensors, np.flatnonzero(val))
    temperature = fit_temperature(logits, s["success"][val])
    score.temperature.fill_(temperature)
    metrics = _report(s, val, logits, temperature, best["epoch"], history, cfg, time.perf_counter() - t0)
    net.cfg = dataclasses.replace(net.cfg, score=score.cfg)
    net.score = score
    meta = {
        **model.meta,
        "score": {k: metrics[k] for k in ("val_auc", "val_ece", "temperature", "candidates")},
    }
    meta.pop("model_config", None)
    save_checkpoint(cfg.out / "scored.safetensors", net, meta)
    atomic_write_json(cfg.out / "score.json", metrics, indent=1)
    return metrics


def _tensors(
    s: dict[str, Any], feats: np.ndarray, m: np.ndarray, f_obj: np.ndarray, d_max: int
) -> dict[str, torch.Tensor]:
    """The score's inputs and targets, one row per candidate."""
    T = _poses(s["wrist_pos"], s["wrist_quat"])
    return {
        "m": torch.from_numpy(m).float(),
        "f": torch.from_numpy(f_obj).float(),
        "t": torch.from_numpy(T[:, :3, 3]).float(),
        "R": torch.from_numpy(T[:, :3, :3]).float(),
        "q": torch.from_numpy(s["q"][:, :d_max]).float(),
        "x": torch.from_numpy(feats).float(),
        "y": torch.from_numpy(s["success"].astype(np.float32)),
        "margin": torch.from_numpy(np.nan_to_num(s["margin"].astype(np.float32), nan=0.0)),
        "w": torch.from_numpy(_weights(s["generator"].astype(np.int64)).astype(np.float32)),
    }


def _report(
    s: dict[str, Any],
    val: np.ndarray,
    logits: np.ndarray,
    temperature: float,
    epoch: int,
    history: list[dict[str, float]],
    cfg: ScoreTrainConfig,
    seconds: float,
) -> dict[str, Any]:
    """The run's metrics on the held-out objects (calibrated), its history and options."""
    from ._metrics import auc, expected_calibration_error, reliability

    p_val = 1.0 / (1.0 + np.exp(-logits / temperature))
    y_val = s["success"][val]
    g_val = s["generator"][val]
    return {
        "candidates": len(val),
        "train_candidates": int((~val).sum()),
        "val_candidates": int(val.sum()),
        "val_objects": len(np.unique(s["object_id"][val])),
        "best_epoch": epoch,
        "temperature": temperature,
        "val_auc": auc(p_val, y_val),
        "val_ece": expected_calibration_error(p_val, y_val),
        "val_reliability": reliability(p_val, y_val),
        "val_auc_per_generator": {
            g: auc(p_val[g_val == i], y_val[g_val == i])
            for i, g in enumerate(GENERATORS)
            if (g_val == i).any()
        },
        "history": history,
        "seconds": round(seconds, 1),
        "config": {
            k: (str(v) if isinstance(v, Path) else [str(x) for x in v] if k == "data" else v)
            for k, v in dataclasses.asdict(cfg).items()
        },
    }


def _logits(score: Any, x: dict[str, torch.Tensor], idx: np.ndarray) -> np.ndarray:
    score.eval()
    out = []
    with torch.no_grad():
        for i in range(0, len(idx), 4096):
            j = torch.from_numpy(idx[i : i + 4096])
            logit, _ = score(x["m"][j], x["f"][j], x["t"][j], x["R"][j], x["q"][j], x["x"][j])
            out.append(logit.numpy())
    return np.concatenate(out) if out else np.zeros(0)


def _fit(
    score: Any,
    x: dict[str, torch.Tensor],
    train: np.ndarray,
    val: np.ndarray,
    cfg: ScoreTrainConfig,
    progress: bool,
) -> tuple[list[dict[str, float]], dict[str, Any]]:
    """Adam with cosine decay; keeps the epoch with the lowest held-out weighted loss."""
    from tqdm import tqdm

    from ._metrics import auc

    opt = torch.optim.AdamW(score.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    steps = max(1, len(train) // cfg.batch_size) * cfg.epochs
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, steps)
    gen = torch.Generator().manual_seed(cfg.seed)
    history: list[dict[str, float]] = []
    best: dict[str, Any] = {"loss": np.inf}
    for epoch in tqdm(range(cfg.epochs), desc="score", disable=not progress):
        score.train()
        order = train[torch.randperm(len(train), generator=gen).numpy()]
        total = 0.0
        for i in range(0, len(order) - cfg.batch_size + 1, cfg.batch_size):
            j = torch.from_numpy(order[i : i + cfg.batch_size])
            loss = _loss(score, x, j, cfg.margin_weight)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            total += float(loss.detach())
        score.eval()
        with torch.no_grad():
            jv = torch.from_numpy(val)
            val_loss = float(_loss(score, x, jv, cfg.margin_weight))
        logits = _logits(score, x, val)
        row = {
            "epoch": epoch,
            "train_loss": total / max(1, len(order) // cfg.batch_size),
            "val_loss": val_loss,
            "val_auc": auc(logits, x["y"][jv].numpy()),
        }
        history.append(row)
        if val_loss < best["loss"]:
            best = {
                "loss": val_loss,
                "epoch": epoch,
                "state": {k: v.clone() for k, v in score.state_dict().items()},
            }
    return history, best


def _loss(score: Any, x: dict[str, torch.Tensor], j: torch.Tensor, margin_weight: float) -> torch.Tensor:
    logit, margin = score(x["m"][j], x["f"][j], x["t"][j], x["R"][j], x["q"][j], x["x"][j])
    y, w = x["y"][j], x["w"][j]
    bce = (nn.functional.binary_cross_entropy_with_logits(logit, y, reduction="none") * w).mean()
    ok = y > 0.5
    reg = (((margin - x["margin"][j]) ** 2) * w * ok).sum() / (w * ok).sum().clamp_min(1e-6)
    return bce + margin_weight * reg
