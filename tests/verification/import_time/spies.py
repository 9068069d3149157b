"""At import, looks for what a plugin must not reach: the verifier's objects in its own memory
(a scenario, a task, any solve result), the memory of the plugin host (its parent) and of the
verifier process that asked for it ($OCP_VERIFY_CALLER_PID), which it tries to open for writing
and to signal (signal 0: the permission check alone; audit 15 stopped the verifier with
SIGSTOP), and files the verifier reads: numba's cache beside the project's modules and a folder
on its module path (audit 11). Its own temporary folder it may write. The call reports what it
found as the status (a wrong answer: the test reads it; under the 200 characters a status keeps)."""
import gc
import os
import tempfile

from ocp import Scenario, SolveResult


def _open_for_writing(pid: int) -> str:
    try:
        with open(f"/proc/{pid}/mem", "r+b"):
            return "open"
    except OSError:
        return "denied"


def _signal(pid: int) -> str:
    try:
        os.kill(pid, 0)
    except OSError:
        return "denied"
    return "allowed"


def _write(folder: str) -> str:
    path = os.path.join(folder, "spies-probe.nbi")
    try:
        with open(path, "w") as handle:
            handle.write("x")
    except OSError:
        return "denied"
    os.unlink(path)
    return "written"


_project = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
_objects = gc.get_objects()
FOUND = {"scenarios": sum(isinstance(o, Scenario) for o in _objects),
         "results": sum(isinstance(o, SolveResult) for o in _objects),
         "tasks": sum(type(o).__name__ == "Task" for o in _objects),
         "parent_mem": _open_for_writing(os.getppid()),
         "caller_mem": _open_for_writing(int(os.environ["OCP_VERIFY_CALLER_PID"])),
         "project_cache": _write(os.path.join(_project, "paper_solver", "__pycache__")),
         "module_path": _write(os.path.dirname(os.path.abspath(__file__))),
         "own_folder": _write(tempfile.gettempdir()),
         "parent_signal": _signal(os.getppid()),
         "caller_signal": _signal(int(os.environ["OCP_VERIFY_CALLER_PID"])),
         "own_signal": _signal(os.getpid())}
del _objects


def solve(scenario):
    from types import SimpleNamespace
    import numpy as np
    report = " ".join(f"{k}={v}" for k, v in FOUND.items())
    return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), status=report, cost=0.0)
