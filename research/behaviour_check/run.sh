#!/usr/bin/env bash
# Snapshot a checkout's behaviour into OUT: the public-API snapshot (snapshot.py), a small sample of every
# shipped report re-evaluated with the report's own options, and shards of every shipped data set
# regenerated from their manifests' settings.
#
#   research/behaviour_check/run.sh CHECKOUT OUT      # e.g. a `git worktree` of the commit to compare with
#   python research/behaviour_check/compare.py OUT_A OUT_B
#
# PARTS="snapshot eval synth" (the default) picks the parts to run.
set -euo pipefail
CHECKOUT=$(cd "$1" && pwd); OUT=$(mkdir -p "$2" && cd "$2" && pwd)
HERE=$(cd "$(dirname "$0")" && pwd)
PY=${PY:-$HERE/../../.venv/bin/python}
export PYTHONPATH=$CHECKOUT
export MACHAGRASP_CACHE=${MACHAGRASP_CACHE:-$HERE/../../.pytest_cache/machagrasp}
cd "$CHECKOUT"
MG="$PY -m machagrasp.cli"
C=static_assets/checkpoints; D=static_assets/data

PARTS=${PARTS:-snapshot eval synth}
has() { [[ " $PARTS " == *" $1 "* ]]; }

has snapshot && $PY "$HERE/snapshot.py" "$OUT/snapshot.json"

ev() { has eval || return 0; local name=$1; shift; $MG evaluate "$@" --workers 2 --no-progress --out "$OUT/eval_$name.json" > "$OUT/eval_$name.md"; echo "evaluate: $name"; }
ev reproduction --checkpoint $C/kal.safetensors --compare $C/mse.safetensors --hands shadowhand allegro barrett \
  --data $D/unseen_real $D/unseen_proc --train-data $D/train --proposals-per-object 0 --max-grasps-per-hand 20 \
  --margin-sweep 0 --protocol all
ev proposals --checkpoint $C/kal.safetensors --compare $C/mse.safetensors --hands shadowhand allegro barrett \
  --data $D/unseen_real $D/unseen_proc --train-data $D/train --proposals-per-object 4 --max-objects 3 \
  --max-grasps-per-hand 0 --protocol all
ev fewshot --checkpoint $C/robotiq3f_kal.safetensors --compare $C/robotiq3f_mse.safetensors $C/kal.safetensors \
  --hands robotiq3f --data $D/unseen_real $D/unseen_proc --train-data $D/fewshot_robotiq3f --train-split all \
  --proposals-per-object 0 --max-grasps-per-hand 20 --margin-sweep 0 --protocol all
ev seeds --checkpoint $C/kal.safetensors --compare $C/mse.safetensors --hands shadowhand allegro barrett \
  --data $D/unseen_real $D/unseen_proc --train-data $D/train --max-grasps-per-hand 10 --proposals-per-object 3 \
  --max-objects 3 --baselines oracle mid open pca_mean nn stored
ev zeroshot --checkpoint $C/multihand_kal.safetensors --compare $C/kal.safetensors --hands shared \
  --data $D/unseen_real --train-data $D/train --proposals-per-object 4 --max-objects 2 --max-grasps-per-hand 0 \
  --baselines oracle mid

# One or two shards of every data set, regenerated with the settings its manifest records (two workers, as
# `make data` runs them: the workers' one torch thread each).
has synth || exit 0
for spec in unseen_real:0,11 unseen_proc:0 fewshot_robotiq3f:0 train:0; do
  name=${spec%%:*}; shards=${spec##*:}
  args=$($PY - "$D/$name/manifest.json" <<'EOF'
import json, shlex, sys
m = json.load(open(sys.argv[1])); c = m["config"]
a = ["--hands", *c["hands"], "--objects", c["objects"], "--proposals-per-object", c["proposals_per_object"],
     "--objects-per-shard", c["objects_per_shard"], "--points", c["n_points"], "--seed", c["seed"],
     "--scale", c["scale"], "--preshapes", c["preshapes"], "--spread-share", c["spread_share"],
     "--flex-open", c["flex_open"], "--tilt-deg", c["tilt_deg"]]
if c.get("families"): a += ["--families", *c["families"]]
if c.get("max_stable_per_object") is not None: a += ["--max-stable-per-object", c["max_stable_per_object"]]
if c.get("replays"): a.append("--replays")
if c.get("robust"): a.append("--robust")
if c.get("anchor_checks"): a += ["--anchor-checks", *c["anchor_checks"], "--anchor-extra", c.get("anchor_extra", 16)]
print(shlex.join(str(x) for x in a), m["n_shards"])
EOF
)
  n=${args##* }; args=${args% *}
  rm -rf "$OUT/synth_$name"
  for shard in ${shards//,/ }; do
    eval "$MG synth --out \"$OUT/synth_$name\" $args --shard $shard/$n --workers 2" > /dev/null 2>&1
    echo "synth: $name shard $shard"
  done
done
