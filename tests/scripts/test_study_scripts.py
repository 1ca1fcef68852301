"""The study scripts that decide what ships (scripts/forecast_study_table.py's verdict,
scripts/ship_best_seed.py's choice) and print what RESULTS reports of it (seed_mean_row.py,
shipped_models_table.py), on made-up measurements in a temporary tree."""
import importlib.util
import json
import os
import subprocess
import sys

import pytest

SCRIPTS = os.path.join(os.path.dirname(__file__), "..", "..", "scripts")
sys.path.insert(0, SCRIPTS)  # the scripts import their shared study_results
SETS = ("eth", "hotel", "univ", "zara1", "zara2")


def load(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(SCRIPTS, name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def write_eval(root, study, name, split, ade, single):
    """One `eval --json` file as scripts/social_study.sh measure writes it (only the fields read)."""
    path = os.path.join(root, "docs", "results", study, f"{name}.{split}.json")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    row = {"ade_per_pedestrian": ade, "fde_per_pedestrian": 2 * ade,
           "single_forecasts": {"mixture-mean": {"ade": single, "fde": 2 * single}}}
    json.dump({"sets": [row]}, open(path, "w"))


def study_tree(root, new_single=0.40, new_b20=0.30, old_b20=0.30):
    """Three seeds of the default (study33) and of cv-rollout-single (study35) on every set."""
    for set_ in SETS:
        for seed, jitter in ((1, 0.0), (2, 0.01), (3, -0.01)):
            for split in ("val", "test"):
                write_eval(root, "study33", f"{set_}-default-s{seed}", split, old_b20 + jitter, 0.6)
                write_eval(root, "study35", f"{set_}-cv-rollout-single-s{seed}", split, new_b20 + jitter, new_single)
    # CV 0.45 and sampled CV 0.33 on val and test (ADE, FDE), as main() would measure them.
    return {s: ((0.45, 0.9), (0.45, 0.9), (0.33, 0.7), (0.33, 0.7)) for s in SETS}


def verdict(root, sets, baselines, capsys, monkeypatch):
    monkeypatch.chdir(root)
    load("forecast_study_table").verdict(list(sets), "cv-rollout-single", baselines)
    return capsys.readouterr().out.strip().splitlines()[-1]


def test_ships_when_every_set_passes_on_val(tmp_path, capsys, monkeypatch):
    baselines = study_tree(tmp_path)
    assert verdict(tmp_path, SETS, baselines, capsys, monkeypatch) == "verdict: every bar is met on val: ship"


def test_needs_all_five_sets(tmp_path, capsys, monkeypatch):
    baselines = study_tree(tmp_path)
    assert "needs all five sets" in verdict(tmp_path, ("hotel", "zara1", "eth"), baselines, capsys, monkeypatch)


def test_one_set_behind_constant_velocity_stops_it(tmp_path, capsys, monkeypatch):
    baselines = study_tree(tmp_path)
    for seed in (1, 2, 3):  # univ's single forecast behind CV's 0.45
        write_eval(tmp_path, "study35", f"univ-cv-rollout-single-s{seed}", "val", 0.30, 0.46)
    assert verdict(tmp_path, SETS, baselines, capsys, monkeypatch) == "verdict: a bar is missed on val: do not ship"


def test_best_of_20_worse_than_the_default_by_more_than_a_centimetre_stops_it(tmp_path, capsys, monkeypatch):
    # 0.02 m worse than the default on average, still ahead of sampled CV (0.33) and CV.
    baselines = study_tree(tmp_path, new_b20=0.30, old_b20=0.28)
    assert verdict(tmp_path, SETS, baselines, capsys, monkeypatch) == "verdict: a bar is missed on val: do not ship"
    baselines = study_tree(tmp_path, new_b20=0.30, old_b20=0.295)  # 0.005 m: within the bar
    assert verdict(tmp_path, SETS, baselines, capsys, monkeypatch) == "verdict: every bar is met on val: ship"


def test_a_subsets_average_decides_nothing(tmp_path, capsys, monkeypatch):
    # One set 0.02 m behind the default: the bar is on the five-set average, not on one set's.
    baselines = study_tree(tmp_path, new_b20=0.30, old_b20=0.28)
    assert "needs all five sets" in verdict(tmp_path, ("zara2",), baselines, capsys, monkeypatch)


def test_a_missing_seed_gives_no_verdict(tmp_path, capsys, monkeypatch):
    baselines = study_tree(tmp_path)
    os.remove(tmp_path / "docs/results/study35/zara2-cv-rollout-single-s3.val.json")
    assert "needs all five sets" in verdict(tmp_path, SETS, baselines, capsys, monkeypatch)


def ship(root, *args):
    return subprocess.run([sys.executable, os.path.join(SCRIPTS, "ship_best_seed.py"), *args], cwd=root,
                          capture_output=True, text=True)


def checkpoints(root, set_):
    os.makedirs(root / "assets/models/study", exist_ok=True)
    for seed in (1, 2, 3):
        (root / f"assets/models/study/{set_}-recipe-s{seed}.pt").write_bytes(bytes([seed]) * 100)
        (root / f"assets/models/study/{set_}-recipe-s{seed}.train.log").write_text(f"seed {seed}\n")


def test_ship_copies_the_best_val_seed_byte_for_byte(tmp_path):
    checkpoints(tmp_path, "zara1")
    for seed, ade in ((1, 0.31), (2, 0.29), (3, 0.30)):
        write_eval(tmp_path, "st", f"zara1-recipe-s{seed}", "val", ade, 0.4)
        write_eval(tmp_path, "st", f"zara1-recipe-s{seed}", "test", 0.5 - ade, 0.4)  # test would pick s1: not read
    r = ship(tmp_path, "-n", "st", "recipe", "zara1")
    assert r.returncode == 0 and "zara1: seed 2" in r.stdout
    assert not (tmp_path / "assets/models/zara1-v1.pt").exists()  # -n copies nothing
    r = ship(tmp_path, "st", "recipe", "zara1")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "assets/models/zara1-v1.pt").read_bytes() == bytes([2]) * 100
    assert (tmp_path / "assets/models/zara1-v1.train.log").read_text() == "seed 2\n"


def test_ship_refuses_an_unmeasured_seed_and_leaves_the_model(tmp_path):
    checkpoints(tmp_path, "hotel")
    (tmp_path / "assets/models/hotel-v1.pt").write_bytes(b"shipped")
    write_eval(tmp_path, "st", "hotel-recipe-s1", "val", 0.3, 0.4)
    r = ship(tmp_path, "st", "recipe", "hotel")
    assert r.returncode != 0
    assert "hotel-recipe-s2.val.json: not measured" in r.stderr
    assert (tmp_path / "assets/models/hotel-v1.pt").read_bytes() == b"shipped"
    assert ship(tmp_path, "st", "recipe", "nowhere").returncode != 0


def seed_mean_row(root, *args):
    r = subprocess.run([sys.executable, os.path.join(SCRIPTS, "seed_mean_row.py"), *args], cwd=root,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout.strip()


def test_seed_mean_row_is_the_mean_and_range_of_three_seeds(tmp_path):
    study_tree(tmp_path, new_single=0.40, new_b20=0.30)  # seeds at 0.30, 0.31, 0.29 (FDE twice)
    cells = seed_mean_row(tmp_path, "study35", "cv-rollout-single").split(" | ")
    assert cells[1] == "0.300 (0.290–0.310) / 0.600 (0.580–0.620)"  # eth: mean (min–max) of the seeds
    assert cells[-1] == "0.300/0.600 |"                              # the five-set average of the means
    single = seed_mean_row(tmp_path, "--single", "study35", "cv-rollout-single", "val").split(" | ")
    assert "single forecast" in single[0] and single[1] == "0.400 (0.400–0.400) / 0.800 (0.800–0.800)"


def test_shipped_models_table_reads_the_kept_epoch_scale_and_test_row(tmp_path):
    """Per set: the seed and flags from the log's recorded command, the epoch the checkpoint kept (its
    last best), the chosen scale's val row, and the test row of v1.json."""
    os.makedirs(tmp_path / "assets/models")
    os.makedirs(tmp_path / "docs/results")
    sets = []
    for i, set_ in enumerate(SETS):
        command = f"modescope train --set {set_} --epochs 3 --seed {i + 1} --rotate --offset-base cv --out runs/x/{set_}"
        log = ("# provenance: " + json.dumps({"command": command}) + "\n"
               "epoch,mdn,social,grad_norm,val_ade,val_fde,seconds,best,val_single_ade,val_single_fde\n"
               "1,0,0,0,0.50,1.00,1,1,0.60,1.20\n"
               "2,0,0,0,0.40,0.80,1,1,0.45,0.90\n"   # kept: the last row marked best
               "3,0,0,0,0.30,0.60,1,0,0.70,1.40\n")
        (tmp_path / f"assets/models/{set_}-v1.train.log").write_text(log)
        trials = [{"sigma_scale": sc, "ade_per_pedestrian": a, "fde_per_pedestrian": 2 * a}
                  for sc, a in ((1.0, 0.35), (0.35, 0.25))]
        json.dump({"chosen_sigma_scale": 0.35, "trials": trials}, open(tmp_path / f"docs/results/calibrate-{set_}.json", "w"))
        sets.append({"set": set_, "ade_per_pedestrian": 0.2, "fde_per_pedestrian": 0.4, "ade_joint": 0.3,
                     "fde_joint": 0.6, "ade_k1": 0.5, "fde_k1": 1.0})
    json.dump({"sets": sets}, open(tmp_path / "docs/results/v1.json", "w"))
    r = subprocess.run([sys.executable, os.path.join(SCRIPTS, "shipped_models_table.py")], cwd=tmp_path,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = r.stdout.strip().splitlines()
    assert len(rows) == 2 + 5
    assert rows[3] == ("| hotel | seed 2, `--offset-base cv` | 3 | 2 | 0.400/0.800 | 0.450/0.900 | 0.35 | 0.250/0.500 "
                       "| 0.200/0.400 | 0.300/0.600 | 0.500/1.000 |")
