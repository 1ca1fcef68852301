#!/usr/bin/python3
"""Ships a recipe: for each set, the seed of STUDY's SETTING with the best calibrated val ADE
(best-of-20, per pedestrian: the rule of docs/RESULTS.md, "Seeds"; test is never read), copied byte
for byte to assets/models/SET-v1.pt with its training log beside it.

    scripts/ship_best_seed.py STUDY SETTING [SET...]      (default: all five sets)
    scripts/ship_best_seed.py -n STUDY SETTING [SET...]   only print the choice

Reads docs/results/STUDY/SET-SETTING-sSEED.val.json (scripts/social_study.sh measure) and copies
assets/models/study/SET-SETTING-sSEED.{pt,train.log}. Refuses a set whose three seeds are not all
measured. Afterwards: re-bless the goldens that read the shipped zara1 model
(scripts/bless_goldens.sh) and rerun docs/RESULTS.md's Table 1 commands.
"""
import os
import shutil
import sys

from study_results import SETS, measured


def val_ade(study, name):
    row = measured(study, name, "val")
    if not row:
        sys.exit(f"ship_best_seed: docs/results/{study}/{name}.val.json: not measured (scripts/social_study.sh measure)")
    return row["ade_per_pedestrian"]


def main():
    args = sys.argv[1:]
    dry = bool(args) and args[0] == "-n"
    args = args[1:] if dry else args
    if len(args) < 2:
        sys.exit("usage: scripts/ship_best_seed.py [-n] STUDY SETTING [SET...]")
    study, setting, sets = args[0], args[1], args[2:] or list(SETS)
    for set_ in sets:
        if set_ not in SETS:
            sys.exit(f"ship_best_seed: {set_}: not a set ({', '.join(SETS)})")
        ades = {seed: val_ade(study, f"{set_}-{setting}-s{seed}") for seed in (1, 2, 3)}
        best = min(ades, key=lambda seed: (ades[seed], seed))  # a tie goes to the lower seed
        source = f"assets/models/study/{set_}-{setting}-s{best}"
        seen = ", ".join(f"s{seed} {ade:.3f}" for seed, ade in ades.items())
        print(f"{set_}: seed {best} (val ADE {seen}) -> assets/models/{set_}-v1.pt")
        if dry:
            continue
        for ext in (".pt", ".train.log"):
            # A temporary name and a rename: an interrupted copy leaves the shipped file as it was.
            target = f"assets/models/{set_}-v1{ext}"
            shutil.copyfile(source + ext, target + ".tmp")
            os.replace(target + ".tmp", target)


if __name__ == "__main__":
    main()
