#!/usr/bin/python3
"""Prints docs/MODES.md's tables of issue 23's screen from docs/results/study23/ (written by
scripts/social_study.sh measure): per run accuracy, association, collapse and rate-check; per
setting the seed agreement and the agreement with the reference partition. STUDY=study34
SETTINGS=anchor-agent (for example) reads another study's folder and settings."""
import csv, json, os, sys

# STUDY and SETTINGS as scripts/social_study.sh takes them (default: issue 23's screen).
out = "docs/results/" + os.environ.get("STUDY", "study23")
settings = os.environ.get("SETTINGS", "default shared anchor").split()
set_ = sys.argv[1] if len(sys.argv) > 1 else "zara1"

def load(name):
    p = os.path.join(out, name)
    return json.load(open(p)) if os.path.exists(p) else None

def empty_modes(name, split):
    p = os.path.join(out, f"{name}.{split}-scenario_modes.csv")
    if not os.path.exists(p):
        return "?"
    counts = {}
    for row in csv.DictReader(open(p)):
        counts[row["mode"]] = counts.get(row["mode"], 0) + int(float(row.get("edges", row.get("count", 0)) or 0))
    return sum(1 for c in counts.values() if c == 0)

# The cells every table here shares.
def best_of_20(s):
    return f"{s['ade_per_pedestrian']:.3f}/{s['fde_per_pedestrian']:.3f}"

def v_and_p(assoc):
    return f"{assoc['scenario']['cramers_v']:.3f} ({assoc['scenario']['p_value']:.3f})"

def rate_ratio(rc, dash):
    return f"{rc['own']['ratio']:.2f} ({rc['own']['ratio_lo']:.2f}{dash}{rc['own']['ratio_hi']:.2f})"

def is_reference(name):  # agree names a reference partition "reference (k-means on ..., seed S)"
    return name.startswith("reference")

runs = [f"{set_}-shipped"] + [f"{set_}-{s}-s{i}" for s in settings for i in (1, 2, 3)]
print("| run | val best-of-20 | val K = 1 | test best-of-20 | test K = 1 | V val (p) | V test (p) | labels val / test | rate-check ratio val |")
print("|---|---|---|---|---|---|---|---|---|")
for r in runs:
    v, t = load(f"{r}.val.json"), load(f"{r}.test.json")
    if not v or not t:
        continue
    av, at = load(f"{r}.val-association.json"), load(f"{r}.test-association.json")
    rc = load(f"{r}.val-rate-check.json")
    sv, st = v["sets"][0], t["sets"][0]
    k1 = lambda s: s["single_forecasts"]["mixture-mean"] if "single_forecasts" in s else {"ade": s["ade_k1"], "fde": s["fde_k1"]}
    print(f"| {r} | {best_of_20(sv)} | {k1(sv)['ade']:.3f}/{k1(sv)['fde']:.3f} "
          f"| {best_of_20(st)} | {k1(st)['ade']:.3f}/{k1(st)['fde']:.3f} "
          f"| {v_and_p(av)} | {v_and_p(at)} "
          f"| {', '.join(av['labels'])} / {', '.join(at['labels'])} "
          f"| {rate_ratio(rc, '-')} |" if rc else "| - |")
for split in ("val", "test"):
    ref = load(f"{set_}-reference-s1.{split}-association.json")
    if ref:
        print(f"\nreference partition (k-means seed 1) {split}: V {ref['scenario']['cramers_v']:.3f} (p {ref['scenario']['p_value']:.3f}), labels {ref['labels']}")
for setting in settings + ["shipped-reference"]:
    for split in ("val", "test"):
        a = load(f"agree-{set_}-{setting}-{split}.json")
        if not a:
            continue
        print(f"\nagree {setting} {split}: {a['edges']} edges")
        for p in a["pairs"]:
            def short(n):
                if is_reference(n):
                    return "reference seed " + n.rsplit(" ", 1)[-1].rstrip(")")
                return n.split("/")[-2] if n.endswith("ordered.pt") else os.path.basename(n)
            print(f"  {short(p['a'])} - {short(p['b'])}: ARI {p['ari']:.3f}")

# Per setting, what the bar reads: the mean val ADE over the seeds, the median seed-pair ARI on val,
# and the range of V on val.
print("\n| setting | seeds | mean val ADE | median seed ARI, val | V val range |")
print("|---|---|---|---|---|")
for setting in settings:
    names = [f"{set_}-{setting}-s{i}" for i in (1, 2, 3)]
    vals = [load(f"{n}.val.json") for n in names]
    assocs = [load(f"{n}.val-association.json") for n in names]
    ades = [v["sets"][0]["ade_per_pedestrian"] for v in vals if v]
    if not ades:
        continue
    vs = [a["scenario"]["cramers_v"] for a in assocs if a]
    a = load(f"agree-{set_}-{setting}-val.json")
    aris = sorted(p["ari"] for p in a["pairs"] if not is_reference(p["a"]) and not is_reference(p["b"])) if a else []
    med = f"{aris[len(aris) // 2]:.2f}" if aris else "-"
    print(f"| {setting} | {len(ades)} | {sum(ades) / len(ades):.3f} | {med} | {min(vs):.3f}-{max(vs):.3f} |")

# The five-set table's rows (docs/MODES.md, "The five-set study"): every default and anchor run,
# with its ARI against the reference partition of seed 1 on val.
print("\n| set | run | val best-of-20 | test best-of-20 | V val (p) | V test (p) | rate-check ratio, val | ARI with the reference (val) |")
print("|---|---|---|---|---|---|---|---|")
for setting in ("default", "anchor"):
    a = load(f"agree-{set_}-{setting}-val.json")
    for i in (1, 2, 3):
        r = f"{set_}-{setting}-s{i}"
        v, t = load(f"{r}.val.json"), load(f"{r}.test.json")
        av, at, rc = load(f"{r}.val-association.json"), load(f"{r}.test-association.json"), load(f"{r}.val-rate-check.json")
        if not (v and t and av and at and rc):
            continue
        sv, st = v["sets"][0], t["sets"][0]
        # The run is named by its committed checkpoint (SET-SETTING-sI.pt) or its run folder (/SET-SETTING-sI/).
        ref = [p["ari"] for p in (a["pairs"] if a else [])
               if (f"/{r}.pt" in p["a"] or f"/{r}/" in p["a"]) and p["b"].endswith("seed 1)")]
        print(f"| {set_} | `{setting}` seed {i} | {best_of_20(sv)} | {best_of_20(st)} | {v_and_p(av)} | {v_and_p(at)} "
              f"| {rate_ratio(rc, '–')} | {f'{ref[0]:.2f}' if ref else '-'} |")
