"""Generate and select: candidate articulations from several generators, a learned success score that ranks
them, and the selection metric.

* :mod:`._scored`: the scored-decode data set (candidates at naive proposals on training objects, decoded
  and hold-tested) that trains the score;
* :mod:`._features`: the contact features the score reads;
* :mod:`._train_score`: fitting and calibrating the score, saved inside a copy of the network's checkpoint;
* :mod:`._candidates`: every generator's candidates through one decode;
* :mod:`._rank`: ranking by the score (or by ε), and :func:`best` (no physics);
* :mod:`._evaluate`: the selection metric (every candidate hold-tested once, rankers judged offline) and
  :mod:`._report` its Markdown and the score's reliability diagram;
* :mod:`._metrics`: AUC, calibration error, reliability.
"""

from ._evaluate import METHODS as METHODS
from ._evaluate import RANKERS as RANKERS
from ._evaluate import SelectionJob as SelectionJob
from ._evaluate import add_beside as add_beside
from ._evaluate import candidate_versions as candidate_versions
from ._evaluate import judge as judge
from ._evaluate import load_candidates as load_candidates
from ._evaluate import merge_verdicts as merge_verdicts
from ._evaluate import rescore as rescore
from ._evaluate import run_reproduction as run_reproduction
from ._evaluate import run_selection as run_selection
from ._evaluate import save_candidates as save_candidates
from ._evaluate import summarise_selection as summarise_selection
from ._features import FEATURE_NAMES as FEATURE_NAMES
from ._features import contact_features as contact_features
from ._metrics import auc as auc
from ._metrics import expected_calibration_error as expected_calibration_error
from ._metrics import reliability as reliability
from ._rank import EPSILON_POINTS as EPSILON_POINTS
from ._rank import SELECTION_RANKERS as SELECTION_RANKERS
from ._rank import RankedGrasp as RankedGrasp
from ._rank import Ranking as Ranking
from ._rank import ScoredHypotheses as ScoredHypotheses
from ._rank import best as best
from ._rank import check_score as check_score
from ._rank import rank as rank
from ._rank import score_candidates as score_candidates
from ._rank import score_hypotheses as score_hypotheses
from ._report import judged_rankers as judged_rankers
from ._report import render_reliability as render_reliability
from ._report import render_selection as render_selection
from ._report import selection_rows as selection_rows
from ._scored import GENERATORS as GENERATORS
from ._scored import ScoredConfig as ScoredConfig
from ._scored import generate_candidates as generate_candidates
from ._scored import load_scored as load_scored
from ._scored import scored_summary as scored_summary
from ._scored import synthesise_scored as synthesise_scored
from ._train_score import ScoreTrainConfig as ScoreTrainConfig
from ._train_score import train_score as train_score
