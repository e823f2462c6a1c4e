#!/usr/bin/env bash
# Issue 11's zero-shot table again after the three-hand checkpoints change: the shipped multi-hand checkpoint
# against the shipped three-hand KAL on the real hands (same command as tools/v2/multi.sh's last step).
set -euo pipefail
cd "$(dirname "$0")/../.."
MG=.venv/bin/machagrasp; C=static_assets/checkpoints; D=static_assets/data; E=$C/eval
$MG evaluate --checkpoint $C/multihand_kal.safetensors --compare $C/kal.safetensors --hands shared \
  --data $D/unseen_real --train-data $D/train --proposals-per-object 20 --max-objects 4 --max-grasps-per-hand 0 \
  --baselines oracle mid --workers 2 --no-progress \
  --out $E/zeroshot_multihand.json --report $E/zeroshot_multihand.md
