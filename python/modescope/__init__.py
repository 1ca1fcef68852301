"""modescope from Python: the same C++ as the `modescope` command, with numpy arrays in and out.

    import modescope as ms
    ws = ms.windows(set="zara1", split="test")
    model = ms.Model("assets/models/zara1-v1.pt")
    futures = model.sample(ws[0], k=20, seed=1)   # (agents, 20, 12, 2), metres

docs/PYTHON.md has the whole tour. Errors raise ValueError or FileNotFoundError with the
command line's one-line message.
"""
from ._modescope import *  # noqa: F401,F403
from ._modescope import __version__  # noqa: F401
