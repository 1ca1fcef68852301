#!/usr/bin/python3
"""Prints docs/RESULTS.md's table of issue 35's screen ("Forecasts worth drawing"): per set, the
pinned default seeds (docs/results/study33/) and each screened setting's seeds
(docs/results/study35/), best-of-20 and the single forecast (mixture-mean) on val and test,
beside constant velocity and sampled constant velocity (`modescope eval --baseline`, run here).

    scripts/forecast_study_table.py [SET...]   (default: hotel zara1)

After the table it prints issue 35's verdict for SETTING (default cv-rollout-single, env SETTING),
read on val as three-seed means: per set, the single forecast against constant velocity and
best-of-20 against sampled constant velocity; over the sets, best-of-20's average against the
default recipe's (the bar: not worse by more than 0.01 m). The test targets are printed beside,
reported and not chosen on.
"""
import json
import os
import statistics
import subprocess
import sys

from study_results import SETS, best_of_k, measured, single_forecast

BIN = os.environ.get("MODESCOPE", "build/viewer/modescope")


def row_of(study, name, split):
    s = measured(study, name, split)
    return best_of_k(s) + single_forecast(s) if s else None


def baseline(name, set_, split):
    out = subprocess.run([BIN, "eval", "--baseline", name, "--set", set_, "--split", split, "--json"],
                         capture_output=True, text=True, check=True).stdout
    return best_of_k(json.loads(out)["sets"][0])


def cell(a, b):
    return f"{a:.3f}/{b:.3f}"


def seed_means(study, setting, set_):
    """The three-seed mean of (val row, test row), or None unless all three seeds are measured."""
    rows = []
    for seed in (1, 2, 3):
        name = f"{set_}-{setting}-s{seed}"
        val, test = row_of(study, name, "val"), row_of(study, name, "test")
        if not (val and test):
            return None
        rows.append((val, test))
    return [[statistics.mean(r[i][j] for r in rows) for j in range(4)] for i in (0, 1)]


def verdict(sets, setting, baselines):
    """Issue 35's bars on val, per set and over the sets; the paper's targets on test."""
    print()
    print(f"Verdict for {setting}, three-seed means (val decides; test reported):")
    print()
    print("| set | val single / CV | val best-of-20 / sampled CV | val best-of-20, default | test single / CV | test best-of-20 / sampled CV |")
    print("|---|---|---|---|---|---|")
    passed, missing, new_b20, old_b20, test_single, test_b20 = True, False, [], [], [], []
    everything = set(sets) >= set(SETS)
    for set_ in sets:
        new, old = seed_means("study35", setting, set_), seed_means("study33", "default", set_)
        if not new or not old:
            print(f"| {set_} | not all three seeds of {setting} and default are measured | | | | |")
            missing = True
            continue
        cv_val, cv_test, cvs_val, cvs_test = baselines[set_]
        single_ok, b20_ok = new[0][2] < cv_val[0], new[0][0] < cvs_val[0]
        passed = passed and single_ok and b20_ok
        mark = lambda ok: "ahead" if ok else "**behind**"
        print(f"| {set_} | {new[0][2]:.3f} / {cv_val[0]:.3f} {mark(single_ok)} | {new[0][0]:.3f} / {cvs_val[0]:.3f} {mark(b20_ok)} | "
              f"{old[0][0]:.3f} | {new[1][2]:.3f} / {cv_test[0]:.3f} | {new[1][0]:.3f} / {cvs_test[0]:.3f} |")
        new_b20.append(new[0][0]); old_b20.append(old[0][0])
        test_single.append((new[1][2], new[1][3])); test_b20.append((new[1][0], new[1][1]))
    print()  # the lines below are not table rows
    if len(new_b20) == len(sets):
        a_new, a_old = statistics.mean(new_b20), statistics.mean(old_b20)
        avg_ok = a_new <= a_old + 0.01
        # The bar is on the five-set average: a subset's average is shown, and decides nothing.
        bar = "the 0.01 m bar" if everything else "the bar is on all five sets"
        print(f"best-of-20 on val, average over {len(sets)} sets: {a_new:.3f} against the default's {a_old:.3f} "
              f"({'not worse' if avg_ok else 'worse'} by more than 0.01 m; {bar})")
        passed = passed and (avg_ok or not everything)
        ts = [statistics.mean(t[i] for t in test_single) for i in (0, 1)]
        tb = [statistics.mean(t[i] for t in test_b20) for i in (0, 1)]
        print(f"test, average over {len(sets)} sets: single {ts[0]:.3f}/{ts[1]:.3f} (Model-V2 0.46/1.10), "
              f"best-of-20 {tb[0]:.3f}/{tb[1]:.3f} (Model-V1 0.33/0.67)")
    if not passed:  # one missed bar decides, measured or not the rest
        print("verdict: a bar is missed on val: do not ship")
    elif missing or not everything:
        print(f"verdict: every bar is met on val so far ({', '.join(sets)}); the verdict needs all five sets")
    else:
        print("verdict: every bar is met on val: ship")


def main():
    sets = sys.argv[1:] or ["hotel", "zara1"]
    baselines = {}
    print("| set | setting | seeds | val best-of-20 | val single | test best-of-20 | test single |")
    print("|---|---|---|---|---|---|---|")
    for set_ in sets:
        for study, setting in (("study33", "default"), ("study35", "cv"), ("study35", "cv-rollout"),
                               ("study35", "cv-rollout-single")):
            rows = {}
            for seed in (1, 2, 3):
                name = f"{set_}-{setting}-s{seed}"
                val = row_of(study, name, "val")
                test = row_of(study, name, "test")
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
        baselines[set_] = (cv_val, cv_test, cvs_val, cvs_test)
        print(f"| {set_} | constant velocity | | | {cell(*cv_val)} | | {cell(*cv_test)} |")
        print(f"| {set_} | sampled CV (σ 25°, K 20) | | {cell(*cvs_val)} | | {cell(*cvs_test)} | |")
    verdict(sets, os.environ.get("SETTING", "cv-rollout-single"), baselines)


if __name__ == "__main__":
    main()
