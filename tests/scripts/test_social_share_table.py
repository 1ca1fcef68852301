"""scripts/social_share_table.py, which prints RESULTS' social-share, collision and edges-that-matter
tables, on made-up measurements: the shipped seed is marked, differences are in cm with their
intervals, and a share that matters is one minus the share that does nothing, its interval flipped."""
import importlib.util
import json
import os

SCRIPTS = os.path.join(os.path.dirname(__file__), "..", "..", "scripts")


def load():
    spec = importlib.util.spec_from_file_location("social_share_table", os.path.join(SCRIPTS, "social_share_table.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def stat(modelled, alone, lo, hi):
    return {"modelled": modelled, "alone": alone, "diff": alone - modelled, "ci95": [lo, hi]}


def row(set_, ade):
    col = {"col1": 0.04, "col2": 0.06, "col1_k": 0.08, "col2_k": 0.07}
    return dict(col, set=set_, ade_per_pedestrian=ade, col_truth=0.001,
                alone={"ade_per_pedestrian": stat(ade, ade + 0.002, -0.001, 0.004),
                       "fde_per_pedestrian": stat(2 * ade, 2 * ade, 0, 0),
                       "ade_k1": stat(0.4, 0.41, 0.005, 0.015), "fde_k1": stat(0.9, 0.9, 0, 0),
                       "collisions": col})


def test_tables(tmp_path, capsys):
    for seed, ade in ((1, 0.30), (2, 0.25), (3, 0.28)):
        json.dump({"sets": [row("zara1", ade)]}, open(tmp_path / f"seed{seed}.json", "w"))
    json.dump({"sets": [row("zara1", 0.25)]}, open(tmp_path / "shipped.json", "w"))
    share = lambda mean, lo, hi, n: {"does_nothing_share": {"mean": mean, "ci95": [lo, hi], "n": n}, "final_m": {"mean": 0.016}}
    effects = {"edges": 100, "own": {"all": share(0.92, 0.91, 0.94, 100),
                                     "by_scenario": {c: share(0.5, 0.4, 0.6, 10) for c in ("A", "B", "C", "D", "none")},
                                     "by_interaction": {t: share(1.0, 1.0, 1.0, 5) for t in load().TYPES}}}
    json.dump(effects, open(tmp_path / "effects-zara1-s2.json", "w"))
    table = load()
    table.social_table(str(tmp_path))
    out = capsys.readouterr().out
    assert "| zara1 | seed 2 (shipped) |" in out and "| zara1 | seed 1 |" in out
    assert "+0.2 [-0.1, +0.4]" in out  # best-of-20 ADE, cm
    assert "+1.0 [+0.5, +1.5]" in out  # K = 1
    table.matter_table(str(tmp_path))
    out = capsys.readouterr().out
    assert "| zara1 | 2 | 100 | 1.6 | 8 [6, 9] (100) |" in out
    assert "0 [0, 0] (5)" in out
