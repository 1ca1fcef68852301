#!/usr/bin/env bash
# The AVX-512 product (model/internal/fast_linalg_avx512.cpp) must share no
# linkable symbol with the rest of the program: the linker keeps one copy of an
# inline function or template emitted by several files, and the AVX-512 copy
# would then also run on CPUs without AVX-512. Usage: check_avx512_symbols.sh BUILD_DIR
set -euo pipefail
build="$1"
avx=$(find "$build" -name 'fast_linalg_avx512.cpp.o' | head -1)
[ -n "$avx" ] || { echo "check_avx512_symbols: no fast_linalg_avx512.cpp.o under $build" >&2; exit 1; }
# Externally visible definitions: global (upper case) and unique (u) symbols.
visible() { nm --defined-only "$@" 2>/dev/null | awk 'NF == 3 && ($2 ~ /^[A-Z]$/ || $2 == "u") { print $3 }' | sort -u; }
mine=$(visible "$avx")
others=$(find "$build" -name '*.o' ! -name 'fast_linalg_avx512.cpp.o' -print0 | xargs -0 -r nm --defined-only 2>/dev/null |
  awk 'NF == 3 && ($2 ~ /^[A-Z]$/ || $2 == "u") { print $3 }' | sort -u)
shared=$(comm -12 <(echo "$mine") <(echo "$others") | grep -v '^DW\.ref\.' || true)
if [ -n "$shared" ]; then
  echo "check_avx512_symbols: symbols defined both in the AVX-512 file and elsewhere:" >&2
  echo "$shared" | c++filt >&2
  exit 1
fi
echo "check_avx512_symbols: $(echo "$mine" | wc -l) symbols, none shared"
