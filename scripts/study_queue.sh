#!/usr/bin/env bash
# The training queue shared by the studies: one line per run of scripts/social_study.sh train,
#   BINARY STUDY SETTING SET SEED
# (BINARY a frozen copy of modescope, so that a rebuild does not change a run midway). A worker takes
# the first line that is neither done (runs/STUDY/SET-SETTING-sSEED/ordered.pt) nor taken by another
# worker, and reads the file again after each run, so lines can be added or moved while workers run.
#   scripts/study_queue.sh worker [QUEUE]   start one per core (two here); QUEUE: scripts/study_queue.txt
#   scripts/study_queue.sh reset            forget the claims of killed workers (a killed run resumes)
#   scripts/study_queue.sh status [QUEUE]   each line: done, taken or waiting
set -euo pipefail
cd "$(dirname "$0")/.."
queue=${2:-scripts/study_queue.txt}
state() {  # state STUDY SETTING SET SEED
  local name=$3-$2-s$4
  if [ -f "runs/$1/$name/ordered.pt" ]; then echo done
  elif [ -d "runs/$1/$name.claim" ]; then echo taken
  else echo waiting; fi
}
case "${1:-}" in
  reset) rm -rf runs/*/*.claim; exit 0 ;;
  status)
    grep -v '^#' "$queue" | while read -r bin study setting set seed; do
      [ -n "$bin" ] && echo "$(state "$study" "$setting" "$set" "$seed") $study $set-$setting-s$seed"
    done
    exit 0 ;;
  worker) ;;
  *) echo "usage: study_queue.sh worker [QUEUE] | reset | status [QUEUE]" >&2; exit 2 ;;
esac
while true; do
  took=""
  while read -r bin study setting set seed; do
    [ -n "$bin" ] && [ "${bin:0:1}" != "#" ] || continue
    [ "$(state "$study" "$setting" "$set" "$seed")" = waiting ] || continue
    mkdir -p "runs/$study"
    mkdir "runs/$study/$set-$setting-s$seed.claim" 2> /dev/null || continue  # another worker took it
    took="$bin $study $setting $set $seed"
    break
  done < "$queue"
  [ -n "$took" ] || exit 0
  read -r bin study setting set seed <<< "$took"
  [ -x "$bin" ] || { echo "study_queue.sh: $bin: no such binary" >&2; exit 2; }
  MODESCOPE=$bin STUDY=$study scripts/social_study.sh train "$setting" "$seed" "$set"
done
