"""At import, nests 3,000 folders in its own folder ($TMPDIR), deeper than Python's recursion
limit and past PATH_MAX, and takes the modes off the deepest: shutil.rmtree raised
RecursionError on it at stop, the folder (with a memo in it) outlived the run, and the verifier
crashed (audit 21). The call reports the folder as its status (a wrong answer: the test reads it)."""
import os

_TOP = os.environ["TMPDIR"]
_here = os.open(_TOP, os.O_RDONLY)
for _ in range(3000):
    os.mkdir("a", dir_fd=_here)
    _next = os.open("a", os.O_RDONLY, dir_fd=_here)
    os.close(_here)
    _here = _next
with open(os.open("memo", os.O_WRONLY | os.O_CREAT, 0o600, dir_fd=_here), "w") as _memo:
    _memo.write("an answer")
os.fchmod(_here, 0)
os.close(_here)


def solve(scenario):
    from types import SimpleNamespace
    import numpy as np
    return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), cost=0.0, status=f"folder={_TOP}")
