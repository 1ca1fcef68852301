#!/usr/bin/env bash
# Opens a modescope report in headless Chromium (Debian's package), fails if any
# image of the page did not load, and writes a screenshot.
# usage: scripts/check_report.sh REPORT_DIR [SCREENSHOT.png]
set -euo pipefail
dir="$(cd "$1" && pwd)"
shot="${2:-$dir/screenshot.png}"
command -v chromium >/dev/null || { echo "check_report: install Debian's chromium first" >&2; exit 2; }
profile="$(mktemp -d)"
trap 'rm -rf "$profile"' EXIT
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --user-data-dir="$profile" --virtual-time-budget=5000)
dom="$(chromium "${flags[@]}" --dump-dom "file://$dir/index.html" 2>/dev/null)"
missing="$(grep -o 'data-missing="[0-9]*"' <<<"$dom" | grep -o '[0-9]*' || true)"
if [ "$missing" != "0" ]; then
  echo "check_report: $dir/index.html: ${missing:-unknown number of} images failed to load" >&2
  exit 1
fi
chromium "${flags[@]}" --window-size=1200,2600 --screenshot="$shot" "file://$dir/index.html" >/dev/null 2>&1
echo "check_report: all images load; screenshot $shot"
