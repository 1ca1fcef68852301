#!/usr/bin/python3
"""Prints docs/RESULTS.md's Table 1 row of a recipe over its three seeds: per set, the mean
(min–max) of the per-pedestrian best-of-20 ADE and FDE on test, and the five-set average of the means.

    scripts/seed_mean_row.py [--single] STUDY SETTING [SPLIT]     (SPLIT: test, or val)

--single: the single forecast's (mixture-mean, K = 1) ADE and FDE instead of best-of-20's.

Reads docs/results/STUDY/SET-SETTING-sSEED.SPLIT.json (scripts/social_study.sh measure), for
example `scripts/seed_mean_row.py study33 default` for the pinned default seeds.
"""
import statistics
import sys

from study_results import SETS, best_of_k, measured, single_forecast


def main():
    args = sys.argv[1:]
    single = "--single" in args
    args = [a for a in args if a != "--single"]
    if len(args) not in (2, 3):
        sys.exit("usage: scripts/seed_mean_row.py [--single] STUDY SETTING [SPLIT]")
    study, setting = args[0], args[1]
    split = args[2] if len(args) == 3 else "test"
    cells, ades, fdes = [], [], []
    for set_ in SETS:
        rows = []
        for seed in (1, 2, 3):
            s = measured(study, f"{set_}-{setting}-s{seed}", split)
            if not s:
                sys.exit(f"seed_mean_row: docs/results/{study}/{set_}-{setting}-s{seed}.{split}.json: not measured "
                         f"(scripts/social_study.sh measure {set_})")
            rows.append(single_forecast(s) if single else best_of_k(s))
        a, f = [r[0] for r in rows], [r[1] for r in rows]
        ades.append(statistics.mean(a))
        fdes.append(statistics.mean(f))
        cells.append(f"{ades[-1]:.3f} ({min(a):.3f}–{max(a):.3f}) / {fdes[-1]:.3f} ({min(f):.3f}–{max(f):.3f})")
    what = "single forecast" if single else "best-of-20"
    print(f"| {setting}, {what}, 3 seeds, mean (min–max), {split} | " + " | ".join(cells) +
          f" | {statistics.mean(ades):.3f}/{statistics.mean(fdes):.3f} |")


if __name__ == "__main__":
    main()
