"""One (hand, object) unit: every method's articulations at the unit's wrist poses, hold-tested.

For reproduction the poses are the stored grasps' (the oracle closes from the open pre-shape with the
stored spread joints); for proposals they come from :func:`machagrasp.sim.evaluation_proposals`, seeded by
(seed, hand, object) so that every method, and ``evaluate-selection`` and ``adapt``, see the same poses.
"""

from __future__ import annotations

import dataclasses
import time
from typing import Any

import numpy as np
import torch

from ..errors import ConfigError
from ._baselines import object_descriptor
from ._job import Unit, Worker
from ._names import ALONE, BUDGET, DECODED, MID, NN, OPEN, ORACLE, PCA_MEAN, STORED

Holds = dict[str, tuple[np.ndarray, list[str], float]]
"""protocol -> (success per grasp, reason per grasp, hold-test seconds)."""


def open_pose(hand: Any) -> np.ndarray:
    """(D,) the constant open pose: every flex joint halfway from mid-range to its opening limit (a quarter
    of its range open), spread and wrist joints at mid-range."""
    return hand.mid_q - 0.25 * (hand.upper - hand.lower) * hand.closing_direction


class UnitRun:
    """The methods run on one unit; :attr:`out` collects their hold-test records."""

    def __init__(self, w: Worker, unit: Unit) -> None:
        from ..data import cached_object
        from ..sim import HoldTester, SimConfig

        self.job, self.models, self.unit = w.job, w.models, unit
        self.hand = hand = w.hand(unit.hand)
        t0 = time.perf_counter()
        self.obj = cached_object(unit.object_id)
        self.tester = HoldTester(hand, self.obj, SimConfig())
        self.out: dict[str, Any] = {
            "hand": unit.hand,
            "object": unit.object_id,
            "error": None,
            "setup_seconds": time.perf_counter() - t0,
            "records": [],
            "sweep": [],
            "model_errors": {},
        }
        self.base = self.job.baselines.get(unit.hand)
        self.flex_squeeze = (self.tester.config.strict.squeeze * (hand.upper - hand.lower))[
            hand.closing_direction != 0
        ]

    def hold(self, T: np.ndarray, q: np.ndarray) -> Holds:
        """Hold-test the grasps (T[i], q[i]) under every protocol of the job."""
        res = {}
        for p in self.job.protocols:
            t = time.perf_counter()
            rs = [self.tester.run(T[i], q[i], protocol=p) for i in range(len(q))]  # type: ignore[arg-type]
            res[p] = (
                np.array([r.success for r in rs], dtype=bool),
                [r.reason for r in rs],
                time.perf_counter() - t,
            )
        return res

    def record(
        self, metric: str, method: str, T: np.ndarray, q: np.ndarray, seconds: float, q_gt: np.ndarray | None
    ) -> None:
        """Hold-test a method's articulations and record them, with joint errors where q_gt is known."""
        hand = self.hand
        err = clos = tip = None
        if q_gt is not None and len(q):
            err = np.abs(q - q_gt)
            clos = ((q - q_gt) * hand.closing_direction)[:, hand.closing_direction != 0]
            tip = self.tip_error(q, q_gt)
        for p, (ok, reasons, hold_s) in self.hold(T, q).items():
            self.out["records"].append(
                {
                    "metric": metric,
                    "method": method,
                    "protocol": p,
                    "success": ok,
                    "reasons": reasons,
                    "method_seconds": seconds,
                    "hold_seconds": hold_s,
                    "abs_error": err,
                    "closing_error": clos,
                    "over_closed": None if clos is None else np.any(clos > self.flex_squeeze + 1e-9, axis=1),
                    "tip_error": tip,
                }
            )

    def tip_error(self, q: np.ndarray, q_gt: np.ndarray) -> np.ndarray:
        """(N,) each grasp's fingertip position error (m): the mean over fingertips of the distance between
        the tip points at ``q`` and at the stored ``q_gt`` (wrist frame, so the wrist pose cancels)."""
        kin = self.hand.kinematics(torch.float64)
        tips = kin.tip_positions(np.concatenate([q, q_gt])).detach().numpy()  # (2N, n_tips, 3)
        return np.linalg.norm(tips[: len(q)] - tips[len(q) :], axis=-1).mean(axis=-1)

    def predict(self, name: str, T: np.ndarray, mode: Any = None) -> tuple[np.ndarray, float]:
        """Model ``name``'s articulations at T and the seconds it took, encodings not cached; ``mode`` (a
        :class:`~machagrasp.predict.DecodeMode`) overrides its calibrated decode for every hand."""
        from ..predict import MachaGrasp

        m = self.models[name]
        fresh = MachaGrasp(m.net, m.meta, m.name)  # empty caches: each metric pays its own encoding
        if mode is not None:
            fresh.use_decode(mode)
        t = time.perf_counter()
        q = fresh.predict(self.hand, self.obj, T).q
        return q, time.perf_counter() - t

    def run_methods(self, metric: str, T: np.ndarray, q_open: np.ndarray, q_gt: np.ndarray | None) -> None:
        """Every checkpoint (calibrated, alone, with the baselines' budget) and every enabled baseline."""
        for name in self.models:
            self.run_checkpoint(metric, name, T, q_gt)
        if ORACLE in self.job.methods:
            self.run_oracle(metric, T, q_open, q_gt)
        for start, (q, dt) in self.starts(T).items():
            self.record(metric, start, T, q, dt, q_gt)
            decode = self.baseline_decode()
            if decode is not None:
                model, mode = decode
                t = time.perf_counter()
                q_ref = model.contact_refine(self.hand, self.obj, T, q, mode)
                self.record(metric, start + DECODED, T, q_ref, dt + time.perf_counter() - t, q_gt)

    def run_checkpoint(self, metric: str, name: str, T: np.ndarray, q_gt: np.ndarray | None) -> None:
        """Checkpoint ``name`` with its calibrated decode, alone (no refinement), and, where its decode
        refines, with the baselines' closing budget."""
        from ..predict import DecodeMode

        try:
            q, dt = self.predict(name, T)
        except ConfigError as e:  # e.g. more DoF than the model's d_max
            self.out["model_errors"][name] = str(e)
            return
        self.record(metric, name, T, q, dt, q_gt)
        q, dt = self.predict(name, T, DecodeMode())
        self.record(metric, name + ALONE, T, q, dt, q_gt)
        mode = self.models[name].decode_mode(self.hand)
        if mode.refine and mode.max_close != self.job.decode_budget:
            q, dt = self.predict(name, T, dataclasses.replace(mode, max_close=self.job.decode_budget))
            self.record(metric, name + BUDGET, T, q, dt, q_gt)

    def starts(self, T: np.ndarray) -> dict[str, tuple[np.ndarray, float]]:
        """The enabled physics-free starts at the poses T: start -> (q (n, D), seconds)."""
        hand, methods, out = self.hand, self.job.methods, {}
        n = len(T)
        if MID in methods:
            out[MID] = (np.tile(hand.mid_q, (n, 1)), 0.0)
        if OPEN in methods:
            out[OPEN] = (np.tile(open_pose(hand), (n, 1)), 0.0)
        if self.base is not None and PCA_MEAN in methods:
            out[PCA_MEAN] = (np.tile(self.base.mean_q, (n, 1)), 0.0)
        if self.base is not None and NN in methods:
            t = time.perf_counter()
            pts, _ = self.obj.sample_surface(2048, seed=0)
            q = self.base.nearest(T, object_descriptor(pts[:1024]))
            out[NN] = (q, time.perf_counter() - t)
        return out

    def baseline_decode(self) -> tuple[Any, Any] | None:
        """(model, mode) that refine the baselines: the first checkpoint's calibrated depth band for this
        hand, with the baselines' closing budget; None without a checkpoint."""
        if not self.models:
            return None
        from ..predict import DecodeMode

        model = next(iter(self.models.values()))
        mode = model.decode_mode(self.hand)
        band = (mode.min_depth, mode.tolerance) if mode.refine else (0.0, DecodeMode().tolerance)
        return model, DecodeMode(
            refine=True, min_depth=band[0], tolerance=band[1], max_close=self.job.decode_budget
        )

    def run_oracle(self, metric: str, T: np.ndarray, q_open: np.ndarray, q_gt: np.ndarray | None) -> None:
        """The closing oracle from q_open, hold-tested at the wrist pose as simulated."""
        from ..sim import close_hand

        hand = self.hand
        t = time.perf_counter()
        qs, Ts = [], []
        for i in range(len(T)):
            qc, Tc, _ = close_hand(self.tester, T[i], q_open[i])
            qs.append(qc)
            Ts.append(Tc)
        dt = time.perf_counter() - t
        self.record(
            metric, ORACLE, np.array(Ts).reshape(-1, 4, 4), np.array(qs).reshape(-1, hand.dof), dt, q_gt
        )

    def reproduction(self) -> None:
        """The methods at the stored wrist poses, the stored q itself, and the margin sweep."""
        unit, job = self.unit, self.job
        if not len(unit.q):
            return
        q_gt = np.asarray(unit.q, dtype=np.float64)
        self.run_methods("reproduction", unit.T, self.hand.flex_opened(q_gt), q_gt)
        if STORED in job.methods:
            self.record("reproduction", STORED, unit.T, q_gt, 0.0, q_gt)
        if job.margins and job.checkpoints:
            self.margin_sweep(job.checkpoints[0][0])

    def margin_sweep(self, name: str) -> None:
        """Reproduction success of model ``name`` with each decode margin alone."""
        from ..predict import DecodeMode

        for margin in self.job.margins:
            try:
                q, _ = self.predict(name, self.unit.T, DecodeMode(margin=margin))
            except ConfigError:
                break
            for p, (ok, _, hold_s) in self.hold(self.unit.T, q).items():
                self.out["sweep"].append(
                    {"margin": margin, "protocol": p, "success": ok, "hold_seconds": hold_s}
                )

    def proposals(self) -> None:
        """The methods at seeded wrist proposals on the object (the same poses for every method)."""
        from ..sim import evaluation_proposals

        unit, job = self.unit, self.job
        if not unit.proposals or job.proposals_per_object <= 0:
            return
        t = time.perf_counter()
        props, _ = evaluation_proposals(
            self.tester.scene, self.obj, unit.object_id, job.proposals_per_object, job.seed
        )
        self.out["proposal_seconds"] = time.perf_counter() - t
        self.out["n_proposals"] = len(props.T_object_wrist)
        self.out["proposal_attempts"] = props.attempts
        if len(props.T_object_wrist):
            self.run_methods("proposal", props.T_object_wrist, props.q_open, None)


def evaluate_unit(w: Worker, unit: Unit) -> dict[str, Any]:
    """One unit's records: reproduction first, then proposals."""
    run = UnitRun(w, unit)
    run.reproduction()
    run.proposals()
    return run.out
