#!/usr/bin/env bash
# Re-blesses tests/golden/golden.json: the golden test (CTest `golden`) writes the numbers it computes
# instead of comparing them. Only for a change meant to move the numbers; commit the file with the
# change and say why in the commit message.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j"$(nproc)" --target test_golden
# The test puts itself on the portable path (tests/golden/golden_main.cpp).
MODESCOPE_BLESS_GOLDEN=1 build/tests/test_golden "[golden]"
git diff --stat tests/golden/golden.json || true
