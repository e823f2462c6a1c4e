#!/usr/bin/env bash
# Issue 9, after the train set is complete: the whole v2 chain again on it — seed 0 of KAL and MSE, the shipped
# checkpoints (calibrated, fine-tuned on robotiq3f, evaluated into eval/), then seeds 1-2 and their comparison.
# The previous runs are kept in runs/v2_prev. About 1.5 h on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/../.."
if [ -d runs/v2 ]; then rm -rf runs/v2_prev; mv runs/v2 runs/v2_prev; fi
SEEDS=0 tools/v2/train.sh
tools/v2/eval.sh
SEEDS="1 2" tools/v2/train.sh
tools/v2/seeds.sh
