"""Data sets: schema, the synthesis driver, loading, PCA eigengrasps and augmentation."""

from ._augment import AugmentConfig as AugmentConfig
from ._augment import augment_points as augment_points
from ._augment import augment_pose as augment_pose
from ._augment import rotation_bank as rotation_bank
from ._choice import Candidate as Candidate
from ._choice import best_of_preshapes as best_of_preshapes
from ._choice import best_with_anchor_checks as best_with_anchor_checks
from ._choice import candidate_preshapes as candidate_preshapes
from ._dataset import GraspSet as GraspSet
from ._dataset import load_grasps as load_grasps
from ._dataset import object_split as object_split
from ._eigengrasps import eigengrasps as eigengrasps
from ._eigengrasps import project as project
from ._objects import cached_object as cached_object
from ._objects import object_ids_for as object_ids_for
from ._schema import REASONS as REASONS
from ._schema import list_shards as list_shards
from ._schema import read_manifest as read_manifest
from ._schema import read_shard as read_shard
from ._schema import write_manifest as write_manifest
from ._synth import SynthConfig as SynthConfig
from ._synth import pending_shards as pending_shards
from ._synth import perturb as perturb
from ._synth import prepare as prepare
from ._synth import run_shards as run_shards
from ._synth import summarise as summarise
