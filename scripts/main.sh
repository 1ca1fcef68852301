#!/usr/bin/env bash
# The main job: builds modescope and runs it on the shipped data and model,
# writing everything into out/ (or the folder given as $1).
set -euo pipefail
cd "$(dirname "$0")/.."
# MODESCOPE=BINARY runs that binary instead and builds nothing (scripts/compare_main.sh).
out="${1:-out}"
if [ -z "${MODESCOPE:-}" ]; then
  ./scripts/build.sh --no-browser  # the main job opens no browser: the browser test's packages are the test's
fi
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
mkdir -p "$out"
ms=${MODESCOPE:-build/viewer/modescope}
model=assets/models/zara1-v1.pt
zara1=assets/data/eth_ucy/zara1/test/crowds_zara01.txt

echo "main: audit of the shipped ETH/UCY tree"
$ms audit assets/data/eth_ucy --out "$out/audit.md"
$ms audit assets/data/eth_ucy --format json --out "$out/audit.json"

echo "main: accuracy of $model on zara1/test, and the baselines"
$ms eval --model "$model" --set zara1 --k 20 --out "$out/eval-zara1.json"
echo "main: every shipped model on its own test split (Table 1)"
$ms eval --model 'assets/models/{set}-v1.pt' --all --k 20 --out "$out/eval-all.json"
$ms eval --baseline cv --all --out "$out/eval-cv.json" >/dev/null
$ms eval --baseline kalman --all --out "$out/eval-kalman.json" >/dev/null

echo "main: figures and a video of zara1"
$ms render --data "$zara1" --model "$model" --frame 800 --agent 17 --view modes --out "$out/modes-zara1-f800.png"
$ms render --data "$zara1" --model "$model" --frame 800 --view both --out "$out/fan-zara1-f800.png"
$ms sheet --data "$zara1" --model "$model" --view edges --count 6 --size 640x360 --out "$out/sheet-zara1.png"
$ms render --data "$zara1" --model "$model" --frame 5460 --view edges --cells --neighborhood voronoi --out "$out/cells-zara1-f5460.png"
$ms render --data "$zara1" --model "$model" --frame 800 --agent 17 --view both --follow 12 --out "$out/follow-zara1-f800.png"
$ms video --data "$zara1" --model "$model" --view edges --from 0 --to 2000 --out "$out/edges-zara1.mp4"
echo "main: on the camera image, and as vector graphics for print"
$ms render --data "$zara1" --model "$model" --frame 800 --agent 17 --view both --background scene --out "$out/scene-zara1-f800.png"
$ms render --data "$zara1" --model "$model" --frame 800 --agent 17 --view both --background scene --out "$out/scene-zara1-f800.pdf"
$ms render --data "$zara1" --model "$model" --frame 800 --agent 17 --view both --out "$out/fan-zara1-f800.svg"
$ms video --data "$zara1" --model "$model" --view edges --from 0 --to 2000 --background scene --out "$out/scene-edges-zara1.mp4"
$ms sample --model "$model" --data "$zara1" --frame 800 --k 20 --out "$out/sample-zara1-f800.json"

echo "main: per-edge modes and their statistics on zara1/test"
$ms modes --data assets/data/eth_ucy/zara1/test --model "$model" --out "$out/modes-zara1.csv"
$ms stats --modes "$out/modes-zara1.csv" --out "$out/stats"
$ms stats --modes "$out/modes-zara1.csv" --format pdf --resamples 200 --permutations 0 --out "$out/stats-pdf"
$ms gallery --model "$model" --data assets/data/eth_ucy/zara1/test --effects --out "$out/gallery"

echo "main: what the three seeds of the shipped zara1 recipe agree on (consensus modes; disagreed edges grey)"
recipe=assets/models/study/zara1-cv-rollout-single  # the shipped zara1 model is its seed 3 (docs/RESULTS.md)
seeds=(--model "$recipe-s1.pt" --model "$recipe-s2.pt" --model "$recipe-s3.pt")
$ms render --data "$zara1" "${seeds[@]}" --frame 800 --view edges --out "$out/consensus-zara1-f800.png"
$ms modes --data assets/data/eth_ucy/zara1/test "${seeds[@]}" --out "$out/consensus-zara1.csv"
$ms stats --modes "$out/consensus-zara1.csv" --resamples 200 --permutations 0 --out "$out/stats-consensus"

echo "main: the interactive inspector of zara1 (open inspect/index.html in any browser)"
$ms inspect --data "$zara1" --model "$model" --background scene --effects --out "$out/inspect"

echo "main: the HTML report"
$ms report --model "$model" --set zara1 --consensus-model "$recipe-s1.pt" \
  --consensus-model "$recipe-s2.pt" --consensus-model "$recipe-s3.pt" --out "$out/report"

echo "main: outputs are in $out/"
ls -1 "$out"
