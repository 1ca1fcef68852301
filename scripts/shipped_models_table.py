#!/usr/bin/python3
"""Prints docs/RESULTS.md's table "The shipped models": per set, what made assets/models/SET-v1.pt
(seed and recipe from its training log's recorded command), its best val epoch and the val errors
there, the σ scale calibrate chose on val, and its test errors.

    scripts/shipped_models_table.py

Reads assets/models/SET-v1.train.log, docs/results/calibrate-SET.json and docs/results/v1.json
(all three written by scripts/results.sh from the shipped models).
"""
import csv
import json
import re
import sys

from study_results import SETS


def training_log(set_):
    """The recorded training command and the epoch rows of a shipped model's log."""
    path = f"assets/models/{set_}-v1.train.log"
    command = None
    with open(path) as f:
        lines = f.read().splitlines()
    for line in lines:
        if line.startswith("# provenance: "):
            command = json.loads(line[len("# provenance: "):])["command"]
    body = [line for line in lines if not line.startswith("#")]
    rows = list(csv.DictReader(body))
    if not command or not rows:
        sys.exit(f"shipped_models_table: {path}: no provenance line or no epochs")
    return command, rows


def recipe(command):
    """The seed, and the options beside the five every shipped model has (set, epochs, seed, rotate, out)."""
    seed = re.search(r"--seed (\d+)", command).group(1)
    flags = re.sub(r"modescope train|--set \S+|--epochs \S+|--seed \S+|--rotate|--out \S+|--resume", "", command)
    return seed, " ".join(flags.split()) or "default"


def main():
    tests = {s["set"]: s for s in json.load(open("docs/results/v1.json"))["sets"]}
    print("| set | made by | epochs run | best val epoch | val best-of-20 there (σ as learned) | val single there "
          "| σ scale chosen | val best-of-20 at it | test per ped. | test joint | test K = 1 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for set_ in SETS:
        command, rows = training_log(set_)
        seed, flags = recipe(command)
        best = [r for r in rows if r["best"] == "1"][-1]  # the epoch the checkpoint keeps: its last best
        single = (f"{float(best['val_single_ade']):.3f}/{float(best['val_single_fde']):.3f}"
                  if best.get("val_single_ade") else "")
        cal = json.load(open(f"docs/results/calibrate-{set_}.json"))
        chosen = [t for t in cal["trials"] if t["sigma_scale"] == cal["chosen_sigma_scale"]][0]
        t = tests[set_]
        print(f"| {set_} | seed {seed}, `{flags}` | {rows[-1]['epoch']} | {best['epoch']} "
              f"| {float(best['val_ade']):.3f}/{float(best['val_fde']):.3f} | {single} "
              f"| {cal['chosen_sigma_scale']:g} "
              f"| {chosen['ade_per_pedestrian']:.3f}/{chosen['fde_per_pedestrian']:.3f} "
              f"| {t['ade_per_pedestrian']:.3f}/{t['fde_per_pedestrian']:.3f} "
              f"| {t['ade_joint']:.3f}/{t['fde_joint']:.3f} | {t['ade_k1']:.3f}/{t['fde_k1']:.3f} |")


if __name__ == "__main__":
    main()
