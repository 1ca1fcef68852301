#!/usr/bin/env bash
# How much the neighbours matter and how often forecasts collide (docs/RESULTS.md, "The social
# share" and "Collisions"): eval --alone of the five shipped models and of the three seeds of the
# shipped recipe, the CV baselines' collision rates, and `effects` of every seed (its own-effect
# shares: all edges, per scenario, per TrajNet++ type). Writes docs/results/social/; a file
# already there is kept (delete it to remeasure), so a stopped run picks up where it was.
# MODESCOPE=BINARY (a frozen one) instead of build/viewer/modescope.
set -euo pipefail
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1 OPENBLAS_CORETYPE=Haswell
ms=${MODESCOPE:-build/viewer/modescope}
out=docs/results/social
mkdir -p "$out"
sets="eth hotel univ zara1 zara2"

once() {  # once FILE COMMAND...: runs COMMAND (which writes FILE) unless FILE exists
  local f=$1; shift
  if [ -e "$f" ]; then echo "social: $f is there, kept"; return; fi
  echo "social: -> $f"
  "$@"
}
json_to() {  # json_to FILE COMMAND...: COMMAND prints JSON, written to FILE atomically
  local f=$1; shift
  "$@" > "$f.tmp" && mv "$f.tmp" "$f"
}

once "$out/shipped.json" $ms eval --model 'assets/models/{set}-v1.pt' --all --alone --out "$out/shipped.json"
for s in 1 2 3; do
  once "$out/seed$s.json" $ms eval --model "assets/models/study/{set}-cv-rollout-single-s$s.pt" --all --alone \
    --out "$out/seed$s.json"
done
once "$out/cv.json" $ms eval --baseline cv --all --out "$out/cv.json"
once "$out/cv-sampled.json" $ms eval --baseline cv-sampled --all --out "$out/cv-sampled.json"
for s in 1 2 3; do
  for set in $sets; do
    f="$out/effects-$set-s$s.json"
    once "$f" json_to "$f" $ms effects --data "assets/data/eth_ucy/$set/test" \
      --model "assets/models/study/$set-cv-rollout-single-s$s.pt" --json
  done
done
echo "social: -> $out/"
