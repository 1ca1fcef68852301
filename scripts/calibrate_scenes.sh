#!/usr/bin/env bash
# Rebuilds assets/scenes/ (the five ETH/UCY test cameras for `--background scene`)
# from OpenTraj's copy in ../shared/data/opentraj/scenes (see its README):
#   eth, hotel: OpenTraj's image-to-world H, whose image points are (row, column), inverted.
#   zara01, zara02, students03: an affine fit of our tracks against UCY's pixel splines
#   (the fits are exact to 0.01 px: our UCY coordinates are the annotation's pixels scaled).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
ms=build/viewer/modescope
src=${1:-../shared/data/opentraj/scenes}
data=assets/data/eth_ucy
out=assets/scenes
$ms calibrate-scene --image "$src/eth/reference.png" --image-to-world "$src/eth/H.txt" --row-col \
  --data "$data/eth/test/biwi_eth.txt" --out "$out/eth"
$ms calibrate-scene --image "$src/hotel/reference.png" --image-to-world "$src/hotel/H.txt" --row-col \
  --data "$data/hotel/test/biwi_hotel.txt" --out "$out/hotel"
$ms calibrate-scene --image "$src/zara01/reference.png" --annotation "$src/zara01/annotation.vsp" --fit affine \
  --data "$data/zara1/test/crowds_zara01.txt" --out "$out/zara01"
$ms calibrate-scene --image "$src/zara02/reference.png" --annotation "$src/zara02/annotation.vsp" --fit affine \
  --data "$data/zara2/test/crowds_zara02.txt" --out "$out/zara02"
$ms calibrate-scene --image "$src/students03/reference.png" --annotation "$src/students03/annotation.vsp" --fit affine \
  --data "$data/univ/test/students003.txt" --out "$out/students03"
