"""OpEn (Optimization Engine, ``opengen``) on the project's single-shooting OCP.

OpEn's PANOC minimises a smooth cost over a set with a cheap projection; here the cost is the
project's J(u) of SPEC §1.2 in CasADi symbols (`nlp_reference.symbolic.rollout` and
`cost_expression`, x simulated from u as in `single_shooting`), the set the control box
(`opengen.constraints.Rectangle`) and the scenario's numbers the OpEn parameter vector
(`nlp_reference.parameters`). No outer (augmented-Lagrangian) loop is needed: there are no
constraints besides the box.

``opengen`` writes a Rust crate and its Python bindings; this module builds them with cargo
(crates from crates.io) into ``.bench_cache/open/`` (``OCP_BENCH_CACHE`` overrides the root),
one solver per key = (structure, box, solver settings, opengen version): the box is a constant
of the generated code, the rest are parameters. All builds share one cargo target directory,
so only the first compiles OpEn's dependencies (about 1.5 min on 2 cores; later ones 10-30 s).
A built solver is loaded, never rebuilt.

Timed: the whole ``solver.run(p, initial_guess)`` call of the bindings (as the paper solver's
whole call). OpEn reports iterations (PANOC's inner ones) but not how many times it evaluated J
or its gradient (nfev = njev = -1: not reported).
"""
from __future__ import annotations

import contextlib
import fcntl
import hashlib
import importlib.machinery
import importlib.util
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import casadi as ca
import numpy as np

from nlp_reference.parameters import parameter_layout, parameter_values
from nlp_reference.symbolic import cost_expression, rollout
from ocp import Scenario
from ocp import results as R

from . import PeerUnavailable
from ..runners import Run

# PANOC stops when its fixed-point residual ||u - Π(u - γ∇J)|| is below `tolerance`; that is γ
# (its step, about 1/L) times a projected gradient, so 1e-5 there is far looser than the paper
# solver's ||γ||₂ < 1e-5. 5e-7 is the loosest of 1e-5, 1e-6, 5e-7, 2e-7, 1e-7 at which every
# OpEn answer on Table I and the figures has ||γ||∞ <= 1e-5 by the AD check (at 1e-6 fig2a
# ended at 2.2e-5; 2e-7 doubles the iterations). initial = final tolerance: one inner solve,
# no outer loop (there is nothing for it to do without F1/F2 constraints).
SOLVER_SETTINGS = {"tolerance": 5e-7, "lbfgs_memory": 10, "max_inner_iterations": 20000}
_STATUS = {"Converged": R.CONVERGED, "NotConvergedIterations": R.MAX_ITER,
           "NotConvergedOutOfTime": R.TIME_LIMIT, "NotFiniteComputation": R.NUMERICAL_ERROR}


def cache_root() -> Path:
    """``$OCP_BENCH_CACHE/open`` or ``<repository>/.bench_cache/open``."""
    root = os.environ.get("OCP_BENCH_CACHE") or Path(__file__).resolve().parents[2] / ".bench_cache"
    return Path(root) / "open"


def availability() -> tuple[bool, str]:
    """(True, "opengen X, cargo Y") when both are here, else (False, which is missing)."""
    try:
        import opengen  # noqa: F401
        from importlib.metadata import version
        og_version = version("opengen")
    except ImportError:
        return False, "opengen not installed (pip install -e \".[bench]\")"
    cargo = shutil.which("cargo")
    if cargo is None:
        return False, f"opengen {og_version} installed but cargo is not on PATH (OpEn builds a Rust crate)"
    out = subprocess.run([cargo, "--version"], capture_output=True, text=True)
    return True, f"opengen {og_version}, {out.stdout.strip() or 'cargo'}"


def cost_functions(structure: tuple):
    """(u, p, J) in CasADi SX: the single-shooting cost of `structure` handed to OpEn."""
    _model, _mission, K, p, _shapes = structure
    layout = parameter_layout(structure)
    u = ca.SX.sym("u", K * p)
    P = ca.SX.sym("p", layout.size)
    par = layout.unpack(P)
    J = cost_expression(structure, rollout(structure, u, par), [u[k * p:(k + 1) * p] for k in range(K)], par)
    return u, P, J


def solver_key(scenario: Scenario) -> tuple[str, str]:
    """(name, key text) of the build that serves `scenario`: its structure and box."""
    from importlib.metadata import version
    key = repr((scenario.structure, tuple(scenario.u_lower.reshape(-1).round(15)),
                tuple(scenario.u_upper.reshape(-1).round(15)), sorted(SOLVER_SETTINGS.items()),
                version("opengen")))
    return "ocp_" + hashlib.sha1(key.encode()).hexdigest()[:12], key


def built_path(scenario: Scenario) -> Path:
    """Where the compiled bindings of `scenario`'s build are (or will be)."""
    name, _ = solver_key(scenario)
    return cache_root() / name / f"{name}.so"


@contextlib.contextmanager
def _lock(root: Path):
    root.mkdir(parents=True, exist_ok=True)
    with open(root / ".lock", "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def _build(scenario: Scenario, name: str, key: str, log=print) -> None:
    import opengen as og
    root = cache_root()
    u, P, J = cost_functions(scenario.structure)
    box = og.constraints.Rectangle(list(scenario.u_lower.reshape(-1)), list(scenario.u_upper.reshape(-1)))
    problem = og.builder.Problem(u, P, J).with_constraints(box)
    build = (og.config.BuildConfiguration().with_build_directory(str(root)).with_build_mode("release")
             .with_build_python_bindings())
    meta = og.config.OptimizerMeta().with_optimizer_name(name)
    s = SOLVER_SETTINGS
    config = (og.config.SolverConfiguration().with_tolerance(s["tolerance"]).with_initial_tolerance(s["tolerance"])
              .with_lbfgs_memory(s["lbfgs_memory"]).with_max_inner_iterations(s["max_inner_iterations"])
              .with_max_outer_iterations(1))
    builder = og.builder.OpEnOptimizerBuilder(problem, meta, build, config).with_verbosity_level(0)
    builder.with_generate_not_build_flag(True).build()      # code only; cargo below, shared target dir
    crate = root / name / f"python_bindings_{name}"
    env = dict(os.environ, CARGO_TARGET_DIR=str(root / "target"))
    log(f"    OpEn: cargo build --release of {name} ({scenario.structure[:4]}, {len(scenario.obstacles)} obstacles)")
    t0 = time.perf_counter()
    proc = subprocess.run(["cargo", "build", "--release", "-q"], cwd=crate, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        tail = " | ".join((proc.stderr or proc.stdout).strip().splitlines()[-5:])
        raise PeerUnavailable(f"OpEn: cargo build of {name} failed: {tail}")
    shutil.copyfile(root / "target" / "release" / f"lib{name}.so", root / name / f"{name}.so")
    (root / name / "key.txt").write_text(key + "\n")
    log(f"    OpEn: built {name} in {time.perf_counter() - t0:.0f} s")


def load_solver(scenario: Scenario, build: bool = True, log=print):
    """The OpEn solver object of `scenario`'s build; (solver, seconds spent building).

    Loads the cached build, else builds it (``build=True``) or raises `PeerUnavailable`.
    """
    ok, why = availability()
    if not ok:
        raise PeerUnavailable(why)
    name, key = solver_key(scenario)
    path = built_path(scenario)
    t0 = time.perf_counter()
    if not path.exists():
        if not build:
            raise PeerUnavailable(f"no cached OpEn build {name} for this structure under {cache_root()}")
        with _lock(cache_root()):
            if not path.exists():
                _build(scenario, name, key, log)
    module = sys.modules.get(name)
    if module is None:
        spec = importlib.util.spec_from_file_location(name, path, loader=importlib.machinery.ExtensionFileLoader(name, str(path)))
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        sys.modules[name] = module
    return module.solver(), time.perf_counter() - t0


class Runner:
    """OpEn's PANOC on the single-shooting J(u) over the box, started at u0."""

    solver = "open"

    def __init__(self, scenario: Scenario, u0: np.ndarray, build: bool = True):
        self.engine, self.setup_s = load_solver(scenario, build)
        self.p = [float(v) for v in parameter_values(scenario)]
        self.u0 = [float(v) for v in np.asarray(u0, dtype=float).reshape(-1)]
        self.shape = np.shape(u0)

    def __call__(self) -> Run:
        t0 = time.perf_counter()
        response = self.engine.run(p=self.p, initial_guess=self.u0)
        t = time.perf_counter() - t0
        if not response.is_ok():   # an error object (message, code) instead of a solution
            return Run(self.solver, t, t, R.ERROR, float("nan"), -1, -1, -1, np.full(self.shape, np.nan))
        r = response.get()
        status = _STATUS.get(str(r.exit_status), R.ERROR)
        return Run(self.solver, t, t, status, float(r.cost), int(r.num_inner_iterations), -1, -1,
                   np.asarray(r.solution, dtype=float).reshape(self.shape))
