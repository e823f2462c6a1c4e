#!/usr/bin/env bash
# Issue 9: ship seed 0 of the v2 runs, calibrate, fine-tune robotiq3f, and write the reports in eval/.
set -euo pipefail
cd "$(dirname "$0")/../.."
MG=.venv/bin/machagrasp; C=static_assets/checkpoints; D=static_assets/data; E=$C/eval
cp runs/v2/kal_s0/best.safetensors $C/kal.safetensors
cp runs/v2/mse_s0/best.safetensors $C/mse.safetensors
for l in kal mse; do
  $MG calibrate --checkpoint $C/$l.safetensors --data $D/train --max-grasps-per-hand 300 --margins 0 0.05 > logs/cal_$l.log 2>&1 &
done
wait
for l in kal mse; do
  $MG finetune --checkpoint $C/$l.safetensors --hand robotiq3f --data $D/fewshot_robotiq3f --out runs/v2/ft_$l \
    --threads 1 --name "${l^^} few-shot robotiq3f" > logs/ft_$l.log 2>&1 &
done
wait
for l in kal mse; do
  cp runs/v2/ft_$l/best.safetensors $C/robotiq3f_$l.safetensors
  $MG calibrate --checkpoint $C/robotiq3f_$l.safetensors --data $D/fewshot_robotiq3f --max-grasps-per-hand 100 --margins 0 0.05 > logs/cal_ft_$l.log 2>&1 &
done
wait
echo calibrated > runs/v2/CALIBRATED
tools/v2/eval_anchors.sh
$MG evaluate --checkpoint $C/kal.safetensors --compare $C/mse.safetensors --hands shadowhand allegro barrett \
  --data $D/unseen_real $D/unseen_proc --train-data $D/train --proposals-per-object 20 --max-objects 20 --max-grasps-per-hand 0 \
  --protocol all --workers 2 --no-progress --out $E/base_proposals.json --report $E/base_proposals.md --plot $E/base_proposals.png > logs/eval_prop.log 2>&1
$MG evaluate --checkpoint $C/kal.safetensors --compare $C/mse.safetensors --hands shared \
  --data $D/unseen_real --train-data $D/train --proposals-per-object 20 --max-objects 4 --max-grasps-per-hand 0 \
  --baselines oracle mid --workers 2 --no-progress --out $E/zeroshot.json --report $E/zeroshot.md --plot $E/zeroshot.png > logs/eval_zs.log 2>&1
echo done > runs/v2/EVALUATED
