"""The Python examples of the README and docs/PYTHON.md run as written (from the repository root).

They use pandas and matplotlib, which the module does not need and scripts/setup.sh does not
install (about 200 MB of Debian packages, too much for CI's time): where either is missing the
examples are skipped, and `apt-get install python3-pandas python3-matplotlib` runs them.
"""
import os
import re

import pytest

ROOT = os.path.dirname(os.path.abspath(os.environ["MODESCOPE_ASSETS"]))


def python_block(doc, after):
    """The first ```python block of `doc` after the line `after`."""
    text = open(os.path.join(ROOT, doc)).read()
    start = text.index(after)
    return re.search(r"```python\n(.*?)```", text[start:], re.S).group(1)


def run(code, monkeypatch):
    monkeypatch.chdir(ROOT)
    namespace = {}
    exec(compile(code, "<example>", "exec"), namespace)
    return namespace


def test_readme_example_runs(monkeypatch):
    pytest.importorskip("pandas")
    ns = run(python_block("README.md", "## From Python"), monkeypatch)
    assert ns["futures"].shape[1:] == (20, 12, 2)
    assert {"scenario", "mode", "agent", "neighbor"} <= set(ns["modes"].columns)


def test_notebook_example_runs(monkeypatch, capsys):
    pytest.importorskip("pandas")
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")  # no display
    ns = run(python_block("docs/PYTHON.md", "## A notebook's first cells"), monkeypatch)
    w, futures, single = ns["w"], ns["futures"], ns["single"]
    assert futures.shape == (len(w.agents), 20, 12, 2)
    assert single.shape == (len(w.agents), 12, 2)
    # The fan is drawn: 20 samples, the single forecast, the observed and true paths.
    assert len(ns["plt"].gca().lines) == 20 + 3
    table = capsys.readouterr().out
    assert "scenario" in table and "mode" in table  # the grouped counts were printed
    ns["plt"].close("all")
