"""What the probes sample: ``per_hand`` stored grasps of one hand, spread evenly over the set
(:func:`machagrasp._io.even_subsample`, as ``evaluate`` and ``calibrate`` pick theirs), grouped by object."""

from collections.abc import Iterator

import numpy as np

from machagrasp._io import even_subsample
from machagrasp.data import GraspSet
from machagrasp.objects import ObjectModel, object_from_id


def per_object(g: GraspSet, hand_name: str, per_hand: int) -> Iterator[tuple[ObjectModel, np.ndarray]]:
    """(object, indices of its sampled grasps into ``g``) for each object the sample touches."""
    sel = even_subsample(np.flatnonzero(g.hand_index == g.hand_id(hand_name)), per_hand)
    for oi in np.unique(g.object_index[sel]):
        yield object_from_id(str(g.object_ids[oi])), sel[g.object_index[sel] == oi]
