#!/usr/bin/env bash
# Installs the Debian packages modescope builds and runs with, only those missing.
# Idempotent: a second run installs nothing and takes well under a second.
#   --no-browser  not the browser test's packages (the main job opens no browser)
#   --list        print the packages this run would see to, one per line, and install nothing
set -euo pipefail
with_browser=1
list=0
for arg in "$@"; do
  case "$arg" in
    --no-browser) with_browser=0 ;;
    --list) list=1 ;;
    *) echo "setup: unknown option $arg (expected --no-browser or --list)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config
  libtorch-dev libgloo-dev libgoogle-glog-dev libopenblas0-pthread
  libopencv-dev libeigen3-dev
  libosmesa6-dev libfreetype-dev fonts-dejavu-core
  libcgal-dev libgmp-dev libmpfr-dev
  libcxxopts-dev catch2 nlohmann-json3-dev libssl-dev libcairo2-dev
  poppler-utils libxml2-utils
  ffmpeg
  parallel  # GNU parallel: the study engine (scripts/study.sh) and its test
  pybind11-dev python3-dev python3-numpy python3-pytest
)

# The inspector's browser test (tests/browser/inspect_test.py): a real headless browser. Where these
# cannot be installed the build goes on and that one test says it is skipped.
browser=(chromium chromium-driver python3-selenium)
if [ "$with_browser" -eq 0 ]; then browser=(); fi
if [ "$list" -eq 1 ]; then
  printf '%s\n' "${packages[@]}" "${browser[@]}"
  exit 0
fi

missing_of() {
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
mapfile -t missing < <(missing_of "${packages[@]}")
mapfile -t missing_browser < <(missing_of ${browser[@]+"${browser[@]}"})

if [ ${#missing[@]} -eq 0 ] && [ ${#missing_browser[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if [ ${#missing_browser[@]} -gt 0 ]; then
  echo "setup: installing ${missing_browser[*]} (the inspector's browser test)" >&2
  $SUDO apt-get install -y -qq --no-install-recommends "${missing_browser[@]}" >/dev/null ||
    echo "setup: cannot install ${missing_browser[*]}: the browser test will be skipped" >&2
fi
