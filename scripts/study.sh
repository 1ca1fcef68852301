#!/usr/bin/env bash
# Studies on GNU parallel (docs/DISTRIBUTED.md, "A study across machines"). A study file holds one
# shell command per line ('#' comments and blank lines skipped): a training that resumes from its own
# checkpoint when run again (modescope train --resume, or scripts/social_study.sh train), so a
# stopped study picks up where it was. scripts/study.slurm runs the same file as a Slurm job array.
#   scripts/study.sh expand STUDY BINARY "SETTINGS" "SETS" "SEEDS"   print the lines of sets x seeds x settings
#                                                                   (scripts/social_study.sh train, in that order)
#   scripts/study.sh run FILE [PARALLEL OPTIONS]   run every line not yet done with GNU parallel (-j N for N
#                                                  at once, default 2; --sshloginfile F for several machines);
#                                                  the joblog is FILE.joblog; run again, it resumes: a line that
#                                                  exited 0 is skipped, a failed or killed one runs again
#   scripts/study.sh status FILE                   each line: done, failed or waiting (from the joblog)
#   scripts/study.sh count FILE                    the number of lines (sbatch --array=1-N)
#   scripts/study.sh park                          copy each unfinished run's resume state (last.pt, its optimizer,
#                                                  train.log) to assets/models/study/parked/, to commit at a stop
#   scripts/study.sh unpark                        put parked runs back under runs/ (a fresh machine)
set -euo pipefail
cd "$(dirname "$0")/.."
lines() { grep -v '^[[:space:]]*#' "$1" | grep -v '^[[:space:]]*$' || true; }
need_file() { [ -f "${1:-}" ] || { echo "study.sh: ${1:-(none)}: no such study file" >&2; exit 2; }; }
case "${1:-}" in
  expand)
    [ $# -eq 6 ] || { echo "usage: study.sh expand STUDY BINARY \"SETTINGS\" \"SETS\" \"SEEDS\"" >&2; exit 2; }
    study=$2 bin=$3
    for seed in $6; do for set in $5; do for setting in $4; do
      echo "MODESCOPE=$bin STUDY=$study scripts/social_study.sh train $setting $seed $set"
    done; done; done ;;
  run)
    need_file "${2:-}"
    file=$2; shift 2
    command -v parallel > /dev/null || { echo "study.sh: GNU parallel is not installed (apt install parallel)" >&2; exit 2; }
    jobs=(-j 2)
    for arg in "$@"; do case "$arg" in -j*|--jobs*) jobs=() ;; esac; done
    mkdir -p runs
    # --resume-failed: lines in the joblog with exit 0 are skipped, the others (failed, killed) run again; lines
    # a stopped parallel never logged run too. Sequence numbers are line numbers: append, do not reorder.
    lines "$file" | parallel --joblog "$file.joblog" --resume-failed --line-buffer --tagstring '{#}' "${jobs[@]}" "$@" ;;
  status)
    need_file "${2:-}"
    file=$2
    python3 - "$file" << 'PY'
import sys, os
path = sys.argv[1]
cmds = [l.rstrip("\n") for l in open(path) if l.strip() and not l.lstrip().startswith("#")]
last = {}
if os.path.exists(path + ".joblog"):
    for row in open(path + ".joblog").read().splitlines()[1:]:
        f = row.split("\t")
        if len(f) >= 9:
            last[int(f[0])] = (int(f[6]), int(f[7]))  # exit value, signal: the latest try counts
for i, c in enumerate(cmds, 1):
    state = "waiting" if i not in last else ("done" if last[i] == (0, 0) else "failed")
    print(f"{state} {i} {c}")
PY
    ;;
  count) need_file "${2:-}"; lines "$2" | wc -l ;;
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
    done ;;
  unpark)
    for to in assets/models/study/parked/*/*/; do
      [ -d "$to" ] || continue
      to=${to%/}
      dir=runs/${to#assets/models/study/parked/}
      if [ -f "$dir/last.pt" ]; then echo "unpark: $dir exists; left as it is" >&2; continue; fi
      mkdir -p "$dir" && cp "$to"/* "$dir"/ && echo "unparked $to -> $dir"
    done ;;
  *) echo "usage: study.sh expand STUDY BINARY SETTINGS SETS SEEDS | run FILE [-j N ...] | status FILE | count FILE | park | unpark" >&2
     exit 2 ;;
esac
