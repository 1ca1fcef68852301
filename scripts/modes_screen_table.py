#!/usr/bin/python3
"""Prints issue 45's screen against its four bars (docs/MODES.md, "Modes that do something"), from what
scripts/modes_screen.sh wrote to docs/results/study45/. Read on val; the test numbers are printed beside,
reported and never chosen on. Per set, each setting's seeds against the shipped recipe's
(cv-rollout-single, seeds 1-3):
  1. the median over seed pairs of ARI >= 0.8, on all edges and on the edges that matter in both runs;
  2. in every seed, a mode besides the null one (reported mode 1) labelled by its effect: avoiding,
     slowing or speeding, and not also "no interaction" (a label by effect too, but of a mode whose mean
     effect is under 5 cm: "no interaction, slowing" does not count);
  3. the share of scenario-A edges that matter (own effect >= 5 cm) and the single forecast's Col-II,
     three-seed means, no worse than the shipped recipe's;
  4. the three-seed mean val ADE, single and best-of-20, at most 0.01 m worse than the shipped recipe's.

    scripts/modes_screen_table.py [SET...]   (default: zara1 hotel; env SETTINGS, default "null null-nce")
"""
import json
import os
import statistics
import sys

ROOT = os.environ.get("MODESCOPE_ROOT", os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
OUT = os.path.join(ROOT, "docs", "results", "study45")
BASE = "cv-rollout-single"
DOING = ("avoiding", "slowing", "speeding")


def load(name):
    path = os.path.join(OUT, name)
    return json.load(open(path)) if os.path.exists(path) else None


def seed_row(set_, setting, seed, split):
    """One run's numbers, or None when it is not measured yet."""
    name = f"{set_}-{setting}-s{seed}"
    ev, eff = load(f"{name}.{split}.json"), load(f"{name}.{split}-effects.json")
    if ev is None or eff is None:
        return None
    s = ev["sets"][0]
    labels = [m["label"] for m in eff["by_mode"]]
    a = eff["own"]["by_scenario"]["A"]["does_nothing_share"]["mean"]
    # The shipped recipe has no null mode: any of its modes counts.
    others = labels if setting == BASE else labels[1:]
    return {"ade": s["ade_per_pedestrian"], "single": s["ade_k1"], "col2": s["col2"], "a_matter": 1 - a,
            "labels": labels, "labelled": any(does_something(l) for l in others)}


def does_something(label):
    parts = label.split(", ")
    return "no interaction" not in parts and any(p in DOING for p in parts)


def agreement(set_, setting, split):
    j = load(f"agree-{set_}-{setting}-{split}.json")
    if j is None:
        return None
    pairs = [p for p in j["pairs"] if "reference" not in p["a"] + p["b"]]
    return (statistics.median(p["ari"] for p in pairs),
            statistics.median(p["edges_that_matter"]["ari"] for p in pairs), len(pairs))


def measured_so_far(set_, setting, split="val"):
    """Before every run is in: the seeds already measured that fail bar 2 (bar 2 asks every seed, so one
    such seed fails it whatever the others give), and the seed pairs already compared (a, b, ARI on all
    edges, on those that matter)."""
    rows = {seed: seed_row(set_, setting, seed, split) for seed in (1, 2, 3)}
    unlabelled = [seed for seed, r in rows.items() if r is not None and not r["labelled"]]
    j = load(f"agree-{set_}-{setting}-{split}.json")
    pairs = [(p["a"], p["b"], p["ari"], p["edges_that_matter"]["ari"]) for p in (j or {"pairs": []})["pairs"]
             if "reference" not in p["a"] + p["b"]]
    return unlabelled, pairs


def mean(rows, key):
    return statistics.mean(r[key] for r in rows)


def verdict(set_, setting, split="val"):
    """The four bars for one setting on one set: (bar -> (passed, text)), or None when a run is missing."""
    rows = [seed_row(set_, setting, s, split) for s in (1, 2, 3)]
    base = [seed_row(set_, BASE, s, split) for s in (1, 2, 3)]
    agree = agreement(set_, setting, split)
    if None in rows or None in base or agree is None:
        return None
    ari_all, ari_matter, _ = agree
    bars = {
        1: (ari_all >= 0.8 and ari_matter >= 0.8, f"median ARI {ari_all:.2f} all, {ari_matter:.2f} on edges that matter"),
        2: (all(r["labelled"] for r in rows), "labels " + "; ".join(" / ".join(r["labels"]) for r in rows)),
        3: (mean(rows, "a_matter") >= mean(base, "a_matter") and mean(rows, "col2") <= mean(base, "col2"),
            f"A edges that matter {100 * mean(rows, 'a_matter'):.1f} % (shipped {100 * mean(base, 'a_matter'):.1f} %), "
            f"Col-II {100 * mean(rows, 'col2'):.2f} % (shipped {100 * mean(base, 'col2'):.2f} %)"),
        4: (mean(rows, "single") <= mean(base, "single") + 0.01 and mean(rows, "ade") <= mean(base, "ade") + 0.01,
            f"ADE single {mean(rows, 'single'):.3f} (shipped {mean(base, 'single'):.3f}), best-of-20 "
            f"{mean(rows, 'ade'):.3f} (shipped {mean(base, 'ade'):.3f})"),
    }
    return bars


def main(sets):
    settings = os.environ.get("SETTINGS", "null null-nce").split()
    print("| set | setting | seed | val ADE best-of-20 / single | test | Col-II single % | A edges that matter % "
          "| labels by effect (mode 1..G) |")
    print("|---|---|---|---|---|---|---|---|")
    for set_ in sets:
        for setting in [BASE] + settings:
            for seed in (1, 2, 3):
                v, t = seed_row(set_, setting, seed, "val"), seed_row(set_, setting, seed, "test")
                if v is None:
                    print(f"| {set_} | {setting} | {seed} | not measured yet | | | | |")
                    continue
                test = f"{t['ade']:.3f} / {t['single']:.3f}" if t else ""
                print(f"| {set_} | {setting} | {seed} | {v['ade']:.3f} / {v['single']:.3f} | {test} | "
                      f"{100 * v['col2']:.2f} | {100 * v['a_matter']:.1f} | {' / '.join(v['labels'])} |")
    print()
    for set_ in sets:
        for setting in settings:
            bars = verdict(set_, setting)
            if bars is None:
                unlabelled, pairs = measured_so_far(set_, setting)
                line = f"- {set_}, {setting}: not every run is measured yet"
                if unlabelled:
                    line += ("; fails bar 2 already: no mode besides the null one labelled by its effect in seed "
                             + ", ".join(str(seed) for seed in unlabelled))
                print(line)
                for a, b, ari, matter in pairs:
                    print(f"  - seeds {os.path.basename(a)} and {os.path.basename(b)}: ARI {ari:.3f} all, "
                          f"{matter:.3f} on edges that matter")
                continue
            passed = [k for k, (ok, _) in bars.items() if ok]
            print(f"- {set_}, {setting}: " + ("passes all four bars" if len(passed) == 4 else
                  "fails bar " + ", ".join(str(k) for k in bars if k not in passed)))
            for k, (ok, text) in bars.items():
                print(f"  - bar {k} {'passed' if ok else 'failed'}: {text}")


if __name__ == "__main__":
    main(sys.argv[1:] or ["zara1", "hotel"])
