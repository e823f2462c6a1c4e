#!/usr/bin/env bash
# Issue 11, held-out twins: a multi-hand checkpoint without the bundled allegro (shadowhand, barrett and the 55
# procedural hands), evaluated zero-shot on the bundled allegro, the real allegro and 12 fresh procedural hands
# (seed 8), beside the multi-hand checkpoint that saw the bundled allegro, a constant start + decode and the oracle.
set -euo pipefail
cd "$(dirname "$0")/../.."
MG=.venv/bin/machagrasp; D=static_assets/data; R=runs/mh
HANDS="shadowhand barrett $($MG stats $R/data | awk '/stable \// && $2 >= 20 {print $1}')"
[ -f $R/kal_noallegro/summary.json ] || $MG train --data $D/train $R/data --hands $HANDS --loss kal --preset cpu \
  --epochs 20 --local-points 128 --seed 0 --threads 2 --out $R/kal_noallegro --name "KAL multi-hand, no allegro"
$MG calibrate --checkpoint $R/kal_noallegro/best.safetensors --data $D/train --hands shadowhand barrett \
  --max-grasps-per-hand 150 --margins 0 --threads 2
.venv/bin/python tools/v2/multi_hands.py $R/fresh 12 8 > /dev/null
$MG evaluate --checkpoint $R/kal_noallegro/best.safetensors --compare static_assets/checkpoints/multihand_kal.safetensors \
  --hands allegro shared:allegro $(ls $R/fresh/*.urdf) --data $D/unseen_real --train-data $D/train \
  --proposals-per-object 20 --max-objects 4 --max-grasps-per-hand 0 --baselines oracle mid --workers 2 --no-progress \
  --out static_assets/checkpoints/eval/zeroshot_heldout.json --report static_assets/checkpoints/eval/zeroshot_heldout.md
