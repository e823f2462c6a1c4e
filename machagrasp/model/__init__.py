"""Neural network modules: PointNet++ object encoder (+ autoencoder), EmbodimentTransformer-based
morphology encoder, amplitude predictor, the composed :class:`MachaGraspNet`, and the losses.

Masks follow two conventions: ``pad_mask`` (B, M) is True at *padding* (PyTorch key_padding_mask), while
``dof_mask`` (B, D_max) is True at *valid* DoF positions ``j < dof``.

Presets (``ModelConfig.paper()`` / ``ModelConfig.cpu()``):

=========================  ==========================  ==============================
part                       paper                       cpu
=========================  ==========================  ==============================
PointNet++ SA1 / SA2       64-64-128 / 128-128-256     32-32-64 / 64-64-128 (÷2)
  neighbours per ball      32 / 64                     16 / 32
SA3 → f_obj                256-512-1024 → 1024         128-256-512 → 512
joint MLP + transformer    31→128→128, 8 L, 16 H, 1024 31→64→64, 3 L, 4 H, 256
morphology head → m        128→512→512                 64→128→128
eigengrasp heads (K = 9)   128→256→1                   64→64→1
amplitude transformer      d 128, 8 L, 16 H, ff 1024   d 64, 3 L, 4 H, ff 256
amplitude heads            128→64→1                    64→32→1
parameters                 7.28 M                      0.65 M
=========================  ==========================  ==============================
"""

from ._amplitude import AmplitudeConfig as AmplitudeConfig
from ._amplitude import AmplitudePredictor as AmplitudePredictor
from ._amplitude import clamp_to_limits as clamp_to_limits
from ._amplitude import decode as decode
from ._autoencoder import PointAutoencoder as PointAutoencoder
from ._autoencoder import PointDecoder as PointDecoder
from ._autoencoder import PointDecoderConfig as PointDecoderConfig
from ._autoencoder import chamfer_distance as chamfer_distance
from ._checks import dof_mask_from_dof as dof_mask_from_dof
from ._embodiment_transformer import EmbodimentTransformer as EmbodimentTransformer
from ._embodiment_transformer import EmbodimentTransformerConfig as EmbodimentTransformerConfig
from ._losses import articulation_errors as articulation_errors
from ._losses import eigengrasp_loss as eigengrasp_loss
from ._losses import kal_loss as kal_loss
from ._losses import mse_loss as mse_loss
from ._losses import penetration_and_contact as penetration_and_contact
from ._losses import primitive_depth as primitive_depth
from ._losses import winner_takes_all as winner_takes_all
from ._machagrasp import GraspPrediction as GraspPrediction
from ._machagrasp import MachaGraspNet as MachaGraspNet
from ._model_config import ModelConfig as ModelConfig
from ._model_config import config_from_dict as config_from_dict
from ._model_config import config_to_dict as config_to_dict
from ._morphology import MorphologyConfig as MorphologyConfig
from ._morphology import MorphologyEncoder as MorphologyEncoder
from ._morphology import MorphologyOutput as MorphologyOutput
from ._morphology import canonical_tokens as canonical_tokens
from ._pointnet2 import PointNet2Config as PointNet2Config
from ._pointnet2 import PointNet2Encoder as PointNet2Encoder
from ._pointnet2 import SetAbstractionConfig as SetAbstractionConfig
from ._rotation import rot6d as rot6d
from ._rotation import rot6d_to_matrix as rot6d_to_matrix
from ._sampling import ball_query as ball_query
from ._sampling import farthest_point_sample as farthest_point_sample
from ._score import ScoreConfig as ScoreConfig
from ._score import SuccessScore as SuccessScore
