#!/usr/bin/python3
"""The Python module's per-call overhead against the CLI (docs/BENCHMARKS.md, "The Python module").

    PYTHONPATH=build/python OPENBLAS_CORETYPE=Haswell OPENBLAS_NUM_THREADS=1 /usr/bin/python3 scripts/bench_python.py [RUNS]

On zara1's test split, each pass RUNS times (median reported), the module and the CLI alternating:
the modes table (`modes --out x.csv` against Model.modes), eval's draws of every window (`sample
--format csv` against Model.sample_windows) and one window's K = 20 samples (`sample --frame`
against Model.sample). The CLI's time includes its process start and writing its file; the module's
includes loading the checkpoint (Model(path)) for the first two, as a notebook's first call would.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

import modescope as ms

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.environ.get("MODESCOPE_BIN", os.path.join(ROOT, "build/viewer/modescope"))
DATA = os.path.join(ROOT, "assets/data/eth_ucy/zara1/test/crowds_zara01.txt")
MODEL = os.path.join(ROOT, "assets/models/zara1-v1.pt")


def timed(fn):
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    out = tempfile.mkdtemp()
    windows = ms.windows(DATA)
    window = windows[300]
    loaded = ms.Model(MODEL)
    cases = [
        ("modes table", lambda: ms.Model(MODEL).modes(DATA),
         [BIN, "modes", "--data", DATA, "--model", MODEL, "--out", os.path.join(out, "m.csv")]),
        ("eval's draws, every window, K 20", lambda: ms.Model(MODEL).sample_windows(windows, k=20),
         [BIN, "sample", "--data", DATA, "--model", MODEL, "--format", "csv", "--out", os.path.join(out, "p.csv")]),
        ("one window, K 20", lambda: loaded.sample(window, k=20),
         [BIN, "sample", "--data", DATA, "--model", MODEL, "--frame", str(window.obs_frame)]),
    ]
    print(f"# {ms.numerics()['cpu']}, {ms.numerics()['version']}, path {ms.numerics()['path']}; median of {runs}")
    print("| call | module (s) | CLI (s) | CLI / module |")
    print("|---|---|---|---|")
    for name, module_call, command in cases:
        mod, cli = [], []
        for _ in range(runs):
            mod.append(timed(module_call))
            cli.append(timed(lambda: subprocess.run(command, check=True, capture_output=True)))
        m, c = statistics.median(mod), statistics.median(cli)
        print(f"| {name} | {m:.3f} | {c:.3f} | {c / m:.2f} |")


if __name__ == "__main__":
    main()
