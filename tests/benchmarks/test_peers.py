"""The peers of issue 15 (benchmarks.peers): each peer's problem against the project's evaluator
(cost and gradient), a solve judged by the verdict rule, the verdict rule itself, and the
report's peer section. A peer that is absent here skips with the reason it gives; nothing is
timed, and nothing builds a Rust solver unless OCP_BENCH_BUILD=1 (an OpEn solve otherwise runs
only from a build cached by `make bench`)."""
import os

import casadi as ca
import numpy as np
import pytest

from benchmarks import peers
from benchmarks.accuracy import (NOT_CONVERGED, OTHER_MINIMUM, SAME_OPTIMUM, VERDICT_BOUND_TOL, bound_violation,
                                 cost, stationarity, verdict)
from benchmarks.csvio import write_rows
from benchmarks.peers import PeerUnavailable, open_engine, stagewise
from benchmarks.report import build
from benchmarks.runners import runners_for
from nlp_reference.parameters import parameter_values
from nlp_reference.symbolic import single_shooting
from ocp import evaluate_cost, load_bundled
from paper_solver import initial_controls, solve

GRAD_RTOL, GRAD_ATOL = 1e-6, 1e-8    # AD gradient against central differences of the evaluator
COST_RTOL = 1e-12                    # the peer's J(u) against the evaluator: the same sum
FD_STEP = 1e-6
SCENARIOS = ["table1-complex-2", "fig1", "fig2a", "fig3"]   # Missions 1-3, walls and ellipses


def _require(name):
    ok, why = peers.availability(name)
    if not ok:
        pytest.skip(f"peer {name} absent: {why}")


def _evaluator_gradient(scenario, u):
    g = np.zeros(u.size)
    flat = u.reshape(-1)
    for i in range(flat.size):
        e = np.zeros_like(flat)
        e[i] = FD_STEP
        g[i] = (evaluate_cost(scenario, (flat + e).reshape(u.shape)) -
                evaluate_cost(scenario, (flat - e).reshape(u.shape))) / (2 * FD_STEP)
    return g.reshape(u.shape)


def _test_point(scenario):
    rng = np.random.default_rng(7)
    u = initial_controls(scenario) + rng.normal(0.0, 0.3, scenario.u_lower.shape)
    return np.clip(u, scenario.u_lower, scenario.u_upper)


# ---------------------------------------------------------------- the verdict rule
@pytest.mark.parametrize("ref, st_ref, other, st_other, expected", [
    (1.0, True, 1.0 + 5e-7, True, SAME_OPTIMUM),
    (1.0, True, 0.9, True, OTHER_MINIMUM),
    (1.0, True, 1.0, False, NOT_CONVERGED),       # same cost, but the peer is not stationary
    (1.0, False, 1.0, True, NOT_CONVERGED),       # the paper solver is not stationary
    (1.0, True, float("nan"), True, NOT_CONVERGED),
    (1e-3, True, 1e-3 + 2e-6, True, OTHER_MINIMUM),   # |ΔJ| > 1e-6·max(1, |J|)
])
def test_verdict_classes(ref, st_ref, other, st_other, expected):
    assert verdict(ref, st_ref, other, st_other) == expected


def test_stationarity_is_the_ad_check_and_refuses_a_u_outside_the_box():
    s = load_bundled("table1-complex-1")
    u = solve(s).u
    pg, ok = stationarity(s, u)
    assert ok and pg <= 1e-5
    assert not stationarity(s, initial_controls(s))[1]                      # the start is not a minimum
    outside = u.copy()
    outside[0, 0] = s.u_upper[0, 0] + 10 * VERDICT_BOUND_TOL
    assert bound_violation(s, outside) == pytest.approx(10 * VERDICT_BOUND_TOL)
    assert stationarity(s, outside) == (pytest.approx(np.nan, nan_ok=True), False)
    assert not stationarity(s, np.full_like(u, np.nan))[1]
    assert not stationarity(s, u[:-1])[1]                                   # wrong shape


# ---------------------------------------------------------------- FATROP
def test_fatrop_problem_is_the_project_ocp_in_stage_order():
    """At any u and its simulated states (feasible w), the stage-ordered NLP's J equals the
    evaluator's and its gradient on u, reduced through the dynamics, the evaluator's."""
    for name in SCENARIOS:
        s = load_bundled(name)
        w, P, J, g, equality = stagewise.stagewise_expressions(s.structure)
        K, n, m = s.horizon, len(s.initial_state), s.control_dim
        assert all(equality) and g.shape[0] == (K + 1) * n
        nlp = stagewise.stagewise(s.structure)
        u = _test_point(s)
        x = single_shooting(s).states(u)
        wv, pv = nlp.pack(u, x), parameter_values(s)
        f = ca.Function("f", [w, P], [J, g])
        Jv, gv = (np.asarray(v).ravel() for v in f(wv, pv))
        np.testing.assert_allclose(Jv[0], evaluate_cost(s, u), rtol=COST_RTOL)
        np.testing.assert_allclose(gv, 0.0, atol=1e-12)                      # w is feasible
        u2, x2 = nlp.unpack(wv)
        np.testing.assert_array_equal(u2, u)
        np.testing.assert_array_equal(x2, x)
        # reduced gradient: dJ/du along the manifold g = 0, by the implicit function theorem
        jac = ca.Function("jacobians", [w, P], [ca.jacobian(J, w), ca.jacobian(g, w)])
        dJ, dg = (np.asarray(v) for v in jac(wv, pv))
        u_idx = np.concatenate([np.arange(k * (n + m) + n, k * (n + m) + n + m) for k in range(K)])
        x_idx = np.setdiff1d(np.arange(wv.size), u_idx)
        lam = np.linalg.solve(dg[:, x_idx].T, -dJ[0, x_idx])
        reduced = (dJ[0, u_idx] + lam @ dg[:, u_idx]).reshape(K, m)
        np.testing.assert_allclose(reduced, _evaluator_gradient(s, u), rtol=GRAD_RTOL, atol=GRAD_ATOL * 100)


def test_fatrop_reaches_the_paper_solvers_optimum():
    _require("fatrop")
    s = load_bundled("table1-complex-1")
    run = runners_for(s, ("fatrop",))["fatrop"]()
    ref = solve(s)
    assert run.status == "converged" and run.nit > 0 and run.nfev > 0
    st_ref, st = stationarity(s, ref.u)[1], stationarity(s, run.u)[1]
    assert verdict(cost(s, ref.u), st_ref, cost(s, run.u), st) == SAME_OPTIMUM


# ---------------------------------------------------------------- OpEn
@pytest.mark.parametrize("name", SCENARIOS)
def test_open_cost_and_gradient_are_the_evaluators(name):
    """The J(u) handed to opengen (CasADi, no opengen needed) against the evaluator."""
    s = load_bundled(name)
    u_sym, P, J = open_engine.cost_functions(s.structure)
    f = ca.Function("f", [u_sym, P], [J, ca.gradient(J, u_sym)])
    u = _test_point(s)
    Jv, gv = f(u.reshape(-1), parameter_values(s))
    np.testing.assert_allclose(float(Jv), evaluate_cost(s, u), rtol=COST_RTOL)
    np.testing.assert_allclose(np.asarray(gv).reshape(u.shape), _evaluator_gradient(s, u),
                               rtol=GRAD_RTOL, atol=GRAD_ATOL * 100)


def test_open_build_key_is_the_structure_and_box():
    a, b = load_bundled("table1-easy-2"), load_bundled("table1-complex-2")   # same structure and box
    c = load_bundled("table1-complex-3")
    if not open_engine.availability()[0]:
        pytest.skip(f"peer open absent: {open_engine.availability()[1]}")
    assert open_engine.solver_key(a)[0] == open_engine.solver_key(b)[0] != open_engine.solver_key(c)[0]


def test_open_reaches_the_paper_solvers_optimum():
    _require("open")
    s = load_bundled("table1-complex-1")
    build = os.environ.get("OCP_BENCH_BUILD") == "1"
    if not build and not open_engine.built_path(s).exists():
        pytest.skip(f"no cached OpEn build for {s.name} under {open_engine.cache_root()} "
                    "(run `make bench`, or OCP_BENCH_BUILD=1 to build it here, ~1.5 min the first time)")
    run = open_engine.Runner(s, initial_controls(s), build=build)()
    ref = solve(s)
    assert run.status == "converged" and run.nit > 0
    assert verdict(cost(s, ref.u), stationarity(s, ref.u)[1], cost(s, run.u), stationarity(s, run.u)[1]) == SAME_OPTIMUM


def test_open_without_a_build_is_unavailable_not_a_crash(tmp_path, monkeypatch):
    _require("open")
    monkeypatch.setenv("OCP_BENCH_CACHE", str(tmp_path))
    s = load_bundled("table1-easy-1")
    with pytest.raises(PeerUnavailable, match="no cached OpEn build"):
        open_engine.Runner(s, initial_controls(s), build=False)


# ---------------------------------------------------------------- acados (a child process in .venv-acados)
@pytest.mark.parametrize("name", SCENARIOS)
def test_acados_cost_and_gradient_are_the_evaluators(name):
    """acados' stage and terminal costs, summed along the rollout in the child (its own casadi),
    are J(u) plus a constant (the state terms at the fixed x(0), the control terms at u = 0):
    cost differences and the gradient against the evaluator. No solver is built."""
    _require("acados")
    from benchmarks.peers import acados_peer
    s = load_bundled(name)
    runner = acados_peer.Runner(s, initial_controls(s), build=False)
    u, v = _test_point(s), np.clip(initial_controls(s) - 0.2, s.u_lower, s.u_upper)
    (Ju, gu), (Jv, _) = runner.objective(u), runner.objective(v)
    np.testing.assert_allclose(Ju - Jv, evaluate_cost(s, u) - evaluate_cost(s, v), rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(gu, _evaluator_gradient(s, u), rtol=GRAD_RTOL, atol=GRAD_ATOL * 100)


def test_acados_reaches_the_paper_solvers_optimum():
    _require("acados")
    from benchmarks.peers import acados_peer
    s = load_bundled("table1-complex-1")
    name = acados_peer.solver_name(s)
    if os.environ.get("OCP_BENCH_BUILD") != "1" and not acados_peer.built_library(s).exists():
        pytest.skip(f"no cached acados build {name} under {acados_peer.cache_root()} "
                    "(run `make bench`, or OCP_BENCH_BUILD=1 to build it here, ~3 s)")
    run = acados_peer.Runner(s, initial_controls(s))()
    ref = solve(s)
    assert run.status == "converged" and run.nit > 0
    assert verdict(cost(s, ref.u), stationarity(s, ref.u)[1], cost(s, run.u), stationarity(s, run.u)[1]) == SAME_OPTIMUM


# ---------------------------------------------------------------- absent peers
def test_an_absent_peer_says_why_and_is_left_out(tmp_path, monkeypatch):
    from benchmarks.peers import acados_peer
    monkeypatch.setenv("OCP_ACADOS_VENV", str(tmp_path / "no-venv"))
    monkeypatch.setattr(acados_peer, "_CHILD", None)
    ok, why = peers.availability("acados")
    assert not ok and "no-venv" in why and "comma-deps-acados" in why
    s = load_bundled("table1-easy-1")
    absent = {}
    runners = runners_for(s, ("paper", "acados"), absent)
    assert list(runners) == ["paper"] and "comma-deps-acados" in absent["acados"]
    with pytest.raises(PeerUnavailable):
        runners_for(s, ("acados",))
    with pytest.raises(ValueError, match="unknown peer"):
        peers.availability("gurobi")


def test_report_lists_every_solver_and_each_absent_peer(tmp_path):
    d = tmp_path / "benchmark"
    rows = []
    for sc in ("table1-complex-1", "fig1"):
        for name, t, v, nfev in (("paper", 1e-4, "reference", 100), ("fatrop", 1e-3, "same optimum", 16),
                                 ("open", 5e-5, "other minimum", -1)):
            rows.append({"family": "x", "scenario": sc, "solver": name, "status": "converged", "median_s": t,
                         "p95_s": 2 * t, "nit": 10, "nfev": nfev, "evals_per_iter": nfev / 10 if nfev > 0 else float("nan"),
                         "pg_inf_ad": 1e-7, "cost": 1.0, "cost_gap": 0.0, "verdict": v, "setup_s": 0.1})
    write_rows(d / "solvers.csv", rows)
    write_rows(d / "peers.csv", [{"peer": "fatrop", "scenario": "all", "available": True, "detail": "casadi"},
                                 {"peer": "acados", "scenario": "all", "available": False, "detail": "no build"},
                                 {"peer": "open", "scenario": "fig2a", "available": False, "detail": "cargo failed"}])
    text = build(d, tmp_path / "benchmark.md")
    assert "**acados**: absent — no build" in text and "OpEn absent on fig2a: cargo failed" in text
    assert "| table1-complex-1 | 0.1 | 1 (10×, same) | 0.05 (0.5×, other) |" in text
    assert "| fig1 | FATROP | converged | 1 | 2 | 10 | 16 | 1.6 | 1e-07 | 1 | 0 | same optimum | 10 |" in text
    assert "| fig1 | OpEn | converged | 0.05 | 0.1 | 10 | -1 | not reported |" in text
