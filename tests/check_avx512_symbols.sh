#!/usr/bin/env bash
# The AVX-512 files (model/internal/*_avx512.cpp) must share no linkable symbol
# with the rest of the program: the linker keeps one copy of an inline function
# or template emitted by several files, and an AVX-512 copy would then also run
# on CPUs without AVX-512. (They may share with each other.) Usage: check_avx512_symbols.sh BUILD_DIR
set -euo pipefail
build="$1"
mapfile -t avx < <(find "$build" -name '*_avx512.cpp.o' | sort)
[ "${#avx[@]}" -ge 2 ] || { echo "check_avx512_symbols: expected the *_avx512.cpp.o objects under $build" >&2; exit 1; }
# Externally visible definitions: global (upper case) and unique (u) symbols.
visible() { xargs -0 -r nm --defined-only 2>/dev/null | awk 'NF == 3 && ($2 ~ /^[A-Z]$/ || $2 == "u") { print $3 }' | sort -u; }
mine=$(printf '%s\0' "${avx[@]}" | visible)
others=$(find "$build" -name '*.o' ! -name '*_avx512.cpp.o' -print0 | visible)
shared=$(comm -12 <(echo "$mine") <(echo "$others") | grep -v '^DW\.ref\.' || true)
if [ -n "$shared" ]; then
  echo "check_avx512_symbols: symbols defined both in an AVX-512 file and elsewhere:" >&2
  echo "$shared" | c++filt >&2
  exit 1
fi
echo "check_avx512_symbols: ${#avx[@]} AVX-512 objects, $(echo "$mine" | wc -l) symbols, none shared"
