"""The names an evaluation's results use: the methods, their labels, and the metrics.

Every physics-free baseline start (constant mid-range pose, constant open pose, PCA mean, nearest
neighbour) is measured alone and through the same decode-time contact refinement as the model
(``<start>+decode``); each checkpoint also alone (``<name> alone``, no refinement) and, where its decode
refines, with the baselines' closing budget (``<name> budget``).
"""

from __future__ import annotations

from typing import Any

ORACLE, PCA_MEAN, NN, STORED, MID, OPEN = "oracle", "pca_mean", "nn", "stored", "mid", "open"
STARTS = (MID, OPEN, PCA_MEAN, NN)
"""Physics-free starts that also get the decode."""
BASELINES = (ORACLE, MID, OPEN, PCA_MEAN, NN, STORED)
"""The baseline methods (``--baselines``), in the order the results list them (after the checkpoints)."""
DECODED = "+decode"
ALONE = " alone"
BUDGET = " budget"
LABELS = {
    ORACLE: "Oracle (closing)",
    MID: "Constant mid-range",
    OPEN: "Constant open",
    PCA_MEAN: "PCA mean",
    NN: "NN retrieval",
    STORED: "Stored GT",
}
"""Display names in the report and the plot (a checkpoint is shown by its own name)."""
METRICS = ("reproduction", "proposal")


def label(method: str) -> str:
    """A method's display name (``mid+decode`` -> ``Constant mid-range + decode``)."""
    if method.endswith(DECODED):
        return f"{LABELS.get(method[: -len(DECODED)], method[: -len(DECODED)])} + decode"
    return LABELS.get(method, method)


def method_order(checkpoints: list[str], baselines: tuple[str, ...] = BASELINES) -> list[str]:
    """Every method name an evaluation may report, in report order: each checkpoint (calibrated decode,
    alone, with the baselines' budget), then each baseline start (alone, + decode), the oracle, stored."""
    names: list[str] = []
    for c in checkpoints:
        names += [c, c + ALONE, c + BUDGET]
    for b in (MID, OPEN, PCA_MEAN, NN):
        if b in baselines:
            names += [b, b + DECODED]
    names += [b for b in (ORACLE, STORED) if b in baselines]
    return names


def protocol_tag(out: dict[str, Any], protocol: str) -> str:
    """``paper/3``: the protocol with the version this evaluation ran (``protocol_versions``)."""
    version = out.get("protocol_versions", {}).get(protocol)
    return protocol if version is None else f"{protocol}/{version}"
