#!/usr/bin/env bash
# The modes study of docs/MODES.md: seed stability, the social term's weight,
# and their accuracy. Trains what is missing under runs/study/ (long: about
# 17 minutes a run on one core of the CI machine; run two at a time, and rerun
# this script after an interruption, training resumes), then measures every
# finished run. Every number of docs/MODES.md comes from the files this writes
# into docs/results/study/.
#   scripts/modes_study.sh            measure the finished runs
#   scripts/modes_study.sh --train    also train the missing ones (one after another)
#   scripts/modes_study.sh --train NAME    train that run only, and measure nothing
#   scripts/modes_study.sh --train-ablations    train the missing Table 2 runs (v3, v4) first
#   scripts/modes_study.sh --train-ablations NAME    train that ablation only, and measure nothing
# A named run trains only, so that two can train side by side without measuring the same files.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
ms=build/viewer/modescope
data=assets/data/eth_ucy
out=docs/results/study
mkdir -p "$out" runs/study

# The study's "shipped" model of a set is its seed 1 (binary fb2c114). hotel's shipped
# file is seed 3 and univ's seed 2 since 2026-12-15 (chosen on val, docs/RESULTS.md), so
# their seed 1 comes from the commit before the swap (b108cd5).
shipped() {
  if [ "$1" = hotel ] || [ "$1" = univ ]; then
    local f=runs/study/$1-shipped-seed1.pt
    [ -f "$f" ] || git show "b108cd5:assets/models/$1-v1.pt" > "$f"
    echo "$f"
  else
    echo "assets/models/$1-v1.pt"
  fi
}

# NAME SET SEED BETA [FLAGS]: the shipped recipe (rotation, 40 epochs, calibrated on val) with that seed
# and beta, and any further training flags. NAME is SET-SETTING-sSEED; the seeds of one setting are compared.
runs=(
  "zara1-b0.1-s1 zara1 1 0.1" "zara1-b0.1-s2 zara1 2 0.1" "zara1-b0.1-s3 zara1 3 0.1"
  "zara1-b1-s1 zara1 1 1" "zara1-b1-s2 zara1 2 1"
  "zara1-b10-s1 zara1 1 10" "zara1-b10-s2 zara1 2 10"
  "eth-b0.1-s2 eth 2 0.1" "eth-b0.1-s3 eth 3 0.1"
  "univ-b0.1-s2 univ 2 0.1" "univ-b0.1-s3 univ 3 0.1"
  "zara2-b0.1-s2 zara2 2 0.1" "zara2-b0.1-s3 zara2 3 0.1"
  "hotel-b0.1-s2 hotel 2 0.1" "hotel-b0.1-s3 hotel 3 0.1"
  "zara1-tau1-s1 zara1 1 0.1 --tau 1" "zara1-tau1-s2 zara1 2 0.1 --tau 1"
  "zara1-eps0.05-s1 zara1 1 0.1 --eps2 0.05" "zara1-eps0.05-s2 zara1 2 0.1 --eps2 0.05"
  "zara1-late10-s1 zara1 1 0.1 --late-beta 10 --late-beta-from 21"
  "zara1-late10-s2 zara1 2 0.1 --late-beta 10 --late-beta-from 21"
)
# NAME SET VARIANT: Table 2 at full length, the shipped recipe with seed 1 for the
# ablations v3 (no social loss) and v4 (attention instead of modes); v1 is the shipped model.
ablations=(
  "zara1-v4-s1 zara1 v4" "zara1-v3-s1 zara1 v3" "eth-v4-s1 eth v4" "eth-v3-s1 eth v3"
  "hotel-v4-s1 hotel v4" "hotel-v3-s1 hotel v3" "zara2-v4-s1 zara2 v4" "zara2-v3-s1 zara2 v3"
  "univ-v4-s1 univ v4" "univ-v3-s1 univ v3"
)

if [ "${1:-}" = --train-ablations ]; then
  for r in "${ablations[@]}"; do
    read -r name set variant <<< "$r"
    dir=runs/study/$name
    [ -f "$dir/calibrated.pt" ] && continue
    [ -n "${2:-}" ] && [ "$name" != "$2" ] && continue  # --train-ablations NAME: that run only
    resume=""; [ -f "$dir/last.pt" ] && resume=--resume
    $ms train --set "$set" --epochs 40 --seed 1 --variant "$variant" --rotate --out "$dir" $resume
    $ms calibrate --model "$dir/best.pt" --set "$set" --out "$dir/calibrated.pt" --json > "$dir/calibrate.json"
  done
fi

if [ "${1:-}" = --train ]; then
  for r in "${runs[@]}"; do
    read -r name set seed beta flags <<< "$r"
    dir=runs/study/$name
    [ -f "$dir/calibrated.pt" ] && continue
    [ -n "${2:-}" ] && [ "$name" != "$2" ] && continue  # --train NAME: that run only
    resume=""; [ -f "$dir/last.pt" ] && resume=--resume
    # shellcheck disable=SC2086  # flags are words
    $ms train --set "$set" --epochs 40 --seed "$seed" --beta "$beta" $flags --rotate --out "$dir" $resume
    $ms calibrate --model "$dir/best.pt" --set "$set" --out "$dir/calibrated.pt" --json > "$dir/calibrate.json"
  done
fi
if [ -n "${2:-}" ]; then exit 0; fi  # a named run: trained, nothing measured

# Every finished run, numbered by the stated mode order, measured on val (where settings are chosen) and test.
measure() {  # measure NAME SET CHECKPOINT
  local name=$1 set=$2 ckpt=$3
  [ "$out/$name.test-scenario_modes.csv" -nt "$ckpt" ] && return 0  # measured since the checkpoint was written
  $ms eval --model "$ckpt" --set "$set" --k 20 --out "$out/$name.test.json" > /dev/null
  $ms eval --model "$ckpt" --set "$set" --split val --k 20 --out "$out/$name.val.json" > /dev/null
  for split in val test; do
    $ms stats --data "$data/$set/$split" --model "$ckpt" --out "runs/study/stats-$name-$split" 2> /dev/null
    cp "runs/study/stats-$name-$split/association.json" "$out/$name.$split-association.json"
    cp "runs/study/stats-$name-$split/scenario_modes.csv" "$out/$name.$split-scenario_modes.csv"
  done
}
order_and_measure() {  # order_and_measure NAME SET CALIBRATED ORDERED: number the modes, then measure
  local name=$1 set=$2 calibrated=$3 ordered=$4
  [ "$ordered" -nt "$calibrated" ] ||
    $ms order-modes --model "$calibrated" --json --out "$ordered" 2> /dev/null > "$out/$name.order.json"
  measure "$name" "$set" "$ordered"
}
for set in eth hotel univ zara1 zara2; do
  measure "$set-shipped" "$set" "$(shipped "$set")"
done
for r in "${runs[@]}"; do
  read -r name set seed beta flags <<< "$r"
  dir=runs/study/$name
  [ -f "$dir/calibrated.pt" ] || continue
  cp "$dir/train.log" "$out/$name.train.log"
  order_and_measure "$name" "$set" "$dir/calibrated.pt" "$dir/ordered.pt"
  # A late social weight acts only from its epoch on, and val may choose an earlier best
  # epoch: its last epoch is measured too, calibrated and ordered the same way (NAME-last).
  if [[ "$flags" == *--late-beta* ]]; then
    [ -f "$dir/last-calibrated.pt" ] ||
      $ms calibrate --model "$dir/last.pt" --set "$set" --out "$dir/last-calibrated.pt" --json > "$dir/last-calibrate.json"
    order_and_measure "$name-last" "$set" "$dir/last-calibrated.pt" "$dir/last-ordered.pt"
  fi
done

# Seed agreement of each setting: the seeds of one (set, setting), the shipped model counting as seed 1 of b0.1;
# at the best epoch (ordered.pt) and, where measured, at the last (last-ordered.pt, files agree-...-last-SPLIT).
for set in eth hotel univ zara1 zara2; do
  for setting in b0.1 b1 b10 tau1 eps0.05 late10; do
    for epoch in "" last-; do
      models=()
      # The shipped model counts as seed 1 of beta 0.1 unless seed 1 was retrained by the current binary.
      [ -z "$epoch" ] && [ "$setting" = b0.1 ] && [ ! -f "runs/study/$set-b0.1-s1/ordered.pt" ] &&
        models+=(--model "$(shipped "$set")")
      for seed in 1 2 3; do
        f=runs/study/$set-$setting-s$seed/${epoch}ordered.pt
        [ -f "$f" ] && models+=(--model "$f")
      done
      [ ${#models[@]} -ge 4 ] || continue  # two or more models
      for split in val test; do
        $ms agree "${models[@]}" --data "$data/$set/$split" --json \
          --out "$out/agree-$set-$setting-${epoch}$split.json" > /dev/null 2>&1
      done
    done
  done
done
# The shipped model against every beta-0.1 seed of its set.
for set in eth hotel univ zara1 zara2; do
  models=(--model "$(shipped "$set")")
  for seed in 1 2 3; do
    f=runs/study/$set-b0.1-s$seed/ordered.pt
    [ -f "$f" ] && models+=(--model "$f")
  done
  [ ${#models[@]} -ge 4 ] || continue
  for split in val test; do
    $ms agree "${models[@]}" --data "$data/$set/$split" --json --out "$out/agree-$set-shipped-$split.json" > /dev/null 2>&1
  done
done
# Table 2: every finished ablation's accuracy on val and test (no modes to order or count for v4).
for r in "${ablations[@]}"; do
  read -r name set variant <<< "$r"
  dir=runs/study/$name
  [ -f "$dir/calibrated.pt" ] || continue
  cp "$dir/train.log" "$out/$name.train.log"
  [ "$out/$name.test.json" -nt "$dir/calibrated.pt" ] && continue
  $ms eval --model "$dir/calibrated.pt" --set "$set" --k 20 --out "$out/$name.test.json" > /dev/null
  $ms eval --model "$dir/calibrated.pt" --set "$set" --split val --k 20 --out "$out/$name.val.json" > /dev/null
done
echo "modes study: -> $out/"
