#!/usr/bin/env bash
# Installs what is missing (scripts/setup.sh), configures and builds into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh "$@"  # --no-browser: without the browser test's packages
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
