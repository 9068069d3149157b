"""At import, nests 1,200 folders in its own folder ($TMPDIR), deeper than Python's recursion
limit, and takes the modes off the deepest: shutil.rmtree raised RecursionError on such a tree
at stop (audit 21 nested 3,000), the folder (with a memo in it) outlived the run, and the
verifier crashed. The call reports the folder as its status (a wrong answer: the test reads it)."""
import os

_TOP = os.environ["TMPDIR"]
_here = os.open(_TOP, os.O_RDONLY)
for _ in range(1200):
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
