#!/usr/bin/env bash
# docs/DISTRIBUTED.md's measurement of a study on one machine: four short trainings (hotel, 3 epochs on
# 400 windows, seeds 1-4) through scripts/study.sh with -j 1 and with -j 2, REPS times each, alternating;
# prints each wall time and the medians and their ratio.
#   scripts/study_bench.sh [REPS]   (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
ms=$(realpath "${MODESCOPE:-build/viewer/modescope}")
reps=${1:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A times
for rep in $(seq "$reps"); do
  for j in 1 2; do
    dir=$tmp/r$rep-j$j
    mkdir -p "$dir"
    for seed in 1 2 3 4; do
      echo "OPENBLAS_NUM_THREADS=1 $ms train --set hotel --epochs 3 --max-windows 400 --val-k 2 --seed $seed --out $dir/s$seed 2> /dev/null"
    done > "$dir/study.txt"
    start=$(date +%s.%N)
    scripts/study.sh run "$dir/study.txt" -j "$j" > /dev/null
    end=$(date +%s.%N)
    t=$(echo "$end - $start" | bc)
    times[$j]="${times[$j]:-} $t"
    printf 'rep %d, -j %d: %.1f s\n' "$rep" "$j" "$t"
  done
done
median() { printf '%s\n' $1 | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
m1=$(median "${times[1]}") m2=$(median "${times[2]}")
printf 'median: -j 1 %.1f s, -j 2 %.1f s, speed-up %.2fx\n' "$m1" "$m2" "$(echo "$m1 / $m2" | bc -l)"
