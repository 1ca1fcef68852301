#!/usr/bin/env python3
"""Prints docs/RESULTS.md's tables of the social share and the collisions from what
scripts/social_share.sh wrote in docs/results/social/ (eval --alone of the shipped models and of
the three seeds of the shipped recipe, the CV baselines, and `effects --json` of every seed).

  scripts/social_share_table.py [FOLDER]     (default docs/results/social)

Missing files are reported and their rows left out; nothing is computed here but means of the
seeds' rows and shares already in the files."""
import json
import os
import sys

SETS = ["eth", "hotel", "univ", "zara1", "zara2"]
SCENARIOS = ["A", "B", "C", "D", "none"]
TYPES = ["static", "linear", "leader-follower", "collision-avoidance", "group", "other"]


def load(folder, name):
    path = os.path.join(folder, name)
    if not os.path.exists(path):
        print(f"(missing: {path})", file=sys.stderr)
        return None
    with open(path) as f:
        return json.load(f)


def rows_by_set(doc):
    return {r["set"]: r for r in doc["sets"]} if doc else {}


def diff_cell(stat):
    lo, hi = stat["ci95"] if stat.get("ci95") else (float("nan"), float("nan"))
    return f"{100 * stat['diff']:+.1f} [{100 * lo:+.1f}, {100 * hi:+.1f}]"


def social_table(folder):
    shipped = rows_by_set(load(folder, "shipped.json"))
    seeds = [rows_by_set(load(folder, f"seed{s}.json")) for s in (1, 2, 3)]
    print("| set | model | ADE/FDE best-of-20, as modelled | alone | alone − modelled, ADE (cm) | K = 1 as modelled | "
          "alone | alone − modelled, ADE (cm) | FDE (cm) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s in SETS:
        # The shipped model is a byte copy of one seed: its row is that seed's, marked.
        for i, rows in enumerate(seeds):
            r = rows.get(s)
            if not r or "alone" not in r:
                continue
            same = s in shipped and shipped[s]["ade_per_pedestrian"] == r["ade_per_pedestrian"]
            name = f"seed {i + 1}" + (" (shipped)" if same else "")
            a = r["alone"]
            print(f"| {s} | {name} | {a['ade_per_pedestrian']['modelled']:.3f} / {a['fde_per_pedestrian']['modelled']:.3f} | "
                  f"{a['ade_per_pedestrian']['alone']:.3f} / {a['fde_per_pedestrian']['alone']:.3f} | "
                  f"{diff_cell(a['ade_per_pedestrian'])} | {a['ade_k1']['modelled']:.3f} / {a['fde_k1']['modelled']:.3f} | "
                  f"{a['ade_k1']['alone']:.3f} / {a['fde_k1']['alone']:.3f} | {diff_cell(a['ade_k1'])} | "
                  f"{diff_cell(a['fde_k1'])} |")


def pct(x):
    return f"{100 * x:.1f}"


def collision_table(folder):
    shipped = rows_by_set(load(folder, "shipped.json"))
    seeds = [rows_by_set(load(folder, f"seed{s}.json")) for s in (1, 2, 3)]
    cv = rows_by_set(load(folder, "cv.json"))
    cvs = rows_by_set(load(folder, "cv-sampled.json"))
    print("| set | truth | shipped | shipped, alone | seeds' mean | CV | sampled CV |")
    print("|---|---|---|---|---|---|---|")

    def both(r, k):
        return f"{pct(r['col1' + k])} / {pct(r['col2' + k])}"

    means = {c: [] for c in ("shipped", "alone", "seeds", "cv", "cvs")}
    for s in SETS:
        r = shipped.get(s)
        if not r:
            continue
        seed_rows = [x[s] for x in seeds if s in x]
        seed_mean = {k: sum(x[k] for x in seed_rows) / len(seed_rows) for k in ("col1", "col2", "col1_k", "col2_k")} \
            if seed_rows else None
        a = r["alone"]["collisions"] if "alone" in r else None
        cells = [f"{pct(r['col_truth'])}",
                 f"{both(r, '')}; {both(r, '_k')}",
                 f"{both(a, '')}; {both(a, '_k')}" if a else "–",
                 f"{both(seed_mean, '')}; {both(seed_mean, '_k')}" if seed_mean else "–",
                 both(cv[s], "") if s in cv else "–",
                 f"{both(cvs[s], '')}; {both(cvs[s], '_k')}" if s in cvs else "–"]
        print(f"| {s} | " + " | ".join(cells) + " |")


def matter_table(folder):
    print("| set | seed | measured edges | own effect (cm) | matter (≥ 5 cm), every measured edge | A | B | C | D | none | "
          "static | linear | leader-follower | collision avoidance | group | other |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s in SETS:
        for seed in (1, 2, 3):
            e = load(folder, f"effects-{s}-s{seed}.json")
            if not e or "own" not in e:
                continue
            own = e["own"]

            def matter(summary):
                d = summary["does_nothing_share"]
                if d["mean"] is None:
                    return "–"
                lo, hi = d.get("ci95", [float("nan")] * 2)
                return f"{100 * (1 - d['mean']):.0f} [{100 * (1 - hi):.0f}, {100 * (1 - lo):.0f}] ({d['n']})"

            scen = [matter(own["by_scenario"][c]) for c in SCENARIOS]
            types = [matter(own["by_interaction"][t]) for t in TYPES]
            fin = own["all"]["final_m"]
            print(f"| {s} | {seed} | {e['edges']} | {100 * fin['mean']:.1f} | {matter(own['all'])} | " + " | ".join(scen) +
                  " | " + " | ".join(types) + " |")


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "docs/results/social"
    print("### The social share (test; ADE and FDE in metres, differences in cm with 95 % intervals)\n")
    social_table(folder)
    print("\n### Collisions (test; Col-I / Col-II in %, the single forecast; then over the 20 samples)\n")
    collision_table(folder)
    print("\n### The edges that matter (test; share of edges whose own effect is at least 5 cm, % with 95 % "
          "intervals and the edge count)\n")
    matter_table(folder)


if __name__ == "__main__":
    main()
