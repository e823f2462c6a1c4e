"""``machagrasp-viewer``: the grasp explorer, a viser web app over the MachaGrasp model and the hold test.

The app is thin: it keeps GUI state and draws; every action is a call into :mod:`machagrasp`.

    from app import GraspViewer, ViewerConfig
    viewer = GraspViewer(ViewerConfig(hand="robotiq3f", object="mug", port=8080))
    print(viewer.url)
"""

from ._config import ViewerConfig as ViewerConfig
from ._hold_jobs import HoldOutcome as HoldOutcome
from ._hold_jobs import format_outcome as format_outcome
from ._panels import LAYOUT_OVERLAID as LAYOUT_OVERLAID
from ._panels import LAYOUT_SIDE as LAYOUT_SIDE
from ._panels import MODE_LIVE as MODE_LIVE
from ._panels import MODE_MANUAL as MODE_MANUAL
from ._predictor import Predictor as Predictor
from ._predictor import load_predictor as load_predictor
from ._state import COMPARE as COMPARE
from ._state import PRIMARY as PRIMARY
from ._viewer import GraspViewer as GraspViewer
