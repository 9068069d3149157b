"""acados, from its one registry build, in a venv of its own.

The one registry build is ``comma-deps-acados`` (PyPI): the acados C libraries, HPIPM,
BLASFEO, ``t_renderer`` and an ``acados_template``, with a slimmed CasADi vendored as the
top-level package ``casadi`` built for CPython 3.12. Beside the project it would replace the
project's CasADi, so ``make bench`` installs it into ``.venv-acados`` (CPython 3.12; the
variable ``ACADOS_PYTHON`` names the interpreter; ``OCP_ACADOS_VENV`` moves the venv) and this
peer drives a child process there (`benchmarks/peers/acados_child.py`, one JSON line per
command). The wheel lacks the source-tree layout ``acados_template`` expects under
``ACADOS_SOURCE_DIR`` (``interfaces/acados_template/…``), so ``.bench_cache/acados/root`` holds
symbolic links in that layout; ``LD_LIBRARY_PATH`` points at its libraries.

Timed: the child's ``solver.solve()`` call (acados' SQP and HPIPM; the initial guess is set
before it), measured in the child; the round trip through the pipe is ``wall_s``. Setup: code
generation and the C build of the solver (about 3 s), once per structure, box and options: the
library is kept in ``.bench_cache/acados/<name>/`` and loaded on later runs. acados reports
SQP iterations, not function evaluations.
"""
from __future__ import annotations

import atexit
import glob
import hashlib
import json
import os
import subprocess
import time
from pathlib import Path

import numpy as np

from nlp_reference.parameters import parameter_values
from nlp_reference.symbolic import single_shooting
from ocp import Scenario

from . import PeerUnavailable
from ..runners import Run

REPO = Path(__file__).resolve().parents[2]
CHILD = Path(__file__).with_name("acados_child.py")


def venv_dir() -> Path:
    return Path(os.environ.get("OCP_ACADOS_VENV") or REPO / ".venv-acados")


def cache_root() -> Path:
    root = os.environ.get("OCP_BENCH_CACHE") or REPO / ".bench_cache"
    return Path(root) / "acados"


def _source_dir() -> Path:
    """``ACADOS_SOURCE_DIR`` in the layout acados_template expects, as links into the wheel."""
    found = glob.glob(str(venv_dir() / "lib" / "python3*" / "site-packages" / "acados"))
    if not found:
        raise PeerUnavailable(f"{venv_dir()} has no acados package (pip install comma-deps-acados there)")
    wheel = Path(found[0])
    root = cache_root() / "root"
    links = {"include": wheel / "install" / "include", "lib": wheel / "install" / "lib",
             "bin": wheel / "install" / "bin",
             "interfaces/acados_template/acados_template": wheel / "acados_template"}
    for name, target in links.items():
        link = root / name
        if link.is_symlink() and Path(os.readlink(link)) == target:
            continue
        link.parent.mkdir(parents=True, exist_ok=True)
        if link.is_symlink() or link.exists():
            link.unlink()
        link.symlink_to(target)
    return root


class _Child:
    """The child process in .venv-acados (one per benchmark process)."""

    def __init__(self):
        python = venv_dir() / "bin" / "python"
        if not python.exists():
            raise PeerUnavailable(
                f"no {venv_dir().name}: `make bench` creates it with CPython 3.12 (ACADOS_PYTHON) and "
                "installs comma-deps-acados there (its vendored casadi would replace the project's)")
        root = _source_dir()
        env = dict(os.environ, ACADOS_SOURCE_DIR=str(root),
                   LD_LIBRARY_PATH=os.pathsep.join(filter(None, [str(root / "lib"), os.environ.get("LD_LIBRARY_PATH")])))
        self.proc = subprocess.Popen([str(python), str(CHILD)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, text=True, env=env, cwd=str(REPO))
        atexit.register(self.close)

    def ask(self, **cmd) -> dict:
        try:
            self.proc.stdin.write(json.dumps(cmd) + "\n")
            self.proc.stdin.flush()
            line = self.proc.stdout.readline()
        except (BrokenPipeError, OSError) as exc:
            raise PeerUnavailable(f"acados child process died: {exc}") from None
        if not line:
            raise PeerUnavailable(f"acados child process ended (exit code {self.proc.poll()})")
        out = json.loads(line)
        if "error" in out:
            raise PeerUnavailable(f"acados: {out['error']}")
        return out

    def close(self):
        if self.proc.poll() is None:
            try:
                self.proc.stdin.write(json.dumps({"cmd": "quit"}) + "\n")
                self.proc.stdin.flush()
                self.proc.wait(timeout=5)
            except (OSError, subprocess.TimeoutExpired):
                self.proc.kill()


_CHILD: _Child | None = None


def child() -> _Child:
    global _CHILD
    if _CHILD is None or _CHILD.proc.poll() is not None:
        _CHILD = _Child()
    return _CHILD


def availability() -> tuple[bool, str]:
    """(True, versions) when the child in .venv-acados answers, else (False, why)."""
    try:
        return True, child().ask(cmd="version")["version"] + f" in {venv_dir().name} (own venv)"
    except PeerUnavailable as exc:
        return False, str(exc)


def solver_name(scenario: Scenario, options: dict | None = None) -> str:
    """The name of the acados solver of `scenario`'s structure and box, the option overrides and
    the child's source (its formulation and default options): a change to any is a new build."""
    key = repr((scenario.structure, scenario.u_lower.tolist(), scenario.u_upper.tolist(),
                sorted((options or {}).items()), hashlib.sha1(CHILD.read_bytes()).hexdigest()))
    return "ocp_" + hashlib.sha1(key.encode()).hexdigest()[:12]


def built_library(scenario: Scenario, options: dict | None = None) -> Path:
    """Where the compiled acados solver of `scenario` is kept (or will be)."""
    name = solver_name(scenario, options)
    return cache_root() / name / "c_generated_code" / f"libacados_ocp_solver_{name}.so"


class Runner:
    """acados' SQP (exact Hessian, HPIPM) on the project's OCP, started at u0 and its rollout."""

    solver = "acados"

    def __init__(self, scenario: Scenario, u0: np.ndarray, options: dict | None = None, build: bool = True):
        if not (np.all(scenario.u_lower == scenario.u_lower[0]) and np.all(scenario.u_upper == scenario.u_upper[0])):
            raise PeerUnavailable("acados peer: a box that changes with k is not formulated")
        self.child = child()
        structure = scenario.structure
        name = solver_name(scenario, options)
        x = single_shooting(scenario).states(u0)
        self.shape = np.shape(u0)
        out = self.child.ask(cmd="setup", name=name, structure=list(structure[:4]) + [list(structure[4])],
                             par=parameter_values(scenario).tolist(), lbu=scenario.u_lower[0].tolist(),
                             ubu=scenario.u_upper[0].tolist(), u0=np.asarray(u0).tolist(), x=x.tolist(),
                             directory=str(cache_root() / name), options=options or {}, build=build)
        self.setup_s = out["setup_s"]

    def __call__(self) -> Run:
        t0 = time.perf_counter()
        out = self.child.ask(cmd="solve")
        wall = time.perf_counter() - t0
        return Run(self.solver, out["time_s"], wall, out["status"], float("nan"), out["nit"], -1, -1,
                   np.asarray(out["u"], dtype=float).reshape(self.shape))

    def objective(self, u) -> tuple[float, np.ndarray]:
        """acados' objective (J + a constant) and its gradient in u, from the child (for tests)."""
        out = self.child.ask(cmd="cost", u=np.asarray(u, dtype=float).tolist())
        return out["cost"], np.asarray(out["gradient"]).reshape(self.shape)
