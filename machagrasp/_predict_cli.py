"""``machagrasp predict``: articulations at given or proposed wrist poses, optionally hold-tested and
exported (the inference API is :mod:`machagrasp.predict`)."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import tyro

from .errors import CheckpointError
from .hand import HandModel, load_hand
from .objects import ObjectModel, load_object
from .predict import MachaGrasp, Prediction, default_best_checkpoint, default_checkpoints


@dataclass(frozen=True)
class PredictArgs:
    hand: str
    """URDF path or bundled hand name."""
    object: str
    """Mesh file, demo object name (mug, bottle, box, torus, lshape) or object id (``procedural:box:3``,
    ``mesh:<path>[@<scale>]``)."""
    wrist: tuple[float, float, float, float, float, float, float] | None = None
    """x y z qw qx qy qz: T_object_wrist (metres, wxyz). Default: --proposals 1."""
    proposals: int | None = None
    """Predict at N wrist poses from the proposal sampler instead."""
    checkpoint: Path | None = None
    """Default: the bundled KAL checkpoint for the hand (with ``--best``, the bundled KAL checkpoint with a
    success score)."""
    scale: float = 1.0
    seed: int = 0
    json: Annotated[bool, tyro.conf.arg(name="json")] = False
    export: Path | None = None
    """Hold-test every prediction and write them into this folder, best first: ``grasp.json`` and ``grasp.py``
    (the best grasp as JSON and as a Python snippet), ``scene.xml`` (a MuJoCo scene with a keyframe per grasp)
    and ``gallery.npz`` (all of them); see :mod:`machagrasp.export`."""
    protocol: str = "strict"
    """The hold test of ``--export``: ``strict``, ``paper`` or ``dro``."""
    best: int | None = None
    """Return the N grasps most likely to hold, best first: candidates at ``--wrist-proposals`` naive wrist
    poses, no physics, ranked by the checkpoint's success score (each with its probability) on a hand it was
    trained on, by the Ferrari–Canny ε (each with its ε) on any other (``--ranker``). With ``--export`` only
    these N are hold-tested, and they keep the ranking's order."""
    wrist_proposals: int = 32
    """With ``--best``: naive wrist proposals ranked over."""
    ranker: Literal["auto", "score", "epsilon"] = "auto"
    """With ``--best``: ``auto`` (the score on a hand the checkpoint was trained on, else ε), ``score`` or
    ``epsilon``."""


def predict_main(argv: list[str]) -> int:
    from .geometry import matrix_to_quat_wxyz, quat_wxyz_to_matrix

    args = tyro.cli(PredictArgs, args=argv, prog="machagrasp predict")
    hand = load_hand(args.hand)
    obj = load_object(args.object, scale=args.scale)
    if args.checkpoint is not None:
        ckpt, chosen = args.checkpoint, "given"
    elif args.best is not None:
        ckpt, chosen = default_best_checkpoint(hand)
    else:
        ckpt, _, chosen = default_checkpoints(hand)
        chosen = f"default for this hand: {chosen}"
    if not Path(ckpt).is_file():
        raise CheckpointError("no checkpoint", source=ckpt, fix="pass --checkpoint path/to/model.safetensors")
    model = MachaGrasp.from_checkpoint(ckpt)
    if args.best is not None:
        return _best_main(args, hand, obj, model, Path(ckpt))
    if args.wrist is not None:
        T = np.eye(4)
        T[:3, 3] = args.wrist[:3]
        T[:3, :3] = quat_wxyz_to_matrix(np.array(args.wrist[3:]))
        Ts = T[None]
    else:
        from .sim import HoldTester, propose_at_least

        scene = HoldTester(hand, obj).scene
        pts, nrm = obj.sample_surface(2048, 0)
        # at least one pose, or a NoProposalError naming the likely cause (never an empty batch)
        Ts = propose_at_least(
            scene, pts, nrm, args.proposals or 1, np.random.default_rng(args.seed)
        ).T_object_wrist
    t0 = time.perf_counter()
    pred = model.predict(hand, obj, Ts)
    dt = time.perf_counter() - t0
    rows = [
        {
            "q": pred.q[i].round(6).tolist(),
            "amplitudes": pred.amplitudes[i].round(6).tolist(),
            "T_object_wrist": {
                "position": Ts[i][:3, 3].round(6).tolist(),
                "quat_wxyz": matrix_to_quat_wxyz(Ts[i][:3, :3]).round(6).tolist(),
            },
        }
        for i in range(len(Ts))
    ]
    out = {
        "hand": hand.name,
        "object": obj.object_id,
        "checkpoint": str(ckpt),
        "checkpoint_choice": chosen,
        "model": model.name,
        "joint_names": list(pred.joint_names),
        "seconds": round(dt, 5),
        **rows[0],
        "predictions": rows if len(rows) > 1 else None,
    }
    if args.export is not None:
        out["export"] = _export_predictions(args, hand, obj, model.name, Path(ckpt), pred)
    if args.json:
        print(json.dumps(out))
    else:
        print(f"{hand.name} on {obj.name} with {model.name} ({ckpt}; {chosen}), {dt * 1000:.1f} ms")
        for r in rows:
            print(f"  wrist {r['T_object_wrist']}")
            print("  " + "  ".join(f"{n}={v:+.3f}" for n, v in zip(pred.joint_names, r["q"])))
        if "export" in out:
            e = out["export"]
            print(f"exported {e['grasps']} grasps ({e['successes']} hold, {args.protocol}) to {args.export}:")
            print("  " + "  ".join(e["files"].values()))
    return 0


def _export_predictions(
    args: PredictArgs, hand: HandModel, obj: ObjectModel, model_name: str, ckpt: Path, pred: Prediction
) -> dict[str, Any]:
    """``predict --export DIR``: hold-test each prediction, then write the grasps best first."""
    from .export import Grasp, hold_margin, write_exports
    from .sim import HoldTester

    tester = HoldTester(hand, obj)
    cfg = tester.config_for(args.protocol)  # an unknown protocol is a ConfigError here, before any test
    grasps = []
    for i in range(len(pred.q)):
        result = tester.run(pred.T_object_wrist[i], pred.q[i], protocol=cfg.name)
        grasps.append(
            Grasp(
                hand, obj, pred.T_object_wrist[i], pred.q[i], result, hold_margin(result, cfg),
                amplitudes=pred.amplitudes[i], model=model_name, extra={"prediction": i},
            )
        )  # fmt: skip
    object_ref = args.object if args.scale == 1.0 else obj.object_id
    assert args.export is not None
    files = write_exports(args.export, grasps, hand_ref=args.hand, object_ref=object_ref, checkpoint=ckpt)
    return {
        "grasps": len(grasps),
        "successes": sum(g.success for g in grasps),
        "protocol": args.protocol,
        "files": {k: str(v) for k, v in files.items()},
    }


def _best_main(args: PredictArgs, hand: HandModel, obj: ObjectModel, model: MachaGrasp, ckpt: Path) -> int:
    """``predict --best N``: the score's N best grasps; with ``--export`` those N hold-tested, in that order."""
    from .errors import ConfigError
    from .geometry import matrix_to_quat_wxyz

    if args.best is None or args.best < 1:
        raise ConfigError(f"--best {args.best}: ask for at least one grasp", fix="e.g. --best 5")
    t0 = time.perf_counter()
    ranker = None if args.ranker == "auto" else args.ranker
    ranking = model.best(
        hand, obj, n_wrist=args.wrist_proposals, top=args.best, seed=args.seed, ranker=ranker
    )
    dt = time.perf_counter() - t0
    rows = [
        {
            "rank": i + 1,
            "probability": _round(g.probability),
            "predicted_margin": _round(g.margin),
            "epsilon": _round(g.epsilon),
            "generator": g.generator,
            "proposal": g.proposal,
            "q": g.q.round(6).tolist(),
            "T_object_wrist": {
                "position": g.T_object_wrist[:3, 3].round(6).tolist(),
                "quat_wxyz": matrix_to_quat_wxyz(g.T_object_wrist[:3, :3]).round(6).tolist(),
            },
        }
        for i, g in enumerate(ranking.grasps)
    ]
    out: dict[str, Any] = {
        "hand": hand.name,
        "object": obj.object_id,
        "checkpoint": str(ckpt),
        "model": model.name,
        "joint_names": list(hand.dof_names),
        "ranker": ranking.ranker,
        "candidates": ranking.candidates,
        "proposals": ranking.proposals,
        "seconds": round(dt, 4),
        "best": rows,
    }
    if args.export is not None and ranking.grasps:
        out["export"] = _export_ranked(args, hand, obj, model.name, ckpt, ranking.grasps)
    if args.json:
        print(json.dumps(out))
        return 0
    by = "its success score" if ranking.ranker == "score" else "Ferrari–Canny ε"
    if ranking.ranker != "score" and model.best_ranker(hand) == "epsilon":
        by += " (no score for this hand)"
    print(
        f"{hand.name} on {obj.name} with {model.name}: {len(rows)} best of {ranking.candidates} candidates at "
        f"{ranking.proposals} wrist proposals, ranked by {by}, {dt * 1000:.0f} ms (no physics)"
    )
    for r, g in zip(rows, ranking.grasps):
        print(f"  #{r['rank']}  {g.quality_text()}  {r['generator']:<8} wrist {r['T_object_wrist']}")
    if "export" in out:
        e = out["export"]
        print(f"hold-tested the {e['grasps']} ({e['successes']} hold, {args.protocol}) into {args.export}:")
        print("  " + "  ".join(e["files"].values()))
    return 0


def _export_ranked(
    args: PredictArgs, hand: HandModel, obj: ObjectModel, model_name: str, ckpt: Path, grasps: Any
) -> dict[str, Any]:
    """Hold-test the ranked grasps and write them in the score's order."""
    from .export import Grasp, hold_margin, write_exports
    from .sim import HoldTester

    tester = HoldTester(hand, obj)
    cfg = tester.config_for(args.protocol)
    out = []
    for i, g in enumerate(grasps):
        result = tester.run(g.T_object_wrist, g.q, protocol=cfg.name)
        extra = {"rank": i + 1, "generator": g.generator}
        extra.update(
            {k: v for k, v in (("probability", g.probability), ("epsilon", g.epsilon)) if v is not None}
        )
        out.append(
            Grasp(
                hand,
                obj,
                g.T_object_wrist,
                g.q,
                result,
                hold_margin(result, cfg),
                model=model_name,
                extra=extra,
            )
        )
    assert args.export is not None
    object_ref = args.object if args.scale == 1.0 else obj.object_id
    files = write_exports(
        args.export, out, hand_ref=args.hand, object_ref=object_ref, checkpoint=ckpt, ranked=True
    )
    return {
        "grasps": len(out),
        "successes": sum(g.success for g in out),
        "protocol": args.protocol,
        "hold": [bool(g.success) for g in out],
        "files": {k: str(v) for k, v in files.items()},
    }


def _round(x: float | None) -> float | None:
    return None if x is None else round(x, 4)
