"""Data sets: schema, the synthesis driver, loading, PCA eigengrasps and augmentation."""

from ._augment import AugmentConfig as AugmentConfig
from ._augment import augment_points as augment_points
from ._augment import augment_pose as augment_pose
from ._augment import rotation_bank as rotation_bank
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
from ._synth import SynthConfig as SynthConfig
from ._synth import perturb as perturb
from ._synth import summarise as summarise
