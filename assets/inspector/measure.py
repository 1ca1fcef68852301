#!/usr/bin/python3
"""Times an inspector page in headless Chromium (`modescope bench inspect` runs this).

usage: measure.py PAGE_DIR [LOADS] [SCRUB_FRAMES]
Prints one JSON line: the first draw after opening (ms since navigation start, median of LOADS
loads) and scrubbing (frames per second over SCRUB_FRAMES frames, one per animation frame, and the
median milliseconds of one draw). Exit 77 when no browser is installed.
"""
import json
import os
import shutil
import statistics
import sys

try:
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
except ImportError:
    print("measure: no python3-selenium (scripts/setup.sh installs it)", file=sys.stderr)
    sys.exit(77)
chromium, driver = shutil.which("chromium"), shutil.which("chromedriver")
if not chromium or not driver:
    print("measure: no chromium or chromedriver (scripts/setup.sh installs them)", file=sys.stderr)
    sys.exit(77)

page = os.path.abspath(sys.argv[1])
loads = int(sys.argv[2]) if len(sys.argv) > 2 else 5
frames = int(sys.argv[3]) if len(sys.argv) > 3 else 300
o = Options()
o.binary_location = chromium
for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--window-size=1900,1100", "--disable-dev-shm-usage"):
    o.add_argument(flag)
d = webdriver.Chrome(service=Service(driver), options=o)
try:
    first = []
    for _ in range(loads):
        d.get("about:blank")
        d.get("file://" + os.path.join(page, "index.html"))
        ms = None
        for _ in range(400):
            ms = d.execute_script("return document.body && document.body.dataset.firstDrawMs || null;")
            if ms:
                break
            d.implicitly_wait(0.05)
        first.append(float(ms))
    d.set_script_timeout(120)
    scrub = d.execute_async_script("const done = arguments[arguments.length - 1];"
                                   "inspector.scrub(arguments[0]).then(done);", frames)
    print(json.dumps({"first_draw_ms": statistics.median(first), "first_draw_ms_all": first,
                      "scrub_fps": scrub["fps"], "draw_ms": scrub["draw_ms"], "scrub_frames": frames}))
finally:
    d.quit()
