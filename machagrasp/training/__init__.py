"""Training: ``machagrasp pretrain-objects`` (PointNet++ autoencoder, Chamfer), ``machagrasp train``
(L = L_eig + L_KAL, or L_eig + L_MSE as the ablation) and ``machagrasp finetune`` (few-shot adaptation to a
new hand), on the CPU or a CUDA GPU (``--device``), single process or DDP under ``torchrun`` (NCCL between
GPUs, gloo between CPU processes).

CPU efficiency without losing what the paper's recipe does:

* the object encoder is pretrained and frozen, so its features are computed once per (object, rotation)
  for a fixed bank of augmentation rotations (``TrainConfig.n_rotations``) and cached; the pose and
  articulation noise stay random every step;
* the morphology encoder runs once per distinct hand in a batch (three here), not once per sample;
* KAL weights are computed once per grasp at its ground-truth q.

A run folder holds ``config.json``, ``log.csv``, ``loss.png``, ``last.safetensors`` / ``best.safetensors``
(inference checkpoints), ``feature_cache.pt`` (the frozen encoder's features) and ``state.pt`` (optimizer,
scheduler, epoch, RNG; loaded with ``weights_only=True``), each written atomically, and ``summary.json`` at
the end: an interrupted run resumes where it stopped.

The modules, in the order a run uses them:

==================  =====================================================================================
``config``          the options (:class:`RunOptions`, :class:`TrainConfig`) and the model presets
``device``          the device, its process-group backend, mixed precision, the preset for the device
``distributed``     rank and world size under ``torchrun``; barriers
``network``         the network to train: fresh (with the pretrained object encoder) or from a checkpoint
``data``            the splits, the per-hand table (eigengrasps), KAL weights and batches
``features``        the frozen object encoder's feature cache
``step``            the training step (one module, so DDP syncs it), the learning-rate schedule
``loop``            one epoch of training, one pass of validation
``run_state``       the run folder: log, checkpoints, resume state, summary
``train``           :func:`train`, which puts them together
``pretrain``        the object autoencoder: pretraining and its checkpoint format
``finetune``        few-shot fine-tuning options, turned into a :class:`TrainConfig`
``cli``             the three commands' entry points
==================  =====================================================================================
"""

from __future__ import annotations

from .config import DEFAULT_AE as DEFAULT_AE
from .config import RunOptions as RunOptions
from .config import TrainConfig as TrainConfig
from .config import preset_config as preset_config
from .finetune import FinetuneArgs as FinetuneArgs
from .finetune import finetune as finetune
from .finetune import finetune_config as finetune_config
from .pretrain import PretrainConfig as PretrainConfig
from .pretrain import load_autoencoder as load_autoencoder
from .pretrain import pretrain as pretrain
from .train import train as train
