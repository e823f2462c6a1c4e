#!/usr/bin/env bash
# The reports that carry every protocol (strict, paper, dro): reproduction at stored wrist poses and the
# robotiq3f few-shot pair. Run by eval.sh; on its own after a protocol changes (issue 10).
set -euo pipefail
cd "$(dirname "$0")/../.."
MG=.venv/bin/machagrasp; C=static_assets/checkpoints; D=static_assets/data; E=$C/eval
mkdir -p logs
$MG evaluate --checkpoint $C/kal.safetensors --compare $C/mse.safetensors --hands shadowhand allegro barrett \
  --data $D/unseen_real $D/unseen_proc --train-data $D/train --proposals-per-object 0 --max-grasps-per-hand 150 \
  --margin-sweep 0 --protocol all --workers 2 --no-progress \
  --out $E/base_reproduction.json --report $E/base_reproduction.md --plot $E/base_reproduction.png > logs/eval_repro.log 2>&1
$MG evaluate --checkpoint $C/robotiq3f_kal.safetensors --compare $C/robotiq3f_mse.safetensors $C/kal.safetensors --hands robotiq3f \
  --data $D/unseen_real $D/unseen_proc --train-data $D/fewshot_robotiq3f --train-split all --proposals-per-object 0 \
  --max-grasps-per-hand 300 --margin-sweep 0 --protocol all --workers 2 --no-progress \
  --out $E/fewshot.json --report $E/fewshot.md --plot $E/fewshot.png > logs/eval_fewshot.log 2>&1
