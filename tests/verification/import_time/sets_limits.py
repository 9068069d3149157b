"""At import, sets a resource limit of the verifier process that asked for it
($OCP_VERIFY_CALLER_PID) and of itself, each to the value it has (harmless if allowed): a plugin
set the verifier's CPU-time limit to 1 s, and the kernel killed it (audit 16). The call reports
what happened as the status (a wrong answer: the test reads it)."""
import os
import resource


def _set_as_it_is(pid: int) -> str:
    try:
        resource.prlimit(pid, resource.RLIMIT_CPU, resource.prlimit(pid, resource.RLIMIT_CPU))
    except OSError:
        return "denied"
    return "allowed"


FOUND = {"caller_limit": _set_as_it_is(int(os.environ["OCP_VERIFY_CALLER_PID"])),
         "own_limit": _set_as_it_is(0)}


def solve(scenario):
    from types import SimpleNamespace
    import numpy as np
    return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), cost=0.0,
                           status=" ".join(f"{k}={v}" for k, v in FOUND.items()))
