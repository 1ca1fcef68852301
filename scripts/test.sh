#!/usr/bin/env bash
# Builds everything and runs the whole test suite; fails when a test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
# The portable path's OpenBLAS kernels from the start, so that the suite's many `modescope` calls need
# not restart themselves to pin them (docs/RELIABILITY.md, "One numerical path").
export OPENBLAS_CORETYPE=Haswell
ctest --test-dir build --output-on-failure -j"$(nproc)"
