"""The names an evaluation's results use: the baseline methods, their labels, and the metrics."""

from __future__ import annotations

ORACLE, PCA_MEAN, NN, STORED = "oracle", "pca_mean", "nn", "stored"
BASELINES = (ORACLE, PCA_MEAN, NN, STORED)
"""The baseline methods, in the order the results list them (after the checkpoints)."""
LABELS = {ORACLE: "Oracle (closing)", PCA_MEAN: "PCA mean", NN: "NN retrieval", STORED: "Stored GT"}
"""Display names in the report and the plot (a checkpoint is shown by its own name)."""
METRICS = ("reproduction", "proposal")


def label(method: str) -> str:
    """A method's display name."""
    return LABELS.get(method, method)
