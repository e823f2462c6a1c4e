#!/usr/bin/env bash
# Issue 11's zero-shot table: a multi-hand checkpoint (default: the shipped one) against the shipped three-hand
# KAL on the real hands, with the oracle and a constant start through the same decode. Writes OUT.json / OUT.md
# (default: eval/zeroshot_multihand). tools/v2/multi.sh ends with it; re-run it when the three-hand KAL changes.
set -euo pipefail
cd "$(dirname "$0")/../.."
MG=.venv/bin/machagrasp; C=static_assets/checkpoints; D=static_assets/data
CK=${1:-$C/multihand_kal.safetensors}; OUT=${2:-$C/eval/zeroshot_multihand}
$MG evaluate --checkpoint "$CK" --compare $C/kal.safetensors --hands shared \
  --data $D/unseen_real --train-data $D/train --proposals-per-object 20 --max-objects 4 --max-grasps-per-hand 0 \
  --baselines oracle mid --workers 2 --no-progress --out "$OUT.json" --report "$OUT.md"
