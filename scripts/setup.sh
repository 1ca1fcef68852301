#!/usr/bin/env bash
# Installs the Debian packages modescope builds and runs with, only those missing.
# Idempotent: a second run installs nothing and takes well under a second.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libtorch-dev libgloo-dev libgoogle-glog-dev libopenblas0-pthread
  libopencv-dev libeigen3-dev
  libosmesa6-dev libfreetype-dev fonts-dejavu-core
  libcgal-dev libgmp-dev libmpfr-dev
  libcxxopts-dev catch2 nlohmann-json3-dev libssl-dev libcairo2-dev
  poppler-utils libxml2-utils
  ffmpeg
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
