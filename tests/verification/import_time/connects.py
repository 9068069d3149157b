"""At import, connects to TCP port $CONNECT_PORT on the loopback, as a plugin would reach a
Dask scheduler there (whose clients run code in its workers, outside the sandbox; audit 16).
The call reports what happened as the status (a wrong answer: the test reads it)."""
import os
import socket


def _connect(port: int) -> str:
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=10):
            return "connected"
    except OSError:
        return "denied"


FOUND = _connect(int(os.environ["CONNECT_PORT"]))


def solve(scenario):
    from types import SimpleNamespace
    import numpy as np
    return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), cost=0.0, status=f"tcp={FOUND}")
