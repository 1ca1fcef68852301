#!/usr/bin/env bash
# One numerical path whatever the CPU, shown on one machine (docs/RELIABILITY.md, "One numerical
# path"): one epoch of hotel seed 3 (`train --set hotel --epochs 1 --seed 3 --rotate`) under every
# kernel choice the environment can make this machine take (OpenBLAS core Haswell, SkylakeX,
# Cooperlake, Zen; ATen capability avx2, default; modescope's AVX-512 kernels allowed or not), on
# the portable path (the default), and for contrast on the fastest path with each OpenBLAS core
# (ATen's own choice, AVX-512 kernels allowed). Prints one row per run: the epoch's losses, val
# ADE and the weights' SHA-256; the portable rows must be one and the same.
#   scripts/numerics_emulation.sh [OUT.md]     (about 40 s a run, JOBS=2 at a time; 20 runs)
# Choices this CPU cannot run (AVX-512 kernels on a CPU without AVX-512) are left out.
set -euo pipefail
cd "$(dirname "$0")/.."
ms=${MODESCOPE:-build/viewer/modescope}
out=${1:-docs/results/numerics/emulation.md}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cores="Haswell Zen"
grep -q avx512f /proc/cpuinfo && cores="Haswell SkylakeX Cooperlake Zen"
run() {  # run PATH CORE CAPABILITY AVX512
  local dir=$work/$1-$2-$3-$4
  env -u MODESCOPE_NUMERICS OPENBLAS_CORETYPE="$2" ATEN_CPU_CAPABILITY="$3" MODESCOPE_AVX512="$4" \
    OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1 \
    "$ms" train --numerics "$1" --set hotel --epochs 1 --seed 3 --rotate --out "$dir" > /dev/null 2>&1
  local row digest
  row=$(/usr/bin/python3 scripts/train_log.py "$dir/train.log" mdn social val_ade val_fde | sed -n 1p)
  digest=$("$ms" info "$dir/last.pt" --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["weights_sha256"][:16])')
  echo "| $1 | $2 | $3 | $4 | ${row//,/ | } | $digest |" > "$dir.row"
}
jobs_running() { jobs -rp | wc -l; }
launch() {
  while [ "$(jobs_running)" -ge "${JOBS:-2}" ]; do sleep 1; done
  run "$@" &
}
for core in $cores; do
  for cap in avx2 default; do
    for avx in 1 0; do launch portable "$core" "$cap" "$avx"; done
  done
done
for core in $cores; do launch fastest "$core" default 1; done
wait
mkdir -p "$(dirname "$out")"
{
  echo "# One epoch of hotel seed 3 under every kernel choice ($(date -u +%F), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //'))"
  echo
  echo "Written by \`scripts/numerics_emulation.sh\` with \`$("$ms" --version | head -1)\`."
  echo "Environment set for each run: OPENBLAS_CORETYPE, ATEN_CPU_CAPABILITY, MODESCOPE_AVX512 (1: allowed)."
  echo
  echo "| --numerics | OPENBLAS_CORETYPE | ATEN_CPU_CAPABILITY | AVX-512 kernels | mdn | social | val ADE | val FDE | weights SHA-256 (first 16) |"
  echo "|---|---|---|---|---|---|---|---|---|"
  cat "$work"/portable-*.row "$work"/fastest-*.row
  echo
  portable=$(cat "$work"/portable-*.row | awk -F'|' '{print $6 $7 $8 $9 $10}' | sort -u | wc -l)
  fastest=$(cat "$work"/fastest-*.row | awk -F'|' '{print $6 $7 $8 $9 $10}' | sort -u | wc -l)
  echo "Distinct results: portable $portable, fastest $fastest."
} > "$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
