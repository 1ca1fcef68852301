#!/usr/bin/env bash
# Issue 45's figure (docs/MODES.md, "Modes that do something"): one scene at one frame, every edge
# coloured by its mode under each setting of the screen (seed 1), the edges that move their agent's
# forecast by under 5 cm thin and grey (`render --view edges`, its --min-effect default), as one
# 3 x 2 grid of labelled panels (ffmpeg's xstack and drawtext).
#   scripts/modes_screen_figure.sh [OUT.png]   (default docs/figures/modes-screen-zara1-f5460.png)
set -euo pipefail
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1 GLIBC_TUNABLES=glibc.malloc.hugetlb=1
ms=${MODESCOPE:-build/viewer/modescope}
out=${1:-docs/figures/modes-screen-zara1-f5460.png}
scene=assets/data/eth_ucy/zara1/test/crowds_zara01.txt frame=${FRAME:-5460}
study=assets/models/study
panels=(
  "cv-rollout-single-s1:the shipped recipe"
  "null-s1:null"
  "null-nce-s1:null-nce"
  "null-prior-s1-epoch11:null-prior (stopped at epoch 11)"
  "null-prior-w005-s1:null-prior-w005"
  "null-prior-w005-nce-s1:null-prior-w005-nce"
)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
inputs=() labels=""
for i in "${!panels[@]}"; do
  name=${panels[$i]%%:*} label=${panels[$i]#*:}
  $ms render --data "$scene" --model "$study/zara1-$name.pt" --frame $frame --view edges --size 640x400 \
    --out "$tmp/$i.png" 2> /dev/null
  inputs+=(-i "$tmp/$i.png")
  labels+="[$i]drawtext=fontfile=$font:text='$label (seed 1)':x=10:y=h-30:fontsize=20:box=1:boxcolor=white@0.8[p$i];"
done
mkdir -p "$(dirname "$out")"
ffmpeg -loglevel error -y "${inputs[@]}" -filter_complex \
  "${labels}[p0][p1][p2][p3][p4][p5]xstack=inputs=6:layout=0_0|w0_0|w0+w1_0|0_h0|w0_h0|w0+w1_h0" \
  -frames:v 1 "$tmp/grid.png"
mv "$tmp/grid.png" "$out"
echo "modes_screen_figure: -> $out"
