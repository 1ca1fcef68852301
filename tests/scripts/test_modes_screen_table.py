"""scripts/modes_screen_table.py's four bars of issue 45's screen, on made-up measurements."""
import importlib.util
import json
import os

SCRIPTS = os.path.join(os.path.dirname(__file__), "..", "..", "scripts")


def load(out):
    spec = importlib.util.spec_from_file_location("modes_screen_table", os.path.join(SCRIPTS, "modes_screen_table.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.OUT = out
    return module


def write_run(out, name, ade, single, col2, a_nothing, labels, split="val"):
    json.dump({"sets": [{"ade_per_pedestrian": ade, "ade_k1": single, "col2": col2}]},
              open(os.path.join(out, f"{name}.{split}.json"), "w"))
    json.dump({"by_mode": [{"label": l} for l in labels],
               "own": {"by_scenario": {"A": {"does_nothing_share": {"mean": a_nothing}}}}},
              open(os.path.join(out, f"{name}.{split}-effects.json"), "w"))


def write_agree(out, set_, setting, aris, matter_aris, split="val"):
    pairs = [{"a": f"s{k}", "b": f"s{k + 1}", "ari": a, "edges_that_matter": {"ari": m}}
             for k, (a, m) in enumerate(zip(aris, matter_aris))]
    pairs.append({"a": "s1", "b": "reference (k-means ...)", "ari": 0.0, "edges_that_matter": {"ari": 0.0}})
    json.dump({"pairs": pairs}, open(os.path.join(out, f"agree-{set_}-{setting}-{split}.json"), "w"))


def test_a_setting_passes_only_where_every_bar_holds(tmp_path):
    out = str(tmp_path)
    for seed in (1, 2, 3):
        write_run(out, f"zara1-cv-rollout-single-s{seed}", 0.30, 0.45, 0.060, 0.80, ["unlabelled"] * 3)
        # Passes: stable, a labelled mode besides the null one, more A edges matter, fewer collisions, ADE within 0.01.
        write_run(out, f"zara1-good-s{seed}", 0.305, 0.455, 0.050, 0.60, ["no interaction", "unlabelled", "avoiding"])
        # Fails 2 (only the null mode is labelled "avoiding", in seed 3) and 4 (single ADE 0.02 worse).
        # (seed 2's "no interaction, slowing" is a mode that does nothing: it does not count either)
        labels = (["avoiding", "unlabelled", "unlabelled"] if seed == 3 else
                  ["no interaction", "no interaction, slowing", "slowing"] if seed == 2 else
                  ["no interaction", "slowing", "unlabelled"])
        write_run(out, f"zara1-bad-s{seed}", 0.30, 0.47, 0.050, 0.60, labels)
    write_agree(out, "zara1", "cv-rollout-single", [0.6, 0.6, 0.6], [0.3, 0.3, 0.3])
    write_agree(out, "zara1", "good", [0.85, 0.9, 0.7], [0.82, 0.81, 0.95])
    write_agree(out, "zara1", "bad", [0.85, 0.9, 0.7], [0.5, 0.81, 0.95])  # median 0.81: bar 1 holds
    m = load(out)
    good = m.verdict("zara1", "good")
    assert all(ok for ok, _ in good.values())
    bad = m.verdict("zara1", "bad")
    assert [k for k, (ok, _) in bad.items() if not ok] == [2, 4]
    assert "ADE single 0.470 (shipped 0.450)" in bad[4][1]
    assert m.does_something("slowing") and m.does_something("avoiding, slowing")
    assert not m.does_something("no interaction, slowing") and not m.does_something("unlabelled")
    # Bar 1 on the edges that matter alone: a median of 0.79 fails.
    write_agree(out, "zara1", "bad", [0.85, 0.9, 0.7], [0.5, 0.79, 0.95])
    assert not m.verdict("zara1", "bad")[1][0]
    # Bar 3: one collision more than the shipped recipe fails.
    for seed in (1, 2, 3):
        write_run(out, f"zara1-good-s{seed}", 0.305, 0.455, 0.061, 0.60, ["no interaction", "unlabelled", "avoiding"])
    assert not m.verdict("zara1", "good")[3][0]
    # A run not measured yet: no verdict, but a seed without a labelled mode fails bar 2 already.
    os.remove(os.path.join(out, "zara1-good-s2.val.json"))
    assert m.verdict("zara1", "good") is None
    assert m.measured_so_far("zara1", "good")[0] == []
    os.remove(os.path.join(out, "zara1-bad-s1.val.json"))
    unlabelled, pairs = m.measured_so_far("zara1", "bad")
    assert unlabelled == [3]  # seed 3: only the null mode is labelled
    assert [p[:2] for p in pairs] == [("s0", "s1"), ("s1", "s2"), ("s2", "s3")]  # the reference left out
