#!/usr/bin/env bash
# The main job: builds modescope and runs it on the shipped data (and model,
# once shipped), writing everything into out/ (or the folder given as $1).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
./scripts/build.sh
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
mkdir -p "$out"
ms=build/viewer/modescope
$ms audit assets/data/eth_ucy --out "$out/audit.md"
$ms audit assets/data/eth_ucy --format json --out "$out/audit.json"
echo "main: outputs are in $out/"
ls -1 "$out"
