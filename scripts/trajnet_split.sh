#!/usr/bin/env bash
# The TrajNet training set (../shared/data/opentraj/trajnet/Train) as train / val / test
# folders of links under runs/trajnet/split/: the last recording of each Stanford Drone
# location with three or more is held out for test, the one before it for val, and the
# rest (with biwi, crowds and mot) is trained on. docs/RESULTS.md, "TrajNet".
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(cd ../shared/data/opentraj/trajnet/Train && pwd)
out=runs/trajnet/split
rm -rf "$out"
mkdir -p "$out/train" "$out/val" "$out/test"
test_files="bookstore_3 deathCircle_4 gates_8 hyang_9 nexus_9"
val_files="bookstore_2 deathCircle_3 gates_7 hyang_7 nexus_8"
for f in "$src"/*/*.txt; do
  name=$(basename "$f" .txt)
  split=train
  case " $test_files " in *" $name "*) split=test ;; esac
  case " $val_files " in *" $name "*) split=val ;; esac
  ln -s "$f" "$out/$split/$name.txt"
done
echo "trajnet split: $(ls $out/train | wc -l) train, $(ls $out/val | wc -l) val, $(ls $out/test | wc -l) test files in $out"
