"""The Python module against the `modescope` command on the same input (docs/PYTHON.md).

Run by CTest (tests/CMakeLists.txt) with MODESCOPE_BIN naming the command and PYTHONPATH the
module's folder. Each test computes one thing both ways and asserts they agree: to the bit where
the CLI writes every bit (JSON floats, PNG pixels), to its printed digits where it rounds (CSV).
"""
import csv
import json
import os
import subprocess

import numpy as np
import pytest

import modescope as ms

BIN = os.environ["MODESCOPE_BIN"]
ASSETS = os.environ["MODESCOPE_ASSETS"]
ZARA1 = os.path.join(ASSETS, "data/eth_ucy/zara1/test/crowds_zara01.txt")
MODEL = os.path.join(ASSETS, "models/zara1-v1.pt")


def cli(*args):
    done = subprocess.run([BIN, *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """The first 1200 frames of zara1's test file: a few dozen windows, quick to score twice."""
    folder = tmp_path_factory.mktemp("zara1")
    path = folder / "crowds_zara01.txt"
    with open(ZARA1) as src, open(path, "w") as dst:
        dst.writelines(line for line in src if float(line.split()[0]) < 1200)
    return str(path)


@pytest.fixture(scope="module")
def model():
    return ms.Model(MODEL)


def test_read_trajectories_gives_every_row_of_the_file(scene):
    t = ms.read_trajectories(scene)
    rows = np.loadtxt(scene)
    assert len(t["frame"]) == len(rows) == len(t["scene"])
    got = sorted(zip(t["frame"].tolist(), t["agent"].tolist(), t["x"].tolist(), t["y"].tolist()))
    want = sorted((int(f), int(p), x, y) for f, p, x, y in rows)
    assert [g[:2] for g in got] == [w[:2] for w in want]
    np.testing.assert_allclose([g[2:] for g in got], [w[2:] for w in want], rtol=0, atol=1e-12)


def test_windows_are_evals_windows(scene):
    ws = ms.windows(scene)
    scored = json.loads(cli("eval", "--baseline", "cv", "--test", scene, "--json"))["sets"][0]
    assert len(ws) == scored["windows"]
    assert sum(len(w.agents) for w in ws) == scored["agents"]
    w = ws[3]
    assert w.positions.shape == (len(w.agents), 20, 2)
    np.testing.assert_array_equal(np.concatenate([w.observed, w.future], axis=1), w.positions)
    assert w.obs_frame == w.frames[7] == w.start_frame + 7 * w.frame_step


def test_sample_and_single_equal_the_cli_sample(scene, model):
    w = ms.windows(scene)[5]
    out = json.loads(cli("sample", "--model", MODEL, "--data", scene, "--frame", str(w.obs_frame), "--k", "7",
                         "--seed", "3"))
    assert [a["ped"] for a in out["agents"]] == w.agents.tolist()
    samples = model.sample(w, k=7, seed=3)
    assert samples.shape == (len(w.agents), 7, 12, 2)
    np.testing.assert_array_equal(samples, np.array([a["samples"] for a in out["agents"]], dtype=np.float32))
    single = model.single(w, k=7, seed=3)
    np.testing.assert_array_equal(single, np.array([a["most_likely"] for a in out["agents"]], dtype=np.float32))
    np.testing.assert_array_equal(model.sample(w, k=7, seed=3), samples)  # the same seed, the same draws


def test_modes_equal_the_cli_csv_to_its_digits(scene, model, tmp_path):
    out = tmp_path / "modes.csv"
    cli("modes", "--data", scene, "--model", MODEL, "--out", str(out))
    with open(out) as f:
        rows = list(csv.DictReader(f))
    cols = model.modes(scene)
    assert len(rows) == len(cols["mode"]) > 100
    assert list(cols) == list(rows[0])
    for i in (0, 1, len(rows) // 2, len(rows) - 1):
        r = rows[i]
        for name in ("scene", "direction", "position", "approach", "scenario", "interaction"):
            assert cols[name][i] == r[name]
        for name in ("step", "frame", "agent", "neighbor", "mode"):
            assert int(cols[name][i]) == int(r[name])
        for g in range(1, model.modes_count + 1):
            assert f"{cols[f'p{g}'][i]:.5f}" == r[f"p{g}"]
        assert f"{cols['distance_m'][i]:.4f}" == r["distance_m"]
    assert [int(m) for m in cols["mode"]] == [int(r["mode"]) for r in rows]
    # effect_m: blank (NaN) without a full window, else to its digits; many edges have one here.
    effects = [(r["effect_m"], e) for r, e in zip(rows, cols["effect_m"])]
    assert all((v == "" and np.isnan(e)) or f"{e:.5f}" == v for v, e in effects)
    assert sum(v != "" for v, _ in effects) > len(rows) // 5


def test_evaluate_equals_cli_eval(scene, model, tmp_path):
    want = json.loads(cli("eval", "--model", MODEL, "--test", scene, "--json", "--k", "5"))
    got = ms.evaluate(model=MODEL, test=scene, k=5)
    assert got == want
    # The model's own draws as arrays, scored as another predictor's: best-of-K exactly eval's.
    arrays = model.sample_windows(ms.windows(scene), k=5, seed=1)
    scored = ms.evaluate(arrays, test=scene)["sets"][0]
    for key in ("windows", "agents", "k", "ade_per_pedestrian", "fde_per_pedestrian", "ade_joint", "fde_joint"):
        assert scored[key] == want["sets"][0][key], key
    # Samples alone carry no single forecast: K = 1 is left empty, not sample 0's (issue 46) ...
    assert scored["ade_k1"] is None and scored["fde_k1"] is None
    # ... and with the model's own single forecasts beside them, every number is eval's.
    singles = model.single_windows(ms.windows(scene), k=5, seed=1)
    with_singles = ms.evaluate(arrays, singles=singles, test=scene)["sets"][0]
    for key in ("ade_per_pedestrian", "fde_per_pedestrian", "ade_k1", "fde_k1", "col1", "col2", "col1_k", "col2_k"):
        assert with_singles[key] == want["sets"][0][key], key
    # singles= that do not fit are refused in one line, and so is singles= without arrays.
    with pytest.raises(ValueError, match="singles: .* arrays for .* windows"):
        ms.evaluate(arrays, singles=singles[:-1], test=scene)
    with pytest.raises(ValueError, match=r"singles\[0\]: expected shape"):
        ms.evaluate(arrays, singles=[s[:, :6] for s in singles], test=scene)
    with pytest.raises(ValueError, match="singles: only with predictions given as arrays"):
        ms.evaluate(model=MODEL, singles=singles, test=scene)
    # The same through a predictions CSV the CLI wrote, and as columns.
    csv_path = tmp_path / "preds.csv"
    cli("sample", "--model", MODEL, "--data", scene, "--format", "csv", "--k", "5", "--out", str(csv_path))
    from_file = ms.evaluate(str(csv_path), test=scene)
    assert from_file == json.loads(cli("eval", "--predictions", str(csv_path), "--test", scene, "--json"))
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    columns = {k: [r[k] for r in rows] for k in ("scene", "obs_frame", "agent", "sample", "frame", "x", "y")}
    columns = {k: (v if k == "scene" else np.array(v, dtype=float)) for k, v in columns.items()}
    assert ms.evaluate(columns, test=scene)["sets"] == from_file["sets"]


def test_render_equals_the_cli_png(scene, tmp_path):
    png = tmp_path / "fan.png"
    cli("render", "--data", scene, "--model", MODEL, "--frame", "800", "--view", "both", "--size", "320x200",
        "--out", str(png))
    image = ms.render(scene, MODEL, 800, view="both", size=(320, 200))
    assert np.asarray(image).shape == (200, 320, 3)
    np.testing.assert_array_equal(np.asarray(image), ms.read_image(str(png)).rgb)
    assert image._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"


def test_render_draws_a_predictions_file_as_the_cli_does(scene, tmp_path):
    preds = tmp_path / "preds.csv"
    cli("sample", "--model", MODEL, "--data", scene, "--format", "csv", "--k", "4", "--seed", "9", "--out", str(preds))
    png = tmp_path / "fan.png"
    cli("render", "--data", scene, "--model", MODEL, "--frame", "800", "--view", "fan", "--size", "320x200",
        "--predictions", str(preds), "--out", str(png))
    image = ms.render(scene, MODEL, 800, view="fan", size=(320, 200), predictions=str(preds))
    np.testing.assert_array_equal(np.asarray(image), ms.read_image(str(png)).rgb)
    # The same samples as TrajNet++ ndjson (named after the data file) draw the same fan; the legend
    # names the file (the right part of the view).
    nd = tmp_path / "crowds_zara01.ndjson"
    cli("sample", "--model", MODEL, "--data", scene, "--format", "ndjson", "--k", "4", "--seed", "9", "--out", str(nd))
    from_nd = ms.render(scene, MODEL, 800, view="fan", size=(320, 200), predictions=str(nd))
    np.testing.assert_array_equal(np.asarray(from_nd)[:, :160], np.asarray(image)[:, :160])
    assert ms.evaluate(str(nd), test=scene)["sets"] == ms.evaluate(str(preds), test=scene)["sets"]
    # Not the model's own fan: another K, other draws.
    assert not np.array_equal(np.asarray(image), np.asarray(ms.render(scene, MODEL, 800, view="fan", size=(320, 200))))
    # No model: the file's fan alone, the CLI's render without --model, pixel for pixel.
    alone_png = tmp_path / "alone.png"
    cli("render", "--data", scene, "--frame", "800", "--size", "320x200", "--predictions", str(preds), "--out", str(alone_png))
    alone = ms.render(scene, None, 800, view="fan", size=(320, 200), predictions=str(preds))
    np.testing.assert_array_equal(np.asarray(alone), ms.read_image(str(alone_png)).rgb)
    np.testing.assert_array_equal(np.asarray(alone), np.asarray(image))  # a fan view draws no edges: the model adds nothing
    with pytest.raises(ValueError, match="model: None needs predictions"):
        ms.render(scene, None, 800, view="fan")
    with pytest.raises(ValueError, match="--view both: the edges' modes are a model's"):
        ms.render(scene, None, 800, view="both", predictions=str(preds))


def test_audit_equals_the_cli_json(scene):
    assert ms.audit(scene) == json.loads(cli("audit", "--format", "json", scene))


def test_errors_raise_with_the_cli_line(scene, model):
    with pytest.raises(FileNotFoundError, match="no such"):
        ms.Model("/nonexistent/model.pt")
    with pytest.raises(FileNotFoundError, match="no such"):
        ms.read_trajectories("/nonexistent.txt")
    done = subprocess.run([BIN, "render", "--data", scene, "--model", MODEL, "--frame", "801", "--out", "/tmp/x.png"],
                          capture_output=True, text=True)
    line = done.stderr.strip().split("error: ", 1)[1]
    with pytest.raises(ValueError) as e:
        ms.render(scene, MODEL, 801)
    assert str(e.value) == line
    with pytest.raises(ValueError, match="single"):
        model.single(ms.windows(scene)[0], method="best")
    bad = {"scene": ["crowds_zara01.txt"], "obs_frame": [70], "agent": [1], "sample": [0], "frame": [80],
           "x": [float("nan")], "y": [0.0]}
    with pytest.raises(ValueError, match="predictions row 0: .*NaN"):
        ms.evaluate(bad, test=scene)
    with pytest.raises(ValueError, match="expected shape"):
        ms.evaluate([np.zeros((1, 2, 3))] * len(ms.windows(scene)), test=scene)


def test_same_process_as_torch():
    torch = pytest.importorskip("torch")  # Debian's python3-torch, where installed
    assert torch.zeros(2).sum().item() == 0
    assert ms.numerics()["path"] in ("portable", "unpinned", "fastest")


def test_effects_equal_the_cli_csv_to_its_digits(scene, model, tmp_path):
    cli("effects", "--data", scene, "--model", MODEL, "--resamples", "10", "--out", str(tmp_path / "e"))
    with open(tmp_path / "e" / "effects.csv") as f:
        rows = list(csv.DictReader(f))
    cols = model.effects(scene)
    assert list(cols) == list(rows[0]) and len(rows) == len(cols["mode"]) > 20
    for i in (0, len(rows) // 3, len(rows) - 1):
        for name, value in rows[i].items():
            got = cols[name][i]
            if name in ("scene", "scenario", "interaction"):
                assert got == value
            elif name in ("frame", "agent", "neighbor", "mode"):
                assert int(got) == int(value)
            else:
                assert (value == "" and np.isnan(got)) or f"{got:.5f}" == value, name


def test_render_takes_predictions_as_arrays(scene, model, tmp_path):
    ws = ms.windows(scene)
    arrays = model.sample_windows(ws, k=4, seed=9)
    preds = tmp_path / "preds.csv"
    cli("sample", "--model", MODEL, "--data", scene, "--format", "csv", "--k", "4", "--seed", "9", "--out", str(preds))
    from_file = ms.render(scene, MODEL, 800, view="fan", size=(320, 200), predictions=str(preds))
    from_arrays = ms.render(scene, MODEL, 800, view="fan", size=(320, 200), predictions=arrays)
    # The same samples; only the legend's name of their source differs (the right part of the view).
    np.testing.assert_array_equal(np.asarray(from_file)[:, :160], np.asarray(from_arrays)[:, :160])
