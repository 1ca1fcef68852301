#!/usr/bin/python3
"""Prints docs/RESULTS.md's table of issue 33's machine effect against the seed's: the default
recipe's seeds 1-3 on every set as issue 23's study binary trained them on its machine's own
kernels (docs/results/study23/) and as the frozen binaries of issue 33 trained them on the
portable path (docs/results/study33/). Per pedestrian best-of-20 ADE, calibrated, on val and test.

    scripts/machine_vs_seed.py

"path effect" is the largest change of one seed between the two paths; "seed range" is the
spread of the three seeds on one path (max - min); "mean" is each path's three-seed mean, the number
the earlier verdicts compared (docs/MODES.md).
"""
from study_results import SETS, measured


def ade(study, set_, seed, split):
    row = measured(study, f"{set_}-default-s{seed}", split)
    return row and row["ade_per_pedestrian"]


def cells(values):
    return " ".join("—" if v is None else f"{v:.3f}" for v in values)


def spread(values):
    known = [v for v in values if v is not None]
    return f"{max(known) - min(known):.3f}" if len(known) >= 2 else "—"


def mean(values):
    return "—" if None in values else f"{sum(values) / len(values):.3f}"


def main():
    print("| set | split | seeds 1, 2, 3: study binary | seeds 1, 2, 3: portable path | path effect (largest) | "
          "seed range: study, portable | mean: study, portable |")
    print("|---|---|---|---|---|---|---|")
    for set_ in SETS:
        for split in ("val", "test"):
            old = [ade("study23", set_, s, split) for s in (1, 2, 3)]
            new = [ade("study33", set_, s, split) for s in (1, 2, 3)]
            moves = [abs(a - b) for a, b in zip(old, new) if a is not None and b is not None]
            moved = f"{max(moves):.3f}" if moves else "—"
            print(f"| {set_} | {split} | {cells(old)} | {cells(new)} | {moved} | {spread(old)}, {spread(new)} | "
                  f"{mean(old)}, {mean(new)} |")


if __name__ == "__main__":
    main()
