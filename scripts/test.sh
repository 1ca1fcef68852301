#!/usr/bin/env bash
# Builds everything and runs the whole test suite; fails when a test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
ctest --test-dir build --output-on-failure -j"$(nproc)"
