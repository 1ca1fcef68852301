#!/usr/bin/env bash
# Regenerates the numbers and figures of docs/RESULTS.md from the shipped
# models (and, where present, the ablation runs in runs/abl/): every number in
# that file comes from one of the modescope commands below.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
ms=build/viewer/modescope
out="${1:-docs/results}"
mkdir -p "$out" docs/figures

# calibrate prints its JSON; written to a temporary name first like every other output.
calibrate_json() {  # calibrate_json JSON_FILE ARGS...
  local f=$1; shift
  $ms calibrate "$@" --json > "$f.tmp" && mv "$f.tmp" "$f"
}

echo "results: Table 1, shipped v1 models (their calibrated spread, and sigma as learned) and baselines"
$ms eval --model 'assets/models/{set}-v1.pt' --all --k 20 --out "$out/v1.json"
$ms eval --model 'assets/models/{set}-v1.pt' --all --k 20 --sample-sigma-scale 1 --out "$out/v1-sigma1.json"
$ms eval --model 'assets/models/{set}-v1.pt' --all --k 20 --seed 2 --out "$out/v1-seed2.json"
for set in eth hotel univ zara1 zara2; do
  calibrate_json "$out/calibrate-$set.json" --model "assets/models/$set-v1.pt" --set "$set"
done
$ms eval --baseline cv --all --out "$out/cv.json"
$ms eval --baseline kalman --all --out "$out/kalman.json"

echo "results: modes per scenario for each shipped model (paper Fig. 5 and 7)"
for set in eth hotel univ zara1 zara2; do
  $ms stats --data "assets/data/eth_ucy/$set/test" --model "assets/models/$set-v1.pt" --out "docs/figures/$set-stats"
done

echo "results: neighbourhood rules on zara1 (edges, modes, ADE/FDE under each rule)"
$ms neighborhoods --data assets/data/eth_ucy/zara1/test --model assets/models/zara1-v1.pt \
  --rules radius:4,voronoi,voronoi+radius:4,all --out docs/figures/zara1-neighborhoods.md

echo "results: Table 2, ablation runs present under runs/abl/"
for ckpt in runs/abl/*/best.pt; do
  [ -e "$ckpt" ] || continue
  run=$(basename "$(dirname "$ckpt")")   # SET-VARIANT
  $ms eval --model "$ckpt" --set "${run%%-*}" --k 20 --out "$out/abl-$run.json"
  [ "${run#*-}" = v5 ] && continue  # v5 predicts one mean offset per step: no spread to calibrate
  calibrate_json "$out/abl-$run.calibrate.json" --model "$ckpt" --set "${run%%-*}" --out "runs/abl/$run/calibrated.pt"
  $ms eval --model "runs/abl/$run/calibrated.pt" --set "${run%%-*}" --k 20 --out "$out/abl-$run-cal.json"
done

echo "results: -> $out/ and docs/figures/"
