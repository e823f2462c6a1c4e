#!/usr/bin/env bash
# Issue 9, KAL vs MSE over seeds: calibrate seeds 1-2 like seed 0, then one evaluation of all six checkpoints on
# the same subset (100 stored grasps per hand, 10 objects x 10 proposals per hand; strict; no baselines).
set -euo pipefail
cd "$(dirname "$0")/../.."
MG=.venv/bin/machagrasp; D=static_assets/data
until [ -f runs/v2/TRAINED ]; do sleep 20; done
for s in 1 2; do
  for l in kal mse; do
    $MG calibrate --checkpoint runs/v2/${l}_s$s/best.safetensors --data $D/train --max-grasps-per-hand 300 \
      --margins 0 0.05 > logs/cal_${l}_s$s.log 2>&1 &
  done
  wait
done
until [ -f runs/v2/EVALUATED ]; do sleep 20; done
$MG evaluate --checkpoint static_assets/checkpoints/kal.safetensors --compare static_assets/checkpoints/mse.safetensors \
  runs/v2/kal_s1/best.safetensors runs/v2/mse_s1/best.safetensors runs/v2/kal_s2/best.safetensors runs/v2/mse_s2/best.safetensors \
  --hands shadowhand allegro barrett --data $D/unseen_real $D/unseen_proc --train-data $D/train \
  --max-grasps-per-hand 100 --proposals-per-object 10 --max-objects 10 --baselines --workers 2 --no-progress \
  --out static_assets/checkpoints/eval/seeds.json --report static_assets/checkpoints/eval/seeds.md > logs/eval_seeds.log 2>&1
echo done > runs/v2/SEEDS
