"""Generate and select: candidate articulations from several generators, a learned success score that ranks
them, and the selection metric.

* :mod:`._scored`: the scored-decode data set (candidates at naive proposals on training objects, decoded
  and hold-tested) that trains the score;
"""

from ._scored import GENERATORS as GENERATORS
from ._scored import ScoredConfig as ScoredConfig
from ._scored import generate_candidates as generate_candidates
from ._scored import load_scored as load_scored
from ._scored import scored_summary as scored_summary
from ._scored import synthesise_scored as synthesise_scored
