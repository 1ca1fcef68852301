#!/usr/bin/env bash
# Runs every command on the shipped data with two binaries and compares their outputs byte
# for byte: a refactor must not change what the tool writes (issue 24).
#   scripts/compare_outputs.sh OLD_BINARY NEW_BINARY [WORK_DIR]
# Prints one line per output: "same" or "DIFFERS"; exits 1 if any differs.
set -uo pipefail
cd "$(dirname "$0")/.."
old=$(realpath "$1") new=$(realpath "$2") work=${3:-/tmp/modescope-compare}
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
d=assets/data/eth_ucy z=$d/zara1/test/crowds_zara01.txt m=assets/models/zara1-v1.pt
rm -rf "$work" && mkdir -p "$work/old" "$work/new"
run() {  # run NAME ARGS... (OUT/ in the arguments is each binary's own folder)
  local name=$1; shift
  for side in old new; do
    local bin=$old; [ $side = new ] && bin=$new
    local args=("${@//OUT\//$work/$side/}")
    "$bin" "${args[@]}" > "$work/$side/$name.stdout" 2> "$work/$side/$name.stderr"
    echo $? > "$work/$side/$name.rc"
  done
}
run audit-md audit $d/zara1/test --out OUT/audit.md
run audit-json audit $d --format json
run convert convert $z OUT/zara01.ndjson
run eval eval --model $m --set zara1 --json --single all
run eval-cv eval --baseline cv-sampled --all --json
run sample sample --model $m --data $z --frame 800 --k 3
run render-png render --data $z --model $m --frame 800 --agent 17 --view both --out OUT/fig.png
run render-svg render --data $z --model $m --frame 800 --agent 17 --view both --background scene --out OUT/fig.svg
run render-cells render --data $z --model $m --frame 800 --view edges --cells --neighborhood voronoi --out OUT/cells.png
run sheet sheet --data $z --model $m --view edges --count 4 --size 320x180 --out OUT/sheet.png
run video video --data $z --model $m --from 0 --to 400 --out OUT/v.avi
run modes modes --data $d/zara1/test --model $m --out OUT/modes.csv
run modes-ref modes --data $d/zara1/test --reference $d/zara1/train --out OUT/ref.csv
run modes-jsonl modes --data $z --model $m --format jsonl --out OUT/modes.jsonl
run modes-consensus modes --data $z --model assets/models/study/zara1-cv-rollout-single-s1.pt \
  --model assets/models/study/zara1-cv-rollout-single-s2.pt --out OUT/consensus.csv
run effects effects --model $m --data $z --out OUT/effects
run stats stats --modes "$work/old/modes.csv" --out OUT/stats --resamples 200 --permutations 200
run neighborhoods neighborhoods --data $d/zara1/test --model $m --k 0
run agree agree --model $m --model assets/models/zara2-v1.pt --data $d/zara1/test --json
run rate-check rate-check --model $m --data $d/zara1/test --partitions 3 --json
run order-modes order-modes --model $m --out OUT/ordered.pt
run gallery gallery --model $m --data $d/zara1/test --out OUT/gallery
run camera calibrate-scene --image assets/scenes/zara01/reference.png --data $z \
  --annotation assets/scenes/zara01/source/annotation.vsp --out OUT/camera
run train train --set zara1 --epochs 2 --max-windows 16 --val-k 2 --seed 3 --out OUT/run
# The checkpoints name their own folder (the command that made them) and the log has seconds: what
# they predict, and the log without its seconds column, are compared instead.
run train-sample sample --model OUT/run/last.pt --data $z --frame 800 --k 3
for side in old new; do
  /usr/bin/python3 scripts/train_log.py "$work/$side/run/train.log" --header epoch mdn social grad_norm val_ade val_fde best \
    > "$work/$side/train-log-without-seconds.csv"
done
run report report --model $m --set zara1 --views 1 --out OUT/report
status=0
for f in $(cd "$work/old" && find . -type f | sort); do
  case "$f" in *.stderr | ./run/*) continue ;; esac
  if cmp -s "$work/old/$f" "$work/new/$f"; then echo "same     $f"; else echo "DIFFERS  $f"; status=1; fi
done
for f in $(cd "$work/new" && find . -type f | sort); do
  [ -e "$work/old/$f" ] || { echo "NEW ONLY $f"; status=1; }
done
exit $status
