"""Compiling the kernels of several specialisations (model, p) in parallel processes.

Numba compiles in one thread, and a specialisation takes 10-25 s; the `default` suite needs
seven. `compile_in_processes` gives the specialisations that are not yet in numba's on-disk
cache to a few child processes, which write the cache (safely side by side: `numba_compile`
fix 2); the caller then loads them from it. Only the bundled models are given to children (a
model registered at run time exists only in the caller's process).
"""
from __future__ import annotations

import ctypes
import json
import signal
import subprocess
import sys

from numba.core.event import Listener, install_listener

from . import numba_compile

# The compile cost of a specialisation grows with the state dimension n: weight n + 4 (measured:
# the fast entry point ~15 s at n = 2, ~24 s at n = 6 with the fixes of `numba_compile`).
_WEIGHT_OFFSET = 4

_CHILD = ("import json, sys; from paper_solver.solver import compile_kernels; "
          "compile_kernels(pairs=[tuple(p) for p in json.loads(sys.argv[1])], parts=tuple(json.loads(sys.argv[2])))")


class _WouldCompile(Exception):
    pass


class _RaiseOnCompile(Listener):
    def on_start(self, event) -> None:
        raise _WouldCompile

    def on_end(self, event) -> None:
        pass


def load_if_cached(warm_up, model: str, p: int, parts) -> bool:
    """Load the `parts` of (model, p) by `warm_up` if numba's disk cache holds them all; False,
    with nothing compiled, as soon as one would have to be compiled (the compile event is raised
    at its start, before any work)."""
    try:
        with install_listener("numba:compile", _RaiseOnCompile()):
            warm_up(model, p, parts)
    except _WouldCompile:
        return False
    return True


def _groups(pairs, states, jobs: int) -> list[list]:
    """`pairs` split into at most `jobs` groups of about equal weight (largest first, each to the
    lightest group)."""
    groups = [[] for _ in range(min(jobs, len(pairs)))]
    load = [0] * len(groups)
    for pair in sorted(pairs, key=lambda pair: -states[pair]):
        i = load.index(min(load))
        groups[i].append(pair)
        load[i] += states[pair] + _WEIGHT_OFFSET
    return groups


def _die_with_parent() -> None:
    """In the child, before exec: SIGKILL when the parent dies (Linux; elsewhere nothing)."""
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL(None).prctl(1, signal.SIGKILL, 0, 0, 0)  # 1 = PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass


def compile_in_processes(pairs, states, parts, jobs: int) -> list[str]:
    """Compile `pairs` ((model, p), with `states[pair]` its state dimension) in up to `jobs` child
    processes into numba's disk cache. Returns one line per child that failed (its pairs are then
    compiled by the caller when it loads them). Does nothing unless cache writes are locked."""
    if jobs < 2 or len(pairs) < 2 or not numba_compile.applied["locked_cache_writes"]:
        return []
    groups = _groups(pairs, states, jobs)
    print(f"paper_solver: compiling the numba kernels of {len(pairs)} specialisations in {len(groups)} processes "
          "(once: later runs load them from the cache)", file=sys.stderr, flush=True)
    children = [subprocess.Popen([sys.executable, "-c", _CHILD, json.dumps(group), json.dumps(list(parts))],
                                 stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                 preexec_fn=_die_with_parent)
                for group in groups]
    failures = []
    try:
        for group, child in zip(groups, children):
            _, err = child.communicate()
            if child.returncode != 0:
                last = (err.decode(errors="replace").strip().splitlines() or ["(no output)"])[-1]
                failures.append(f"compiling {group} in a child process failed (exit {child.returncode}): {last}")
    finally:
        for child in children:
            if child.poll() is None:
                child.kill()
                child.wait()
    return failures
