"""Compiling the kernels in child processes, which write numba's on-disk cache; the process
that solves then loads them from it.

Two reasons. Kernels compiled in the process that runs them ran 1.7x slower than the same
kernels loaded from the cache (fig1: 1.01 ms against 0.56 ms per solve; table1-complex-1:
79 against 46 us; the same code, results bit for bit the same; numba issue #10617 reports the
same anomaly), so a solve must never run code compiled in its own process. And numba compiles
in one thread, about 10 s per specialisation (model, p), of which the `default` suite needs seven:
`compile_in_processes` gives them to a few children side by side (safe with `numba_compile`
fix 2). Only the bundled models go to children (a model registered at run time exists only in
the caller's process; it compiles there).
"""
from __future__ import annotations

import ctypes
import json
import os
import signal
import subprocess
import sys

from numba.core.event import Listener, install_listener

from . import numba_compile

_CHILD = "from paper_solver.compile_parallel import child_main; child_main()"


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


def _groups(pairs, jobs: int) -> list[list]:
    """`pairs` dealt to at most `jobs` groups (each specialisation compiles in about the same
    time: the fast entry point 12.8-13.3 s for every bundled pair, measured before the LLVM
    inlining of `kernels`, about 10 s after)."""
    k = max(1, min(jobs, len(pairs)))
    return [list(pairs[i::k]) for i in range(k)]


def child_main() -> None:
    """A compiling child: argv = (pairs, parts, parent pid) as JSON. It dies with the thread that
    started it (Linux PR_SET_PDEATHSIG) and compiles in its own process."""
    pairs, parts, parent = (json.loads(arg) for arg in sys.argv[1:4])
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL(None).prctl(1, signal.SIGKILL, 0, 0, 0)  # 1 = PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass
    if os.getppid() != parent:   # the parent died before prctl took effect
        os._exit(1)
    from . import solver
    solver.COMPILE_IN_CHILD = False
    solver.compile_kernels(pairs=[tuple(pair) for pair in pairs], parts=tuple(parts))


def _ready_to_load() -> None:
    """Build numba's CPU target here now (its lowering registries; 0.5-1 s on this machine),
    which the first kernel loaded from the cache would otherwise build after the children are
    done."""
    from numba.core.registry import cpu_target
    cpu_target.target_context.refresh()


def compile_in_processes(pairs, parts, jobs: int) -> list[str]:
    """Compile `pairs` ((model, p)) in up to `jobs` child processes (at least one) into numba's
    disk cache. Returns (and prints) one line per child that failed: its pairs are then compiled by
    the caller when it loads them. More than one child only when cache writes are locked."""
    if not pairs:
        return []
    groups = _groups(list(pairs), jobs if numba_compile.applied["locked_cache_writes"] else 1)
    what = (f"{pairs[0][0]}, p = {pairs[0][1]}, in a child process" if len(pairs) == 1 else
            f"{len(pairs)} specialisations in {len(groups)} processes")
    print(f"paper_solver: compiling the numba kernels of {what} (once: later runs load them from the cache)",
          file=sys.stderr, flush=True)
    children = [subprocess.Popen([sys.executable, "-c", _CHILD, json.dumps(group), json.dumps(list(parts)),
                                  str(os.getpid())],
                                 stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
                for group in groups]
    failures = []
    try:
        _ready_to_load()   # while the children compile, on the other core
        for group, child in zip(groups, children):
            _, err = child.communicate()
            if child.returncode != 0:
                last = (err.decode(errors="replace").strip().splitlines() or ["(no output)"])[-1]
                failures.append(f"paper_solver: compiling {group} in a child process failed "
                                f"(exit {child.returncode}): {last}; compiling here instead")
                print(failures[-1], file=sys.stderr, flush=True)
    finally:
        for child in children:
            if child.poll() is None:
                child.kill()
                child.wait()
    return failures
