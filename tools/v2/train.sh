#!/usr/bin/env bash
# Issue 9: KAL and MSE, three seeds each, on the v2 train set. Two runs at a time (one thread each); the MSE
# run of a seed reuses the KAL run's feature cache (same seed, same rotation bank, same objects).
set -uo pipefail
cd "$(dirname "$0")/../.."
MG=.venv/bin/machagrasp
D=static_assets/data/train
EP=${EPOCHS:-30}; LP=${LOCAL_POINTS:-128}
for seed in ${SEEDS:-0 1 2}; do
  $MG train --data $D --loss kal --preset cpu --epochs $EP --local-points $LP --seed $seed --threads 1 \
    --out runs/v2/kal_s$seed --name KAL > logs/train_kal_s$seed.log 2>&1 &
  kal=$!
  until [ -f runs/v2/kal_s$seed/feature_cache.pt ] || ! kill -0 $kal 2>/dev/null; do sleep 10; done
  mkdir -p runs/v2/mse_s$seed; cp runs/v2/kal_s$seed/feature_cache.pt runs/v2/mse_s$seed/ 2>/dev/null
  $MG train --data $D --loss mse --preset cpu --epochs $EP --local-points $LP --seed $seed --threads 1 \
    --out runs/v2/mse_s$seed --name MSE > logs/train_mse_s$seed.log 2>&1 &
  mse=$!
  wait $kal $mse
done
echo done > runs/v2/TRAINED
