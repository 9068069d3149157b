"""`solve`: the paper's gradient algorithm (Sec. III) on one `Scenario`, as a `SolveResult`."""
from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numba.core.event import Listener, install_listener

from ocp import Scenario, SolveResult
from ocp import results as st

from . import algorithm as alg
from .compile_parallel import compile_in_processes, load_if_cached
from .model_dispatch import model_tag
from .problem_data import VARIANTS, pack, tag_of, variants

_DIRECTIONS = {"fletcher_reeves": alg.FLETCHER_REEVES, "polak_ribiere": alg.POLAK_RIBIERE,
               "steepest_descent": alg.STEEPEST_DESCENT, "scaled": alg.SCALED,
               "variable_metric": alg.VARIABLE_METRIC}
_NEVER = 2 ** 62   # restart_every of the variable-metric direction: no periodic restart
_EXIT_STATUS = {alg.EXIT_CONVERGED: st.CONVERGED, alg.EXIT_MAX_ITER: st.MAX_ITER,
                alg.EXIT_TIME_LIMIT: st.TIME_LIMIT, alg.EXIT_LINE_SEARCH_FAILED: st.LINE_SEARCH_FAILED,
                alg.EXIT_NUMERICAL: st.NUMERICAL_ERROR}
_LINE_SEARCHES = ("faithful", "fast")
_GUESSES = {"previous": alg.GUESS_PREVIOUS, "curvature": alg.GUESS_CURVATURE,
            "first_order": alg.GUESS_FIRST_ORDER}


@dataclass(frozen=True)
class PaperSolverOptions:
    """Options of the paper solver; an unknown option is a TypeError, a bad value a ValueError.

    Attributes
    ----------
    direction : str
        ``"variable_metric"`` (default): the variable-metric direction that Sec. III-C lists
        beside conjugate gradients, limited-memory BFGS from the last `vm_memory` steps and
        projected-gradient changes (`algorithm._variable_metric_direction`); a restart (-gamma,
        (22)) empties its memory, and it has no periodic restart unless `restart_every` is given.
        ``"fletcher_reeves"`` ((22)-(24), the paper's conjugate gradients; with
        ``line_search="faithful"`` the faithful variant), ``"polak_ribiere"``,
        ``"steepest_descent"`` or ``"scaled"``: the scaled version of (22)-(24) that Sec. III-C
        mentions, Shanno's scaled conjugate gradient (memoryless BFGS from the last step and
        projected-gradient change, `algorithm._scaled_direction`). Every direction goes through
        the same tests (sufficient negativity, sat blocking the descent) and restarts with (22).
        On the default suite's 190 scenarios and two perturbed copies each, the variable metric
        needs 3.3x fewer evaluations than Fletcher-Reeves in total (54,222 against 179,559) and
        at most 619 iterations where Fletcher-Reeves needs up to 1,567
        (benchmarks/bench_directions.py).
    eps : float
        Stop test of Step 6: ``<gamma, gamma> < eps`` with the scalar product (20). Default 1e-10,
        i.e. ||gamma||_2 < 1e-5, so "converged" implies ||gamma||_inf < 1e-5.
    max_iter : int
        Iteration limit (default 10000); the iterate reached is returned with status ``max_iter``.
        The paper's Step 6 has none; ill-conditioned problems need many: perturbed copies of the
        default suite's nl-unicycle_acc-025 (24 controls, Hessian condition ~1e5) take up to
        ~2100 iterations, convex-007 ~1900 (143,450 copies), so the old 2000 ended about 1 in 8,000
        of them at max_iter. Real time is bounded by `time_limit_s`, not by this.
    time_limit_s : float
        Wall-time limit (default inf); the best feasible iterate is returned with status
        ``time_limit`` (the anytime property of Sec. III-E).
    restart_b : float or None
        B of the sufficient-negativity test ``<p, gamma> <= -B ||p|| ||gamma||``. Default 0.1 for
        the conjugate directions, the paper's order of B for (23); 1e-6 for ``"variable_metric"``:
        its direction -H gamma (H positive definite) is a descent direction by construction and
        on ill-conditioned problems rightly makes an angle near 90 degrees with -gamma, which
        0.1 rejected (the memory emptied hundreds of times; 3x the iterations), so the test only
        guards against a direction broken by rounding.
    restart_every : int or None
        Periodic restart every this many iterations; default m·K (controls per horizon) for the
        conjugate directions, none for ``"variable_metric"``.
    vm_memory : int
        Pairs (step, projected-gradient change) the variable-metric direction keeps (at most
        max_iter + 1 are allocated: no more can be stored; default 20,
        the top of Nocedal & Wright's 3-20; with 5 the default suite's solves need 1.9x the
        evaluations, 103,887 against 54,222, benchmarks/bench_directions.py; each pair costs
        about 0.05 us per iteration at K·m = 40).
    line_search : str
        ``"fast"`` (default) or ``"faithful"``. ``"faithful"``: the search of Sec. III-D as the
        paper describes it (`line_search`): a first estimate by quadratic interpolation, doubling
        steps, interpolation on the bracket until it gains less than ls_ftol. ``"fast"``
        (`fast_search`, issue 15): the same kind of search (a quadratic first estimate, doubling,
        quadratic interpolation), but each trial is one fused evaluation of J and its gradient
        and the first trial that decreases enough (ls_c1, ls_eta; by the slope alone where the
        decrease is below J's rounding, 1e-12 relative) is the new iterate; it reaches
        the same optimum with about a fifth of the evaluations (benchmarks/bench_line_search.py).
    ls_max_evals : int
        Cost evaluations allowed per line search (default 40).
    ls_ftol : float
        Faithful line-search stop test: stop when an interpolation improves the best value by
        less than ls_ftol times the decrease reached along the line (default 1e-4).
    ls_c1 : float
        Fast line search: sufficient decrease phi(t) <= phi(0) + ls_c1 t phi'(0) (default 1e-4).
    ls_eta : float or None
        Fast line search: and |phi'(t)| <= ls_eta |phi'(0)| (default 0.1 for the conjugate
        directions, which need a near-exact search; 0.9 for ``"variable_metric"``, whose first
        trial, the quasi-Newton step 1, then usually passes; inf: sufficient
        decrease alone).
    ls_guess : str
        Fast line search, the first trial step: ``"curvature"`` (default; the minimiser of the
        parabola with phi'(0) and the curvature per ||p||^2 of the previous search),
        ``"previous"`` (the previous step) or ``"first_order"`` (the previous step times
        phi'_prev(0) / phi'(0)).
    ls_interpolation : str
        Fast line search, once the line minimum is exceeded: ``"cubic"`` (default: the cubic
        through the values and slopes at both ends, which the fused evaluations give) or
        ``"quadratic"`` (Sec. III-D: the parabola through phi(lo), phi'(lo), phi(t)).
    initial_step : float
        First trial step of the first line search, as the largest control change max|alpha p|
        (default 0.1, in control units); later faithful line searches start from the previous step.
    record_history : bool
        Keep J, ||gamma||_inf and u of every iterate in ``result.extra["history"]``.
    """

    direction: str = "variable_metric"
    eps: float = 1e-10
    max_iter: int = 10000
    time_limit_s: float = math.inf
    restart_b: float | None = None
    restart_every: int | None = None
    vm_memory: int = 20
    line_search: str = "fast"
    ls_max_evals: int = 40
    ls_ftol: float = 1e-4
    ls_c1: float = 1e-4
    ls_eta: float | None = None
    ls_guess: str = "curvature"
    ls_interpolation: str = "cubic"
    initial_step: float = 0.1
    record_history: bool = False

    def __post_init__(self):
        if self.direction not in _DIRECTIONS:
            raise ValueError(f"direction = {self.direction!r}; expected one of {sorted(_DIRECTIONS)}")
        if self.line_search not in _LINE_SEARCHES:
            raise ValueError(f"line_search = {self.line_search!r}; expected one of {sorted(_LINE_SEARCHES)}")
        if self.ls_guess not in _GUESSES:
            raise ValueError(f"ls_guess = {self.ls_guess!r}; expected one of {sorted(_GUESSES)}")
        if self.ls_interpolation not in ("quadratic", "cubic"):
            raise ValueError(f"ls_interpolation = {self.ls_interpolation!r}; expected 'quadratic' or 'cubic'")
        if not 0 < self.ls_c1 < 0.5:
            raise ValueError(f"ls_c1 = {self.ls_c1!r}; must be in (0, 0.5)")
        if not self.wolfe_eta > self.ls_c1:
            raise ValueError(f"ls_eta = {self.ls_eta!r}; must be > ls_c1")
        positive = {"eps": self.eps, "time_limit_s": self.time_limit_s, "initial_step": self.initial_step,
                    "ls_ftol": self.ls_ftol}
        for name, value in positive.items():
            if not (value > 0):
                raise ValueError(f"{name} = {value!r}; must be > 0")
        if not 0 < self.negativity_b < 1:
            raise ValueError(f"restart_b = {self.restart_b!r}; must be in (0, 1)")
        if int(self.max_iter) != self.max_iter or self.max_iter < 0:
            raise ValueError(f"max_iter = {self.max_iter!r}; must be an integer >= 0")
        if self.ls_max_evals < 3:
            raise ValueError(f"ls_max_evals = {self.ls_max_evals!r}; must be >= 3")
        if self.restart_every is not None and self.restart_every < 1:
            raise ValueError(f"restart_every = {self.restart_every!r}; must be >= 1 or None")
        if int(self.vm_memory) != self.vm_memory or self.vm_memory < 1:
            raise ValueError(f"vm_memory = {self.vm_memory!r}; must be an integer >= 1")
        counts = {"max_iter": self.max_iter, "ls_max_evals": self.ls_max_evals, "vm_memory": self.vm_memory,
                  "restart_every": self.restart_every or 1}
        for name, value in counts.items():   # the kernels' integers are 64-bit (audit 21: 2**63 was an OverflowError)
            if value > _NEVER:
                raise ValueError(f"{name} = {value!r}; must be <= 2**62")

    @cached_property
    def _kernel_options(self) -> tuple:
        """(head, tail): the entry point's arguments from the options, in its order, around the
        two that depend on the call (the restart period, `restart_period`, and the deadline).
        Each of the types the entry point was compiled for (an int eps or initial_step made numba
        compile a new entry point, 16 s, inside the solve's time limit), so that `_run` may call
        the compiled entry point directly. Cached on the (frozen) object, not a field, so that a
        solve does not rebuild them."""
        head = (_DIRECTIONS[self.direction], float(self.eps), int(self.max_iter), float(self.negativity_b))
        if self.line_search == "fast":
            tail = (self._pairs, int(self.ls_max_evals), float(self.ls_c1), float(self.wolfe_eta),
                    _GUESSES[self.ls_guess], self.ls_interpolation == "cubic", float(self.initial_step))
        else:
            tail = (self._pairs, int(self.ls_max_evals), float(self.ls_ftol), float(self.initial_step))
        return head, tail

    @property
    def _pairs(self) -> int:
        """The variable-metric memory to allocate: vm_memory, but no more pairs than the
        iterations can store; one (unused) for the other directions."""
        if self.direction != "variable_metric":
            return 1
        return int(min(self.vm_memory, self.max_iter + 1))

    @property
    def negativity_b(self) -> float:
        """restart_b, or its default for the direction."""
        if self.restart_b is not None:
            return self.restart_b
        return 1e-6 if self.direction == "variable_metric" else 0.1

    @property
    def wolfe_eta(self) -> float:
        """ls_eta, or its default for the direction."""
        if self.ls_eta is not None:
            return self.ls_eta
        return 0.9 if self.direction == "variable_metric" else 0.1

    def restart_period(self, controls_per_horizon: int) -> int:
        """restart_every, or its default: m·K for the conjugate directions, never for the variable metric."""
        if self.restart_every is not None:
            return int(self.restart_every)
        return _NEVER if self.direction == "variable_metric" else controls_per_horizon


_DEFAULT_OPTIONS = PaperSolverOptions()
# The paper's algorithm as written: conjugate gradients (22)-(24) and the search of Sec. III-D.
FAITHFUL = PaperSolverOptions(direction="fletcher_reeves", line_search="faithful")
_NO_HISTORIES = (np.empty(0), np.empty(0), np.empty((0, 0, 0)))  # J, ||gamma||, u of no iterate
_warmed: dict[tuple, float] = {}    # (model tag, p, part) compiled here -> seconds it took


def _tiny_scenario(model: str, p: int) -> Scenario:
    """A two-step scenario of `model` in `p` dimensions, one obstacle and a wall: it runs every
    kernel of the specialisation once."""
    from ocp import Mission, Obstacle, Vehicle
    from ocp.models import get_model
    spec = get_model(model)
    zeros, m = (0.0,) * p, spec.control_dim(p)
    extra = {"wheelbase": 1.0} if "wheelbase" in spec.vehicle_keys else {}
    wall_normal = (0.0, 1.0) + (0.0,) * (p - 2)
    lower, upper = tuple(-0.5 for _ in range(m)), tuple(0.5 for _ in range(m))
    return Scenario("compile", 2, 1.0, Vehicle(model, zeros, lower, upper, **extra),
                    Mission("reach_point", 1.0, (0.1,), target=(3.0,) + zeros[1:]),
                    (Obstacle("sphere" if p == 3 else "disc", (1.0, 0.5) + zeros[2:], zeros, (0.5,) * p),
                     Obstacle("wall", normal=wall_normal, offset=-3.0)))


class _CompileNotice(Listener):
    """One line on stderr when the first kernel actually compiles (numba raises no compile
    event when it loads a kernel from its cache)."""

    def __init__(self, what: str):
        self.what, self.said = what, False

    def on_start(self, event) -> None:
        if not self.said:
            self.said = True
            print(f"paper_solver: compiling the numba kernels for {self.what} (once: later runs load them "
                  "from the cache)", file=sys.stderr, flush=True)

    def on_end(self, event) -> None:
        pass


# What a warm-up can compile: each part is its own compiled entry point, compiled on first use.
PARTS = ("fast", "faithful", "gradient", "objective")


def _warm_part(tiny: Scenario, part: str) -> None:
    if part in _LINE_SEARCHES:
        _run(tiny, PaperSolverOptions(max_iter=2, line_search=part), None, tag_of(tiny))
    elif part == "gradient":
        gradient(tiny, np.zeros((2, tiny.control_dim)))
    else:
        from .objective import objective
        objective(tiny)(np.zeros(2 * tiny.control_dim))


def _load_or_compile(model: str, p: int, parts) -> None:
    """Load the `parts` of (model, p) from numba's disk cache, compiling here what is not there
    (a notice then)."""
    tag = model_tag(model)
    tiny = _tiny_scenario(model, p)
    with install_listener("numba:compile", _CompileNotice(f"{model}, p = {p}, in this process")):
        for part in parts:
            t1 = time.perf_counter()
            _warm_part(tiny, part)
            _warmed[(tag, p, part)] = time.perf_counter() - t1


# Compile in a child process and load here (`compile_parallel`: code compiled in the process that
# runs it ran 1.7x slower). False in the compiling children themselves.
COMPILE_IN_CHILD = True


def _warm_up(model: str, p: int, parts=PARTS) -> float:
    """Make the `parts` of the specialisation for (model, p) ready in this process, once: loaded
    from numba's disk cache, after compiling them into it in a child process if they are not
    there (a bundled model; a model registered at run time compiles here). The seconds this
    call took (0 when they were ready before)."""
    tag = model_tag(model)
    todo = [part for part in parts if (tag, p, part) not in _warmed]
    if not todo:
        return 0.0
    t0 = time.perf_counter()
    if COMPILE_IN_CHILD and (model, p) in VARIANTS and not load_if_cached(_load_or_compile, model, p, todo):
        compile_in_processes([(model, p)], todo, 1)
    _load_or_compile(model, p, todo)
    return time.perf_counter() - t0


def compile_kernels(models=None, parts=PARTS, pairs=None, jobs: int = 1) -> float:
    """Compile (or load from the on-disk cache) the kernels of every specialisation (the
    (model, p) pairs of `problem_data.variants`, or of the named `models`, or the given `pairs`)
    once: the compiled entry points of `parts` (default all: both line searches of `solve`,
    `gradient` and `objective`); returns the seconds this call took (0 when all were done
    before). A solve compiles only what it uses; this is for compiling ahead (at install,
    before a pool forks). jobs > 1: the bundled models' pairs that are not in the disk cache are
    compiled in up to `jobs` child processes first (`compile_parallel`), then loaded here."""
    if pairs is None:
        pairs = [(model, p) for model, p in variants() if models is None or model in models]
    t0 = time.perf_counter()
    todo = [(model, p) for model, p in pairs if any((model_tag(model), p, part) not in _warmed for part in parts)]
    if COMPILE_IN_CHILD and jobs > 1 and len(todo) > 1:
        bundled = set(VARIANTS)
        missing = [pair for pair in todo if pair in bundled and not load_if_cached(_load_or_compile, *pair, parts)]
        compile_in_processes(missing, parts, jobs)
    for model, p in todo:
        _warm_up(model, p, parts)
    return time.perf_counter() - t0 if todo else 0.0


def ready_kernels() -> list[tuple[str, int, str]]:
    """(model, p, part) of every compiled entry point this process has made ready."""
    return sorted((tag._numba_type_.model, p, part) for tag, p, part in _warmed)


def load_cached_kernels(kernels) -> None:
    """Make ready those of `kernels` ((model, p, part), e.g. another process's `ready_kernels`)
    that numba's disk cache holds, compiling nothing (the plugin host: its children start with
    the kernels their verifier process has)."""
    from ocp.models import MODELS
    for model, p, part in kernels:
        if model in MODELS and part in PARTS and (model_tag(model), p, part) not in _warmed:
            load_if_cached(_load_or_compile, model, int(p), [part])


def _warm_start(scenario: Scenario, warm_start) -> np.ndarray:
    K, m = scenario.horizon, scenario.control_dim
    w = np.asarray(warm_start, dtype=float)
    if w.shape != (K, m):
        raise ValueError(f"warm_start has shape {w.shape}; expected (K, m) = ({K}, {m})")
    if not np.all(np.isfinite(w)):
        raise ValueError("warm_start contains non-finite values")
    v = scenario.vehicle
    # an infeasible warm start is projected onto the box; a new array in C order, the layout the
    # kernels' borrowed views of it assume (a Fortran-ordered warm start stays Fortran under clip)
    return np.ascontiguousarray(np.clip(w, v.u_min, v.u_max))


# (entry point, tag, p, n, m) -> the compiled entry point's own wrapper: what numba's dispatcher
# would choose for those arguments, called without typing them again (`_entry`)
_ENTRIES: dict[tuple, object] = {}


def _entry(dispatcher, key: tuple, args: tuple):
    """The compiled function `dispatcher` runs for `args`, found once per `key`.

    numba's dispatcher types every argument of every call to pick the compiled version; for the
    22 arguments of the entry points (the model tag and the packed tuple among them) that is
    about 9,000 machine instructions, a third of the Python side of a Table I solve. The key
    (entry point, tag, p, n, m) fixes every argument's type: `pack` and `_kernel_options` make
    each one the same Python type whatever the scenario and options, and the arrays are made
    here, float64 and C-ordered. Where numba does not expose the compiled version (another
    numba), the dispatcher itself is used."""
    try:
        compiled = dispatcher.overloads[tuple(dispatcher.typeof_pyval(a) for a in args)].entry_point
    except (AttributeError, KeyError):
        compiled = dispatcher
    _ENTRIES[key] = compiled
    return compiled


def _run(scenario: Scenario, options: PaperSolverOptions, warm_start, tag) -> SolveResult:
    t0 = time.perf_counter()
    deadline = time.monotonic() + float(options.time_limit_s)  # the clock the compiled loop reads; a float64
    packed = pack(scenario)
    K, p, n, m = packed[0], len(packed[2]), len(packed[3]), len(packed[4])
    cold = warm_start is None
    u = np.empty((K, m)) if cold else _warm_start(scenario, warm_start)  # cold: Step 1, compiled
    x = np.empty((K + 1, n))
    record = options.record_history
    if record:
        history = (np.empty(options.max_iter + 1), np.empty(options.max_iter + 1),
                   np.empty((options.max_iter + 1, K, m)))
    else:
        history = _NO_HISTORIES
    head, tail = options._kernel_options
    work = np.empty(alg.workspace_size(K, m, n, tail[0]))  # the iteration's arrays, held here for the call
    dispatcher = alg.solve_fast_packed if options.line_search == "fast" else alg.solve_faithful_packed
    args = (tag, packed, u, x, work, cold, *head, options.restart_period(m * K), *tail, deadline, *history)
    key = (dispatcher, tag, p, n, m)
    entry = _ENTRIES.get(key)
    if entry is None:
        code, nit, nfev, njev, restarts, J, gg, ginf, probes = dispatcher(*args)  # typed (and compiled) here
        _entry(dispatcher, key, args)
    else:
        code, nit, nfev, njev, restarts, J, gg, ginf, probes = entry(*args)
    elapsed = time.perf_counter() - t0
    extra = {"pg_inner": gg, "restarts": restarts, "symmetry_probes": probes}
    if record:
        hist_J, hist_pg, hist_u = history
        extra["history"] = {"cost": hist_J[: nit + 1].copy(), "projected_gradient_inf": hist_pg[: nit + 1].copy(),
                            "u": hist_u[: nit + 1].copy()}
    # positional, in the field order (solver, status, u, x, cost, nit, nfev, njev, solve_time_s,
    # setup_time_s, message, projected_gradient_inf, lam_dyn, lam_u, extra): half the
    # instructions of the keywords (6,700 against 12,600), which every solve pays
    return SolveResult("paper", _EXIT_STATUS[code], u, x, J, nit, nfev, njev, elapsed, 0.0,
                       f"exit after {nit} iterations", ginf, None, None, extra)


def solve(scenario: Scenario, *, options: PaperSolverOptions | None = None, warm_start=None) -> SolveResult:
    """Solve the OCP of `scenario` by the gradient algorithm of Sec. III.

    Parameters
    ----------
    scenario : Scenario
    options : PaperSolverOptions, optional
    warm_start : array_like, shape (K, m), optional
        Initial controls (projected onto the box); default the desired motion (Sec. III-B).

    Returns
    -------
    SolveResult
        ``solver="paper"``; ``setup_time_s`` is the time this call spent compiling (or loading
        from the cache) the kernels of the scenario's specialisation (model, p), 0 when this
        process had done it before; ``solve_time_s`` excludes it. ``extra`` has ``pg_inner``
        (<gamma,gamma>), ``restarts``, ``symmetry_probes`` (0 or 1: whether the stop test held
        with exactly-zero gradient components and J was probed along them, see
        `algorithm._symmetry_probe`) and, on request, ``history``.
    """
    options = options or _DEFAULT_OPTIONS
    model, p = scenario.vehicle.model, len(scenario.vehicle.x0)
    tag = model_tag(model)
    setup = 0.0 if (tag, p, options.line_search) in _warmed else _warm_up(model, p, (options.line_search,))
    result = _run(scenario, options, warm_start, tag)
    result.setup_time_s = setup
    return result


def initial_controls(scenario: Scenario) -> np.ndarray:
    """The default initial guess of Step 1 (Sec. III-B): the desired motion ignoring obstacles,
    projected onto the box; shape (K, m). `solve` starts from it when given no warm start."""
    return solve(scenario, options=PaperSolverOptions(max_iter=0)).u


def gradient(scenario: Scenario, u) -> tuple[float, np.ndarray, np.ndarray]:
    """J(u), the gradient (16) and the projected gradient (19) by the compiled costate kernels.

    Returns
    -------
    cost : float
    g, gamma : ndarray, shape (K, m)
    """
    packed, tag = pack(scenario), tag_of(scenario)
    u = np.ascontiguousarray(u, dtype=float)
    K, m, n = scenario.horizon, len(packed[4]), len(packed[3])
    if u.shape != (K, m):
        raise ValueError(f"u has shape {u.shape}; expected ({K}, {m})")
    x = np.empty((K + 1, n))
    lam = np.empty((K + 1, n))
    g = np.empty((K, m))
    gamma = np.empty((K, m))
    J = alg.gradient_packed(tag, packed, u, x, lam, g, gamma)
    return J, g, gamma
