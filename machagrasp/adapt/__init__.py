"""``machagrasp adapt --hand HAND.urdf --out DIR``: adapt a checkpoint to a new hand in one command.

Stages, each leaving its output in ``DIR`` and skipped by a rerun that finds it there:

1. **synthesis** (``DIR/data``, the ``machagrasp synth`` layout): procedural objects of the training
   families, up to 10 stable grasps each from the closing oracle, strict hold-test labels. The default is
   the single-pre-shape oracle (``--preshapes 1``), which fits the time budget; resumable per shard;
2. **finetune** (``DIR/finetune``, the ``machagrasp finetune`` run folder): the base checkpoint fine-tuned on
   them (object encoder frozen); resumable per epoch;
3. **calibration** (``DIR/finetuned.safetensors``, ``DIR/calibration.json``): the decode mode (opening
   margin or contact-refinement band) chosen on the few-shot data's validation objects and written into the
   fine-tuned checkpoint, as ``machagrasp calibrate`` does;
4. **choice** (``DIR/adapted.safetensors``, ``DIR/choice.json``): on held-out choice objects, the fine-tuned
   and the base checkpoint hold-tested at the same wrist poses; the fine-tuned one is kept only where it holds
   more, else the base is (``adapted.safetensors`` is the kept one, the decision in its metadata);
5. **evaluation** (``DIR/evaluation.json``): on other held-out objects, the base checkpoint ("before"), the
   kept one ("after") and the fine-tuned one hold-tested at the same wrist poses (``machagrasp evaluate``'s
   proposals for the seed), with the closing oracle for reference.

The run's options and each stage's wall and CPU time are in ``DIR/adapt.json``; a rerun with other options
for a finished stage is refused (:class:`~machagrasp.errors.AdaptFolderError`). ``machagrasp predict`` and
the viewer take the result with ``--checkpoint DIR/adapted.safetensors``.
"""

from ._args import STAGES as STAGES
from ._args import TRAIN_FAMILIES as TRAIN_FAMILIES
from ._args import AdaptArgs as AdaptArgs
from ._folder import AdaptFolder as AdaptFolder
from ._run import adapt as adapt
from ._run import adapt_main as adapt_main
from ._run import method_labels as method_labels
from ._run import render as render
