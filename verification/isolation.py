"""Plugins in their own process, with a wall-time limit per solve (issue 8).

A plugin is user code: it may hang, crash the interpreter or leak. Each plugin runs in one
long-lived child process (forked, so it starts in milliseconds and shares the loaded modules);
a solve that exceeds its limit gets the child killed and replaced, and a child that dies is
replaced too. Either way the caller gets a reason, never a hang or a crash.
"""
from __future__ import annotations

import math
import multiprocessing as mp
import os
import time
import traceback

import numpy as np


class PluginFailure(Exception):
    """The plugin did not return: it raised, timed out, or its process died (the message says)."""


def _plain(returned) -> dict:
    """What crosses the pipe: only the fields the suite reads, as plain data."""
    out = {}
    for name in ("u", "status", "x", "cost", "nit"):
        value = getattr(returned, name, None)
        if isinstance(value, np.ndarray) or name in ("u", "x"):
            try:
                value = None if value is None else np.asarray(value, dtype=float)
            except (TypeError, ValueError):
                value = repr(value)[:200]   # kept for the error message, not as data
        elif name == "cost":
            try:
                value = None if value is None else float(value)
            except (TypeError, ValueError):
                value = repr(value)[:200]
        elif name == "status" and value is not None:
            value = str(value)
        elif name == "nit":
            try:
                value = int(value or 0)
            except (TypeError, ValueError):
                value = 0
        out[name] = value
    return out


def _serve(load, connection) -> None:
    """Child: load the plugin once, then answer (scenario) -> ("ok", fields, seconds) or ("raised", text)."""
    try:
        fn = load()
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, which decides
        connection.send(("raised", f"cannot load: {type(exc).__name__}: {exc}", 0.0))
        return
    while True:
        try:
            scenario = connection.recv()
        except (EOFError, OSError):
            return
        t0 = time.perf_counter()
        try:
            returned = fn(scenario)
            reply = ("ok", _plain(returned), time.perf_counter() - t0)
        except BaseException as exc:  # noqa: BLE001 - a plugin's exception is its result
            reply = ("raised", f"{type(exc).__name__}: {exc}", time.perf_counter() - t0)
        try:
            connection.send(reply)
        except Exception as exc:  # unpicklable data in the reply
            connection.send(("raised", f"the result cannot be sent back: {type(exc).__name__}: {exc}",
                             time.perf_counter() - t0))


class IsolatedPlugin:
    """Call a plugin in a child process: ``call(scenario, limit_s) -> (fields, seconds)``.

    Raises PluginFailure with the reason when the plugin raises, exceeds `limit_s` (the child is
    killed and a fresh one started for the next call) or its process dies.
    """

    def __init__(self, spec: str, load):
        self.spec, self._load = spec, load
        self._process = self._connection = None
        self._owner = None

    def _start(self) -> None:
        context = mp.get_context("fork") if hasattr(os, "fork") else mp.get_context("spawn")
        parent, child = context.Pipe()
        self._process = context.Process(target=_serve, args=(self._load, child), daemon=True,
                                        name=f"plugin {self.spec}")
        self._process.start()
        child.close()
        self._connection, self._owner = parent, os.getpid()

    def stop(self) -> None:
        if self._process is not None and self._owner == os.getpid():
            self._process.kill()
            self._process.join(5)
        self._process = self._connection = None

    def call(self, scenario, limit_s: float = math.inf) -> tuple[dict, float]:
        if self._process is None or self._owner != os.getpid() or not self._process.is_alive():
            self._start()  # (a forked copy of this object must not share its parent's child)
        try:
            self._connection.send(scenario)
        except (BrokenPipeError, OSError):
            self.stop()
            raise PluginFailure(f"the plugin process died before the call (exit code {self._exitcode()})") from None
        wait = None if math.isinf(limit_s) else limit_s
        t0 = time.perf_counter()
        if not self._connection.poll(wait):
            self.stop()
            raise PluginFailure(f"exceeded its time limit of {limit_s:g} s and was stopped")
        try:
            reply = self._connection.recv()
        except (EOFError, OSError):
            code = self._exitcode()
            self.stop()
            raise PluginFailure(f"the plugin process died during the solve (exit code {code}) "
                                f"after {time.perf_counter() - t0:.3g} s") from None
        if reply[0] == "raised":
            raise PluginFailure(f"the plugin raised {reply[1]}")
        return reply[1], reply[2]

    def _exitcode(self):
        if self._process is None:
            return None
        self._process.join(1)
        return self._process.exitcode


_PLUGINS: dict[str, IsolatedPlugin] = {}


def isolated(spec: str, load) -> IsolatedPlugin:
    """The (per-process) isolated runner of plugin `spec`."""
    if spec not in _PLUGINS:
        _PLUGINS[spec] = IsolatedPlugin(spec, load)
    return _PLUGINS[spec]
