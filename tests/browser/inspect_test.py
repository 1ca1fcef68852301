#!/usr/bin/python3
"""The inspector page in a real browser (Debian's chromium, driven by Debian's Selenium).

Opens `modescope inspect`'s page from disk, goes to a frame, clicks a pedestrian, hovers an edge,
and checks against the tool's own outputs: the pedestrians are drawn where the renderer draws them
(its SVG), the tooltip's mode and distance are the `modes` table's row, the filters hide what they
should, the URL state round-trips, a name with HTML in it shows as text, and the console has no error.

usage: inspect_test.py MODESCOPE_BINARY ASSETS_DIR   (exit 77: no browser here, skipped)
"""
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77


def skip(why):
    print("SKIP: " + why + " (scripts/setup.sh installs chromium, chromium-driver and python3-selenium)")
    sys.exit(SKIP)


try:
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
except ImportError:
    skip("no python3-selenium")
CHROMIUM, DRIVER = shutil.which("chromium"), shutil.which("chromedriver")
if not CHROMIUM or not DRIVER:
    skip("no chromium or chromedriver")

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def run(*args):
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stderr)
        sys.exit("inspect_test: " + " ".join(args[:2]) + " failed")
    return r


def browser():
    o = Options()
    o.binary_location = CHROMIUM
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--window-size=1900,1100", "--disable-dev-shm-usage",
                 "--no-first-run", "--disable-background-networking", "--disable-component-update"):
        o.add_argument(flag)
    o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    d = webdriver.Chrome(service=Service(DRIVER), options=o)
    # Every page error and console.error, kept from before the page's first script runs.
    d.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument", {"source":
        "window.__errors = []; window.addEventListener('error', e => window.__errors.push(String(e.message)));"
        "const __ce = console.error; console.error = (...a) => { window.__errors.push(a.join(' ')); __ce(...a); };"})
    return d


def wait_ready(d):
    for _ in range(200):
        if d.execute_script("return !!(window.inspector && window.inspector.drawCount() > 0)"):
            return
        d.implicitly_wait(0.05)
    sys.exit("inspect_test: the page never drew")


def click_at(d, canvas, x, y):
    # Selenium 4 offsets are from the element's centre.
    w, h = canvas.size["width"], canvas.size["height"]
    ActionChains(d).move_to_element_with_offset(canvas, x - w / 2, y - h / 2).click().perform()


def hover_at(d, canvas, x, y):
    w, h = canvas.size["width"], canvas.size["height"]
    ActionChains(d).move_to_element_with_offset(canvas, x - w / 2, y - h / 2).perform()


def main():
    binary, assets = sys.argv[1], sys.argv[2]
    scene = os.path.join(assets, "data/eth_ucy/zara1/test/crowds_zara01.txt")
    model = os.path.join(assets, "models/zara1-v1.pt")
    tmp = tempfile.mkdtemp(prefix="modescope-inspect-test-")
    try:
        page = os.path.join(tmp, "page")
        # Another predictor's forecasts beside the model's: here the model's own K = 3 draws, as a file.
        preds = os.path.join(tmp, "other.csv")
        run(binary, "sample", "--data", scene, "--model", model, "--format", "csv", "--k", "3", "--seed", "5", "--out", preds)
        run(binary, "inspect", "--data", scene, "--model", model, "--k", "5", "--effects", "--predictions", preds,
            "--out", page)
        run(binary, "effects", "--data", scene, "--model", model, "--out", os.path.join(tmp, "effects"))
        effects = {(int(r["frame"]), int(r["agent"]), int(r["neighbor"])): r
                   for r in csv.DictReader(open(os.path.join(tmp, "effects", "effects.csv")))}
        run(binary, "modes", "--data", scene, "--model", model, "--out", os.path.join(tmp, "modes.csv"))
        frame = 800
        run(binary, "render", "--data", scene, "--model", model, "--frame", str(frame), "--view", "modes",
            "--out", os.path.join(tmp, "view.svg"))
        rows = list(csv.DictReader(open(os.path.join(tmp, "modes.csv"))))
        svg = open(os.path.join(tmp, "view.svg")).read()
        agents_layer = svg[svg.index('<g class="agents">'):]
        agents_layer = agents_layer[:agents_layer.index("</g>")]
        discs = [(float(x), float(y)) for x, y in re.findall(r'<circle cx="([-\d.]+)" cy="([-\d.]+)"', agents_layer)]

        d = browser()
        try:
            url = "file://" + os.path.join(page, "index.html")
            d.get(url + "#f=%d" % frame)
            wait_ready(d)
            canvas = d.find_element(By.ID, "view")
            check("frame %d" % frame in d.find_element(By.ID, "frame-label").text, "the URL's frame is shown")

            # Drawn where the renderer draws: every disc of the renderer's SVG has the page's disc colour under it.
            peds = d.execute_script("const f = inspector.frames[inspector.frameIndex()];"
                                    "return f.peds.map(p => [p[0], inspector.worldToView(p[1], p[2])]);")
            check(len(peds) == len(discs) and len(discs) > 3, "as many pedestrians as the renderer's view (%d)" % len(discs))
            colours = d.execute_script(
                "const c = document.getElementById('view').getContext('2d');"
                "return arguments[0].map(p => Array.from(c.getImageData(Math.round(p[0] - 0.5), Math.round(p[1] - 0.5), 1, 1).data));",
                discs)
            dark = [c for c in colours if max(c[:3]) < 60]
            check(len(dark) == len(discs), "a pedestrian's disc at each of the renderer's %d positions" % len(discs))
            off = max(min(((p[0] - x) ** 2 + (p[1] - y) ** 2) ** 0.5 for _, p in peds) for x, y in discs)
            check(off < 1.5, "the page's positions are the renderer's within %.2f px" % off)

            # Click a pedestrian with edges at this frame: it is selected.
            here = [r for r in rows if int(r["frame"]) == frame]
            by_agent = {}
            for r in here:
                by_agent.setdefault(int(r["agent"]), []).append(r)
            # The agent with most edges of those in a full window here (whose edges have effects).
            agent = max(by_agent, key=lambda a: (any((frame, a, int(r["neighbor"])) in effects for r in by_agent[a]),
                                                 len(by_agent[a])))
            pos = dict((pid, p) for pid, p in peds)
            click_at(d, canvas, *pos[agent])
            check(d.find_element(By.ID, "selected").text == "pedestrian %d" % agent, "a click selects pedestrian %d" % agent)

            # Hover one of its edges, 60 % along its longest: the tooltip is the modes table's row.
            row = max(by_agent[agent], key=lambda r: ((frame, agent, int(r["neighbor"])) in effects, float(r["distance_m"])))
            a, b = pos[agent], pos[int(row["neighbor"])]
            hover_at(d, canvas, a[0] + 0.6 * (b[0] - a[0]), a[1] + 0.6 * (b[1] - a[1]))
            tip = d.find_element(By.ID, "tooltip")
            text = tip.get_attribute("textContent")
            check(tip.is_displayed() and ("edge %d -> %s" % (agent, row["neighbor"])) in text,
                  "hovering the edge %d -> %s shows it" % (agent, row["neighbor"]))
            check(("mode %s\n" % row["mode"]) in text, "the tooltip's mode is the table's (%s)" % row["mode"])
            check(("distance %s m" % row["distance_m"]) in text, "the tooltip's distance is the table's (%s m)" % row["distance_m"])
            check(("scenario %s" % row["scenario"]) in text, "the tooltip's scenario is the table's (%s)" % row["scenario"])
            # --effects: its effect on the agent's forecast is the effects table's (own mode), to the printed digits.
            own = effects.get((frame, agent, int(row["neighbor"])))
            shown = re.search(r"effect on its forecast ([\d.]+) m \(away (-?[\d.]+)", text)
            check(own is not None and shown is not None and abs(float(shown.group(1)) - float(own["own_final_m"])) < 6e-5
                  and abs(float(shown.group(2)) - float(own["own_away_m"])) < 6e-5,
                  "the tooltip's effect is the effects table's (%s m)" % (own and own["own_final_m"]))
            legend = d.find_element(By.ID, "legend").text
            check("by effect:" in legend, "the legend names each mode by its effect")

            # Edges that matter: each drawn edge's effect is the modes table's effect_m; at the default 5 cm the
            # weaker ones are drawn as doing nothing, the unmeasured ones dashed.
            table = {(int(r["agent"]), int(r["neighbor"])): r["effect_m"] for r in here}
            styles = d.execute_script("return inspector.drawnStyles();")
            check(styles and all((e is None and table[(a, n)] == "") or e == table[(a, n)] for a, n, e, _ in styles),
                  "every drawn edge's effect is the modes table's effect_m (%d edges)" % len(styles))
            want = lambda e, cut: "unknown" if e is None else ("nothing" if float(e) < cut else "mode")
            check(all(s == want(e, 0.05) for _, _, e, s in styles), "edges under 5 cm are drawn as doing nothing")
            check(("effect %s m" % row["effect_m"]) in text or (row["effect_m"] == "" and "effect - (no full window" in text),
                  "the tooltip's effect is the table's effect_m (%s)" % row["effect_m"])
            slider = d.find_element(By.ID, "min-effect")
            slider.send_keys(Keys.END)  # 50 cm
            styles = d.execute_script("return inspector.drawnStyles();")
            check(all(s == want(e, 0.5) for _, _, e, s in styles), "the slider at 50 cm moves the threshold")
            check("e=50" in d.current_url, "the threshold is kept in the URL")
            slider.send_keys(Keys.HOME)  # 0 cm: every measured edge matters
            styles = d.execute_script("return inspector.drawnStyles();")
            check(not [s for _, _, _, s in styles if s == "nothing"], "at 0 cm no edge is drawn as doing nothing")
            slider.send_keys(Keys.END)
            d.find_element(By.ID, "show-every").click()
            styles = d.execute_script("return inspector.drawnStyles();")
            check(all(s == "mode" for _, _, _, s in styles), "'every edge' draws every edge in its mode")
            check(d.find_element(By.ID, "min-effect").get_attribute("disabled") is not None, "the slider rests meanwhile")
            d.find_element(By.ID, "show-matter").click()
            slider.send_keys(Keys.HOME)
            for _ in range(5):
                slider.send_keys(Keys.ARROW_RIGHT)  # back to 5 cm
            check(d.execute_script("return inspector.state.minEffect;") == 0.05 and "e=" not in d.current_url,
                  "five steps right make 5 cm again, the default, which the URL leaves out")

            # --predictions: the file's fan beside the model's, each toggled by name.
            fans = d.execute_script("return inspector.drawnFans();")
            check(fans == ["model", "other.csv"], "both fans are drawn for the selected agent (%s)" % fans)
            d.find_element(By.ID, "fan-1").click()
            fans = d.execute_script("return inspector.drawnFans();")
            check(fans == ["model"], "unticking other.csv hides its fan (%s)" % fans)
            d.find_element(By.ID, "fan-1").click()

            # Filters: the edge's mode unticked, no edge of that mode is drawn and the hover finds nothing there.
            mode = int(row["mode"])
            check(mode in d.execute_script("return inspector.drawnEdges().map(e => e[2]);"),
                  "mode %d's edges are drawn before the filter" % mode)
            d.find_element(By.ID, "mode-%d" % mode).click()
            drawn = d.execute_script("return inspector.drawnEdges().map(e => e[2]);")
            check(mode not in drawn, "unticking mode %d hides its edges (%d others drawn)" % (mode, len(drawn)))
            hover_at(d, canvas, a[0] + 0.6 * (b[0] - a[0]) + 1, a[1] + 0.6 * (b[1] - a[1]))
            text = d.find_element(By.ID, "tooltip").get_attribute("textContent")
            shown = d.find_element(By.ID, "tooltip").is_displayed()
            check(not shown or ("mode %d\n" % mode) not in text, "a hidden mode's edge has no tooltip")
            scen = row["scenario"]
            d.find_element(By.ID, "mode-%d" % mode).click()  # the mode back, then its scenario away
            scen_index = ["A", "B", "C", "D", "none"].index(scen)
            check(scen_index in d.execute_script("return inspector.drawnEdges().map(e => e[6]);"),
                  "scenario %s's edges are drawn before the filter" % scen)
            d.find_element(By.ID, "scenario-" + scen).click()
            drawn = d.execute_script("return inspector.drawnEdges().map(e => e[6]);")
            check(scen_index not in drawn, "unticking scenario %s hides its edges" % scen)

            # Zoom in with the wheel, then the URL reopens the same view.
            ActionChains(d).scroll_from_origin(ScrollOrigin.from_element(canvas), 0, -200).perform()
            before = d.execute_script("const s = inspector.state; return [inspector.frameIndex(), s.selected, s.modes, s.scenarios, s.zoom.toFixed(3), s.tx.toFixed(1), s.ty.toFixed(1)];")
            check(float(before[4]) > 1.0, "the wheel zooms in (zoom %s)" % before[4])
            shared = d.current_url
            d.get("about:blank")
            d.get(shared)
            wait_ready(d)
            after = d.execute_script("const s = inspector.state; return [inspector.frameIndex(), s.selected, s.modes, s.scenarios, s.zoom.toFixed(3), s.tx.toFixed(1), s.ty.toFixed(1)];")
            check(before == after, "the URL holds frame, selection, filters and zoom: %s" % shared.split("#")[1])
            check(not d.find_element(By.ID, "scenario-" + scen).is_selected(), "the reopened page's filter boxes follow the URL")

            # Play moves on through the frames, pause stops it.
            fi = d.execute_script("return inspector.frameIndex();")
            d.find_element(By.ID, "play").click()
            time.sleep(1.2)
            d.find_element(By.ID, "play").click()
            moved = d.execute_script("return inspector.frameIndex();") - fi
            check(moved >= 1, "play advances the frames (%d in 1.2 s at 1x)" % moved)
            fi = d.execute_script("return inspector.frameIndex();")
            time.sleep(0.5)
            check(d.execute_script("return inspector.frameIndex();") == fi, "pause holds the frame")

            # The arrow key steps one frame.
            fi = d.execute_script("return inspector.frameIndex();")
            d.find_element(By.TAG_NAME, "body").send_keys(Keys.ARROW_RIGHT)
            check(d.execute_script("return inspector.frameIndex();") == fi + 1, "the right arrow steps one frame")

            errors = d.execute_script("return window.__errors;")
            try:
                errors += [e["message"] for e in d.get_log("browser") if e["level"] == "SEVERE"]
            except Exception:  # a driver without the log endpoint: the page's own record above stands
                pass
            check(not errors, "no error in the console%s" % (": " + str(errors) if errors else ""))
        finally:
            d.quit()

        # No model: two predictors' forecasts alone, their fans toggled by name, no edges (their modes are a model's).
        nd = os.path.join(tmp, "nd", "crowds_zara01.ndjson")  # TrajNet++ names it after the data file
        os.makedirs(os.path.dirname(nd))
        run(binary, "sample", "--data", scene, "--model", model, "--format", "ndjson", "--k", "4", "--seed", "6", "--out", nd)
        run(binary, "inspect", "--data", scene, "--predictions", preds, "--predictions", nd, "--out", os.path.join(tmp, "alone"))
        d = browser()
        try:
            d.get("file://" + os.path.join(tmp, "alone", "index.html") + "#f=%d&a=%d" % (frame, agent))
            wait_ready(d)
            fans = d.execute_script("return inspector.drawnFans();")
            check(fans == ["other.csv", "crowds_zara01.ndjson"], "without a model both files' fans are drawn (%s)" % fans)
            d.find_element(By.ID, "fan-0").click()
            fans = d.execute_script("return inspector.drawnFans();")
            check(fans == ["crowds_zara01.ndjson"], "unticking other.csv hides its fan (%s)" % fans)
            check(d.execute_script("return inspector.drawnEdges().length;") == 0, "without a model no edge is drawn")
            check("no model" in d.find_element(By.ID, "model-name").text, "the page says it has no model")
            check(not d.execute_script("return window.__errors;"), "no error in the console without a model")
        finally:
            d.quit()

        # A name with HTML in it is shown as text.
        name = "<img src=x onerror=alert(1)>.txt"
        odd = os.path.join(tmp, name)
        with open(scene) as src, open(odd, "w") as dst:
            dst.writelines(src.readlines()[:400])
        run(binary, "inspect", "--data", odd, "--model", model, "--k", "2", "--out", os.path.join(tmp, "odd"))
        d = browser()
        try:
            d.get("file://" + os.path.join(tmp, "odd", "index.html"))
            wait_ready(d)
            title = d.find_element(By.ID, "scene-name")
            check(title.text == name and not title.find_elements(By.TAG_NAME, "img"),
                  "a scene named with HTML is shown as text")
            check(not d.execute_script("return window.__errors;"), "and nothing in its name ran")
        finally:
            d.quit()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if failures:
        sys.exit("inspect_test: %d checks failed" % len(failures))
    print("inspect_test: all checks passed")


main()
