#!/usr/bin/env bash
# Rebuilds assets/scenes/ (the five ETH/UCY test cameras for `--background scene`)
# from the OpenTraj files shipped beside them (each camera's source/ folder and
# reference.png, copied unchanged from ../shared/data/opentraj/scenes; see its README):
#   eth, hotel: OpenTraj's image-to-world H, whose image points are (row, column), inverted.
#   zara01, zara02, students03: an affine fit of our tracks against UCY's pixel splines
#   (the fits are exact to 0.01 px: our UCY coordinates are the annotation's pixels scaled).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
ms=build/viewer/modescope
data=assets/data/eth_ucy
out=assets/scenes
$ms calibrate-scene --image "$out/eth/reference.png" --image-to-world "$out/eth/source/H.txt" --row-col \
  --data "$data/eth/test/biwi_eth.txt" --out "$out/eth"
$ms calibrate-scene --image "$out/hotel/reference.png" --image-to-world "$out/hotel/source/H.txt" --row-col \
  --data "$data/hotel/test/biwi_hotel.txt" --out "$out/hotel"
$ms calibrate-scene --image "$out/zara01/reference.png" --annotation "$out/zara01/source/annotation.vsp" --fit affine \
  --data "$data/zara1/test/crowds_zara01.txt" --out "$out/zara01"
$ms calibrate-scene --image "$out/zara02/reference.png" --annotation "$out/zara02/source/annotation.vsp" --fit affine \
  --data "$data/zara2/test/crowds_zara02.txt" --out "$out/zara02"
$ms calibrate-scene --image "$out/students03/reference.png" --annotation "$out/students03/source/annotation.vsp" --fit affine \
  --data "$data/univ/test/students003.txt" --out "$out/students03"
