"""Peer solvers of issue 15, beside the paper solver, IPOPT and L-BFGS-B (benchmarks.runners).

Every peer is optional: it is installed by ``make bench`` (the ``bench`` extra,
``pip install -e ".[bench]"``, and ``.venv-acados``) or not at all, and `availability(name)` says whether it can run here
and, if not, exactly why. Each solves the project's OCP as the project writes it in CasADi
symbols (`nlp_reference.symbolic`), with the scenario's numbers as parameters, so one build
serves a problem structure:

- ``fatrop``: FATROP through CasADi's ``nlpsol`` on the multiple-shooting NLP ordered stage
  by stage (benchmarks.peers.stagewise);
- ``open``: OpEn (``opengen``): PANOC on the single-shooting J(u) with the box, generated as a
  Rust crate, built by cargo and cached under ``.bench_cache/open/`` (benchmarks.peers.open_engine);
- ``acados``: ``comma-deps-acados`` (PyPI) in a venv of its own, ``.venv-acados`` (its vendored
  casadi would replace the project's), driven as a child process; SQP on the stage-wise OCP
  (benchmarks.peers.acados_peer, benchmarks/peers/acados_child.py).
"""
from __future__ import annotations

import importlib

PEERS = ("fatrop", "open", "acados")
_MODULES = {"fatrop": "stagewise", "open": "open_engine", "acados": "acados_peer"}


class PeerUnavailable(RuntimeError):
    """A peer cannot run (not installed, or its build failed); the message says why."""


def _module(name: str):
    if name not in _MODULES:
        raise ValueError(f"unknown peer {name!r}; known: {list(PEERS)}")
    return importlib.import_module(f"{__name__}.{_MODULES[name]}")


def availability(name: str) -> tuple[bool, str]:
    """(True, version text) when peer `name` can run here, else (False, the reason)."""
    return _module(name).availability()


def runner_class(name: str):
    """The benchmark runner class of peer `name` (constructor ``(scenario, u0)``, see runners.Run)."""
    return _module(name).Runner
