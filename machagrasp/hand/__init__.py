"""Any hand URDF -> an immutable :class:`HandModel`, its tokens, graph and kinematics."""

from ._bundled import bundled_hands as bundled_hands
from ._bundled import more_hands as more_hands
from ._bundled import shared_hands as shared_hands
from ._checks import HandWarning as HandWarning
from ._config import HandConfig as HandConfig
from ._kinematics import KAL_LAMBDA as KAL_LAMBDA
from ._kinematics import KAL_LENGTH_UNIT as KAL_LENGTH_UNIT
from ._kinematics import HandKinematics as HandKinematics
from ._meshes import load_mesh_arrays as load_mesh_arrays
from ._model import HandModel as HandModel
from ._model import cached_hand as cached_hand
from ._model import load_hand as load_hand
from ._model import load_hand_from_string as load_hand_from_string
from ._model import resolve_hand_path as resolve_hand_path
from ._tokens import D_MAX as D_MAX
from ._tokens import TOKEN_DIM as TOKEN_DIM
from ._tokens import HandBatch as HandBatch
from ._tokens import HandTokens as HandTokens
from ._tokens import collate_hands as collate_hands
from ._tokens import hand_batch as hand_batch
from ._tokens import hand_tokens as hand_tokens
from ._types import Geometry as Geometry
from ._types import Joint as Joint
from ._types import Link as Link
from ._types import Mimic as Mimic
from ._types import Primitive as Primitive
