"""``machagrasp evaluate``: success rates and timings of MachaGrasp checkpoints beside the baselines.

Metrics, per hand and per protocol:

* **reproduction**: the wrist poses of the stored stable grasps in the test data (held-out objects); each
  method's articulation at each pose; the share that passes the hold test;
* **proposal**: wrist poses from :func:`machagrasp.sim.propose_wrist_poses` on the test objects (seeded, the
  same poses for every method); the share that passes.

Methods, measured side by side in one run:

* every checkpoint given (named by its ``MachaGrasp.name``, e.g. ``KAL``, ``MSE``);
* ``oracle``: the GraspIt!-style closing oracle (:func:`machagrasp.sim.close_hand`) from the proposal's open
  pre-shape, or, for reproduction, from the open pre-shape at the stored pose with the spread joints at the
  stored q. Like the synthesis, it is hold-tested at the wrist pose *as simulated* at the end of closing;
* ``pca_mean``: the mean of the hand's training articulations, whatever the object and pose;
* ``nn``: the articulation of the training grasp of that hand whose (wrist translation, rot6d, object
  descriptor) is nearest (:class:`HandBaselines`);
* ``stored`` (reproduction only): the stored ground-truth q itself, a sanity row that is 1.0 by
  construction (shards hold grasps exactly as they were hold-tested).

**Time per successful grasp** = (proposal time + the method's own time: prediction, retrieval or the
oracle's closing simulation) / successes. The hold test is not part of a method's time; its time is
reported separately, and so is the scene compilation every method shares.

Work is split into one unit per (hand, object): one :class:`~machagrasp.sim.HoldTester`, one batched
prediction per model and metric. Units run in ``--workers`` processes.

Modules, in the order an evaluation runs: ``_args`` (the options), ``_plan`` (checkpoints, hands, data and
the units), ``_job`` (the job and its units), ``_workers`` (the unit pool), ``_unit`` (one unit's methods and hold tests), ``_baselines`` (PCA
mean, nearest neighbour), ``_summary`` (rates; the intervals are :mod:`machagrasp.stats`), ``_report`` (Markdown),
``_plot`` (PNG), ``_run`` (the whole run) and ``_cli`` (the command).
"""

from ..stats import wilson_interval as wilson_interval
from ._args import EvaluateArgs as EvaluateArgs
from ._baselines import HandBaselines as HandBaselines
from ._baselines import object_descriptor as object_descriptor
from ._baselines import pose_features as pose_features
from ._cli import evaluate_main as evaluate_main
from ._names import BASELINES as BASELINES
from ._names import LABELS as LABELS
from ._names import METRICS as METRICS
from ._plan import resolve_hands as resolve_hands
from ._plot import render_plot as render_plot
from ._report import render_report as render_report
from ._run import run_evaluation as run_evaluation
from ._summary import summarise as summarise
