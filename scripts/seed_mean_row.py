#!/usr/bin/python3
"""Prints docs/RESULTS.md's Table 1 row of a recipe over its three seeds: per set, the mean
(min–max) of the per-pedestrian best-of-20 ADE and FDE on test, and the five-set average of the means.

    scripts/seed_mean_row.py STUDY SETTING [SPLIT]     (SPLIT: test, or val)

Reads docs/results/STUDY/SET-SETTING-sSEED.SPLIT.json (scripts/social_study.sh measure), for
example `scripts/seed_mean_row.py study33 default` for the pinned default seeds.
"""
import statistics
import sys

from study_results import SETS, measured


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit("usage: scripts/seed_mean_row.py STUDY SETTING [SPLIT]")
    study, setting = sys.argv[1], sys.argv[2]
    split = sys.argv[3] if len(sys.argv) == 4 else "test"
    cells, ades, fdes = [], [], []
    for set_ in SETS:
        rows = []
        for seed in (1, 2, 3):
            s = measured(study, f"{set_}-{setting}-s{seed}", split)
            if not s:
                sys.exit(f"seed_mean_row: docs/results/{study}/{set_}-{setting}-s{seed}.{split}.json: not measured "
                         f"(scripts/social_study.sh measure {set_})")
            rows.append((s["ade_per_pedestrian"], s["fde_per_pedestrian"]))
        a, f = [r[0] for r in rows], [r[1] for r in rows]
        ades.append(statistics.mean(a))
        fdes.append(statistics.mean(f))
        cells.append(f"{ades[-1]:.3f} ({min(a):.3f}–{max(a):.3f}) / {fdes[-1]:.3f} ({min(f):.3f}–{max(f):.3f})")
    print(f"| {setting}, 3 seeds, mean (min–max), {split} | " + " | ".join(cells) +
          f" | {statistics.mean(ades):.3f}/{statistics.mean(fdes):.3f} |")


if __name__ == "__main__":
    main()
