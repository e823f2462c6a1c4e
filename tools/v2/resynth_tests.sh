#!/usr/bin/env bash
# Issue 10: the two unseen test sets again, with the anchor checks (the Makefile's `data` options), into
# runs/v3data; they replace static_assets/data/unseen_{real,proc} once complete.
set -euo pipefail
cd "$(dirname "$0")/../.."
MG=.venv/bin/machagrasp; R=runs/v3data
V2="--preshapes 4 --tilt-deg 20 --replays --workers 2 --anchor-checks paper dro"
$MG synth --out $R/unseen_real --hands shadowhand allegro barrett robotiq3f \
  --objects ../shared/assets/objects/contactdb --proposals-per-object 12 --max-stable-per-object 8 --objects-per-shard 1 $V2
$MG synth --out $R/unseen_proc --hands shadowhand allegro barrett robotiq3f --objects procedural:36,99 \
  --families capsule tshape bottle box mug torus --proposals-per-object 12 --max-stable-per-object 8 --objects-per-shard 2 $V2
echo done > $R/DONE
