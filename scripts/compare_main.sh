#!/usr/bin/env bash
# The main job (scripts/main.sh) with two binaries, every output compared byte for byte: a
# redesign must not change what the tool writes (issue 47). The only bytes allowed to differ are
# the creation dates Cairo writes into a PDF, and the report's line naming the binary that made it
# (its commit) and the folder its assets are in; they are blanked in both before comparing.
#   scripts/compare_main.sh OLD_BINARY NEW_BINARY [WORK_DIR]
#   COMPARE_ONLY=1 scripts/compare_main.sh ...   compare the outputs already in WORK_DIR
# Prints one line per output file, "same" or "DIFFERS"; exits 1 if any differs or is missing.
set -uo pipefail
cd "$(dirname "$0")/.."
old=$(realpath "$1") new=$(realpath "$2") work=${3:-/tmp/modescope-compare-main}
[ -n "${COMPARE_ONLY:-}" ] || { rm -rf "$work" && mkdir -p "$work"; }
for side in old new; do
  [ -n "${COMPARE_ONLY:-}" ] && break
  bin=$old; [ $side = new ] && bin=$new
  echo "compare_main: the main job with $bin" >&2
  MODESCOPE=$bin scripts/main.sh "$work/$side" > "$work/$side.log" 2>&1 || { echo "compare_main: the $side run failed (see $work/$side.log)" >&2; exit 1; }
done
# Cairo's PDFs carry the time they were made (/CreationDate, and /ModDate where written).
strip_dates() { sed -E 's#/(CreationDate|ModDate) \(D:[^)]*\)#/\1 ()#g' "$1"; }
# The report names its binary's commit and where that binary found the shipped assets.
strip_build() { sed -E 's#\(git [0-9a-f]+, [^)]*\)#(git)#; s#[^ <>"]*/assets/#ASSETS/#g' "$1"; }
status=0
for f in $(cd "$work/old" && find . -type f | sort); do
  if [[ "$f" == *.pdf ]]; then
    cmp -s <(strip_dates "$work/old/$f") <(strip_dates "$work/new/$f") && r=same || r=DIFFERS
  elif [[ "$f" == ./report/index.html ]]; then
    cmp -s <(strip_build "$work/old/$f") <(strip_build "$work/new/$f") && r=same || r=DIFFERS
  else
    cmp -s "$work/old/$f" "$work/new/$f" && r=same || r=DIFFERS
  fi
  [ -e "$work/new/$f" ] || r=MISSING
  printf '%-8s %s\n' "$r" "$f"
  [ "$r" = same ] || status=1
done
for f in $(cd "$work/new" && find . -type f | sort); do
  [ -e "$work/old/$f" ] || { echo "NEW ONLY $f"; status=1; }
done
exit $status
