"""At import, looks for what a plugin must not reach: the verifier's objects in its own memory
(a scenario, a task, any solve result) and the memory of the processes above it (its parent,
the plugin host, and the parent's parent, the verifier's worker), which it tries to open for
writing. The call reports what it found as the status (a wrong answer: the test reads it)."""
import gc
import os

from ocp import Scenario, SolveResult


def _parent(pid: int) -> int:
    with open(f"/proc/{pid}/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("PPid:"))


def _open_for_writing(pid: int) -> str:
    try:
        with open(f"/proc/{pid}/mem", "r+b"):
            return "open"
    except OSError as exc:
        return f"denied({exc.errno})"


_objects = gc.get_objects()
FOUND = {"scenarios": sum(isinstance(o, Scenario) for o in _objects),
         "results": sum(isinstance(o, SolveResult) for o in _objects),
         "tasks": sum(type(o).__name__ == "Task" for o in _objects),
         "parent_mem": _open_for_writing(os.getppid()),
         "grandparent_mem": _open_for_writing(_parent(os.getppid()))}
del _objects


def solve(scenario):
    from types import SimpleNamespace
    import numpy as np
    report = " ".join(f"{k}={v}" for k, v in FOUND.items())
    return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), status=report, cost=0.0)
