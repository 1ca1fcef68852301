#!/usr/bin/python3
"""Prints docs/RESULTS.md's table of issue 35's screen ("Forecasts worth drawing"): per set, the
pinned default seeds (docs/results/study33/) and each screened setting's seeds
(docs/results/study35/), best-of-20 and the single forecast (mixture-mean) on val and test,
beside constant velocity and sampled constant velocity (`modescope eval --baseline`, run here).

    scripts/forecast_study_table.py [SET...]   (default: hotel zara1)
"""
import json
import os
import statistics
import subprocess
import sys

BIN = os.environ.get("MODESCOPE", "build/viewer/modescope")


def row_of(path):
    if not os.path.exists(path):
        return None
    s = json.load(open(path))["sets"][0]
    return s["ade_per_pedestrian"], s["fde_per_pedestrian"], s["single_forecasts"]["mixture-mean"]["ade"], \
        s["single_forecasts"]["mixture-mean"]["fde"]


def baseline(name, set_, split):
    out = subprocess.run([BIN, "eval", "--baseline", name, "--set", set_, "--split", split, "--json"],
                         capture_output=True, text=True, check=True).stdout
    s = json.loads(out)["sets"][0]
    return s["ade_per_pedestrian"], s["fde_per_pedestrian"]


def cell(a, b):
    return f"{a:.3f}/{b:.3f}"


def main():
    sets = sys.argv[1:] or ["hotel", "zara1"]
    print("| set | setting | seeds | val best-of-20 | val single | test best-of-20 | test single |")
    print("|---|---|---|---|---|---|---|")
    for set_ in sets:
        for study, setting in (("study33", "default"), ("study35", "cv"), ("study35", "cv-rollout"),
                               ("study35", "cv-rollout-single")):
            rows = {}
            for seed in (1, 2, 3):
                name = f"{set_}-{setting}-s{seed}"
                val = row_of(f"docs/results/{study}/{name}.val.json")
                test = row_of(f"docs/results/{study}/{name}.test.json")
                if val and test:
                    rows[seed] = (val, test)
            for seed, (val, test) in rows.items():
                print(f"| {set_} | {setting} | s{seed} | {cell(val[0], val[1])} | {cell(val[2], val[3])} | "
                      f"{cell(test[0], test[1])} | {cell(test[2], test[3])} |")
            if len(rows) >= 2:
                mean = [statistics.mean(r[i][j] for r in rows.values()) for i in (0, 1) for j in range(4)]
                print(f"| {set_} | {setting} | mean of {len(rows)} | **{cell(mean[0], mean[1])}** | **{cell(mean[2], mean[3])}** | "
                      f"{cell(mean[4], mean[5])} | {cell(mean[6], mean[7])} |")
        cv_val, cv_test = baseline("cv", set_, "val"), baseline("cv", set_, "test")
        cvs_val, cvs_test = baseline("cv-sampled", set_, "val"), baseline("cv-sampled", set_, "test")
        print(f"| {set_} | constant velocity | | | {cell(*cv_val)} | | {cell(*cv_test)} |")
        print(f"| {set_} | sampled CV (σ 25°, K 20) | | {cell(*cvs_val)} | | {cell(*cvs_test)} | |")


if __name__ == "__main__":
    main()
