#!/usr/bin/env bash
# The training queue shared by the studies: one line per run of scripts/social_study.sh train,
#   BINARY STUDY SETTING SET SEED
# (BINARY a frozen copy of modescope, so that a rebuild does not change a run midway). A worker takes
# the first line that is neither done (runs/STUDY/SET-SETTING-sSEED/ordered.pt) nor taken by another
# worker, and reads the file again after each run, so lines can be added or moved while workers run.
#   scripts/study_queue.sh worker [QUEUE]   start one per core (two here); QUEUE: scripts/study_queue.txt
#   scripts/study_queue.sh reset            forget the claims of killed workers (a killed run resumes)
#   scripts/study_queue.sh status [QUEUE]   each line: done, taken or waiting
#   scripts/study_queue.sh park             copy each unfinished run's resume state (last.pt, its optimizer,
#                                           train.log) to assets/models/study/parked/, to commit at a stop
#   scripts/study_queue.sh unpark           put parked runs back under runs/ (a fresh machine); git rm the
#                                           parked copies once those runs have moved on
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
  park)
    # A machine may not keep runs/ between sessions: the state a killed run resumes from goes into git.
    for dir in runs/*/*/; do
      dir=${dir%/}
      [ -f "$dir/last.pt" ] && [ ! -f "$dir/ordered.pt" ] || continue
      to=assets/models/study/parked/${dir#runs/}
      rm -rf "$to" && mkdir -p "$to"
      last=$(ls -v "$dir"/optimizer-*.pt 2> /dev/null | tail -1)  # -v: optimizer-12 after optimizer-3
      cp "$dir/last.pt" "$dir/best.pt" "$dir/train.log" ${last:+"$last"} "$to"/
      echo "parked $dir -> $to"
    done
    exit 0 ;;
  unpark)
    for to in assets/models/study/parked/*/*/; do
      [ -d "$to" ] || continue
      to=${to%/}
      dir=runs/${to#assets/models/study/parked/}
      if [ -f "$dir/last.pt" ]; then echo "unpark: $dir exists; left as it is" >&2; continue; fi
      mkdir -p "$dir" && cp "$to"/* "$dir"/ && echo "unparked $to -> $dir"
    done
    exit 0 ;;
  worker) ;;
  *) echo "usage: study_queue.sh worker [QUEUE] | reset | status [QUEUE] | park | unpark" >&2; exit 2 ;;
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
