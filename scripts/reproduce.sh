#!/usr/bin/env bash
# Remakes a shipped model from the command it records and checks it is the one shipped:
#   scripts/reproduce.sh SET [RUN_DIR]      (SET: eth, hotel, univ, zara1, zara2; about 15-40 min)
#   scripts/reproduce.sh -n SET [RUN_DIR]   only print the training command it would run
# Builds if needed, then runs the training command the shipped checkpoint records (`modescope info`'s
# training.command, its --out replaced by RUN_DIR: every flag and the seed as they made it), then
# `calibrate` and `order-modes`, exactly as the study queue (now scripts/study.sh) made the study checkpoint of which
# assets/models/SET-v1.pt is a copy (docs/RESULTS.md says which).
# Compares, bit for bit: every row of the training log but its seconds column (the "# " provenance
# lines name the machine and are left out), and the final checkpoint's weights' SHA-256, σ scale and
# mode order (its payload digest covers the provenance too, so it differs between machines).
# Exit 0 when all are identical, 1 with the first difference otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
dry=""; [ "${1:-}" = -n ] && { dry=1; shift; }
set_name=${1:-}
case "$set_name" in
  eth|hotel|univ|zara1|zara2) ;;
  *) echo "usage: scripts/reproduce.sh [-n] SET [RUN_DIR]   (SET: eth, hotel, univ, zara1, zara2)" >&2; exit 2 ;;
esac
run=${2:-runs/reproduce/$set_name}
shipped=assets/models/$set_name-v1.pt shipped_log=assets/models/$set_name-v1.train.log
[ -x build/viewer/modescope ] || ./scripts/build.sh
ms=${MODESCOPE:-build/viewer/modescope}
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
grep -q '^# provenance' "$shipped_log" ||
  { echo "reproduce: $shipped_log records no provenance: it was trained before the portable path" >&2; exit 1; }
# The recorded command's arguments after "modescope", without its --out (one per line: no word splitting).
mapfile -t train_args < <($ms info "$shipped" --json | /usr/bin/python3 -c '
import json, shlex, sys
training = json.load(sys.stdin)["training"]
words = shlex.split(training.get("command", ""))
if words[:2] != ["modescope", "train"] or training.get("set") != sys.argv[1]:
    sys.exit("reproduce: the checkpoint records no training command on " + sys.argv[1] + ": " + " ".join(words))
out = [w for i, w in enumerate(words[1:], 1) if w != "--out" and words[i - 1] != "--out" and not w.startswith("--out=")]
print("\n".join(out))' "$set_name")
[ "${#train_args[@]}" -gt 1 ] || { echo "reproduce: $shipped: no training command to run" >&2; exit 1; }
[ -z "$dry" ] || { echo "$ms ${train_args[*]} --out $run"; exit 0; }
mkdir -p "$run"
resume=""; [ -f "$run/last.pt" ] && resume=--resume
echo "reproduce: $ms ${train_args[*]} --out $run" >&2
$ms "${train_args[@]}" --out "$run" $resume
$ms calibrate --model "$run/best.pt" --set "$set_name" --out "$run/calibrated.pt" --json > "$run/calibrate.json"
$ms order-modes --model "$run/calibrated.pt" --json --out "$run/ordered.pt" > "$run/order.json" 2> /dev/null
rows() { grep -v '^#' "$1" | cut -d, -f1-6,8; }
if ! diff <(rows "$shipped_log") <(rows "$run/train.log") > "$run/log.diff"; then
  echo "reproduce: $set_name: the training log differs from $shipped_log (first lines of $run/log.diff):" >&2
  head -4 "$run/log.diff" >&2
  exit 1
fi
what() {  # the weights' SHA-256, sigma scale and mode order of a checkpoint
  $ms info "$1" --json | /usr/bin/python3 -c 'import json,sys; j=json.load(sys.stdin); o=j["options"]; print(j["weights_sha256"], o["sample_sigma_scale"], o.get("mode_order"))'
}
if [ "$(what "$shipped")" != "$(what "$run/ordered.pt")" ]; then
  echo "reproduce: $set_name: the log is the same but the checkpoint is not: shipped $(what "$shipped"), remade $(what "$run/ordered.pt")" >&2
  exit 1
fi
echo "reproduce: $set_name: identical to $shipped (all $(rows "$run/train.log" | tail -n +2 | wc -l) epochs' losses and val ADE/FDE, weights $(what "$shipped" | cut -c1-16)...)"
