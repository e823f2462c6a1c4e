#!/usr/bin/env bash
# Issue 11: a multi-embodiment checkpoint (the three bundled training hands + 60 procedural hands), then
# zero-shot on the real hands in ../shared/assets/hands against the three-hand checkpoint, the closing oracle
# and a constant start through the same decode.
set -euo pipefail
cd "$(dirname "$0")/../.."
MG=.venv/bin/machagrasp; D=static_assets/data; R=runs/mh
$MG synth --out $R/data --hands $(ls $R/hands/*.urdf) --objects procedural:30,5 --proposals-per-object 6 \
  --max-stable-per-object 3 --objects-per-shard 2 --preshapes 1 --workers 2 > logs/synth_mh2.log 2>&1  # resumes
# hands with >= 20 stable grasps (a hand with a handful may get none in the 8:1:1 object split)
HANDS="shadowhand allegro barrett $($MG stats $R/data | awk '/stable \// && $2 >= 20 {print $1}')"
$MG train --data $D/train $R/data --hands $HANDS --loss kal --preset cpu --epochs 20 --local-points 128 --seed 0 --threads 2 \
  --out $R/kal --name "KAL multi-hand" > logs/train_mh.log 2>&1
$MG calibrate --checkpoint $R/kal/best.safetensors --data $D/train --max-grasps-per-hand 150 --margins 0 --threads 2 > logs/cal_mh.log 2>&1
tools/v2/multi_eval.sh $R/kal/best.safetensors $R/zeroshot > logs/eval_mh.log 2>&1
echo done > $R/DONE
