"""MuJoCo: the hand-object scene, the hold test, the closing oracle and wrist-pose proposals."""

from ._config import PROTOCOL_VERSIONS as PROTOCOL_VERSIONS
from ._config import PROTOCOLS as PROTOCOLS
from ._config import Protocol as Protocol
from ._config import SimConfig as SimConfig
from ._config import protocol_config as protocol_config
from ._config import protocol_label as protocol_label
from ._hold import HoldTester as HoldTester
from ._hold import hold_test as hold_test
from ._hold import pose_to_wxyz as pose_to_wxyz
from ._hold import wrist_pose as wrist_pose
from ._oracle import OracleConfig as OracleConfig
from ._oracle import OracleGrasp as OracleGrasp
from ._oracle import close_hand as close_hand
from ._oracle import oracle_grasp as oracle_grasp
from ._proposals import ProposalConfig as ProposalConfig
from ._proposals import Proposals as Proposals
from ._proposals import open_preshape as open_preshape
from ._proposals import propose_at_least as propose_at_least
from ._proposals import propose_wrist_poses as propose_wrist_poses
from ._proposals import wrist_from_surface as wrist_from_surface
from ._result import DIRECTION_NAMES as DIRECTION_NAMES
from ._result import DRO_PUSH_ORDER as DRO_PUSH_ORDER
from ._result import Frame as Frame
from ._result import HoldResult as HoldResult
from ._scene import Scene as Scene
from ._scene import build_scene as build_scene
