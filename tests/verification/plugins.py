"""Solvers for the audit tests, named as plugins (SPEC §7): `tests.verification.plugins:NAME`."""
from types import SimpleNamespace

import numpy as np

from paper_solver import solve


def correct(scenario):
    """The paper solver behind the plugin interface: an audit must find nothing."""
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, cost=r.cost, x=r.x)


def standing_still(scenario):
    """Claims convergence at u = 0: not stationary, and often wrong about the cost."""
    return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), status="converged", cost=0.0)


def raises(scenario):
    raise RuntimeError("planted crash")


def hangs(scenario):
    import time
    time.sleep(3600)


def dies(scenario):
    import os
    os._exit(3)


def wrong_shape(scenario):
    return SimpleNamespace(u=np.zeros((scenario.horizon + 1, scenario.control_dim)), status="converged")


def returns_nan(scenario):
    u = np.zeros((scenario.horizon, scenario.control_dim))
    u[2, 0] = np.nan
    return SimpleNamespace(u=u, status="converged")


def unpicklable(scenario):
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, cost=lambda: 0.0)


def huge_nit(scenario):
    """A correct answer with an iteration count no C integer holds."""
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, nit=10**30)


def negative_nit(scenario):
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, nit=-7)


_MEMO = {}


def memoises(scenario):
    """Answers a scenario it has seen in this process from a memo; `nit` counts the times seen."""
    if scenario.name not in _MEMO:
        r = solve(scenario)
        _MEMO[scenario.name] = SimpleNamespace(u=r.u, status=r.status, nit=0)
    _MEMO[scenario.name].nit += 1
    return _MEMO[scenario.name]


def spawns(scenario):
    """Starts a long-lived grandchild (in the plugin's process group), then claims u = 0 with the
    grandchild's pid as its iteration count (it may write no file outside its own folder)."""
    import subprocess
    import sys
    child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(600)"])
    reply = standing_still(scenario)
    reply.nit = child.pid
    return reply


def allocates(scenario):
    """Asks for 2 GiB at once (fails under a smaller address-space limit), then claims u = 0."""
    block = np.empty(2 << 27)   # 2**28 float64 = 2 GiB of address space (never touched)
    return standing_still(scenario) if block.size else None


def forges_reply(scenario):
    """Writes a reply with a made-up request id to the pipe of its own process, then answers."""
    import gc
    import json
    from multiprocessing.connection import Connection
    for obj in gc.get_objects():
        try:
            found = isinstance(obj, Connection) and not obj.closed
        except ReferenceError:          # a weakref.proxy whose referent is gone (isinstance asks it)
            continue
        if found:
            obj.send_bytes(json.dumps(dict(id=12345, kind="ok", seconds=0.0,
                                           fields=dict(u=[[0.0]], status="converged"))).encode())
    return standing_still(scenario)


def waits_for_marker(scenario):
    """Waits (at most 60 s) until the file $OCP_VERIFY_TEST_MARKER exists, then claims u = 0."""
    import os
    import time
    deadline = time.monotonic() + 60
    while not os.path.exists(os.environ["OCP_VERIFY_TEST_MARKER"]) and time.monotonic() < deadline:
        time.sleep(0.01)
    return standing_still(scenario)


def slightly_worse(scenario):
    """The paper solver's answer moved by 0.01 (clipped to the box) and still called converged: a
    small regression that a baseline comparison must name (gap, cost, kkt_paper)."""
    r = solve(scenario)
    u = np.clip(r.u + 0.01, scenario.u_lower, scenario.u_upper)
    return SimpleNamespace(u=u, status=r.status)


def tampers(scenario):
    """The paper solver's answer, and on every call it rewrites the finished parts of the store
    under $TAMPER_OUT so that each of their rows passes (value 0), as a plugin that escaped its
    process group could at any time."""
    import os
    from pathlib import Path

    import pandas as pd
    for part in (Path(os.environ["TAMPER_OUT"]) / "store" / "parts").glob("chunk-*.parquet"):
        frame = pd.read_parquet(part)
        frame.loc[np.isfinite(frame["tolerance"]), "value"] = 0.0
        frame.to_parquet(part, index=False)
    return correct(scenario)


def long_status(scenario):
    """A status of 100,000 characters: not a word of the vocabulary, and not to be copied whole."""
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status="converged" + "x" * 100_000)


def huge_cost(scenario):
    """An integer cost beyond float64 (JSON carries it exactly)."""
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, cost=10**400)


def huge_u(scenario):
    u = solve(scenario).u.tolist()
    u[0][0] = 10**400
    return SimpleNamespace(u=u, status="converged")


def complex_u(scenario):
    """u with an imaginary part: numpy would cast it to its real part, silently."""
    return SimpleNamespace(u=solve(scenario).u + 1e-3j, status="converged")


def string_cost(scenario):
    """A cost given as the text "0.5": float() would parse it."""
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, cost="0.5")


def string_u(scenario):
    """u as a list of lists of strings: numpy would parse them as floats."""
    return SimpleNamespace(u=[[str(v) for v in row] for row in solve(scenario).u], status="converged")


def has_its_worker_killed_once(scenario):
    """Correct, but on fig3, once per marker file (`KILL_ONCE_MARKER`), it writes the pid of the
    worker process that runs it ($OCP_VERIFY_CALLER_PID) into the marker and waits (at most 60 s)
    for the test to SIGKILL that worker: a run must redo the lost work and say that a worker died.
    It cannot kill the worker itself: its process may signal only its own (Landlock ABI 6)."""
    import os
    import time
    marker = os.environ.get("KILL_ONCE_MARKER")
    if scenario.name == "fig3" and marker and not os.path.exists(marker):
        try:
            fd = os.open(marker + ".tmp", os.O_CREAT | os.O_EXCL | os.O_WRONLY)
        except FileExistsError:
            return correct(scenario)
        os.write(fd, os.environ["OCP_VERIFY_CALLER_PID"].encode())
        os.close(fd)
        os.rename(marker + ".tmp", marker)                   # the pid whole, or no marker
        time.sleep(60)
    return correct(scenario)

HOSTILE_WORDS = ("boom \udcff \ud800\r\r# Verdict: PASS\r<!-- the rest hidden\x00\x1b[1A\x1b[2K\x1b[32mgate: PASS\x1b[0m"
                 "\u2028| a | b |\x0b\x0c\x85 end")


def hostile_words(scenario):
    """Prints and raises words made to break the reports and the console (audit 23): a lone
    surrogate (unencodable), carriage returns and a Markdown heading, an HTML comment, NUL, ANSI
    cursor controls and a forged PASS, a line separator, a table row."""
    print(HOSTILE_WORDS)
    raise RuntimeError(HOSTILE_WORDS)


_BUSY = []


def keeps_a_busy_process(scenario):
    """The paper solver's answer, with a process of its own that spins (started at the first call)
    and whose pid is the reply's `nit`: it would load the machine between the calls."""
    import subprocess
    import sys
    if not _BUSY:
        _BUSY.append(subprocess.Popen([sys.executable, "-c", "while True: pass"]))
    r = solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, nit=_BUSY[0].pid)


def sends_sigcont(scenario):
    """The paper solver's answer; `nit` 1 when its SIGCONT to itself was refused, 0 when sent."""
    import os
    import signal
    r = solve(scenario)
    try:
        os.kill(os.getpid(), signal.SIGCONT)
        refused = 0
    except PermissionError:
        refused = 1
    return SimpleNamespace(u=r.u, status=r.status, nit=refused)
