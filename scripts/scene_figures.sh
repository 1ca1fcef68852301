#!/usr/bin/env bash
# docs/figures/scenes/: a mode overlay and a fan on each of the five shipped cameras
# (frames and agents chosen as the busiest walking agent with a whole 8 + 12 window,
# 2-5 neighbours within 4 m), and the zara01 fan once more as SVG and PDF.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
ms=build/viewer/modescope
data=assets/data/eth_ucy
out=docs/figures/scenes
mkdir -p "$out"
# camera  set  file  frame  agent
views=(
  "eth eth eth/test/biwi_eth.txt 8970 196"
  "hotel hotel hotel/test/biwi_hotel.txt 600 24"
  "zara01 zara1 zara1/test/crowds_zara01.txt 80 5"
  "zara02 zara2 zara2/test/crowds_zara02.txt 520 7"
  "students03 univ univ/test/students003.txt 120 25"
)
for v in "${views[@]}"; do
  read -r camera set file frame agent <<< "$v"
  common=(--data "$data/$file" --model "assets/models/$set-v1.pt" --frame "$frame" --background scene)
  $ms render "${common[@]}" --agent "$agent" --view modes --out "$out/$camera-modes.jpg"
  $ms render "${common[@]}" --agent "$agent" --view fan --out "$out/$camera-fan.jpg"
done
common=(--data "$data/zara1/test/crowds_zara01.txt" --model assets/models/zara1-v1.pt --frame 80 --agent 5 --view both --background scene)
$ms render "${common[@]}" --out "$out/zara01-both.svg"
$ms render "${common[@]}" --out "$out/zara01-both.pdf"
