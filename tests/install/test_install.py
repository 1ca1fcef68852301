"""The install layout (cmake/install.cmake): `cmake --install` into a staging DESTDIR, then from a folder
outside the tree, with only the staged paths, the binary runs, finds the shipped models and data, and the
Python module imports; `cpack -G DEB` builds a .deb with the binary, the module and the models.
MODESCOPE_BUILD_DIR names the build folder (set by CTest)."""
import json
import os
import subprocess
from pathlib import Path

BUILD = Path(os.environ.get("MODESCOPE_BUILD_DIR", Path(__file__).resolve().parents[2] / "build"))
ROOT = Path(__file__).resolve().parents[2]


def staged_env(stage, **extra):
    # Only the staged tree and the system's own folders: no source tree, no build folder, no PYTHONPATH of ours.
    return dict({"PATH": f"{stage}/usr/local/bin:/usr/bin:/bin", "HOME": str(stage), "OPENBLAS_NUM_THREADS": "1",
                 "OPENBLAS_CORETYPE": "Haswell"}, **extra)


def test_installed_into_a_staging_destdir_it_runs_from_anywhere(tmp_path):
    stage = tmp_path / "stage"
    subprocess.run(["cmake", "--install", str(BUILD), "--prefix", "/usr/local"], check=True, capture_output=True,
                   env=dict(os.environ, DESTDIR=str(stage)))
    prefix = stage / "usr" / "local"
    assert (prefix / "bin" / "modescope").exists()
    assert (prefix / "share" / "modescope" / "models" / "zara1-v1.pt").exists()
    assert not (prefix / "share" / "modescope" / "models" / "study").exists()
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()

    version = subprocess.run(["modescope", "--version"], cwd=elsewhere, env=staged_env(stage), capture_output=True, text=True)
    assert version.returncode == 0 and version.stdout.startswith("modescope ")

    # eval --set zara1 with no --model: the staged share/ holds the model and the data it reads.
    staged = subprocess.run(["modescope", "eval", "--set", "zara1", "--k", "5", "--json"], cwd=elsewhere,
                            env=staged_env(stage), capture_output=True, text=True)
    assert staged.returncode == 0, staged.stderr
    assert f"{prefix}/share/modescope/models/{{set}}-v1.pt" in staged.stderr
    tree = subprocess.run([str(BUILD / "viewer" / "modescope"), "eval", "--set", "zara1", "--k", "5", "--json",
                           "--model", str(ROOT / "assets" / "models" / "zara1-v1.pt")], cwd=ROOT,
                          env=dict(os.environ, OPENBLAS_NUM_THREADS="1"), capture_output=True, text=True, check=True)
    a, b = json.loads(staged.stdout), json.loads(tree.stdout)
    assert a["sets"] == b["sets"] and len(a["sets"]) == 1 and a["sets"][0]["windows"] == 602

    # The module, from Debian's python3 with only the staged dist-packages.
    site = prefix / "lib" / "python3.11" / "dist-packages"
    code = "import modescope as ms; print(ms.__file__); print(len(ms.windows(set='zara1')))"
    py = subprocess.run(["/usr/bin/python3", "-c", code], cwd=elsewhere, env=staged_env(stage, PYTHONPATH=str(site)),
                        capture_output=True, text=True)
    assert py.returncode == 0, py.stderr
    path, windows = py.stdout.split()
    assert path.startswith(str(site)) and int(windows) == 602


def test_cpack_builds_a_deb_with_the_binary_the_module_and_the_models(tmp_path):
    subprocess.run(["cpack", "-G", "DEB", "-B", str(tmp_path), "--config", str(BUILD / "CPackConfig.cmake")],
                   check=True, capture_output=True)
    debs = list(tmp_path.glob("modescope_*_amd64.deb"))
    assert len(debs) == 1
    contents = subprocess.run(["dpkg-deb", "--contents", str(debs[0])], check=True, capture_output=True, text=True).stdout
    files = [line.split()[-1] for line in contents.splitlines()]
    assert "./usr/bin/modescope" in files
    assert any(f.startswith("./usr/lib/python3.11/dist-packages/modescope/_modescope") for f in files)
    assert "./usr/lib/python3.11/dist-packages/modescope/__init__.py" in files
    for name in ("eth", "hotel", "univ", "zara1", "zara2"):
        assert f"./usr/share/modescope/models/{name}-v1.pt" in files
        assert f"./usr/share/modescope/data/eth_ucy/{name}/test/" in files
    assert not any("/models/study" in f for f in files)
    depends = subprocess.run(["dpkg-deb", "-f", str(debs[0]), "Depends"], check=True, capture_output=True, text=True).stdout
    for package in ("libtorch1.13", "libopencv-core406", "libosmesa6", "libcairo2", "libopenblas0-pthread", "libgmp10",
                    "python3-numpy"):
        assert package in depends
