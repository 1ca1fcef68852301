#!/usr/bin/env bash
# The TrajNet model of docs/RESULTS.md: trained on runs/trajnet/split/train (scripts/trajnet_split.sh)
# with the shipped recipe (rotation, 40 epochs, calibrated on val) by two local ranks, and for the
# comparison the same seed by one process; both evaluated on the held-out test folder.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh > /dev/null
./scripts/trajnet_split.sh
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
ms=build/viewer/modescope
split=runs/trajnet/split
out=docs/results/trajnet
mkdir -p "$out"
for n in 2 1; do
  run=runs/trajnet/v1-${n}p
  start=$(date +%s.%N)
  $ms train --train $split/train --val $split/val --epochs 40 --seed 1 --rotate --nproc $n --out $run
  end=$(date +%s.%N)
  echo "{\"nproc\": $n, \"train_seconds\": $(echo "$end - $start" | bc)}" > "$out/v1-${n}p.time.json"
  $ms calibrate --model $run/best.pt --val $split/val --out $run/calibrated.pt --json > "$out/v1-${n}p.calibrate.json"
  $ms eval --model $run/calibrated.pt --test $split/test --k 20 --out "$out/v1-${n}p.test.json" > /dev/null
  $ms eval --model $run/calibrated.pt --test $split/val --k 20 --out "$out/v1-${n}p.val.json" > /dev/null
  cp $run/train.log "$out/v1-${n}p.train.log"
done
echo "trajnet model: -> $out/"
