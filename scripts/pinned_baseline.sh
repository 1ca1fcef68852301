#!/usr/bin/env bash
# Issue 33's baseline: the default recipe (40 epochs, --rotate, calibrated, modes ordered) with seeds
# 1-3 on all five sets, retrained on the portable numerical path by one frozen binary, into
# runs/study33/ (scripts/social_study.sh train). The shipped models' seeds go first (eth 1, hotel 3,
# univ 2, zara1 1, zara2 1), then the other seeds of hotel and zara1 (issue 35 screens on them). A run is done when its ordered.pt exists; a killed one resumes.
#   MODESCOPE=runs/bin/modescope-COMMIT scripts/pinned_baseline.sh worker   start one per core (two here)
#   scripts/pinned_baseline.sh reset                                        forget the claims of killed workers
#   STUDY=study33 SETTINGS=default scripts/social_study.sh measure SET      then measure, per set
set -euo pipefail
cd "$(dirname "$0")/.."
export STUDY=study33
runs=runs/$STUDY
queue="hotel:3 univ:2 eth:1 zara1:1 zara2:1 hotel:1 hotel:2 zara1:2 zara1:3 zara2:2 zara2:3 univ:1 univ:3 eth:2 eth:3"
mkdir -p "$runs"
case "${1:-}" in
  reset) rm -rf "$runs"/*.claim; exit 0 ;;
  worker) ;;
  *) echo "usage: pinned_baseline.sh worker | reset" >&2; exit 2 ;;
esac
[ -n "${MODESCOPE:-}" ] || { echo "pinned_baseline.sh: set MODESCOPE to a frozen copy of the binary" >&2; exit 2; }
for item in $queue; do
  set=${item%:*} seed=${item#*:} name=${item%:*}-default-s${item#*:}
  [ -f "$runs/$name/ordered.pt" ] && continue
  mkdir "$runs/$name.claim" 2> /dev/null || continue  # another worker has it
  scripts/social_study.sh train default "$seed" "$set"
done
