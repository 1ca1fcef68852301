#!/usr/bin/env bash
# Issue 45's screen, measured (docs/MODES.md, "Modes that do something"): each run of a setting, and the
# shipped recipe's committed seeds (cv-rollout-single), on SET's val split (test beside, never chosen on):
#   eval (best-of-20 and the single forecast, Col-II), stats (the labels by effect, the share of
#   scenario-A edges that matter), and agree over the three seeds (ARI on all edges, on the edges that
#   matter in both runs). scripts/modes_screen_table.py reads the files against the four bars.
#   scripts/modes_screen.sh SET [SETTING...]   (default settings: null null-nce)
# A finished run (runs/study45/SET-SETTING-sSEED/ordered.pt) is copied to assets/models/study/ first.
set -euo pipefail
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
ms=${MODESCOPE:-build/viewer/modescope}
data=assets/data/eth_ucy
set=${1:?usage: modes_screen.sh SET [SETTING...]}
shift
settings=${*:-null null-nce}
out=docs/results/study45
mkdir -p "$out" runs/study45
measure() {  # measure NAME CHECKPOINT: once per checkpoint
  local name=$1 ckpt=$2
  [ "$out/$name.test.json" -nt "$ckpt" ] && return 0
  for split in val test; do
    $ms eval --model "$ckpt" --set "$set" --split "$split" --k 20 --out "$out/$name.$split.json" > /dev/null
    $ms stats --data "$data/$set/$split" --model "$ckpt" --out "runs/study45/stats-$name-$split" 2> /dev/null
    cp "runs/study45/stats-$name-$split/effects.json" "$out/$name.$split-effects.json"
    cp "runs/study45/stats-$name-$split/scenario_modes.csv" "$out/$name.$split-scenario_modes.csv"
  done
}
for setting in cv-rollout-single $settings; do
  models=() ckpts=()
  for seed in 1 2 3; do
    name=$set-$setting-s$seed ckpt=assets/models/study/$name.pt
    if [ "$setting" != cv-rollout-single ] && [ -f "runs/study45/$name/ordered.pt" ]; then
      cp -p "runs/study45/$name/ordered.pt" "$ckpt"
      cp -p "runs/study45/$name/train.log" "assets/models/study/$name.train.log"
    fi
    [ -f "$ckpt" ] || continue
    measure "$name" "$ckpt"
    models+=(--model "$ckpt")
    ckpts+=("$ckpt")
  done
  [ ${#models[@]} -ge 4 ] || continue  # two runs at least
  for split in val test; do
    f=$out/agree-$set-$setting-$split.json
    [ "$(ls -t "$f" "${ckpts[@]}" 2> /dev/null | head -1)" = "$f" ] && continue  # newer than every run
    $ms agree "${models[@]}" --data "$data/$set/$split" --json --out "$f" > /dev/null 2>&1
  done
done
echo "modes screen: $set -> $out/"
